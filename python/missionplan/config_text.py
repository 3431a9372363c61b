"""The configuration as TOML text: every setting with its default and its
meaning (``missionplan config --defaults``), or the settings in effect and
where each came from (``missionplan config --show``)."""

from __future__ import annotations

import dataclasses
import json
import math
import re
from typing import Any

from .config import ROBOT_FIELDS, SOLVER_DEFAULTS, Config

__all__ = ["MEANINGS", "default_values", "render_defaults", "render_settings"]

# What each setting means, by section and key (shown as TOML comments).
MEANINGS: dict[str, dict[str, str]] = {
    "robot": {
        "radius": "robot radius (m); replaces the scenario's 'robot radius' (plan and simulate)",
        "max_speed": "top speed (m/s)",
        "max_angular_speed": "top turn rate (rad/s)",
        "max_accel": "linear acceleration, and the braking the speed law plans with (m/s^2)",
        "max_decel": "the hardest braking, for the collision monitors (m/s^2)",
        "max_angular_accel": "angular acceleration (rad/s^2)",
    },
    "planner": {
        "milestones": "roadmap milestones sampled (PRM)",
        "neighbors": "each milestone connects to its k nearest",
        "sampler": "weights of the mixture sampler; samplers not named get 0",
        "seed": "the roadmap's random seed (0 .. 2^32 - 1)",
        "expansion": "most milestones added to connect the sites to the start",
        "attach": "roadmap vertices each site and the start are joined to",
        "shortcut": "shorten each leg's path (the shortened length is its cost)",
    },
    "solver": {
        "solver": "auto, ga, exact or ucs (auto: exact when its state space fits, else ga)",
        "seed": "the solver's random seed (0 .. 2^64 - 1)",
        "time_limit": "seconds (default: none); for the GA it replaces the generation count",
        "generations": "GA generations (default: the preset's)",
        "population": "GA population (default: the preset's; 1 = local search alone)",
        "preset": "GA preset: default, or paper (the paper's GA exactly)",
        "genome_length": "GA genome length (default: the sites the mission names)",
        "no_improvement": "stop the GA after this many generations without improvement",
        "max_states": "exact solvers give up after storing this many states (default 20,000,000)",
        "threads": "parallel islands of the default GA (same seed and threads: same plan)",
    },
    "simulation": {
        "dt": "time step (s), at most 1",
        "sensor_range": "range of the rays (m)",
        "cone_angle": "full opening of the scanned cone (degrees)",
        "num_rays": "rays in the cone",
        "clearance_threshold": "clearances are capped here (m)",
        "safety_margin": "added to the radius for clearances (m)",
        "stop_distance": "free distance ahead at which the robot stops (m)",
        "slow_distance": "free distance for full speed (m)",
        "heading_gain": "turn rate per radian of heading error (1/s)",
        "heading_commitment": "among people, keep the heading while this share as free as the best (0-1; 0 = off)",
        "site_tolerance": "a site is reached this close (m)",
        "dwell_time": "time spent at each site (s); a site's own dwell wins if longer",
        "lookahead": "guide searched for the local goal (m)",
        "predict_time": "how far ahead agents coming closer are predicted (s; 0 = off)",
        "replan": "replan around blocked sites",
        "block_timeout": "time a site must stay blocked before replanning (s)",
        "block_radius": "someone on a site blocks it when the robot is this close (m)",
        "unavailable": "{ SITE = time }: the site is unavailable from that time on (s)",
        "people": "random walking people",
        "robots": "other robots",
        "person_radius": "(m)",
        "person_speed": "[min, max]: each person's speed, drawn uniformly (m/s)",
        "person_pause": "longest pause at a walker's goal (s)",
        "person_patience": "a walker who stays at the robot this long turns back (s)",
        "person_give_up": "a walker who has not come 0.3 m nearer its waypoint for this long picks another goal (s)",
        "people_react": "people stop while the robot is within react_distance ahead",
        "react_distance": "(m)",
        "react_wait": "reacting people wait at most this long, then walk on (s)",
        "other_robot_radius": "(m)",
        "other_robot_speed": "(m/s)",
        "robots_react": "other robots stop for ours",
        "routes": "given walks: [[simulation.routes]] tables with points, waits, start_time, "
        "loop, speed, kind",
        "min_start_distance": "random walkers start this far from the robot (m)",
        "destination_clearance": "random walkers stop only where the walls are this far (m)",
        "people_model": "how people walk: social-force or walkers",
        "inattentive": "share of people (0-1) who do not see the robot",
        "sf_tau": "social force: relaxation time towards the preferred velocity (s)",
        "sf_strength": "social force: A, the interaction between people (m/s^2)",
        "sf_robot_strength": "social force: A for the robot (m/s^2)",
        "sf_lambda": "social force: weight of the relative velocity",
        "sf_gamma": "social force: range B = gamma D",
        "sf_n": "social force: angular fall-off of the sideways force",
        "sf_n_prime": "social force: angular fall-off of the braking force",
        "sf_wall_strength": "social force: wall force A_w (m/s^2)",
        "sf_wall_range": "social force: range of the wall force (m)",
        "sf_max_speed": "speed cap, a multiple of the preferred speed (1 .. 10)",
        "stall_time": "no progress for this long is a stall (s)",
        "stall_progress": "progress along the guide that counts (m)",
        "recoveries": "tried in this order on each stall: wait, backup, spin, reroute",
        "recovery_wait": "the wait recovery (s)",
        "backup_distance": "the backup recovery's distance (m)",
        "backup_speed": "the backup recovery's speed (m/s)",
        "reroute_radius": "the blocked point's disc for the reroute recovery (m)",
        "personal_space": "a person closer to the robot's edge is an intrusion (m)",
        "social_distance": "the robot slows while a person is this close (m)",
        "social_speed": "its speed cap then (m/s)",
        "keepout_margin": "the robot's centre keeps this far outside keep-outs (m)",
        "seed": "the world's seed: people, robots, the solver when replanning",
        "max_time": "give up after this many simulated seconds (default: 3 x plan cost / "
        "max_speed + 120)",
        "record_every": "log every n-th step (events are always logged)",
    },
}
# Settings with no default value, shown commented out: an example value and
# what "not set" means.
_UNSET: dict[tuple[str, str], tuple[Any, str]] = {
    ("robot", "radius"): (0.3, "the scenario's 'robot radius'"),
    ("solver", "time_limit"): (10.0, "no limit"),
    ("solver", "generations"): (150, "the preset's"),
    ("solver", "population"): (50, "the preset's"),
    ("solver", "genome_length"): (0, "the distinct sites the mission names"),
    ("solver", "no_improvement"): (50, "off"),
    ("solver", "max_states"): (1000000, "20,000,000, the exact solvers' default"),
    ("solver", "threads"): (1, "1"),
    ("simulation", "max_time"): (600.0, "3 x the plan's cost / max_speed + 120 s"),
}
_BARE_KEY = re.compile(r"[A-Za-z0-9_-]+")


def default_values() -> dict[str, dict[str, Any]]:
    """Every setting's default, by section, as a file would give it (None:
    no default; ``cone_angle`` in degrees)."""
    from .scenario.model import PlannerSettings
    from .sim.config import SimConfig

    sim = SimConfig()
    p = PlannerSettings()
    robot = {k: getattr(sim, f) for k, f in ROBOT_FIELDS.items()}
    planner = {
        k: getattr(p, k)
        for k in ("milestones", "neighbors", "seed", "expansion", "attach", "shortcut")
    }
    planner["sampler"] = {k: getattr(p, k) for k in ("uniform", "bridge", "gaussian", "obstacle")}
    planner = {k: planner[k] for k in MEANINGS["planner"]}
    simulation = {
        f.name: getattr(sim, f.name)
        for f in dataclasses.fields(sim)
        if f.name not in ROBOT_FIELDS.values()
    }
    simulation["cone_angle"] = math.degrees(sim.cone_angle)
    return {
        "robot": robot,
        "planner": planner,
        "solver": dict(SOLVER_DEFAULTS),
        "simulation": simulation,
    }


def toml_value(v: Any) -> str:
    """A value as TOML (inline tables and arrays for tables and lists)."""
    if isinstance(v, bool):
        return "true" if v else "false"
    if isinstance(v, int):
        return str(v)
    if isinstance(v, float):
        if not math.isfinite(v):
            raise ValueError(f"not a TOML number: {v}")
        return repr(v) if re.search(r"[.eE]", repr(v)) else repr(v) + ".0"
    if isinstance(v, str):
        return json.dumps(v, ensure_ascii=False)
    if dataclasses.is_dataclass(v) and not isinstance(v, type):
        v = {
            f.name: getattr(v, f.name)
            for f in dataclasses.fields(v)
            if getattr(v, f.name) is not None
        }
    if isinstance(v, dict):
        if not v:
            return "{}"
        return "{ " + ", ".join(f"{_key(k)} = {toml_value(x)}" for k, x in v.items()) + " }"
    if isinstance(v, list | tuple):
        return "[" + ", ".join(toml_value(x) for x in v) + "]"
    raise ValueError(f"no TOML spelling for {v!r}")


def _key(k: str) -> str:
    return k if _BARE_KEY.fullmatch(k) else json.dumps(k, ensure_ascii=False)


def render_defaults() -> str:
    """Every setting with its default and meaning, as a TOML file that,
    read back, changes nothing: settings without a default, and the
    ``[planner]`` ones (set in a file they would replace the scenario's own
    ``[planner]`` entries), are commented out."""
    values = default_values()
    out = [
        "# missionplan settings: every setting, its default and its meaning.",
        "# Put a missionplan.toml beside the scenario or problem file, or give --config FILE.",
        "# Precedence: command-line flags, then this file, then the scenario, then the defaults.",
        "# Lines starting with '# key =' are not set: uncomment one to set it.",
        "",
    ]
    for section, defaults in values.items():
        out.append(f"[{section}]")
        if section == "planner":
            out.append("# Set here, these replace the scenario's own [planner] entries.")
        for key, default in defaults.items():
            out.append(f"# {MEANINGS[section].get(key, 'see docs/configuration.md')}")
            if (section, key) in _UNSET:
                example, unset = _UNSET[(section, key)]
                out.append(f"# {key} = {toml_value(example)}   (not set: {unset})")
            elif section == "planner":
                out.append(f"# {key} = {toml_value(default)}")
            else:
                out.append(f"{key} = {toml_value(default)}")
        out.append("")
    return "\n".join(out)


def render_settings(sources: dict[str, dict[str, tuple[Any, str]]]) -> str:
    """The settings in effect, ``{section: {key: (value, where)}}``, as TOML
    with where each came from as a comment (None values commented out)."""
    out = ["# missionplan settings in effect, and where each came from.", ""]
    for section, keys in sources.items():
        out.append(f"[{section}]")
        for key, (value, where) in keys.items():
            if value is None:
                unset = _UNSET.get((section, key), (None, "none"))[1]
                out.append(f"# {key} is not set ({where}: {unset})")
            else:
                out.append(f"{key} = {toml_value(value)}  # {where}")
        out.append("")
    return "\n".join(out)


def effective_settings(
    config: Config, scenario: Any = None, flags: dict[str, dict[str, Any]] | None = None
) -> dict[str, Any]:
    """``{section: {key: (value, where)}}``: flags, then the file, then the
    scenario, then the defaults."""
    flags = flags or {}
    defaults = default_values()
    file_name = config.path or "the file"
    file_values = {
        "robot": config.robot,
        "planner": config.planner,
        "solver": config.solver,
        "simulation": {
            k: (math.degrees(v) if k == "cone_angle" else v) for k, v in config.simulation.items()
        },
    }
    scenario_values: dict[str, dict[str, Any]] = {"robot": {}, "planner": {}}
    scenario_name = f"scenario {scenario.path}" if getattr(scenario, "path", None) else "scenario"
    if scenario is not None:
        scenario_values["robot"]["radius"] = scenario.robot_radius
        p = scenario.planner
        for key in defaults["planner"]:
            if f"[planner] {key}" in scenario.locations:
                v = (
                    {k: getattr(p, k) for k in defaults["planner"]["sampler"]}
                    if key == "sampler"
                    else getattr(p, key)
                )
                scenario_values["planner"][key] = v
    result: dict[str, Any] = {}
    for section, keys in defaults.items():
        result[section] = {}
        for key, default in keys.items():
            if flags.get(section, {}).get(key) is not None:
                result[section][key] = (flags[section][key], "command line")
            elif key in file_values[section]:
                result[section][key] = (file_values[section][key], file_name)
            elif key in scenario_values.get(section, {}):
                result[section][key] = (scenario_values[section][key], scenario_name)
            else:
                result[section][key] = (default, "default")
    return result

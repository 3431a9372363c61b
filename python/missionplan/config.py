"""One configuration file for every command: :class:`Config`.

``missionplan.toml`` (beside the scenario or problem file, or given by
``--config FILE``) has four sections:

- ``[robot]`` the robot's own properties, shared by planning and simulation:
  ``radius`` (replaces the scenario's ``robot radius``) and its speed and
  acceleration limits (used by the simulation);
- ``[planner]`` the roadmap settings of the scenario's ``[planner]`` section;
- ``[solver]`` every option of :func:`missionplan.solve` (the solver flags);
- ``[simulation]`` every other field of :class:`~missionplan.sim.SimConfig`.

A :class:`Config` holds only what the file sets; the resolving methods lay
it over the lower layers. The precedence is: command-line flags, then the
file, then the scenario's own settings, then the defaults
(docs/configuration.md). A file of simulation settings at the top level (the
format ``simulate --config`` read before) is still read, as ``[simulation]``.

Every key is checked (type and range); a bad one raises
:class:`~missionplan.InputError` naming the file, the section, the key, the
value and the reason, and the line (``"missionplan.toml: [solver] seed:
must be >= 0 (got -1) (line 3)"``); an unknown key or section gets a "did you
mean".
"""

from __future__ import annotations

import dataclasses
import math
import os
import re
import tomllib
from dataclasses import dataclass, field
from typing import Any

from . import _core
from .errors import InputError

__all__ = [
    "CONFIG_NAME",
    "ROBOT_FIELDS",
    "SECTIONS",
    "SOLVER_DEFAULTS",
    "Config",
    "discover_config",
    "load_config",
]

CONFIG_NAME = "missionplan.toml"
SECTIONS = ("robot", "planner", "solver", "simulation")
# The largest settings file read (a bigger one, or a device that never ends,
# is not a settings file).
MAX_CONFIG_BYTES = 2**20
# [robot] key -> the SimConfig field it sets.
ROBOT_FIELDS = {
    "radius": "robot_radius",
    "max_speed": "max_speed",
    "max_angular_speed": "max_angular_speed",
    "max_accel": "max_accel",
    "max_decel": "max_decel",
    "max_angular_accel": "max_angular_accel",
}
# solve()'s keyword arguments and their defaults (None: not set), and the
# choices of solver and preset: the core's table (cpp/solve/SolverOptions.h).
_SOLVER_TABLE = {o.keyword: o for o in _core.solver_options()}
SOLVER_DEFAULTS: dict[str, Any] = {k: o.default for k, o in _SOLVER_TABLE.items()}
SOLVERS = _SOLVER_TABLE["solver"].choices
PRESETS = _SOLVER_TABLE["preset"].choices
PLANNER_KEYS = ("milestones", "neighbors", "sampler", "seed", "expansion", "attach", "shortcut")
SAMPLERS = ("uniform", "bridge", "gaussian", "obstacle")
ROADMAP_SEED_MAX = 2**32 - 1


def _sim_fields() -> tuple[str, ...]:
    from .sim.config import SimConfig

    robot = set(ROBOT_FIELDS.values())
    return tuple(f.name for f in dataclasses.fields(SimConfig) if f.name not in robot)


def _keys(section: str) -> tuple[str, ...]:
    if section == "robot":
        return tuple(ROBOT_FIELDS)
    if section == "planner":
        return PLANNER_KEYS
    if section == "solver":
        return tuple(SOLVER_DEFAULTS)
    return _sim_fields()


def _closest(name: str, candidates: Any) -> str | None:
    """The core's "did you mean" rule (cpp/common/Suggest.h)."""
    from ._core import closest_name

    return closest_name(name, list(candidates))


def _did_you_mean(name: str, candidates: Any) -> str:
    guess = _closest(name, candidates)
    return f"; did you mean '{guess}'?" if guess else ""


@dataclass
class Config:
    """The settings one file sets, by section (``simulation`` by
    :class:`~missionplan.sim.SimConfig` field, ``cone_angle`` in radians);
    ``path`` the file (None: no file); ``legacy`` when it is the old format
    (simulation settings at the top level)."""

    path: str | None = None
    robot: dict[str, Any] = field(default_factory=dict)
    planner: dict[str, Any] = field(default_factory=dict)
    solver: dict[str, Any] = field(default_factory=dict)
    simulation: dict[str, Any] = field(default_factory=dict)
    legacy: bool = False  # simulation settings at the top level (the old format)
    text_lines: list[str] = field(default_factory=list, repr=False, compare=False)
    # The keys the file gives, by section (as written: [simulation] may give
    # robot_radius, which is [robot] radius).
    given: dict[str, set[str]] = field(default_factory=dict, repr=False, compare=False)

    # -- reading ----------------------------------------------------------------

    @classmethod
    def load(cls, path: str | os.PathLike[str]) -> Config:
        """Reads and checks a configuration file."""
        p = os.fspath(path)
        try:
            with open(p, "rb") as f:
                raw = f.read(MAX_CONFIG_BYTES + 1)
        except IsADirectoryError:
            raise InputError.of("--config", f"{p} is a directory, not a TOML file") from None
        except OSError as e:
            raise InputError.of("config", f"cannot read it: {e.strerror}", p) from None
        if len(raw) > MAX_CONFIG_BYTES:
            raise InputError.of(
                "config", f"larger than {MAX_CONFIG_BYTES // 2**20} MiB: not a settings file", p
            )
        try:
            text = raw.decode("utf-8")
        except UnicodeDecodeError:
            raise InputError.of("config", "not a TOML file (not UTF-8 text)", p) from None
        return cls.from_text(text, p)

    @classmethod
    def from_text(cls, text: str, path: str = "<config>") -> Config:
        """Parses and checks the text of a configuration file."""
        try:
            data = tomllib.loads(text)
        except tomllib.TOMLDecodeError as e:
            raise InputError.of("config", f"not valid TOML: {e}", path) from None
        cfg = cls(path=path, text_lines=text.splitlines())
        cfg.given = {k: set(v) for k, v in data.items() if k in SECTIONS and isinstance(v, dict)}
        sim_fields = set(_sim_fields()) | set(ROBOT_FIELDS.values())
        tables = {k for k, v in data.items() if isinstance(v, dict) and k not in sim_fields}
        loose = [k for k in data if k not in tables]
        if loose and not (tables & set(SECTIONS)):
            # The old format: simulation settings at the top level.
            cfg.legacy = True
            for k in tables:
                cfg._unknown_section(k)
            cfg._read_simulation(data, None)
            return cfg
        for k in loose:
            home = [s for s in SECTIONS if k in _keys(s) or (s == "simulation" and k in sim_fields)]
            homes = [f"[{h}]" for h in home]
            names = ", ".join(homes[:-1]) + " or " + homes[-1] if len(homes) > 1 else "".join(homes)
            every = sorted({key for s in SECTIONS for key in _keys(s)})
            where = f"; put it in {names}" if home else _did_you_mean(k, every)
            raise cfg._error(None, k, f"a setting outside any section{where}")
        for k in data:
            if k not in SECTIONS:
                cfg._unknown_section(k)
        if "robot" in data:
            cfg._read_robot(data["robot"])
        if "planner" in data:
            cfg._read_planner(data["planner"])
        if "solver" in data:
            cfg._read_solver(data["solver"])
        if "simulation" in data:
            cfg._read_simulation(data["simulation"], "simulation")
        return cfg

    def _unknown_section(self, name: str) -> None:
        guess = _closest(name, SECTIONS)
        hint = f"; did you mean [{guess}]?" if guess else ""
        known = ", ".join(f"[{s}]" for s in SECTIONS)
        raise InputError.of(
            f"[{name}]",
            f"unknown section{hint} (sections: {known}){self._at(name, None)}",
            self.path,
        )

    def _unknown_key(self, section: str | None, key: str) -> InputError:
        what = section or "simulation"
        candidates = _keys(what)
        if what == "simulation":  # the robot's keys too, as the old format had them
            candidates += tuple(ROBOT_FIELDS.values())
        # A key of another section first, then a near one of this section.
        home = [s for s in SECTIONS if s != what and key in _keys(s)]
        hint = f"; it belongs in [{home[0]}]" if home else _did_you_mean(key, candidates)
        hint = hint or " (every setting: missionplan config --defaults)"
        return self._error(section, key, f"unknown {what} setting{hint}")

    # -- messages ---------------------------------------------------------------

    def _line(self, section: str | None, key: str | None) -> int | None:
        """The line of ``key`` in ``[section]`` (or of the header when key is
        None), found by reading the lines: tomllib does not say."""
        current = None
        header = re.compile(r"\s*\[\[?\s*([A-Za-z0-9_.\-\"' ]+?)\s*\]\]?\s*(#.*)?$")
        for n, line in enumerate(self.text_lines, 1):
            m = header.match(line)
            if m:
                parts = [p.strip("\"' ") for p in m.group(1).split(".")]
                if key is None and parts == [section]:
                    return n
                inner = parts if section is None else parts[1:] if parts[0] == section else []
                if key is not None and inner and inner[0] == key:  # [simulation.unavailable]
                    return n
                current = parts[0]
                continue
            if (
                key is not None
                and current == section
                and re.match(rf"\s*[\"']?{re.escape(key)}[\"']?\s*[=.]", line)
            ):
                return n
        return None

    def _at(self, section: str | None, key: str | None) -> str:
        n = self._line(section, key)
        return f" (line {n})" if n else ""

    def _error(
        self, section: str | None, key: str, reason: str, line_key: str | None = None
    ) -> InputError:
        name = f"[{section}] {key}" if section else key
        at = self._at(section, line_key or key.split(".")[0].split("[")[0])
        return InputError.of(name, reason + at, self.path)

    def error(self, section: str | None, key: str, reason: str) -> InputError:
        """An error about a setting of this file, naming file, key and line."""
        return self._error(section, key, reason)

    def sim_error(self, key: str, reason: str) -> InputError:
        """An error about a [simulation] setting (top-level in the old format)."""
        return self._error(
            None if self.legacy else "simulation",
            key,
            reason,
            line_key=re.split(r"[.\[]", key, maxsplit=1)[0],
        )

    def robot_error(self, key: str, reason: str) -> InputError:
        """An error about a [robot] setting (``robot_radius`` and so on,
        top-level, in the old format)."""
        if self.legacy:
            return self._error(None, ROBOT_FIELDS[key], reason)
        if key not in self.given.get("robot", ()):  # given in [simulation], as before
            return self._error("simulation", ROBOT_FIELDS[key], reason)
        return self._error("robot", key, reason)

    # -- the sections -----------------------------------------------------------

    def _table(self, section: str, value: Any) -> dict[str, Any]:
        if not isinstance(value, dict):
            raise InputError.of(f"[{section}]", "expected a table of settings", self.path)
        for k in value:
            if k not in _keys(section):
                raise self._unknown_key(section, k)
        return value

    def _read_robot(self, value: Any) -> None:
        from .sim.config import check_number

        for k, v in self._table("robot", value).items():
            try:
                check_number(k, v, positive=True)
            except InputError as e:
                raise self._error("robot", k, e.reason) from None
            self.robot[k] = float(v)

    def _read_planner(self, value: Any) -> None:
        from . import _core

        lim = _core.limits
        ranges = {
            "milestones": (1, lim["milestones"]),
            "neighbors": (1, lim["k_neighbors"]),
            "seed": (0, ROADMAP_SEED_MAX),
            "expansion": (0, lim["milestones"]),
            "attach": (1, lim["k_neighbors"]),
        }
        for k, v in self._table("planner", value).items():
            if k in ranges:
                lo, hi = ranges[k]
                if isinstance(v, bool) or not isinstance(v, int):
                    raise self._error("planner", k, f"expected a whole number (got {_show(v)})")
                if not lo <= v <= hi:
                    raise self._error("planner", k, f"must be between {lo} and {hi} (got {v})")
            elif k == "shortcut":
                if not isinstance(v, bool):
                    raise self._error("planner", k, f"expected true or false (got {_show(v)})")
            elif k == "sampler":
                v = self._sampler(v)
            self.planner[k] = v

    def _sampler(self, v: Any) -> dict[str, float]:
        if not isinstance(v, dict):
            raise self._error(
                "planner",
                "sampler",
                "expected a table of weights, e.g. "
                f"{{ uniform = 0.5, bridge = 0.5 }} (got {_show(v)})",
            )
        weights = {}
        for kind, w in v.items():
            if kind not in SAMPLERS:
                raise self._error(
                    "planner",
                    f"sampler.{kind}",
                    f"unknown sampler{_did_you_mean(kind, SAMPLERS)} "
                    f"(samplers: {', '.join(SAMPLERS)})",
                )
            number = isinstance(w, int | float) and not isinstance(w, bool)
            if not number or not math.isfinite(w) or w < 0:
                raise self._error(
                    "planner", f"sampler.{kind}", f"expected a weight >= 0 (got {_show(w)})"
                )
            weights[kind] = float(w)
        if sum(weights.values()) <= 0:
            raise self._error("planner", "sampler", "at least one sampler weight must be positive")
        return {kind: weights.get(kind, 0.0) for kind in SAMPLERS}

    def _read_solver(self, value: Any) -> None:
        from .solve import solve_options

        for k, v in self._table("solver", value).items():
            option = _SOLVER_TABLE[k]
            if option.kind == "choice" and v not in option.choices:
                choices = option.choices
                hint = _did_you_mean(v, choices) if isinstance(v, str) else ""
                raise self._error(
                    "solver", k, f"expected one of {', '.join(choices)} (got {_show(v)}){hint}"
                )
            if option.kind == "number":
                if isinstance(v, bool) or not isinstance(v, int | float):
                    raise self._error(
                        "solver", k, f"expected a number of {option.unit} (got {_show(v)})"
                    )
            elif option.kind == "integer" and (isinstance(v, bool) or not isinstance(v, int)):
                raise self._error("solver", k, f"expected a whole number (got {_show(v)})")
            try:
                solve_options(**{**SOLVER_DEFAULTS, k: v})
            except InputError as e:
                reason = e.reason if "(got" in e.reason else f"{e.reason} (got {_show(v)})"
                raise self._error("solver", k, reason) from None
            self.solver[k] = float(v) if option.kind == "number" else v

    def _read_simulation(self, value: Any, section: str | None) -> None:
        from .sim.config import SimConfig

        if not isinstance(value, dict):
            raise InputError.of("[simulation]", "expected a table of settings", self.path)
        robot_by_field = {f: k for k, f in ROBOT_FIELDS.items()}
        sim: dict[str, Any] = {}
        robot: dict[str, Any] = {}
        known = set(_sim_fields())
        for k, v in value.items():
            if k in robot_by_field:  # the robot's own, as the old format had them
                if robot_by_field[k] in self.robot:
                    raise self._error(
                        section,
                        k,
                        f"given twice: here and as [robot] "
                        f"{robot_by_field[k]} (keep the [robot] one)",
                    )
                robot[robot_by_field[k]] = v
            elif k in known:
                sim[k] = v
            else:
                raise self._unknown_key(section, k)
        if "cone_angle" in sim:
            v = sim["cone_angle"]
            if isinstance(v, bool) or not isinstance(v, int | float):
                raise self._error(section, "cone_angle", f"expected degrees (got {_show(v)})")
            sim["cone_angle"] = math.radians(v)
        for k in ("person_speed", "recoveries"):
            if isinstance(sim.get(k), list):
                sim[k] = tuple(sim[k])
        try:
            SimConfig(**sim, **{ROBOT_FIELDS[k]: v for k, v in robot.items()})
        except InputError as e:
            # "unavailable[ZZ]", "routes[0]", "route.points": the key is the first word.
            key = re.split(r"[.\[]", e.field, maxsplit=1)[0]
            if key == "route":
                raise self._error(section, "routes", f"{e.field}: {e.reason}") from None
            raise self._error(section, e.field, e.reason, line_key=key) from None
        self.simulation.update(sim)
        if robot:
            self._read_robot(robot)

    # -- resolving: flags, then the file, then the scenario, then the defaults ------

    def solve_kwargs(self, flags: dict[str, Any] | None = None) -> dict[str, Any]:
        """solve()'s keyword arguments: ``flags`` (None = not given), then
        ``[solver]``, then the defaults."""
        flags = flags or {}
        out = {}
        for k, default in SOLVER_DEFAULTS.items():
            v = flags.get(k)
            out[k] = v if v is not None else self.solver.get(k, default)
        return out

    def planner_settings(self, scenario_settings: Any = None) -> Any:
        """The scenario's :class:`~missionplan.scenario.PlannerSettings`
        (or the defaults) with ``[planner]`` laid over."""
        from .scenario.model import PlannerSettings

        base = scenario_settings if scenario_settings is not None else PlannerSettings()
        changes = {k: v for k, v in self.planner.items() if k != "sampler"}
        changes.update(self.planner.get("sampler", {}))
        return dataclasses.replace(base, **changes)

    def robot_radius(self, flag: float | None, scenario_radius: float) -> float:
        if flag is not None:
            return flag
        return self.robot.get("radius", scenario_radius)

    def apply_to_scenario(self, scenario: Any, radius_flag: float | None = None) -> Any:
        """The scenario with ``[robot] radius`` and ``[planner]`` laid over its own."""
        radius = self.robot_radius(radius_flag, scenario.robot_radius)
        if radius == scenario.robot_radius and not self.planner:
            return scenario
        return dataclasses.replace(
            scenario, robot_radius=float(radius), planner=self.planner_settings(scenario.planner)
        )

    def sim_config(self, flags: dict[str, Any] | None = None) -> Any:
        """The :class:`~missionplan.sim.SimConfig`: ``flags`` (SimConfig
        fields), then ``[simulation]`` and ``[robot]``, then the defaults
        (``robot_radius`` None: the scenario's)."""
        from .sim.config import SimConfig

        values = dict(self.simulation)
        values.update({ROBOT_FIELDS[k]: v for k, v in self.robot.items()})
        values.update({k: v for k, v in (flags or {}).items() if v is not None})
        try:
            return SimConfig(**values)
        except InputError as e:
            if self.path and e.field not in (flags or {}):
                raise e.with_path(self.path) from None
            raise


def _show(v: Any) -> str:
    if isinstance(v, bool):
        return "true" if v else "false"
    if isinstance(v, str):
        return repr(v)
    if isinstance(v, dict):
        return "a table"
    if isinstance(v, list):
        return "a list"
    return str(v)


def discover_config(input_path: str | os.PathLike[str] | None) -> str | None:
    """``missionplan.toml`` beside the input file, if there is one."""
    if input_path is None or os.fspath(input_path) in ("", "-"):
        return None
    candidate = os.path.join(os.path.dirname(os.path.abspath(input_path)), CONFIG_NAME)
    return candidate if os.path.isfile(candidate) else None


def load_config(
    path: str | None = None, input_path: str | None = None, discover: bool = True
) -> Config:
    """The configuration a command reads: ``path`` (``--config``), else
    ``missionplan.toml`` beside ``input_path`` (unless ``discover`` is
    False), else none (an empty :class:`Config`)."""
    if path is not None:
        if not str(path).strip():
            raise InputError.of("--config", "is empty (give a TOML file)")
        return Config.load(path)
    found = discover_config(input_path) if discover else None
    return Config.load(found) if found else Config()

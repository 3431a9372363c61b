"""missionplan.toml (missionplan.config): precedence (flags, then the file,
then the scenario, then the defaults), discovery beside the input, checked
keys and values, ``config --defaults`` round-trip, the old simulation TOML,
and "did you mean" for flags and commands (cli/common.py)."""

from __future__ import annotations

import argparse
import json
import math
import os
import tomllib

import pytest
from sim_worlds import TWO_ROOMS

from missionplan import InputError
from missionplan.cli.main import build_parser
from missionplan.config import SOLVER_DEFAULTS, Config, load_config
from missionplan.scenario.model import PlannerSettings
from missionplan.sim import SimConfig

NO_PLANNER = TWO_ROOMS.split("[planner]")[0]


@pytest.fixture
def scenario_file(tmp_path):
    p = tmp_path / "two.mission"
    p.write_text(TWO_ROOMS)
    return str(p)


def _args(*argv: str) -> argparse.Namespace:
    return build_parser().parse_args([str(a) for a in argv])


def _planner(*argv: str):
    """The ScenarioPlanner ``missionplan plan`` builds for these arguments."""
    from missionplan.cli.plan import make_planner

    return make_planner(_args("plan", *argv, "--no-cache"))


def _sim_config(*argv: str) -> SimConfig:
    from missionplan.cli.simulate import _config

    return _config(_args("simulate", *argv))


# -- precedence: flag, then file, then scenario, then default -----------------------


def test_solver_precedence_flag_then_file_then_default(cli, spec_file, tmp_path):
    status, out, _ = cli("solve", spec_file, "--json")
    assert status == 0 and json.loads(out)["seed"] == SOLVER_DEFAULTS["seed"]
    cfg = tmp_path / "elsewhere.toml"
    cfg.write_text('[solver]\nseed = 7\nsolver = "ga"\ngenerations = 5\n')
    status, out, _ = cli("solve", spec_file, "--json", "--config", cfg)
    d = json.loads(out)
    assert status == 0 and d["seed"] == 7 and d["solver"] == "ga"
    status, out, _ = cli("solve", spec_file, "--json", "--config", cfg, "--seed", "9")
    d = json.loads(out)
    assert status == 0 and d["seed"] == 9 and d["solver"] == "ga"


def test_a_setting_in_the_file_gives_the_plan_its_flag_gives(cli, write_json, tmp_path):
    """Reproducibility: [solver] seed = 5 is --seed 5 (same plan, same cost,
    same evaluations)."""
    from conftest import grid_problem

    path = write_json(grid_problem(10))
    flags = ["--solver", "ga", "--generations", "20"]
    status, out, _ = cli("solve", path, "--json", *flags, "--seed", "5")
    assert status == 0
    by_flag = json.loads(out)
    (tmp_path / "missionplan.toml").write_text("[solver]\nseed = 5\n")
    _status, out, _ = cli("solve", path, "--json", *flags)
    by_file = json.loads(out)
    for key in ("plan", "cost", "seed", "evaluations"):
        assert by_file[key] == by_flag[key], key


def test_planner_precedence(tmp_path):
    """[planner]: --roadmap-seed beats the file, which beats the scenario's
    [planner], which beats the default."""
    bare = tmp_path / "bare" / "two.mission"
    bare.parent.mkdir()
    bare.write_text(NO_PLANNER)
    assert _planner(bare).params.milestones == PlannerSettings().milestones  # default
    sc = tmp_path / "two.mission"
    sc.write_text(TWO_ROOMS.replace("seed: 1", "seed: 4"))
    p = _planner(sc)
    assert p.params.milestones == 300 and p.params.seed == 4  # the scenario's
    (tmp_path / "missionplan.toml").write_text("[planner]\nmilestones = 200\nseed = 5\n")
    p = _planner(sc)
    assert p.params.milestones == 200 and p.params.seed == 5  # the file's
    p = _planner(sc, "--roadmap-seed", "6")
    assert p.params.milestones == 200 and p.params.seed == 6  # the flag's


def test_robot_precedence(tmp_path, scenario_file):
    """[robot] radius: the flag (simulate --robot-radius) beats the file,
    which beats the scenario's 'robot radius'; max_speed: flag, file, default."""
    assert _planner(scenario_file).scenario.robot_radius == 0.3  # the scenario's
    cfg = tmp_path / "missionplan.toml"
    cfg.write_text("[robot]\nradius = 0.25\nmax_speed = 0.5\n")
    assert _planner(scenario_file).scenario.robot_radius == 0.25  # the file's
    c = _sim_config(scenario_file)
    assert c.robot_radius == 0.25 and c.max_speed == 0.5
    c = _sim_config(scenario_file, "--robot-radius", "0.2", "--max-speed", "0.6")
    assert c.robot_radius == 0.2 and c.max_speed == 0.6
    c = _sim_config(scenario_file, "--no-config")
    assert c.robot_radius is None and c.max_speed == SimConfig().max_speed


def test_simulation_precedence(tmp_path, scenario_file):
    assert _sim_config(scenario_file).dt == SimConfig().dt
    (tmp_path / "missionplan.toml").write_text("[simulation]\ndt = 0.2\npeople = 3\n")
    c = _sim_config(scenario_file)
    assert c.dt == 0.2 and c.people == 3
    c = _sim_config(scenario_file, "--dt", "0.05")
    assert c.dt == 0.05 and c.people == 3


def test_solver_section_reaches_plan_and_simulate(cli, tmp_path, scenario_file):
    (tmp_path / "missionplan.toml").write_text('[solver]\nsolver = "ga"\nseed = 3\n')
    status, out, err = cli("plan", scenario_file, "--json", "--no-cache")
    d = json.loads(out)
    assert status == 0, err
    assert d["solver"] == "ga" and d["seed"] == 3
    status, out, err = cli("plan", scenario_file, "--json", "--no-cache", "--no-config")
    assert status == 0 and json.loads(out)["seed"] == 1


def test_solver_and_planner_sections_reach_simulate(cli, tmp_path, scenario_file, monkeypatch):
    """simulate: [solver] seed is the plan's seed (--plan-seed wins), the
    other [solver] keys go to the solver, [planner] to the roadmap."""
    import missionplan.sim

    seen = {}

    def fake_simulate(scenario, config, **kwargs):
        seen.update(kwargs, milestones=scenario.planner.milestones, people=config.people)
        raise InputError.of("mission", "stop here")

    monkeypatch.setattr(missionplan.sim, "simulate", fake_simulate)
    (tmp_path / "missionplan.toml").write_text(
        '[solver]\nsolver = "ga"\nseed = 4\ngenerations = 7\n[planner]\nmilestones = 250\n'
        "[simulation]\npeople = 2\n"
    )
    cli("simulate", scenario_file, "--no-cache")
    assert (seen["solver"], seen["plan_seed"], seen["generations"]) == ("ga", 4, 7)
    assert seen["milestones"] == 250 and seen["people"] == 2
    cli(
        "simulate",
        scenario_file,
        "--no-cache",
        "--plan-seed",
        "9",
        "--solver",
        "exact",
        "--people",
        "0",
    )
    assert (seen["solver"], seen["plan_seed"], seen["people"]) == ("exact", 9, 0)


# -- finding the file ------------------------------------------------------------------


def test_discovered_beside_the_input_and_given_by_path(cli, spec_file, tmp_path):
    (tmp_path / "missionplan.toml").write_text('[solver]\nsolver = "exact"\n')
    status, out, _ = cli("solve", spec_file, "--json")
    assert status == 0 and json.loads(out)["solver"] == "exact"
    status, out, _ = cli("solve", spec_file, "--json", "--no-config")
    assert status == 0 and json.loads(out).get("selected_by") == "auto"
    other = tmp_path / "sub"
    other.mkdir()
    (other / "ga.toml").write_text('[solver]\nsolver = "ga"\ngenerations = 3\n')
    status, out, _ = cli("solve", spec_file, "--json", "--config", other / "ga.toml")
    assert status == 0 and json.loads(out)["solver"] == "ga"  # --config: no discovery
    assert load_config(None, spec_file).solver == {"solver": "exact"}
    assert load_config(None, spec_file, discover=False).solver == {}


def test_missing_config_file_exits_2(cli, spec_file, tmp_path):
    status, out, err = cli("solve", spec_file, "--config", tmp_path / "nope.toml")
    assert status == 2 and out == "" and "nope.toml" in err and "Traceback" not in err


def test_endless_or_huge_config_file_exits_2(cli, spec_file, tmp_path):
    """A settings file is read up to 1 MiB: a device that never ends or a
    huge file is refused (not read into memory until it runs out)."""
    from missionplan.config import MAX_CONFIG_BYTES

    big = tmp_path / "big.toml"
    big.write_text("# padding\n" * (MAX_CONFIG_BYTES // 10 + 1))
    sources = [big] + [p for p in ("/dev/zero", "/dev/full") if os.path.exists(p)]
    for path in sources:
        status, out, err = cli("solve", spec_file, "--config", path)
        assert status == 2 and out == "" and "Traceback" not in err
        assert f"{path}: config: larger than 1 MiB" in err


# -- checking: unknown keys and sections, types, ranges ------------------------------------


@pytest.mark.parametrize(
    ("toml", "message"),
    [
        (
            "[solver]\nsed = 1\n",
            "[solver] sed: unknown solver setting; did you mean 'seed'? (line 2)",
        ),
        ("[solvr]\nseed = 1\n", "[solvr]: unknown section; did you mean [solver]?"),
        ("[planner]\nmilestone = 5\n", "did you mean 'milestones'?"),
        (
            "[solver]\nmilestones = 5\n",
            "[solver] milestones: unknown solver setting; it belongs in [planner]",
        ),
        (
            "[simulation]\nmax_sped = 1\n",
            "[simulation] max_sped: unknown simulation setting; did you mean 'max_speed'?",
        ),
        (
            "[robot]\nradios = 0.3\n",
            "[robot] radios: unknown robot setting; did you mean 'radius'?",
        ),
        ("[planner]\nsampler = { uniform = 1, brige = 1 }\n", "did you mean 'bridge'?"),
        (
            "seed = 1\n[solver]\n",
            "seed: a setting outside any section; put it in [planner], "
            "[solver] or [simulation] (line 1)",
        ),
        ("dt = 1\n[solver]\n", "dt: a setting outside any section; put it in [simulation]"),
    ],
)
def test_unknown_keys_and_sections_are_named_with_a_suggestion(
    cli, spec_file, tmp_path, toml, message
):
    cfg = tmp_path / "bad.toml"
    cfg.write_text(toml)
    status, out, err = cli("solve", spec_file, "--config", cfg)
    assert status == 2 and out == "" and "Traceback" not in err
    assert f"{cfg}: " in err and message in err, err


@pytest.mark.parametrize(
    ("toml", "message"),
    [
        (
            '[solver]\ngenerations = "ten"\n',
            "[solver] generations: expected a whole number (got 'ten') (line 2)",
        ),
        (
            "[solver]\ntime_limit = true\n",
            "[solver] time_limit: expected a number of seconds (got true)",
        ),
        (
            '[solver]\nsolver = "exakt"\n',
            "[solver] solver: expected one of auto, ga, exact, ucs "
            "(got 'exakt'); did you mean 'exact'?",
        ),
        ("[planner]\nshortcut = 1\n", "[planner] shortcut: expected true or false (got 1)"),
        ('[simulation]\nreplan = "no"\n', "[simulation] replan: expected true or false (got 'no')"),
        ('[robot]\nradius = "big"\n', "[robot] radius: expected a finite number (got 'big')"),
        ("[planner]\nsampler = 0.5\n", "[planner] sampler: expected a table of weights"),
    ],
)
def test_wrong_types_are_named_with_the_value(cli, spec_file, tmp_path, toml, message):
    cfg = tmp_path / "bad.toml"
    cfg.write_text(toml)
    status, out, err = cli("solve", spec_file, "--config", cfg)
    assert status == 2 and out == "" and "Traceback" not in err
    assert message in err and "bad.toml" in err, err


@pytest.mark.parametrize(
    ("toml", "message"),
    [
        ("[solver]\nseed = -1\n", "[solver] seed: must be >= 0 (got -1)"),
        ("[solver]\npopulation = 0\n", "[solver] population: must be >= 1 (got 0)"),
        ("[solver]\ntime_limit = 0\n", "[solver] time_limit: must be a positive, finite number"),
        ("[solver]\nthreads = 5000\n", "[solver] threads: must be <= 1024 (got 5000)"),
        ("[planner]\nmilestones = 0\n", "[planner] milestones: must be between 1 and"),
        ("[planner]\nseed = 4294967296\n", "[planner] seed: must be between 0 and 4294967295"),
        ("[planner]\nsampler = { uniform = 0 }\n", "at least one sampler weight must be positive"),
        ("[robot]\nradius = -0.1\n", "[robot] radius: must be > 0 (got -0.1)"),
        ("[simulation]\ndt = 5\n", "[simulation] dt: must be <= 1 (got 5)"),
        ("[simulation]\npeople = 100000\n", "[simulation] people: must be <= 500"),
    ],
)
def test_out_of_range_values_are_named_with_the_value(cli, spec_file, tmp_path, toml, message):
    cfg = tmp_path / "bad.toml"
    cfg.write_text(toml)
    status, out, err = cli("solve", spec_file, "--config", cfg)
    assert status == 2 and out == "" and "Traceback" not in err
    assert message in err and "bad.toml" in err, err


def test_not_toml_exits_2_naming_the_file(cli, spec_file, tmp_path):
    cfg = tmp_path / "missionplan.toml"
    cfg.write_text("[solver\nseed = 1\n")
    status, _, err = cli("solve", spec_file)
    assert status == 2 and "missionplan.toml" in err and "not valid TOML" in err
    assert "Traceback" not in err


def test_route_waits_that_are_not_numbers_are_bad_input(cli, spec_file, tmp_path):
    """Found by fuzzing the settings file: a route's waits were converted
    with float() unchecked (ValueError, an internal error, exit 1)."""
    cfg = tmp_path / "bad.toml"
    for waits in ('["a"]', "1"):
        cfg.write_text(f"[[simulation.routes]]\npoints = [[0, 0]]\nwaits = {waits}\n")
        status, _, err = cli("solve", spec_file, "--config", cfg)
        assert status == 2 and "route.waits: expected a list of seconds" in err, err


def test_lines_are_found_in_the_right_section():
    cfg = "[simulation]\nseed = 2\n\n[solver]\n# a comment\nseed = -3\n"
    with pytest.raises(InputError, match=r"\[solver\] seed: must be >= 0 \(got -3\) \(line 6\)"):
        Config.from_text(cfg, "m.toml")
    cfg = "[simulation]\ndt = 0.1\n\n[simulation.unavailable]\nA = -1\n"
    with pytest.raises(InputError, match=r"unavailable\[A\]: must be >= 0 \(got -1\) \(line 4\)"):
        Config.from_text(cfg, "m.toml")
    with pytest.raises(InputError, match=r"^m.toml: dt: must be <= 1 \(got 3\) \(line 2\)$"):
        Config.from_text("people = 1\ndt = 3\n", "m.toml")  # the old format: no section


def test_random_settings_files_raise_only_input_errors():
    """Any value under any key: InputError, never another exception."""
    import random

    from missionplan.config import SECTIONS, _keys

    values = [
        "1",
        "-1",
        "0",
        "1.5",
        "true",
        '"x"',
        "[1, 2]",
        "[]",
        "{}",
        "{ a = 1 }",
        "inf",
        "nan",
        "99999999999999999999999",
        "[[0, 0]]",
        '[{ points = [[0, 0]], waits = ["a"] }]',
        "[{ points = 1 }]",
        '{ uniform = "a" }',
        "{ A = 1 }",
        '[0.5, "a"]',
        '["wait", 1]',
    ]
    rng = random.Random(1)
    for _ in range(3000):
        section = rng.choice([*SECTIONS, None])
        keys = _keys(section or "simulation")
        body = "".join(
            f"{rng.choice(keys)} = {rng.choice(values)}\n" for _ in range(rng.randint(1, 3))
        )
        text = (f"[{section}]\n" if section else "") + body
        try:
            Config.from_text(text, "f.toml").sim_config()
        except InputError:
            pass


# -- config --defaults and --show --------------------------------------------------------


def test_defaults_round_trip(cli):
    status, out, err = cli("config", "--defaults")
    assert status == 0 and err == ""
    data = tomllib.loads(out)
    assert set(data) == {"robot", "planner", "solver", "simulation"}
    cfg = Config.from_text(out, "defaults.toml")
    assert cfg.solve_kwargs() == SOLVER_DEFAULTS
    assert cfg.sim_config() == SimConfig()
    assert cfg.planner_settings() == PlannerSettings()
    assert cfg.planner == {} and "radius" not in cfg.robot  # the scenario's stay in force
    # Every setting is there, with its meaning, set or commented out.
    from missionplan.config_text import MEANINGS, default_values

    for section, keys in default_values().items():
        for key in keys:
            assert key in MEANINGS[section], f"no meaning for [{section}] {key}"
            assert f"\n{key} = " in out or f"\n# {key} = " in out, (section, key)


def test_defaults_file_beside_a_scenario_changes_nothing(tmp_path, cli, scenario_file):
    before = _planner(scenario_file).params
    _status, out, _ = cli("config", "--defaults")
    (tmp_path / "missionplan.toml").write_text(out)
    after = _planner(scenario_file).params
    assert repr(after) == repr(before)
    assert _sim_config(scenario_file) == SimConfig()


def test_show_says_where_each_setting_came_from(cli, tmp_path, scenario_file):
    (tmp_path / "missionplan.toml").write_text("[solver]\nseed = 4\n[planner]\nmilestones = 250\n")
    status, out, err = cli("config", "--show", scenario_file)
    assert status == 0, err
    assert "milestones = 250  # " + str(tmp_path / "missionplan.toml") in out
    assert "seed = 4  # " in out
    assert "radius = 0.3  # scenario" in out
    assert 'solver = "auto"  # default' in out
    data = tomllib.loads(out)
    assert data["solver"]["seed"] == 4 and data["planner"]["seed"] == 1


def test_bench_navigation_takes_robot_and_simulation_settings(cli, tmp_path):
    from missionplan.cli.bench import _settings

    cfg = tmp_path / "nav.toml"
    cfg.write_text("[robot]\nmax_speed = 0.6\n[simulation]\npredict_time = 0\ncone_angle = 90\n")
    values = _settings(_args("bench", "navigation", "--config", cfg))
    assert values["max_speed"] == 0.6 and values["predict_time"] == 0
    assert values["cone_angle"] == pytest.approx(math.radians(90))
    status, _, err = cli("bench", "exact", "--config", cfg)
    assert status == 2 and "only 'bench navigation' takes a settings file" in err
    cfg.write_text('[solver]\nsolver = "ga"\n')
    status, _, err = cli("bench", "navigation", "--config", cfg)
    assert status == 2 and "[solver] solver: bench navigation takes only [robot] and" in err
    cfg.write_text("[simulation]\npeople = 3\n")
    status, _, err = cli("bench", "navigation", "--config", cfg)
    assert status == 2 and "[simulation] people: fixed by the sweep" in err


# -- the simulation TOML of before ---------------------------------------------------------


def test_old_simulation_toml_still_works(cli, tmp_path, scenario_file):
    old = tmp_path / "sim.toml"
    old.write_text(
        "max_speed = 0.5\ndt = 0.2\ncone_angle = 120\nrobot_radius = 0.25\n[unavailable]\nB = 0\n"
    )
    c = _sim_config(scenario_file, "--config", old)
    assert (c.max_speed, c.dt, c.robot_radius, c.unavailable) == (0.5, 0.2, 0.25, {"B": 0})
    assert c.cone_angle == pytest.approx(math.radians(120))
    assert SimConfig.from_toml(old) == c
    status, out, err = cli("simulate", scenario_file, "--config", old, "--json", "--no-cache")
    assert status == 0, err
    assert json.loads(out)["success"] is True
    # And the old [simulation] table with the robot's keys in it.
    table = tmp_path / "table.toml"
    table.write_text("[simulation]\nmax_speed = 0.5\nsensor_range = 4\n")
    c = _sim_config(scenario_file, "--config", table)
    assert c.max_speed == 0.5 and c.sensor_range == 4


def test_robot_key_given_twice_is_an_error(tmp_path):
    with pytest.raises(InputError, match=r"\[simulation\] max_speed: given twice"):
        Config.from_text("[robot]\nmax_speed = 1\n[simulation]\nmax_speed = 2\n", "m.toml")


# -- "did you mean" for flags and commands ---------------------------------------------------


@pytest.mark.parametrize(
    ("argv", "message"),
    [
        (
            ["plan", "x.mission", "--time-limt", "5"],
            "unknown option '--time-limt'; did you mean '--time-limit'?",
        ),
        (["solve", "x.json", "--sed", "1"], "unknown option '--sed'; did you mean '--seed'?"),
        (
            ["simulate", "x.mission", "--peple=3"],
            "unknown option '--peple'; did you mean '--people'?",
        ),
        (
            ["bench", "navigation", "--Seeds", "2"],
            "unknown option '--Seeds'; did you mean '--seeds'?",
        ),
        (
            ["export", "x.mission", "--gen", "5"],
            "unknown option '--gen'; did you mean '--generations' or '--genome-length'?",
        ),
        (
            ["plan", "x.mission", "--genom", "5"],
            "unknown option '--genom'; did you mean '--genome-length'?",
        ),
        (["slove", "x.json"], "unknown command 'slove'; did you mean 'solve'?"),
        (["solve", "x.json", "--solver", "exakt"], "did you mean 'exact'?"),
        (["verify", "x.json", "A", "--jsn"], "unknown option '--jsn'; did you mean '--json'?"),
    ],
)
def test_unknown_flags_and_commands_get_a_suggestion(cli, argv, message):
    status, out, err = cli(*argv)
    assert status == 2 and out == ""
    assert message in err and "Traceback" not in err, err


def test_every_command_suggests_its_own_flags(cli):
    """One letter left out of each command's first long flag: every command
    says which flag it meant (the shared parser in cli/common.py)."""
    parser = build_parser()
    sub = next(a for a in parser._actions if isinstance(a, argparse._SubParsersAction))
    for name, p in sub.choices.items():
        flag = next(
            o
            for a in p._actions
            for o in a.option_strings
            if o.startswith("--") and o != "--help" and len(o) > 5 and not a.required
        )
        typo = flag[:3] + flag[4:]  # one letter left out
        positionals = {
            "bench": ["navigation"],
            "verify": ["x.json", "A"],
            "generate": ["--sites", "3"],
            "config": ["--defaults"],
        }.get(name, ["x"])
        status, _, err = cli(name, *positionals, typo)
        assert status == 2, (name, err)
        assert f"unknown option '{typo}'; did you mean '{flag}'?" in err, (name, err)


def test_flags_are_not_abbreviated(cli, spec_file):
    status, _, err = cli("solve", spec_file, "--time", "1")
    assert status == 2 and "unknown option '--time'" in err

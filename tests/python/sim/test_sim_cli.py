"""``missionplan simulate`` and ``missionplan.sim.simulate``: metrics,
files, the same seed, and bad input (exit 2 naming the flag)."""

from __future__ import annotations

import csv

import numpy as np
import pytest
from sim_worlds import TWO_ROOMS, two_rooms

from missionplan.errors import InputError
from missionplan.planning import RoadmapCache
from missionplan.sim import SimConfig, simulate


@pytest.fixture(autouse=True)
def _cache_dir(tmp_path, monkeypatch):
    monkeypatch.setenv("MISSIONPLAN_CACHE_DIR", str(tmp_path / "cache"))


@pytest.fixture
def scenario_file(tmp_path):
    p = tmp_path / "two.mission"
    p.write_text(TWO_ROOMS)
    return str(p)


def test_random_people_same_seed_same_trajectory(tmp_path):
    cache = RoadmapCache(tmp_path / "c")
    a = simulate(two_rooms(), people=3, robots=1, seed=7, cache=cache)
    b = simulate(two_rooms(), people=3, robots=1, seed=7, cache=cache)
    c = simulate(two_rooms(), people=3, robots=1, seed=8, cache=cache)
    assert np.array_equal(a.trajectory, b.trajectory) and np.array_equal(a.agents, b.agents)
    assert not np.array_equal(a.agents, c.agents)
    assert a.agent_labels == ["person 1", "person 2", "person 3", "robot 1"]
    # Random walkers never stand in a wall.
    assert (a.static.clearance_many(a.agents.reshape(-1, 2)) > 0).all()


def test_cli_prints_metrics_and_writes_files(cli, scenario_file, tmp_path):
    out_png, out_gif, out_csv = tmp_path / "run.png", tmp_path / "run.gif", tmp_path / "run.csv"
    status, out, err = cli(
        "simulate",
        scenario_file,
        "--people",
        "2",
        "--seed",
        "3",
        "--plot",
        out_png,
        "--animate",
        out_gif,
        "--log",
        out_csv,
    )
    assert status == 0, err
    assert "Result: success" in out and "Collisions:" in out and "Replans: 0" in out
    assert "checked by missionplan.verify" in out
    assert out_png.stat().st_size > 0 and out_gif.read_bytes()[:6] in (b"GIF89a", b"GIF87a")
    with out_csv.open() as f:
        rows = list(csv.DictReader(f))
    assert rows and {
        "t",
        "x",
        "y",
        "theta",
        "v",
        "target",
        "event",
        "in_personal_space",
        "keepout_depth",
        "sites_done",
        "state",
    } <= set(rows[0])
    assert any("reached" in r["event"] for r in rows)
    # The count of sites done grows to the plan's length, in step with the visits.
    done = [int(r["sites_done"]) for r in rows]
    assert done == sorted(done) and done[-1] == 2
    assert all(float(r["keepout_depth"]) == 0.0 for r in rows)


def test_cli_json(cli, scenario_file):
    import json

    status, out, _ = cli("simulate", scenario_file, "--json")
    d = json.loads(out)
    assert status == 0 and d["success"] and d["collisions"] == [] and d["replans"] == []


@pytest.mark.parametrize(
    ("args", "message"),
    [
        (["--max-speed", "-1"], "--max-speed: must be > 0"),
        (["--dt", "0"], "--dt: must be > 0"),
        (["--people", "-2"], "--people: must be >= 0"),
        (["--robot-radius", "0.7"], "--robot-radius: a robot of radius 0.7 m cannot do this"),
        (["--unavailable", "Z@3"], "--unavailable: unknown site 'Z'"),
    ],
)
def test_cli_bad_parameters_exit_2(cli, scenario_file, args, message):
    status, out, err = cli("simulate", scenario_file, *args)
    assert status == 2 and out == ""
    assert message in err and "Traceback" not in err


def test_config_file(cli, scenario_file, tmp_path):
    good = tmp_path / "sim.toml"
    good.write_text("[simulation]\nmax_speed = 0.5\ncone_angle = 120\n")
    cfg = SimConfig.from_toml(good)
    assert cfg.max_speed == 0.5 and cfg.cone_angle == pytest.approx(np.radians(120))
    bad = tmp_path / "bad.toml"
    bad.write_text("max_sped = 0.5\n")
    with pytest.raises(InputError, match="max_sped: unknown simulation setting"):
        SimConfig.from_toml(bad)
    status, _, err = cli("simulate", scenario_file, "--config", bad)
    assert status == 2 and "bad.toml: max_sped" in err


def test_scenario_robot_wider_than_every_door(cli, tmp_path):
    p = tmp_path / "wide.mission"
    p.write_text(TWO_ROOMS.replace("robot radius: 0.3", "robot radius: 0.7"))
    status, _, err = cli("simulate", str(p))
    assert status == 2 and "unreachable" in err and "narrower than the robot" in err


def test_failed_run_exits_1_and_says_why(cli, scenario_file):
    """A run that does not carry the mission out (here: the time limit)
    exits 1, with the verdict in the text and in --json."""
    import json

    status, out, _ = cli("simulate", scenario_file, "--max-time", "3")
    assert status == 1 and "Result: FAILED (time limit 3 s reached on the way to" in out
    status, out, _ = cli("simulate", scenario_file, "--max-time", "3", "--json")
    d = json.loads(out)
    assert status == 1 and d["success"] is False and d["stop_reason"].startswith("time limit")
    status, out, _ = cli("simulate", scenario_file, "--people", "2", "--json")
    d = json.loads(out)
    assert status == 0 and d["success"] is True
    for key in (
        "collisions_robot_at_fault",
        "collisions_other_at_fault",
        "time_ratio",
        "time_empty",
        "intrusions",
        "intrusion_time",
        "stalls",
        "recoveries",
        "keepout_entries",
        "distance_ratio",
        "min_clearance_agents",
    ):
        assert key in d, key
    assert d["time_empty"] > 0 and d["time_ratio"] >= 0.99


@pytest.mark.parametrize(
    ("toml", "message"),
    [
        ('replan = "no"', "replan: expected true or false (got 'no')"),
        ("num_rays = 100000000", "num_rays: must be <= 3600"),
        ('people_model = "zombies"', "people_model: expected one of social-force, walkers"),
        ('recoveries = ["wait", "dance"]', "recoveries: unknown recovery 'dance'"),
        ("inattentive = 1.5", "inattentive: must be <= 1"),
        ('routes = "x"', "routes: expected a list of routes"),
        ("max_time = 1e6\ndt = 0.001", "steps (at most 2,000,000)"),
        ("[simulation.unavailable]\nZZ = 0", "unavailable[ZZ]: unknown site 'ZZ'"),
    ],
)
def test_config_file_values_are_type_checked_and_bounded(
    cli, scenario_file, tmp_path, toml, message
):
    bad = tmp_path / "bad.toml"
    bad.write_text("[simulation]\n" + toml + "\n")
    status, out, err = cli("simulate", scenario_file, "--config", bad)
    assert status == 2 and out == "", err
    assert message in err and "Traceback" not in err
    assert "bad.toml" in err


def test_config_file_that_is_not_text_exits_2(cli, scenario_file, tmp_path):
    bad = tmp_path / "bin.toml"
    bad.write_bytes(b"\xff\xfe\x00binary")
    status, _, err = cli("simulate", scenario_file, "--config", bad)
    assert status == 2 and "bin.toml" in err and "not UTF-8" in err


def test_ctrl_c_prints_the_metrics_so_far_and_exits_130(scenario_file, tmp_path):
    """One SIGINT during the run: the metrics so far are printed (stop
    reason "interrupted (Ctrl-C)") and the exit status is 130."""
    import os
    import signal
    import subprocess
    import sys
    import time

    env = dict(os.environ, MISSIONPLAN_CACHE_DIR=str(tmp_path / "c"))
    # A crawling robot and a time limit of 10^6 steps: the run lasts minutes
    # unless interrupted (the default limit, 5,774 s here, took only 4 s).
    cmd = [
        sys.executable,
        "-m",
        "missionplan",
        "simulate",
        scenario_file,
        "--people",
        "2",
        "--max-speed",
        "0.01",
        "--max-time",
        "100000",
        "--log",
        str(tmp_path / "run.csv"),
    ]
    with subprocess.Popen(
        cmd, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, env=env
    ) as proc:
        time.sleep(4.0)
        proc.send_signal(signal.SIGINT)
        try:
            out, err = proc.communicate(timeout=60)
        except subprocess.TimeoutExpired:
            proc.kill()
            out, err = proc.communicate()
            raise AssertionError(f"still running 60 s after Ctrl-C: {out} {err}") from None
    assert proc.returncode == 130, (out, err)
    assert "Result: FAILED (interrupted (Ctrl-C))" in out
    assert "Traceback" not in err


def test_long_runs_show_progress(tmp_path):
    """simulate(progress=...) reports the simulated time as the run goes;
    the command line draws it on a terminal's stderr."""
    import io

    from missionplan.cli.simulate import SimProgressLine

    seen = []
    cache = RoadmapCache(tmp_path / "c")
    simulate(
        two_rooms(),
        SimConfig(people=1),
        cache=cache,
        baseline=False,
        progress=lambda t, limit, done, planned: seen.append((t, limit, done, planned)),
    )
    assert len(seen) >= 2 and [s[0] for s in seen] == sorted(s[0] for s in seen)
    assert all(s[3] == 2 and 0 <= s[2] <= 2 for s in seen)
    out = io.StringIO()
    line = SimProgressLine(out, force=True)
    line.start -= 5.0  # as if the run had taken 5 s
    line(120.0, 546.0, 2, 5)
    line.clear()
    assert "simulating: 120 of at most 546 s, 2/5 sites done" in out.getvalue()

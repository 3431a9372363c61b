"""Small consistency fixes of issue 15 (with issue 14's columns in the
messages): errors name the file they come from
and the flag the user gave, list flags do not fall back to defaults
silently, and numbers are read as YAML 1.2 and scenarios write them."""

from __future__ import annotations

import pytest
from conftest import SPEC_EXAMPLE
from prop_support import CLIS, run_cli, write_problem

from missionplan.scenario import parse_scenario


@pytest.mark.parametrize(
    ("change", "task"),
    [
        ({"mission": "A1 & !A1 ; R1"}, "column 1: task 1 (A1 & !A1)"),
        ({"mission": "A1 ; R1", "avoid": ["A1"]}, "column 1: task 1 (A1)"),
    ],
    ids=["contradiction", "avoided-but-required"],
)
def test_unsatisfiable_tasks_name_the_file(tmp_path, change, task):
    path = write_problem(tmp_path / "p.json", {**SPEC_EXAMPLE, **change})
    for name in CLIS:
        r = run_cli(name, "solve", path)
        assert r.returncode == 2
        assert f"{path}: mission: {task} is unsatisfiable" in r.stderr, (name, r.stderr)


@pytest.mark.parametrize(
    ("flags", "message"),
    [
        (["--instances", ""], "--instances: the list is empty"),
        (["--budgets", ","], "--budgets: the list is empty"),
        (["--budgets", "1,,2"], "--budgets: an empty item"),
        (["--budgets", "-1"], "--budgets: each budget must be a positive"),
        (["--peers", "nosuch"], "--peers: unknown peer 'nosuch'"),
        (["--seeds", "1000000000"], "--seeds: must be between 1 and 1000"),
        (["--workers", "1000000"], "--workers: must be between 1 and 1024"),
    ],
)
def test_bench_list_flags_are_checked_before_the_run(cli, tmp_path, flags, message):
    status, _out, err = cli("bench", "public", "--out", tmp_path / "out", *flags)
    assert status == 2
    assert message in err
    assert not (tmp_path / "out").exists()


def test_bench_dask_without_dask_is_a_clear_error(cli, tmp_path):
    import importlib.util

    if importlib.util.find_spec("distributed") is not None:
        pytest.skip("dask.distributed is installed")
    status, _, err = cli(
        "bench", "convergence", "--out", tmp_path / "o", "--dask-scheduler", "tcp://x:1"
    )
    assert status == 2
    assert "--dask-scheduler: needs dask.distributed: pip install 'missionplan[bench]'" in err


def test_scenario_numbers_in_exponent_form():
    text = "bounds: 0 0 1E1 8\nrobot radius: 2.5e-1\nstart: 1 .1e1\nsite A: 3 6e0\nmission: A\n"
    sc = parse_scenario(text, "s.mission")
    assert sc.bounds == (0.0, 0.0, 10.0, 8.0)
    assert sc.robot_radius == 0.25
    assert tuple(sc.start) == (1.0, 1.0)
    assert sc.sites[0].point == (3.0, 6.0)

"""The ``missionplan`` command line: output, --json, exit status 2 with one
clean message for every bad input, verify, and Ctrl-C."""

from __future__ import annotations

import json
import signal
import subprocess
import sys
import time

import pytest
from conftest import SPEC_EXAMPLE, grid_problem, run_subprocess

import missionplan as mp


def test_solve_prints_readable_report(cli, spec_file):
    status, out, err = cli("solve", spec_file, "--solver", "exact")
    assert status == 0
    assert "A2" in out and "R1" in out and "4.5" in out and "total" in out
    assert "Optimal: yes" in out
    assert err == ""


def test_solve_json_alone_on_stdout(cli, spec_file):
    status, out, _err = cli("solve", spec_file, "--json", "--seed", "4", "--generations", "10")
    assert status == 0
    d = json.loads(out)
    assert list(d)[:9] == [
        "schema",
        "valid",
        "cost",
        "plan",
        "solver",
        "optimal",
        "seed",
        "time_s",
        "evaluations",
    ]
    assert d["plan"] == ["A2", "R1"] and d["cost"] == 4.5 and d["seed"] == 4
    assert d["generations"] == 10


def test_cli_and_api_give_the_same_plan(cli, write_json):
    path = write_json(grid_problem(10))
    p = mp.Problem.from_json(path)
    for args, kwargs in [
        (["--seed", "3", "--generations", "25"], {"seed": 3, "generations": 25}),
        (
            ["--seed", "9", "--preset", "paper", "--generations", "5"],
            {"seed": 9, "preset": "paper", "generations": 5},
        ),
        (
            ["--seed", "2", "--population", "20", "--generations", "8", "--genome-length", "12"],
            {"seed": 2, "population": 20, "generations": 8, "genome_length": 12},
        ),
    ]:
        status, out, _ = cli("solve", path, "--json", *args)
        assert status == 0
        d = json.loads(out)
        r = mp.solve(p, **kwargs)
        assert (d["plan"], d["cost"], d["evaluations"]) == (r.plan, r.cost, r.evaluations)


def test_warnings_go_to_stderr(cli, write_json):
    d = dict(SPEC_EXAMPLE, mission="<>A1 & <>A2 | <>R1")
    status, out, err = cli("solve", write_json(d), "--json")
    assert status == 0
    json.loads(out)
    assert "missionplan: warning:" in err and "parenthes" in err


@pytest.mark.parametrize(
    ("flags", "must_name"),
    [
        (["--seed", "-1"], "--seed"),
        (["--seed", "x"], "--seed"),
        (["--time-limit", "0"], "--time-limit"),
        (["--time-limit", "-2"], "--time-limit"),
        (["--population", "0"], "--population"),
        (["--generations", "-1"], "--generations"),
        (["--no-improvement", "0"], "--no-improvement"),
        (["--max-states", "0"], "--max-states"),
        (["--genome-length", "-5"], "--genome-length"),
        (["--solver", "dfs"], "--solver"),
        (["--preset", "fast"], "--preset"),
        (["--bogus"], "--bogus"),
    ],
)
def test_bad_flags_exit_2(cli, spec_file, flags, must_name):
    status, out, err = cli("solve", spec_file, *flags)
    assert status == 2
    assert out == ""
    assert "missionplan: error:" in err and must_name in err
    assert "Traceback" not in err


def _bad_files(tmp_path):
    def w(name, content):
        p = tmp_path / name
        if isinstance(content, bytes):
            p.write_bytes(content)
        else:
            p.write_text(content if isinstance(content, str) else json.dumps(content))
        return str(p)

    neg = json.loads(json.dumps(SPEC_EXAMPLE))
    neg["costs"][2][1] = -1
    return [
        (str(tmp_path / "missing.json"), "cannot open file"),
        (str(tmp_path), "is a directory"),
        (w("syntax.json", '{"schema": "missionplan.problem/1",\n "sites": [,]}'), "line 2, column"),
        (w("neg.json", neg), "costs[2][1]"),
        (w("type.json", dict(SPEC_EXAMPLE, start_costs=[1, "2", 3])), "start_costs[1]"),
        (w("key.json", dict(SPEC_EXAMPLE, start_cost=1)), "start_cost"),
        (w("site.json", dict(SPEC_EXAMPLE, mission="<>A1 ; <>R9")), "R9"),
        (w("unsat.json", dict(SPEC_EXAMPLE, mission="<>A1 ; <>A2 & !<>A2")), "task 2"),
        (w("avoid.json", dict(SPEC_EXAMPLE, mission="<>A1", avoid=["A1"])), "task 1"),
        (w("utf.json", b'{"schema": "\xff"}'), "UTF-8"),
    ]


def test_bad_files_exit_2(cli, tmp_path):
    for path, must_contain in _bad_files(tmp_path):
        status, out, err = cli("solve", path)
        assert status == 2, (path, err)
        assert err.startswith("missionplan: error: "), err
        assert must_contain in err, (must_contain, err)
        assert "Traceback" not in err and out == ""


def test_verify_command(cli, spec_file):
    status, out, _err = cli("verify", spec_file, "A1", "A2", "R1", "A1")
    assert status == 0 and "Valid: yes" in out and "cost 7.5" in out
    status, out, _ = cli("verify", spec_file, "A1", "--json")
    d = json.loads(out)
    assert d == {
        "valid": False,
        "cost": None,
        "tasks_completed": 1,
        "completion": [1, None],
        "plan": ["A1"],
    }
    status, out, _ = cli("verify", spec_file, "A2", "R1", "R1", "--json")
    assert json.loads(out)["plan"] == ["A2", "R1"]


def test_verify_unknown_site_exits_2(cli, spec_file):
    status, out, err = cli("verify", spec_file, "A1", "Q7")
    assert status == 2 and "SITE 2" in err and "Q7" in err and out == ""
    status, _, err = cli("verify", spec_file)
    assert status == 2 and "missionplan: error:" in err


def test_console_script_runs_as_a_process(spec_file):
    proc = run_subprocess("solve", spec_file, "--json", "--solver", "exact")
    assert proc.returncode == 0, proc.stderr
    assert json.loads(proc.stdout)["plan"] == ["A2", "R1"]
    proc = run_subprocess("solve", spec_file, "--seed", "-1")
    assert proc.returncode == 2 and "Traceback" not in proc.stderr
    assert "missionplan: error: --seed" in proc.stderr


@pytest.mark.skipif(sys.platform == "win32", reason="POSIX signals")
def test_ctrl_c_prints_best_plan_so_far(write_json):
    path = write_json(grid_problem(14))
    # The child says "ready" once missionplan is imported (an editable
    # install may rebuild first), then solves; Ctrl-C comes during the solve.
    child = (
        "import sys, missionplan\n"
        "from missionplan.cli.main import main\n"
        "print('ready', file=sys.stderr, flush=True)\n"
        "sys.exit(main(sys.argv[1:]))\n"
    )
    proc = subprocess.Popen(
        [
            sys.executable,
            "-c",
            child,
            "solve",
            path,
            "--json",
            "--solver",
            "ga",
            "--time-limit",
            "60",
        ],
        stdout=subprocess.PIPE,
        stderr=subprocess.PIPE,
        text=True,
    )
    try:
        assert proc.stderr.readline().strip() == "ready"
        time.sleep(1.0)
        proc.send_signal(signal.SIGINT)
        start = time.monotonic()
        out, err = proc.communicate(timeout=60)
        assert time.monotonic() - start < 10  # stops promptly, not at the time limit
    finally:
        proc.kill()
    assert proc.returncode == 130, err  # interrupted, after printing the best plan
    d = json.loads(out)
    assert d["interrupted"] is True
    assert d["stop_reason"] == "interrupted (Ctrl-C)"
    assert d["valid"] is True and len(d["plan"]) >= 14
    assert "interrupted" in err and "Traceback" not in err


def test_progress_line_updates_one_line_and_clears():
    import io

    from missionplan.cli.progress import ProgressLine

    stream = io.StringIO()
    line = ProgressLine("ga", stream=stream, force=True)
    p = mp.Problem.from_dict(grid_problem(8))
    mp.solve(p, generations=5, progress=line)
    line.clear()
    text = stream.getvalue()
    assert text.startswith("\rgeneration ") and "best " in text and "valid " in text
    assert "elapsed " in text and "\n" not in text
    assert text.endswith("\r\033[K")
    assert not ProgressLine("ga", stream=io.StringIO()).enabled  # not a terminal

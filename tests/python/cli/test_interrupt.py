"""Ctrl-C (issue 15): one SIGINT prints the best plan so far and exits with
status 130, the same from both command lines and with the same stop
reason; a second SIGINT within a second (``timeout -s INT`` may send two)
does not lose the first's output."""

from __future__ import annotations

import json
import os
import signal
import subprocess
import sys
import time

import pytest
from conftest import grid_problem
from prop_support import CLIS, command, write_problem

# The Python command line, started so that it says "ready" on stderr once
# missionplan is imported (an editable install may rebuild first): a SIGINT
# before that would only test Python's start-up.
CHILD = (
    "import sys, missionplan\n"
    "from missionplan.cli.main import main\n"
    "print('ready', file=sys.stderr, flush=True)\n"
    "sys.exit(main(sys.argv[1:]))\n"
)


def start(name: str, *args: str) -> subprocess.Popen:
    env = {**os.environ, "SKBUILD_EDITABLE_VERBOSE": "0"}
    argv = [sys.executable, "-c", CHILD] if name == "missionplan" else [command(name)]
    proc = subprocess.Popen(
        [*argv, *map(str, args)], stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, env=env
    )
    if name == "missionplan":
        assert proc.stderr.readline().strip() == "ready"
    return proc


def wait_until_solving(proc: subprocess.Popen, seconds: float = 1.0) -> None:
    time.sleep(seconds)
    assert proc.poll() is None, proc.communicate()


@pytest.mark.parametrize("signals", [1, 2], ids=["one-sigint", "two-sigints"])
@pytest.mark.parametrize("name", CLIS)
def test_sigint_prints_the_best_plan_and_exits_130(tmp_path, name, signals):
    path = write_problem(tmp_path / "p.json", grid_problem(14))
    proc = start(name, "solve", path, "--json", "--solver", "ga", "--time-limit", "60")
    try:
        wait_until_solving(proc)
        for _ in range(signals):
            proc.send_signal(signal.SIGINT)
            time.sleep(0.05)
        out, err = proc.communicate(timeout=30)
    finally:
        proc.kill()
    assert proc.returncode == 130, err
    d = json.loads(out)
    assert d["interrupted"] is True and d["valid"] is True
    assert d["stop_reason"] == "interrupted (Ctrl-C)"
    assert "Traceback" not in err


def test_plan_sigint_prints_the_best_plan_and_exits_130(tmp_path):
    from planning_worlds import write

    path = write(tmp_path)
    proc = start(
        "missionplan",
        "plan",
        path,
        "--json",
        "--solver",
        "ga",
        "--time-limit",
        "60",
        "--cache-dir",
        tmp_path / "cache",
    )
    try:
        wait_until_solving(proc, 2.0)  # the roadmap and costs take about 0.2 s
        proc.send_signal(signal.SIGINT)
        out, err = proc.communicate(timeout=30)
    finally:
        proc.kill()
    assert proc.returncode == 130, err
    d = json.loads(out)
    assert d["interrupted"] is True and d["stop_reason"] == "interrupted (Ctrl-C)"
    assert d["legs"] and "Traceback" not in err

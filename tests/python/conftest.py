"""Shared fixtures for the Python tests."""

from __future__ import annotations

import json
import os
import subprocess
import sys
from pathlib import Path

import pytest

# Under an editable install (scikit-build-core, editable.rebuild), importing
# missionplan may rebuild the extension and print the build log on stdout.
# Keep it quiet in this process and in the command lines the tests start, so
# their stdout is only what the command printed.
os.environ.setdefault("SKBUILD_EDITABLE_VERBOSE", "0")

import missionplan

DATA = Path(__file__).resolve().parent.parent / "data"

# The spec's example: (A1 or A2) then R1; the optimum is A2, R1 at cost 4.5.
SPEC_EXAMPLE = {
    "schema": "missionplan.problem/1",
    "sites": ["A1", "A2", "R1"],
    "start_costs": [4.0, 2.5, 7.0],
    "costs": [[0, 1.5, 3], [1.5, 0, 2], [3, 2, 0]],
    "mission": "(<>A1 | <>A2) ; <>R1",
    "avoid": [],
}


def grid_problem(n: int = 12, mission: str | None = None) -> dict:
    """n sites on a line with Euclidean costs; by default visit them all in
    any order, which keeps the GA busy for many generations."""
    sites = [f"S{i}" for i in range(n)]
    coords = [[float((i * 7) % n), float((i * 3) % 5)] for i in range(n)]
    return {
        "schema": "missionplan.problem/1",
        "sites": sites,
        "start": [0.0, 0.0],
        "coordinates": coords,
        "mission": mission or " & ".join(f"<>{s}" for s in sites),
    }


@pytest.fixture
def spec_dict() -> dict:
    return json.loads(json.dumps(SPEC_EXAMPLE))


@pytest.fixture
def spec_problem() -> missionplan.Problem:
    return missionplan.Problem.from_dict(SPEC_EXAMPLE)


@pytest.fixture
def write_json(tmp_path):
    """write_json(obj_or_text, name="problem.json") -> path (str)."""

    def write(content, name: str = "problem.json") -> str:
        path = tmp_path / name
        text = content if isinstance(content, str) else json.dumps(content, indent=2)
        path.write_text(text, encoding="utf-8")
        return str(path)

    return write


@pytest.fixture
def spec_file(write_json) -> str:
    return write_json(SPEC_EXAMPLE)


@pytest.fixture
def cli(capsys):
    """Runs ``missionplan`` in this process: cli(*args) -> (status, stdout, stderr)."""
    from missionplan.cli.main import main

    def run(*args: str):
        try:
            status = main([str(a) for a in args])
        except SystemExit as e:  # argparse
            status = e.code if isinstance(e.code, int) else 1
        out, err = capsys.readouterr()
        return status, out, err

    return run


def run_subprocess(*args: str, timeout: float = 300, **kwargs) -> subprocess.CompletedProcess:
    """``python -m missionplan ARGS`` in a child process."""
    return subprocess.run(
        [sys.executable, "-m", "missionplan", *map(str, args)],
        capture_output=True,
        text=True,
        timeout=timeout,
        **kwargs,
    )

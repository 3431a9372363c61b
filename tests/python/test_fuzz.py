"""Every input surface under hostile values (issue 15): problem JSON and its
raw text, the solve flags of both command lines, the Python API's keyword
arguments, map YAML and images, scenario files, simulation settings files,
and every flag of plan, export, simulate, generate and verify (read from the
command line's own parser, with hostile output paths too). Each surface runs as hypothesis
property tests in a child process with a 2 GB address-space limit and a
time limit (fuzz_child.py): every case works or is refused with exit
status 2 / InputError, never exit 1, a traceback or unbounded memory."""

from __future__ import annotations

import os
import resource
import subprocess
import sys
from pathlib import Path

import pytest
from prop_support import command

CHILD = Path(__file__).with_name("fuzz_child.py")
LIMIT = 2 << 30  # bytes of address space


def _cap() -> None:
    resource.setrlimit(resource.RLIMIT_AS, (LIMIT, LIMIT))


@pytest.mark.parametrize(
    ("surface", "examples"),
    [
        ("problem_json", 40),
        ("json_text", 40),
        ("solve_flags", 40),
        ("api_kwargs", 60),
        ("map_yaml", 60),
        ("scenario_text", 60),
        ("sim_toml", 80),
        ("simulate_flags", 40),
        ("map_image", 60),
        ("every_flag", 60),
    ],
)
def test_surface(surface, examples):
    env = {
        **os.environ,
        "SKBUILD_EDITABLE_VERBOSE": "0",
        "MISSIONPLAN_CLI": os.environ.get("MISSIONPLAN_CLI") or command("missionplan-cli"),
    }
    r = subprocess.run(
        [sys.executable, str(CHILD), surface, str(examples)],
        capture_output=True,
        text=True,
        timeout=300,
        env=env,
        preexec_fn=_cap,
    )
    assert r.returncode == 0, (r.stdout + r.stderr)[-4000:]
    assert f"ok {surface}" in r.stdout

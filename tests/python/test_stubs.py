"""The hand-written stubs of the compiled core (python/missionplan/_core.pyi,
shipped with py.typed) match the module: every class, function, method and
property, with its parameters, checked by mypy's stubtest."""

from __future__ import annotations

import importlib.util
import os
import subprocess
import sys
from pathlib import Path

import pytest

HERE = Path(__file__).parent


@pytest.mark.skipif(
    importlib.util.find_spec("mypy") is None,
    reason="mypy not installed (pip install mypy; scripts/dev.sh installs it)",
)
def test_core_stubs_match_the_module(tmp_path):
    env = dict(os.environ, SKBUILD_EDITABLE_VERBOSE="0")
    (tmp_path / "mypy.ini").write_text("[mypy]\n")  # not the project's settings
    proc = subprocess.run(
        [
            sys.executable,
            "-m",
            "mypy.stubtest",
            "missionplan._core",
            "--allowlist",
            str(HERE / "stubtest_allowlist.txt"),
            "--mypy-config-file",
            str(tmp_path / "mypy.ini"),
        ],
        cwd=tmp_path,
        env=env,
        capture_output=True,
        text=True,
        timeout=600,
    )
    assert proc.returncode == 0, proc.stdout + proc.stderr

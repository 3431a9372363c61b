"""Build the C++ benchmark programs (benchmarks/cpp) for the scripts in this
folder: CMake, Release, in a build directory of their own, with the tests and
the Python module off and the benchmarks on; Ninja when it is there (on PATH
or in .venv/bin) and the directory is new.

    from cpp_programs import build_programs, find_tool
    programs = build_programs(ROOT / "build/bench", ["bench_exact"])  # -> build/bench/benchmarks/cpp
"""

from __future__ import annotations

import shutil
import subprocess
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent


def find_tool(name: str) -> str:
    """A program on PATH, else in .venv/bin; exits with a message when neither has it."""
    found = shutil.which(name)
    if found:
        return found
    venv = ROOT / ".venv" / "bin" / name
    if venv.exists():
        return str(venv)
    sys.exit(f"error: {name} not found on PATH or in .venv/bin")


def programs_dir(build_dir: Path) -> Path:
    """Where a build directory holds the benchmark programs."""
    return build_dir / "benchmarks" / "cpp"


def build_programs(build_dir: Path, targets: list[str], jobs: int = 1, echo: bool = False) -> Path:
    """Configures `build_dir` and builds `targets` with `jobs` jobs; returns
    the directory of the programs. With `echo`, prints each command first."""
    cmake = find_tool("cmake")
    configure = [
        cmake,
        "-S",
        str(ROOT),
        "-B",
        str(build_dir),
        "-DCMAKE_BUILD_TYPE=Release",
        "-DMISSIONPLAN_BUILD_PYTHON=OFF",
        "-DMISSIONPLAN_BUILD_TESTS=OFF",
        "-DMISSIONPLAN_BUILD_BENCHMARKS=ON",
    ]
    if not (build_dir / "CMakeCache.txt").exists():
        ninja = shutil.which("ninja") or str(ROOT / ".venv" / "bin" / "ninja")
        if Path(ninja).exists():
            configure[1:1] = ["-G", "Ninja", f"-DCMAKE_MAKE_PROGRAM={ninja}"]
    build = [cmake, "--build", str(build_dir), "-j", str(jobs), "--target", *targets]
    for cmd in (configure, build):
        if echo:
            print("+", " ".join(cmd), flush=True)
        subprocess.run(cmd, check=True, stdout=subprocess.DEVNULL if cmd is configure else None)
    return programs_dir(build_dir)

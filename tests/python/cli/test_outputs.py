"""Output paths (issue 15): checked before the run, never an input, never
twice, a known picture format, written to a temporary file and renamed, and
a failed write (``/dev/full``) is exit status 2 from both command lines."""

from __future__ import annotations

import os
import subprocess
from pathlib import Path

import pytest
from conftest import SPEC_EXAMPLE
from planning_worlds import write
from prop_support import CLIS, EXAMPLES, command, write_problem

from missionplan.cli.outputs import (
    Output,
    OutputError,
    check_outputs,
    replace_atomically,
    write_text,
)

HAS_DEV_FULL = os.path.exists("/dev/full")


@pytest.fixture
def scen(tmp_path) -> str:
    return write(tmp_path)


def no_temp_files(directory: Path) -> bool:
    return not [p for p in directory.iterdir() if ".tmp" in p.name]


@pytest.mark.parametrize(
    ("args", "message"),
    [
        (["export", "{s}", "-o", "{s}"], "--output: {s} is an input file of this command"),
        (["simulate", "{s}", "--log", "{s}"], "--log: {s} is an input file of this command"),
        (
            ["plan", "{s}", "--plot", "{d}/x.xyz"],
            "--plot: expected a file name ending in",
        ),
        (["plan", "{s}", "--plot", "{d}"], "--plot: {d} is a directory; give a file name"),
        (["simulate", "{s}", "--animate", "{d}"], "--animate: {d} is a directory"),
        (
            ["simulate", "{s}", "--animate", "{d}/a.xyz"],
            "--animate: expected a .gif file name",
        ),
        (
            ["simulate", "{s}", "--plot", "{d}/a.png", "--log", "{d}/a.png"],
            "--log: {d}/a.png is also the output of --plot",
        ),
        (
            ["plan", "{s}", "--plot", "{d}/no/such/dir/a.png"],
            "cannot write {d}/no/such/dir/a.png: the folder {d}/no/such/dir does not exist",
        ),
        (["generate", "--sites", "3", "-o", "{d}"], "-o: {d} is a directory"),
    ],
)
def test_bad_output_paths_exit_2_before_the_run(cli, tmp_path, scen, args, message):
    before = Path(scen).read_bytes()
    fill = {"s": scen, "d": str(tmp_path)}
    argv = [a.format(**fill) for a in args]
    if args[0] != "generate":
        argv += ["--cache-dir", str(tmp_path / "cache")]
    status, out, err = cli(*argv)
    assert status == 2, err
    assert message.format(**fill) in err
    assert out == ""
    assert Path(scen).read_bytes() == before
    assert not (tmp_path / "cache").exists()  # no roadmap was built


def test_an_input_map_is_not_an_output(cli, tmp_path):
    text = (EXAMPLES / "office_mission7.mission").read_text()
    text = text.replace("map: maps/", f"map: {EXAMPLES / 'maps'}/")
    path = tmp_path / "s.mission"
    path.write_text(text)
    image = EXAMPLES / "maps" / "office.pgm"
    status, _, err = cli("simulate", path, "--log", image, "--no-cache")
    assert status == 2
    assert f"--log: {image} is an input file of this command" in err


def test_plot_is_written_whole_and_replaces_the_old_file(cli, tmp_path, scen):
    picture = tmp_path / "plan.png"
    picture.write_bytes(b"old")
    status, out, err = cli("plan", scen, "--plot", picture, "--no-cache")
    assert status == 0, err
    assert picture.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    assert f"Picture: {picture}" in out
    assert no_temp_files(tmp_path)


@pytest.mark.skipif(not HAS_DEV_FULL, reason="needs /dev/full")
@pytest.mark.parametrize("name", CLIS)
def test_a_full_stdout_exits_2(tmp_path, name):
    path = write_problem(tmp_path / "p.json", SPEC_EXAMPLE)
    env = {**os.environ, "SKBUILD_EDITABLE_VERBOSE": "0"}
    with open("/dev/full", "w") as full:
        r = subprocess.run(
            [command(name), "solve", str(path), "--json"],
            stdout=full,
            stderr=subprocess.PIPE,
            text=True,
            timeout=60,
            env=env,
        )
    assert r.returncode == 2, r.stderr
    assert "stdout: cannot write the output: No space left on device" in r.stderr
    assert "Traceback" not in r.stderr and "Exception ignored" not in r.stderr


@pytest.mark.skipif(not HAS_DEV_FULL, reason="needs /dev/full")
def test_a_full_output_file_exits_2(cli, tmp_path):
    status, _, err = cli("generate", "--sites", "3", "-o", "/dev/full")
    assert status == 2
    assert "-o: cannot write /dev/full: No space left on device" in err


def test_a_failed_write_leaves_the_old_file(tmp_path):
    target = tmp_path / "out.json"
    target.write_text("old")
    with pytest.raises(RuntimeError), replace_atomically(target) as tmp:
        Path(tmp).write_text("half")
        raise RuntimeError("the writer failed")
    assert target.read_text() == "old"
    assert no_temp_files(tmp_path)
    write_text(target, "new")
    assert target.read_text() == "new"
    assert no_temp_files(tmp_path)


def test_check_outputs_accepts_good_paths_and_devices(tmp_path):
    check_outputs(
        [
            Output("--plot", tmp_path / "a.PNG", (".png",)),
            Output("--log", tmp_path / "a.csv"),
            Output("--log2", os.devnull),
            Output("--log3", os.devnull),
            Output("-o", "-", stdout_ok=True),
        ],
        [tmp_path / "input.mission"],
    )
    with pytest.raises(OutputError, match="the file name is empty"):
        check_outputs([Output("-o", "")])
    read_only = tmp_path / "ro"
    read_only.mkdir()
    read_only.chmod(0o500)
    try:
        if not os.access(read_only, os.W_OK):  # not when running as root
            with pytest.raises(OutputError, match="is not writable"):
                check_outputs([Output("-o", read_only / "x.json")])
    finally:
        read_only.chmod(0o700)

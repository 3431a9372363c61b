"""The input limits (cpp/common/Limits.h, docs/limits.md): each is enforced
before the work starts, with a message naming the flag, field or file and
exit status 2 from both command lines; and what the limits allow runs in
bounded memory (checked under an address-space cap in a child process)."""

from __future__ import annotations

import json
import os
import re
import resource
import struct
import subprocess
import zlib
from pathlib import Path

import pytest
from conftest import SPEC_EXAMPLE
from prop_support import CLIS, ROOT, command, write_problem

import missionplan as mp
from missionplan import InputError, _core
from missionplan.maps import MapError, load_map

LIMITS = _core.limits
MiB = 1 << 20


def run_capped(name: str, *args: str, memory_mb: int = 1024, timeout: float = 60):
    """Runs a command line under an address-space limit (RLIMIT_AS)."""

    def cap() -> None:
        resource.setrlimit(resource.RLIMIT_AS, (memory_mb * MiB, memory_mb * MiB))

    env = {**os.environ, "SKBUILD_EDITABLE_VERBOSE": "0"}
    return subprocess.run(
        [command(name), *map(str, args)],
        capture_output=True,
        text=True,
        timeout=timeout,
        env=env,
        preexec_fn=cap,
    )


def problem_with(tmp_path: Path, mission: str, name: str = "p.json") -> Path:
    return write_problem(tmp_path / name, {**SPEC_EXAMPLE, "mission": mission})


# -- the formula ----------------------------------------------------------------


@pytest.mark.parametrize("op", ["|", "&"])
@pytest.mark.parametrize("name", CLIS)
def test_long_chain_compiles_in_bounded_memory(tmp_path, name, op):
    # Issue 15: 200,000 operands (1 MB, under the text limit) took 24 GB.
    mission = f" {op} ".join(["A1", "A2"] * 100_000) + " ; R1"
    assert len(mission) < LIMITS["mission_bytes"]
    path = problem_with(tmp_path, mission)
    r = run_capped(name, "solve", path, "--json", memory_mb=1024)
    assert r.returncode == 0, r.stderr[-2000:]
    result = json.loads(r.stdout)
    assert result["valid"] is True
    assert result["plan"][-1] == "R1"


def test_mission_text_over_the_limit_exits_2(tmp_path):
    path = problem_with(tmp_path, " | ".join(["A1"] * 300_000))
    for name in CLIS:
        r = run_capped(name, "solve", path)
        assert r.returncode == 2, (name, r.stderr)
        assert "mission text is too long" in r.stderr
        assert f"the limit is {LIMITS['mission_bytes']}" in r.stderr


# -- solver settings --------------------------------------------------------------


@pytest.mark.parametrize(
    ("flags", "message"),
    [
        (["--population", "1000000000"], "--population: must be at most 100000"),
        (["--genome-length", "1000000000"], "--genome-length: must be at most 100000"),
        (
            ["--population", "100000", "--genome-length", "1000"],
            "--genome-length: population x genome",
        ),
        (["--seed", str(2**65)], "--seed"),
        (["--seed", "-1"], "--seed"),
        (["--time-limit", "inf"], "--time-limit"),
        (["--time-limit", "nan"], "--time-limit"),
    ],
)
def test_solver_settings_over_the_limits_exit_2_from_both(tmp_path, flags, message):
    path = write_problem(tmp_path / "p.json", SPEC_EXAMPLE)
    for name in CLIS:
        r = run_capped(name, "solve", path, *flags, memory_mb=2048)
        assert r.returncode == 2, (name, flags, r.stderr)
        assert message in r.stderr, (name, r.stderr)
        assert "Traceback" not in r.stderr


def test_largest_seed_is_accepted_by_both(tmp_path):
    path = write_problem(tmp_path / "p.json", SPEC_EXAMPLE)
    plans = set()
    for name in CLIS:
        r = run_capped(
            name,
            "solve",
            path,
            "--seed",
            str(2**64 - 1),
            "--solver",
            "ga",
            "--generations",
            "3",
            "--json",
        )
        assert r.returncode == 0, r.stderr
        assert json.loads(r.stdout)["seed"] == 2**64 - 1
        plans.add(tuple(json.loads(r.stdout)["plan"]))
    assert len(plans) == 1


def test_api_refuses_the_same_settings(spec_problem):
    with pytest.raises(InputError, match="population: must be at most 100000"):
        mp.solve(spec_problem, population=10**9)
    with pytest.raises(InputError, match="genome_length: must be at most 100000"):
        mp.solve(spec_problem, genome_length=10**9)
    with pytest.raises(InputError, match="population x genome length"):
        mp.solve(spec_problem, population=LIMITS["population"], genome_length=1000)
    with pytest.raises(InputError, match="seed"):
        mp.solve(spec_problem, seed=2**64)


def test_too_many_sites_is_refused_before_the_cost_matrix():
    n = LIMITS["sites"] + 1
    with pytest.raises(InputError, match=f"too many sites \\({n}; the limit is {n - 1}\\)"):
        mp.Problem.from_dict(
            {
                "schema": "missionplan.problem/1",
                "sites": [f"S{i}" for i in range(n)],
                "start": [0, 0],
                "coordinates": [[i, 0] for i in range(n)],
                "mission": "S0",
            }
        )


# -- JSON -------------------------------------------------------------------------


@pytest.mark.parametrize(
    ("text", "message"),
    [
        ('{"x-a": ' + "[" * 100_000 + "]" * 100_000 + "}", "JSON nested deeper than 64 levels"),
        ('{"x-a": ' + "[" * 64 + "]" * 64 + "}", "JSON nested deeper than 64 levels"),
        (json.dumps(SPEC_EXAMPLE)[:-1] + ', "mission": "A1"}', 'duplicate key "mission"'),
    ],
    ids=["deep", "65-levels", "duplicate-key"],
)
def test_json_limits_are_the_same_in_both_readers(tmp_path, text, message):
    path = tmp_path / "p.json"
    path.write_text(text, encoding="utf-8")
    errors = []
    for name in CLIS:
        r = run_capped(name, "solve", path)
        assert r.returncode == 2, (name, r.stderr)
        assert message in r.stderr
        errors.append(r.stderr.split("error: ", 1)[1])
    assert errors[0] == errors[1]
    with pytest.raises(InputError, match=re.escape(message)):
        mp.Problem.from_json(path)


def test_json_at_the_depth_limit_loads(tmp_path):
    doc = {**SPEC_EXAMPLE, "x-deep": json.loads("[" * 63 + "]" * 63)}
    path = write_problem(tmp_path / "p.json", doc)
    assert mp.Problem.from_json(path).sites == SPEC_EXAMPLE["sites"]


# -- maps -------------------------------------------------------------------------


def png_header_only(width: int, height: int) -> bytes:
    """A PNG whose header claims width x height, with almost no pixel data."""

    def chunk(kind: bytes, data: bytes) -> bytes:
        crc = zlib.crc32(kind + data) & 0xFFFFFFFF
        return struct.pack(">I", len(data)) + kind + data + struct.pack(">I", crc)

    ihdr = struct.pack(">IIBBBBB", width, height, 8, 0, 0, 0, 0)
    return (
        b"\x89PNG\r\n\x1a\n"
        + chunk(b"IHDR", ihdr)
        + chunk(b"IDAT", zlib.compress(b"\0" * 16))
        + chunk(b"IEND", b"")
    )


@pytest.mark.parametrize(
    ("image", "data"),
    [
        ("huge.png", png_header_only(9000, 9000)),  # 81 Mpx: under Pillow's own bomb check
        ("bomb.png", png_header_only(20000, 20000)),
        ("bomb.pgm", b"P5\n100000 100000\n255\n" + b"\xfe" * 64),
    ],
)
def test_map_images_over_the_pixel_limit_are_refused_from_the_header(tmp_path, image, data):
    (tmp_path / image).write_bytes(data)
    yaml_path = tmp_path / "map.yaml"
    yaml_path.write_text(f"image: {image}\nresolution: 0.05\norigin: [0, 0, 0]\n")
    with pytest.raises(
        MapError, match=f"{image}: the image .*limit is|more than {LIMITS['map_pixels']}"
    ):
        load_map(yaml_path)
    scenario = tmp_path / "s.mission"
    scenario.write_text("map: map.yaml\nrobot radius: 0.3\nstart: 1 1\nsite A: 2 2\nmission: A\n")
    r = run_capped("missionplan", "plan", scenario, "--no-cache", memory_mb=1536)
    assert r.returncode == 2, r.stderr
    assert image in r.stderr and "pixels" in r.stderr
    assert "Traceback" not in r.stderr


def test_map_yaml_numbers_as_yaml_1_2_writes_them(tmp_path):
    office = ROOT / "examples" / "maps" / "office.pgm"
    yaml_path = tmp_path / "office.yaml"
    yaml_path.write_text(
        f"image: {office}\nresolution: 5e-2\norigin: [0, 0E0, 0e0]\n"
        "occupied_thresh: 6.5E-1\nfree_thresh: .196\n"
    )
    m = load_map(yaml_path)
    reference = load_map(ROOT / "examples" / "maps" / "office.yaml")
    assert m.resolution == 0.05
    assert m.origin == (0.0, 0.0)
    assert m.occupied_thresh == 0.65 and m.free_thresh == 0.196
    assert (m.cells == reference.cells).all()
    # A word is still not a number.
    yaml_path.write_text(f"image: {office}\nresolution: 5e\norigin: [0, 0, 0]\n")
    with pytest.raises(MapError, match="resolution.*expected a number"):
        load_map(yaml_path)


# -- generated problems and scenarios ----------------------------------------------


def test_generate_sites_over_the_limit_exits_2(cli):
    status, _, err = cli("generate", "--sites", "100000")
    assert status == 2
    assert f"--sites: must be at most {LIMITS['sites']}" in err


def test_generate_side_too_large_names_side(cli):
    status, _, err = cli("generate", "--sites", "3", "--side", "1e300")
    assert status == 2
    assert "--side" in err and "--coordinates" not in err


def test_scenario_milestones_over_the_limit_names_the_line(cli, tmp_path):
    text = (ROOT / "examples" / "office_mission7.mission").read_text()
    text = text.replace("milestones: 1500", "milestones: 100000000")
    text = text.replace("map: maps/", f"map: {ROOT / 'examples' / 'maps'}/")
    path = tmp_path / "s.mission"
    path.write_text(text)
    status, _, err = cli("plan", path, "--no-cache")
    assert status == 2
    line = next(i for i, t in enumerate(text.splitlines(), 1) if "milestones:" in t)
    assert f"s.mission:{line}:" in err
    assert f"milestones must be at most {LIMITS['milestones']}" in err


# -- the documented table --------------------------------------------------------


def test_docs_table_lists_every_limit_with_its_value():
    table = (ROOT / "docs" / "limits.md").read_text(encoding="utf-8")
    from missionplan.sim.config import LIMITS as SIM_LIMITS

    rows = dict(re.findall(r"^\| `(\w+)` \| ([0-9,^ -]+?) \|", table, re.MULTILINE))
    # The simulation's own table (the integer ones; the others carry units).
    sim = {k: v for k, v in SIM_LIMITS.items() if k in ("num_rays", "people", "robots", "routes")}
    assert set(rows) == set(LIMITS) | set(sim), set(rows) ^ (set(LIMITS) | set(sim))
    for key, value in sim.items():
        assert rows.pop(key).replace(",", "").strip() == str(value), key
    assert f"| steps | {SIM_LIMITS['steps']:,} |" in table
    for key, value in LIMITS.items():
        shown = rows[key].replace(",", "").strip()
        expected = "2^64 - 1" if key == "seed" else str(value)
        assert shown == expected, (key, rows[key], value)


def test_a_fragmented_map_is_refused_before_its_obstacles_are_built(tmp_path):
    # A checkerboard within the pixel limit: one obstacle block per occupied
    # pixel (about 700 bytes each in FCL); 1.1 million of them used to be built.
    import numpy as np
    from PIL import Image

    side = 2100
    a = np.full((side, side), 254, np.uint8)
    a[::2, ::2] = 0
    Image.fromarray(a).save(tmp_path / "ck.png")
    (tmp_path / "ck.yaml").write_text("image: ck.png\nresolution: 0.05\norigin: [0, 0, 0]\n")
    scenario = tmp_path / "ck.mission"
    scenario.write_text(
        "map: ck.yaml\nrobot radius: 0.01\nstart: 0.075 0.075\nsite A: 0.175 0.175\nmission: A\n"
    )
    r = run_capped("missionplan", "plan", scenario, "--no-cache", memory_mb=1024)
    assert r.returncode == 2, r.stderr
    assert "ck.mission:1:1:" in r.stderr
    assert "1102500 separate obstacle blocks" in r.stderr
    assert f"the limit is {LIMITS['obstacle_blocks']}" in r.stderr

"""The roadmap cache cannot lie (issue 15): a cached roadmap is used only
when its file carries the key it was asked for, its checksum matches, and
the roadmap fits the map (vertices free, edges collision-free and as long as
their ends are apart, the start and sites among its vertices). Anything else
is rebuilt with a notice, and the plan is the one a fresh roadmap gives."""

from __future__ import annotations

import hashlib
import json
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
from planning_worlds import TWO_ROOMS, scenario, write

from missionplan import _core
from missionplan.planning import RoadmapCache, ScenarioPlanner


@pytest.fixture(autouse=True)
def _cache_dir(tmp_path, monkeypatch):
    monkeypatch.setenv("MISSIONPLAN_CACHE_DIR", str(tmp_path / "default-cache"))


def fresh_cost(text: str = TWO_ROOMS) -> float:
    return ScenarioPlanner(scenario(text), cache=False).plan(seed=1, solver="exact").cost


def cached_file(cache: RoadmapCache) -> Path:
    files = list(cache.directory.glob("*.roadmap"))
    assert len(files) == 1, files
    return files[0]


def split(path: Path) -> tuple[list[bytes], bytes]:
    header, _, body = path.read_bytes().partition(b"\n")
    return header.split(b" "), body


def rewrite(path: Path, body: bytes, fix_checksum: bool) -> None:
    fields, _ = split(path)
    if fix_checksum:  # what a careful forger (or a buggy writer) would do
        fields[2] = hashlib.sha256(body).hexdigest().encode()
    path.write_bytes(b" ".join(fields) + b"\n" + body)


def shift_vertices(body: bytes, every: int = 7, dx: float = 8.0) -> bytes:
    lines = body.decode().split("\n")
    n = int(lines[1].split()[1])
    for i in range(0, n, every):
        x, y = lines[2 + i].split()
        lines[2 + i] = f"{float(x) + dx!r} {y}"
    return "\n".join(lines).encode()


def flip_bit(body: bytes) -> bytes:
    # The low bit of the first vertex's x coordinate's first digit ('1' <-> '0', ...).
    lines = body.split(b"\n")
    line = bytearray(lines[2])
    line[0] ^= 0x01
    lines[2] = bytes(line)
    return b"\n".join(lines)


def plan_with(cache: RoadmapCache, text: str = TWO_ROOMS):
    planner = ScenarioPlanner(scenario(text), cache=cache)
    return planner, planner.plan(seed=1, solver="exact")


@pytest.mark.parametrize(
    ("damage", "fix_checksum", "notice"),
    [
        (shift_vertices, False, "checksum does not match"),
        (shift_vertices, True, "does not fit the map"),
        (flip_bit, False, "checksum does not match"),
        (flip_bit, True, "does not fit the map"),
        (lambda b: b[: len(b) // 2], False, "checksum does not match"),
        (lambda b: b[: len(b) // 2], True, "cannot be parsed"),
        (lambda b: b"", True, "cannot be parsed"),
    ],
    ids=[
        "shift",
        "shift-resummed",
        "bit",
        "bit-resummed",
        "truncate",
        "truncate-resummed",
        "empty",
    ],
)
def test_damaged_cache_files_are_rebuilt_with_a_notice(tmp_path, damage, fix_checksum, notice):
    cache = RoadmapCache(tmp_path / "c")
    _, first = plan_with(cache)
    path = cached_file(cache)
    _, body = split(path)
    rewrite(path, damage(body), fix_checksum)
    planner, again = plan_with(cache)
    assert planner.roadmap_from_cache is False
    assert (cache.builds, cache.hits) == (2, 0)
    assert len(cache.notices) == 1 and notice in cache.notices[0], cache.notices
    assert str(path) in cache.notices[0]
    assert again.cost == pytest.approx(first.cost) == pytest.approx(fresh_cost())
    # The rebuilt file replaced the damaged one and is used from now on.
    planner, third = plan_with(cache)
    assert planner.roadmap_from_cache is True and cache.hits == 1
    assert third.cost == pytest.approx(first.cost)


def test_a_vertex_moved_into_a_wall_is_caught_by_the_map_check(tmp_path):
    # The check itself, without the checksum: a vertex inside the wall
    # between the rooms, and an edge length that no longer matches.
    planner = ScenarioPlanner(scenario(), cache=False)
    rm, ws = planner.roadmap, planner.workspace
    assert _core.check_roadmap(rm, ws) == ""
    text = rm.to_bytes().decode().split("\n")
    y = text[5].split()[1]
    text[5] = f"6.0 {y}"
    moved = _core.Roadmap.from_bytes("\n".join(text).encode())
    reason = _core.check_roadmap(moved, ws)
    assert "vertex 3 at (6, " in reason and "inside an obstacle" in reason


def test_an_edge_through_a_wall_is_caught(tmp_path):
    planner = ScenarioPlanner(scenario(), cache=False)
    ws = planner.workspace
    # Two free vertices either side of the wall, joined by an edge of the right length.
    rm = _core.Roadmap(np.array([[3.0, 3.0], [9.0, 3.0]]), np.array([[0, 1]]), np.array([6.0]))
    assert "edge 0 from (3, 3) to (9, 3) crosses an obstacle" in _core.check_roadmap(rm, ws)


def test_files_swapped_between_keys_are_rebuilt(tmp_path):
    cache = RoadmapCache(tmp_path / "c")
    moved = TWO_ROOMS.replace("site D: 2 2", "site D: 2 2.5")
    _, a = plan_with(cache)
    _, b = plan_with(cache, moved)
    files = sorted(cache.directory.glob("*.roadmap"))
    assert len(files) == 2
    data = [f.read_bytes() for f in files]
    files[0].write_bytes(data[1])
    files[1].write_bytes(data[0])
    _, a2 = plan_with(cache)
    _, b2 = plan_with(cache, moved)
    assert cache.hits == 0 and cache.builds == 4
    assert all("built for another scenario" in n for n in cache.notices), cache.notices
    assert (a2.cost, b2.cost) == (pytest.approx(a.cost), pytest.approx(b.cost))
    # Swapped and relabelled with the other key: the start and sites of the
    # scenario are not the roadmap's vertices.
    for f, d in zip(files, data, strict=True):
        fields, body = d.partition(b"\n")[0].split(b" "), d.partition(b"\n")[2]
        other = files[1] if f == files[0] else files[0]
        fields[1] = other.stem.encode()
        other.write_bytes(b" ".join(fields) + b"\n" + body)
    cache.notices.clear()
    _, a3 = plan_with(cache)
    assert "is not a vertex of the roadmap" in cache.notices[0], cache.notices
    assert a3.cost == pytest.approx(a.cost)


def test_old_format_files_are_rebuilt(tmp_path):
    cache = RoadmapCache(tmp_path / "c")
    plan_with(cache)
    path = cached_file(cache)
    path.write_bytes(split(path)[1])  # the roadmap alone, as format 1 stored it
    plan_with(cache)
    assert "not a roadmap cache file of this version" in cache.notices[0]


def test_the_command_line_prints_the_notice(tmp_path):
    path = write(tmp_path)
    cache_dir = tmp_path / "c"
    args = [
        sys.executable,
        "-m",
        "missionplan",
        "plan",
        path,
        "--cache-dir",
        str(cache_dir),
        "--json",
    ]
    first = subprocess.run(args, capture_output=True, text=True, timeout=120)
    assert first.returncode == 0, first.stderr
    f = next(cache_dir.glob("*.roadmap"))
    rewrite(f, shift_vertices(split(f)[1]), fix_checksum=True)
    second = subprocess.run(args, capture_output=True, text=True, timeout=120)
    assert second.returncode == 0, second.stderr
    assert "warning: roadmap cache" in second.stderr and "rebuilding it" in second.stderr
    d1, d2 = json.loads(first.stdout), json.loads(second.stdout)
    assert d2["roadmap"]["from_cache"] is False
    assert d2["cost"] == pytest.approx(d1["cost"])


def test_concurrent_writers_leave_one_good_file(tmp_path):
    path = write(tmp_path)
    cache_dir = tmp_path / "c"
    args = [
        sys.executable,
        "-m",
        "missionplan",
        "plan",
        path,
        "--cache-dir",
        str(cache_dir),
        "--json",
    ]
    procs = [
        subprocess.Popen(args, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
        for _ in range(3)
    ]
    outs = [p.communicate(timeout=120) for p in procs]
    assert [p.returncode for p in procs] == [0, 0, 0], [e for _, e in outs]
    assert len({json.loads(o)["cost"] for o, _ in outs}) == 1
    assert list(cache_dir.glob("*.tmp")) == []
    cache = RoadmapCache(cache_dir)
    planner = ScenarioPlanner(scenario(), cache=cache)
    _ = planner.roadmap
    assert planner.roadmap_from_cache is True and cache.notices == []


def test_empty_cache_dir_is_refused(cli, tmp_path):
    status, _, err = cli("plan", write(tmp_path), "--cache-dir", "")
    assert status == 2
    assert "--cache-dir: is empty" in err

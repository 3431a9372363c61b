"""Peak memory against input size (issue 15): the formula's length, the
number of sites, the roadmap's milestones and the map's pixels. Each point
is one child process; its peak resident set (ru_maxrss from wait4) is
printed, with the growth per unit between the two largest points, so that
linear growth is visible.

    python benchmarks/memory.py [--quick] [--csv out.csv] [--cli PATH]

--cli picks the missionplan-cli binary (default: the one next to this
interpreter, else on PATH).
"""

from __future__ import annotations

import argparse
import csv
import json
import os
import shutil
import subprocess
import sys
import tempfile
import time
from pathlib import Path

os.environ.setdefault("SKBUILD_EDITABLE_VERBOSE", "0")

ROOT = Path(__file__).resolve().parents[1]


def peak(argv: list[str], **kwargs) -> tuple[float, float]:
    """(peak RSS in MB, wall seconds) of one child process; it must exit 0."""
    t0 = time.perf_counter()
    proc = subprocess.Popen(argv, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, **kwargs)
    _, status, usage = os.wait4(proc.pid, 0)
    seconds = time.perf_counter() - t0
    err = proc.stderr.read().decode(errors="replace") if proc.stderr else ""
    if os.waitstatus_to_exitcode(status) != 0:
        raise SystemExit(f"{' '.join(argv[:4])} ... failed:\n{err}")
    return usage.ru_maxrss / 1024.0, seconds


def problem(path: Path, sites: int, mission: str) -> Path:
    names = [f"S{i}" for i in range(sites)]
    doc = {
        "schema": "missionplan.problem/1",
        "sites": names,
        "start": [0.0, 0.0],
        "coordinates": [[float(i % 97), float(i // 97)] for i in range(sites)],
        "mission": mission,
    }
    path.write_text(json.dumps(doc))
    return path


def formula_rows(cli: str, tmp: Path, sizes: list[int]) -> list[dict]:
    rows = []
    for op in ("|", "&"):
        for m in sizes:
            mission = f" {op} ".join(f"S{i % 3}" for i in range(m))
            path = problem(tmp / f"f{op == '|'}{m}.json", 3, mission)
            mb, s = peak([cli, "solve", str(path), "--solver", "ga", "--generations", "5"])
            rows.append(
                {
                    "series": f"formula '{op}' chain",
                    "size": m,
                    "unit": "operands",
                    "peak_mb": mb,
                    "seconds": s,
                }
            )
    return rows


def site_rows(cli: str, tmp: Path, sizes: list[int]) -> list[dict]:
    rows = []
    for n in sizes:
        # An errand over every tenth site: the cost matrix is n x n.
        mission = " ; ".join(f"S{i}" for i in range(0, n, max(1, n // 10)))
        path = problem(tmp / f"s{n}.json", n, mission)
        mb, s = peak([cli, "solve", str(path), "--solver", "ga", "--generations", "2"])
        rows.append(
            {
                "series": "sites (coordinates)",
                "size": n,
                "unit": "sites",
                "peak_mb": mb,
                "seconds": s,
            }
        )
    return rows


MILESTONES_CHILD = """
import sys
from missionplan import _core
from missionplan.planning import ScenarioPlanner, required_points, roadmap_params
from missionplan.scenario import load_scenario
sc = load_scenario(sys.argv[1])
p = ScenarioPlanner(sc, cache=False)
params = roadmap_params(sc)
params.milestones = int(sys.argv[2])
rm = _core.build_roadmap(p.workspace, params, required_points(sc), ["start"] + sc.site_names)
print(rm.num_vertices, rm.num_edges)
"""


def milestone_rows(tmp: Path, sizes: list[int]) -> list[dict]:
    rows = []
    scenario = ROOT / "examples" / "office_mission7.mission"
    for n in sizes:
        mb, s = peak([sys.executable, "-c", MILESTONES_CHILD, str(scenario), str(n)])
        rows.append(
            {
                "series": "roadmap (office map)",
                "size": n,
                "unit": "milestones",
                "peak_mb": mb,
                "seconds": s,
            }
        )
    return rows


MAP_CHILD = """
import sys
import numpy as np
from PIL import Image
from missionplan.maps import load_map
side = int(sys.argv[2])
a = np.full((side, side), 254, np.uint8)
a[side // 2, :] = 0
Image.fromarray(a).save(sys.argv[1] + "/m.png")
open(sys.argv[1] + "/m.yaml", "w").write("image: m.png\\nresolution: 0.05\\norigin: [0, 0, 0]\\n")
m = load_map(sys.argv[1] + "/m.yaml")
print(m.shape)
"""


def map_rows(tmp: Path, sides: list[int]) -> list[dict]:
    rows = []
    for side in sides:
        d = tmp / f"map{side}"
        d.mkdir()
        mb, s = peak([sys.executable, "-c", MAP_CHILD, str(d), str(side)])
        rows.append(
            {
                "series": "map image (grey PNG)",
                "size": side * side,
                "unit": "pixels",
                "peak_mb": mb,
                "seconds": s,
            }
        )
    return rows


def report(rows: list[dict]) -> str:
    out = [f"{'series':<24} {'size':>12} {'unit':<10} {'peak MB':>9} {'s':>7}"]
    by_series: dict[str, list[dict]] = {}
    for r in rows:
        by_series.setdefault(r["series"], []).append(r)
        out.append(
            f"{r['series']:<24} {r['size']:>12,} {r['unit']:<10} {r['peak_mb']:>9.1f} {r['seconds']:>7.2f}"
        )
    out.append("")
    for series, rs in by_series.items():
        if len(rs) >= 2:
            a, b = rs[-2], rs[-1]
            per = (b["peak_mb"] - a["peak_mb"]) * 1024 * 1024 / max(1, b["size"] - a["size"])
            out.append(f"{series}: {per:,.1f} bytes per {b['unit'][:-1]} between the two largest")
    return "\n".join(out)


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--quick", action="store_true", help="smaller sizes (about 20 s)")
    ap.add_argument("--csv", metavar="FILE")
    ap.add_argument("--cli", help="the missionplan-cli binary")
    args = ap.parse_args(argv)
    cli = args.cli or str(Path(sys.executable).parent / "missionplan-cli")
    if not Path(cli).is_file():
        cli = shutil.which("missionplan-cli") or ""
    if not cli:
        raise SystemExit("missionplan-cli not found: give --cli PATH")
    if args.quick:
        formulas, sites, milestones, sides = (
            [25_000, 50_000, 100_000],
            [500, 1000, 2000],
            [500, 1000, 2000],
            [1000, 2000],
        )
    else:
        formulas = [25_000, 50_000, 100_000, 200_000]
        sites, milestones, sides = (
            [500, 1000, 2500, 5000],
            [1000, 2000, 4000, 8000],
            [1000, 2000, 4000, 8000],
        )
    with tempfile.TemporaryDirectory() as d:
        tmp = Path(d)
        rows = formula_rows(cli, tmp, formulas) + site_rows(cli, tmp, sites)
        rows += milestone_rows(tmp, milestones) + map_rows(tmp, sides)
    print(report(rows))
    if args.csv:
        with open(args.csv, "w", newline="") as f:
            w = csv.DictWriter(f, fieldnames=list(rows[0]))
            w.writeheader()
            w.writerows(rows)
    return 0


if __name__ == "__main__":
    sys.exit(main())

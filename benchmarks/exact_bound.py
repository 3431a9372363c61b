"""The exact solver's lower bound (issue 12): states and seconds of
``solver="exact"`` with the bound off (plain Dijkstra,
``ExactParams::heuristic = false``) and on (A*, the default), on the
generator's ``tour`` missions of 12-22 cities (every room, then back to the
dock: ``cities + 1`` sites) and ``staged`` missions of 20-60 sites.

    .venv/bin/python benchmarks/exact_bound.py [--seeds 1,2] [--time-limit 60]
        [--tours 12,14,16,17,18,20,22] [--staged 20,30,40,50,60] [--modes off,on]
        [--out benchmarks/results/exact_bound.csv] [--build-dir build/bench] [--no-build]

Builds ``bench_exact_bound`` and ``bench_first_bound`` (benchmarks/cpp,
Release, one job), writes the problems
(``missionplan.bench.generator.random_problem``) as problem files into a
temporary folder, runs the programs on them and writes one CSV row per
(problem, mode). Each run stops at 20 million states or the time limit. The
figures are timings: ``cpu_s`` is the search thread's CPU time, ``wall_s``
its clock; on a shared machine trust ``cpu_s``. The search is deterministic,
so the state counts do not vary. ``first_bound`` is the lower bound at the
start (``bench_first_bound``) and ``first_ratio`` its ratio to the optimum
where this run proved one. ``--no-build`` runs the programs already in
``--build-dir`` (another checkout's build, for before-and-after figures in
one sitting).
"""

from __future__ import annotations

import argparse
import csv
import io
import subprocess
import sys
import tempfile
from pathlib import Path

from cpp_programs import build_programs, programs_dir

from missionplan.bench import generator as g

ROOT = Path(__file__).resolve().parent.parent


def build(build_dir: Path, make: bool = True) -> tuple[Path, Path]:
    targets = ["bench_exact_bound", "bench_first_bound"]
    programs = build_programs(build_dir, targets) if make else programs_dir(build_dir)
    return programs / targets[0], programs / targets[1]


def ints(text: str) -> list[int]:
    return [int(v) for v in text.split(",") if v]


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--seeds", default="1,2")
    ap.add_argument("--time-limit", type=float, default=60.0)
    ap.add_argument("--tours", default="12,14,16,17,18,20,22", help="cities (sites - 1)")
    ap.add_argument("--staged", default="20,30,40,50,60", help="sites")
    ap.add_argument("--out", type=Path, default=ROOT / "benchmarks/results/exact_bound.csv")
    ap.add_argument("--modes", default="off,on", help="off (Dijkstra), on (A*)")
    ap.add_argument("--build-dir", type=Path, default=ROOT / "build/bench")
    ap.add_argument(
        "--no-build", action="store_true", help="use the programs in --build-dir as they are"
    )
    args = ap.parse_args()

    program, first = build(args.build_dir, not args.no_build)
    cases = [("tour", c, c + 1) for c in ints(args.tours)]
    cases += [("staged", n, n) for n in ints(args.staged)]
    rows: list[dict[str, str]] = []
    with tempfile.TemporaryDirectory() as tmp:
        for shape, size, sites in cases:
            for seed in ints(args.seeds):
                path = Path(tmp) / f"{shape}-{size}-s{seed}.json"
                g.random_problem(sites, seed, shape).write(str(path))
                bound = next(
                    csv.DictReader(
                        io.StringIO(
                            subprocess.run(
                                [str(first), str(path)], check=True, capture_output=True, text=True
                            ).stdout
                        )
                    )
                )
                out = subprocess.run(
                    [
                        str(program),
                        "--modes",
                        args.modes,
                        "--time-limit",
                        str(args.time_limit),
                        str(path),
                    ],
                    check=True,
                    capture_output=True,
                    text=True,
                ).stdout
                found = list(csv.DictReader(io.StringIO(out)))
                optimum = next((float(r["cost"]) for r in found if r["status"] == "optimal"), None)
                h0 = float(bound["first_bound"])
                for row in found:
                    row = (
                        {
                            "shape": shape,
                            "size": str(size),
                            "sites": str(sites),
                            "seed": str(seed),
                        }
                        | {k: v for k, v in row.items() if k != "file"}
                        | {
                            "first_bound": f"{h0:.10g}",
                            "first_ratio": f"{h0 / optimum:.4f}" if optimum else "",
                            "bound_cpu_s": bound["bound_cpu_s"],
                        }
                    )
                    rows.append(row)
                    print(
                        f"{shape:6} {size:3} seed {seed} bound {row['mode']:3}: {row['status']:8} "
                        f"cpu {float(row['cpu_s']):9.4f} s  wall {float(row['wall_s']):9.4f} s  "
                        f"states {int(row['states']):>10,}  expanded {int(row['expanded']):>10,}  "
                        f"cost {row['cost']}  first bound {h0:.2f} ({row['first_ratio'] or '-'})",
                        flush=True,
                    )
    args.out.parent.mkdir(parents=True, exist_ok=True)
    with args.out.open("w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=list(rows[0]))
        w.writeheader()
        w.writerows(rows)
    print(f"wrote {args.out}")
    # Where both proved an optimum, the costs agree.
    by: dict[tuple[str, str, str], dict[str, dict[str, str]]] = {}
    for r in rows:
        by.setdefault((r["shape"], r["size"], r["seed"]), {})[r["mode"]] = r
    bad = [
        k
        for k, m in by.items()
        if all(m.get(x, {}).get("status") == "optimal" for x in ("off", "on"))
        and abs(float(m["off"]["cost"]) - float(m["on"]["cost"])) > 1e-6 * float(m["off"]["cost"])
    ]
    if bad:
        print(f"error: the optima disagree on {bad}", file=sys.stderr)
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())

"""Search quality at scale (issue 12): gap to the known optimum under a time
limit on the large TSPLIB instances (575 to 2,392 cities) and the GTSPLIB
instances of 152 to 1,084 nodes, by seed; with ``--lkh``, LKH (through
elkai, one run of LKH per instance, no time limit: elkai has none) on the
same TSPLIB instances in the same sitting, for the side-by-side table; with
``--ortools``, OR-Tools' routing solver (guided local search, the same time
limit, one run per instance: it has no seed) on every instance, TSPLIB and
GTSPLIB, from the same start node.

Each run is one ``missionplan.solve(problem, time_limit=L, seed=s,
threads=1)`` in this process (the default solver, as on the command line);
the wall time is measured around the call. TSPLIB tours are the mission
``c2 & ... & cn ; home``; GTSPLIB instances start from the first node of the
smallest cluster only (as in benchmarks/time_limits.py), so their gap is an
upper bound on the best over all starts. Prints a table and writes
``benchmarks/results/large_quality.{csv,md}``::

    python benchmarks/large_quality.py --family tsp --limit 10 --seeds 1,2
    python benchmarks/large_quality.py --family gtsp --limit 10 --seeds 1
    python benchmarks/large_quality.py --instances pr1002,217vm1084 --limit 60
    python benchmarks/large_quality.py --family tsp --seeds 1 --lkh --tag _lkh
    python benchmarks/large_quality.py --family all --seeds 1 --ortools --tag _ortools
"""

from __future__ import annotations

import argparse
import csv
import math
import os
import platform
import sys
import time
from pathlib import Path

os.environ.setdefault("SKBUILD_EDITABLE_VERBOSE", "0")

import missionplan
from missionplan.bench import tsplib

ROOT = Path(__file__).resolve().parents[1]


def instances(family: str, optima: dict) -> list[str]:
    rows = [(int(r.get("nodes") or 0), name, r["family"]) for name, r in optima.items()]
    if family in ("tsp", "all"):
        tsp = sorted((n, k) for n, k, f in rows if f == "tsp" and n >= 500)
    else:
        tsp = []
    if family in ("gtsp", "all"):
        gtsp = sorted((n, k) for n, k, f in rows if f == "gtsp" and 152 <= n <= 1084)
    else:
        gtsp = []
    return [k for _, k in tsp + gtsp]


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--family", choices=("tsp", "gtsp", "all"), default="all")
    ap.add_argument("--instances", help="comma-separated names (default: the family's large ones)")
    ap.add_argument("--limit", type=float, default=10.0, help="time limit per run, seconds")
    ap.add_argument("--seeds", default="1", help="comma-separated seeds")
    ap.add_argument("--out", type=Path, default=ROOT / "benchmarks" / "results")
    ap.add_argument("--tag", default="", help="suffix of the output files")
    ap.add_argument(
        "--ortools",
        action="store_true",
        help="also run OR-Tools (guided local search, the same time limit, one run per instance); "
        "its rows go to <stem>_ortools.{csv,md}",
    )
    ap.add_argument(
        "--lkh",
        action="store_true",
        help="also run LKH (elkai, one run per TSP instance); its rows go to <stem>_lkh.{csv,md}",
    )
    ap.add_argument(
        "--summarise",
        action="store_true",
        help="only rewrite the Markdown table from the CSV (no runs)",
    )
    args = ap.parse_args()
    stem = f"large_quality{args.tag}"
    if args.summarise:
        with open(args.out / f"{stem}.csv", newline="") as f:
            rows = list(csv.DictReader(f))
        for r in rows:
            r["sites"], r["seed"] = int(r["sites"]), int(r["seed"])
            r["gap_pct"], r["wall_s"], r["limit_s"] = (
                float(r["gap_pct"]),
                float(r["wall_s"]),
                float(r["limit_s"]),
            )
        names = list(dict.fromkeys(r["instance"] for r in rows))
        seeds = sorted({r["seed"] for r in rows})
        summarise(rows, names, seeds, rows[0]["limit_s"], args, stem)
        return 0
    root = tsplib.benchmarks_dir()
    if root is None:
        sys.exit("shared benchmarks not found: set MISSIONPLAN_BENCHMARKS")
    optima = tsplib.known_optima(root)
    names = args.instances.split(",") if args.instances else instances(args.family, optima)
    seeds = [int(s) for s in args.seeds.split(",")]
    rows = []
    print(
        f"time limit {args.limit:g} s, seeds {seeds}, one thread; {platform.processor() or platform.machine()}"
    )
    print(f"{'instance':12s} {'family':6s} {'sites':>6s} {'seed':>4s} {'wall s':>7s} {'gap %':>7s}")
    for name in names:
        row = optima[name]
        inst = tsplib.read(root / row["file"])
        p = tsplib.tsp_problem(inst) if row["family"] == "tsp" else tsplib.gtsp_problems(inst)[0][1]
        opt = float(row["value"])
        for seed in seeds:
            t0 = time.perf_counter()
            r = missionplan.solve(p, time_limit=args.limit, seed=seed, threads=1)
            wall = time.perf_counter() - t0
            gap = 100.0 * (r.cost / opt - 1.0) if r.valid else math.inf
            rows.append(
                {
                    "instance": name,
                    "family": row["family"],
                    "sites": p.num_sites,
                    "seed": seed,
                    "limit_s": args.limit,
                    "wall_s": round(wall, 3),
                    "cost": r.cost,
                    "optimum": opt,
                    "gap_pct": round(gap, 3),
                }
            )
            print(
                f"{name:12s} {row['family']:6s} {p.num_sites:6d} {seed:4d} {wall:7.2f} {gap:7.2f}",
                flush=True,
            )
    args.out.mkdir(parents=True, exist_ok=True)
    write(rows, args.out / f"{stem}.csv")
    summarise(rows, names, seeds, args.limit, args, stem)
    if args.ortools:
        ort = run_ortools(root, optima, names, args.limit)
        write(ort, args.out / f"{stem}_ortools.csv")
        summarise(ort, names, [0], args.limit, args, f"{stem}_ortools", peer="OR-Tools")
    if args.lkh:
        lkh = run_lkh(root, optima, [n for n in names if optima[n]["family"] == "tsp"])
        write(lkh, args.out / f"{stem}_lkh.csv")
        summarise(lkh, [r["instance"] for r in lkh], [0], 0.0, args, f"{stem}_lkh")
    return 0


def write(rows: list[dict], path: Path) -> None:
    with open(path, "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=list(rows[0]))
        w.writeheader()
        w.writerows(rows)


def run_ortools(root: Path, optima: dict, names: list[str], limit: float) -> list[dict]:
    """One OR-Tools run per instance under the time limit (missionplan's
    peer runner: the same tour, and for GTSPLIB the same start node and one
    node of every other cluster)."""
    from missionplan.bench import peers

    ok, why = peers.available("ortools")
    if not ok:
        sys.exit(f"--ortools: {why}")
    rows = []
    print(f"OR-Tools, guided local search, {limit:g} s per instance")
    for name in names:
        row = optima[name]
        path = str(root / row["file"])
        spec = {"kind": row["family"], "file": path}
        if row["family"] == "gtsp":
            spec["start"] = tsplib.gtsp_problems(tsplib.read(path))[0][0]
        t0 = time.perf_counter()
        out = peers.run_peer("ortools", None, spec, time_limit=limit)
        wall = time.perf_counter() - t0
        opt = float(row["value"])
        gap = 100.0 * (out["cost"] / opt - 1.0) if out.get("valid") else math.inf
        rows.append(
            {
                "instance": name,
                "family": row["family"],
                "sites": tsplib.read_cached(path).dimension,
                "seed": 0,
                "limit_s": limit,
                "wall_s": round(wall, 3),
                "cost": out.get("cost"),
                "optimum": opt,
                "gap_pct": round(gap, 3),
            }
        )
        print(f"{name:12s} ortools {rows[-1]['sites']:5d}    - {wall:7.2f} {gap:7.2f}", flush=True)
    return rows


def run_lkh(root: Path, optima: dict, names: list[str]) -> list[dict]:
    """One LKH run (elkai's solve_tsp(runs=1)) per TSP instance, timed from
    the matrix handed over to the tour returned."""
    try:
        import elkai
    except ImportError:
        sys.exit("--lkh needs elkai: pip install elkai")
    rows = []
    print(f"LKH (elkai {getattr(elkai, '__version__', '')}), one run per instance")
    for name in names:
        row = optima[name]
        inst = tsplib.read(root / row["file"])
        m = inst.matrix
        t0 = time.perf_counter()
        tour = elkai.DistanceMatrix(m.tolist()).solve_tsp(runs=1)
        wall = time.perf_counter() - t0
        cost = float(sum(m[tour[k], tour[k + 1]] for k in range(len(tour) - 1)))
        opt = float(row["value"])
        gap = 100.0 * (cost / opt - 1.0)
        rows.append(
            {
                "instance": name,
                "family": "tsp",
                "sites": inst.dimension,
                "seed": 0,
                "limit_s": 0.0,
                "wall_s": round(wall, 3),
                "cost": cost,
                "optimum": opt,
                "gap_pct": round(gap, 3),
            }
        )
        print(f"{name:12s} lkh    {inst.dimension:6d}    - {wall:7.2f} {gap:7.2f}", flush=True)
    return rows


def summarise(
    rows: list[dict],
    names: list[str],
    seeds: list[int],
    limit: float,
    args,
    stem: str,
    peer: str = "",
) -> None:
    # A mission may pass through sites the equality-GTSP tour may not (other
    # clusters' nodes, on costs without the triangle inequality), so its
    # optimum can lie below the published one: such runs count as gap 0.
    def gap(r: dict) -> float:
        return max(float(r["gap_pct"]), 0.0)

    below = sum(float(r["gap_pct"]) < -1e-9 for r in rows)
    families = sorted({r["family"] for r in rows})
    family = families[0] if len(families) == 1 else "all"
    head = (
        f"{peer}, one run per instance, time limit {limit:g} s "
        f"(`python benchmarks/large_quality.py --family {family} --limit {limit:g} --ortools`)."
        if peer
        else f"Time limit {limit:g} s, seeds {','.join(map(str, seeds))}, one thread "
        f"(`python benchmarks/large_quality.py --family {family} --limit {limit:g} "
        f"--seeds {','.join(map(str, seeds))}`)."
        if limit > 0
        else "LKH through elkai, one run per instance, no time limit "
        "(`python benchmarks/large_quality.py --family tsp --lkh`)."
    )
    lines = [
        f"{head} Gaps below 0 (the mission's optimum below the "
        f"published one: {below} runs) count as 0.",
        "",
        "| family | instances | runs | mean gap % | max gap % | at the optimum |",
        "|---|---|---|---|---|---|",
    ]
    for fam in ("tsp", "gtsp"):
        sel = [r for r in rows if r["family"] == fam]
        if not sel:
            continue
        gaps = [gap(r) for r in sel]
        hits = sum(g <= 1e-9 for g in gaps)
        lines.append(
            f"| {fam} | {len({r['instance'] for r in sel})} | {len(sel)} | {sum(gaps) / len(gaps):.2f} "
            f"| {max(gaps):.2f} | {hits} of {len(sel)} |"
        )
    lines += [
        "",
        "| instance | sites | mean gap % | worst gap % | mean wall s |",
        "|---|---|---|---|---|",
    ]
    for name in names:
        sel = [r for r in rows if r["instance"] == name]
        gaps = [gap(r) for r in sel]
        raw = min(float(r["gap_pct"]) for r in sel)
        note = f" (raw {raw:.2f})" if raw < -1e-9 else ""
        lines.append(
            f"| {name} | {sel[0]['sites']} | {sum(gaps) / len(gaps):.2f}{note} | {max(gaps):.2f} "
            f"| {sum(float(r['wall_s']) for r in sel) / len(sel):.2f} |"
        )
    (args.out / f"{stem}.md").write_text("\n".join(lines) + "\n")
    print("\n".join(lines[: 6 + 2]))
    print(f"wrote {args.out / (stem + '.csv')} and .md")


if __name__ == "__main__":
    sys.exit(main())

"""Do time limits hold? (issue 12) Wall time, overshoot, time to the first
valid plan and gap to the known optimum, by instance size and time limit.

Each run is one ``missionplan.solve(problem, time_limit=L, seed=1)`` in this
process (the default solver, ``auto``, as on the command line); the wall time
is measured around the call, so it includes building the solver, the
construction, the search, the post-processing and the conversion of the
result to Python. The bound the issue asks for is
``max(1.05 * L, L + 0.2)`` seconds. Instances: TSPLIB tours (the mission
``c2 & ... & cn ; home``) and GTSPLIB instances (from the first start node of
the smallest cluster only, so the gap is that start's, an upper bound on the
best over all starts), from ``../shared/benchmarks`` or
``$MISSIONPLAN_BENCHMARKS``. Prints a table and writes a CSV and a plot::

    python benchmarks/time_limits.py                       # all, limits 0.5,1,2,10
    python benchmarks/time_limits.py --limits 1 --instances eil51,pr1002
    python benchmarks/time_limits.py --replot              # redraw the plot from the CSV
"""

from __future__ import annotations

import argparse
import csv
import math
import os
import sys
import time
from pathlib import Path

os.environ.setdefault("SKBUILD_EDITABLE_VERBOSE", "0")

import missionplan
from missionplan.bench import tsplib

ROOT = Path(__file__).resolve().parents[1]
TSP = ("eil51", "kroA200", "pcb442", "pr1002", "pcb1173", "d2103", "pr2392")
GTSP = ("40kroa200", "89pcb442", "217vm1084")


def bound(limit: float) -> float:
    return max(1.05 * limit, limit + 0.2)


def problems(names: list[str]):
    """(name, family, sites, problem, optimum, instance, start) per name."""
    root = tsplib.benchmarks_dir()
    if root is None:
        sys.exit("shared benchmarks not found: set MISSIONPLAN_BENCHMARKS")
    optima = tsplib.known_optima(root)
    for name in names:
        row = optima[name]
        inst = tsplib.read(root / row["file"])
        if row["family"] == "tsp":
            start, p = 0, tsplib.tsp_problem(inst)
        else:
            start, p = tsplib.gtsp_problems(inst)[0]
        yield name, row["family"], p.num_sites, p, float(row["value"]), inst, start


def run(p, limit: float, seed: int, solver: str):
    t0 = time.perf_counter()
    r = missionplan.solve(p, time_limit=limit, seed=seed, solver=solver)
    return r, time.perf_counter() - t0


def plot(rows: list[dict], path: Path) -> None:
    try:
        import matplotlib

        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError:
        print("matplotlib not installed: no plot")
        return
    limits = sorted({r["limit_s"] for r in rows})
    fig, axes = plt.subplots(1, 3, figsize=(14, 4.2))
    for k, limit in enumerate(limits):
        colour = f"C{k}"
        for family, style in (("tsp", "o-"), ("gtsp", "x")):
            rs = sorted(
                (r for r in rows if r["limit_s"] == limit and r["family"] == family),
                key=lambda r: r["sites"],
            )
            if not rs:
                continue
            x = [r["sites"] for r in rs]
            label = f"{family.upper()}, limit {limit:g} s"
            axes[0].plot(x, [r["wall_s"] / limit for r in rs], style, color=colour, label=label)
            axes[1].plot(
                x, [max(r["first_valid_s"], 1e-4) for r in rs], style, color=colour, label=label
            )
            axes[2].plot(x, [100 * r["gap"] for r in rs], style, color=colour, label=label)
    for limit in limits:
        axes[0].axhline(bound(limit) / limit, color="grey", lw=0.6, ls=":")
    axes[0].set_ylabel("wall time / limit (dotted: the bound per limit)")
    axes[1].set_ylabel("time to the first valid plan (s; floor 0.1 ms)")
    axes[2].set_ylabel("gap to the known optimum (%)")
    for ax in axes:
        ax.set_xlabel("sites")
        ax.set_xscale("log")
        ax.grid(alpha=0.3)
    axes[1].set_yscale("log")
    axes[2].legend(fontsize=7, ncol=2)
    fig.suptitle("missionplan.solve(problem, time_limit=L): TSPLIB and GTSPLIB instances")
    fig.tight_layout()
    path.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(path, dpi=100)
    print(f"wrote {path}")


def main(argv=None) -> None:
    ap = argparse.ArgumentParser(
        description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter
    )
    ap.add_argument(
        "--limits", default="0.5,1,2,10", help="time limits in seconds, comma-separated"
    )
    ap.add_argument("--instances", default=",".join(TSP + GTSP), help="TSPLIB / GTSPLIB names")
    ap.add_argument("--seed", type=int, default=1)
    ap.add_argument("--solver", default="auto", choices=["auto", "ga", "exact", "ucs"])
    ap.add_argument("--csv", type=Path, default=ROOT / "benchmarks" / "results" / "time_limits.csv")
    ap.add_argument("--plot", type=Path, default=ROOT / "docs" / "img" / "time_limits.png")
    ap.add_argument("--replot", action="store_true", help="only redraw --plot from --csv (no runs)")
    args = ap.parse_args(argv)
    limits = [float(x) for x in args.limits.split(",")]
    if args.replot:
        with open(args.csv, newline="") as f:
            rows = list(csv.DictReader(f))
        for r in rows:
            for key in ("sites",):
                r[key] = int(r[key])
            for key in ("limit_s", "wall_s", "first_valid_s", "gap"):
                r[key] = float(r[key])
        plot(rows, args.plot)
        return

    try:
        from missionplan.bench.common import machine

        print(f"machine: {machine()}")
    except Exception:
        pass
    print(f"load average at the start: {os.getloadavg()[0]:.2f}")
    head = (
        f"{'instance':10s} {'sites':>5s} {'limit':>6s} {'wall':>7s} {'over':>7s} {'bound':>6s} "
        f"{'first':>7s} {'gens':>5s} {'gap':>8s}  stop"
    )
    print(head)
    rows: list[dict] = []
    for name, family, n, p, opt, inst, start in problems(args.instances.split(",")):
        for limit in limits:
            r, wall = run(p, limit, args.seed, args.solver)
            cost = tsplib.tour_cost_of_plan(inst, start, r.plan) if r.valid else None
            gap = cost / opt - 1.0 if cost is not None else math.inf
            first = r.first_valid_s if r.first_valid_s is not None else math.inf
            row = {
                "instance": name,
                "family": family,
                "sites": n,
                "limit_s": limit,
                "wall_s": round(wall, 4),
                "overshoot_s": round(wall - limit, 4),
                "bound_s": round(bound(limit), 3),
                "within": wall <= bound(limit),
                "first_valid_s": round(first, 4),
                "generations": r.generations,
                "cost": cost,
                "optimum": opt,
                "gap": round(gap, 5),
                "solver": r.solver,
                "stop_reason": r.stop_reason,
            }
            rows.append(row)
            print(
                f"{name:10s} {n:5d} {limit:6g} {wall:7.3f} {wall - limit:+7.3f} {bound(limit):6.2f} "
                f"{first:7.3f} {r.generations:5d} {100 * gap:7.2f}%  {r.stop_reason}"
                + ("" if row["within"] else "  OVER THE BOUND"),
                flush=True,
            )
    args.csv.parent.mkdir(parents=True, exist_ok=True)
    with open(args.csv, "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=list(rows[0]))
        w.writeheader()
        w.writerows(rows)
    print(f"wrote {args.csv}")
    over = [r for r in rows if not r["within"]]
    print(
        f"{len(rows) - len(over)}/{len(rows)} runs within the bound max(1.05 L, L + 0.2 s); "
        f"worst overshoot {max(r['overshoot_s'] for r in rows):+.3f} s; "
        f"slowest first valid plan {max(r['first_valid_s'] for r in rows):.3f} s"
    )
    plot(rows, args.plot)


if __name__ == "__main__":
    main()

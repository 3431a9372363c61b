"""The exact solver's reach (issue 4): time and states of ``solver="exact"``
on the GTSPLIB instances with up to 16 clusters (converted as in
``missionplan.bench.tsplib``: one ``|``-group per cluster, from each node of
the smallest cluster, back to its copy) and on 100-site staged missions whose
tasks have at most 14 atoms; and what ``solver="auto"`` picks on them.

    .venv/bin/python benchmarks/exact_reach.py [--max-clusters 16] [--max-nodes 200]
        [--missions 10] [--out benchmarks/out/exact_reach.csv]

Prints one line per problem and writes a CSV. The figures are timings: run
it alone (the exact solver is single-threaded).
"""

from __future__ import annotations

import argparse
import csv
import math
import random
import sys
import time
from pathlib import Path

import missionplan
from missionplan.bench import generator as g
from missionplan.bench import tsplib


def staged_mission(
    num_sites: int, seed: int, max_atoms: int = 14, side: float = 100.0
) -> missionplan.Problem:
    """The generator's ``staged`` shape with as many stages as it takes for
    every task (its sites and negated sites) to have at most ``max_atoms``
    atoms, then the dock."""
    rng = random.Random(seed)
    start = (round(rng.uniform(0, side), 3), round(rng.uniform(0, side), 3))
    budget = num_sites - 1
    stages = math.ceil(budget / (max_atoms - 1))
    while True:
        r2 = random.Random(rng.random())
        names = g._Names()
        tasks = [g._stage(r2, names, share) for share in g._shares(r2, budget, stages)]
        g._add_negations(r2, tasks, rate=0.3)
        if max(len(t.named) + t.text.count("!") for t in tasks) <= max_atoms:
            break
        stages += 1
    tasks.append(g._Task("dock", ["dock"], ["dock"]))
    sites = [s for t in tasks for s in t.named]
    coords = [(round(r2.uniform(0, side), 3), round(r2.uniform(0, side), 3)) for _ in sites]
    coords[sites.index("dock")] = start
    m = g.GeneratedMission(sites, coords, start, tasks, [])
    return missionplan.Problem(
        sites=m.sites, start=m.start, coordinates=m.coordinates, mission=m.mission
    )


def run(
    problem: missionplan.Problem, solver: str, **kw: object
) -> tuple[missionplan.Result, float]:
    t0 = time.perf_counter()
    r = missionplan.solve(problem, solver=solver, **kw)
    return r, time.perf_counter() - t0


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--max-clusters", type=int, default=16)
    ap.add_argument("--max-nodes", type=int, default=200)
    ap.add_argument(
        "--missions", type=int, default=10, help="staged 100-site missions (seeds 1..N)"
    )
    ap.add_argument("--out", default="benchmarks/out/exact_reach.csv")
    args = ap.parse_args()
    rows = []
    root = tsplib.benchmarks_dir()
    if root is None:
        print(
            "shared benchmarks not found (set MISSIONPLAN_BENCHMARKS); GTSPLIB skipped",
            file=sys.stderr,
        )
    else:
        optima = tsplib.known_optima(root)
        for name, row in optima.items():
            if (
                row["family"] != "gtsp"
                or int(row["sets"]) > args.max_clusters
                or int(row["nodes"]) > args.max_nodes
            ):
                continue
            inst = tsplib.read(root / row["file"])
            best, states, total, tour = math.inf, 0, 0.0, None
            for start, problem in tsplib.gtsp_problems(inst):
                r, dt = run(problem, "exact")
                total += dt
                states += r.states
                if r.valid and r.cost < best:
                    best, tour = r.cost, tsplib.tour_cost_of_plan(inst, start, r.plan)
            auto = missionplan.solve(tsplib.gtsp_problems(inst)[0][1]).solver
            rows.append(
                {
                    "problem": name,
                    "kind": "gtsp",
                    "sites": inst.dimension,
                    "max_atoms": "",
                    "optimum": row["value"],
                    "exact_cost": best,
                    "tour_cost": tour,
                    "states": states,
                    "time_s": round(total, 3),
                    "auto_picks": auto,
                }
            )
            print(
                f"{name:>12}: exact {best:g} (tour {tour}, known optimum {row['value']}), "
                f"{states} states, {total:.2f} s; auto picks {auto}",
                flush=True,
            )
    for seed in range(1, args.missions + 1):
        problem = staged_mission(100, seed)
        atoms = max(len(t.atoms) for t in problem.mission.tasks)
        r, dt = run(problem, "exact")
        auto = missionplan.solve(problem).solver
        rows.append(
            {
                "problem": f"staged14-100-s{seed}",
                "kind": "staged",
                "sites": 100,
                "max_atoms": atoms,
                "optimum": "",
                "exact_cost": r.cost,
                "tour_cost": "",
                "states": r.states,
                "time_s": round(dt, 3),
                "auto_picks": auto,
            }
        )
        print(
            f"staged14-100-s{seed}: {len(problem.mission.tasks)} tasks of <= {atoms} atoms, exact {r.cost:.3f} "
            f"({'optimal' if r.optimal else r.stop_reason}), {r.states} states, {dt:.3f} s; auto picks {auto}",
            flush=True,
        )
    out = Path(args.out)
    out.parent.mkdir(parents=True, exist_ok=True)
    with open(out, "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=list(rows[0]))
        w.writeheader()
        w.writerows(rows)
    print(f"wrote {out}")
    return 0


if __name__ == "__main__":
    sys.exit(main())

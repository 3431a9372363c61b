"""Simulation speed: simulated time over wall time for a 10-site mission on
the office floor with 20 walking people, without animation (target: at
least 50x on one core).

    python benchmarks/sim_speed.py [--people 20] [--seeds 1 2 3] [--csv out.csv]

The plan (roadmap, costs, GA) is made once and is not timed; each run times
only the simulation loop (Simulation.run), which is what the ratio means.
"""

from __future__ import annotations

import argparse
import csv
import dataclasses
import os
import sys
import time
from pathlib import Path

os.environ.setdefault("SKBUILD_EDITABLE_VERBOSE", "0")

from missionplan.planning import ScenarioPlanner
from missionplan.scenario import load_scenario
from missionplan.sim import SimConfig, simulate

ROOT = Path(__file__).resolve().parents[1]
MISSION = "L1 & L2 & L3 & A1 & A2 & A3 & R1 & R2 & H & C"  # ten sites, any order


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--people", type=int, default=20)
    ap.add_argument("--robots", type=int, default=0)
    ap.add_argument("--seeds", type=int, nargs="+", default=[1, 2, 3])
    ap.add_argument("--dt", type=float, default=0.1)
    ap.add_argument("--csv", metavar="FILE")
    args = ap.parse_args(argv)

    sc = load_scenario(ROOT / "examples" / "office_mission7.mission")
    sc = dataclasses.replace(sc, mission=MISSION, name="Office, ten sites")
    t0 = time.perf_counter()
    planned = ScenarioPlanner(sc).plan(seed=1)
    print(
        f"plan: {' '.join(planned.plan)} (cost {planned.cost:.1f} m), "
        f"made in {time.perf_counter() - t0:.2f} s (not timed below)"
    )
    rows = []
    for seed in args.seeds:
        cfg = SimConfig(people=args.people, robots=args.robots, seed=seed, dt=args.dt)
        m = simulate(sc, cfg, planned=planned).metrics
        rows.append(
            {
                "seed": seed,
                "people": args.people,
                "robots": args.robots,
                "dt": args.dt,
                "steps": m.steps,
                "sim_time_s": round(m.time, 2),
                "wall_time_s": round(m.wall_time, 3),
                "ratio": round(m.speedup, 1),
                "success": m.success,
                "collisions": len(m.collisions),
                "robot_at_fault": len(m.collisions_by_robot),
                "replans": len(m.replans),
            }
        )
        r = rows[-1]
        print(
            f"seed {seed}: {r['sim_time_s']:.1f} s simulated in {r['wall_time_s']:.2f} s "
            f"= {r['ratio']:.0f}x real time ({m.steps} steps, "
            f"{'success' if m.success else 'failed: ' + m.stop_reason}, "
            f"{r['collisions']} collisions, {r['robot_at_fault']} by the robot)"
        )
    sim = sum(r["sim_time_s"] for r in rows)
    wall = sum(r["wall_time_s"] for r in rows)
    ratio = sim / wall
    print(f"overall: {ratio:.0f}x real time (target >= 50x): {'OK' if ratio >= 50 else 'BELOW'}")
    if args.csv:
        with open(args.csv, "w", newline="") as f:
            w = csv.DictWriter(f, fieldnames=list(rows[0]))
            w.writeheader()
            w.writerows(rows)
    return 0 if ratio >= 50 else 1


if __name__ == "__main__":
    sys.exit(main())

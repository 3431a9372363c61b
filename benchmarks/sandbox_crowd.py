"""How much room walkers who ignore the robot leave it in the TurtleBot3
sandbox (examples/tb3_sandbox.mission): the robot stands still at a point
(the first site G1, a cell between four pillars; or its start, in the open
ring) among N random walkers, and this prints

- how many walkers touch it on average (within 1 mm), and within 0.3 m;
- how much of the time the gap between the cells of G1 and G2 (its middle,
  (0, -0.55), between the pillars at (0, -1.1) and (0, 0)) has nobody
  within 0.5 m (a robot of radius 0.2 m passing a person of 0.25 m), and
  how many such clear spells of at least 1.5 s (time to drive through it)
  there are per 100 s.

    python benchmarks/sandbox_crowd.py [--people 10 20] [--seeds 5] [--seconds 200]

The figures are quoted in docs/simulation.md (Benchmark, what is left).
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "python"))

from missionplan.planning import ScenarioPlanner  # noqa: E402
from missionplan.scenario import load_scenario  # noqa: E402
from missionplan.sim import Agents, SimConfig, StaticMap  # noqa: E402

GAP = np.array([0.0, -0.55])
ROBOT_RADIUS = 0.2
POINTS = {"G1 (a cell)": (-0.55, -0.55), "start (the ring)": (-1.65, -0.55)}


def clear_spells(free: np.ndarray, dt: float, least: float) -> int:
    """The runs of True in ``free`` lasting at least ``least`` seconds."""
    edges = np.diff(np.concatenate([[0], free.astype(int), [0]]))
    starts, ends = np.flatnonzero(edges == 1), np.flatnonzero(edges == -1)
    return int(((ends - starts) * dt >= least).sum())


def measure(planner, static, n: int, seed: int, robot, seconds: float) -> tuple:
    cfg = SimConfig(people=n, seed=seed, people_model="walkers")
    agents = Agents(static, cfg, np.random.default_rng(seed), planner.roadmap, robot)
    steps = round(seconds / cfg.dt)
    touching = near = 0
    free = np.zeros(steps, dtype=bool)
    for k in range(steps):
        agents.step(k * cfg.dt, cfg.dt, robot, ROBOT_RADIUS)
        gap = np.hypot(*(agents.pos - robot).T) - agents.radius - ROBOT_RADIUS
        touching += int((gap < 1e-3).sum())
        near += int((gap < 0.3).sum())
        free[k] = bool((np.hypot(*(agents.pos - GAP).T) > 0.5).all())
    spells = clear_spells(free, cfg.dt, 1.5) / seconds * 100.0
    return touching / steps, near / steps, float(free.mean()), spells


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--people", type=int, nargs="+", default=[10, 20])
    ap.add_argument("--seeds", type=int, default=5)
    ap.add_argument("--seconds", type=float, default=200.0)
    args = ap.parse_args()
    scenario = load_scenario(ROOT / "examples" / "tb3_sandbox.mission")
    planner = ScenarioPlanner(scenario)
    static = StaticMap.from_workspace(planner.workspace)
    print(
        f"TurtleBot3 sandbox, walkers who ignore the robot, seeds 1-{args.seeds}, "
        f"{args.seconds:g} s each, the robot standing still"
    )
    print(
        f"{'people':>6} | {'robot at':<16} | touching | within 0.3 m | "
        f"gap clear | clear spells >= 1.5 s per 100 s"
    )
    for n in args.people:
        for name, robot in POINTS.items():
            rows = [
                measure(planner, static, n, s, robot, args.seconds)
                for s in range(1, args.seeds + 1)
            ]
            t, w, f, c = np.mean(rows, axis=0)
            print(f"{n:>6} | {name:<16} | {t:8.2f} | {w:12.2f} | {f:8.0%} | {c:.1f}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())

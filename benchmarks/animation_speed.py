"""Animation speed: seconds of simulation against seconds of writing the GIF
(and the trajectory plot) for the README's showcase,
``missionplan simulate examples/office_mission7.mission --people 15 --animate run.gif``.

    python benchmarks/animation_speed.py [--people 15] [--seeds 1 2 3] [--csv out.csv]

The plan (roadmap, costs, GA) is made once and is not timed. "simulate" is
the whole ``simulate`` call as the command makes it (the run among people and
the same run with nobody about, for the time ratio); "loop" is the run's own
simulation loop (``metrics.wall_time``); "animate" is ``animate_run`` writing
the GIF; "plot" is ``plot_run`` writing the PNG. Target: writing the
animation takes at most a small multiple (3x) of the simulation.
"""

from __future__ import annotations

import argparse
import csv
import os
import sys
import tempfile
import time
from pathlib import Path

os.environ.setdefault("SKBUILD_EDITABLE_VERBOSE", "0")

from missionplan.planning import ScenarioPlanner
from missionplan.scenario import load_scenario
from missionplan.sim import SimConfig, simulate
from missionplan.sim.animate import animate_run, plot_run

ROOT = Path(__file__).resolve().parents[1]
TARGET = 3.0


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--scenario", default=str(ROOT / "examples" / "office_mission7.mission"))
    ap.add_argument("--people", type=int, default=15)
    ap.add_argument("--seeds", type=int, nargs="+", default=[1, 2, 3])
    ap.add_argument("--csv", metavar="FILE")
    ap.add_argument("--keep", metavar="DIR", help="keep the GIFs and PNGs in DIR")
    args = ap.parse_args(argv)

    import matplotlib

    matplotlib.use("Agg")
    from PIL import Image

    sc = load_scenario(args.scenario)
    t0 = time.perf_counter()
    planned = ScenarioPlanner(sc).plan(seed=1)
    print(
        f"plan: {' '.join(planned.plan)} (cost {planned.cost:.1f} m), "
        f"made in {time.perf_counter() - t0:.2f} s (not timed below)"
    )
    out_dir = args.keep or tempfile.mkdtemp(prefix="mp_anim_")
    os.makedirs(out_dir, exist_ok=True)
    rows = []
    for seed in args.seeds:
        t0 = time.perf_counter()
        run = simulate(sc, SimConfig(people=args.people, seed=seed), planned=planned)
        t_sim = time.perf_counter() - t0
        gif = os.path.join(out_dir, f"run_{seed}.gif")
        png = os.path.join(out_dir, f"run_{seed}.png")
        t0 = time.perf_counter()
        frames = animate_run(run, gif)
        t_anim = time.perf_counter() - t0
        t0 = time.perf_counter()
        plot_run(run, png)
        t_plot = time.perf_counter() - t0
        with Image.open(gif) as im:
            size = im.size
        rows.append(
            {
                "seed": seed,
                "people": args.people,
                "sim_time_s": round(run.metrics.time, 1),
                "simulate_s": round(t_sim, 3),
                "loop_s": round(run.metrics.wall_time, 3),
                "animate_s": round(t_anim, 3),
                "plot_s": round(t_plot, 3),
                "frames": frames,
                "width_px": size[0],
                "height_px": size[1],
                "gif_kb": round(os.path.getsize(gif) / 1024),
                "ratio": round(t_anim / t_sim, 2),
            }
        )
        r = rows[-1]
        print(
            f"seed {seed}: simulate {t_sim:.2f} s (loop {r['loop_s']:.2f} s, "
            f"{r['sim_time_s']:.0f} s simulated); animation {t_anim:.2f} s "
            f"({frames} frames, {size[0]}x{size[1]} px, {r['gif_kb']} kB) = "
            f"{r['ratio']:.2f}x the simulation; plot {t_plot:.2f} s"
        )
    sim = sum(r["simulate_s"] for r in rows)
    anim = sum(r["animate_s"] for r in rows)
    ratio = anim / sim
    print(
        f"overall: writing the animation takes {ratio:.2f}x the simulation "
        f"(target <= {TARGET:g}x): {'OK' if ratio <= TARGET else 'ABOVE'}"
    )
    if not args.keep:
        print(f"(pictures in {out_dir})")
    if args.csv:
        with open(args.csv, "w", newline="") as f:
            w = csv.DictWriter(f, fieldnames=list(rows[0]))
            w.writeheader()
            w.writerows(rows)
    return 0 if ratio <= TARGET else 1


if __name__ == "__main__":
    sys.exit(main())

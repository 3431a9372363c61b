"""Is the parallel mode (islands in threads) faster to the same quality? (issue 4)

For each instance and seed the default GA preset runs once with one thread
and once with ``--threads`` threads (default 2), both stopped by the same
clock. From each run's per-generation history (time, best cost) the script
reads the first time the best cost is within 1 %, 0.5 %, 0.1 % and 0 % of the
reference cost, which is the known optimum for TSPLIB / GTSPLIB instances and
the best cost of any run for the generator's missions (marked ``best-seen``).
It prints, per instance and thread count, how many runs reached each level
and the median time to it (runs that never reached it count as the full
budget, so the median is an upper bound when some did not), and the median
final gap; it writes ``parallel_<budget>s.csv`` (one row per run) and
``parallel_<budget>s.md`` to ``--out`` and ``parallel_<budget>s.png`` to
``--img-dir`` (``--from-csv`` redraws the plot from an earlier CSV).

Run it on an otherwise idle machine: two threads on two cores only help when
both cores are free. Example::

    python benchmarks/quality/parallel.py --time 10 --seeds 5
"""

from __future__ import annotations

import argparse
import math
import os
import statistics
from pathlib import Path

from quality import (  # this folder's other script (on sys.path as the script's own folder)
    _read,
    _write,
)

import missionplan
from missionplan.bench import generator, tsplib

HERE = Path(__file__).resolve().parent
LEVELS = (0.01, 0.005, 0.001, 0.0)
TSP = ("ch150", "kroA200", "pr226")
GTSP = ("40kroa200", "46pr226")  # smallest cluster of one node: one start
MISSIONS = (("staged", 100), ("mixed", 100), ("and-of-ors", 100), ("tour", 120))


def _problems(args):
    root = tsplib.benchmarks_dir()
    optima = tsplib.known_optima(root) if root is not None else {}
    out = []
    for name in args.tsp.split(","):
        if name and name in optima:
            inst = tsplib.read(root / optima[name]["file"])
            out.append((name, tsplib.tsp_problem(inst), float(optima[name]["value"]), inst, 0))
    for name in args.gtsp.split(","):
        if name and name in optima:
            inst = tsplib.read(root / optima[name]["file"])
            # One start node (the first of the smallest cluster); the GTSP
            # optimum is the reference only when that cluster has no other node.
            problems = tsplib.gtsp_problems(inst)
            start, p = problems[0]
            ref = float(optima[name]["value"]) if len(problems) == 1 else None
            out.append((name, p, ref, inst, start))
    for item in args.missions.split(","):
        if item:
            shape, n = item.rsplit(":", 1)
            p = generator.random_problem(int(n), 1, shape)
            out.append((f"{shape}-{n}", p, None, None, None))
    return out


def _time_to(history, target: float, budget: float) -> float | None:
    for h in history:
        if h.best_cost <= target:
            return h.elapsed
    return None


def main(argv=None) -> None:
    ap = argparse.ArgumentParser(
        description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter
    )
    ap.add_argument("--time", type=float, default=10.0, help="seconds per run")
    ap.add_argument("--seeds", type=int, default=5)
    ap.add_argument("--threads", type=int, default=2)
    ap.add_argument("--tsp", default=",".join(TSP))
    ap.add_argument("--gtsp", default=",".join(GTSP))
    ap.add_argument(
        "--missions",
        default=",".join(f"{s}:{n}" for s, n in MISSIONS),
        help="generator missions as shape:sites, seed 1",
    )
    ap.add_argument("--out", type=Path, default=HERE / "results")
    ap.add_argument("--img-dir", type=Path, default=None, help="PNG directory (default: --out)")
    ap.add_argument(
        "--from-csv",
        action="store_true",
        help="rewrite the report and plot from parallel_<time>s.csv without running",
    )
    args = ap.parse_args(argv)
    if args.from_csv:
        return _from_csv(args)
    os.environ.setdefault("SKBUILD_EDITABLE_VERBOSE", "0")
    from missionplan.bench.common import machine

    where = machine()
    counts = sorted({1, args.threads})
    rows = []
    for name, p, opt, inst, start in _problems(args):
        runs = []
        for threads in counts:
            for seed in range(1, args.seeds + 1):
                r = missionplan.solve(
                    p, solver="ga", seed=seed, time_limit=args.time, threads=threads
                )
                final = r.cost if r.valid else math.inf
                if inst is not None and r.valid:  # tour length from the instance (TSPLIB rules)
                    final = tsplib.tour_cost_of_plan(inst, start, r.plan)
                runs.append((threads, seed, r, final))
                print(
                    f"  {name} threads={threads} seed={seed}: {final:.6g} ({r.generations} generations)",
                    flush=True,
                )
        ref = opt if opt is not None else min(f for *_, f in runs)
        for threads, seed, r, final in runs:
            row = {
                "instance": name,
                "reference": ref,
                "reference_kind": "optimum" if opt is not None else "best-seen",
                "threads": threads,
                "seed": seed,
                "final_cost": final,
                "final_gap": final / ref - 1,
                "generations": r.generations,
            }
            # The history holds the search's own costs; on TSPLIB missions they
            # equal the tour length up to the instance's rounding, which the
            # converter makes exact (nint distances in the matrix).
            for lv in LEVELS:
                row[f"t_{100 * lv:g}%"] = _time_to(
                    r.history, ref * (1 + lv) + 1e-9 * abs(ref), args.time
                )
            rows.append(row)
    csv_path = args.out / f"parallel_{args.time:g}s.csv"
    _write(csv_path, rows)
    levels = [f"within {100 * lv:g} %" for lv in LEVELS]
    head = ["instance", "reference", "threads", *levels, "median final gap", "generations"]
    lines = [
        (
            f"`python benchmarks/quality/parallel.py --time {args.time:g} --seeds {args.seeds}"
            f" --threads {args.threads}`; {where}"
        ),
        "",
        "| " + " | ".join(head) + " |",
        "|" + "---|" * len(head),
    ]
    for name in dict.fromkeys(r["instance"] for r in rows):
        for threads in counts:
            sel = [r for r in rows if r["instance"] == name and r["threads"] == threads]
            cells = [name, f"{sel[0]['reference']:.6g} ({sel[0]['reference_kind']})", str(threads)]
            for lv in LEVELS:
                ts = [r[f"t_{100 * lv:g}%"] for r in sel]
                hit = [t for t in ts if t is not None]
                med = statistics.median([t if t is not None else args.time for t in ts])
                cells.append(
                    f"{len(hit)}/{len(ts)}, {med:.2f} s" + ("" if len(hit) == len(ts) else "+")
                )
            cells.append(f"{100 * statistics.median(r['final_gap'] for r in sel):.3f} %")
            cells.append(f"{statistics.median(r['generations'] for r in sel):.0f}")
            lines.append("| " + " | ".join(cells) + " |")
    lines += [
        "",
        (
            "Each level: runs that reached it / runs, median time to reach it (a `+`: some runs "
            "never did and count as the full budget)."
        ),
    ]
    md = "\n".join(lines) + "\n"
    (args.out / f"parallel_{args.time:g}s.md").write_text(md)
    print(md)
    _plot(rows, args)


def _from_csv(args) -> None:
    rows = _read(
        args.out / f"parallel_{args.time:g}s.csv",
        "run without --from-csv first, with the same --time",
    )
    for r in rows:
        r["threads"] = int(r["threads"])
        for lv in LEVELS:
            k = f"t_{100 * lv:g}%"
            r[k] = float(r[k]) if r[k] else None
    _plot(rows, args)


def _plot(rows, args) -> None:
    """One panel per level: the median time to reach it per instance, one bar
    per thread count (a hatched bar: some runs never reached it)."""
    from matplotlib.patches import Patch

    from missionplan.bench.common import pyplot

    plt = pyplot()
    names = list(dict.fromkeys(r["instance"] for r in rows))
    counts = sorted({r["threads"] for r in rows})
    fig, axes = plt.subplots(1, len(LEVELS), figsize=(4.2 * len(LEVELS), 3.6), sharey=True)
    width = 0.8 / len(counts)
    for ax, lv in zip(axes, LEVELS):
        key = f"t_{100 * lv:g}%"
        for k, th in enumerate(counts):
            meds, partial = [], []
            for name in names:
                ts = [r[key] for r in rows if r["instance"] == name and r["threads"] == th]
                meds.append(statistics.median([t if t is not None else args.time for t in ts]))
                partial.append(any(t is None for t in ts))
            xs = [i + (k - (len(counts) - 1) / 2) * width for i in range(len(names))]
            bars = ax.bar(xs, meds, width, color=f"C{k}")
            for b, part in zip(bars, partial):
                if part:
                    b.set_hatch("//")
        ax.set_yscale("log")
        ax.set_title(f"time to within {100 * lv:g} % (median)")
        ax.set_xticks(range(len(names)))
        ax.set_xticklabels(names, rotation=60, ha="right", fontsize=7)
        ax.legend(
            handles=[
                Patch(color=f"C{k}", label=f"{th} thread{'s' if th > 1 else ''}")
                for k, th in enumerate(counts)
            ]
            + [
                Patch(facecolor="white", edgecolor="black", hatch="//", label="some runs never did")
            ],
            fontsize=7,
        )
    axes[0].set_ylabel("seconds")
    fig.tight_layout()
    path = (args.img_dir or args.out) / f"parallel_{args.time:g}s.png"
    path.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(path, dpi=110)
    plt.close(fig)
    print(f"wrote {path}")


if __name__ == "__main__":
    main()

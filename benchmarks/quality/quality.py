"""Solution quality of the GA's default preset against proven optima (issue 4).

Three suites, each printing its figures and writing a CSV to
``benchmarks/quality/results/`` (or ``--out``):

- ``missions``: the generator's random missions (``missionplan.bench.generator``)
  of every shape and up to 40 sites whose optimum ``exact`` proves within
  ``--exact-time``; the default preset runs ``--time`` seconds per mission
  (target: optimum on >= 95 %, mean gap <= 0.5 % at 2 s). Optima are cached in
  ``mission_optima.csv``.
- ``tsp``: TSPLIB instances of ``--min-n`` to ``--max-n`` cities as missions
  (target: mean gap <= 1 % at 10 s).
- ``gtsp``: GTSPLIB instances of up to ``--max-n`` nodes as missions, the best
  over the smallest cluster's start nodes, each start with the full budget, as
  in ``missionplan bench public`` (targets: <= 3 % at 1 s, <= 1 % at 10 s).

``--paper`` also runs the paper preset at the same time per run (the default
must never be worse); ``--peers ortools,elkai`` runs OR-Tools and LKH on the
missions they can express (``tour``: both; ``and-of-ors``: OR-Tools), and the
suite writes a report by shape and size (``missions_<time>s.md``). ``--threads N`` passes threads to the solver where the
installed core supports it. Examples::

    python benchmarks/quality/quality.py missions --time 2 --seeds 3
    python benchmarks/quality/quality.py tsp --time 10
    python benchmarks/quality/quality.py gtsp --time 1 --max-n 200 --paper
"""

from __future__ import annotations

import argparse
import csv
import math
import os
import statistics
import sys
import time
from pathlib import Path

import missionplan
from missionplan.bench import generator, tsplib

HERE = Path(__file__).resolve().parent
SHAPES = ("tour", "and-of-ors", "errand", "mixed", "staged")


def _write(path: Path, rows: list[dict]) -> None:
    path.parent.mkdir(parents=True, exist_ok=True)
    cols: list[str] = []
    for r in rows:
        cols += [k for k in r if k not in cols]
    with open(path, "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=cols)
        w.writeheader()
        w.writerows(rows)
    print(f"wrote {path}")


def _read(path: Path, hint: str) -> list[dict]:
    """The rows of a CSV this script wrote, or a clear exit when it is missing."""
    if not path.exists():
        raise SystemExit(f"{path}: not found ({hint})")
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


def _run(problem, preset: str, seed: int, time_limit: float, threads: int):
    kwargs = dict(solver="ga", preset=preset, seed=seed, time_limit=time_limit)
    if threads > 1:
        kwargs["threads"] = threads
    t0 = time.perf_counter()
    r = missionplan.solve(problem, **kwargs)
    wall = time.perf_counter() - t0
    # Time to the best plan: the first generation whose best equals the final.
    t_best = None
    if r.valid:
        for h in r.history:
            if h.best_cost <= r.cost + 1e-9 * (1 + abs(r.cost)):
                t_best = h.elapsed
                break
        if t_best is None:  # the final post-processing found it, at the end
            t_best = wall
    return r, wall, t_best


def _gap(cost: float | None, optimum: float) -> float:
    if cost is None:
        return math.inf
    return cost / optimum - 1.0 if optimum > 0 else (0.0 if cost <= 1e-9 else math.inf)


def _summary(label: str, gaps: list[float], hit_tol: float = 1e-9) -> str:
    if not gaps:
        return f"{label}: no runs"
    # A negative gap (a plan cheaper than the known optimum) happens on the
    # public instances whose costs break the triangle inequality: a mission
    # may pass through nodes the GTSP/TSP tour may not, so the mission's
    # optimum is lower. It counts as 0 in the mean.
    below = sum(g < -1e-9 for g in gaps)
    gaps = [max(g, 0.0) for g in gaps]
    hits = sum(g <= hit_tol for g in gaps)
    finite = [g for g in gaps if math.isfinite(g)]
    mean = statistics.fmean(finite) if len(finite) == len(gaps) else math.inf
    worst = max(gaps)
    return (
        f"{label}: {len(gaps)} runs, optimum {hits}/{len(gaps)} = {100 * hits / len(gaps):.1f} %, "
        f"mean gap {100 * mean:.3f} %, worst {100 * worst:.2f} %"
        + (f" ({below} below the known optimum, counted as 0)" if below else "")
    )


# -- missions -------------------------------------------------------------------------------


def _optima(path: Path, specs, exact_time: float) -> dict[tuple, float | None]:
    cache: dict[tuple, float | None] = {}
    if path.exists():
        with open(path, newline="") as f:
            for row in csv.DictReader(f):
                key = (row["shape"], int(row["sites"]), int(row["seed"]))
                cache[key] = float(row["optimum"]) if row["optimum"] else None
    changed = False
    for key in specs:
        if key in cache:
            continue
        shape, n, seed = key
        p = generator.random_problem(n, seed, shape)
        r = missionplan.solve(p, solver="exact", time_limit=exact_time)
        cache[key] = r.cost if r.optimal else None
        changed = True
        print(f"  exact {shape} {n} s{seed}: {cache[key]} ({r.time_s:.1f} s)", flush=True)
    if changed:
        rows = [
            {"shape": k[0], "sites": k[1], "seed": k[2], "optimum": "" if v is None else repr(v)}
            for k, v in sorted(cache.items())
        ]
        _write(path, rows)
    return cache


def _peer_run(peer: str, problem, time_limit: float):
    from missionplan.bench import peers

    r = peers.solve_mission(peer, problem, time_limit=time_limit)
    if r.get("skipped"):
        return None
    return r


# A plan within 1e-6 of the optimum counts as optimal: the peers work on
# integer costs (OR-Tools scaled to about 1e-8 per arc, LKH to about 1e-6).
HIT_TOL = 1e-6


def _hits(gaps: list[float], tol: float = HIT_TOL) -> int:
    return sum(g <= tol for g in gaps)


def _cell(rows: list[dict]) -> str:
    """hits/n, mean and worst gap over the runs with a plan (and how many
    ended without one), median time to the best plan."""
    if not rows:
        return "-"
    gaps = [max(r["gap"], 0.0) for r in rows]
    finite = [g for g in gaps if math.isfinite(g)]
    tb = [
        r["time_to_best_s"]
        for r in rows
        if r["time_to_best_s"] is not None and math.isfinite(r["gap"])
    ]
    med = f"{statistics.median(tb):.2g} s" if tb else "-"
    if not finite:
        return f"0/{len(gaps)}, no plan"
    out = f"{_hits(gaps)}/{len(gaps)}, {100 * statistics.fmean(finite):.2f} %, {100 * max(finite):.2f} %, {med}"
    if len(finite) < len(gaps):
        out += f"; no plan on {len(gaps) - len(finite)}"
    return out


def _report(
    rows: list[dict], solvers: list[str], shapes: list[str], sizes: list[int], header: str
) -> str:
    """Markdown: one row per shape and size (and per shape over all sizes),
    one column per solver."""
    lines = [
        header,
        "",
        "| shape | sites | missions | " + " | ".join(solvers) + " |",
        "|---|---:|---:|" + "---|" * len(solvers),
    ]
    for shape in shapes:
        for n in sizes + [None]:
            sel = [r for r in rows if r["shape"] == shape and (n is None or r["sites"] == n)]
            if not sel:
                continue
            missions = len({(r["sites"], r["seed"]) for r in sel})
            cells = [_cell([r for r in sel if r["solver"] == sv]) for sv in solvers]
            label = str(n) if n is not None else "**all**"
            lines.append(f"| {shape} | {label} | {missions} | " + " | ".join(cells) + " |")
    sel = rows
    cells = [_cell([r for r in sel if r["solver"] == sv]) for sv in solvers]
    lines.append(
        f"| **all** | | {len({(r['shape'], r['sites'], r['seed']) for r in sel})} | "
        + " | ".join(cells)
        + " |"
    )
    lines += [
        "",
        (
            "Each cell: optimum hits (within 1e-6 of the proven optimum) / runs, mean gap, "
            "worst gap, median time to the best plan (elkai reports only its total time)."
        ),
    ]
    return "\n".join(lines) + "\n"


def _plot(rows: list[dict], solvers: list[str], shapes: list[str], path: Path) -> None:
    """One panel per shape: mean gap (over runs with a plan) against size,
    a line per solver; the share of runs at the optimum in the legend."""
    from missionplan.bench.common import pyplot

    plt = pyplot()
    fig, axes = plt.subplots(
        1, len(shapes), figsize=(3.2 * len(shapes), 3.2), sharey=True, squeeze=False
    )
    for ax, shape in zip(axes[0], shapes):
        for k, sv in enumerate(solvers):
            sel = [r for r in rows if r["shape"] == shape and r["solver"] == sv]
            if not sel:
                continue
            sizes = sorted({r["sites"] for r in sel})
            ys = []
            for n in sizes:
                gs = [
                    max(r["gap"], 0.0) for r in sel if r["sites"] == n and math.isfinite(r["gap"])
                ]
                ys.append(100 * statistics.fmean(gs) if gs else math.nan)
            hits = _hits([max(r["gap"], 0.0) for r in sel])
            ax.plot(sizes, ys, "o-", color=f"C{k}", label=f"{sv} ({hits}/{len(sel)} optimal)")
        ax.set_title(shape)
        ax.set_xlabel("sites")
        ax.legend(fontsize=7)
    axes[0][0].set_ylabel("mean gap to the optimum (%)")
    fig.tight_layout()
    path.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(path, dpi=110)
    plt.close(fig)
    print(f"wrote {path}")


def missions(args) -> None:
    sizes = [int(x) for x in args.sizes.split(",")]
    shapes = args.shapes.split(",")
    peers = [x for x in args.peers.split(",") if x]
    specs = [(sh, n, s) for sh in shapes for n in sizes for s in range(1, args.seeds + 1)]
    optima = _optima(args.out / "mission_optima.csv", specs, args.exact_time)
    presets = ["default"] + (["paper"] if args.paper else [])
    where = _machine()  # the load average at the start
    rows = []
    skipped: set[str] = set()
    for shape, n, s in specs:
        opt = optima.get((shape, n, s))
        if opt is None:
            continue
        p = generator.random_problem(n, s, shape)
        base = {"shape": shape, "sites": n, "seed": s, "optimum": opt}
        for preset in presets:
            r, wall, t_best = _run(p, preset, args.run_seed, args.time, args.threads)
            g = _gap(r.cost, opt)
            rows.append(
                dict(
                    base,
                    solver=preset,
                    cost=r.cost,
                    gap=g,
                    time_s=wall,
                    time_to_best_s=t_best,
                    generations=r.generations,
                )
            )
            if preset == "default" and g > 1e-9:
                print(f"  miss {shape} {n} s{s}: {r.cost} vs {opt} (+{100 * g:.2f} %)", flush=True)
        for peer in peers:
            r = _peer_run(peer, p, args.time)
            if r is None:
                skipped.add(peer)
                continue
            rows.append(
                dict(
                    base,
                    solver=peer,
                    cost=r["cost"],
                    gap=_gap(r["cost"], opt),
                    time_s=r["time_s"],
                    time_to_best_s=r["time_to_best_s"],
                    generations=None,
                )
            )
        print(f"  {shape} {n} s{s} done", flush=True)
    _write(args.out / f"missions_{args.time:g}s.csv", rows)
    solvers = presets + [pe for pe in peers if any(r["solver"] == pe for r in rows)]
    for sv in solvers:
        for shape in shapes:
            print(
                _summary(
                    f"{sv:8s} {shape:11s}",
                    [r["gap"] for r in rows if r["solver"] == sv and r["shape"] == shape],
                )
            )
        print(_summary(f"{sv:8s} all        ", [r["gap"] for r in rows if r["solver"] == sv]))
    if args.paper:
        by = {(r["shape"], r["sites"], r["seed"], r["solver"]): r["gap"] for r in rows}
        worse = [k[:3] for k in by if k[3] == "default" and by[k] > by[k[:3] + ("paper",)] + 1e-9]
        print(f"default worse than paper on {len(worse)} missions {worse[:10]}")
    header = (
        f"`python benchmarks/quality/quality.py missions --time {args.time:g} --seeds {args.seeds}"
        f" --sizes {args.sizes}"
        + (" --paper" if args.paper else "")
        + (f" --peers {args.peers}" if peers else "")
        + (f" --threads {args.threads}" if args.threads > 1 else "")
        + f"`: {args.time:g} s per run, run seed {args.run_seed}; {where}"
    )
    md = _report(rows, solvers, shapes, sizes, header)
    if skipped:
        md += "\nPeers run only on the TSP- and GTSP-shaped missions (`tour`, `and-of-ors`).\n"
    path = args.out / f"missions_{args.time:g}s.md"
    path.write_text(md)
    print(md)
    print(f"wrote {path}")
    _plot(
        rows, solvers, shapes, (args.img_dir or args.out) / f"quality_missions_{args.time:g}s.png"
    )


def report(args) -> None:
    """Rewrites the report of an earlier missions run from its CSV; the
    header's machine line is kept from the old report."""
    path = args.out / f"missions_{args.time:g}s.csv"
    rows = _read(path, "run the missions suite first, with the same --time")
    for r in rows:
        r["sites"] = int(r["sites"])
        r["gap"] = float(r["gap"])
        r["time_to_best_s"] = float(r["time_to_best_s"]) if r["time_to_best_s"] else None
    sizes = sorted({r["sites"] for r in rows})
    shapes = list(dict.fromkeys(r["shape"] for r in rows))
    solvers = list(dict.fromkeys(r["solver"] for r in rows))
    md_path = args.out / f"missions_{args.time:g}s.md"
    header = md_path.read_text().splitlines()[0] if md_path.exists() else f"from {path.name}"
    md = _report(rows, solvers, shapes, sizes, header)
    if any(sv in ("ortools", "elkai") for sv in solvers):
        md += "\nPeers run only on the TSP- and GTSP-shaped missions (`tour`, `and-of-ors`).\n"
    md_path.write_text(md)
    print(md)
    _plot(
        rows, solvers, shapes, (args.img_dir or args.out) / f"quality_missions_{args.time:g}s.png"
    )


def _machine() -> str:
    try:
        from missionplan.bench.common import machine

        return machine()
    except Exception:
        return ""


# -- TSPLIB / GTSPLIB -----------------------------------------------------------------------


def public(args, family: str) -> None:
    root = tsplib.benchmarks_dir()
    if root is None:
        sys.exit("shared benchmarks not found: set MISSIONPLAN_BENCHMARKS")
    optima = tsplib.known_optima(root)
    names = [
        k
        for k, v in optima.items()
        if v["family"] == family and args.min_n <= int(v["nodes"]) <= args.max_n
    ]
    if args.instances:
        names = [n for n in names if n in args.instances.split(",")]
    names.sort(key=lambda k: int(optima[k]["nodes"]))
    rows, gaps = [], {}
    for name in names:
        row = optima[name]
        inst = tsplib.read(root / row["file"])
        problems = (
            [(0, tsplib.tsp_problem(inst))] if family == "tsp" else tsplib.gtsp_problems(inst)
        )
        opt = float(row["value"])
        for preset in ["default"] + (["paper"] if args.paper else []):
            best = None
            for start, p in problems:
                r, _wall, _t_best = _run(p, preset, args.run_seed, args.time, args.threads)
                if r.valid:
                    c = tsplib.tour_cost_of_plan(inst, start, r.plan)
                    best = c if best is None else min(best, c)
            g = _gap(best, opt)
            gaps.setdefault(preset, []).append(g)
            rows.append(
                {
                    "instance": name,
                    "nodes": row["nodes"],
                    "preset": preset,
                    "starts": len(problems),
                    "optimum": opt,
                    "cost": best,
                    "gap": g,
                    "time_s_per_start": args.time,
                }
            )
            print(f"  {name:12s} {preset:8s} {best} vs {opt:g}: +{100 * g:.2f} %", flush=True)
    _write(args.out / f"{family}_{args.time:g}s.csv", rows)
    for preset, gs in gaps.items():
        print(_summary(f"{family} {preset:8s}", gs))


def main(argv=None) -> None:
    ap = argparse.ArgumentParser(
        description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter
    )
    ap.add_argument(
        "suite",
        choices=["missions", "tsp", "gtsp", "report"],
        help="report: rewrite missions_<time>s.md from its CSV (with --time and the run's flags)",
    )
    ap.add_argument("--time", type=float, default=2.0, help="seconds per run")
    ap.add_argument("--paper", action="store_true", help="also run the paper preset at equal time")
    ap.add_argument(
        "--peers",
        default="",
        help="missions: comma-separated peers (ortools, elkai) on the "
        "TSP- and GTSP-shaped missions, same time per run",
    )
    ap.add_argument("--threads", type=int, default=1)
    ap.add_argument("--run-seed", type=int, default=1)
    ap.add_argument("--out", type=Path, default=HERE / "results")
    ap.add_argument(
        "--img-dir", type=Path, default=None, help="missions: PNG directory (default: --out)"
    )
    ap.add_argument("--sizes", default="8,12,16,20,30,40")
    ap.add_argument("--shapes", default=",".join(SHAPES))
    ap.add_argument("--seeds", type=int, default=4, help="missions per shape and size")
    ap.add_argument("--exact-time", type=float, default=30.0)
    ap.add_argument("--min-n", type=int, default=0)
    ap.add_argument("--max-n", type=int, default=200)
    ap.add_argument("--instances", default="", help="comma-separated instance names")
    args = ap.parse_args(argv)
    os.environ.setdefault("SKBUILD_EDITABLE_VERBOSE", "0")
    if args.suite == "missions":
        missions(args)
    elif args.suite == "report":
        report(args)
    else:
        if args.suite == "tsp" and args.min_n == 0:
            args.min_n = 51
        public(args, args.suite)


if __name__ == "__main__":
    main()

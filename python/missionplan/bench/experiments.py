"""The paper's experiments (Kala et al., CEC 2018, Sec. IV), on generated missions.

Each writes ``<name>.csv`` and ``bench_<name>.png`` and returns (and prints)
a summary table. ``quick`` runs finish in a few minutes on 2 cores.

- ``convergence`` (Fig. 6): the GA against local search alone on size-100
  missions, the best cost (normalised by the best any run found on that
  problem) against generations and against evaluations.
- ``runtime`` (Fig. 7): GA wall time against size, paper configuration
  (population 150, 100 generations), with a least-squares trend line.
- ``deviation`` (Figs. 8, 9): time to reach 0/10/20/40 % above the best known
  cost, and the deviation reached within fixed time budgets, by size.
- ``exact`` : ``ucs`` against ``exact``: time and states by size until each
  gives up.

"Local search alone" is the paper preset with a population of one: no
selection, crossover or mutation of a population, only the memetic step
(5 swap-and-replace mutations of the one genome per generation, each kept
when it is better), from a random permutation of the sites.
"""

from __future__ import annotations

import math
from typing import Any

from .common import Options, machine, mean, pyplot, say, table, write_csv
from .sweep import run_sweep

__all__ = ["EXPERIMENTS", "convergence", "deviation", "exact", "runtime"]


def _sweep(opts: Options, jobs: list[dict[str, Any]], workers: int | None = None):
    done = [0]

    def tick(i, row):
        done[0] += 1
        if opts.verbose and (done[0] % max(1, len(jobs) // 10) == 0 or done[0] == len(jobs)):
            print(f"  {done[0]}/{len(jobs)} runs", flush=True)

    return run_sweep(
        jobs,
        workers=workers if workers is not None else opts.workers,
        dask_scheduler=opts.dask_scheduler,
        on_row=tick,
    )


def _random(sites: int, seed: int, shape: str) -> dict[str, Any]:
    return {"kind": "random", "sites": sites, "seed": seed, "shape": shape}


# -- Fig. 6 -------------------------------------------------------------------


def convergence(opts: Options) -> str:
    # One task of 100 sites in either-groups: the GA has valid plans from the
    # first generation, so the curves compare convergence, not the search
    # for validity (staged missions of 100 sites are often still invalid
    # after 300 generations: try --shape staged).
    shape = opts.shape or "and-of-ors"
    problems = 2 if opts.quick else 5
    seeds = opts.seeds or (3 if opts.quick else 10)
    generations = 300 if opts.quick else 1000
    # The paper's GA against its local search alone, both in the paper preset
    # (unchanged paper algorithm); the default preset (a different, stronger
    # search) for reference, over fewer generations (it is far slower per
    # generation).
    methods: dict[str, tuple[dict[str, Any], int]] = {
        "ga (paper)": ({"preset": "paper", "population": 150}, generations),
        "local search alone (paper, pop. 1)": ({"preset": "paper", "population": 1}, generations),
        "ga (default preset)": ({"population": 150}, min(generations, 200)),
    }
    jobs = [
        {
            "problem": _random(100, 1000 + p, shape),
            "solve": {"solver": "ga", "seed": s, "generations": gens, **kw},
            "tags": {"method": m},
            "history": True,
        }
        for p in range(problems)
        for m, (kw, gens) in methods.items()
        for s in range(1, seeds + 1)
    ]
    say(
        opts,
        f"convergence: {len(jobs)} runs, size 100, {shape} missions, {generations} generations",
    )
    rows = _sweep(opts, jobs)
    best: dict[Any, Any] = {}
    for r in rows:
        if r["valid"]:
            key = r["problem_seed"]
            best[key] = min(best.get(key, math.inf), r["cost"])
    curves: dict[str, list[list[float]]] = {m: [] for m in methods}
    evals: dict[str, list[list[tuple[int, float]]]] = {m: [] for m in methods}
    out = []
    for r in rows:
        ref = best.get(r["problem_seed"], math.nan)
        curve = [math.nan] * (generations + 1)
        ev = []
        for gen, cost, _elapsed, n_eval in r["history"]:
            if math.isfinite(cost):
                ev.append((n_eval, cost / ref))
                for g in range(int(gen), r["generations"] + 1):
                    curve[g] = cost / ref
        curves[r["method"]].append(curve)
        evals[r["method"]].append(ev)
        for g in range(0, generations + 1, max(1, generations // 20)):
            out.append(
                {
                    "method": r["method"],
                    "problem_seed": r["problem_seed"],
                    "seed": r["seed"],
                    "generation": g,
                    "normalised_cost": curve[g],
                }
            )
        out.append(
            {
                "method": r["method"],
                "problem_seed": r["problem_seed"],
                "seed": r["seed"],
                "generation": "final",
                "normalised_cost": (r["cost"] or math.nan) / ref,
                "evaluations": r["evaluations"],
            }
        )
    write_csv(opts.out / "convergence.csv", out)

    plt = pyplot()
    fig, (a1, a2) = plt.subplots(1, 2, figsize=(11, 4))
    summary = []
    for k, (m, cs) in enumerate(curves.items()):
        gens = list(range(generations + 1))
        avg = [mean([c[g] for c in cs if math.isfinite(c[g])]) for g in gens]
        a1.plot(gens, avg, color=f"C{k}", label=f"{m}")
        for ev in evals[m]:
            if ev:
                a2.step(
                    [e for e, _ in ev], [c for _, c in ev], where="post", alpha=0.4, color=f"C{k}"
                )
        a2.plot([], [], color=f"C{k}", label=m)
        first = [next((g for g in gens if math.isfinite(c[g])), None) for c in cs]
        finals = [r for r in rows if r["method"] == m]
        summary.append(
            [
                m,
                len(cs),
                f"{sum(r['valid'] for r in finals) / len(finals):.0%}",
                mean([f for f in first if f is not None]),
                avg[min(50, generations)],
                avg[min(100, generations)],
                avg[-1],
                mean(
                    [
                        (r["cost"] or math.nan) / best.get(r["problem_seed"], math.nan)
                        for r in finals
                    ]
                ),
                mean([r["evaluations"] / max(1, r["generations"]) for r in finals]),
            ]
        )
    a1.set_xlabel("generation")
    a1.set_ylabel("best cost / best found on the problem")
    a1.set_title(f"Convergence, {shape} missions of 100 sites (mean over valid runs)")
    a1.legend()
    a2.set_xscale("log")
    a2.set_xlabel("evaluations")
    a2.set_ylabel("normalised best cost")
    a2.set_title("Per run, against evaluations")
    a2.legend()
    fig.tight_layout()
    fig.savefig(opts.images / "bench_convergence.png", dpi=110)
    plt.close(fig)
    return table(
        [
            "method",
            "runs",
            "valid at end",
            "first valid gen",
            "norm. cost g50",
            "g100",
            f"g{generations}",
            "final (post-processed)",
            "evals/gen",
        ],
        summary,
    )


# -- Fig. 7 -------------------------------------------------------------------


def runtime(opts: Options) -> str:
    import numpy as np

    shapes = [opts.shape] if opts.shape else ["staged", "and-of-ors"]
    seeds = opts.seeds or (3 if opts.quick else 10)
    sizes = list(range(10, 101, 10))
    jobs = [
        {
            "problem": _random(n, 2000 + s, shape),
            "solve": {
                "solver": "ga",
                "seed": s,
                "preset": "paper",
                "population": 150,
                "generations": 100,
            },
            "tags": {"shape": shape},
        }
        for shape in shapes
        for n in sizes
        for s in range(1, seeds + 1)
    ]
    say(
        opts,
        f"runtime: {len(jobs)} runs (paper preset: population 150, 100 generations), one process",
    )
    rows = _sweep(opts, jobs, workers=1)  # timings: never two runs at once
    write_csv(
        opts.out / "runtime.csv",
        rows,
        [
            "shape",
            "problem_sites",
            "problem_seed",
            "seed",
            "num_tasks",
            "time_s",
            "valid",
            "cost",
            "evaluations",
            "generations",
        ],
    )
    plt = pyplot()
    fig, ax = plt.subplots(figsize=(7, 4.5))
    t_rows, trends = [], []
    for k, shape in enumerate(shapes):
        by = {
            n: [r for r in rows if r["problem_sites"] == n and r["shape"] == shape] for n in sizes
        }
        # The median: robust to other processes' load spikes on a shared machine.
        ms = [1000 * float(np.median([r["time_s"] for r in by[n]])) for n in sizes]
        slope, icpt = np.polyfit(sizes, ms, 1)
        pred = np.polyval([slope, icpt], sizes)
        r2 = 1 - float(
            np.sum((np.array(ms) - pred) ** 2) / np.sum((np.array(ms) - np.mean(ms)) ** 2)
        )
        ax.scatter(
            [r["problem_sites"] for r in rows if r["shape"] == shape],
            [1000 * r["time_s"] for r in rows if r["shape"] == shape],
            s=8,
            alpha=0.35,
            color=f"C{k}",
        )
        ax.plot(sizes, ms, "o-", color=f"C{k}", label=f"{shape}: median")
        ax.plot(
            sizes,
            pred,
            "--",
            color=f"C{k}",
            label=f"{shape}: trend {slope:.3f} ms/site {icpt:+.2f} ms (R² {r2:.2f})",
        )
        trends.append(f"{shape}: time = {slope:.4f} ms x sites {icpt:+.3f} ms, R² = {r2:.3f}")
        t_rows += [
            [
                shape,
                n,
                len(by[n]),
                ms[i],
                1000 * max(r["time_s"] for r in by[n]),
                f"{sum(r['valid'] for r in by[n])}/{len(by[n])}",
                mean([r["evaluations"] for r in by[n]]),
            ]
            for i, n in enumerate(sizes)
        ]
    ax.set_xlabel("problem size (sites)")
    ax.set_ylabel("GA wall time (ms)")
    ax.set_title("GA run time, population 150, 100 generations (paper preset)")
    ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(opts.images / "bench_runtime.png", dpi=110)
    plt.close(fig)
    t = table(
        ["shape", "sites", "runs", "median time (ms)", "max (ms)", "valid", "evaluations"], t_rows
    )
    return t + "\n\ntrend (least squares on the medians):\n" + "\n".join(trends)


# -- Figs. 8, 9 ---------------------------------------------------------------


def best_known(
    opts: Options,
    problems: list[dict[str, Any]],
    max_states: int,
    exact_time: float,
    ga_seeds: int,
    ga_time: float,
) -> dict[int, tuple[float, str]]:
    """Best known cost per problem (index): the exact optimum when ``exact``
    proves it, else the best of ``ga_seeds`` long GA runs ("ga-best")."""
    rows = _sweep(
        opts,
        [
            {
                "problem": p,
                "solve": {"solver": "exact", "max_states": max_states, "time_limit": exact_time},
            }
            for p in problems
        ],
    )
    known: dict[int, tuple[float, str]] = {}
    todo = []
    for i, r in enumerate(rows):
        if r["optimal"]:
            known[i] = (r["cost"], "optimal")
        else:
            todo.append(i)
    jobs = [
        {"problem": problems[i], "solve": {"solver": "ga", "seed": 100 + s, "time_limit": ga_time}}
        for i in todo
        for s in range(ga_seeds)
    ]
    ga = _sweep(opts, jobs) if jobs else []
    for k, i in enumerate(todo):
        costs = [r["cost"] for r in ga[k * ga_seeds : (k + 1) * ga_seeds] if r["valid"]]
        known[i] = (min(costs), "ga-best") if costs else (math.nan, "none")
    return known


def deviation(opts: Options) -> str:
    shape = opts.shape or "staged"
    sizes = [10, 20, 30, 50] if opts.quick else [10, 20, 30, 40, 50, 70, 100]
    per_size = 2 if opts.quick else 3
    seeds = opts.seeds or (3 if opts.quick else 5)
    budget = 2.0 if opts.quick else 10.0
    budgets = [0.01, 0.1, 0.5, 1.0, 2.0] if opts.quick else [0.01, 0.1, 1.0, 10.0]
    thresholds = [0.0, 0.1, 0.2, 0.4]
    problems = [_random(n, 3000 + k, shape) for n in sizes for k in range(per_size)]
    say(opts, f"deviation: best known costs for {len(problems)} problems")
    known = best_known(
        opts,
        problems,
        2_000_000 if opts.quick else 5_000_000,
        5.0 if opts.quick else 20.0,
        3,
        (3 if opts.quick else 2) * budget,
    )
    jobs = [
        {
            "problem": p,
            "solve": {"solver": "ga", "seed": s, "time_limit": b},
            "tags": {"problem_index": i, "budget": b},
            "history": b == budget,
        }
        for i, p in enumerate(problems)
        for s in range(1, seeds + 1)
        for b in budgets
    ]
    say(opts, f"deviation: {len(jobs)} GA runs, budgets {budgets} s")
    runs = _sweep(opts, jobs)
    # Fig. 9: the final (post-processed) cost of a separate run per budget.
    final = {(r["problem_index"], r["seed"], r["budget"]): r for r in runs}
    rows = [r for r in runs if r["budget"] == budget]
    for r in runs:  # a "ga-best" reference is the best of every GA run we made
        ref, status = known[r["problem_index"]]
        if status != "optimal" and r["valid"] and not r["cost"] >= ref:
            known[r["problem_index"]] = (r["cost"], "ga-best")
    out = []
    for r in rows:
        ref, status = known[r["problem_index"]]
        r["best_known"], r["best_known_status"] = ref, status
        for d in thresholds:
            # Fig. 8: from the longest run's history (the GA's best before its
            # final post-processing), or the first budget whose final plan
            # already reaches it, whichever is sooner.
            hit = next((e for _g, c, e, _n in r["history"] if c <= ref * (1 + d) + 1e-9), None)
            for b in budgets:
                f = final[(r["problem_index"], r["seed"], b)]
                if f["valid"] and f["cost"] <= ref * (1 + d) + 1e-9:
                    hit = min(hit, f["time_s"]) if hit is not None else f["time_s"]
                    break
            r[f"time_to_{int(d * 100)}pct"] = hit
        for b in budgets:
            f = final[(r["problem_index"], r["seed"], b)]
            r[f"dev_at_{b:g}s"] = (f["cost"] / ref - 1) if f["valid"] else math.inf
        r["final_dev"] = r[f"dev_at_{budget:g}s"]
        out.append(r)
    cols = (
        [
            "problem_sites",
            "problem_seed",
            "seed",
            "best_known",
            "best_known_status",
            "cost",
            "final_dev",
        ]
        + [f"time_to_{int(d * 100)}pct" for d in thresholds]
        + [f"dev_at_{b:g}s" for b in budgets]
    )
    write_csv(opts.out / "deviation.csv", out, cols)

    plt = pyplot()
    fig, (a1, a2) = plt.subplots(1, 2, figsize=(11, 4))
    t_rows = []
    for k, d in enumerate(thresholds):
        key = f"time_to_{int(d * 100)}pct"
        xs, med = [], []
        for n in sizes:
            rs = [r for r in out if r["problem_sites"] == n]
            ts = sorted(r[key] for r in rs if r[key] is not None)
            if ts:  # the median over the runs that reached it; the fraction as a label
                xs.append(n)
                med.append(ts[len(ts) // 2])
                if len(ts) < len(rs):
                    a1.annotate(
                        f"{len(ts)}/{len(rs)}",
                        (n, med[-1]),
                        fontsize=7,
                        color=f"C{k}",
                        xytext=(3, 3),
                        textcoords="offset points",
                    )
        a1.plot(xs, med, "o-", color=f"C{k}", label=f"{d:.0%}")
    for b in budgets:
        key = f"dev_at_{b:g}s"
        med = []
        for n in sizes:
            ds = sorted(r[key] for r in out if r["problem_sites"] == n)
            med.append(ds[len(ds) // 2])
        a2.plot(
            sizes, [100 * m if math.isfinite(m) else math.nan for m in med], "o-", label=f"{b:g} s"
        )
    for n in sizes:
        rs = [r for r in out if r["problem_sites"] == n]
        status = "/".join(sorted({r["best_known_status"] for r in rs}))
        row = [n, len(rs), status]
        for d in thresholds:
            ts = [r[f"time_to_{int(d * 100)}pct"] for r in rs]
            reached = [t for t in ts if t is not None]
            row.append(
                f"{len(reached)}/{len(ts)}, {sorted(reached)[len(reached) // 2]:.3g} s"
                if reached
                else f"0/{len(ts)}"
            )
        row += [100 * sorted(r[f"dev_at_{b:g}s"] for r in rs)[len(rs) // 2] for b in budgets]
        t_rows.append(row)
    a1.set_yscale("log")
    a1.set_xlabel("problem size (sites)")
    a1.set_ylabel("median time to reach (s), runs that did")
    a1.set_title("Time to reach a deviation from the best known")
    a1.legend(title="deviation")
    a2.set_xlabel("problem size (sites)")
    a2.set_ylabel("median deviation (%)")
    a2.set_title("Deviation within a time budget")
    a2.legend(title="budget")
    fig.tight_layout()
    fig.savefig(opts.images / "bench_deviation.png", dpi=110)
    plt.close(fig)
    return table(
        ["sites", "runs", "best known"]
        + [f"reach {d:.0%} (n, median)" for d in thresholds]
        + [f"dev % @{b:g}s" for b in budgets],
        t_rows,
    )


# -- exact solvers ------------------------------------------------------------


def exact(opts: Options) -> str:
    shapes = [opts.shape] if opts.shape else ["errand", "staged"]
    seeds = opts.seeds or (3 if opts.quick else 5)
    sizes = (
        list(range(4, 41, 2)) if opts.quick else list(range(4, 40, 2)) + list(range(40, 101, 10))
    )
    max_states = 2_000_000 if opts.quick else 20_000_000
    limit = 5.0 if opts.quick else 30.0
    rows = []
    for shape in shapes:
        for solver in ("ucs", "exact"):
            for n in sizes:
                jobs = [
                    {
                        "problem": _random(n, 4000 + s, shape),
                        "solve": {"solver": solver, "max_states": max_states, "time_limit": limit},
                        "tags": {"shape": shape},
                    }
                    for s in range(seeds)
                ]
                rs = run_sweep(jobs, workers=1, dask_scheduler=opts.dask_scheduler)
                rows += rs
                solved = sum(r["optimal"] for r in rs)
                say(
                    opts,
                    f"  {shape} {solver} n={n}: {solved}/{seeds} solved, "
                    f"max {max(r['time_s'] for r in rs):.3g} s, {max(r['states'] for r in rs)} states",
                )
                if solved == 0:
                    break
    write_csv(
        opts.out / "exact.csv",
        rows,
        [
            "shape",
            "solver",
            "problem_sites",
            "problem_seed",
            "optimal",
            "valid",
            "cost",
            "time_s",
            "states",
            "evaluations",
            "stop_reason",
        ],
    )
    plt = pyplot()
    fig, (a1, a2) = plt.subplots(1, 2, figsize=(11, 4))
    t_rows = []
    for k, shape in enumerate(shapes):
        for solver, style in (("ucs", "s--"), ("exact", "o-")):
            rs = [r for r in rows if r["shape"] == shape and r["solver"] == solver]
            ns = sorted({r["problem_sites"] for r in rs})
            ok = [n for n in ns if all(r["optimal"] for r in rs if r["problem_sites"] == n)]
            t = [mean([r["time_s"] for r in rs if r["problem_sites"] == n]) for n in ok]
            st = [mean([r["states"] for r in rs if r["problem_sites"] == n]) for n in ok]
            a1.plot(ok, t, style, color=f"C{k}", label=f"{solver}, {shape}")
            a2.plot(ok, st, style, color=f"C{k}", label=f"{solver}, {shape}")
            gave_up = [n for n in ns if n not in ok]
            t_rows.append(
                [
                    shape,
                    solver,
                    max(ok) if ok else None,
                    min(gave_up) if gave_up else None,
                    t[-1] if t else None,
                    st[-1] if st else None,
                ]
            )
    for a, label in ((a1, "time (s)"), (a2, "states stored")):
        a.set_yscale("log")
        a.set_xlabel("problem size (sites)")
        a.set_ylabel(label)
        a.legend()
    a1.set_title(f"Exact solvers (all {seeds} seeds solved)")
    a2.set_title(f"limits: {max_states} states, {limit:g} s")
    fig.tight_layout()
    fig.savefig(opts.images / "bench_exact.png", dpi=110)
    plt.close(fig)
    return table(
        [
            "shape",
            "solver",
            "largest size, all solved",
            "first size with a give-up",
            "time at largest (s)",
            "states at largest",
        ],
        t_rows,
    )


EXPERIMENTS = {
    "convergence": convergence,
    "runtime": runtime,
    "deviation": deviation,
    "exact": exact,
}


def run(name: str, opts: Options) -> str:
    opts.out.mkdir(parents=True, exist_ok=True)
    opts.images.mkdir(parents=True, exist_ok=True)
    header = f"machine: {machine()}"
    summary = EXPERIMENTS[name](opts)
    text = f"{header}\n\n{summary}\n"
    (opts.out / f"{name}.md").write_text(text)
    return text

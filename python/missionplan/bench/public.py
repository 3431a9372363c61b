"""Public benchmarks with known optima (TSPLIB, GTSPLIB as missions), against
peers, and the DEAP speed comparison."""

from __future__ import annotations

import math
from typing import Any

from . import tsplib
from .common import Options, machine, mean, pyplot, say, table, write_csv
from .sweep import run_sweep

__all__ = ["deap_speed", "public", "run"]

QUICK = ("burma14", "ulysses16", "gr17", "3burma14", "4br17", "11eil51")
FULL = (
    "burma14",
    "ulysses16",
    "gr17",
    "gr21",
    "ulysses22",
    "gr24",
    "fri26",
    "bayg29",
    "bays29",
    "att48",
    "eil51",
    "berlin52",
    "st70",
    "eil76",
    "kroA100",
    "3burma14",
    "4br17",
    "4gr17",
    "5gr21",
    "6bayg29",
    "7ftv33",
    "10att48",
    "11eil51",
    "11berlin52",
    "14st70",
    "16eil76",
    "20kroA100",
    "21eil101",
    "25pr124",
)


def public(opts: Options, instances=(), budgets=()) -> str:
    root = tsplib.benchmarks_dir()
    if root is None:
        raise FileNotFoundError("shared benchmarks not found: set MISSIONPLAN_BENCHMARKS")
    optima = tsplib.known_optima(root)
    names = instances or (QUICK if opts.quick else FULL)
    budgets = budgets or ((1.0,) if opts.quick else (1.0, 10.0))
    seeds = opts.seeds or (2 if opts.quick else 3)
    jobs = []
    for name in names:
        row = optima[name]
        path = str(root / row["file"])
        if row["family"] == "tsp":
            specs: list[dict[str, Any]] = [{"kind": "tsp", "file": path}]
        else:
            inst = tsplib.read(path)
            assert inst.sets is not None  # a GTSPLIB instance has its clusters
            specs = [
                {"kind": "gtsp", "file": path, "start": s}
                for s in sorted(inst.sets[tsplib.gtsp_start_cluster(inst)])
            ]
        for b in budgets:
            for s in range(1, seeds + 1):
                for spec in specs:
                    tags = {
                        "instance": name,
                        "family": row["family"],
                        "optimum": float(row["value"]),
                        "budget": b,
                        "run_seed": s,
                        "starts": len(specs),
                    }
                    jobs.append(
                        {
                            "problem": spec,
                            "solve": {"solver": "ga", "seed": s, "time_limit": b},
                            "tags": dict(tags, solver_name="missionplan-ga"),
                        }
                    )
                    for peer in opts.peers:
                        if s == 1 or peer != "elkai":
                            jobs.append(
                                {
                                    "problem": spec,
                                    "solve": {"peer": peer, "seed": s, "time_limit": b},
                                    "tags": dict(tags, solver_name=peer),
                                }
                            )
    say(
        opts,
        f"public: {len(jobs)} runs on {len(names)} instances, budgets {budgets} s, {seeds} seeds",
    )
    rows = run_sweep(jobs, workers=opts.workers, dask_scheduler=opts.dask_scheduler)
    skipped = sorted({f"{r['solver_name']}: {r['skipped']}" for r in rows if r.get("skipped")})
    # The best over the start nodes of a GTSP instance is one result.
    results: dict[tuple, dict[str, Any]] = {}
    for r in rows:
        if r.get("skipped"):
            continue
        key = (r["instance"], r["solver_name"], r["budget"], r["run_seed"])
        cur = results.get(key)
        if cur is None or (r["valid"] and (not cur["valid"] or r["cost"] < cur["cost"])):
            results[key] = r
    out = []
    for (inst, solver, b, s), r in results.items():
        gap = (r["cost"] / r["optimum"] - 1) if r["valid"] else math.inf
        out.append(
            {
                "instance": inst,
                "family": r["family"],
                "solver": solver,
                "budget_s": b,
                "seed": s,
                "starts": r["starts"],
                "optimum": r["optimum"],
                "cost": r["cost"],
                "gap": gap,
                "time_s": r.get("time_s"),
            }
        )
    write_csv(opts.out / "public.csv", out)
    solvers = sorted({o["solver"] for o in out}, key=lambda x: x != "missionplan-ga")
    t_rows = []
    for name in names:
        line = [name, optima[name]["family"], optima[name]["value"]]
        for solver in solvers:
            for b in budgets:
                gs = [
                    o["gap"]
                    for o in out
                    if o["instance"] == name and o["solver"] == solver and o["budget_s"] == b
                ]
                line.append(f"{100 * mean(gs):.2f} ({100 * min(gs):.2f})" if gs else "-")
        t_rows.append(line)
    families = [("average", None)] + [
        (f"average, {f}", f)
        for f in ("tsp", "gtsp")
        if any(optima[n]["family"] == f for n in names)
    ]
    for label, fam in families:
        avg = [label, "", ""]
        for solver in solvers:
            for b in budgets:
                per = [
                    mean(
                        [
                            o["gap"]
                            for o in out
                            if o["instance"] == n and o["solver"] == solver and o["budget_s"] == b
                        ]
                    )
                    for n in names
                    if fam is None or optima[n]["family"] == fam
                ]
                avg.append(f"{100 * mean(per):.2f}" if not math.isnan(mean(per)) else "-")
        t_rows.append(avg)
    headers = ["instance", "family", "optimum"] + [
        f"{s} gap % @{b:g}s mean (best)" for s in solvers for b in budgets
    ]
    plt = pyplot()
    fig, ax = plt.subplots(figsize=(max(6, 0.5 * len(names)), 4))
    width = 0.8 / max(1, len(solvers) * len(budgets))
    k = 0
    for solver in solvers:
        for b in budgets:
            ys = [
                100
                * mean(
                    [
                        o["gap"]
                        for o in out
                        if o["instance"] == n and o["solver"] == solver and o["budget_s"] == b
                    ]
                )
                for n in names
            ]
            ax.bar(
                [i + k * width for i in range(len(names))], ys, width, label=f"{solver}, {b:g} s"
            )
            k += 1
    ax.set_xticks([i + 0.4 - width / 2 for i in range(len(names))], names, rotation=60, ha="right")
    ax.set_ylabel("gap to the known optimum (%)")
    ax.set_title("TSPLIB / GTSPLIB as missions: mean gap over seeds")
    ax.legend()
    fig.tight_layout()
    fig.savefig(opts.images / "bench_public.png", dpi=110)
    plt.close(fig)
    text = table(headers, t_rows)
    text += (
        "\n\nGTSP: the best over the smallest cluster's start nodes, each run with the full budget."
        "\nAverages are over the instances each solver ran; elkai has no time limit (10 LKH runs)."
    )
    if skipped:
        text += "\nskipped: " + "; ".join(skipped)
    return text


def deap_speed(opts: Options, instances=(), budgets=()) -> str:
    from ..solve import solve
    from .generator import random_problem
    from .peers import available, deap_ga

    ok, why = available("deap")
    if not ok:
        return f"skipped: {why}"
    shape = opts.shape or "staged"
    sizes = [10, 20, 50] if opts.quick else [10, 20, 30, 50, 70, 100]
    seeds = opts.seeds or (1 if opts.quick else 3)
    out = []
    for n in sizes:
        for s in range(1, seeds + 1):
            p = random_problem(n, 5000 + s, shape)
            ours = solve(p, solver="ga", seed=s, preset="paper", population=150, generations=100)
            theirs = deap_ga(p, seed=s)
            out.append(
                {
                    "sites": n,
                    "seed": s,
                    "ours_s": ours.time_s,
                    "deap_s": theirs["time_s"],
                    "ratio": theirs["time_s"] / ours.time_s,
                    "ours_cost": ours.cost,
                    "deap_cost": theirs["cost"],
                    "ours_evals": ours.evaluations,
                    "deap_evals": theirs["evaluations"],
                }
            )
            say(opts, f"  n={n} seed={s}: ours {ours.time_s:.4f} s, DEAP {theirs['time_s']:.3f} s")
    write_csv(opts.out / "deap.csv", out)
    rows = [
        [
            n,
            mean([o["ours_s"] * 1000 for o in out if o["sites"] == n]),
            mean([o["deap_s"] * 1000 for o in out if o["sites"] == n]),
            mean([o["ratio"] for o in out if o["sites"] == n]),
            mean([o["ours_cost"] for o in out if o["sites"] == n]),
            mean([o["deap_cost"] for o in out if o["sites"] == n]),
        ]
        for n in sizes
    ]
    plt = pyplot()
    fig, ax = plt.subplots(figsize=(6, 4))
    ax.plot(sizes, [r[1] for r in rows], "o-", label="missionplan (C++)")
    ax.plot(sizes, [r[2] for r in rows], "s-", label="DEAP (Python, core verifier)")
    ax.set_yscale("log")
    ax.set_xlabel("problem size (sites)")
    ax.set_ylabel("time for 100 generations, population 150 (ms)")
    ax.legend()
    fig.tight_layout()
    fig.savefig(opts.images / "bench_deap.png", dpi=110)
    plt.close(fig)
    return table(["sites", "ours (ms)", "DEAP (ms)", "speed ratio", "ours cost", "DEAP cost"], rows)


def run(name: str, fn, opts: Options, **kw) -> str:
    opts.out.mkdir(parents=True, exist_ok=True)
    opts.images.mkdir(parents=True, exist_ok=True)
    header = f"machine: {machine()}"
    text = f"{header}\n\n{fn(opts, **kw)}\n"
    (opts.out / f"{name}.md").write_text(text)
    return text

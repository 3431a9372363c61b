#!/usr/bin/env python3
"""Build and run the C++ core benchmarks; write CSV, plots and a summary.

    python benchmarks/run_core_benchmarks.py [--quick] [--only verifier,ga,exact]

1. Configures and builds benchmarks/cpp (Release, in build/bench, one job).
2. Runs each program on one core (``taskset -c 0`` when available); each
   prints CSV, saved as benchmarks/out/<name>.csv.
3. Draws benchmarks/out/<name>.png (matplotlib) and prints a table per
   benchmark, then the targets of issue 2 with PASS or MISS.

These are benchmarks, not tests: the exit status is 0 whatever the figures
(non-zero only when a build or a program fails). The timings come from C++,
so no Python loop is measured: the thread's CPU time (what a run takes on a
core of its own, without time other processes take on a shared machine), and
the wall clock beside it. The machine, its
load average before and after each run, and the commands used are written to
benchmarks/out/machine.txt.
"""

from __future__ import annotations

import argparse
import csv
import io
import itertools
import os
import platform
import shutil
import statistics
import subprocess
import sys
import time
from pathlib import Path

from cpp_programs import build_programs

ROOT = Path(__file__).resolve().parent.parent
PROGRAMS = ("verifier", "ga", "exact")

# Arguments for each program: full run and --quick run.
FULL = {
    "verifier": [
        "--lengths",
        "10,30,100,300,1000",
        "--min-time",
        "0.2",
        "--reps",
        "5",
        "--plans",
        "256",
    ],
    "ga": ["--sizes", "10,20,30,50,70,100", "--seeds", "5", "--preset", "paper", "--repeats", "3"],
    "ga_default": [
        "--sizes",
        "10,20,30,50,70,100",
        "--seeds",
        "5",
        "--preset",
        "default",
        "--repeats",
        "3",
    ],
    "exact": ["--max-states", "5000000", "--time-limit", "20", "--repeats", "3"],
}
QUICK = {
    "verifier": [
        "--lengths",
        "10,30,100,300,1000",
        "--min-time",
        "0.05",
        "--reps",
        "1",
        "--plans",
        "64",
    ],
    "ga": ["--sizes", "10,50,100", "--seeds", "3", "--preset", "paper", "--repeats", "1"],
    "ga_default": ["--sizes", "10,50,100", "--seeds", "3", "--preset", "default", "--repeats", "1"],
    "exact": [
        "--sizes",
        "4,6,8,10,12,14,16,20,30,40",
        "--max-states",
        "1000000",
        "--time-limit",
        "3",
        "--repeats",
        "1",
    ],
}

VERIFIER_RATIO_AT = 300
VERIFIER_RATIO_MIN = 20.0
GA_SITES = 100
GA_MAX_S = 0.2


def build(build_dir: Path, jobs: int) -> Path:
    return build_programs(build_dir, [f"bench_{p}" for p in PROGRAMS], jobs, echo=True)


def one_core_prefix(enabled: bool) -> list[str]:
    if not enabled or not shutil.which("taskset"):
        return []
    ok = subprocess.run(["taskset", "-c", "0", "true"], capture_output=True).returncode == 0
    return ["taskset", "-c", "0"] if ok else []


def load() -> str:
    return "{:.2f} {:.2f} {:.2f}".format(*os.getloadavg())


def run(cmd: list[str], log: list[str]) -> tuple[list[dict[str, str]], str]:
    before = load()
    t0 = time.monotonic()
    print("+", " ".join(cmd), flush=True)
    out = subprocess.run(cmd, check=True, capture_output=True, text=True)
    log.append(
        f"{' '.join(cmd)}\n    {time.monotonic() - t0:.1f} s, load average before {before}, after {load()}"
    )
    return list(csv.DictReader(io.StringIO(out.stdout))), out.stdout


def machine_description() -> str:
    model, cpus = platform.processor() or "?", str(os.cpu_count())
    try:
        lscpu = subprocess.run(["lscpu"], capture_output=True, text=True).stdout
        for line in lscpu.splitlines():
            key, _, value = line.partition(":")
            if key.strip() == "Model name":
                model = value.strip()
            elif key.strip() == "CPU(s)":
                cpus = value.strip()
    except OSError:
        pass
    commit = subprocess.run(
        ["git", "-C", str(ROOT), "rev-parse", "--short", "HEAD"], capture_output=True, text=True
    ).stdout.strip()
    dirty = subprocess.run(
        ["git", "-C", str(ROOT), "status", "--porcelain", "--", "cpp", "CMakeLists.txt"],
        capture_output=True,
        text=True,
    ).stdout.splitlines()
    tree = f"{len(dirty)} uncommitted change(s) in cpp/" if dirty else "core sources as committed"
    return f"CPU: {model}, {cpus} logical CPUs; {platform.system()} {platform.release()}; commit {commit}, {tree}"


# ---------------------------------------------------------------------------
# Tables


MARKDOWN = False  # set by main() while writing summary.md


def table(headers: list[str], rows: list[list[str]]) -> str:
    if MARKDOWN:
        right = "|".join(" --- " if i == 0 else " ---: " for i in range(len(headers)))
        return "\n".join(
            [f"| {' | '.join(headers)} |", f"|{right}|", *(f"| {' | '.join(r)} |" for r in rows)]
        )
    widths = [
        max(len(h), *(len(r[i]) for r in rows)) if rows else len(h) for i, h in enumerate(headers)
    ]
    line = lambda cells: "  ".join(c.rjust(w) for c, w in zip(cells, widths))
    return "\n".join([line(headers), line(["-" * w for w in widths]), *map(line, rows)])


def verifier_summary(rows):
    out = [
        [
            r["mission"],
            r["sites"],
            r["tasks"],
            r["length"],
            f"{float(r['incremental_per_s']):,.0f}",
            f"{float(r['reference_per_s']):,.0f}",
            f"{float(r['ratio']):.1f}",
            r["mean_tasks_completed"],
            r["valid_fraction"],
            r["mismatches"],
        ]
        for r in rows
    ]
    return table(
        [
            "mission",
            "sites",
            "tasks",
            "length",
            "incremental/s",
            "Algorithm 2/s",
            "ratio",
            "tasks done",
            "valid",
            "mismatches",
        ],
        out,
    )


def ga_groups(rows):
    groups: dict[tuple[str, int], list[dict]] = {}
    for r in rows:
        groups.setdefault((r["shape"], int(r["sites"])), []).append(r)
    return groups


def ga_summary(rows):
    out = []
    for (shape, n), rs in ga_groups(rows).items():
        cpus = [float(r["cpu_s"]) for r in rs]
        walls = [float(r["wall_s"]) for r in rs]
        valid = sum(int(r["valid"]) for r in rs)
        tasks = statistics.mean(int(r["tasks_completed"]) for r in rs)
        out.append(
            [
                shape,
                str(n),
                rs[0]["tasks"],
                f"{statistics.median(cpus) * 1e3:.1f}",
                f"{min(cpus) * 1e3:.1f}",
                f"{max(cpus) * 1e3:.1f}",
                f"{statistics.median(walls) * 1e3:.1f}",
                f"{statistics.median(int(r['evaluations']) for r in rs):.0f}",
                f"{valid}/{len(rs)}",
                f"{tasks:.1f}",
            ]
        )
    return table(
        [
            "shape",
            "sites",
            "tasks",
            "median ms",
            "min ms",
            "max ms",
            "median wall ms",
            "evaluations",
            "valid",
            "mean tasks done",
        ],
        out,
    )


def exact_summary(rows):
    out = []
    for r in rows:
        if r["status"] == "skipped":
            continue
        out.append(
            [
                r["shape"],
                r["sites"],
                r["tasks"],
                r["solver"],
                r["status"],
                f"{float(r['cpu_s']):.4f}",
                f"{float(r['wall_s']):.4f}",
                f"{int(r['states']):,}",
                f"{int(r['expanded']):,}",
                f"{float(r['cost']):.2f}",
            ]
        )
    return table(
        [
            "shape",
            "sites",
            "tasks",
            "solver",
            "status",
            "CPU s",
            "wall s",
            "states",
            "expanded",
            "cost",
        ],
        out,
    )


def seconds(t: float) -> str:
    return f"{t:.2f} s" if t >= 1 else f"{t * 1e3:.3g} ms"


def exact_pivot(rows):
    """One row per size; per (shape, solver): CPU time and states, or the give-up."""
    cols = list(dict.fromkeys((r["shape"], r["solver"]) for r in rows))
    cell = {(r["shape"], r["solver"], int(r["sites"])): r for r in rows}
    out = []
    for n in sorted({int(r["sites"]) for r in rows}):
        line = [str(n)]
        for shape, solver in cols:
            r = cell.get((shape, solver, n))
            if r is None or r["status"] == "skipped":
                line.append("")
                continue
            what = f"{seconds(float(r['cpu_s']))}, {int(r['states']):,}"
            line.append(what if r["status"] == "optimal" else f"{r['status']}: {what}")
        if any(line[1:]):
            out.append(line)
    return table(["sites", *(f"{solver} on {shape}: CPU, states" for shape, solver in cols)], out)


def exact_reach(rows):
    """Per (shape, solver): the largest size solved and the size it gave up at."""
    reach: dict[tuple[str, str], list] = {}
    for r in rows:
        key = (r["shape"], r["solver"])
        _solved, gave = reach.setdefault(key, [None, None])
        if r["status"] == "optimal":
            reach[key][0] = int(r["sites"])
        elif r["status"] == "gave_up" and gave is None:
            reach[key][1] = (int(r["sites"]), r["stop_reason"])
    return reach


def limit_name(reason: str) -> str:
    """'gave up after N states (limit: time_limit = 3 s)' -> 'N states, time_limit'."""
    states = reason.split(" states")[0].rsplit(" ", 1)[-1]
    limit = reason.partition("limit: ")[2].split(" =")[0] or reason
    return f"{int(states):,} states, {limit}" if states.isdigit() else limit


def exact_consistency(rows):
    by: dict[tuple[str, str], dict[str, float]] = {}
    for r in rows:
        if r["status"] == "optimal":
            by.setdefault((r["shape"], r["sites"]), {})[r["solver"]] = float(r["cost"])
    return [
        k
        for k, v in by.items()
        if len(v) == 2 and abs(v["exact"] - v["ucs"]) > 1e-6 * (1 + abs(v["exact"]))
    ]


def ga_gap_summary(results):
    """GA cost against the proven optimum on the same problem (bench_ga's first
    problem of a shape and size is bench_exact's problem of that size)."""
    best = {
        (r["shape"], r["sites"]): float(r["cost"])
        for r in results.get("exact", [])
        if r["solver"] == "exact" and r["status"] == "optimal"
    }
    out = []
    for key, preset in (("ga", "paper"), ("ga_default", "default")):
        for r in results.get(key, []):
            opt = best.get((r["shape"], r["sites"]))
            if opt is None or r["seed"] != "1":
                continue
            gap = (
                f"{100 * (float(r['cost']) / opt - 1):+.1f}%"
                if r["valid"] == "1"
                else "no valid plan"
            )
            out.append(
                [
                    r["shape"],
                    r["sites"],
                    preset,
                    f"{opt:.1f}",
                    f"{float(r['cost']):.1f}" if r["valid"] == "1" else "-",
                    gap,
                ]
            )
    return (
        table(["shape", "sites", "preset", "optimum (exact)", "GA cost", "GA gap"], out)
        if out
        else ""
    )


# ---------------------------------------------------------------------------
# Targets


def targets(results) -> list[tuple[str, str, str]]:
    t = []
    if "verifier" in results:
        rows = results["verifier"]
        for mission in dict.fromkeys(r["mission"] for r in rows):
            rs = sorted(
                (r for r in rows if r["mission"] == mission), key=lambda r: int(r["length"])
            )
            ratios = [float(r["ratio"]) for r in rs]
            grows = all(b > a for a, b in itertools.pairwise(ratios))
            t.append(
                (
                    f"verifier ratio grows with length ({mission})",
                    " -> ".join(f"{x:.1f}" for x in ratios),
                    "PASS" if grows else "MISS",
                )
            )
            at = [float(r["ratio"]) for r in rs if int(r["length"]) == VERIFIER_RATIO_AT]
            if at:
                t.append(
                    (
                        f"verifier ratio >= {VERIFIER_RATIO_MIN:.0f}x at length {VERIFIER_RATIO_AT} ({mission})",
                        f"{at[0]:.1f}x",
                        "PASS" if at[0] >= VERIFIER_RATIO_MIN else "MISS",
                    )
                )
            mism = sum(int(r["mismatches"]) for r in rs)
            if mism:
                t.append(
                    (f"verifier agrees with Algorithm 2 ({mission})", f"{mism} mismatches", "MISS")
                )
    if "ga" in results:
        for (shape, n), rs in ga_groups(results["ga"]).items():
            if n == GA_SITES:
                med = statistics.median(float(r["cpu_s"]) for r in rs)
                wall = statistics.median(float(r["wall_s"]) for r in rs)
                t.append(
                    (
                        f"GA paper preset < {GA_MAX_S} s at {GA_SITES} sites ({shape})",
                        f"median {med * 1e3:.1f} ms CPU ({wall * 1e3:.1f} ms wall)",
                        "PASS" if med < GA_MAX_S else "MISS",
                    )
                )
    if "exact" in results:
        for (shape, solver), (solved, gave) in exact_reach(results["exact"]).items():
            what = f"solved up to {solved} sites" if solved else "solved none"
            what += (
                f"; gave up at {gave[0]} sites ({limit_name(gave[1])})"
                if gave
                else "; never gave up"
            )
            t.append((f"{solver} on {shape}", what, "INFO"))
        bad = exact_consistency(results["exact"])
        t.append(
            (
                "exact and ucs optima agree",
                "all sizes both solved" if not bad else f"differ at {bad}",
                "PASS" if not bad else "MISS",
            )
        )
    return t


# ---------------------------------------------------------------------------
# Plots


def plots(results, out: Path) -> list[Path]:
    try:
        import matplotlib

        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError:
        print("matplotlib not installed: no plots (pip install matplotlib)", file=sys.stderr)
        return []
    made = []
    if "verifier" in results:
        rows = results["verifier"]
        fig, (a, b) = plt.subplots(1, 2, figsize=(10, 4))
        for mission in dict.fromkeys(r["mission"] for r in rows):
            rs = sorted(
                (r for r in rows if r["mission"] == mission), key=lambda r: int(r["length"])
            )
            L = [int(r["length"]) for r in rs]
            label = f"{mission} ({rs[0]['sites']} sites, {rs[0]['tasks']} tasks)"
            (line,) = a.loglog(
                L, [float(r["incremental_per_s"]) for r in rs], "o-", label=f"incremental, {label}"
            )
            a.loglog(
                L,
                [float(r["reference_per_s"]) for r in rs],
                "s--",
                color=line.get_color(),
                label=f"Algorithm 2, {label}",
            )
            b.semilogx(L, [float(r["ratio"]) for r in rs], "o-", label=label)
        a.set(
            xlabel="plan length",
            ylabel="verifications per second",
            title="Verifier throughput (one core)",
        )
        b.axhline(
            VERIFIER_RATIO_MIN,
            color="grey",
            ls=":",
            label=f"target {VERIFIER_RATIO_MIN:.0f}x at {VERIFIER_RATIO_AT}",
        )
        b.axvline(VERIFIER_RATIO_AT, color="grey", ls=":")
        b.set(xlabel="plan length", ylabel="incremental / Algorithm 2", title="Speed-up")
        a.legend(fontsize=7)
        b.legend(fontsize=7)
        made.append(save(fig, out / "verifier.png"))
    for key, title in (("ga", "paper preset"), ("ga_default", "default preset")):
        if key not in results:
            continue
        fig, ax = plt.subplots(figsize=(6, 4))
        groups = ga_groups(results[key])
        for shape in dict.fromkeys(s for s, _ in groups):
            ns = sorted(n for s, n in groups if s == shape)
            walls = [[float(r["cpu_s"]) * 1e3 for r in groups[(shape, n)]] for n in ns]
            med = [statistics.median(w) for w in walls]
            err = [
                [m - min(w) for m, w in zip(med, walls)],
                [max(w) - m for m, w in zip(med, walls)],
            ]
            ax.errorbar(ns, med, yerr=err, fmt="o-", capsize=3, label=shape)
        if key == "ga":
            ax.axhline(
                GA_MAX_S * 1e3,
                color="grey",
                ls=":",
                label=f"target {GA_MAX_S * 1e3:.0f} ms at {GA_SITES} sites",
            )
        ax.set(
            xlabel="sites",
            ylabel="time on one core, ms (median of seeds, min-max)",
            title=f"GA, {title} (population 150, {results[key][0]['generations']} generations), one core",
        )
        ax.set_ylim(bottom=0)
        ax.legend(fontsize=8)
        made.append(save(fig, out / f"{key}.png"))
    if "exact" in results:
        rows = [r for r in results["exact"] if r["status"] != "skipped"]
        fig, (a, b) = plt.subplots(1, 2, figsize=(10, 4))
        for shape in dict.fromkeys(r["shape"] for r in rows):
            for solver, style in (("exact", "o-"), ("ucs", "s--")):
                rs = [r for r in rows if r["shape"] == shape and r["solver"] == solver]
                if not rs:
                    continue
                n = [int(r["sites"]) for r in rs]
                (line,) = a.semilogy(
                    n, [max(float(r["cpu_s"]), 1e-6) for r in rs], style, label=f"{solver}, {shape}"
                )
                b.semilogy(
                    n,
                    [max(int(r["states"]), 1) for r in rs],
                    style,
                    color=line.get_color(),
                    label=f"{solver}, {shape}",
                )
                for r in rs:
                    if r["status"] == "gave_up":
                        a.plot(int(r["sites"]), float(r["cpu_s"]), "x", color="red", ms=10)
                        b.plot(int(r["sites"]), int(r["states"]), "x", color="red", ms=10)
        a.set(xlabel="sites", ylabel="CPU time, s", title="exact vs ucs: time (x = gave up)")
        b.set(xlabel="sites", ylabel="states stored", title="exact vs ucs: states (x = gave up)")
        a.legend(fontsize=8)
        b.legend(fontsize=8)
        made.append(save(fig, out / "exact.png"))
    return made


def save(fig, path: Path) -> Path:
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    return path


# ---------------------------------------------------------------------------


def heading(text: str) -> str:
    return f"\n### {text}\n" if MARKDOWN else f"\n== {text} =="


def report(results, log) -> str:
    """The summary: machine, tables, targets (plain text, or Markdown when MARKDOWN)."""
    lines: list[str] = []
    lines.append(("\n\n" if MARKDOWN else "\n").join(log))
    if "verifier" in results:
        lines.append(
            heading("Verifier throughput: incremental vs Algorithm 2 (verifications per second)")
        )
        lines.append(verifier_summary(results["verifier"]))
    for key, title in (
        ("ga", "paper preset: population 150, 100 generations"),
        ("ga_default", "default preset, for comparison"),
    ):
        if key in results:
            lines.append(heading(f"GA wall time, {title}"))
            lines.append(ga_summary(results[key]))
    if "exact" in results:
        lines.append(
            heading("exact vs ucs (blank: not run after that solver gave up at a smaller size)")
        )
        lines.append(exact_pivot(results["exact"]))
        if not MARKDOWN:
            lines.append(heading("exact vs ucs, every run"))
            lines.append(exact_summary(results["exact"]))
    gap = ga_gap_summary(results)
    if gap:
        lines.append(heading("GA cost against the proven optimum (same problem, GA seed 1)"))
        lines.append(gap)
    lines.append(heading("Targets"))
    lines.append(table(["target", "measured", "result"], [list(x) for x in targets(results)]))
    return "\n".join(lines) + "\n"


def main() -> int:
    ap = argparse.ArgumentParser(
        description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter
    )
    ap.add_argument(
        "--quick", action="store_true", help="short runs (about 20 s): fewer sizes, seeds, repeats"
    )
    ap.add_argument(
        "--only", default=",".join(PROGRAMS), help="comma-separated subset of verifier,ga,exact"
    )
    ap.add_argument("--build-dir", default=str(ROOT / "build" / "bench"))
    ap.add_argument("--out", default=str(ROOT / "benchmarks" / "out"))
    ap.add_argument("--jobs", type=int, default=1, help="build jobs (default 1)")
    ap.add_argument("--no-build", action="store_true", help="use the programs already built")
    ap.add_argument("--all-cores", action="store_true", help="do not pin to one core with taskset")
    ap.add_argument(
        "--report-only",
        action="store_true",
        help="run nothing: redraw the plots and the summary from the CSV files in --out",
    )
    args = ap.parse_args()

    only = [p.strip() for p in args.only.split(",") if p.strip()]
    unknown = set(only) - set(PROGRAMS)
    if unknown:
        ap.error(f"unknown benchmark(s) {sorted(unknown)}; choose from {PROGRAMS}")
    out = Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    conf = QUICK if args.quick else FULL
    keys = [k for k in conf if k.split("_")[0] in only]
    results, texts = {}, {}
    if args.report_only:
        for key in keys:
            if (out / f"{key}.csv").exists():
                texts[key] = (out / f"{key}.csv").read_text()
                results[key] = list(csv.DictReader(io.StringIO(texts[key])))
        log = (
            (out / "machine.txt").read_text().splitlines()
            if (out / "machine.txt").exists()
            else ["?"]
        )
    else:
        build_dir = Path(args.build_dir)
        bin_dir = build_dir / "benchmarks" / "cpp" if args.no_build else build(build_dir, args.jobs)
        prefix = one_core_prefix(not args.all_cores)
        log = [
            machine_description(),
            f"mode: {'quick' if args.quick else 'full'}; pinned: {' '.join(prefix) or 'no'}",
        ]
        for key in keys:
            program = bin_dir / f"bench_{key.split('_')[0]}"
            results[key], texts[key] = run([*prefix, str(program), *conf[key]], log)
            (out / f"{key}.csv").write_text(texts[key])
        (out / "machine.txt").write_text("\n".join(log) + "\n")
    made = plots(results, out)

    global MARKDOWN
    for markdown in (False, True):
        MARKDOWN = markdown
        text = report(results, log)
        if markdown:
            (out / "summary.md").write_text(text)
        else:
            print(text)
    print(f"\nCSV: {', '.join(str(out / (k + '.csv')) for k in results)}")
    print(f"Markdown tables: {out / 'summary.md'}")
    if made:
        print(f"plots: {', '.join(map(str, made))}")
    return 0


if __name__ == "__main__":
    sys.exit(main())

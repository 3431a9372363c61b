"""Time and memory against the number of sites (issue 12): random
coordinate tours (``"start"`` and ``"coordinates"`` in the problem file, so
the core computes the distances) of 250 to 2,500 sites, each solved by one
``missionplan-cli solve --time-limit L`` child process (reading the file,
the distances, the candidate lists, the search, writing the result). For
each size it prints and writes the problem file's size, the peak resident
set of the process (ru_maxrss from wait4) and its wall time, then plots
memory and time against the number of sites::

    python benchmarks/scale_growth.py [--limit 1] [--sizes 250,500,...]

Writes benchmarks/results/scale_growth.{csv,md} and docs/img/scale_growth.png.
"""

from __future__ import annotations

import argparse
import csv
import json
import os
import random
import shutil
import subprocess
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]


def cli_path(given: str | None) -> str:
    if given:
        return given
    here = Path(sys.executable).with_name("missionplan-cli")
    return str(here) if here.exists() else (shutil.which("missionplan-cli") or "missionplan-cli")


def problem(n: int, seed: int) -> dict:
    """A tour of n random points in a 1,000 x 1,000 square, back to the start."""
    rng = random.Random(seed)
    pts = [[round(rng.uniform(0, 1000), 3), round(rng.uniform(0, 1000), 3)] for _ in range(n)]
    names = [f"s{k}" for k in range(1, n + 1)] + ["home"]
    return {
        "schema": "missionplan.problem/1",
        "sites": names,
        "start": [500.0, 500.0],
        "coordinates": pts + [[500.0, 500.0]],
        "mission": " & ".join(names[:-1]) + " ; home",
        "avoid": [],
    }


def run(cli: str, path: Path, limit: float) -> dict:
    t0 = time.perf_counter()
    proc = subprocess.Popen(
        [cli, "solve", "--time-limit", str(limit), "--threads", "1", str(path)],
        stdout=subprocess.PIPE,
        stderr=subprocess.PIPE,
    )
    out = proc.stdout.read() if proc.stdout else b""
    _, status, usage = os.wait4(proc.pid, 0)
    wall = time.perf_counter() - t0
    if os.waitstatus_to_exitcode(status) != 0:
        err = proc.stderr.read().decode(errors="replace") if proc.stderr else ""
        raise SystemExit(f"{path}: missionplan-cli failed:\n{err}")
    result = json.loads(out)
    return {"rss_mb": usage.ru_maxrss / 1024.0, "wall_s": wall, "result": result}


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--sizes", default="250,500,1000,1500,2000,2500")
    ap.add_argument("--limit", type=float, default=1.0, help="time limit per run, seconds")
    ap.add_argument("--seed", type=int, default=1, help="the random points' seed")
    ap.add_argument("--cli", help="missionplan-cli binary (default: next to this interpreter)")
    ap.add_argument("--out", type=Path, default=ROOT / "benchmarks" / "results")
    ap.add_argument("--img", type=Path, default=ROOT / "docs" / "img" / "scale_growth.png")
    args = ap.parse_args()
    cli = cli_path(args.cli)
    sizes = [int(s) for s in args.sizes.split(",")]
    rows = []
    print(f"time limit {args.limit:g} s, one thread; {cli}")
    print(f"{'sites':>6s} {'file MB':>8s} {'peak MB':>8s} {'wall s':>7s} {'cost':>12s}")
    with tempfile.TemporaryDirectory() as tmp:
        for n in sizes:
            path = Path(tmp) / f"tour{n}.json"
            path.write_text(json.dumps(problem(n, args.seed)))
            r = run(cli, path, args.limit)
            res = r["result"]
            row = {
                "sites": n + 1,
                "file_mb": round(path.stat().st_size / 2**20, 3),
                "limit_s": args.limit,
                "peak_rss_mb": round(r["rss_mb"], 1),
                "wall_s": round(r["wall_s"], 3),
                "valid": bool(res.get("valid")),
                "cost": res.get("cost"),
            }
            rows.append(row)
            print(
                f"{row['sites']:6d} {row['file_mb']:8.3f} {row['peak_rss_mb']:8.1f} "
                f"{row['wall_s']:7.2f} {row['cost']!s:>12s}",
                flush=True,
            )
    args.out.mkdir(parents=True, exist_ok=True)
    with open(args.out / "scale_growth.csv", "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=list(rows[0]))
        w.writeheader()
        w.writerows(rows)
    # Growth per entry of the n x n cost matrix between the two largest sizes
    # (linear in the matrix: about constant, 8 bytes being one double).
    a, b = rows[-2], rows[-1]
    per_entry = (b["peak_rss_mb"] - a["peak_rss_mb"]) * 2**20 / (b["sites"] ** 2 - a["sites"] ** 2)
    lines = [
        f"Random coordinate tours, `missionplan-cli solve --time-limit {args.limit:g} "
        f"--threads 1` (`python benchmarks/scale_growth.py --limit {args.limit:g}`).",
        "",
        "| sites | problem file (MB) | peak memory (MB) | wall time (s) | valid |",
        "|---|---|---|---|---|",
    ]
    lines += [
        f"| {r['sites']} | {r['file_mb']} | {r['peak_rss_mb']} | {r['wall_s']} | {r['valid']} |"
        for r in rows
    ]
    lines += [
        "",
        f"Peak memory grows by {per_entry:.1f} bytes per cost-matrix entry between the two "
        "largest sizes (8 bytes: one double).",
    ]
    (args.out / "scale_growth.md").write_text("\n".join(lines) + "\n")
    print(lines[-1])
    try:
        import matplotlib

        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError:
        print("matplotlib not installed: no plot (pip install matplotlib)")
        return 0
    fig, axes = plt.subplots(1, 2, figsize=(9, 3.5))
    x = [r["sites"] for r in rows]
    axes[0].plot(x, [r["peak_rss_mb"] for r in rows], "o-")
    axes[0].set_xlabel("sites")
    axes[0].set_ylabel("peak memory (MB)")
    axes[1].plot(x, [r["wall_s"] for r in rows], "o-", label="wall time")
    axes[1].axhline(args.limit, color="grey", ls="--", label=f"time limit {args.limit:g} s")
    axes[1].set_xlabel("sites")
    axes[1].set_ylabel("wall time of the process (s)")
    axes[1].legend()
    fig.suptitle("missionplan-cli solve on random coordinate tours")
    fig.tight_layout()
    args.img.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(args.img, dpi=110)
    print(f"wrote {args.out / 'scale_growth.csv'}, .md and {args.img}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())

"""What the experiments share: options, CSV, tables, the machine, plots."""

from __future__ import annotations

import csv
import json
import math
import os
import platform
import subprocess
from dataclasses import dataclass
from pathlib import Path
from typing import Any


@dataclass
class Options:
    """Command-line options every experiment takes."""

    quick: bool = True
    out: Path = Path("benchmarks/experiments/results")
    img_dir: Path | None = None  # PNGs; default: out
    workers: int = 1
    dask_scheduler: str | None = None
    seeds: int | None = None  # overrides the mode's seed count
    shape: str | None = None  # overrides the experiment's mission shape
    peers: tuple[str, ...] = ()
    verbose: bool = True

    @property
    def images(self) -> Path:
        return self.img_dir or self.out


def machine() -> str:
    """CPU model, cores and the load average: timings depend on them."""
    model = platform.processor() or "unknown CPU"
    try:
        out = subprocess.run(["lscpu"], capture_output=True, text=True, check=False).stdout
        for line in out.splitlines():
            if line.startswith("Model name:"):
                model = line.split(":", 1)[1].strip()
    except OSError:
        pass
    load = ", ".join(f"{x:.2f}" for x in os.getloadavg())
    return f"{model}; {os.cpu_count()} logical CPUs; load average {load}; {core_version()}"


def core_version() -> str:
    """The commit the core was built from, and whether cpp/ had local changes
    (the editable install rebuilds the working tree on import)."""
    root = Path(__file__).resolve().parents[3]
    try:
        head = subprocess.run(
            ["git", "-C", str(root), "rev-parse", "--short", "HEAD"],
            capture_output=True,
            text=True,
            check=False,
        ).stdout.strip()
        dirty = subprocess.run(
            ["git", "-C", str(root), "status", "--porcelain", "--", "cpp"],
            capture_output=True,
            text=True,
            check=False,
        ).stdout.strip()
    except OSError:
        return "core: unknown version"
    if not head:
        return "core: unknown version"
    return f"core: commit {head}" + (" with local changes in cpp/" if dirty else "")


def write_csv(path: Path, rows: list[dict[str, Any]], columns: list[str] | None = None) -> Path:
    path.parent.mkdir(parents=True, exist_ok=True)
    columns = columns or sorted({k for r in rows for k in r}, key=lambda k: _first_seen(rows, k))
    with open(path, "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=columns, extrasaction="ignore")
        w.writeheader()
        for r in rows:
            w.writerow({k: _cell(r.get(k)) for k in columns})
    return path


def _first_seen(rows, key):
    for i, r in enumerate(rows):
        if key in r:
            return (i, list(r).index(key))
    return (len(rows), 0)


def _cell(v: Any) -> Any:
    if isinstance(v, (list, dict)):
        return json.dumps(v)
    if isinstance(v, float) and math.isinf(v):
        return "inf"
    return v


def table(headers: list[str], rows: list[list[Any]]) -> str:
    """A Markdown table (what the experiments print and the docs hold)."""
    cells = [[_fmt(c) for c in r] for r in rows]
    widths = [
        max(len(h), *(len(r[i]) for r in cells)) if cells else len(h) for i, h in enumerate(headers)
    ]
    line = lambda r: "| " + " | ".join(c.rjust(w) for c, w in zip(r, widths)) + " |"
    sep = "|" + "|".join("-" * (w + 1) + ":" for w in widths) + "|"
    return "\n".join([line(headers), sep] + [line(r) for r in cells])


def _fmt(v: Any) -> str:
    if v is None:
        return "-"
    if isinstance(v, float):
        if math.isnan(v):
            return "-"
        if math.isinf(v):
            return "inf"
        return f"{v:.4g}" if abs(v) < 1e5 else f"{v:.0f}"
    return str(v)


def pyplot():
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    return plt


def say(opts: Options, *args: Any) -> None:
    if opts.verbose:
        print(*args, flush=True)


def mean(xs) -> float:
    xs = [x for x in xs if x is not None and not (isinstance(x, float) and math.isnan(x))]
    return sum(xs) / len(xs) if xs else math.nan

"""Random missions on a map: a scenario file (docs/scenarios.md) with the
start and the sites at random free places of a ROS map.

The mission and the site names come from :func:`generator.generate` (same
shapes, same seed); only the places differ. Places are drawn from the largest
connected region of free space where the robot fits with a margin (the free
cells eroded by the robot radius plus ``margin``, on a coarse grid of
``cell`` metres), so every site can be reached from the start. The dock, when
the shape has one, sits on the start. Avoided sites get a small keep-out
radius (``keepout``) so their discs are unlikely to close a corridor; the
planner still reports it, naming the site, if one does.
"""

from __future__ import annotations

import math
import os
import random
from collections import deque

import numpy as np

from .generator import generate

__all__ = ["free_places", "scenario_text"]


def free_places(
    map_yaml: str | os.PathLike[str], robot_radius: float, margin: float = 0.05, cell: float = 0.1
) -> list[tuple[float, float]]:
    """Centres of the coarse cells in the largest connected free region."""
    from ..maps import load_map

    m = load_map(map_yaml)
    free = m.free
    res = m.resolution
    r = max(0, math.ceil((robot_radius + margin) / res))
    # Erode with a (2r+1)^2 square through an integral image of blocked cells.
    blocked = np.pad((~free).astype(np.int32), r + 1, constant_values=1)
    s = blocked.cumsum(0).cumsum(1)
    k = 2 * r + 1
    window = s[k:, k:] - s[:-k, k:] - s[k:, :-k] + s[:-k, :-k]
    ok = window[: free.shape[0], : free.shape[1]] == 0
    # Coarse cells: all fine cells inside must be OK.
    b = max(1, round(cell / res))
    rows, cols = ok.shape[0] // b, ok.shape[1] // b
    coarse = ok[: rows * b, : cols * b].reshape(rows, b, cols, b).all(axis=(1, 3))
    best: list[tuple[int, int]] = []
    seen = np.zeros_like(coarse)
    for start in zip(*np.nonzero(coarse)):
        if seen[start]:
            continue
        comp, queue = [], deque([start])
        seen[start] = True
        while queue:
            i, j = queue.popleft()
            comp.append((i, j))
            for a, c in ((i + 1, j), (i - 1, j), (i, j + 1), (i, j - 1)):
                if 0 <= a < rows and 0 <= c < cols and coarse[a, c] and not seen[a, c]:
                    seen[a, c] = True
                    queue.append((a, c))
        if len(comp) > len(best):
            best = comp
    ox, oy = m.origin
    return [(ox + (j + 0.5) * b * res, oy + (i + 0.5) * b * res) for i, j in sorted(best)]


def scenario_text(
    map_yaml: str | os.PathLike[str],
    num_sites: int,
    seed: int,
    shape: str = "mixed",
    robot_radius: float = 0.3,
    map_ref: str | None = None,
    keepout: float = 0.5,
    min_separation: float = 1.0,
) -> str:
    """A scenario file's text: ``map: map_ref`` (default: the path as given),
    the robot, a random start and random sites, and the generated mission."""
    g = generate(num_sites, seed, shape)
    places = free_places(map_yaml, robot_radius)
    if len(places) < num_sites + 1:
        raise ValueError(f"sites: the map has room for {len(places)} places, not {num_sites + 1}")
    rng = random.Random(f"map-{seed}")
    chosen: list[tuple[float, float]] = []
    for _ in range(50 * (num_sites + 1)):
        p = places[rng.randrange(len(places))]
        if all(math.dist(p, q) >= min_separation for q in chosen):
            chosen.append(p)
            if len(chosen) == num_sites + 1:
                break
    else:
        raise ValueError(f"sites: could not place {num_sites} sites {min_separation} m apart")
    start, spots = chosen[0], chosen[1:]
    lines = [
        f"# Generated: missionplan generate --map {map_ref or map_yaml} --sites {num_sites} "
        f"--seed {seed} --shape {shape}",
        f"name: random {shape} mission, {num_sites} sites, seed {seed}",
        f"map: {map_ref or os.fspath(map_yaml)}",
        f"robot radius: {robot_radius:g}",
        f"start: {start[0]:.3f} {start[1]:.3f}",
        "",
    ]
    for name, spot in zip(g.sites, spots):
        x, y = start if name == "dock" else spot
        lines.append(f"site {name}: {x:.3f} {y:.3f}")
    lines += ["", "mission:"] + [f"    {t.text}" for t in g.tasks]
    if g.avoid:
        lines += ["", f"avoid: {', '.join(g.avoid)}", f"keepout radius: {keepout:g}"]
    return "\n".join(lines) + "\n"

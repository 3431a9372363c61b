"""The genetic algorithm reaches the proven optimum on small problems for most
seeds, and whatever it reports is consistent with the spec.

20 problems of 6 to 10 sites (half Euclidean, half random asymmetric
matrices closed under shortest paths), 5 seeds each, default preset with a fixed number of generations.
The optimum comes from `exact`, which test_exact_bruteforce checks against
brute force.
"""

from __future__ import annotations

import math
import random

import pytest
from spec_reference import (
    And,
    AtLeast,
    Atom,
    Formula,
    Not,
    Or,
    TinyProblem,
    check,
    random_matrix,
    render_mission,
)

import missionplan

SEEDS = (1, 2, 3, 4, 5)
GENERATIONS = 100
HIT_RATE = 0.8


def paper_like_task(rng: random.Random, group: list[str], others: list[str]) -> Formula:
    """A task over its own group of sites, like the paper's: all of them, k of
    them, either of two sub-groups, or one from each pair; sometimes with a
    site of another task excluded (the paper's `!L`)."""
    a = [Atom(x) for x in group]
    kind = rng.randrange(4) if len(a) >= 3 else rng.randrange(2)
    if kind == 0:
        f: Formula = And(tuple(a))
    elif kind == 1:
        f = Or(tuple(a)) if len(a) == 2 else AtLeast(2, tuple(a))
    elif kind == 2:
        f = Or((And((a[0], a[1])), And(tuple(a[2:]))))
    else:
        f = And((Or((a[0], a[1])), Or(tuple(a[2:]))))
    if others and rng.random() < 0.3:
        f = And((f, Not(Atom(rng.choice(others)))))
    return f


def quality_problem(rng: random.Random, n: int, euclidean: bool) -> TinyProblem:
    names = [f"s{i}" for i in range(n)]
    if euclidean:
        pts = [(rng.uniform(0, 20), rng.uniform(0, 20)) for _ in range(n)]
        start_pt = (rng.uniform(0, 20), rng.uniform(0, 20))
        start = [math.dist(start_pt, p) for p in pts]
        costs = [[math.dist(p, q) for q in pts] for p in pts]
    else:
        start, costs = random_matrix(rng, n)
    # Tasks name disjoint groups of 2 to 4 sites; some sites are named by none.
    shuffled = rng.sample(names, n)
    groups = []
    while len(shuffled) >= 2 and len(groups) < 4:
        size = min(rng.randint(2, 4), len(shuffled))
        groups.append(shuffled[:size])
        shuffled = shuffled[size:]
    tasks = [paper_like_task(rng, g, [x for x in names if x not in g]) for g in groups]
    p = TinyProblem(names, start, costs, tasks, [], render_mission(tasks, rng))
    return p if euclidean else shortest_path_closure(p)


def shortest_path_closure(p: TinyProblem) -> TinyProblem:
    """The same problem with every cost replaced by the cheapest way there
    through other sites (Floyd-Warshall): asymmetric, but with the triangle
    inequality, like a matrix computed on a roadmap."""
    n = len(p.sites)
    d = [row[:] for row in p.costs]
    for k in range(n):
        for i in range(n):
            for j in range(n):
                d[i][j] = min(d[i][j], d[i][k] + d[k][j])
    start = [min(p.start_costs[k] + d[k][j] for k in range(n)) for j in range(n)]
    return TinyProblem(p.sites, start, d, p.tasks, p.avoid, p.mission)


def problems() -> list[TinyProblem]:
    # The GA's genes are the sites the mission names, G of them, as in the
    # paper. The bar is set where such a genome can hold an optimal plan:
    # costs with the triangle inequality (as computed on a roadmap; without
    # it the optimum may pass through sites no task names) and tasks over
    # disjoint groups of sites, like the paper's missions (so no optimal plan
    # needs to visit a site twice).
    rng = random.Random(2018)
    return [quality_problem(rng, rng.randint(6, 10), euclidean=i % 2 == 0) for i in range(20)]


@pytest.fixture(scope="module")
def runs():
    """(problem, optimum, {seed: result}) for every problem."""
    out = []
    for p in problems():
        problem = missionplan.Problem(**p.kwargs())
        exact = missionplan.solve(problem, solver="exact")
        assert exact.optimal, p.mission
        by_seed = {
            seed: missionplan.solve(problem, solver="ga", seed=seed, generations=GENERATIONS)
            for seed in SEEDS
        }
        out.append((p, exact.cost, by_seed))
    return out


def test_ga_reaches_the_proven_optimum_for_most_seeds(runs) -> None:
    hits = 0
    misses = []
    for p, optimum, by_seed in runs:
        for seed, r in by_seed.items():
            if r.valid and r.cost <= optimum + 1e-9:
                hits += 1
            else:
                misses.append((p.mission, seed, r.cost, optimum))
    total = len(runs) * len(SEEDS)
    assert hits >= HIT_RATE * total, f"{hits}/{total} hits; misses: {misses}"


def test_every_problem_is_solved_by_some_seed(runs) -> None:
    # Not one lucky seed overall: every single problem is solved by some seed.
    unsolved = [
        (p.mission, optimum, {s: r.cost for s, r in by_seed.items()})
        for p, optimum, by_seed in runs
        if not any(r.valid and r.cost <= optimum + 1e-9 for r in by_seed.values())
    ]
    assert not unsolved


def test_ga_results_agree_with_the_spec_and_never_beat_the_optimum(runs) -> None:
    for p, optimum, by_seed in runs:
        for seed, r in by_seed.items():
            ctx = f"mission={p.mission!r} avoid={p.avoid} seed={seed}: {r.plan} {r.cost}"
            if not r.valid:  # counted as a miss above
                assert r.cost is None and r.tasks_completed < len(p.tasks), ctx
                continue
            mine = check(p.tasks, r.plan, p.sites, p.start_costs, p.costs, p.avoid)
            assert mine.valid and mine.trimmed == list(r.plan), ctx
            assert r.cost == pytest.approx(mine.cost, abs=1e-9), ctx
            assert r.cost >= optimum - 1e-9, ctx
            # `optimal` only when proved; the GA proves nothing it is not.
            if r.optimal:
                assert r.cost == pytest.approx(optimum, abs=1e-9), ctx
            assert r.tasks_completed == len(p.tasks), ctx


def test_ga_without_a_valid_plan_reports_progress() -> None:
    # A one-gene genome decodes to x, xx or xxx: it can finish "a" but never
    # "b & c". The spec's result then says valid false, cost null, and how
    # many tasks the best plan completed; the GA proves no infeasibility.
    problem = missionplan.Problem(
        sites=["a", "b", "c"],
        start_costs=[1, 1, 1],
        costs=[[0, 1, 1], [1, 0, 1], [1, 1, 0]],
        mission="a ; b & c",
    )
    r = missionplan.solve(problem, solver="ga", seed=1, generations=5, genome_length=1)
    assert not r.valid and r.cost is None
    assert r.tasks_completed == 1
    assert not r.optimal and not r.proved_infeasible
    d = r.to_dict()
    assert d["valid"] is False and d["cost"] is None and d["tasks_completed"] == 1
    assert not d.get("proved_infeasible", False)

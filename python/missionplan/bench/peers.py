"""Peer solvers on the same instances and budgets (optional extras).

- ``ortools``: OR-Tools routing, guided local search under the time budget;
  TSP instances directly, GTSP instances with one disjunction (exactly one
  node) per cluster, from the start node of our mission.
- ``elkai``: LKH through elkai (TSP instances only; elkai has no time limit,
  it runs a fixed number of LKH runs, so its time is reported, not set).
- :func:`deap_ga`: the paper's GA written with DEAP (population 150, 100
  generations, SUS, elite 1, one-point crossover at the middle, swap and
  replace mutations, 5 memetic local-search steps on the best, plain infinity
  for invalid genomes), with fitness from the core's verifier, for a speed
  comparison with the C++ GA in the same configuration.

Each is imported only when used; :func:`available` says which are installed
and why the others are not.

:func:`solve_mission` runs a peer on a *mission* rather than on a TSPLIB file:
on missions whose shape a routing model can express (:func:`routing_shape`:
one task that is a conjunction of sites and either-groups, optionally
followed by a task of one site to end at), so that the generator's ``tour``
and ``and-of-ors`` missions can be compared with the peers at equal time.
"""

from __future__ import annotations

import importlib
import math
import random
import time
from dataclasses import dataclass
from typing import Any

from ..mission import fold_formula

__all__ = ["RoutingShape", "available", "deap_ga", "routing_shape", "run_peer", "solve_mission"]

PEERS = ("ortools", "elkai")
_MODULES = {"ortools": "ortools.constraint_solver.pywrapcp", "elkai": "elkai", "deap": "deap"}


def available(name: str) -> tuple[bool, str]:
    """(installed, reason when not)."""
    try:
        importlib.import_module(_MODULES[name])
        return True, ""
    except ImportError as e:
        return False, f"{name} is not installed ({e}); pip install 'missionplan[bench]'"


def _matrix_and_nodes(spec: dict[str, Any]):
    """The instance's matrix and, for GTSP, the depot and the clusters."""
    from . import tsplib

    inst = tsplib.read_cached(spec["file"])
    return inst, inst.matrix


def run_peer(
    peer: str, problem, spec: dict[str, Any], time_limit: float = 1.0, seed: int = 1, **_: Any
) -> dict[str, Any]:
    """Runs a peer on a tsp / gtsp job; a row like run_job's."""
    if spec["kind"] not in ("tsp", "gtsp"):
        return {"valid": False, "cost": None, "skipped": f"{peer} runs TSP/GTSP instances only"}
    ok, why = available(peer)
    if not ok:
        return {"valid": False, "cost": None, "skipped": why}
    inst, m = _matrix_and_nodes(spec)
    t0 = time.perf_counter()
    if peer == "elkai":
        if spec["kind"] != "tsp":
            return {"valid": False, "cost": None, "skipped": "elkai solves plain TSPs only"}
        import elkai

        tour = elkai.DistanceMatrix(m.tolist()).solve_tsp(runs=10)
        cost = int(sum(m[tour[k], tour[k + 1]] for k in range(len(tour) - 1)))
        return {"valid": True, "cost": float(cost), "time_s": time.perf_counter() - t0}
    if peer == "ortools":
        found = _ortools(inst, m, spec, time_limit)
        return {"valid": found is not None, "cost": found, "time_s": time.perf_counter() - t0}
    raise ValueError(f"peer: unknown peer {peer!r} (expected one of {', '.join(PEERS)})")


def _ortools(inst, m, spec, time_limit: float) -> float | None:
    from ortools.constraint_solver import pywrapcp, routing_enums_pb2

    n = inst.dimension
    depot = spec.get("start", 0)
    if spec["kind"] == "gtsp":
        from .tsplib import gtsp_start_cluster

        first = gtsp_start_cluster(inst)
        # The start cluster's other nodes are not needed: leave them out.
        nodes = [depot] + [v for k, s in enumerate(inst.sets) if k != first for v in s]
    else:
        nodes = list(range(n))
    sub = m[[[a] for a in nodes], nodes]
    manager = pywrapcp.RoutingIndexManager(len(nodes), 1, 0)
    routing = pywrapcp.RoutingModel(manager)

    def dist(i, j):
        return int(sub[manager.IndexToNode(i), manager.IndexToNode(j)])

    cb = routing.RegisterTransitCallback(dist)
    routing.SetArcCostEvaluatorOfAllVehicles(cb)
    if spec["kind"] == "gtsp":
        where = {v: k for k, v in enumerate(nodes)}
        for k, s in enumerate(inst.sets):
            if k != gtsp_start_cluster(inst):
                # No penalty: exactly one node of the cluster is visited.
                routing.AddDisjunction([manager.NodeToIndex(where[v]) for v in s])
    params = pywrapcp.DefaultRoutingSearchParameters()
    params.first_solution_strategy = routing_enums_pb2.FirstSolutionStrategy.PATH_CHEAPEST_ARC
    params.local_search_metaheuristic = (
        routing_enums_pb2.LocalSearchMetaheuristic.GUIDED_LOCAL_SEARCH
    )
    params.time_limit.FromMilliseconds(max(1, int(1000 * time_limit)))
    sol = routing.SolveWithParameters(params)
    return float(sol.ObjectiveValue()) if sol else None


# -- peers on missions ----------------------------------------------------------


@dataclass(frozen=True)
class RoutingShape:
    """A mission a routing solver can express: from the start, visit one site
    of each group (a group of one is a site to visit), then, if ``end`` is set,
    end at that site. Site indices into the problem's sites."""

    groups: tuple[tuple[int, ...], ...]
    end: int | None

    @property
    def is_tsp(self) -> bool:
        return all(len(g) == 1 for g in self.groups)


def _and_or_tree(formula: Any) -> Any:
    """('atom', i) / ('and', [...]) / ('or', [...]) from a task's formula (the
    core's tree, chains of one operator flattened), or None when it uses
    anything else (negation, atleast, constants)."""

    def combine(node: Any, kids: list[Any]) -> Any:
        if node.kind == "atom":
            return ("atom", node.site_index)
        if node.kind not in ("and", "or") or any(c is None for c in kids):
            return None
        return (node.kind, [x for c in kids for x in (c[1] if c[0] == node.kind else [c])])

    return fold_formula(formula, combine)


def routing_shape(problem) -> RoutingShape | None:
    """The routing model of a TSP- or GTSP-shaped mission (see
    :class:`RoutingShape`), or None when the mission has another shape:
    more than two tasks, a second task that is not one site, negation,
    ``atleast``, a site in two groups, or the end site inside a group."""
    tasks = problem.mission.tasks
    if not 1 <= len(tasks) <= 2:
        return None
    root = _and_or_tree(tasks[0].formula)
    if root is None:
        return None
    groups: list[tuple[int, ...]] = []
    for c in root[1] if root[0] == "and" else [root]:
        if c[0] == "atom":
            groups.append((c[1],))
        elif c[0] == "or" and all(k[0] == "atom" for k in c[1]):
            groups.append(tuple(k[1] for k in c[1]))
        else:
            return None
    used = [i for g in groups for i in g]
    if len(used) != len(set(used)):
        return None
    end = None
    if len(tasks) == 2:
        last = _and_or_tree(tasks[1].formula)
        if last is None or last[0] != "atom" or last[1] in used:
            return None
        end = last[1]
    return RoutingShape(tuple(groups), end)


def solve_mission(peer: str, problem, time_limit: float = 1.0, seed: int = 1) -> dict[str, Any]:
    """Runs ``peer`` on a routing-shaped mission (:func:`routing_shape`).

    Returns valid, cost (recomputed from the problem's costs), plan (site
    names, checked by the core's verifier), time_s and time_to_best_s (when
    the final plan was first found; elkai reports no intermediate tours, so
    there it is the run's time), or ``skipped`` with the reason."""
    from ..verify import verify

    shape = routing_shape(problem)
    if shape is None:
        return {
            "valid": False,
            "cost": None,
            "skipped": f"{peer} runs TSP/GTSP-shaped missions only",
        }
    if peer == "elkai" and not shape.is_tsp:
        return {"valid": False, "cost": None, "skipped": "elkai solves plain TSPs only"}
    if peer not in PEERS:
        raise ValueError(f"peer: unknown peer {peer!r} (expected one of {', '.join(PEERS)})")
    ok, why = available(peer)
    if not ok:
        return {"valid": False, "cost": None, "skipped": why}
    # Nodes: 0 the start, then the groups' sites, then the end site (or a
    # free dummy end when the mission may end anywhere). Arcs into the start
    # and out of the end are never part of an open path: 0.
    import numpy as np

    sites = [i for g in shape.groups for i in g]
    n = len(sites) + 2
    c = np.zeros((n, n))
    c[0, 1:-1] = problem.start_costs[sites]
    c[1:-1, 1:-1] = problem.costs[np.ix_(sites, sites)]
    if shape.end is not None:
        c[0, -1] = problem.start_costs[shape.end]
        c[1:-1, -1] = problem.costs[sites, shape.end]
    np.fill_diagonal(c, 0.0)

    t0 = time.perf_counter()
    if peer == "ortools":
        order, t_best = _ortools_path(c, shape, time_limit, t0)
    else:
        order, t_best = _elkai_path(c)
    elapsed = time.perf_counter() - t0
    if order is None:
        return {"valid": False, "cost": None, "time_s": elapsed}
    plan = [problem.sites[sites[k - 1]] for k in order]
    if shape.end is not None:
        plan.append(problem.sites[shape.end])
    v = verify(problem, plan)
    return {
        "valid": bool(v.valid),
        "cost": float(v.cost) if v.valid and v.cost is not None else None,
        "plan": plan,
        "time_s": elapsed,
        "time_to_best_s": t_best if t_best is not None else elapsed,
    }


def _ortools_path(c, shape: RoutingShape, time_limit: float, t0: float):
    """The visited inner nodes in order, and the time the final route was
    first found. Arc costs are scaled to integers so that any path costs at
    most about 1e9 (a resolution of 1e-9 * n relative to the largest arc)."""
    from ortools.constraint_solver import pywrapcp, routing_enums_pb2

    n = len(c)
    scale = 1e9 / (max(float(c.max()), 1e-12) * n)
    manager = pywrapcp.RoutingIndexManager(n, 1, [0], [n - 1])
    routing = pywrapcp.RoutingModel(manager)
    arcs = (c * scale).round().astype(int).tolist()
    cb = routing.RegisterTransitCallback(
        lambda i, j: arcs[manager.IndexToNode(i)][manager.IndexToNode(j)]
    )
    routing.SetArcCostEvaluatorOfAllVehicles(cb)
    k = 1
    for g in shape.groups:
        if len(g) > 1:  # no penalty: exactly one node of the group is visited
            routing.AddDisjunction([manager.NodeToIndex(k + j) for j in range(len(g))])
        k += len(g)
    found: list[tuple[float, int]] = []
    routing.AddAtSolutionCallback(
        lambda: found.append((time.perf_counter() - t0, routing.CostVar().Value()))
    )
    params = pywrapcp.DefaultRoutingSearchParameters()
    params.first_solution_strategy = routing_enums_pb2.FirstSolutionStrategy.PATH_CHEAPEST_ARC
    params.local_search_metaheuristic = (
        routing_enums_pb2.LocalSearchMetaheuristic.GUIDED_LOCAL_SEARCH
    )
    params.time_limit.FromMilliseconds(max(1, int(1000 * time_limit)))
    sol = routing.SolveWithParameters(params)
    if not sol:
        return None, None
    order, i = [], routing.Start(0)
    while not routing.IsEnd(i):
        node = manager.IndexToNode(i)
        if node != 0:
            order.append(node)
        i = sol.Value(routing.NextVar(i))
    final = sol.ObjectiveValue()
    t_best = next((t for t, c in found if c <= final), None)
    return order, t_best


def _elkai_path(c):
    """LKH on the asymmetric matrix that forces the arc end -> start, so that
    the tour read from the start is the open path start -> ... -> end. LKH
    reads integer weights and, for an ATSP, needs them below about 1e7
    (INT_MAX / 2 / its precision 100): costs are scaled so that the forcing
    weight, more than any path, stays at 5e6 (about 1e-6 relative resolution
    on missions of 40 sites)."""
    import elkai
    import numpy as np

    n = len(c)
    top = max(float(c.max()), 1e-12)
    scale = 5e6 / (top * (n + 1))
    big = int(top * scale * n) + 1  # more than any path without the forced arc
    m = (c * scale).round().astype(int)
    m[:, 0] = big  # into the start only from the end
    m[-1, :] = big  # out of the end only to the start
    m[-1, 0] = 0
    np.fill_diagonal(m, 0)
    tour = elkai.DistanceMatrix(m.tolist()).solve_tsp(runs=10)
    if tour and tour[-1] == tour[0]:
        tour = tour[:-1]
    k = tour.index(0)
    tour = tour[k:] + tour[:k]
    if tour[-1] != n - 1:  # LKH ignored the forced arc: not a valid path
        return None, None
    return list(tour[1:-1]), None


# -- the paper's GA in DEAP -----------------------------------------------------


def deap_ga(
    problem,
    seed: int = 1,
    population: int = 150,
    generations: int = 100,
    local_search: int = 5,
    crossover: float = 0.9,
    mutation: float = 0.1,
) -> dict[str, Any]:
    """The paper's GA with DEAP's toolbox; returns cost (None if no valid
    plan), time_s and evaluations."""
    from deap import base, creator

    from ..verify import verify

    rng = random.Random(seed)
    random.seed(seed)  # DEAP's selSUS and shuffles use the global generator
    alphabet = list(problem.mission.named_site_indices)
    g = max(1, len(alphabet))
    if not hasattr(creator, "MpFitness"):
        creator.create("MpFitness", base.Fitness, weights=(-1.0,))
        creator.create("MpIndividual", list, fitness=creator.MpFitness)
    evaluations = [0]

    def evaluate(ind):
        evaluations[0] += 1
        for r in (1, 2, 3):
            v = verify(problem, ind, r)
            if v.valid:
                return (v.cost,)
        return (math.inf,)

    def shuffled():
        s = alphabet[:]
        rng.shuffle(s)
        return creator.MpIndividual((s * g)[:g])

    def with_repetition():
        return creator.MpIndividual(rng.choice(alphabet) for _ in range(g))

    def mutate(ind, swap_p, replace_p):
        if rng.random() < swap_p and g > 1:
            i, j = rng.sample(range(g), 2)
            ind[i], ind[j] = ind[j], ind[i]
        if rng.random() < replace_p:
            ind[rng.randrange(g)] = rng.choice(alphabet)
        return ind

    def weight(ind):  # SUS needs a fitness to maximise: 1 / cost, 0 when invalid
        c = ind.fitness.values[0]
        return 0.0 if not math.isfinite(c) else 1.0 / (1.0 + c)

    t0 = time.perf_counter()
    pop = [shuffled() for _ in range(population // 2)]
    pop += [with_repetition() for _ in range(population - len(pop))]
    for ind in pop:
        ind.fitness.values = evaluate(ind)
    toolbox = base.Toolbox()
    for _ in range(generations):
        elite = toolbox.clone(min(pop, key=lambda i: i.fitness.values[0]))
        # SUS on 1 / (1 + cost): DEAP's selStochasticUniversalSampling sums raw
        # fitness values, which an infinite (invalid) cost would break.
        ws = [weight(i) for i in pop]
        if sum(ws) > 0:
            chosen = _sus(pop, ws, population - 1, rng)
        else:
            chosen = [rng.choice(pop) for _ in range(population - 1)]
        offspring = [toolbox.clone(i) for i in chosen]
        rng.shuffle(offspring)
        for a, b in zip(offspring[::2], offspring[1::2]):
            if rng.random() < crossover:
                h = g // 2
                a[h:], b[h:] = b[h:], a[h:]
        for ind in offspring:
            mutate(ind, mutation, mutation)
            ind.fitness.values = evaluate(ind)
        pop = [elite] + offspring
        best = min(pop, key=lambda i: i.fitness.values[0])
        for _ in range(local_search):
            c = mutate(toolbox.clone(best), 1.0, 1.0)
            c.fitness.values = evaluate(c)
            if c.fitness.values[0] < best.fitness.values[0]:
                best[:] = c
                best.fitness.values = c.fitness.values
    best = min(pop, key=lambda i: i.fitness.values[0])
    cost = best.fitness.values[0]
    return {
        "cost": cost if math.isfinite(cost) else None,
        "time_s": time.perf_counter() - t0,
        "evaluations": evaluations[0],
    }


def _sus(pop, weights, k, rng):
    """Stochastic universal sampling of k individuals by weight."""
    total = sum(weights)
    step = total / k
    start = rng.uniform(0, step)
    chosen, acc, i = [], weights[0], 0
    for p in (start + j * step for j in range(k)):
        while acc < p and i < len(pop) - 1:
            i += 1
            acc += weights[i]
        chosen.append(pop[i])
    return chosen

"""Seeded random missions that read like a service robot's errands.

``random_problem(num_sites, seed, shape)`` places ``num_sites`` sites uniformly
at random on a square (a coordinates problem, Euclidean costs) and writes a
mission over them:

- ``tour``: visit every site, then come back to the dock (a closed tour, the
  TSP as a mission): ``room1 & room2 & ... ; dock``;
- ``and-of-ors``: one task, a conjunction of small disjunctions (the GTSP as a
  mission): ``(store1 | store2) & (printer1 | printer2 | printer3) & mail1``;
- ``errand``: a sequence of small AND / OR tasks of 1 to 3 sites, the paper's
  random missions: ``(store1 | store2) ; lab1 & lab2 ; mail1``;
- ``mixed``: errands plus ``atleast`` ("two of three assistants"), negations
  inside a task ("to the desk, not through the hall") and globally avoided
  sites, ending at the dock;
- ``staged``: a few (about one per 25 sites, at least 2) large tasks in
  sequence, each a conjunction of sites, either-groups and ``atleast`` groups,
  sometimes with a negation, then the dock: "inspect all labs and either
  store, then two of three assistants and the mail room, then home".

Every mission is satisfiable by construction: each task's negated sites are
disjoint from the sites it needs, avoided sites are never needed, and the plan
that visits exactly the needed sites task by task (:func:`witness_plan`) is
checked with the core's verifier before the problem is returned.

The same ``(num_sites, seed, shape, side)`` always gives the same problem (one
``random.Random(seed)``, never the global generator).
"""

from __future__ import annotations

import random
from dataclasses import dataclass, field

from ..problem import Problem
from ..verify import verify

__all__ = ["SHAPES", "GeneratedMission", "generate", "random_problem", "witness_plan"]

SHAPES = ("tour", "and-of-ors", "errand", "mixed", "staged")

# Site categories by the kind of task that names them, in the field's words.
_ALL_WORDS = ("lab", "room", "ward", "office", "bay")  # "inspect all labs"
_EITHER_WORDS = ("store", "printer", "kitchen", "charger", "lift")  # "either store"
_ATLEAST_WORDS = ("assistant", "nurse", "guard")  # "two of three assistants"
_SINGLE_WORDS = ("mail", "desk", "lobby", "archive", "pharmacy")
_AVOID_WORDS = ("wetfloor", "construction")


@dataclass
class _Task:
    """One task: its formula and the sites a witness visits to do it."""

    text: str
    needed: list[str]
    named: list[str]  # the sites the task names positively


@dataclass
class GeneratedMission:
    """A generated mission before it becomes a :class:`Problem`."""

    sites: list[str]
    coordinates: list[tuple[float, float]]
    start: tuple[float, float]
    tasks: list[_Task]
    avoid: list[str] = field(default_factory=list)

    @property
    def mission(self) -> str:
        return " ; ".join(t.text for t in self.tasks)

    def witness(self) -> list[str]:
        return [s for t in self.tasks for s in t.needed]


class _Names:
    """Unique site names per category: lab1, lab2, ..., store1, ..."""

    def __init__(self) -> None:
        self._count: dict[str, int] = {}

    def take(self, word: str, k: int) -> list[str]:
        start = self._count.get(word, 0)
        self._count[word] = start + k
        return [f"{word}{start + i + 1}" for i in range(k)]


def _group(names: list[str], op: str) -> str:
    return names[0] if len(names) == 1 else "(" + f" {op} ".join(names) + ")"


def _split(rng: random.Random, total: int, low: int, high: int) -> list[int]:
    """Random group sizes in [low, high] that sum to total (the last may be
    smaller than low only when total < low)."""
    sizes = []
    while total > 0:
        k = min(rng.randint(low, high), total)
        sizes.append(k)
        total -= k
    return sizes


def _errand_task(rng: random.Random, names: _Names, budget: int, rich: bool) -> _Task:
    """One task using at most ``budget`` (>= 1) new sites."""
    kinds = ["single", "all", "either", "combo"]
    weights = [2, 3, 3, 2]
    if rich:
        kinds.append("atleast")
        weights.append(2)
    while True:
        kind = rng.choices(kinds, weights)[0]
        need = {"single": 1, "all": 2, "either": 2, "combo": 3, "atleast": 3}[kind]
        if need <= budget:
            break
    if kind == "single":
        s = names.take(rng.choice(_SINGLE_WORDS), 1)
        return _Task(s[0], s, s)
    if kind == "all":
        k = rng.randint(2, min(3, budget))
        s = names.take(rng.choice(_ALL_WORDS), k)
        return _Task(" & ".join(s), s, s)
    if kind == "either":
        k = rng.randint(2, min(3, budget))
        s = names.take(rng.choice(_EITHER_WORDS), k)
        return _Task(_group(s, "|"), s[:1], s)
    if kind == "combo":
        k = rng.randint(2, min(3, budget - 1))
        either = names.take(rng.choice(_EITHER_WORDS), k)
        single = names.take(rng.choice(_SINGLE_WORDS), 1)
        return _Task(f"{_group(either, '|')} & {single[0]}", either[:1] + single, either + single)
    m = rng.randint(3, min(4, budget))
    k = rng.randint(2, m - 1)
    s = names.take(rng.choice(_ATLEAST_WORDS), m)
    return _Task(f"atleast({k}, {', '.join(s)})", s[:k], s)


def _shares(rng: random.Random, total: int, parts: int) -> list[int]:
    """``parts`` sizes >= 1 summing to ``total``, roughly equal."""
    cuts = sorted(rng.sample(range(1, total), parts - 1)) if parts > 1 else []
    sizes = [b - a for a, b in zip([0] + cuts, cuts + [total])]
    mean = total / parts
    # Pull towards equal shares so no stage is trivial or dominant.
    even = [round(mean * (k + 1)) - round(mean * k) for k in range(parts)]
    sizes = [max(1, (a + 3 * b) // 4) for a, b in zip(sizes, even)]
    sizes[-1] += total - sum(sizes)
    while sizes[-1] < 1:  # rounding took too much from the last
        k = max(range(parts - 1), key=lambda i: sizes[i])
        sizes[k] -= 1
        sizes[-1] += 1
    return sizes


def _stage(rng: random.Random, names: _Names, budget: int) -> _Task:
    """A conjunction of errand parts using exactly ``budget`` sites."""
    parts, needed, named = [], [], []
    while budget > 0:
        t = _errand_task(rng, names, budget, rich=True)
        budget -= len(t.named)
        parts.append(t)
        needed += t.needed
        named += t.named
    return _Task(" & ".join(p.text for p in parts), needed, named)


def _add_negations(rng: random.Random, tasks: list[_Task], rate: float) -> None:
    """Adds ``& !x`` to some tasks, x a site another task needs ("to the desk,
    not through the hall"). x is never one of the task's own sites."""
    all_sites = [s for t in tasks for s in t.named]
    for t in tasks:
        if rng.random() >= rate:
            continue
        others = [s for s in all_sites if s not in t.named]
        if not others:
            continue
        # No task has a top-level "|", so "& !x" needs no parentheses.
        t.text = f"{t.text} & !{rng.choice(others)}"


def generate(
    num_sites: int, seed: int, shape: str = "errand", side: float = 100.0
) -> GeneratedMission:
    """The random mission and sites (see the module docstring)."""
    if shape not in SHAPES:
        raise ValueError(f"shape: unknown shape {shape!r} (expected one of {', '.join(SHAPES)})")
    if num_sites < 1:
        raise ValueError(f"num_sites: must be >= 1 (got {num_sites})")
    if shape in ("tour", "mixed", "staged") and num_sites < 2:
        raise ValueError(f"num_sites: shape {shape!r} needs at least 2 sites (a dock and one more)")
    rng = random.Random(seed)
    start = (round(rng.uniform(0, side), 3), round(rng.uniform(0, side), 3))
    names = _Names()
    tasks: list[_Task] = []
    avoid: list[str] = []
    dock = shape in ("tour", "mixed", "staged")
    budget = num_sites - (1 if dock else 0)

    if shape == "tour":
        rooms = names.take("room", budget)
        tasks.append(_Task(" & ".join(rooms), rooms, rooms))
    elif shape == "and-of-ors":
        groups, needed, named = [], [], []
        for k in _split(rng, budget, 1, 4):
            word = rng.choice(_EITHER_WORDS if k > 1 else _SINGLE_WORDS)
            s = names.take(word, k)
            groups.append(_group(s, "|"))
            needed.append(s[0])
            named += s
        tasks.append(_Task(" & ".join(groups), needed, named))
    elif shape == "staged":
        stages = max(1, min(budget // 2, max(2, round(budget / 25))))
        for share in _shares(rng, budget, stages):
            tasks.append(_stage(rng, names, share))
        _add_negations(rng, tasks, rate=0.3)
    else:
        rich = shape == "mixed"
        if rich and budget >= 6:
            n_avoid = max(1, round(0.05 * budget))
            avoid = names.take(rng.choice(_AVOID_WORDS), n_avoid)
            budget -= n_avoid
        while budget > 0:
            t = _errand_task(rng, names, budget, rich)
            budget -= len(t.named)
            tasks.append(t)
        if rich:
            _add_negations(rng, tasks, rate=0.3)
    if dock:
        tasks.append(_Task("dock", ["dock"], ["dock"]))

    sites = [s for t in tasks for s in t.named] + avoid
    coordinates = [(round(rng.uniform(0, side), 3), round(rng.uniform(0, side), 3)) for _ in sites]
    if dock:
        coordinates[sites.index("dock")] = start
    return GeneratedMission(sites, coordinates, start, tasks, avoid)


def random_problem(
    num_sites: int, seed: int, shape: str = "errand", side: float = 100.0
) -> Problem:
    """A satisfiable random mission problem on ``num_sites`` random Euclidean
    sites (see the module docstring). Deterministic for its arguments."""
    g = generate(num_sites, seed, shape, side)
    problem = Problem(
        sites=g.sites,
        start=g.start,
        coordinates=g.coordinates,
        mission=g.mission,
        avoid=g.avoid,
        metadata={
            "name": f"random-{shape}-{num_sites}-s{seed}",
            "description": f"random {shape} mission on {num_sites} sites, seed {seed} "
            f"(missionplan generate --sites {num_sites} --seed {seed} --shape {shape})",
        },
    )
    check = verify(problem, g.witness())
    if not check.valid:  # a bug in this generator, never expected
        raise AssertionError(f"generated mission is not satisfied by its witness: {g.mission}")
    return problem


def witness_plan(
    num_sites: int, seed: int, shape: str = "errand", side: float = 100.0
) -> list[str]:
    """A plan that satisfies ``random_problem(num_sites, seed, shape, side)``."""
    return generate(num_sites, seed, shape, side).witness()

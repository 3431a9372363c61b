"""An independent, deliberately naive reading of docs/semantics.md.

Nothing here parses mission text: a task is a formula tree built in Python
(``Atom``, ``Not``, ``And``, ``Or``, ``AtLeast``) or any predicate over the set
of site names seen in a segment. The tree can be *rendered* to mission text
with random spellings of the operators, which is what the property tests feed
to the core; the core's answer is then compared with the answer computed here
straight from the spec's definitions:

    v_0 = 0
    v_i = v_{i-1}                    if phi_i is true on the empty segment
        = min { j > v_{i-1} : t(v_{i-1}+1 .. j) satisfies phi_i }
        = infinity                   otherwise (or if v_{i-1} is infinity)

    valid iff v_k is finite and no avoided site occurs in t(1..v_k);
    cost  = c(S, t(1)) + sum_{i=2..v_k} c(t(i-1), t(i)), 0 when v_k = 0.

This module is small on purpose and favours being obviously right over being
fast: ``completion`` re-checks every segment from scratch.
"""

from __future__ import annotations

import itertools
import math
import random
from collections.abc import Callable, Sequence
from dataclasses import dataclass

# --------------------------------------------------------------------------
# Formula trees
# --------------------------------------------------------------------------


@dataclass(frozen=True)
class Atom:
    """``<>name``: true on a segment iff the site occurs in it."""

    name: str


@dataclass(frozen=True)
class Not:
    arg: Formula


@dataclass(frozen=True)
class And:
    args: tuple[Formula, ...]


@dataclass(frozen=True)
class Or:
    args: tuple[Formula, ...]


@dataclass(frozen=True)
class AtLeast:
    """``atleast(k, e1, ..., em)``: at least k of the operands are true."""

    k: int
    args: tuple[Formula, ...]


Formula = Atom | Not | And | Or | AtLeast
Task = Formula | Callable[[frozenset[str]], bool]


def holds(f: Formula, seen: frozenset[str] | set[str]) -> bool:
    """Truth of formula ``f`` on a segment in which exactly ``seen`` occur."""
    if isinstance(f, Atom):
        return f.name in seen
    if isinstance(f, Not):
        return not holds(f.arg, seen)
    if isinstance(f, And):
        return all(holds(a, seen) for a in f.args)
    if isinstance(f, Or):
        return any(holds(a, seen) for a in f.args)
    if isinstance(f, AtLeast):
        return sum(holds(a, seen) for a in f.args) >= f.k
    raise TypeError(f"not a formula: {f!r}")


def atoms(f: Formula) -> frozenset[str]:
    """The site names a formula mentions."""
    if isinstance(f, Atom):
        return frozenset([f.name])
    if isinstance(f, Not):
        return atoms(f.arg)
    return frozenset().union(*(atoms(a) for a in f.args))


def predicate(task: Task) -> Callable[[frozenset[str]], bool]:
    if callable(task) and not isinstance(task, Atom | Not | And | Or | AtLeast):
        return task
    return lambda seen: holds(task, seen)


def satisfiable(f: Formula, avoid: Sequence[str] = ()) -> bool:
    """Some set of the formula's non-avoided atoms makes it true (brute force)."""
    usable = sorted(atoms(f) - set(avoid))
    return any(
        holds(f, frozenset(c))
        for r in range(len(usable) + 1)
        for c in itertools.combinations(usable, r)
    )


# --------------------------------------------------------------------------
# Rendering formula trees to mission text, with random spellings
# --------------------------------------------------------------------------

ATOM_SPELLINGS = ("{}", "<>{}", "F {}", "◇{}")
NOT_SPELLINGS = ("!", "~", "not ", "¬")
AND_SPELLINGS = ("&", "and", "∧")
OR_SPELLINGS = ("|", "or", "∨")


def render(f: Formula, rng: random.Random | None = None) -> str:
    """Mission text for ``f``. With ``rng``, operator spellings, optional
    parentheses and spacing are chosen at random; without, the plainest ASCII.

    ``&`` inside ``|`` (or the reverse) is always parenthesised, so the text
    never triggers the mixed-precedence warning, and its meaning never depends
    on precedence between ``&`` and ``|``. ``!`` binds tightest, so its operand
    is parenthesised unless it is an atom, a negation or an ``atleast``.
    """

    def pick(options):
        return options[0] if rng is None else rng.choice(options)

    def maybe_paren(text: str) -> str:
        return f"({text})" if rng is not None and rng.random() < 0.2 else text

    def sp() -> str:
        return " " if rng is None else rng.choice(("", " ", " ", "  "))

    def go(g: Formula) -> str:
        if isinstance(g, Atom):
            return pick(ATOM_SPELLINGS).format(g.name)
        if isinstance(g, Not):
            inner = go(g.arg)
            if not isinstance(g.arg, Atom | Not | AtLeast):
                inner = f"({inner})"
            return pick(NOT_SPELLINGS) + inner
        if isinstance(g, AtLeast):
            parts = [str(g.k)] + [maybe_paren(go(a)) for a in g.args]
            return "atleast(" + ",".join(sp() + p + sp() for p in parts) + ")"
        if isinstance(g, And | Or):
            other = Or if isinstance(g, And) else And
            pieces = []
            for a in g.args:
                text = go(a)
                if isinstance(a, other):
                    text = f"({text})"
                elif isinstance(a, And | Or):
                    text = maybe_paren(text)
                pieces.append(text)
            spellings = AND_SPELLINGS if isinstance(g, And) else OR_SPELLINGS
            out = pieces[0]
            for p in pieces[1:]:
                op = pick(spellings)
                # Word operators need blanks around them; symbols may go without.
                out += f" {op} {p}" if op.isalpha() else f"{sp()}{op}{sp()}{p}"
            return out
        raise TypeError(f"not a formula: {g!r}")

    return maybe_paren(go(f))


def render_mission(tasks: Sequence[Formula], rng: random.Random | None = None) -> str:
    """A mission text for the task sequence: ``a ; b``, ``a then b`` or the
    paper's nested form ``<>((a) & <>((b) & <>(c)))``, chosen at random."""
    texts = [render(t, rng) for t in tasks]
    style = "semicolon" if rng is None else rng.choice(("semicolon", "then", "nested"))
    if style == "nested":
        inner = texts[-1]
        for text in reversed(texts[:-1]):
            inner = f"({text}) & <>({inner})"
        return f"<>({inner})"
    if style == "then":
        return " then ".join(texts)
    return (rng.choice((";", " ;", "; ", " ; ")) if rng else " ; ").join(texts)


# --------------------------------------------------------------------------
# The satisfaction rule and the cost
# --------------------------------------------------------------------------


def completion(tasks: Sequence[Task], plan: Sequence[str]) -> list[int | None]:
    """v_1 .. v_k of the spec (1-based plan positions), None for infinity.

    Straight from the definition: every candidate segment is checked from
    scratch."""
    out: list[int | None] = []
    prev: int | None = 0
    for task in tasks:
        pred = predicate(task)
        if prev is None:
            out.append(None)
            continue
        if pred(frozenset()):
            out.append(prev)
            continue
        found = None
        for j in range(prev + 1, len(plan) + 1):
            if pred(frozenset(plan[prev:j])):  # t(prev+1 .. j)
                found = j
                break
        out.append(found)
        prev = found
    return out


def plan_cost(
    plan: Sequence[str], sites: Sequence[str], start_costs: Sequence[float], costs
) -> float:
    """c(S, t(1)) + sum of the legs; 0 for the empty plan."""
    if not plan:
        return 0.0
    index = {s: i for i, s in enumerate(sites)}
    idx = [index[s] for s in plan]
    total = start_costs[idx[0]]
    for a, b in itertools.pairwise(idx):
        total += costs[a][b]
    return total


@dataclass
class Check:
    valid: bool
    cost: float | None  # None when not valid
    tasks_completed: int
    completion: list[int | None]  # v_i for counted tasks, None otherwise
    trimmed: list[str]  # t(1..v_k) when valid


def check(
    tasks: Sequence[Task],
    plan: Sequence[str],
    sites: Sequence[str],
    start_costs: Sequence[float],
    costs,
    avoid: Sequence[str] = (),
) -> Check:
    """Everything the spec says about one plan.

    Global avoidance: an avoided site may not occur in t(1..v_k).
    ``tasks_completed`` counts the tasks finished (v_i finite) strictly before
    the first visit to an avoided site (the spec's Result JSON section);
    ``completion`` reports v_i for exactly those tasks and None for the rest.
    """
    v = completion(tasks, plan)
    avoided = set(avoid)
    first_avoided = next((q for q, s in enumerate(plan, 1) if s in avoided), math.inf)
    done = 0
    for vi in v:
        if vi is None or vi >= first_avoided:
            break
        done += 1
    counted = [vi if i < done else None for i, vi in enumerate(v)]
    valid = done == len(tasks)
    if not valid:
        return Check(False, None, done, counted, [])
    vk = v[-1] if v else 0
    trimmed = list(plan[:vk])
    return Check(True, plan_cost(trimmed, sites, start_costs, costs), done, counted, trimmed)


# --------------------------------------------------------------------------
# Brute-force optimum
# --------------------------------------------------------------------------


def plan_length_bound(tasks: Sequence[Formula], sites: Sequence[str], avoid=()) -> int:
    """A length that some optimal plan never exceeds (when a valid plan exists).

    Why. Follow a plan position by position and write down its state after
    position j: (t(j), the task being worked on, the set of that task's atoms
    seen since the previous task finished). By the definition of v_i, which
    tasks finish where after position j depends only on this state and on
    t(j+1..): the task is true on a segment exactly when it is true on that
    set of its atoms. So if the same state occurs after positions p < q,
    deleting t(p+1..q) leaves a plan that finishes the remaining tasks exactly
    like the original, still avoids what it avoided, and costs no more (the
    deleted legs cost >= 0, and the leg out of t(q) now leaves t(p) = t(q)).
    Hence some optimal plan has pairwise distinct states, and it is counted
    like this. During task i's segment (before its last position v_i) the set
    of seen atoms grows along a chain of sets that do not satisfy task i; the
    full set of its (non-avoided) atoms cannot be on it, since then nothing
    could ever complete the task; so the chain has at most a_i members, where
    a_i is the number of non-avoided atoms of task i. Each member pairs with
    at most n distinct last sites (n non-avoided sites), so task i's segment
    has at most a_i * n positions before v_i, plus v_i itself; the very first
    state is at S, which is no site, and adds one more. Tasks true on the empty
    segment take no positions. So L <= 1 + n * sum_i a_i.

    (A bound of "tasks x sites" would be wrong for non-metric matrices: a
    cheap hub site may be worth passing through several times within one
    segment, each time with a different set of atoms seen.)
    """
    n = len([s for s in sites if s not in set(avoid)])
    total = 0
    for t in tasks:
        if not holds(t, frozenset()):
            total += len(atoms(t) - set(avoid))
    return 1 + n * total


def brute_force_optimum(
    tasks: Sequence[Formula],
    sites: Sequence[str],
    start_costs: Sequence[float],
    costs,
    avoid: Sequence[str] = (),
) -> tuple[float | None, list[str] | None]:
    """The least cost over all plans of length <= plan_length_bound, and one
    plan that has it; (None, None) when no plan is valid.

    Depth-first enumeration of every plan over the non-avoided sites. Whole
    subtrees are skipped only when no plan in them can be a strictly cheaper
    valid plan than one already found:
      * the prefix is already valid (extensions trim back to it);
      * the prefix already costs >= the best (costs are >= 0);
      * the current task can no longer become true in its segment (no set
        of its non-avoided atoms containing those seen satisfies it);
      * the prefix repeats a state (see plan_length_bound: deleting the
        cycle gives a plan that is no worse, and it is enumerated too).
    Every plan reported is re-checked with ``check`` from scratch.
    """
    avoided = set(avoid)
    allowed = [i for i, s in enumerate(sites) if s not in avoided]
    task_atoms = [frozenset(atoms(t) - avoided) for t in tasks]
    bound = plan_length_bound(tasks, sites, avoid)
    k = len(tasks)

    # Sets of a task's atoms from which the task can still become true.
    alive: list[set[frozenset[str]]] = []
    for t, ta in zip(tasks, task_atoms):
        subsets = [
            frozenset(c) for r in range(len(ta) + 1) for c in itertools.combinations(sorted(ta), r)
        ]
        good = {s for s in subsets if holds(t, s)}
        alive.append({s for s in subsets if any(s <= g for g in good)})

    def skip_trivial(i: int) -> int:
        while i < k and holds(tasks[i], frozenset()):
            i += 1
        return i

    best_cost = math.inf
    best_plan: list[str] | None = None
    prefix: list[int] = []
    on_path: set = set()

    def dfs(last: int, cost: float, task: int, seen: frozenset[str]) -> None:
        nonlocal best_cost, best_plan
        if task == k:
            if cost < best_cost:
                best_cost, best_plan = cost, [sites[i] for i in prefix]
            return
        if len(prefix) >= bound or seen not in alive[task]:
            return
        legs = sorted(allowed, key=lambda j: start_costs[j] if last < 0 else costs[last][j])
        for j in legs:
            c = cost + (start_costs[j] if last < 0 else costs[last][j])
            if c >= best_cost:
                continue
            name = sites[j]
            t, s = task, seen
            if name in task_atoms[t]:
                s = seen | {name}
                if holds(tasks[t], s):
                    t, s = skip_trivial(t + 1), frozenset()
            state = (j, t, s)
            if state in on_path:
                continue
            on_path.add(state)
            prefix.append(j)
            dfs(j, c, t, s)
            prefix.pop()
            on_path.discard(state)

    dfs(-1, 0.0, skip_trivial(0), frozenset())
    if best_plan is None:
        return None, None
    again = check(tasks, best_plan, sites, start_costs, costs, avoid)
    assert again.valid and again.trimmed == best_plan, (best_plan, again)
    assert abs(again.cost - best_cost) <= 1e-9
    return again.cost, best_plan


# --------------------------------------------------------------------------
# Random tiny problems
# --------------------------------------------------------------------------

SITE_POOL = ("a", "b", "c", "d", "e", "A", "B1", "x_2", "R", "s9")


def random_formula(rng: random.Random, names: Sequence[str], depth: int = 2) -> Formula:
    """A random formula over ``names`` with negations and ``atleast``."""
    if depth <= 0 or rng.random() < 0.3:
        a = Atom(rng.choice(names))
        return Not(a) if rng.random() < 0.2 else a
    kind = rng.choices(("and", "or", "not", "atleast"), weights=(4, 4, 1, 2))[0]
    if kind == "not":
        return Not(random_formula(rng, names, depth - 1))
    m = rng.randint(2, 3)
    args = tuple(random_formula(rng, names, depth - 1) for _ in range(m))
    if kind == "and":
        return And(args)
    if kind == "or":
        return Or(args)
    return AtLeast(rng.randint(1, m), args)


@dataclass
class TinyProblem:
    sites: list[str]
    start_costs: list[float]
    costs: list[list[float]]
    tasks: list[Formula]
    avoid: list[str]
    mission: str

    def kwargs(self) -> dict:
        return dict(
            sites=self.sites,
            start_costs=self.start_costs,
            costs=self.costs,
            mission=self.mission,
            avoid=self.avoid,
        )

    def to_json(self) -> dict:
        return {"schema": "missionplan.problem/1", **self.kwargs()}


def random_matrix(rng: random.Random, n: int) -> tuple[list[float], list[list[float]]]:
    """Start costs and an asymmetric, generally non-metric cost matrix: costs
    mostly in [1, 10], some near-zero shortcuts and some very expensive legs."""

    def one() -> float:
        r = rng.random()
        if r < 0.08:
            return 0.0
        if r < 0.25:
            return round(rng.uniform(0.1, 1.0), 3)
        if r < 0.4:
            return round(rng.uniform(20, 50), 3)
        return round(rng.uniform(1, 10), 3)

    start = [one() for _ in range(n)]
    costs = [[0.0 if i == j else one() for j in range(n)] for i in range(n)]
    return start, costs


def random_problem(
    rng: random.Random,
    n_sites: int,
    n_tasks: int,
    atoms_per_task: int = 3,
    depth: int = 2,
    avoid_probability: float = 0.3,
) -> TinyProblem:
    """A random problem whose every task is satisfiable (the core rejects the
    others before any search; that is tested separately)."""
    names = rng.sample(SITE_POOL, n_sites)
    start, costs = random_matrix(rng, n_sites)
    avoid = [rng.choice(names)] if rng.random() < avoid_probability else []
    tasks: list[Formula] = []
    while len(tasks) < n_tasks:
        pool = rng.sample(names, min(atoms_per_task, n_sites))
        f = random_formula(rng, pool, depth)
        if satisfiable(f, avoid):
            tasks.append(f)
    return TinyProblem(names, start, costs, tasks, avoid, render_mission(tasks, rng))

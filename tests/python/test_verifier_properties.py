"""The core's incremental verifier against the paper's Algorithm 2
(verify_reference) and against spec_reference, on random formulas rendered
with random operator spellings and random plans (hypothesis)."""

from __future__ import annotations

import itertools
import random
import warnings

from hypothesis import given, settings
from hypothesis import strategies as st
from spec_reference import (
    And,
    AtLeast,
    Atom,
    Not,
    Or,
    check,
    holds,
    render,
    render_mission,
)

import missionplan

NAMES = ("a", "b", "c", "A", "x_2", "R1")


def formulas(names) -> st.SearchStrategy:
    leaves = st.sampled_from(names).map(Atom)

    def extend(children):
        args = st.lists(children, min_size=2, max_size=3).map(tuple)
        atleast = st.lists(children, min_size=1, max_size=4).flatmap(
            lambda xs: st.integers(1, len(xs)).map(lambda k: AtLeast(k, tuple(xs)))
        )
        return st.one_of(children.map(Not), args.map(And), args.map(Or), atleast)

    return st.recursive(leaves, extend, max_leaves=7)


costs_st = st.floats(0, 50, allow_nan=False, allow_infinity=False)


@st.composite
def cases(draw, max_plan: int = 14):
    n = draw(st.integers(2, len(NAMES)))
    sites = list(draw(st.permutations(NAMES)))[:n]
    tasks = draw(st.lists(formulas(sites), min_size=1, max_size=4))
    avoid = draw(st.lists(st.sampled_from(sites), max_size=2, unique=True))
    start = draw(st.lists(costs_st, min_size=n, max_size=n))
    costs = [[0.0 if i == j else draw(costs_st) for j in range(n)] for i in range(n)]
    plan = draw(st.lists(st.sampled_from(sites), max_size=max_plan))
    rng = draw(st.randoms(use_true_random=False))
    mission = render_mission(tasks, rng)
    return sites, start, costs, tasks, avoid, plan, mission


def build(sites, start, costs, mission, avoid):
    return missionplan.Problem(
        sites=sites, start_costs=start, costs=costs, mission=mission, avoid=avoid
    )


def same_verdict(got, want, ctx: str) -> None:
    assert got.valid == want.valid, ctx
    assert got.tasks_completed == want.tasks_completed, ctx
    assert list(got.completion) == list(want.completion), ctx
    if want.valid:
        assert got.cost is not None, ctx
        assert abs(got.cost - want.cost) <= 1e-9 * max(1.0, abs(want.cost)), ctx
    else:
        assert got.cost is None, ctx


@settings(deadline=None, max_examples=400)
@given(cases())
def test_incremental_verify_matches_algorithm2_and_the_spec(case) -> None:
    sites, start, costs, tasks, avoid, plan, mission = case
    problem = build(sites, start, costs, mission, avoid)
    mine = check(tasks, plan, sites, start, costs, avoid)
    ctx = f"mission={mission!r} avoid={avoid} plan={plan} spec says {mine}"
    same_verdict(missionplan.verify(problem, plan), mine, ctx)
    same_verdict(missionplan.verify_reference(problem, plan), mine, ctx)


@settings(deadline=None, max_examples=150)
@given(cases(max_plan=6), st.integers(1, 3))
def test_repeated_plans_decode_like_the_concatenation(case, repeats) -> None:
    # The GA's genome decoding: the genome, twice, three times.
    sites, start, costs, tasks, avoid, plan, mission = case
    problem = build(sites, start, costs, mission, avoid)
    mine = check(tasks, plan * repeats, sites, start, costs, avoid)
    got = missionplan.verify(problem, plan, repeats=repeats)
    same_verdict(got, mine, f"mission={mission!r} avoid={avoid} plan={plan} x{repeats}")


@settings(deadline=None, max_examples=150)
@given(
    st.lists(formulas(NAMES[:4]), min_size=1, max_size=4),
    st.randoms(use_true_random=False),
)
def test_nested_form_then_and_semicolon_compile_to_the_same_mission(tasks, rng) -> None:
    # The spec: `phi_1 ; phi_2`, `phi_1 then phi_2` and the paper's nested form
    # `<>((phi_1) & <>(phi_2))` parse to the same mission.
    texts = [render(t, rng) for t in tasks]
    nested = texts[-1]
    for text in reversed(texts[:-1]):
        nested = f"({text}) & <>({nested})"
    forms = [" ; ".join(texts), " then ".join(texts), f"<>({nested})"]
    sites = list(NAMES[:4])
    zeros = [[0.0] * 4 for _ in range(4)]
    programs = []
    for form in forms:
        mission = missionplan.Problem(
            sites=sites, start_costs=[1.0] * 4, costs=zeros, mission=form
        ).mission
        programs.append([t.postfix for t in mission.tasks])
    assert len(programs[0]) == len(tasks)
    assert programs[0] == programs[1] == programs[2], forms


def all_plans(names, max_len=3):
    for r in range(max_len + 1):
        yield from itertools.permutations(names, r)


PRECEDENCE = [
    # (text without parentheses, the tree the usual precedence gives, mixes & and |)
    ("a & b | c", Or((And((Atom("a"), Atom("b"))), Atom("c"))), True),
    ("a | b & c", Or((Atom("a"), And((Atom("b"), Atom("c"))))), True),
    ("!a & b", And((Not(Atom("a")), Atom("b"))), False),
    ("!a | b", Or((Not(Atom("a")), Atom("b"))), False),
    ("not a and b or c", Or((And((Not(Atom("a")), Atom("b"))), Atom("c"))), True),
    ("¬a ∨ b ∧ c", Or((Not(Atom("a")), And((Atom("b"), Atom("c"))))), True),
    ("~<>a & F b", And((Not(Atom("a")), Atom("b"))), False),
]


def test_usual_precedence_and_the_mixing_warning() -> None:
    sites = ["a", "b", "c"]
    zeros = [[0.0] * 3 for _ in range(3)]
    for text, tree, mixes in PRECEDENCE:
        with warnings.catch_warnings(record=True) as caught:
            warnings.simplefilter("always")
            problem = missionplan.Problem(
                sites=sites, start_costs=[1.0] * 3, costs=zeros, mission=text
            )
        warned = bool(caught) or bool(getattr(problem, "warnings", []))
        assert warned == mixes, (text, [str(w.message) for w in caught])
        for plan in all_plans(sites):
            want = check([tree], plan, sites, [1.0] * 3, zeros)
            assert missionplan.verify(problem, list(plan)).valid == want.valid, (text, plan)


def test_renderer_round_trip_sanity() -> None:
    # Guards the test harness itself: a random spelling of a formula has the
    # same truth table as the formula when compiled by the core, on every
    # set of visited sites (a plan visiting exactly those sites, one task).
    rng = random.Random(3)
    f = Or((AtLeast(2, (Atom("a"), Not(Atom("b")), Atom("c"))), And((Atom("b"), Not(Atom("c"))))))
    sites = ["a", "b", "c"]
    zeros = [[0.0] * 3 for _ in range(3)]
    for _ in range(20):
        text = render(f, rng)
        problem = missionplan.Problem(sites=sites, start_costs=[1.0] * 3, costs=zeros, mission=text)
        for plan in all_plans(sites):
            seen_true = any(holds(f, frozenset(plan[:j])) for j in range(len(plan) + 1))
            assert missionplan.verify(problem, list(plan)).valid == seen_true, (text, plan)


def test_keywords_inside_site_names_are_just_names() -> None:
    sites = ["android", "notary", "orbit", "thenceforth", "atleast2", "Fx"]
    n = len(sites)
    zeros = [[0.0] * n for _ in range(n)]
    problem = missionplan.Problem(
        sites=sites,
        start_costs=[1.0] * n,
        costs=zeros,
        mission="android and notary ; orbit or thenceforth ; atleast2 & Fx",
    )
    assert len(problem.mission.tasks) == 3
    assert [sorted(t.atoms) for t in problem.mission.tasks] == [
        ["android", "notary"],
        ["orbit", "thenceforth"],
        ["Fx", "atleast2"],
    ]
    v = missionplan.verify(problem, ["notary", "android", "thenceforth", "Fx", "atleast2"])
    assert v.valid and list(v.completion) == [2, 3, 5]

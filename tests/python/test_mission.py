"""The core's formula trees and the rest of a mission after a prefix of
visits (``Task.formula``, ``Mission.rest_after``): what Python reads a
mission through instead of re-parsing the postfix programs."""

from __future__ import annotations

import pytest

import missionplan as mp
from missionplan.mission import fold_formula

SITES = ["L1", "L2", "L3", "R1", "R2", "A", "B", "C", "H", "L"]


def tree(f: mp.Formula):
    """A formula as nested tuples (kind, site or k, operands)."""
    return fold_formula(f, lambda n, kids: (n.kind, n.site or n.k or n.value, *kids))


def test_task_formula_is_the_compiled_program_as_a_tree():
    t = mp.compile_mission("(L1 | L2) & !L & atleast(2, A, B, C)", SITES).tasks[0]
    assert tree(t.formula) == (
        "and",
        None,
        ("and", None, ("or", None, ("atom", "L1"), ("atom", "L2")), ("not", None, ("atom", "L"))),
        ("atleast", 2, ("atom", "A"), ("atom", "B"), ("atom", "C")),
    )
    assert t.formula.text == "(((<>L1 | <>L2) & !<>L) & atleast(2, <>A, <>B, <>C))"
    assert t.formula.operands[1].operands[0].site_index == SITES.index("A")
    assert str(t.formula.operands[0].operands[1]) == "!<>L"
    # Compiling the text gives back the same program.
    again = mp.compile_mission(t.formula.text, SITES).tasks[0]
    assert again.postfix == t.postfix


def test_fold_formula_walks_a_long_conjunction_without_recursion():
    names = [f"s{i}" for i in range(5000)]
    t = mp.compile_mission(" & ".join(names), names).tasks[0]
    atoms = fold_formula(
        t.formula, lambda n, kids: [n.site] if n.kind == "atom" else kids[0] + kids[1]
    )
    assert atoms == names


@pytest.mark.parametrize(
    ("visits", "current", "seen", "residual", "remaining"),
    [
        (
            [],
            0,
            [],
            "(((<>L1 & <>L2) & <>L3) & !<>L)",
            ["(<>R1 | <>R2)", "(atleast(2, <>A, <>B, <>C) & <>H)"],
        ),
        (
            ["L3", "L1"],
            0,
            ["L1", "L3"],
            "(<>L2 & !<>L)",
            ["(<>R1 | <>R2)", "(atleast(2, <>A, <>B, <>C) & <>H)"],
        ),
        (["L1", "L2", "L3", "R2", "A"], 2, ["A"], "((<>B | <>C) & <>H)", []),
        (["L1", "L2", "L3", "R2", "A", "H", "C"], 3, [], None, []),
        (
            ["L1", "L"],
            0,
            ["L1", "L"],
            "false",
            ["(<>R1 | <>R2)", "(atleast(2, <>A, <>B, <>C) & <>H)"],
        ),
    ],
)
def test_rest_after(visits, current, seen, residual, remaining):
    m = mp.compile_mission(
        "<>((L1 & L2 & L3 & !L) & <>((R1 | R2) & <>(atleast(2, A, B, C) & H)))", SITES
    )
    r = m.rest_after(visits)
    assert r.current == current and r.seen == seen
    assert (r.residual.text if r.residual is not None else None) == residual
    assert [f.text for f in r.remaining] == remaining
    assert r.done == (residual is None)
    assert r.impossible == (residual == "false")
    if r.done or r.impossible:
        assert r.text is None
    else:
        assert r.text == " ; ".join([residual, *remaining])


def test_rest_after_takes_indices_and_names_a_bad_visit():
    m = mp.compile_mission("A ; B", SITES)
    assert m.rest_after([SITES.index("A")]).text == "<>B"
    with pytest.raises(mp.InputError, match=r"visits\[1\].*'Q'"):
        m.rest_after(["A", "Q"])

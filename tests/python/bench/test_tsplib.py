"""TSPLIB / GTSPLIB reading, TSPLIB distances (checked against every reference
tour of the shared instances) and the instances as missions."""

from __future__ import annotations

import numpy as np
import pytest

import missionplan as mp
from missionplan.bench import tsplib as T

ROOT = T.benchmarks_dir()
needs_data = pytest.mark.skipif(
    ROOT is None, reason="shared benchmark instances not found (set MISSIONPLAN_BENCHMARKS)"
)


def _write(tmp_path, name, text):
    path = tmp_path / name
    path.write_text(text)
    return path


FULL = np.array([[0, 3, 5, 7], [3, 0, 2, 4], [5, 2, 0, 6], [7, 4, 6, 0]])


@pytest.mark.parametrize(
    "fmt, entries",
    [
        ("FULL_MATRIX", [FULL[i, j] for i in range(4) for j in range(4)]),
        ("UPPER_ROW", [FULL[i, j] for i in range(4) for j in range(i + 1, 4)]),
        ("LOWER_ROW", [FULL[i, j] for i in range(4) for j in range(i)]),
        ("UPPER_DIAG_ROW", [FULL[i, j] for i in range(4) for j in range(i, 4)]),
        ("LOWER_DIAG_ROW", [FULL[i, j] for i in range(4) for j in range(i + 1)]),
        ("UPPER_COL", [FULL[i, j] for j in range(4) for i in range(j)]),
        ("LOWER_COL", [FULL[i, j] for j in range(4) for i in range(j + 1, 4)]),
        ("UPPER_DIAG_COL", [FULL[i, j] for j in range(4) for i in range(j + 1)]),
        ("LOWER_DIAG_COL", [FULL[i, j] for j in range(4) for i in range(j, 4)]),
    ],
)
def test_explicit_formats(tmp_path, fmt, entries):
    body = " ".join(str(int(v)) for v in entries)
    path = _write(
        tmp_path,
        "t.tsp",
        f"NAME: t\nTYPE: TSP\nDIMENSION: 4\nEDGE_WEIGHT_TYPE: EXPLICIT\n"
        f"EDGE_WEIGHT_FORMAT: {fmt} \nEDGE_WEIGHT_SECTION\n{body}\nEOF\n",
    )
    assert (T.read(path).matrix == FULL).all()


def test_coordinate_distances_and_header_quirks(tmp_path):
    path = _write(
        tmp_path,
        "q.gtsp",
        "NAME : q.tsp\nTYPE  GTSP\nCOMMENT : a\nCOMMENT : b\nDIMENSION: 3\nGTSP_SETS : 2\n"
        "EDGE_WEIGHT_TYPE:  EUC_2D\nNODE_COORD_SECTION\n1 0 0\n2 3 4.2\n3 0 1.5\n"
        "GTSP_SET_SECTION\n1 1 3\n-1 2 2 -1\nEOF\n",
    )
    inst = T.read(path)
    assert inst.type == "GTSP" and inst.sets == [[0, 2], [1]]
    assert inst.comment == "a\nb"
    assert inst.matrix[0, 1] == 5 and inst.matrix[0, 2] == 2  # nint(5.18), nint(1.5)
    for kind, expected in [("CEIL_2D", 6), ("ATT", 2)]:  # ceil(5.18); ATT: r = 1.64 -> 2
        inst.edge_weight_type, inst._matrix = kind, None
        assert inst.matrix[0, 1] == expected


@needs_data
def test_every_reference_tour_has_its_known_length():
    """Every TSP optimal tour and every GTSP reference tour in the shared
    set (28 and 102 when this test was written; the set has grown since):
    EUC_2D, CEIL_2D, ATT, GEO and every EXPLICIT format present."""
    checked = 0
    for row in T.known_optima(ROOT).values():
        if row["family"] in ("tsp", "gtsp") and row["reference_solution_file"]:
            inst = T.read(ROOT / row["file"])
            tour = T.read_tour(ROOT / row["reference_solution_file"])
            if inst.sets is not None:
                assert sorted(len(set(tour) & set(s)) for s in inst.sets) == [1] * len(inst.sets)
            else:
                assert sorted(tour) == list(range(inst.dimension))
            assert T.tour_length(inst, tour) == int(row["value"]), row["instance"]
            checked += 1
    assert checked >= 130  # none of the original tours went missing


@needs_data
def test_quirky_gtsp_headers_read():
    assert T.read(ROOT / "gtsp/35ftv170.gtsp").type == "AGTSP"
    assert T.read(ROOT / "gtsp/35si175.gtsp").type == "GTSP"
    assert T.read(ROOT / "gtsp/4ulysses16.gtsp").sets is not None


@needs_data
@pytest.mark.parametrize("name, optimum", [("burma14", 3323), ("ulysses16", 6859)])
def test_tsp_mission_exact_optimum_is_the_tour_optimum(name, optimum):
    inst = T.read(ROOT / f"tsp/{name}.tsp")
    p = T.tsp_problem(inst)
    assert p.num_sites == inst.dimension
    assert p.mission_text.startswith("c2 & c3 & ") and p.mission_text.endswith(" ; home")
    assert p.start_costs[p.site_index("home")] == 0
    r = mp.solve(p, solver="exact", max_states=5_000_000)
    assert r.optimal and r.cost == optimum
    assert r.plan[-1] == "home"
    assert T.tour_cost_of_plan(inst, 0, r.plan) == optimum


@needs_data
def test_tsp_explicit_mission_gr17():
    inst = T.read(ROOT / "tsp/gr17.tsp")
    opt = T.tour_length(inst, list(range(17)))  # any tour is an upper bound
    p = T.tsp_problem(inst)
    plan = [f"c{v}" for v in range(2, 18)] + ["home"]
    assert mp.verify(p, plan).cost == opt


@needs_data
@pytest.mark.parametrize("name, optimum", [("3burma14", 1805), ("4br17", 31), ("4ulysses16", 4539)])
def test_gtsp_missions_exact_best_over_start_nodes(name, optimum):
    inst = T.read(ROOT / f"gtsp/{name}.gtsp")
    problems = T.gtsp_problems(inst)
    smallest = min(len(s) for s in inst.sets)
    assert len(problems) == smallest
    best = None
    for start, p in problems:
        assert p.num_sites == inst.dimension - smallest + 1
        assert p.mission_text.count("&") == len(inst.sets) - 2
        r = mp.solve(p, solver="exact", max_states=5_000_000)
        assert r.valid and r.optimal
        if best is None or r.cost < best[0]:
            best = (r.cost, start, r.plan)
    assert best[0] == optimum
    assert T.tour_cost_of_plan(inst, best[1], best[2]) == optimum


@needs_data
def test_asymmetric_costs_keep_row_as_from():
    inst = T.read(ROOT / "gtsp/4br17.gtsp")
    start, p = T.gtsp_problems(inst)[0]
    a, b = p.sites[0], p.sites[1]
    i, j = int(a[1:]) - 1, int(b[1:]) - 1
    assert p.costs[0, 1] == inst.matrix[i, j] and p.costs[1, 0] == inst.matrix[j, i]
    assert p.start_costs[0] == inst.matrix[start, i]
    assert p.costs[0, p.site_index("home")] == inst.matrix[i, start]


@needs_data
def test_gtsp_11eil51_ga_finds_a_good_valid_plan():
    inst = T.read(ROOT / "gtsp/11eil51.gtsp")
    costs = [
        mp.solve(p, solver="ga", seed=seed, generations=300).cost
        for _, p in T.gtsp_problems(inst)
        for seed in (1, 2)
    ]
    assert all(c is not None for c in costs)
    assert 174 <= min(costs) <= 174 * 1.3

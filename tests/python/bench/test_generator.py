"""The random mission generator: deterministic for a seed, the asked number
of sites, every construct of its shape, always satisfiable."""

from __future__ import annotations

import json
import random

import pytest
from prop_support import EXAMPLES

import missionplan as mp
from missionplan.bench import SHAPES, generate, random_problem, witness_plan


@pytest.mark.parametrize("shape", SHAPES)
def test_same_seed_same_problem(shape):
    a = random_problem(30, 7, shape).to_dict()
    b = random_problem(30, 7, shape).to_dict()
    assert a == b
    assert random_problem(30, 8, shape).to_dict() != a


def test_does_not_touch_the_global_generator():
    random.seed(123)
    expected = random.random()
    random.seed(123)
    random_problem(20, 1, "mixed")
    assert random.random() == expected


@pytest.mark.parametrize("shape", SHAPES)
@pytest.mark.parametrize("n", [2, 3, 5, 10, 37, 100])
def test_number_of_sites_and_witness_is_valid(shape, n):
    for seed in range(5):
        p = random_problem(n, seed, shape)
        assert p.num_sites == n
        assert p.warnings == []
        assert mp.verify(p, witness_plan(n, seed, shape)).valid
        assert len(set(p.sites)) == n


def test_shapes_use_their_constructs():
    tour = generate(10, 1, "tour")
    assert tour.mission.startswith("room1 & room2") and tour.mission.endswith("; dock")
    ors = generate(30, 1, "and-of-ors")
    assert len(ors.tasks) == 1 and "|" in ors.mission
    errand = generate(40, 1, "errand")
    assert len(errand.tasks) > 3 and "atleast" not in errand.mission and not errand.avoid
    text = " ".join(generate(60, s, "mixed").mission for s in range(5))
    assert "atleast(" in text and "!" in text and "|" in text and "&" in text
    assert generate(60, 1, "mixed").avoid
    assert generate(60, 1, "mixed").mission.endswith("; dock")


def test_dock_sits_on_the_start():
    for shape in ("tour", "mixed"):
        g = generate(12, 3, shape)
        assert g.coordinates[g.sites.index("dock")] == g.start


def test_avoided_sites_are_never_needed():
    for seed in range(20):
        g = generate(50, seed, "mixed")
        assert not set(g.avoid) & set(g.witness())
        assert not any(f"!{a}" in g.mission or f" {a}" in g.mission for a in g.avoid)


@pytest.mark.parametrize("shape", SHAPES)
def test_small_missions_are_solvable_exactly(shape):
    """Satisfiable as the core's exact solver sees it, and the witness is no
    better than the optimum."""
    for seed in range(30):
        n = 2 + seed % 7
        p = random_problem(n, seed, shape)
        r = mp.solve(p, solver="exact", max_states=2_000_000)
        assert r.valid and r.optimal, (shape, n, seed, p.mission_text)
        assert r.cost <= p.plan_cost(witness_plan(n, seed, shape)) + 1e-9


def test_bad_arguments():
    with pytest.raises(ValueError, match="shape"):
        generate(10, 1, "star")
    with pytest.raises(ValueError, match="num_sites"):
        generate(0, 1)
    with pytest.raises(ValueError, match="num_sites"):
        generate(1, 1, "tour")


def test_cli_generate(tmp_path):
    from missionplan.cli.main import main

    out = tmp_path / "p.json"
    assert (
        main(["generate", "--sites", "12", "--seed", "4", "--shape", "mixed", "-o", str(out)]) == 0
    )
    d = json.loads(out.read_text())
    assert d == random_problem(12, 4, "mixed").to_dict()
    assert mp.Problem.from_json(out).num_sites == 12


def test_cli_generate_bad_input(capsys):
    from missionplan.cli.main import main

    assert main(["generate", "--sites", "0"]) == 2
    assert "--sites" in capsys.readouterr().err


def test_map_scenario_is_plannable(tmp_path):
    """A generated scenario on the office map parses, and every site is
    reachable: the planner finds a valid plan."""
    from missionplan.cli.main import main

    office = EXAMPLES / "maps" / "office.yaml"
    if not office.is_file():
        pytest.skip("examples/maps/office.yaml not found")
    planning = pytest.importorskip("missionplan.planning")
    out = tmp_path / "gen.mission"
    args = ["generate", "--map", str(office), "--sites", "10", "--seed", "3", "--shape", "mixed"]
    assert main(args + ["-o", str(out)]) == 0
    first = out.read_text()
    assert main(args + ["-o", str(out)]) == 0
    assert out.read_text() == first  # deterministic
    assert "avoid:" in first and "mission:" in first
    r = planning.plan_scenario(out, cache=False)
    assert r.valid

"""The Python API: Problem, solve, Result, verify, stopping criteria, errors,
progress callbacks, KeyboardInterrupt and the GIL."""

from __future__ import annotations

import json
import math
import pickle
import threading
import time

import numpy as np
import pytest
from conftest import SPEC_EXAMPLE, grid_problem
from prop_support import run_cli, solve_args

import missionplan as mp
from missionplan import InputError, MissionSyntaxError

RESULT_KEYS_GA = [
    "schema",
    "valid",
    "cost",
    "plan",
    "solver",
    "optimal",
    "seed",
    "time_s",
    "evaluations",
    "tasks_completed",
    "generations",
    "first_valid_s",
    "interrupted",
    "stop_reason",
]
RESULT_KEYS_EXACT = [
    "schema",
    "valid",
    "cost",
    "plan",
    "solver",
    "optimal",
    "seed",
    "time_s",
    "evaluations",
    "tasks_completed",
    "states",
    "first_valid_s",
    "interrupted",
    "stop_reason",
]


# -- Problem ----------------------------------------------------------------------


def test_problem_from_dict_and_properties(spec_problem):
    p = spec_problem
    assert p.sites == ["A1", "A2", "R1"]
    assert p.num_sites == 3
    assert isinstance(p.costs, np.ndarray) and p.costs.shape == (3, 3)
    assert p.costs[0, 2] == 3.0 and p.costs.dtype == np.float64
    assert p.start_costs.tolist() == [4.0, 2.5, 7.0]
    with pytest.raises(ValueError):
        p.costs[0, 1] = 5.0  # read-only view of the core's matrix
    assert p.mission.num_tasks == 2
    assert [t.text for t in p.mission.tasks] == ["(<>A1 | <>A2)", "<>R1"]
    assert p.mission.tasks[0].atoms == ["A1", "A2"]
    assert p.mission.tasks[0].postfix == "A1 A2 |"
    assert p.warnings == []
    assert p.start is None and p.coordinates == []


def test_problem_constructors_agree(spec_problem):
    kwargs = {k: v for k, v in SPEC_EXAMPLE.items() if k != "schema"}
    a = mp.Problem(**kwargs)
    b = mp.Problem(
        sites=kwargs["sites"],
        start_costs=np.array(kwargs["start_costs"]),
        costs=np.array(kwargs["costs"], dtype=np.float32),
        mission=kwargs["mission"],
    )
    for p in (a, b):
        assert p.to_dict() == spec_problem.to_dict()


def test_problem_from_coordinates():
    p = mp.Problem(sites=["A", "B"], start=(0, 0), coordinates=[[3, 4], [3, 0]], mission="A ; B")
    assert p.start_costs.tolist() == [5.0, 3.0]
    assert p.costs.tolist() == [[0.0, 4.0], [4.0, 0.0]]
    d = p.to_dict()
    assert list(d) == ["schema", "sites", "start", "coordinates", "mission", "avoid"]
    assert mp.Problem.from_dict(d).to_dict() == d


def test_problem_json_round_trip(tmp_path, spec_file):
    p = mp.Problem.from_json(spec_file)
    d = p.to_dict()
    assert list(d) == ["schema", "sites", "start_costs", "costs", "mission", "avoid"]
    out = tmp_path / "out.json"
    p.write(out)
    assert json.loads(out.read_text()) == d
    assert mp.Problem.from_json(out).to_dict() == d
    q = pickle.loads(pickle.dumps(p))
    assert q.to_dict() == d


def test_metadata_keys_are_kept(spec_dict):
    spec_dict.update({"name": "n", "description": "d", "comment": "c", "x-origin": [1]})
    p = mp.Problem.from_dict(spec_dict)
    assert p.metadata == {"name": "n", "description": "d", "comment": "c", "x-origin": [1]}
    assert p.to_dict()["x-origin"] == [1]


def test_metadata_from_a_file_keeps_the_files_order(spec_dict, write_json):
    text = json.dumps({"x-b": {"z": 1, "a": [2]}, **spec_dict, "name": "n", "x-a": None})
    p = mp.Problem.from_json(write_json(text))
    assert list(p.metadata.items()) == [("x-b", {"z": 1, "a": [2]}), ("name", "n"), ("x-a", None)]
    assert list(p.metadata["x-b"]) == ["z", "a"]
    assert list(p.to_dict())[-3:] == ["x-b", "name", "x-a"]


def test_warning_for_mixed_and_or(spec_dict):
    spec_dict["mission"] = "<>A1 & <>A2 | <>R1"
    p = mp.Problem.from_dict(spec_dict)
    assert len(p.warnings) == 1 and "parenthes" in p.warnings[0]


# -- errors ------------------------------------------------------------------------


def test_input_error_is_value_error():
    assert issubclass(InputError, ValueError)
    assert issubclass(MissionSyntaxError, InputError)
    assert mp._core.InputError is InputError


@pytest.mark.parametrize(
    ("change", "field"),
    [
        (lambda d: d["costs"][2].__setitem__(1, -1), "costs[2][1]"),
        (lambda d: d["costs"][2].__setitem__(1, "x"), "costs[2][1]"),
        (lambda d: d["costs"][1].__setitem__(1, 2.0), "costs[1][1]"),
        (lambda d: d["start_costs"].pop(), "start_costs"),
        (lambda d: d["start_costs"].__setitem__(0, None), "start_costs[0]"),
        (lambda d: d["costs"].pop(), "costs"),
        (lambda d: d["sites"].__setitem__(1, "A1"), "sites[1]"),
        (lambda d: d["sites"].__setitem__(1, "2x"), "sites[1]"),
        (lambda d: d.__setitem__("avoid", ["Q"]), "avoid[0]"),
        (lambda d: d.__setitem__("mission", 5), "mission"),
        (lambda d: d.__setitem__("mission", "<>Q"), "mission"),
        (lambda d: d.__setitem__("start_cost", [1]), "start_cost"),
        (lambda d: d.__setitem__("schema", "missionplan.problem/2"), "schema"),
        (lambda d: d.pop("schema"), "schema"),
        (lambda d: d.pop("mission"), "mission"),
        (lambda d: d.__setitem__("start", [0, 0]), "start"),
    ],
)
def test_bad_field_names_the_field(write_json, spec_dict, change, field):
    change(spec_dict)
    path = write_json(spec_dict)
    with pytest.raises(InputError) as err:
        mp.Problem.from_json(path)
    assert err.value.field == field
    assert str(err.value).startswith(f"{path}: {field}: ")
    assert err.value.path == path
    with pytest.raises(InputError) as err:
        mp.Problem.from_dict(spec_dict)
    assert str(err.value).startswith(f"{field}: ")


def test_syntax_error_has_column(spec_dict, write_json):
    spec_dict["mission"] = "(<>A1 | <>A2 ; <>R1"
    path = write_json(spec_dict)
    with pytest.raises(MissionSyntaxError) as err:
        mp.Problem.from_json(path)
    assert err.value.field == "mission"
    assert isinstance(err.value.column, int) and err.value.column >= 1
    assert f"column {err.value.column}" in str(err.value)


def test_unknown_site_suggests_a_name(spec_dict):
    spec_dict["mission"] = "<>A3 ; <>R1"
    with pytest.raises(InputError) as err:
        mp.Problem.from_dict(spec_dict)
    assert "A3" in str(err.value) and ("A1" in str(err.value) or "A2" in str(err.value))


@pytest.mark.parametrize(
    ("text", "where"),
    [
        ('{"schema": "missionplan.problem/1",\n  "sites": [1,]}', "line 2, column"),
        ('{"schema": "missionplan.problem/1", "sites": ["A"] "costs": 1}', "line 1, column"),
        ('{"a": NaN}', "line 1, column 7"),
        ('{"a": [1e400]}', "line 1, column 8"),
        ("", "line 1, column 1"),
    ],
)
def test_json_syntax_error_gives_line_and_column(write_json, text, where):
    path = write_json(text)
    with pytest.raises(InputError) as err:
        mp.Problem.from_json(path)
    assert str(err.value).startswith(f"{path}: {where}")


def test_missing_file_is_os_error(tmp_path):
    with pytest.raises(FileNotFoundError):
        mp.Problem.from_json(tmp_path / "nope.json")


# -- one reader and writer: the core's (cpp/problem/ProblemIO.cpp, cpp/solve/ResultIO.cpp) --


@pytest.mark.parametrize(
    ("text", "message"),
    [
        ('{"schema": "missionplan.problem/1", "sites": @}', "line 1, column 46: "),
        (
            '{"schema": "missionplan.problem/1", "sites": ["A"], "sites": ["B"]}',
            'duplicate key "sites"',
        ),
        (
            '{"schema": "missionplan.problem/1", "sites": ["A"], "costs": [1e400]}',
            "line 1, column 63: ",
        ),
        ('{"schema": "missionplan.problem/1", "sites": ["A\\ud800"]}', "line 1, column "),
        ("site A: 1 2\nmission: A\n", "this is a scenario file"),
        ("[1, 2]", "expected a JSON object (a missionplan.problem/1 document), got array"),
        (
            json.dumps({**SPEC_EXAMPLE, "costs": [[0, 1.5, 3], [1.5, 0, 2], [3, -2, 0]]}),
            "costs[2][1]: ",
        ),
    ],
)
def test_python_reads_files_with_the_cores_reader(write_json, text, message):
    # Python and missionplan-cli say the same, word for word.
    path = write_json(text)
    with pytest.raises(InputError) as err:
        mp.Problem.from_json(path)
    assert str(err.value).startswith(f"{path}: ") and message in str(err.value)
    assert err.value.path == path
    out = run_cli("missionplan-cli", "solve", path)
    assert out.returncode == 2
    assert out.stderr.strip() == f"missionplan-cli: error: {err.value}"


def test_from_dict_converts_python_values_at_the_boundary(spec_dict):
    # numpy arrays and scalars are JSON arrays and numbers; a tuple is an array.
    d = dict(
        spec_dict, costs=np.array(spec_dict["costs"]), start_costs=tuple(spec_dict["start_costs"])
    )
    d["sites"] = [np.str_(s) for s in spec_dict["sites"]]
    assert mp.Problem.from_dict(d).to_dict() == spec_dict
    # What JSON cannot hold is named where it is.
    cases = [
        ({**spec_dict, 5: 1}, "5", "keys must be strings"),
        (
            {**spec_dict, "mission": "<>A1 \ud800"},
            "mission",
            "a lone surrogate \\ud800 at character 6",
        ),
        ({**spec_dict, "sites": ["A1", "A2", {1, 2}]}, "sites[2]", "got set"),
        (
            {**spec_dict, "start_costs": [4.0, 10**400, 7.0]},
            "start_costs[1]",
            "cost must be finite",
        ),
        ({**spec_dict, "start_costs": [4.0, np.nan, 7.0]}, "start_costs[1]", "cost must be finite"),
        ({**spec_dict, "costs": np.array([[0, 1], [1, 0]])}, "costs", "expected 3 rows"),
        (
            {**spec_dict, "costs": [[0, True, 3], [1.5, 0, 2], [3, 2, 0]]},
            "costs[0][1]",
            "got boolean",
        ),
    ]
    for doc, field, reason in cases:
        with pytest.raises(InputError) as err:
            mp.Problem.from_dict(doc)
        assert err.value.field == field, str(err.value)
        assert reason in err.value.reason, str(err.value)
    # Metadata values are kept as given, not converted (the reader ignores them).
    marker = object()
    assert mp.Problem.from_dict({**spec_dict, "x-any": marker}).metadata == {"x-any": marker}


def test_result_dict_is_what_missionplan_cli_writes(spec_file):
    problem = mp.Problem.from_json(spec_file)
    for kwargs, flags in [
        (dict(solver="exact"), ["--solver", "exact"]),
        (
            dict(solver="ga", seed=5, generations=5),
            ["--solver", "ga", "--seed", "5", "--generations", "5"],
        ),
        (dict(), []),  # "auto" chooses and says so
    ]:
        py = mp.solve(problem, **kwargs).to_dict()
        out = run_cli("missionplan-cli", *solve_args(spec_file, *flags))
        assert out.returncode == 0, out.stderr
        cli = json.loads(out.stdout)
        assert list(py) == list(cli)
        for key in ("time_s", "first_valid_s"):
            py.pop(key, None)
            cli.pop(key, None)
        assert py == cli, flags


def test_unsatisfiable_task_is_reported_by_number(spec_dict):
    spec_dict["mission"] = "<>A1 ; <>R1 & !<>R1"
    p = mp.Problem.from_dict(spec_dict)
    for solver in ("ga", "exact", "ucs"):
        with pytest.raises(InputError) as err:
            mp.solve(p, solver=solver)
        assert "task 2" in str(err.value) and "unsatisfiable" in str(err.value)


@pytest.mark.parametrize(
    ("kwargs", "field"),
    [
        ({"seed": -1}, "seed"),
        ({"seed": 1.5}, "seed"),
        ({"time_limit": 0}, "time_limit"),
        ({"time_limit": "1"}, "time_limit"),
        ({"population": 0}, "population"),
        ({"generations": -1}, "generations"),
        ({"generations": 10**12}, "generations"),
        ({"no_improvement": 0}, "no_improvement"),
        ({"genome_length": -2}, "genome_length"),
        ({"max_states": 0}, "max_states"),
        ({"solver": "dfs"}, "solver"),
        ({"preset": "fast"}, "preset"),
        ({"stop": 5}, "stop"),
        ({"stop": mp.MaxGenerations(5), "generations": 5}, "stop"),
        ({"stop": mp.MaxGenerations(5), "solver": "exact"}, "stop"),
        ({"progress": 5}, "progress"),
    ],
)
def test_bad_solve_arguments(spec_problem, kwargs, field):
    with pytest.raises(InputError) as err:
        mp.solve(spec_problem, **kwargs)
    assert err.value.field == field, str(err.value)


# -- solve and Result -----------------------------------------------------------------


@pytest.mark.parametrize("solver", ["ga", "exact", "ucs"])
def test_solve_spec_example(spec_problem, solver):
    r = mp.solve(spec_problem, solver=solver, seed=3)
    assert isinstance(r, mp.Result)
    assert r.valid and r.is_feasible()
    assert r.plan == ["A2", "R1"] and r.plan_indices == [1, 2]
    assert r.cost == pytest.approx(4.5)
    assert r.leg_costs == [2.5, 2.0]
    assert r.solver == solver and r.seed == 3
    assert r.optimal == (solver != "ga")
    assert r.tasks_completed == 2 and not r.interrupted and not r.proved_infeasible
    assert r.time_s >= 0 and r.evaluations > 0


def test_first_valid_s_is_a_time_within_the_run(spec_problem):
    for solver in ("ga", "exact"):
        r = (
            mp.solve(spec_problem, solver=solver, generations=5)
            if solver == "ga"
            else mp.solve(spec_problem, solver=solver)
        )
        assert r.valid and 0 <= r.first_valid_s <= r.time_s
        assert r.to_dict()["first_valid_s"] == r.first_valid_s


def test_result_json_keys_in_order(spec_problem):
    ga = mp.solve(spec_problem, solver="ga", generations=5)
    assert list(ga.to_dict()) == RESULT_KEYS_GA
    assert json.loads(ga.to_json()) == ga.to_dict()
    assert ga.to_dict()["schema"] == "missionplan.result/1"
    assert ga.to_dict()["generations"] == 5
    exact = mp.solve(spec_problem, solver="exact")
    assert list(exact.to_dict()) == RESULT_KEYS_EXACT
    # The default, solver="auto", adds the key that says it chose.
    auto = mp.solve(spec_problem)
    assert auto.solver == "exact" and auto.optimal and auto.selected_by == "auto"
    assert list(auto.to_dict()) == RESULT_KEYS_EXACT + ["selected_by"]


def test_population_of_one_is_local_search_alone():
    # The paper's Fig. 6 baseline: no population, only the memetic step
    # (5 mutations of the one genome per generation, kept when better).
    p = mp.Problem.from_dict(grid_problem(10))
    r = mp.solve(p, solver="ga", preset="paper", population=1, generations=30, seed=4)
    assert r.valid
    assert [h.evaluations for h in r.history] == [1 + 5 * g for g in range(1, 31)]
    costs = [h.best_cost for h in r.history]
    assert costs == sorted(costs, reverse=True)
    again = mp.solve(p, solver="ga", preset="paper", population=1, generations=30, seed=4)
    assert again.plan == r.plan


def test_invalid_result_has_null_cost():
    # One generation of a tiny population with genomes too short to finish
    # the mission: no valid plan.
    p = mp.Problem.from_dict(grid_problem(8, mission=" ; ".join(f"<>S{i}" for i in range(8))))
    r = mp.solve(p, generations=0, population=2, genome_length=1)
    if r.valid:
        pytest.skip("the GA's post-processing found a valid plan anyway")
    d = r.to_dict()
    assert r.cost is None and d["cost"] is None and d["valid"] is False
    assert d["tasks_completed"] < 8
    assert "proved_infeasible" not in d
    assert "No valid plan" in r.summary()


def test_summary_lists_legs_and_total(spec_problem):
    r = mp.solve(spec_problem, solver="exact")
    s = r.summary()
    assert "A2" in s and "R1" in s and "2.5" in s and "4.5" in s
    assert "total" in s and "exact" in s and "Optimal: yes" in s


def test_same_seed_same_plan_and_history():
    p = mp.Problem.from_dict(grid_problem(10))
    a = mp.solve(p, seed=7, generations=30)
    b = mp.solve(p, seed=7, generations=30)
    assert a.plan == b.plan and a.cost == b.cost and a.evaluations == b.evaluations
    assert [h.best_cost for h in a.history] == [h.best_cost for h in b.history]


def test_history_is_per_generation():
    p = mp.Problem.from_dict(grid_problem(10))
    r = mp.solve(p, generations=20)
    assert r.generations == 20
    assert len(r.history) >= 20
    h = r.history[-1]
    assert isinstance(h, mp.HistoryEntry)
    assert (
        h.best_cost == pytest.approx(r.cost) or h.best_cost >= r.cost
    )  # post-processing may improve
    assert all(math.isinf(x.best_cost) or x.best_cost >= 0 for x in r.history)


def test_stop_criterion_objects():
    p = mp.Problem.from_dict(grid_problem(10))
    r = mp.solve(p, stop=mp.MaxGenerations(7))
    assert r.generations == 7
    both = mp.MaxGenerations(5) | mp.MaxRuntime(60)
    assert isinstance(both, mp.AnyOf) and both.uses_clock
    assert mp.solve(p, stop=both).generations == 5
    assert mp.solve(p, stop=mp.MaxGenerations(1000) | mp.NoImprovement(3)).generations < 1000
    assert mp.MaxGenerations(3).should_stop(mp.SearchStatus(generation=3))
    assert not mp.MaxGenerations(3).should_stop(mp.SearchStatus(generation=2))
    with pytest.raises(InputError):
        mp.MaxRuntime(-1)


def test_stop_equals_generations_argument():
    p = mp.Problem.from_dict(grid_problem(10))
    a = mp.solve(p, seed=5, generations=12)
    b = mp.solve(p, seed=5, stop=mp.MaxGenerations(12))
    assert a.plan == b.plan and a.cost == b.cost


# -- verify ------------------------------------------------------------------------------


def test_verify_names_and_indices(spec_problem):
    v = mp.verify(spec_problem, ["A1", "A2", "R1", "A1"])
    assert v.valid and v.cost == pytest.approx(4.0 + 1.5 + 2.0)
    assert v.length == 3 and v.completion == [1, 3]
    assert mp.verify(spec_problem, [0, 1, 2, 0]).cost == v.cost
    bad = mp.verify(spec_problem, ["A1"])
    assert not bad.valid and bad.cost is None and bad.completion == [1, None]
    assert bad.tasks_completed == 1
    ref = mp.verify_reference(spec_problem, ["A1", "A2", "R1", "A1"])
    assert (ref.valid, ref.cost, ref.completion) == (v.valid, v.cost, v.completion)


def test_verify_repeats(spec_problem):
    assert not mp.verify(spec_problem, ["R1", "A1"]).valid
    assert mp.verify(spec_problem, ["R1", "A1"], repeats=2).completion == [2, 3]


def test_verify_unknown_site(spec_problem):
    with pytest.raises(InputError) as err:
        mp.verify(spec_problem, ["A1", "a2"])
    assert err.value.field == "plan[1]" and "A2" in str(err.value)
    with pytest.raises(InputError) as err:
        mp.verify(spec_problem, [0, 3])
    assert err.value.field == "plan[1]"
    with pytest.raises(InputError):
        mp.verify(spec_problem, "A1")


def test_compile_mission():
    m = mp.compile_mission("A ; B then atleast(2, A, B, C)", ["A", "B", "C"], avoid=["C"])
    assert m.num_tasks == 3 and len(m) == 3
    assert m.tasks[2].atoms == ["A", "B", "C"]
    assert m.avoid == ["C"] and m.named_sites == ["A", "B"]
    nested = mp.compile_mission("<>((<>A) & <>((<>B) & <>(<>C)))", ["A", "B", "C"])
    flat = mp.compile_mission("A ; B ; C", ["A", "B", "C"])
    assert [t.postfix for t in nested.tasks] == [t.postfix for t in flat.tasks]
    assert mp.compile_mission("!<>A ; B", ["A", "B"]).tasks[0].true_on_empty
    with pytest.raises(MissionSyntaxError) as err:
        mp.compile_mission("A ; ; B", ["A", "B"])
    assert err.value.column is not None


# -- progress, KeyboardInterrupt, threads -----------------------------------------------------


def test_progress_called_once_per_generation():
    p = mp.Problem.from_dict(grid_problem(10))
    seen = []
    r = mp.solve(p, generations=15, progress=seen.append)
    gens = [s.generation for s in seen]
    assert len(gens) >= 15 and len(set(gens)) == len(gens)  # never twice for one generation
    assert isinstance(seen[0], mp.Progress)
    assert all(s.elapsed >= 0 and s.valid_count >= 0 for s in seen)
    assert not r.interrupted


def test_progress_keyboard_interrupt_returns_best_so_far():
    p = mp.Problem.from_dict(grid_problem(12))
    calls = []

    def progress(s):
        calls.append(s.generation)
        if len(calls) == 5:
            raise KeyboardInterrupt

    r = mp.solve(p, generations=10_000, progress=progress)
    assert r.interrupted
    assert r.generations < 100
    assert len(calls) == 5
    assert r.valid and r.plan and r.cost is not None  # a 12-site "visit all" is easy to satisfy
    assert mp.verify(p, r.plan).cost == pytest.approx(r.cost)
    assert r.to_dict()["interrupted"] is True


def test_progress_returning_false_stops():
    p = mp.Problem.from_dict(grid_problem(10))
    r = mp.solve(p, generations=10_000, progress=lambda s: s.generation < 3)
    assert r.interrupted and r.generations < 10


def test_progress_exception_is_reraised():
    p = mp.Problem.from_dict(grid_problem(10))

    def progress(s):
        raise RuntimeError("boom")

    with pytest.raises(RuntimeError, match="boom"):
        mp.solve(p, generations=10_000, progress=progress)


def test_two_threads_solve_concurrently():
    p = mp.Problem.from_dict(grid_problem(12))
    expected = {seed: mp.solve(p, seed=seed, generations=40) for seed in (1, 2)}
    results = {}

    def work(seed):
        results[seed] = mp.solve(p, seed=seed, generations=40)

    threads = [threading.Thread(target=work, args=(s,)) for s in (1, 2)]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    for seed in (1, 2):
        assert results[seed].plan == expected[seed].plan
        assert results[seed].cost == expected[seed].cost


def test_gil_released_during_solve():
    # While a thread solves for 0.5 s (a clock-limited run), this thread keeps
    # running Python code: it could not if the solve held the GIL.
    p = mp.Problem.from_dict(grid_problem(12))
    done = threading.Event()
    t = threading.Thread(target=lambda: (mp.solve(p, solver="ga", time_limit=0.5), done.set()))
    start = time.monotonic()
    t.start()
    ticks = 0
    while not done.is_set() and time.monotonic() - start < 10:
        ticks += 1
        time.sleep(0.001)
    t.join()
    assert done.is_set()
    assert ticks > 50, ticks

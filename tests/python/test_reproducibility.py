"""Same seed, same plan: from Python, from `missionplan solve --json` and from
`missionplan-cli solve`, for the GA stopped by generations, and across
repeated runs."""

from __future__ import annotations

import json

import pytest
from prop_support import CLIS, DATA, EXAMPLES, run_cli, solve_args

import missionplan

FILES = [
    DATA / "prop_avoid_atleast.json",  # atleast, a negation, global avoid, asymmetric matrix
    DATA / "prop_hub_nested.json",  # nested form, Unicode operators, non-metric hub
    EXAMPLES / "office_mission8.json",  # coordinates, 18 sites
    EXAMPLES / "office_mission9.json",  # coordinates, atleast, global avoid
    DATA / "large_staged_300.json",  # 300 sites: the large-mission search (candidate lists)
]
SEEDS = (1, 7, 4242)
GENERATIONS = 25

# Keys that must agree exactly between the three front ends (time_s differs).
SAME = ("schema", "valid", "plan", "solver", "optimal", "seed", "evaluations", "tasks_completed")


def cli_result(name: str, path, *flags: str) -> dict:
    out = run_cli(name, *solve_args(path, *flags))
    assert out.returncode == 0, f"{name} {flags}: exit {out.returncode}\n{out.stderr}"
    return json.loads(out.stdout)


def assert_same(a: dict, b: dict, ctx: str) -> None:
    for key in SAME:
        assert a.get(key) == b.get(key), f"{ctx}: {key}: {a.get(key)!r} != {b.get(key)!r}"
    if a["cost"] is None or b["cost"] is None:
        assert a["cost"] is None and b["cost"] is None, ctx
    else:
        assert a["cost"] == pytest.approx(b["cost"], rel=1e-12, abs=1e-12), ctx
    if "generations" in a or "generations" in b:
        assert a.get("generations") == b.get("generations"), ctx


@pytest.mark.parametrize("path", FILES, ids=lambda p: p.name)
def test_same_plan_from_python_and_both_command_lines(path) -> None:
    problem = missionplan.Problem.from_json(path)
    plans = set()
    for seed in SEEDS:
        py = missionplan.solve(problem, solver="ga", seed=seed, generations=GENERATIONS).to_dict()
        assert py["schema"] == "missionplan.result/1"
        assert py["seed"] == seed
        flags = ("--solver", "ga", "--seed", str(seed), "--generations", str(GENERATIONS))
        for name in CLIS:
            assert_same(py, cli_result(name, path, *flags), f"{path.name} seed {seed} {name}")
        plans.add((tuple(py["plan"]), py["evaluations"]))
    assert plans  # at least one run compared


@pytest.mark.parametrize(
    "flags, kwargs",
    [
        (("--preset", "paper", "--generations", "10"), dict(preset="paper", generations=10)),
        (("--population", "12", "--generations", "15"), dict(population=12, generations=15)),
        (("--genome-length", "9", "--generations", "15"), dict(genome_length=9, generations=15)),
        (
            ("--preset", "paper", "--population", "1", "--generations", "40"),
            dict(preset="paper", population=1, generations=40),
        ),
    ],
    ids=["paper", "population", "genome-length", "local-search-alone"],
)
def test_options_reach_the_solver_the_same_way_everywhere(flags, kwargs) -> None:
    path = DATA / "prop_avoid_atleast.json"
    problem = missionplan.Problem.from_json(path)
    py = missionplan.solve(problem, solver="ga", seed=3, **kwargs).to_dict()
    for name in CLIS:
        got = cli_result(name, path, "--solver", "ga", "--seed", "3", *flags)
        assert_same(py, got, f"{name} {flags}")


@pytest.mark.parametrize("solver", ["exact", "ucs"])
def test_exact_solvers_agree_across_front_ends(solver) -> None:
    path = DATA / "prop_avoid_atleast.json"
    py = missionplan.solve(missionplan.Problem.from_json(path), solver=solver).to_dict()
    assert py["optimal"] is True
    for name in CLIS:
        got = cli_result(name, path, "--solver", solver)
        assert got["optimal"] is True
        assert got["plan"] == py["plan"], name
        assert got["cost"] == pytest.approx(py["cost"], rel=1e-12)


def test_repeated_runs_are_identical() -> None:
    problem = missionplan.Problem.from_json(DATA / "prop_hub_nested.json")

    def run() -> dict:
        d = missionplan.solve(problem, solver="ga", seed=11, generations=40).to_dict()
        d.pop("time_s"), d.pop("first_valid_s", None)  # measured times
        return d

    first = run()
    assert all(run() == first for _ in range(3))
    # The history (one entry per generation) is reproducible too.
    h1 = missionplan.solve(problem, solver="ga", seed=11, generations=40).history
    h2 = missionplan.solve(problem, solver="ga", seed=11, generations=40).history
    strip = lambda h: [(e.generation, e.best_cost, e.valid_count) for e in h]
    assert strip(h1) == strip(h2)
    assert len(h1) >= 40

    path = DATA / "prop_hub_nested.json"
    a = cli_result("missionplan-cli", path, "--seed", "11", "--generations", "40")
    b = cli_result("missionplan-cli", path, "--seed", "11", "--generations", "40")
    for d in (a, b):
        d.pop("time_s"), d.pop("first_valid_s", None)
    assert a == b
    assert a["plan"] == first["plan"]


def test_different_seeds_are_really_used() -> None:
    # A seed that never reached the random generator would make every check
    # above pass trivially. The default preset finds this small problem's
    # optimum from every seed, so its plans alike prove nothing: the search
    # itself (how many plans it evaluated) must differ between seeds, and the
    # paper preset's early-stopped runs must differ in plan or history.
    problem = missionplan.Problem.from_json(EXAMPLES / "office_mission9.json")
    for preset in ("default", "paper"):
        runs = [
            missionplan.solve(
                problem, solver="ga", preset=preset, seed=s, generations=3, population=10
            )
            for s in range(1, 9)
        ]
        signatures = {
            (tuple(r.plan), round(r.cost, 9) if r.cost is not None else None, r.evaluations)
            for r in runs
        }
        histories = {tuple(round(e.best_cost, 9) for e in r.history) for r in runs}
        assert len(signatures) > 1 or len(histories) > 1, preset


def test_progress_callback_and_stop_objects_do_not_change_the_run() -> None:
    # Watching a run, or stopping it with an equivalent criterion object,
    # gives the same plan as the command line's --generations.
    problem = missionplan.Problem.from_json(DATA / "prop_avoid_atleast.json")
    seen = []
    runs = [
        missionplan.solve(problem, solver="ga", seed=5, generations=30),
        missionplan.solve(problem, solver="ga", seed=5, generations=30, progress=seen.append),
        missionplan.solve(problem, solver="ga", seed=5, stop=missionplan.MaxGenerations(30)),
        missionplan.solve(
            problem,
            solver="ga",
            seed=5,
            stop=missionplan.AnyOf([missionplan.MaxGenerations(30), missionplan.MaxRuntime(600)]),
        ),
    ]
    assert seen  # the callback was called
    signatures = {(tuple(r.plan), r.cost, r.evaluations, r.generations) for r in runs}
    assert len(signatures) == 1, signatures
    cli = cli_result(
        "missionplan-cli", DATA / "prop_avoid_atleast.json", "--seed", "5", "--generations", "30"
    )
    assert cli["plan"] == list(runs[0].plan) and cli["evaluations"] == runs[0].evaluations


def test_parallel_islands_give_the_same_plan_for_the_same_seed_and_thread_count() -> None:
    # --threads runs the default GA as islands in threads; the plan must not
    # depend on how the threads were scheduled, from Python or either CLI.
    path = EXAMPLES / "office_mission8.json"
    problem = missionplan.Problem.from_json(path)
    runs = [
        missionplan.solve(problem, solver="ga", seed=5, generations=30, threads=2) for _ in range(3)
    ]
    assert len({(tuple(r.plan), r.cost, r.evaluations) for r in runs}) == 1
    first = runs[0]
    assert first.valid
    for name in CLIS:
        out = cli_result(
            name, path, "--solver", "ga", "--seed", "5", "--generations", "30", "--threads", "2"
        )
        assert out["plan"] == first.plan, name
        assert out["evaluations"] == first.evaluations, name


def test_threads_must_be_positive() -> None:
    problem = missionplan.Problem.from_json(EXAMPLES / "office_mission8.json")
    with pytest.raises(missionplan.InputError) as e:
        missionplan.solve(problem, solver="ga", threads=0)
    assert e.value.field == "threads"

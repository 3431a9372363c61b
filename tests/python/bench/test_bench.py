"""Sweeps (in-process, process pool, Dask LocalCluster give the same rows),
peers (skipped when not installed) and the bench command on tiny settings."""

from __future__ import annotations

import math

import pytest

from missionplan.bench import tsplib
from missionplan.bench.common import Options, table
from missionplan.bench.sweep import make_problem, run_job, run_sweep, same_results

JOBS = [
    {
        "problem": {"kind": "random", "sites": n, "seed": s, "shape": shape},
        "solve": {"solver": "ga", "seed": s, "generations": 20},
        "tags": {"case": i},
        "history": True,
    }
    for i, (n, s, shape) in enumerate(
        [(8, 1, "errand"), (12, 2, "staged"), (15, 3, "mixed"), (10, 4, "and-of-ors")]
    )
] + [
    {
        "problem": {"kind": "random", "sites": 9, "seed": 5, "shape": "tour"},
        "solve": {"solver": "exact"},
    }
]


def test_run_job_row():
    row = run_job(JOBS[0])
    assert row["case"] == 0 and row["problem_sites"] == 8 and row["generations"] == 20
    assert row["valid"] and row["cost"] > 0 and row["history"]
    assert all(h[1] >= row["history"][-1][1] for h in row["history"])


def test_process_pool_gives_the_same_rows():
    serial = run_sweep(JOBS, workers=1)
    pooled = run_sweep(JOBS, workers=2)
    assert [r.get("case") for r in pooled] == [r.get("case") for r in serial]
    assert same_results(serial, pooled)
    assert serial[-1]["optimal"]


def test_dask_local_cluster_gives_the_same_rows():
    distributed = pytest.importorskip("distributed", reason="dask.distributed not installed")
    with distributed.LocalCluster(
        n_workers=2,
        threads_per_worker=1,
        processes=True,
        host="127.0.0.1",
        dashboard_address=None,
    ) as cluster:
        rows = run_sweep(JOBS, dask_scheduler=cluster.scheduler_address)
    assert same_results(run_sweep(JOBS, workers=1), rows)


def test_make_problem_kinds(tmp_path):
    p = make_problem({"kind": "random", "sites": 6, "seed": 1, "shape": "errand"})
    path = tmp_path / "p.json"
    p.write(path)
    assert make_problem({"kind": "json", "path": str(path)}).to_dict() == p.to_dict()
    with pytest.raises(ValueError, match="kind"):
        make_problem({"kind": "map"})


def test_table():
    t = table(["a", "b"], [[1, 2.5], ["x", math.inf]])
    assert t.splitlines()[0] == "| a |   b |" and "inf" in t


def _instance_spec(name):
    root = tsplib.benchmarks_dir()
    if root is None:
        pytest.skip("shared benchmark instances not found")
    row = tsplib.known_optima(root)[name]
    return str(root / row["file"]), float(row["value"])


@pytest.mark.parametrize("peer", ["ortools", "elkai"])
def test_peer_on_burma14(peer):
    pytest.importorskip(
        {"ortools": "ortools", "elkai": "elkai"}[peer], reason=f"{peer} not installed"
    )
    path, optimum = _instance_spec("burma14")
    row = run_job(
        {"problem": {"kind": "tsp", "file": path}, "solve": {"peer": peer, "time_limit": 0.5}}
    )
    assert row["valid"] and optimum <= row["cost"] <= optimum * 1.05


def test_ortools_gtsp_disjunctions():
    pytest.importorskip("ortools", reason="ortools not installed")
    path, optimum = _instance_spec("3burma14")
    inst = tsplib.read(path)
    start = sorted(inst.sets[tsplib.gtsp_start_cluster(inst)])[0]
    row = run_job(
        {
            "problem": {"kind": "gtsp", "file": path, "start": start},
            "solve": {"peer": "ortools", "time_limit": 0.3},
        }
    )
    assert row["valid"] and row["cost"] == optimum


def test_routing_shape_recognises_tsp_and_gtsp_missions():
    import missionplan as mp
    from missionplan.bench.generator import random_problem
    from missionplan.bench.peers import routing_shape

    tour = routing_shape(random_problem(8, 1, "tour"))
    assert tour is not None and tour.is_tsp and len(tour.groups) == 7
    assert tour.end == 7  # the dock, last of the generator's sites
    gtsp = routing_shape(random_problem(12, 2, "and-of-ors"))
    assert gtsp is not None and gtsp.end is None and not gtsp.is_tsp
    assert sorted(i for g in gtsp.groups for i in g) == list(range(12))
    for shape in ("errand", "mixed", "staged"):
        assert routing_shape(random_problem(12, 1, shape)) is None, shape

    def shape_of(mission):
        sites = ["a", "b", "c", "d"]
        return routing_shape(
            mp.Problem(
                sites=sites,
                start=(0, 0),
                coordinates=[(1, 0), (2, 0), (3, 0), (4, 0)],
                mission=mission,
            )
        )

    assert shape_of("a & (b | c) ; d").groups == ((0,), (1, 2))
    assert shape_of("(a | b) & (c | d)").groups == ((0, 1), (2, 3))
    assert shape_of("a & !b") is None  # negation
    assert shape_of("atleast(2, a, b, c)") is None
    assert shape_of("a & (b | c) ; c") is None  # the end site is in a group
    assert shape_of("a ; b ; c") is None  # three tasks
    assert shape_of("a ; b & c") is None  # the last task is not one site
    assert shape_of("(a & b) | c") is None  # an OR of ANDs


@pytest.mark.parametrize(
    "shape,peer", [("tour", "ortools"), ("tour", "elkai"), ("and-of-ors", "ortools")]
)
def test_peers_on_generator_missions_find_the_optimum(shape, peer):
    pytest.importorskip(
        {"ortools": "ortools", "elkai": "elkai"}[peer], reason=f"{peer} not installed"
    )
    import missionplan as mp
    from missionplan.bench.generator import random_problem
    from missionplan.bench.peers import solve_mission

    for seed in (1, 2):
        p = random_problem(10, seed, shape)
        opt = mp.solve(p, solver="exact")
        assert opt.optimal
        r = solve_mission(peer, p, time_limit=0.3)
        assert r["valid"], r
        assert mp.verify(p, r["plan"]).valid
        assert r["cost"] == pytest.approx(opt.cost, rel=1e-9)
        assert 0 <= r["time_to_best_s"] <= r["time_s"]


def test_peers_skip_missions_they_cannot_express():
    from missionplan.bench.generator import random_problem
    from missionplan.bench.peers import solve_mission

    r = solve_mission("ortools", random_problem(10, 1, "errand"))
    assert r["skipped"] and not r["valid"]
    r = solve_mission("elkai", random_problem(10, 1, "and-of-ors"))
    assert "plain TSPs" in r["skipped"]


def test_deap_ga_runs():
    pytest.importorskip("deap", reason="deap not installed")
    from missionplan.bench.generator import random_problem
    from missionplan.bench.peers import deap_ga

    r = deap_ga(random_problem(8, 1, "errand"), seed=1, population=20, generations=5)
    assert r["evaluations"] > 100
    assert r["cost"] is None or r["cost"] > 0


def test_bench_command_exact_and_public(tmp_path, capsys):
    from missionplan.cli.main import main

    assert (
        main(["bench", "exact", "--shape", "errand", "--seeds", "1", "--out", str(tmp_path)]) == 0
    )
    out = capsys.readouterr().out
    assert "machine:" in out
    assert (tmp_path / "exact.csv").is_file() and (tmp_path / "bench_exact.png").is_file()
    if tsplib.benchmarks_dir() is not None:
        assert (
            main(
                [
                    "bench",
                    "public",
                    "--instances",
                    "3burma14",
                    "--budgets",
                    "0.1",
                    "--seeds",
                    "1",
                    "--out",
                    str(tmp_path),
                ]
            )
            == 0
        )
        assert "3burma14" in capsys.readouterr().out
        assert (tmp_path / "public.csv").is_file()


def test_bench_bad_flags(capsys):
    from missionplan.cli.main import main

    assert main(["bench", "runtime", "--workers", "0"]) == 2
    assert "--workers" in capsys.readouterr().err
    assert main(["bench", "runtime", "--shape", "star"]) == 2
    assert isinstance(Options(), Options)


def test_bench_navigation_rows_and_summary(tmp_path, capsys):
    """A small navigation sweep: one row per run with the social-navigation
    metrics, the empty world's time, and the targets printed."""
    import csv

    from missionplan.bench import navigation
    from missionplan.cli.main import main

    args = [
        "bench",
        "navigation",
        "--scenarios",
        "office8",
        "--people",
        "0,3",
        "--seeds",
        "2",
        "--models",
        "social-force,walkers",
        "--out",
        str(tmp_path),
    ]
    assert main(args) == 0
    out = capsys.readouterr().out
    assert "Targets (issue 10):" in out and "office8" in out
    with open(tmp_path / "navigation.csv") as f:
        rows = list(csv.DictReader(f))
    # 0 people: one run per model (the seed does not matter); 3 people: two seeds.
    assert len(rows) == 2 * (1 + 2)
    for key in (
        "success",
        "robot_at_fault",
        "other_at_fault",
        "time_ratio",
        "intrusions",
        "stalls",
        "recoveries",
        "keepout_entries",
        "distance_ratio",
        "min_gap_people",
    ):
        assert key in rows[0]
    empty = [r for r in rows if r["people"] == "0"]
    assert all(r["success"] == "True" and float(r["time_ratio"]) == 1.0 for r in empty)
    # The crowd's density over the free floor of the office map (921 m^2 of
    # free cells in examples/maps/office.pgm).
    three = [r for r in rows if r["people"] == "3"]
    assert float(three[0]["density"]) == pytest.approx(3 / 921.3, rel=0.01)
    assert float(empty[0]["density"]) == 0.0
    # Rows do not depend on where they ran (but for the wall clock).
    job = navigation.jobs(["office8"], [3], [1], ["social-force"])[0]
    a, b = navigation.run_job(job), navigation.run_job(job)
    assert {k: v for k, v in a.items() if k not in navigation.WALL_KEYS} == {
        k: v for k, v in b.items() if k not in navigation.WALL_KEYS
    }
    # The empty world's time is with the same settings as the run's: with
    # the robot at half speed nobody about still gives a time ratio of 1.
    slow = navigation.run_job(
        navigation.jobs(["office8"], [0], [1], ["walkers"], {"max_speed": 0.4})[0]
    )
    assert slow["success"] and slow["time_ratio"] == 1.0
    assert slow["time_empty"] > 1.5 * float(empty[0]["time_empty"])
    # No run with 20 people who see the robot: the targets at 20 people say
    # so, rather than print "nan"; nor when none of them succeeded.
    assert "nan" not in out
    assert "median time ratio at 20 people (social force): no runs" in out
    assert "median speed at 20 people (social force): no runs" in out
    failed = dict(a, people=20, success=False, time_ratio=None)
    text = navigation.summarise([failed])
    assert "(social force): no run carried its mission out (target <= 1.5)" in text
    assert f"{failed['speedup']:.0f}x real time" in text
    assert main(["bench", "navigation", "--scenarios", "nope"]) == 2
    assert main(["bench", "navigation", "--set", "predict_time=-1"]) == 2
    assert "--set predict_time: must be >= 0" in capsys.readouterr().err


def test_bench_navigation_ctrl_c_keeps_the_finished_runs(tmp_path, monkeypatch, capsys):
    """Ctrl-C during the sweep: the runs that finished are written and
    summarised (the header says how many of how many), none counted as a
    failure, and the command exits 130."""
    import csv

    from missionplan.bench import navigation
    from missionplan.cli.main import main

    real = navigation.run_job
    calls = []

    def run_job(job):
        calls.append(job)
        if len(calls) == 3:
            raise KeyboardInterrupt  # as Ctrl-C does, inside the third run
        return real(job)

    monkeypatch.setattr(navigation, "run_job", run_job)
    args = [
        "bench",
        "navigation",
        "--scenarios",
        "office8",
        "--people",
        "3",
        "--seeds",
        "4",
        "--models",
        "social-force",
        "--out",
        str(tmp_path),
    ]
    assert main(args) == 130
    out = capsys.readouterr().out
    assert "interrupted by Ctrl-C: 2 of 4 runs" in out and "Targets (issue 10):" in out
    with open(tmp_path / "navigation.csv") as f:
        rows = list(csv.DictReader(f))
    assert [r["seed"] for r in rows] == ["1", "2"] and all(r["success"] == "True" for r in rows)
    assert "2 of 4 runs" in (tmp_path / "navigation.md").read_text()

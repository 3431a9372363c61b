"""``missionplan bench NAME [options]``: run one of the paper's experiments, the
public benchmarks or the peer comparison; writes CSV and a PNG plot and prints
a summary table (docs/benchmarks.md)."""

from __future__ import annotations

import argparse
import math
from pathlib import Path

from ..errors import InputError
from .common import EXIT_INTERRUPTED, EXIT_OK, add_config_flags
from .outputs import write_stdout

NAMES = ("convergence", "runtime", "deviation", "exact", "public", "deap", "navigation")


def add_parser(sub: argparse._SubParsersAction) -> None:
    p = sub.add_parser(
        "bench",
        help="run a benchmark or one of the paper's experiments",
        description="Run an experiment: convergence (Fig. 6), runtime (Fig. 7), deviation "
        "(Figs. 8, 9), exact (ucs vs exact), public (TSPLIB / GTSPLIB with known optima, "
        "optionally against peers), deap (the paper's GA in DEAP: speed ratio), navigation "
        "(the simulated robot among people on the bundled scenarios). Writes "
        "NAME.csv, NAME.md and bench_NAME.png. Runs stopped by time depend on the machine.",
    )
    p.add_argument("name", metavar="NAME", choices=NAMES, help=" | ".join(NAMES))
    mode = p.add_mutually_exclusive_group()
    mode.add_argument(
        "--quick",
        dest="quick",
        action="store_true",
        default=True,
        help="a few minutes on 2 cores (default)",
    )
    mode.add_argument("--full", dest="quick", action="store_false", help="the full experiment")
    p.add_argument(
        "--out",
        type=Path,
        default=Path("benchmarks/experiments/results"),
        metavar="DIR",
        help="CSV and summary directory",
    )
    p.add_argument("--img-dir", type=Path, metavar="DIR", help="PNG directory (default: --out)")
    p.add_argument(
        "--workers",
        type=int,
        default=1,
        metavar="N",
        help="local processes for untimed sweeps (default: 1)",
    )
    p.add_argument(
        "--dask-scheduler",
        metavar="ADDRESS",
        help="run the sweep on this Dask scheduler (tcp://host:port)",
    )
    p.add_argument("--seeds", type=int, metavar="N", help="seeds per problem (default: the mode's)")
    p.add_argument("--shape", metavar="SHAPE", help="mission shape of the random problems")
    p.add_argument(
        "--peers",
        metavar="LIST",
        help="public: comma-separated peers (ortools, elkai); missing ones are skipped",
    )
    p.add_argument(
        "--instances",
        metavar="LIST",
        help="public: comma-separated instance names (default: the mode's)",
    )
    p.add_argument("--budgets", metavar="LIST", help="public: time budgets in seconds")
    p.add_argument(
        "--scenarios",
        default="",
        metavar="LIST",
        help="navigation: comma-separated scenarios (default: all: office7, office8, "
        "office9, depot, warehouse, tb3_sandbox)",
    )
    p.add_argument(
        "--people",
        default="",
        metavar="LIST",
        help="navigation: comma-separated people counts (default 0,10,20,40)",
    )
    p.add_argument(
        "--set",
        action="append",
        default=[],
        metavar="FIELD=VALUE",
        help="navigation: a simulation setting for every run (SimConfig field, "
        "TOML value), e.g. --set predict_time=0; repeatable",
    )
    p.add_argument(
        "--models",
        default="",
        metavar="LIST",
        help="navigation: people models (default social-force,walkers)",
    )
    add_config_flags(p, discover=False)
    p.set_defaults(run=run)


def run(args: argparse.Namespace) -> int:
    from ..bench.common import Options
    from ..bench.generator import SHAPES

    # The sweeps build their job lists up front: keep them bounded.
    if not 1 <= args.workers <= 1024:
        raise InputError.of("--workers", f"must be between 1 and 1024 (got {args.workers})")
    if args.seeds is not None and not 1 <= args.seeds <= 1000:
        raise InputError.of("--seeds", f"must be between 1 and 1000 (got {args.seeds})")
    if args.shape is not None and args.shape not in SHAPES:
        raise InputError.of(
            "--shape", f"unknown shape {args.shape!r} (expected one of {', '.join(SHAPES)})"
        )
    settings = _settings(args)
    peers = _names("--peers", args.peers)
    if peers:
        from ..bench.peers import PEERS

        for peer in peers:
            if peer not in PEERS:
                raise InputError.of(
                    "--peers", f"unknown peer {peer!r} (expected one of {', '.join(PEERS)})"
                )
    if args.dask_scheduler is not None:
        import importlib.util

        if not args.dask_scheduler.strip():
            raise InputError.of("--dask-scheduler", "the address is empty (tcp://host:port)")
        if importlib.util.find_spec("distributed") is None:
            raise InputError.of(
                "--dask-scheduler", "needs dask.distributed: pip install 'missionplan[bench]'"
            )
    opts = Options(
        quick=args.quick,
        out=args.out,
        img_dir=args.img_dir,
        workers=args.workers,
        dask_scheduler=args.dask_scheduler,
        seeds=args.seeds,
        shape=args.shape,
        peers=peers,
    )
    if args.name == "navigation":
        from ..bench import navigation

        scen = tuple(s for s in args.scenarios.split(",") if s)
        for s in scen:
            if s not in navigation.SCENARIOS:
                raise InputError.of(
                    "--scenarios",
                    f"unknown scenario {s!r} (known: {', '.join(navigation.SCENARIOS)})",
                )
        try:
            people = tuple(int(n) for n in args.people.split(",") if n)
        except ValueError:
            raise InputError.of("--people", f"expected integers, got {args.people!r}") from None
        if any(n < 0 or n > 500 for n in people):
            raise InputError.of("--people", "each count must be between 0 and 500")
        models = tuple(m for m in args.models.split(",") if m)
        for m in models:
            if m not in navigation.MODELS:
                raise InputError.of(
                    "--models", f"unknown model {m!r} (known: {', '.join(navigation.MODELS)})"
                )
        import tomllib

        from ..sim import SimConfig

        config = {}
        for item in args.set:
            key, eq, value = item.partition("=")
            try:
                config.update(tomllib.loads(f"{key.strip()} = {value}") if eq else {})
            except tomllib.TOMLDecodeError:
                raise InputError.of("--set", f"expected FIELD=VALUE (got {item!r})") from None
            if not eq:
                raise InputError.of("--set", f"expected FIELD=VALUE (got {item!r})")
        from dataclasses import fields

        known = {f.name for f in fields(SimConfig)}
        for key in config:
            if key not in known or key in ("people", "seed", "people_model"):
                raise InputError.of(
                    "--set",
                    f"unknown or fixed simulation setting {key!r} "
                    "(people, seed and people_model are the sweep's)",
                )
        try:
            SimConfig(**{**settings, **config})
        except InputError as e:
            raise e.with_field(f"--set {e.field}") from None
        config = {**settings, **config}
        try:
            text = navigation.run(opts, scenarios=scen, people=people, models=models, config=config)
        except navigation.Interrupted as e:
            # The runs that finished are written and summarised; exit 130.
            write_stdout(e.report)
            return EXIT_INTERRUPTED
        write_stdout(text)
        return EXIT_OK
    if args.name in ("public", "deap"):
        from ..bench import public

        budgets = tuple(_budget(b) for b in _names("--budgets", args.budgets))
        instances = _names("--instances", args.instances)
        if instances and args.name == "public":
            _check_instances(instances)
        fn = public.public if args.name == "public" else public.deap_speed
        text = public.run(args.name, fn, opts, instances=instances, budgets=budgets)
    else:
        from ..bench.experiments import run as run_experiment

        text = run_experiment(args.name, opts)
    write_stdout(text)
    return EXIT_OK


def _settings(args: argparse.Namespace) -> dict[str, object]:
    """The simulation settings of ``--config FILE`` (its [robot] and
    [simulation]) for every run of ``bench navigation``; the other
    experiments fix their own settings."""
    if args.config is None:
        return {}
    from ..config import ROBOT_FIELDS, load_config

    if args.name != "navigation":
        raise InputError.of(
            "--config",
            f"only 'bench navigation' takes a settings file (the "
            f"{args.name} experiment fixes its own settings)",
        )
    cfg = load_config(args.config)
    for section in ("planner", "solver"):
        if getattr(cfg, section):
            key = next(iter(getattr(cfg, section)))
            raise cfg.error(
                section,
                key,
                "bench navigation takes only [robot] and [simulation] "
                "settings (the scenarios keep their own planner and solver)",
            )
    for key in ("people", "seed", "people_model"):
        if key in cfg.simulation:
            raise cfg.sim_error(key, "fixed by the sweep (--people, the seeds, --models)")
    values = dict(cfg.simulation)
    values.update({ROBOT_FIELDS[k]: v for k, v in cfg.robot.items()})
    return values


def _names(flag: str, value: str | None) -> tuple[str, ...]:
    """A comma-separated list flag: () when not given; given, it must name
    something (``--instances ""`` is an error, not the defaults)."""
    if value is None:
        return ()
    items = tuple(v.strip() for v in value.split(","))
    if not any(items):
        raise InputError.of(
            flag, f"the list is empty (got {value!r}); leave the flag out for the defaults"
        )
    if not all(items):
        raise InputError.of(flag, f"an empty item in {value!r}")
    return items


def _budget(text: str) -> float:
    try:
        b = float(text)
    except ValueError:
        raise InputError.of("--budgets", f"expected a number of seconds, got {text!r}") from None
    if not (b > 0 and math.isfinite(b)):
        raise InputError.of(
            "--budgets", f"each budget must be a positive, finite number of seconds (got {text})"
        )
    return b


def _check_instances(names: tuple[str, ...]) -> None:
    from ..bench import tsplib

    root = tsplib.benchmarks_dir()
    if root is None:
        raise InputError.of(
            "--instances",
            "the shared benchmarks (optima.csv) were not found; set MISSIONPLAN_BENCHMARKS",
        )
    known = tsplib.known_optima(root)
    for name in names:
        if name not in known:
            hint = ", ".join(sorted(known)[:8])
            raise InputError.of(
                "--instances",
                f"unknown instance {name!r} (known: {hint}, ...; see {root / 'optima.csv'})",
            )

"""``missionplan bench NAME [options]``: run one of the paper's experiments, the
public benchmarks or the peer comparison; writes CSV and a PNG plot and prints
a summary table (docs/benchmarks.md)."""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

from ..errors import InputError
from .common import EXIT_OK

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
    mode.add_argument("--quick", dest="quick", action="store_true", default=True,
                      help="a few minutes on 2 cores (default)")  # fmt: skip
    mode.add_argument("--full", dest="quick", action="store_false", help="the full experiment")
    p.add_argument("--out", type=Path, default=Path("benchmarks/experiments/results"),
                   metavar="DIR", help="CSV and summary directory")  # fmt: skip
    p.add_argument("--img-dir", type=Path, metavar="DIR", help="PNG directory (default: --out)")
    p.add_argument("--workers", type=int, default=1, metavar="N",
                   help="local processes for untimed sweeps (default: 1)")  # fmt: skip
    p.add_argument("--dask-scheduler", metavar="ADDRESS",
                   help="run the sweep on this Dask scheduler (tcp://host:port)")  # fmt: skip
    p.add_argument("--seeds", type=int, metavar="N", help="seeds per problem (default: the mode's)")
    p.add_argument("--shape", metavar="SHAPE", help="mission shape of the random problems")
    p.add_argument("--peers", default="", metavar="LIST",
                   help="public: comma-separated peers (ortools, elkai); missing ones are skipped")  # fmt: skip
    p.add_argument("--instances", default="", metavar="LIST",
                   help="public: comma-separated instance names (default: the mode's)")  # fmt: skip
    p.add_argument("--budgets", default="", metavar="LIST", help="public: time budgets in seconds")
    p.add_argument("--scenarios", default="", metavar="LIST",
                   help="navigation: comma-separated scenarios (default: all: office7, office8, "
                   "office9, depot, warehouse, tb3_sandbox)")  # fmt: skip
    p.add_argument("--people", default="", metavar="LIST",
                   help="navigation: comma-separated people counts (default 0,10,20,40)")  # fmt: skip
    p.add_argument("--set", action="append", default=[], metavar="FIELD=VALUE",
                   help="navigation: a simulation setting for every run (SimConfig field, "
                   "TOML value), e.g. --set predict_time=0; repeatable")  # fmt: skip
    p.add_argument("--models", default="", metavar="LIST",
                   help="navigation: people models (default social-force,walkers)")  # fmt: skip
    p.set_defaults(run=run)


def run(args: argparse.Namespace) -> int:
    from ..bench.common import Options
    from ..bench.generator import SHAPES

    if args.workers < 1:
        raise InputError.of("--workers", f"must be >= 1 (got {args.workers})")
    if args.seeds is not None and args.seeds < 1:
        raise InputError.of("--seeds", f"must be >= 1 (got {args.seeds})")
    if args.shape is not None and args.shape not in SHAPES:
        raise InputError.of("--shape", f"unknown shape {args.shape!r} (expected one of {', '.join(SHAPES)})")
    opts = Options(
        quick=args.quick, out=args.out, img_dir=args.img_dir, workers=args.workers,
        dask_scheduler=args.dask_scheduler, seeds=args.seeds, shape=args.shape,
        peers=tuple(p for p in args.peers.split(",") if p),
    )  # fmt: skip
    if args.name == "navigation":
        from ..bench import navigation

        scen = tuple(s for s in args.scenarios.split(",") if s)
        for s in scen:
            if s not in navigation.SCENARIOS:
                raise InputError.of("--scenarios", f"unknown scenario {s!r} (known: "
                                    f"{', '.join(navigation.SCENARIOS)})")  # fmt: skip
        try:
            people = tuple(int(n) for n in args.people.split(",") if n)
        except ValueError:
            raise InputError.of("--people", f"expected integers, got {args.people!r}") from None
        if any(n < 0 or n > 500 for n in people):
            raise InputError.of("--people", "each count must be between 0 and 500")
        models = tuple(m for m in args.models.split(",") if m)
        for m in models:
            if m not in navigation.MODELS:
                raise InputError.of("--models", f"unknown model {m!r} (known: "
                                    f"{', '.join(navigation.MODELS)})")  # fmt: skip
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
                raise InputError.of("--set", f"unknown or fixed simulation setting {key!r} "
                                    "(people, seed and people_model are the sweep's)")  # fmt: skip
        try:
            SimConfig(**config)
        except InputError as e:
            raise e.with_field(f"--set {e.field}") from None
        sys.stdout.write(navigation.run(opts, scenarios=scen, people=people, models=models,
                                        config=config))  # fmt: skip
        return EXIT_OK
    if args.name in ("public", "deap"):
        from ..bench import public

        try:
            budgets = tuple(float(b) for b in args.budgets.split(",") if b)
        except ValueError:
            raise InputError.of("--budgets", f"expected numbers, got {args.budgets!r}") from None
        instances = tuple(i for i in args.instances.split(",") if i)
        fn = public.public if args.name == "public" else public.deap_speed
        text = public.run(args.name, fn, opts, instances=instances, budgets=budgets)
    else:
        from ..bench.experiments import run as run_experiment

        text = run_experiment(args.name, opts)
    sys.stdout.write(text)
    return EXIT_OK

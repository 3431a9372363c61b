"""``missionplan config --defaults``: every setting of missionplan.toml with
its default and meaning, as a TOML file that, read back, changes nothing.
``missionplan config --show [--config FILE] [INPUT]``: the settings in
effect for a scenario or problem file, and where each came from (see
docs/configuration.md)."""

from __future__ import annotations

import argparse

from .common import EXIT_OK, add_config_flags, read_config, warn
from .outputs import write_stdout


def add_parser(sub: argparse._SubParsersAction) -> None:
    p = sub.add_parser(
        "config",
        help="print the settings (missionplan.toml): their defaults, or those in effect",
        description="--defaults prints every setting of missionplan.toml ([robot], [planner], "
        "[solver], [simulation]) with its default and meaning, as TOML that changes nothing "
        "when read back. --show checks the settings file (--config FILE, or missionplan.toml "
        "beside INPUT) and prints the settings in effect, each with where it came from: the "
        "file, the scenario, or the default. See docs/configuration.md.",
    )
    what = p.add_mutually_exclusive_group(required=True)
    what.add_argument("--defaults", action="store_true", help="every setting and its default")
    what.add_argument("--show", action="store_true", help="the settings in effect, and from where")
    p.add_argument(
        "input",
        nargs="?",
        metavar="INPUT",
        help="--show: a scenario or problem file (its missionplan.toml is read, and a "
        "scenario's own robot radius and [planner])",
    )
    add_config_flags(p)
    p.set_defaults(run=run)


def run(args: argparse.Namespace) -> int:
    from ..config_text import effective_settings, render_defaults, render_settings

    if args.defaults:
        if args.input or args.config or args.no_config:
            warn("--defaults prints the defaults: INPUT, --config and --no-config are ignored")
        write_stdout(render_defaults())
        return EXIT_OK
    config = read_config(args, args.input)
    scenario = None
    if args.input and not args.input.lower().endswith(".json"):
        from ..scenario import load_scenario

        scenario = load_scenario(args.input)
    elif args.input:
        from .common import load_problem

        load_problem(args.input)  # checked, though it has no settings of its own
    write_stdout(render_settings(effective_settings(config, scenario)))
    return EXIT_OK

"""``missionplan``: the command line's entry point.

Exit status: 0 success (also when no valid plan was found: the output says
so), 2 any bad input (flags, a missing or malformed file, a bad field, an
unknown site, an unsatisfiable task) or output that could not be written, 1
an internal error, 130 stopped by Ctrl-C: ``solve`` and ``plan`` first print
the best plan so far (``"interrupted": true``), as ``missionplan-cli`` does
(cli/interrupt.py). Bad input never prints a traceback: one line
``missionplan: error: <where>: <reason>`` on stderr; an unknown flag or
command gets a "did you mean" (cli/common.py). Settings not given as flags
come from missionplan.toml (docs/configuration.md).
"""

from __future__ import annotations

import argparse
import os
import sys
from collections.abc import Sequence

from ..errors import InputError
from . import bench as bench_command
from . import config as config_command
from . import export as export_command
from . import generate as generate_command
from . import plan as plan_command
from . import serve as serve_command
from . import simulate as simulate_command
from . import solve as solve_command
from . import verify as verify_command
from .common import EXIT_BAD_INPUT, EXIT_INTERNAL, EXIT_INTERRUPTED, PROG, Parser, error

__all__ = ["main"]


def build_parser() -> argparse.ArgumentParser:
    from .. import __version__

    parser = Parser(
        prog=PROG,
        description="Mission planning for service robots: solve and verify matrix-level "
        "mission problems (missionplan.problem/1 files).",
    )
    parser.add_argument("--version", action="version", version=f"{PROG} {__version__}")
    sub = parser.add_subparsers(dest="command", metavar="COMMAND", parser_class=Parser)
    sub.required = True
    solve_command.add_parser(sub)
    verify_command.add_parser(sub)
    generate_command.add_parser(sub)
    bench_command.add_parser(sub)
    plan_command.add_parser(sub)
    export_command.add_parser(sub)
    simulate_command.add_parser(sub)
    config_command.add_parser(sub)
    serve_command.add_parser(sub)
    return parser


def main(argv: Sequence[str] | None = None) -> int:
    parser = build_parser()
    args = parser.parse_args(argv)
    try:
        return int(args.run(args))
    except InputError as e:
        # Several errors of one scenario file: one "error:" line each.
        for line in str(e).splitlines() if hasattr(e, "errors") else [str(e)]:
            error(line)
        return EXIT_BAD_INPUT
    except IsADirectoryError as e:
        # Output paths are checked before the run (cli/outputs.py), so this
        # is an input given as a directory.
        error(f"{e.filename}: is a directory, not an input file")
        return EXIT_BAD_INPUT
    except OSError as e:
        if isinstance(e, BrokenPipeError):
            # The reader went away (e.g. `| head`): nothing left to say.
            _silence_stdout()
            return 0
        where = f"{e.filename}: " if e.filename else ""
        error(f"{where}cannot open file: {e.strerror or e}")
        return EXIT_BAD_INPUT
    except KeyboardInterrupt:
        print(file=sys.stderr)
        return EXIT_INTERRUPTED
    except Exception as e:  # a bug, not bad input
        if os.environ.get("MISSIONPLAN_DEBUG"):
            raise
        print(f"{PROG}: internal error: {type(e).__name__}: {e}", file=sys.stderr)
        return EXIT_INTERNAL


def _silence_stdout() -> None:
    try:
        devnull = os.open(os.devnull, os.O_WRONLY)
        os.dup2(devnull, sys.stdout.fileno())
    except (OSError, ValueError):
        pass


if __name__ == "__main__":  # pragma: no cover
    sys.exit(main())

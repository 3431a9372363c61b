"""Reading a scenario: the file's text to lines and tokens (:mod:`.lexer`),
to a tree of statements (:mod:`.parser`), to the :class:`Scenario`
(:mod:`.compiler`).

A file is read to the end and every error found is reported (up to
:data:`~.errors.MAX_ERRORS`): one :class:`ScenarioError`, or several as one
:class:`ScenarioErrors`, in file order.
"""

from __future__ import annotations

import os

from .compiler import compile_scenario
from .errors import ErrorLog, ScenarioError
from .model import Scenario
from .parser import parse_tree

__all__ = ["load_scenario", "parse_scenario"]


def load_scenario(path: str | os.PathLike[str]) -> Scenario:
    """Reads and checks a scenario file; the map path in it is relative to
    the file. Raises :class:`ScenarioError` (also for a file that cannot be
    read)."""
    name = os.fspath(path)
    if os.path.isdir(name):
        raise ScenarioError.at(name, "is a directory, not a scenario file")
    try:
        with open(name, encoding="utf-8") as f:
            text = f.read()
    except FileNotFoundError:
        raise ScenarioError.at(name, "scenario file not found") from None
    except UnicodeDecodeError as e:
        raise ScenarioError.at(name, f"not a UTF-8 text file (byte {e.start})") from None
    except OSError as e:
        raise ScenarioError.at(name, f"cannot read the file: {e.strerror or e}") from None
    if text.lstrip().startswith("{"):
        raise _not_a_scenario(name, text)
    return parse_scenario(text, name, base_dir=os.path.dirname(name))


def _not_a_scenario(name: str, text: str) -> ScenarioError:
    """The error for a JSON file given as a scenario."""
    what = (
        "a problem file (missionplan.problem/1)"
        if "missionplan.problem/" in text[:4096]
        else "a JSON file"
    )
    return ScenarioError.at(
        name,
        f"this is {what}, not a scenario: solve it with 'missionplan solve {name}' "
        "(plan reads scenario files: sites on a map and a mission, see docs/scenarios.md)",
    )


def parse_scenario(
    text: str,
    path: str | None = None,
    *,
    base_dir: str | None = None,
) -> Scenario:
    """Parses scenario text and loads the maps it names. ``path`` names it in
    errors; map paths are relative to ``base_dir`` (default: the current
    directory)."""
    errors = ErrorLog()
    tree = parse_tree(text, path, errors)
    scenario = compile_scenario(tree, base_dir or "", errors)
    errors.raise_if_any()
    assert scenario is not None  # else an error is recorded
    return scenario

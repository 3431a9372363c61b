"""Reading JSON files with messages in the project's format.

``"PATH: line L, column C: reason"`` for syntax errors (C counts characters),
like the C++ reader. NaN, Infinity and numbers that overflow a double are
syntax errors too, as they are for the C++ reader. So are, as for the C++
reader, nesting deeper than ``_core.limits["json_depth"]`` levels and a key
given twice in one object (both readers would otherwise keep the last).
"""

from __future__ import annotations

import json
import math
import os
import re
from typing import Any

import numpy as np

from . import _core
from .errors import InputError


class _BadLiteral(Exception):
    def __init__(self, token: str, reason: str) -> None:
        super().__init__(reason)
        self.token = token
        self.reason = reason


def _reject_constant(token: str) -> Any:
    raise _BadLiteral(token, f"'{token}' is not valid JSON (numbers must be finite)")


class _Structural(Exception):
    """Refused by the depth or duplicate-key check: reported without a position."""


MAX_DEPTH = _core.limits["json_depth"]

_STRING_RE = re.compile(r'"(?:[^"\\]|\\.)*"', re.DOTALL)


_BRACKET = np.zeros(256, dtype=np.int8)
_BRACKET[[ord("["), ord("{")]] = 1
_BRACKET[[ord("]"), ord("}")]] = -1


def _depth(text: str) -> int:
    """The deepest nesting of arrays and objects, counted outside strings."""
    if "[" not in text and "{" not in text:
        return 0
    outside = _STRING_RE.sub("", text) if '"' in text else text
    code = _BRACKET[np.frombuffer(outside.encode("utf-8", "replace"), dtype=np.uint8)]
    steps = code[np.flatnonzero(code)]  # the brackets alone: few, even in a large matrix
    return int(np.cumsum(steps, dtype=np.int32).max()) if steps.size else 0


def _no_duplicates(pairs: list[tuple[str, Any]]) -> dict[str, Any]:
    out = dict(pairs)
    if len(out) != len(pairs):
        seen: set[str] = set()
        for key, _ in pairs:
            if key in seen:
                raise _Structural(
                    f'duplicate key "{key}" in a JSON object (each key may appear only once)'
                )
            seen.add(key)
    return out


def _parse_float(token: str) -> float:
    value = float(token)
    if not math.isfinite(value):
        raise _BadLiteral(token, f"number overflow parsing '{token}'")
    return value


def _parse_int(token: str) -> int | float:
    value = int(token)
    if abs(value) > 1.7976931348623157e308:
        raise _BadLiteral(token, f"number overflow parsing '{token}'")
    return value


def _locate(text: str, token: str) -> tuple[int, int]:
    """Line and column (1-based) of the first ``token`` outside string literals."""
    in_string = escaped = False
    line, line_start = 1, 0
    for i, ch in enumerate(text):
        if in_string:
            if escaped:
                escaped = False
            elif ch == "\\":
                escaped = True
            elif ch == '"':
                in_string = False
            continue
        if ch == '"':
            in_string = True
        elif ch == "\n":
            line, line_start = line + 1, i + 1
        elif text.startswith(token, i):
            return line, i - line_start + 1
    return line, len(text) - line_start + 1


# Only a literal with a 3-digit exponent or 309 digits can overflow a double:
# without one, the number hooks (a Python call per number, most of the time
# of a large cost matrix) are not needed. Two searches: one alternation is
# three times slower.
_LONG_EXPONENT = re.compile(r"[eE][-+]?[0-9]{3}")
_LONG_DIGITS = re.compile(r"[0-9]{309}")


def loads(text: str, path: str) -> Any:
    """Parses ``text`` (read from ``path``); raises InputError on bad JSON."""
    try:
        if _depth(text) > MAX_DEPTH:
            raise _Structural(f"JSON nested deeper than {MAX_DEPTH} levels")
        if _LONG_EXPONENT.search(text) is None and _LONG_DIGITS.search(text) is None:
            return json.loads(
                text, parse_constant=_reject_constant, object_pairs_hook=_no_duplicates
            )
        return json.loads(
            text,
            parse_constant=_reject_constant,
            parse_float=_parse_float,
            parse_int=_parse_int,
            object_pairs_hook=_no_duplicates,
        )
    except _Structural as e:
        raise InputError(f"{path}: {e}", "", str(e), path) from None
    except json.JSONDecodeError as e:
        raise InputError(
            f"{path}: line {e.lineno}, column {e.colno}: {e.msg}", "", e.msg, path
        ) from None
    except _BadLiteral as e:
        line, column = _locate(text, e.token)
        raise InputError(
            f"{path}: line {line}, column {column}: {e.reason}", "", e.reason, path
        ) from None
    except RecursionError:
        raise InputError(
            f"{path}: JSON nested too deeply", "", "JSON nested too deeply", path
        ) from None


def read(path: str | os.PathLike[str]) -> Any:
    """Reads and parses a JSON file. A missing or unreadable file raises
    OSError (FileNotFoundError, IsADirectoryError, ...); bad JSON or text that
    is not UTF-8 raises InputError starting with the path."""
    name = os.fspath(path)
    with open(name, "rb") as f:
        data = f.read()
    try:
        text = data.decode("utf-8")
    except UnicodeDecodeError as e:
        raise InputError(
            f"{name}: not UTF-8 text (byte {e.start})", "", f"not UTF-8 text (byte {e.start})", name
        ) from None
    if text.startswith("\ufeff"):
        text = text[1:]
    return loads(text, name)

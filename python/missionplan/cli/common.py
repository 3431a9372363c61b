"""What the commands share: exit codes, messages, reading the problem."""

from __future__ import annotations

import argparse
import math
import re
import sys

from ..problem import Problem

PROG = "missionplan"
EXIT_OK = 0
EXIT_INTERNAL = 1
EXIT_BAD_INPUT = 2
EXIT_INTERRUPTED = 130


# The spellings of numbers on the command line, the same as missionplan-cli's
# (cpp/cli/SolveCommand.cpp): decimal integers, decimal numbers with an
# optional exponent; no hex, no digit separators, no spaces, no inf or nan.
_INTEGER = re.compile(r"-?[0-9]+")
_NUMBER = re.compile(r"[-+]?(?:[0-9]+(?:\.[0-9]*)?|\.[0-9]+)(?:[eE][-+]?[0-9]+)?")


def integer(text: str) -> int:
    """argparse type: a decimal integer."""
    if not _INTEGER.fullmatch(text):
        raise argparse.ArgumentTypeError(f"expected a whole number, got {text!r}")
    return int(text)


def number(text: str) -> float:
    """argparse type: a finite decimal number."""
    if not _NUMBER.fullmatch(text) or not math.isfinite(float(text)):
        raise argparse.ArgumentTypeError(f"expected a finite number, got {text!r}")
    return float(text)


def error(message: str) -> None:
    print(f"{PROG}: error: {message}", file=sys.stderr, flush=True)


def warn(message: str) -> None:
    print(f"{PROG}: warning: {message}", file=sys.stderr, flush=True)


def load_problem(path: str) -> Problem:
    """Reads the problem file and prints the compiler's warnings on stderr."""
    problem = Problem.from_json(path)
    for w in problem.warnings:
        warn(w)
    return problem

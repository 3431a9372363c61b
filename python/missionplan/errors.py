"""Exceptions raised for bad input.

Everything a user can get wrong (a problem file, a mission formula, a solver
option) is reported as :class:`InputError`, a :class:`ValueError` whose
message names the field and the reason, e.g. ``"costs[2][1]: cost must be >=
0 (got -1.000000)"`` or, for a file, ``"problem.json: costs[2][1]: ..."``.
The C++ core raises the same classes (``missionplan._core`` translates its
``InputError`` and ``SyntaxError`` into them).

This module must not import ``missionplan._core``: the core imports it.
"""

from __future__ import annotations


class InputError(ValueError):
    """Bad user input.

    Attributes
    ----------
    field
        Where the problem is: ``"costs[2][1]"``, ``"mission"``, ``"seed"``
        (empty when the whole input is at fault, e.g. a JSON syntax error).
    reason
        Why it is wrong, without the field.
    path
        The file the input came from, or ``None``.
    """

    def __init__(
        self, message: str, field: str = "", reason: str | None = None, path: str | None = None
    ) -> None:
        super().__init__(message)
        self.field = field
        self.reason = message if reason is None else reason
        self.path = path

    @classmethod
    def of(cls, field: str, reason: str, path: str | None = None) -> InputError:
        """The error ``"[PATH: ]FIELD: REASON"``."""
        return cls(_message(field, reason, path), field, reason, path)

    def with_path(self, path: str) -> InputError:
        """The same error, its message prefixed by ``PATH: ``."""
        return _copy(self, path=path)

    def with_field(self, field: str) -> InputError:
        """The same error under another field name (e.g. ``--seed`` for ``seed``)."""
        return _copy(self, field=field)

    def __reduce__(self):
        return (type(self), (str(self), self.field, self.reason, self.path))


class MissionSyntaxError(InputError):
    """A syntax or name error in a mission formula.

    ``column`` is 1-based and counts characters (code points) of the mission
    text.
    """

    def __init__(
        self,
        message: str,
        field: str = "mission",
        reason: str | None = None,
        path: str | None = None,
        column: int | None = None,
    ) -> None:
        super().__init__(message, field, reason, path)
        self.column = column

    def __reduce__(self):
        return (type(self), (str(self), self.field, self.reason, self.path, self.column))


class FileError(InputError):
    """Bad input at a place in a file: ``line`` and ``column`` (1-based) say
    where in ``path`` when known (None when the whole file is at fault). The
    base of the scenario's and the map reader's errors."""

    def __init__(
        self,
        message: str,
        field: str = "",
        reason: str | None = None,
        path: str | None = None,
        line: int | None = None,
        column: int | None = None,
    ) -> None:
        super().__init__(message, field, reason, path)
        self.line = line
        self.column = column

    def __reduce__(self):
        return (
            type(self),
            (str(self), self.field, self.reason, self.path, self.line, self.column),
        )


class LimitReached(RuntimeError):
    """A search gave up because it hit a configured limit (states, memory)."""


def _message(field: str, reason: str, path: str | None) -> str:
    msg = f"{field}: {reason}" if field else reason
    return f"{path}: {msg}" if path else msg


def _copy(err: InputError, *, path: str | None = None, field: str | None = None) -> InputError:
    new_path = err.path if path is None else path
    new_field = err.field if field is None else field
    message = _message(new_field, err.reason, new_path)
    if isinstance(err, MissionSyntaxError):
        new: InputError = MissionSyntaxError(message, new_field, err.reason, new_path, err.column)
    else:
        new = type(err)(message, new_field, err.reason, new_path)
    return new

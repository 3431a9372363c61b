"""Located errors of the scenario language: ``FILE:LINE:COLUMN: reason``."""

from __future__ import annotations

from dataclasses import dataclass

from ..errors import FileError

__all__ = ["MAX_ERRORS", "ErrorLog", "Location", "ScenarioError", "ScenarioErrors"]

# A file is read to the end and every error found is reported, up to this many.
MAX_ERRORS = 20


@dataclass(frozen=True)
class Location:
    """A place in a scenario file: 1-based line and column (characters)."""

    path: str | None
    line: int
    column: int = 1

    def __str__(self) -> str:
        return f"{self.path or '<scenario>'}:{self.line}:{self.column}"


class ScenarioError(FileError):
    """A mistake in a scenario file (or in what it refers to: the map, a site
    that the robot cannot reach). ``str(e)`` is ``FILE:LINE:COLUMN: reason``;
    ``line`` and ``column`` are None when the error concerns the whole file
    (a missing ``start`` line, say). ``field`` names the scenario entry
    (``"site R2"``, ``"robot radius"``, ``"mission"``, ...)."""

    @classmethod
    def at(cls, where: Location | str | None, reason: str, field: str = "") -> ScenarioError:
        """The error at a location (or, given a path or None, for the whole file)."""
        if isinstance(where, Location):
            return cls(f"{where}: {reason}", field, reason, where.path, where.line, where.column)
        prefix = f"{where}: " if where else ""
        return cls(f"{prefix}{reason}", field, reason, where)

    @property
    def location(self) -> Location | None:
        if self.line is None:
            return None
        return Location(self.path, self.line, self.column or 1)

    def with_path(self, path: str) -> ScenarioError:
        if self.line is None:
            return ScenarioError.at(path, self.reason, self.field)
        return ScenarioError.at(
            Location(path, self.line, self.column or 1), self.reason, self.field
        )

    def with_field(self, field: str) -> ScenarioError:
        return ScenarioError.at(self.location or self.path, self.reason, field)


class ScenarioErrors(ScenarioError):
    """Several mistakes in one scenario file, found in one reading (up to a
    limit). ``errors`` lists them in file order; the attributes (``line``,
    ``column``, ``field``, ``reason``) are the first one's, and ``str(e)`` is
    one ``FILE:LINE:COLUMN: reason`` line per error."""

    def __init__(self, errors: list[ScenarioError], more: int = 0) -> None:
        first = errors[0]
        lines = [str(x) for x in errors]
        if more:
            lines.append(f"... and {more} more error{'s' if more > 1 else ''} (fix these first)")
        super().__init__(
            "\n".join(lines), first.field, first.reason, first.path, first.line, first.column
        )
        self.errors = list(errors)
        self.more = more

    def __reduce__(self):
        return (type(self), (self.errors, self.more))


class ErrorLog:
    """The errors found in one reading of a scenario file, in the order they
    are found: the first :data:`MAX_ERRORS` are kept, the others counted."""

    def __init__(self) -> None:
        self.errors: list[ScenarioError] = []
        self.more = 0  # errors found beyond MAX_ERRORS

    def record(self, e: ScenarioError) -> None:
        if isinstance(e, ScenarioErrors):
            for x in e.errors:
                self.record(x)
            self.more += e.more
            return
        if len(self.errors) >= MAX_ERRORS:
            self.more += 1
        else:
            self.errors.append(e)

    def raise_if_any(self) -> None:
        """Raises the errors, in file order: the one error, or all as one
        :class:`ScenarioErrors`."""
        if not self.errors:
            return
        self.errors.sort(key=lambda x: (x.line is not None, x.line or 0, x.column or 0))
        if len(self.errors) == 1 and not self.more:
            raise self.errors[0]
        raise ScenarioErrors(self.errors, self.more)

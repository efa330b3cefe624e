"""Exceptions and warnings raised by satdyn.

Every error caused by user input derives from :class:`SatdynError` and from the
builtin exception that best describes it, so ``except ValueError`` keeps working
for callers who do not know satdyn.
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path
from typing import Any

__all__ = [
    "SatdynError",
    "SatdynWarning",
    "Problem",
    "DescriptionError",
    "MFileError",
    "ModelError",
    "RunInterrupted",
    "SubfileError",
    "FEError",
    "SettingError",
]


class SatdynError(Exception):
    """Base class of every satdyn error."""


class SatdynWarning(UserWarning):
    """Base class of every satdyn warning."""


@dataclass(frozen=True)
class Problem:
    """One problem found in a spacecraft description.

    Attributes
    ----------
    path:
        Field path inside the description, e.g. ``appendages[2].body.mass`` or,
        for an SDT data file, ``SA{3}.m``.
    message:
        What is wrong, e.g. ``must be > 0``.
    value:
        The offending value, or ``None`` when there is none to show.
    source:
        File the problem comes from (may differ from the top file for sub-files).
    line, column:
        Position in ``source`` (1-based) when known.
    """

    path: str
    message: str
    value: Any = None
    source: str | None = None
    line: int | None = None
    column: int | None = None

    def __str__(self) -> str:
        where = ""
        if self.source:
            where = self.source
            if self.line is not None:
                where += f":{self.line}"
                if self.column is not None:
                    where += f":{self.column}"
            where += ": "
        text = f"{where}{self.path}: {self.message}" if self.path else f"{where}{self.message}"
        if self.value is not None:
            text += f"; got {_short_repr(self.value)}"
        return text


def _short_repr(value: Any, limit: int = 80) -> str:
    text = repr(value)
    return text if len(text) <= limit else text[: limit - 3] + "..."


class DescriptionError(SatdynError, ValueError):
    """A spacecraft description is invalid.

    Carries every problem found, one per line in ``str(err)``.

    Attributes
    ----------
    problems:
        The list of :class:`Problem`.
    source:
        The file that was being read, or ``None`` for a description built in Python.
    """

    def __init__(self, problems: list[Problem], source: str | Path | None = None):
        self.problems = list(problems)
        self.source = None if source is None else str(source)
        super().__init__(self._format())

    def __reduce__(self):  # pickles (e.g. from a Dask worker) with its problems, not its message
        return type(self), (self.problems, self.source)

    def _format(self) -> str:
        lines = []
        for p in self.problems:
            if p.source is None and self.source is not None:
                p = Problem(p.path, p.message, p.value, self.source, p.line, p.column)
            lines.append(str(p))
        count = len(self.problems)
        head = f"{count} problem{'s' if count != 1 else ''} in the spacecraft description"
        return head + ":\n" + "\n".join(f"  {line}" for line in lines)


class MFileError(SatdynError, ValueError):
    """An SDT MATLAB data file cannot be read: syntax outside the supported
    subset, a runtime error while interpreting it, or a resource limit hit.

    Attributes
    ----------
    source, line, column:
        Where the problem is (1-based line and column).
    construct:
        Name of the offending construct when relevant (e.g. ``while``).
    """

    def __init__(
        self,
        message: str,
        source: str | Path | None = None,
        line: int | None = None,
        column: int | None = None,
        construct: str | None = None,
    ):
        self.message = message
        self.source = None if source is None else str(source)
        self.line = line
        self.column = column
        self.construct = construct
        where = self.source or "<string>"
        if line is not None:
            where += f":{line}"
            if column is not None:
                where += f":{column}"
        super().__init__(f"{where}: {message}")


class ModelError(SatdynError, ValueError):
    """A model cannot be built or transformed as asked (for instance a
    singular mass matrix seen from a joint, or an unknown reference point)."""


class RunInterrupted(KeyboardInterrupt):
    """A long computation stopped by Ctrl-C, with what it had finished.

    A :class:`KeyboardInterrupt`, so that a caller that does not know it stops as
    before. ``partial`` is the result of the work finished (for a Monte Carlo run,
    a :class:`~satdyn.uncertain.montecarlo.MonteCarloResult` of the first
    complete chunks, which a later run can resume), or None if nothing was.
    """

    def __init__(self, message: str, partial: Any = None):
        super().__init__(message)
        self.partial = partial
class SubfileError(SatdynError, ValueError):
    """A sub-file named by a description cannot be read: outside the folder tree
    the description may read from, missing, or not a regular file.

    The readers report it as a problem of the field that names the file
    (:func:`satdyn.description.files.resolve_subfile`).
    """
class FEError(SatdynError, ValueError):
    """Finite-element results cannot give modal data: a file that is not a SOL 103
    result, a missing table, a model not clamped at its interface, modal data whose
    residual mass is not positive definite.

    The message reads ``<file>: <table>: <what is wrong>``.

    Attributes
    ----------
    message:
        What is wrong (and, for a missing table, the case-control line that writes it).
    source:
        The file, or ``None`` for a built-in model.
    table:
        The table of the results concerned (e.g. ``REAL EIGENVALUES``), or ``None``.
    line:
        1-based line of the file, when known.
    """

    def __init__(self, message: str, source: str | Path | None = None, table: str | None = None,
                 line: int | None = None):
        self.message = message
        self.source = None if source is None else str(source)
        self.table = table
        self.line = line
        where = self.source or ""
        if where and line is not None:
            where += f":{line}"
        parts = [p for p in (where, table) if p]
        super().__init__(": ".join([*parts, message]))

    def __reduce__(self):
        return type(self), (self.message, self.source, self.table, self.line)


class SettingError(SatdynError, ValueError):
    """An environment variable read by satdyn has an invalid value (e.g. ``SATDYN_BLAS_THREADS``)."""

"""The workspace a script leaves: its variables, and where each variable path was last assigned.

For every variable path assigned (``("SA", 2, "m")`` for ``SA{2}.m``), the
workspace records the position of the statement that last assigned it, so
that readers can point back into the file. Assigning a path forgets what was
recorded below it (``SA{1} = s`` replaces ``SA{1}.m``); assigning an element
with ``()`` counts for the whole array (``MB.I(1,1)`` records ``("MB", "I")``).
"""

from __future__ import annotations

from dataclasses import dataclass

from .values import Value

__all__ = ["Position", "Workspace", "PathKey"]

PathKey = tuple  # e.g. ("SA", 2, "m"): names for fields, 1-based ints for cells


@dataclass(frozen=True)
class Position:
    """A 1-based line and column in ``source``."""

    source: str
    line: int
    column: int


class _Record:
    __slots__ = ("position", "children")

    def __init__(self):
        self.position: Position | None = None
        self.children: dict = {}


class Workspace:
    """Variables left by a script, and where each variable path was last assigned.

    Attributes
    ----------
    source:
        The file the script came from.
    variables:
        Variable name to value (see :mod:`.values`).
    """

    def __init__(self, source: str):
        self.source = source
        self.variables: dict[str, Value] = {}
        self._records = _Record()

    def record(self, path: PathKey, position: Position) -> None:
        """Note that ``path`` was assigned at ``position`` (forgetting paths below it)."""
        node = self._records
        for key in path:
            node = node.children.setdefault(key, _Record())
        node.position = position
        node.children = {}

    def forget(self, name: str) -> None:
        """Remove the variable ``name`` and what was recorded of it (``clear name``)."""
        self.variables.pop(name, None)
        self._records.children.pop(name, None)

    def position(self, path: PathKey) -> Position | None:
        """Where ``path`` got its value: the record of its longest recorded prefix.

        Examples
        --------
        >>> from satdyn.legacy.mlang import run_source
        >>> ws = run_source("MB.I = eye(3); MB.I(1,2) = 5;", "x.m")
        >>> ws.position(("MB", "I"))
        Position(source='x.m', line=1, column=16)
        """
        node, found = self._records, None
        for key in path:
            node = node.children.get(key)
            if node is None:
                break
            found = node.position or found
        return found

    def first_position(self, path: PathKey) -> Position | None:
        """The earliest statement that assigned ``path`` or anything below it."""
        node = self._records
        for key in path:
            node = node.children.get(key)
            if node is None:
                return self.position(path)
        best, stack = None, [node]
        while stack:
            n = stack.pop()
            if n.position is not None and (best is None or (n.position.line, n.position.column)
                                           < (best.line, best.column)):
                best = n.position
            stack.extend(n.children.values())
        return best or self.position(path)

"""The description path of each body of a flattened tree, built when read."""

from __future__ import annotations

from collections.abc import Sequence

__all__ = ["Locations"]


class Locations(Sequence):
    """The description path of each body's appendage, built when read.

    ``loc[b]`` is ``("appendages", 0, "body", "appendages", 1)`` for the second appendage of the
    first appendage's body, ``()`` for the hub: a tuple as long as the body is deep, so that
    storing them all would make flattening a chain of N bodies cost N^2.
    """

    def __init__(self, parent: tuple[int, ...], index: tuple) -> None:
        self._parent = parent
        self._index = index
        self._built: dict[int, tuple] = {0: ()}

    def __len__(self) -> int:
        return len(self._parent)

    def __getitem__(self, b):
        if isinstance(b, slice):
            return tuple(self[k] for k in range(*b.indices(len(self))))
        b = range(len(self))[b]
        todo = []
        while b not in self._built:  # up to the first ancestor already built, then down
            todo.append(b)
            b = self._parent[b]
        for c in reversed(todo):
            p = self._parent[c]
            self._built[c] = (*self._built[p], "body", "appendages", self._index[c]) if p > 0 \
                else ("appendages", self._index[c])
        return self._built[todo[0] if todo else b]

    def __eq__(self, other) -> bool:
        return tuple(self) == tuple(other) if isinstance(other, Sequence) else NotImplemented

    def __hash__(self) -> int:
        return hash((self._parent, self._index))

    def __repr__(self) -> str:
        return f"Locations({tuple(self)!r})"

"""Block structures of Delta for the structured singular value.

A structure is a list of blocks, each one of

* ``("real", r)``: a repeated real scalar ``delta I_r``, delta in [-1, 1];
* ``("complex", r)``: a repeated complex scalar ``delta I_r``, ``|delta| <= 1``;
* ``("full", (p, q))`` or ``("full", n)``: a full complex p x q block
  (n x n), ``||Delta_i|| <= 1`` (largest singular value).

Delta is block-diagonal, ``Delta = diag(Delta_1, ..., Delta_m)``, and
``w = Delta z`` with ``z = M w``: a block that is p x q takes q entries of z
and gives p entries of w, so M has ``sum q_i`` rows and ``sum p_i`` columns.

MATLAB's block lists (``mussv``) are accepted too, one row per block:
``[-r 0]`` a repeated real scalar, ``[r 0]`` a repeated complex scalar,
``[p q]`` a full p x q complex block (``[1 1]`` a complex scalar).

Internally each full block is padded to a square one (zero rows and columns of
M), which changes neither mu nor the perturbations; :class:`Structure` keeps
both views.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np

from ..errors import ModelError

__all__ = ["Block", "Structure", "structure"]

KINDS = ("real", "complex", "full")


@dataclass(frozen=True)
class Block:
    """One block of Delta.

    Attributes
    ----------
    kind : {"real", "complex", "full"}
    rows, cols : int
        Delta_i is rows x cols (rows = cols = r for repeated scalars).
    """

    kind: str
    rows: int
    cols: int

    @property
    def size(self) -> int:
        """Side of the square (padded) block."""
        return max(self.rows, self.cols)

    def describe(self) -> str:
        if self.kind == "full":
            return f"full {self.rows}x{self.cols} complex"
        return f"{self.kind} scalar x{self.rows}"


@dataclass(frozen=True)
class Structure:
    """A block structure and the padding that makes every block square."""

    blocks: tuple[Block, ...]

    @property
    def shape_of_m(self) -> tuple[int, int]:
        """Shape of M: (sum of the blocks' columns, sum of their rows)."""
        return sum(b.cols for b in self.blocks), sum(b.rows for b in self.blocks)

    @property
    def size(self) -> int:
        return sum(b.size for b in self.blocks)

    def slices(self) -> list[slice]:
        out, start = [], 0
        for b in self.blocks:
            out.append(slice(start, start + b.size))
            start += b.size
        return out

    def pad(self, m: np.ndarray) -> np.ndarray:
        """M with zero rows and columns so that every block is square."""
        rows, cols = self.shape_of_m
        if m.shape != (rows, cols):
            raise ModelError(f"the block structure ({', '.join(b.describe() for b in self.blocks)}) needs M of "
                             f"shape {rows}x{cols}; got M of shape {m.shape[0]}x{m.shape[1]}")
        n = self.size
        out = np.zeros((n, n), dtype=complex)
        out[np.ix_(self._pad_index(lambda b: b.cols), self._pad_index(lambda b: b.rows))] = m
        return out

    def _pad_index(self, length) -> np.ndarray:
        idx, start = [], 0
        for b in self.blocks:
            idx.append(np.arange(start, start + length(b)))
            start += b.size
        return np.concatenate(idx) if idx else np.zeros(0, int)

    def unpad_delta(self, delta: np.ndarray) -> np.ndarray:
        """The (sum rows) x (sum cols) Delta of a padded one."""
        return delta[np.ix_(self._pad_index(lambda b: b.rows), self._pad_index(lambda b: b.cols))]

    def pad_delta(self, delta: np.ndarray) -> np.ndarray:
        n = self.size
        out = np.zeros((n, n), dtype=complex)
        out[np.ix_(self._pad_index(lambda b: b.rows), self._pad_index(lambda b: b.cols))] = delta
        return out

    def describe(self) -> str:
        return ", ".join(b.describe() for b in self.blocks)


def structure(blocks) -> Structure:
    """A :class:`Structure` from a list of blocks or a MATLAB block list (see the module)."""
    if isinstance(blocks, Structure):
        return blocks
    if isinstance(blocks, np.ndarray) or (isinstance(blocks, Sequence) and blocks and all(
            isinstance(row, (Sequence, np.ndarray)) and len(row) == 2 and not isinstance(row[0], str)
            for row in blocks)):
        return _matlab(np.asarray(blocks))
    out = []
    for k, item in enumerate(blocks):
        if isinstance(item, Block):
            out.append(item)
            continue
        try:
            kind, size = item
        except (TypeError, ValueError):
            raise ModelError(f"blocks[{k}]: expected (kind, size) with kind in {KINDS}; got {item!r}") from None
        if kind not in KINDS:
            raise ModelError(f"blocks[{k}]: unknown kind {kind!r} (expected one of {', '.join(KINDS)}); "
                             f"got {item!r}")
        if kind == "full" and not np.isscalar(size):
            p, q = (int(x) for x in size)
        else:
            if kind != "full" and not np.isscalar(size):
                raise ModelError(f"blocks[{k}]: a {kind} scalar block takes one repetition count; got {item!r}")
            p = q = int(size)
        if p < 1 or q < 1:
            raise ModelError(f"blocks[{k}]: sizes must be >= 1; got {item!r}")
        out.append(Block(kind, p, q))
    if not out:
        raise ModelError("the block structure is empty")
    return Structure(tuple(out))


def _matlab(rows: np.ndarray) -> Structure:
    if rows.ndim != 2 or rows.shape[1] != 2 or not np.all(rows == np.round(rows)):
        raise ModelError(f"a MATLAB block list has one row [a b] of integers per block; got {rows.tolist()}")
    out = []
    for k, (a, b) in enumerate(rows.astype(int)):
        if b == 0 and a < 0:
            out.append(Block("real", -a, -a))
        elif b == 0 and a > 0:
            out.append(Block("complex", a, a))
        elif a > 0 and b > 0:
            out.append(Block("complex", 1, 1) if a == b == 1 else Block("full", a, b))
        else:
            raise ModelError(f"blocks[{k}]: [{a} {b}] is no MATLAB block ([-r 0] real, [r 0] complex, "
                             f"[p q] full)")
    return Structure(tuple(out))

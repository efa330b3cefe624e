"""Global variables shared by the files of one read, and their values from the caller.

MATLAB's ``global angles`` binds the name ``angles`` of the running script to one
value shared by every script that declares it; a global that nobody has set yet is
``[]``.  SDT's ``main`` runs a data file and then its sub-files, so a sub-file that
declares ``global config`` sees the value its caller left (the guide's
SpaceRoboticArm and Segment files rely on it), and the caller of ``main`` can set
the value first (``global angles; angles = [10;20;-5;-25]; main('FOUR_CMGs')``).

:class:`Globals` holds these values for one read: the caller's, converted to MATLAB
values by :func:`to_value`, and what the files assign.
"""

from __future__ import annotations

import hashlib
import re
from collections.abc import Mapping
from typing import Any

import numpy as np

from .lexer import KEYWORDS
from .values import Cell, Char, Struct, UMat, Value

__all__ = ["Globals", "to_value", "value_key"]

_NAME = re.compile(r"[A-Za-z][A-Za-z0-9_]{0,62}\Z")
_MAX_CALLER_ELEMENTS = 1_000_000


def to_value(value: Any, name: str = "value") -> Value:
    """The MATLAB value of a Python value given by a caller.

    Numbers and booleans become 1x1 doubles (logicals); a flat list, tuple or 1-D
    array is a row vector (MATLAB's ``[10, 20, -5, -25]``); nested lists and 2-D
    arrays are matrices given by rows (``[[10], [20]]`` is a column); a ``str``
    is a char row.  MATLAB values (:class:`~.values.Char`, 2-D arrays) pass
    unchanged.

    Raises
    ------
    ValueError
        For anything else (complex numbers, ragged lists, dicts, more than 2-D).

    Examples
    --------
    >>> to_value([10, 20, -5, -25]).shape, to_value([[0], [0]]).shape, to_value(3).tolist()
    ((1, 4), (2, 1), [[3.0]])
    """
    if isinstance(value, (Char, Cell, Struct, UMat)):
        return value
    if isinstance(value, str):
        return Char.from_text(value)
    if isinstance(value, (bool, np.bool_)):
        return np.array([[bool(value)]])
    if isinstance(value, (int, float, np.integer, np.floating)):
        return np.array([[float(value)]])
    try:
        array = np.asarray(value)
    except Exception as err:  # ragged nested lists
        raise ValueError(f"global {name}: cannot be converted to a MATLAB matrix ({err})") from None
    if array.dtype == object or array.dtype.kind not in "biuf":
        raise ValueError(f"global {name}: must be a number, a string, or a list or array of "
                         f"real numbers; got {type(value).__name__}")
    if array.ndim > 2:
        raise ValueError(f"global {name}: arrays of more than 2 dimensions are not supported")
    if array.size > _MAX_CALLER_ELEMENTS:
        raise ValueError(f"global {name}: more than {_MAX_CALLER_ELEMENTS} elements")
    if array.ndim == 0:
        array = array.reshape(1, 1)
    elif array.ndim == 1:
        array = array.reshape(1, -1) if array.size else np.zeros((0, 0))
    if array.dtype.kind == "b":
        return array.astype(bool).copy()
    return array.astype(float).copy()


def value_key(value: Value, memo: dict | None = None) -> bytes:
    """An exact fingerprint of a value (for the cache of sub-files): a BLAKE2 digest.

    Each distinct object is hashed once (``memo``, by identity), so a cell holding the
    same large array a million times costs one pass over the array, not a million.
    """
    memo = {} if memo is None else memo
    found = memo.get(id(value))
    if found is not None:
        return found[1]
    h = hashlib.blake2b(digest_size=20)
    if isinstance(value, np.ndarray):
        h.update(b"a" + value.dtype.str.encode() + repr(value.shape).encode())
        h.update(np.ascontiguousarray(value).tobytes())
    elif isinstance(value, Char):
        h.update(b"c" + repr(value.codes.shape).encode())
        h.update(np.ascontiguousarray(value.codes).tobytes())
    elif isinstance(value, Cell):
        h.update(b"{" + repr(value.items.shape).encode())
        for v in value.items.ravel(order="F"):
            h.update(b"-" if v is None else value_key(v, memo))
    elif isinstance(value, UMat):  # floats and UReal, both with an exact repr
        h.update(b"u" + repr(value.items.shape).encode())
        for v in value.items.ravel(order="F"):
            h.update(repr(v).encode() + b";")
    else:
        h.update(b"s")
        for k, v in value.fields.items():
            h.update(k.encode() + b"=" + value_key(v, memo))
    digest = h.digest()
    memo[id(value)] = (value, digest)  # the value is kept so that its id stays unique
    return digest


class Globals:
    """The global variables of one read.

    Parameters
    ----------
    values:
        Name to value, as the caller gives them (see :func:`to_value`).

    Attributes
    ----------
    values:
        The current value of every global set so far (by the caller or a file).
    given:
        The names the caller gave.
    declared:
        Every name a file declared with ``global``, with the first file that did.

    Examples
    --------
    >>> g = Globals({"angles": [10, 20, -5, -25]})
    >>> g.get("angles").tolist(), g.get("config").shape
    ([[10.0, 20.0, -5.0, -25.0]], (0, 0))
    """

    def __init__(self, values: Mapping[str, Any] | None = None):
        self.values: dict[str, Value] = {}
        for name, value in dict(values or {}).items():
            if not isinstance(name, str) or not _NAME.match(name) or name in KEYWORDS:
                raise ValueError(f"global variable name {name!r} is not a valid MATLAB name")
            self.values[name] = to_value(value, name)
        self.given = frozenset(self.values)
        self.declared: dict[str, str] = {}

    def declare(self, name: str, source: str) -> None:
        """Note that ``source`` declared ``name`` global."""
        self.declared.setdefault(name, source)

    def get(self, name: str) -> Value:
        """The value of ``name`` (``[]`` when nobody set it, as in MATLAB)."""
        return self.values.get(name, np.zeros((0, 0)))

    def set(self, name: str, value: Value) -> None:
        """Give ``name`` a new value."""
        self.values[name] = value

    def key(self) -> tuple:
        """A fingerprint of every value: a sub-file runs again when it differs."""
        memo: dict = {}
        return tuple(sorted((k, value_key(v, memo)) for k, v in self.values.items()))

    def snapshot(self) -> dict[str, Value]:
        """The current values (values are immutable, a shallow copy suffices)."""
        return dict(self.values)

    def restore(self, values: dict[str, Value]) -> None:
        """Set every value back to ``values``."""
        self.values = dict(values)

    def undeclared(self) -> list[str]:
        """The caller's names that no file declared, sorted."""
        return sorted(n for n in self.given if n not in self.declared)


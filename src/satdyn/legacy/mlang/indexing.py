"""MATLAB indexing on 2-D arrays: reading ``A(i)``, ``A(i,j)`` and assigning with growth.

Indices are 1-based, column-major for a single (linear) index, and may be
positive integers, logical masks or ``:``.  Assigning past the end grows the
array, filling with zeros (``None`` for cells), as MATLAB does: a linear index
grows an empty array or a row into a row, a column into a column; two indices
grow both dimensions.  The size of the grown array is checked against the
element limit before it is allocated.

The functions work on plain ``numpy`` arrays of any dtype; the interpreter
unwraps and rewraps :class:`~.values.Char` and :class:`~.values.Cell`.
"""

from __future__ import annotations

import numpy as np

from .limits import Budget, EvalError
from .values import Char, describe, type_name

__all__ = ["COLON", "read", "write", "end_value"]


class _Colon:
    def __repr__(self) -> str:
        return ":"


#: A bare ``:`` index.
COLON = _Colon()

_MAX_INDEX = 2**53


def _positions(arg: object, extent: int) -> np.ndarray:
    """0-based positions selected by one index argument along an extent."""
    if arg is COLON:
        return np.arange(extent)
    if isinstance(arg, Char) or not isinstance(arg, np.ndarray):
        raise EvalError(
            f"an index must be numeric or logical; got {type_name(arg)} {describe(arg)}",
            "index",
        )
    flat = arg.ravel(order="F")
    if arg.dtype == bool:
        return np.flatnonzero(flat)
    with np.errstate(invalid="ignore"):
        bad = ~np.isfinite(flat) | (flat < 1) | (flat != np.floor(flat)) | (flat > _MAX_INDEX)
    if bad.any():
        value = flat[np.argmax(bad)]
        raise EvalError(
            f"an index must be a positive integer; got {describe(np.array([[value]]))}",
            "index",
        )
    return flat.astype(np.int64) - 1


def _index_shape(arg: object, count: int) -> tuple[int, int]:
    if arg is COLON:
        return (count, 1)
    if arg.dtype == bool:
        return (1, count) if arg.shape[0] == 1 else (count, 1)
    return arg.shape


def _is_vector(shape: tuple[int, int]) -> bool:
    return (shape[0] == 1) != (shape[1] == 1)


def _trailing_ones(args: list) -> None:
    for arg in args:
        if arg is COLON:
            continue
        pos = _positions(arg, 1)
        if pos.size != 1 or pos[0] != 0:
            raise EvalError("arrays with more than 2 dimensions are not supported", "index")


def end_value(shape: tuple[int, int], k: int, n: int) -> int:
    """Value of ``end`` as index ``k`` (0-based) of ``n`` into an array of ``shape``."""
    if n == 1:
        return shape[0] * shape[1]
    if k == 0:
        return shape[0]
    if k == 1:
        return shape[1]
    return 1


def read(arr: np.ndarray, args: list, budget: Budget | None = None) -> np.ndarray:
    """``arr(args{:})``.

    Parameters
    ----------
    arr:
        A 2-D array (of any dtype).
    args:
        Index values: arrays or :data:`COLON`.
    budget:
        Charged with the elements read, and checked against the element limit
        before the result is allocated (``a(r, r)`` with ``r`` 30,000 ones would
        be 9e8 elements).

    Returns
    -------
    numpy.ndarray
        The selected elements, shaped as MATLAB shapes them.

    Examples
    --------
    >>> import numpy as np
    >>> read(np.array([[1., 2., 3.]]), [np.array([[3.0, 1.0]])])
    array([[3., 1.]])
    """
    n = len(args)
    if n == 0:
        return arr
    if n == 1:
        size = arr.size
        pos = _positions(args[0], size)
        if pos.size and pos.max() >= size:
            raise EvalError(
                f"index {pos.max() + 1} is out of range: the array has {size} "
                f"element{'s' if size != 1 else ''} ({arr.shape[0]}x{arr.shape[1]})",
                "index",
            )
        if budget is not None:
            budget.charge(pos.size, "index")
        values = arr.ravel(order="F")[pos]
        shape = _index_shape(args[0], pos.size)
        if args[0] is COLON:
            return values.reshape((pos.size, 1), order="F")  # A(:) is always a column
        if _is_vector(arr.shape) and (shape[0] == 1 or shape[1] == 1):
            shape = (1, pos.size) if arr.shape[0] == 1 else (pos.size, 1)
        return values.reshape(shape, order="F")
    _trailing_ones(args[2:])
    rows = _positions(args[0], arr.shape[0])
    cols = _positions(args[1], arr.shape[1])
    for pos, extent, which in ((rows, arr.shape[0], "row"), (cols, arr.shape[1], "column")):
        if pos.size and pos.max() >= extent:
            raise EvalError(
                f"{which} index {pos.max() + 1} is out of range: the array is "
                f"{arr.shape[0]}x{arr.shape[1]}",
                "index",
            )
    if budget is not None:
        budget.check_elements(rows.size * cols.size, "index")
        budget.charge(rows.size * cols.size, "index")
    return arr[np.ix_(rows, cols)]


def _grown(arr: np.ndarray, shape: tuple[int, int], budget: Budget, what: str) -> np.ndarray:
    budget.check_elements(shape[0] * shape[1], what)
    budget.charge(shape[0] * shape[1], what)
    if shape == arr.shape:
        return arr.copy()
    if arr.dtype == object:
        new = np.empty(shape, dtype=object)
    else:
        new = np.zeros(shape, dtype=arr.dtype)
    new[: arr.shape[0], : arr.shape[1]] = arr
    return new


def write(
    arr: np.ndarray, args: list, values: np.ndarray, budget: Budget, what: str
) -> tuple[np.ndarray, np.ndarray]:
    """``arr(args{:}) = values``, growing ``arr`` when an index is past its end.

    Parameters
    ----------
    arr:
        The 2-D array assigned into (not modified).
    args:
        Index values: arrays or :data:`COLON`.
    values:
        One value (spread over every position) or exactly one per position.
    budget:
        Checked before growing or copying.
    what:
        Name of the target, for error messages.

    Returns
    -------
    tuple of numpy.ndarray
        The new array, and the 0-based linear positions assigned in it.

    Examples
    --------
    >>> import numpy as np
    >>> from satdyn.legacy.mlang.limits import Budget, Limits
    >>> new, _ = write(np.zeros((0, 0)), [np.array([[2.0]]), np.array([[3.0]])],
    ...                np.array([[1.0]]), Budget(Limits()), "x")
    >>> new
    array([[0., 0., 0.],
           [0., 0., 1.]])
    """
    n = len(args)
    if n == 0:
        raise EvalError(f"{what}() = ...: an index is needed", "index")
    if n == 1:
        pos = _positions(args[0], arr.size)
        need = int(pos.max()) + 1 if pos.size else 0
        shape = arr.shape
        if need > arr.size:
            if arr.size == 0 or shape[0] == 1:
                shape = (1, need)
            elif shape[1] == 1:
                shape = (need, 1)
            else:
                raise EvalError(
                    f"{what}({need}) = ...: a {shape[0]}x{shape[1]} matrix cannot grow with a "
                    "single index; use two indices (row, column)",
                    "index",
                )
        _check_count(values, pos.size, what)
        new = _grown(arr, shape, budget, what)
        rows, cols = np.unravel_index(pos, new.shape, order="F")
        new[rows, cols] = _spread(values, pos.size)
        return new, pos
    _trailing_ones(args[2:])
    rows = _assign_positions(args[0], arr.shape[0], values.shape[0] if values.size > 1 else 1)
    cols = _assign_positions(args[1], arr.shape[1], values.shape[1] if values.size > 1 else 1)
    shape = (
        max(arr.shape[0], int(rows.max()) + 1 if rows.size else 0),
        max(arr.shape[1], int(cols.max()) + 1 if cols.size else 0),
    )
    count = rows.size * cols.size
    budget.check_elements(count, what)  # repeated indices: more positions than elements
    budget.charge(count, what)
    _check_count(values, count, what)
    new = _grown(arr, shape, budget, what)
    if count:
        block = _spread(values, count).reshape((rows.size, cols.size), order="F")
        new[np.ix_(rows, cols)] = block
    grid_r, grid_c = np.meshgrid(rows, cols, indexing="ij")
    pos = np.ravel_multi_index((grid_r.ravel(order="F"), grid_c.ravel(order="F")), new.shape,
                               order="F")
    return new, pos


def _assign_positions(arg: object, extent: int, rhs_extent: int) -> np.ndarray:
    if arg is COLON and extent == 0:
        return np.arange(rhs_extent)  # x(:,1) = [1;2;3] on an empty x
    return _positions(arg, extent)


def _check_count(values: np.ndarray, count: int, what: str) -> None:
    if values.size != 1 and values.size != count:
        raise EvalError(
            f"{what}(...) = ...: {count} position{'s' if count != 1 else ''} but "
            f"{values.size} values ({values.shape[0]}x{values.shape[1]})",
            "index",
        )


def _spread(values: np.ndarray, count: int) -> np.ndarray:
    flat = values.ravel(order="F")
    if flat.size == 1 and count != 1:
        if flat.dtype == object:
            out = np.empty(count, dtype=object)
            for k in range(count):  # element by element: items may be arrays
                out[k] = flat[0]
            return out
        return np.full(count, flat[0], dtype=flat.dtype)
    return flat

"""The functions and constants a data file may call.

Only pure functions of their arguments: nothing here can read a file, print,
run code from a string or depend on the clock.  Functions that do such things
(``eval``, ``load``, ``system``...) are listed in :data:`REFUSED` so that
calling them gives a precise "not supported" error instead of "undefined".
The functions that print or look at the workspace (``disp``, ``fprintf``,
``warning``, ``error``, ``exist``) belong to the interpreter, which collects what
they print.
Every size given to a constructor is checked against the element limit
before allocating.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Callable

import numpy as np

from .limits import Budget, EvalError
from .printing import num2str as _num2str_rows
from .printing import sprintf as _sprintf
from .uncertain import ureal as _ureal
from .values import (
    Cell, Char, Struct, UMat, Value, as_text, describe, numel, scalar, shape_of, to_numeric,
)

__all__ = ["Builtin", "BUILTINS", "REFUSED"]


@dataclass(frozen=True)
class Builtin:
    """A callable function: ``fn(args, nargout, budget)`` returns a list of values."""

    name: str
    fn: Callable[[list[Value], int, Budget], list[Value]]
    min_args: int
    max_args: int
    max_out: int = 1


BUILTINS: dict[str, Builtin] = {}

_NO_IO = "is not allowed in a data file (data files may only compute values)"
#: Functions refused by name, with the reason.
REFUSED: dict[str, str] = {
    **{n: _NO_IO for n in (
        "eval evalc evalin feval assignin builtin run load save importdata fopen fclose "
        "fread fwrite fgetl fgets fscanf textscan dlmread csvread xlsread readtable readmatrix "
        "system unix dos input keyboard which what cd addpath rmpath path genpath pwd "
        "dir ls delete mkdir rmdir copyfile movefile getenv setenv figure "
        "plot hold tic toc pause exit quit str2func func2str inline py java javaObject "
        "javaMethod urlread urlwrite webread websave web rand randn randi rng"
    ).split()},
    "display": "is not supported; use disp",
}


def builtin(name: str, min_args: int = 1, max_args: int | None = None, max_out: int = 1):
    """Register ``fn`` as the function ``name`` (decorator)."""

    def register(fn):
        for alias in name.split():
            most = min_args if max_args is None else max_args
            BUILTINS[alias] = Builtin(alias, fn, min_args, most, max_out)
        return fn

    return register


# -- argument helpers ----------------------------------------------------------------
def _real(v: Value, name: str) -> np.ndarray:
    a = to_numeric(v, f"{name}()")
    return a.astype(float) if a.dtype == bool else a


def _scalar(v: Value, name: str, what: str = "argument") -> float:
    a = _real(v, name)
    if a.size != 1:
        raise EvalError(f"{name}(): the {what} must be a scalar; got {describe(v)}", name)
    return float(a[0, 0])


def _count(v: float, name: str) -> int:
    if math.isnan(v) or math.isinf(v) or v != math.floor(v):
        raise EvalError(f"{name}(): a size must be an integer; got {describe(scalar(v))}", name)
    return max(int(v), 0)  # MATLAB treats a negative size as 0


def _dims(args: list[Value], name: str, budget: Budget) -> tuple[int, int]:
    if not args:
        return (1, 1)
    if len(args) == 1:
        a = _real(args[0], name)
        if a.size == 1:
            n = _count(float(a[0, 0]), name)
            dims = (n, n)
        elif a.size >= 2 and min(a.shape) == 1:
            sizes = [_count(float(x), name) for x in a.ravel()]
            if any(s != 1 for s in sizes[2:]):
                raise EvalError(f"{name}(): arrays of more than 2 dimensions are not supported",
                                name)
            dims = (sizes[0], sizes[1])
        else:
            raise EvalError(
                f"{name}(): the size must be a scalar or a vector; got {describe(args[0])}", name
            )
    else:
        sizes = [_count(_scalar(a, name, "size"), name) for a in args]
        if any(s != 1 for s in sizes[2:]):
            raise EvalError(f"{name}(): arrays of more than 2 dimensions are not supported", name)
        dims = (sizes[0], sizes[1])
    budget.check_elements(dims[0] * dims[1], f"{name}()")
    budget.charge(dims[0] * dims[1], f"{name}()")
    return dims


def _square(v: Value, name: str) -> np.ndarray:
    a = _real(v, name)
    if a.shape[0] != a.shape[1]:
        raise EvalError(f"{name}(): the matrix must be square; got {describe(v)}", name)
    return a


def _vector(v: Value, name: str) -> np.ndarray:
    a = _real(v, name)
    if a.size and min(a.shape) != 1:
        raise EvalError(f"{name}(): the argument must be a vector; got {describe(v)}", name)
    return a


# -- constants -------------------------------------------------------------------------
def _filled(value: float | bool):
    def fn(args, nargout, budget):
        dims = _dims(args, "constant", budget)
        return [np.full(dims, value, dtype=bool if isinstance(value, bool) else float)]

    return fn


BUILTINS["pi"] = Builtin("pi", lambda a, n, b: [scalar(math.pi)], 0, 0)
BUILTINS["eps"] = Builtin("eps", lambda a, n, b: [scalar(float(np.finfo(float).eps))], 0, 0)
for _name, _value in (("Inf", math.inf), ("inf", math.inf), ("NaN", math.nan), ("nan", math.nan),
                      ("true", True), ("false", False)):
    BUILTINS[_name] = Builtin(_name, _filled(_value), 0, 2)


def _logical(args, nargout, budget):
    v = args[0]
    if isinstance(v, np.ndarray) and v.dtype != object and not isinstance(v, Char):
        budget.charge(v.size, "logical()")
        if v.dtype == bool:
            return [v.copy()]
        if np.isnan(v).any():
            raise EvalError("logical(): NaN cannot be converted to a logical value", "logical")
        return [v != 0]
    raise EvalError(f"logical(): conversion to logical from {describe(v)} is not possible", "logical")


BUILTINS["logical"] = Builtin("logical", _logical, 1, 1)
BUILTINS["zeros"] = Builtin("zeros", lambda a, n, b: [np.zeros(_dims(a, "zeros", b))], 0, 3)
BUILTINS["ones"] = Builtin("ones", lambda a, n, b: [np.ones(_dims(a, "ones", b))], 0, 3)
BUILTINS["eye"] = Builtin("eye", lambda a, n, b: [np.eye(*_dims(a, "eye", b))], 0, 3)


# -- element-wise functions ----------------------------------------------------------------
def _round(x):
    return np.sign(x) * np.floor(np.abs(x) + 0.5)  # MATLAB rounds halves away from zero


def _trig_deg(fn, name):
    def f(x):
        r = np.remainder(x, 360.0)
        out = fn(np.deg2rad(r))
        exact = np.isfinite(r) & (np.remainder(r, 90.0) == 0)
        if exact.any():  # cosd(90) is exactly 0, as in MATLAB
            quarter = (r[exact] // 90).astype(int) % 4
            table = {"sind": [0.0, 1.0, 0.0, -1.0], "cosd": [1.0, 0.0, -1.0, 0.0],
                     "tand": [0.0, np.inf, -0.0, -np.inf]}[name]
            out[exact] = np.take(table, quarter)
        return out

    return f


_DOMAIN = {
    "sqrt": (lambda x: x < 0, "of a negative number"),
    "log": (lambda x: x < 0, "of a negative number"),
    "log10": (lambda x: x < 0, "of a negative number"),
    "log2": (lambda x: x < 0, "of a negative number"),
    "acos": (lambda x: np.abs(x) > 1, "of a number outside [-1, 1]"),
    "asin": (lambda x: np.abs(x) > 1, "of a number outside [-1, 1]"),
    "acosd": (lambda x: np.abs(x) > 1, "of a number outside [-1, 1]"),
    "asind": (lambda x: np.abs(x) > 1, "of a number outside [-1, 1]"),
}

_UNARY = {
    "cos": np.cos, "sin": np.sin, "tan": np.tan, "acos": np.arccos, "asin": np.arcsin,
    "atan": np.arctan, "sqrt": np.sqrt, "abs": np.abs, "exp": np.exp, "log": np.log,
    "log10": np.log10, "log2": np.log2, "floor": np.floor, "ceil": np.ceil, "round": _round,
    "fix": np.trunc, "sign": np.sign, "deg2rad": np.deg2rad, "rad2deg": np.rad2deg,
    "cosd": _trig_deg(np.cos, "cosd"), "sind": _trig_deg(np.sin, "sind"),
    "tand": _trig_deg(np.tan, "tand"),
    "acosd": lambda x: np.rad2deg(np.arccos(x)), "asind": lambda x: np.rad2deg(np.arcsin(x)),
    "atand": lambda x: np.rad2deg(np.arctan(x)),
}  # fmt: skip


def _unary(name, fn):
    def f(args, nargout, budget):
        x = _real(args[0], name)
        budget.charge(x.size, f"{name}()")
        if name in _DOMAIN:
            bad, what = _DOMAIN[name]
            with np.errstate(invalid="ignore"):
                if bad(x).any():
                    raise EvalError(f"{name}() {what} is complex, which is not supported", name)
        with np.errstate(all="ignore"):
            return [np.asarray(fn(x), dtype=float)]

    return f


for _name, _fn in _UNARY.items():
    BUILTINS[_name] = Builtin(_name, _unary(_name, _fn), 1, 1)


def _binary_elementwise(name, fn):
    def f(args, nargout, budget):
        a, b = _real(args[0], name), _real(args[1], name)
        try:
            shape = np.broadcast_shapes(a.shape, b.shape)
        except ValueError:
            raise EvalError(f"{name}(): sizes {describe(args[0])} and {describe(args[1])} "
                            "do not agree", name) from None
        budget.check_elements(shape[0] * shape[1], f"{name}()")
        budget.charge(shape[0] * shape[1], f"{name}()")
        with np.errstate(all="ignore"):
            return [fn(a, b)]

    return f


def _mod(a, b):
    return np.where(b == 0, a, a - np.floor(a / np.where(b == 0, 1, b)) * b)


def _rem(a, b):
    return a - np.trunc(a / b) * b


for _name, _fn in (("atan2", np.arctan2), ("mod", _mod), ("rem", _rem), ("hypot", np.hypot)):
    BUILTINS[_name] = Builtin(_name, _binary_elementwise(_name, _fn), 2, 2)


# -- matrices --------------------------------------------------------------------------------
@builtin("antisym")
def _antisym(args, nargout, budget):
    v = _real(args[0], "antisym")
    if v.size != 3:
        raise EvalError(f"antisym(): the argument must have 3 components; got {describe(args[0])}",
                        "antisym")
    x, y, z = v.ravel(order="F")
    return [np.array([[0.0, -z, y], [z, 0.0, -x], [-y, x, 0.0]])]


@builtin("diag", 1, 2)
def _diag(args, nargout, budget):
    a = _real(args[0], "diag")
    k = 0
    if len(args) > 1:
        offset = _scalar(args[1], "diag", "offset")
        k = int(math.copysign(_count(abs(offset), "diag"), offset))
    if a.size and min(a.shape) == 1:
        n = a.size + abs(k)
        budget.check_elements(n * n, "diag()")
        budget.charge(n * n, "diag()")
        return [np.diag(a.ravel(), k)]
    budget.charge(a.size, "diag()")
    return [np.diag(a, k).reshape(-1, 1).astype(float)]


@builtin("trace")
def _trace(args, nargout, budget):
    return [scalar(np.trace(_square(args[0], "trace")))]


def _inv(args, nargout, budget):
    a = _square(args[0], "inv")
    budget.charge(a.shape[0] ** 3, "inv()")
    if not np.isfinite(a).all():
        raise EvalError("inv(): the matrix contains Inf or NaN", "inv")
    try:
        return [np.linalg.inv(a) if a.size else a]
    except np.linalg.LinAlgError:
        raise EvalError("inv(): the matrix is singular", "inv") from None


def _det(args, nargout, budget):
    a = _square(args[0], "det")
    budget.charge(a.shape[0] ** 3, "det()")
    return [scalar(np.linalg.det(a) if a.size else 1.0)]


BUILTINS["inv"] = Builtin("inv", _inv, 1, 1)
BUILTINS["det"] = Builtin("det", _det, 1, 1)


@builtin("norm", 1, 2)
def _norm(args, nargout, budget):
    a = _real(args[0], "norm")
    p: float | str = 2.0
    if len(args) > 1:
        p = as_text(args[1], "norm") if isinstance(args[1], Char) else _scalar(args[1], "norm", "p")
    if p not in (1.0, 2.0, math.inf, -math.inf, "fro", "inf", "Inf"):
        if isinstance(p, str) or min(a.shape) != 1:
            raise EvalError(f"norm(): unsupported norm type {p!r}", "norm")
    if p in ("inf", "Inf"):
        p = math.inf
    budget.charge(a.size * (min(a.shape) if p == 2.0 else 1), "norm()")
    if a.size == 0:
        return [scalar(0.0)]
    if min(a.shape) == 1:
        return [scalar(np.linalg.norm(a.ravel(), 2 if p == "fro" else p))]
    return [scalar(np.linalg.norm(a, p))]


@builtin("cross", 2)
def _cross(args, nargout, budget):
    a, b = _real(args[0], "cross"), _real(args[1], "cross")
    if a.size != 3 or b.size != 3:
        raise EvalError("cross(): both vectors must have 3 components", "cross")
    return [np.cross(a.ravel(), b.ravel()).reshape(a.shape)]


@builtin("dot", 2)
def _dot(args, nargout, budget):
    a, b = _vector(args[0], "dot"), _vector(args[1], "dot")
    if a.size != b.size:
        raise EvalError("dot(): the vectors must have the same length", "dot")
    budget.charge(a.size, "dot()")
    return [scalar(float(np.dot(a.ravel(), b.ravel())))]


@builtin("transpose")
def _transpose(args, nargout, budget):
    a = args[0]
    if isinstance(a, Char):
        return [Char(a.codes.T)]
    if isinstance(a, (Cell, UMat)):
        return [type(a)(a.items.T)]
    return [to_numeric(a, "transpose()").T]


@builtin("reshape", 2, 3)
def _reshape(args, nargout, budget):
    a = args[0]
    dims = _dims(args[1:], "reshape", budget)
    if dims[0] * dims[1] != numel(a):
        raise EvalError(f"reshape(): cannot reshape {describe(a)} into {dims[0]}x{dims[1]}",
                        "reshape")
    if isinstance(a, Char):
        return [Char(a.codes.reshape(dims, order="F"))]
    if isinstance(a, (Cell, UMat)):
        return [type(a)(a.items.reshape(dims, order="F"))]
    return [to_numeric(a, "reshape()").reshape(dims, order="F")]


@builtin("repmat", 2, 3)
def _repmat(args, nargout, budget):
    a = _real(args[0], "repmat")
    m, n = _dims(args[1:], "repmat", budget)
    budget.check_elements(a.size * m * n, "repmat()")
    budget.charge(a.size * m * n, "repmat()")
    return [np.tile(a, (m, n))]


@builtin("linspace", 2, 3)
def _linspace(args, nargout, budget):
    a, b = _scalar(args[0], "linspace"), _scalar(args[1], "linspace")
    n = _count(_scalar(args[2], "linspace"), "linspace") if len(args) > 2 else 100
    budget.check_elements(n, "linspace()")
    budget.charge(n, "linspace()")
    return [np.linspace(a, b, n).reshape(1, n)]


# -- sizes and reductions -------------------------------------------------------------------------
@builtin("size", 1, 2, max_out=8)
def _size(args, nargout, budget):
    m, n = shape_of(args[0])
    if len(args) == 2:
        d = _count(_scalar(args[1], "size", "dimension"), "size")
        if d < 1:
            raise EvalError("size(): the dimension must be a positive integer", "size")
        return [scalar((m, n)[d - 1] if d <= 2 else 1)]
    if nargout <= 1:
        return [np.array([[float(m), float(n)]])]
    return [scalar(m), scalar(n)] + [scalar(1)] * (nargout - 2)


BUILTINS["numel"] = Builtin("numel", lambda a, n, b: [scalar(numel(a[0]))], 1, 1)
BUILTINS["length"] = Builtin(
    "length", lambda a, n, b: [scalar(0 if numel(a[0]) == 0 else max(shape_of(a[0])))], 1, 1
)
BUILTINS["isempty"] = Builtin("isempty", lambda a, n, b: [np.array([[numel(a[0]) == 0]])], 1, 1)
BUILTINS["ndims"] = Builtin("ndims", lambda a, n, b: [scalar(2)], 1, 1)


def _reduce(name, fn, empty_value):
    def f(args, nargout, budget):
        a = _real(args[0], name)
        budget.charge(a.size, f"{name}()")
        if len(args) > 1:
            dim = _count(_scalar(args[1], name, "dimension"), name)
            if dim not in (1, 2):
                return [a]
            axis = dim - 1
        elif a.shape == (0, 0):
            return [scalar(empty_value)]
        else:
            axis = 1 if a.shape[0] == 1 else 0
        return [fn(a, axis=axis, keepdims=True)]

    return f


BUILTINS["sum"] = Builtin("sum", _reduce("sum", np.sum, 0.0), 1, 2)
BUILTINS["prod"] = Builtin("prod", _reduce("prod", np.prod, 1.0), 1, 2)


def _extremum(name, pick, reduce):
    def f(args, nargout, budget):
        if len(args) == 2:
            return _binary_elementwise(name, pick)(args, 1, budget)
        a = _real(args[0], name)
        budget.charge(a.size, f"{name}()")
        if a.size == 0:
            return [np.zeros((0, 0)), np.zeros((0, 0))][: max(nargout, 1)]
        axis = 1 if a.shape[0] == 1 else 0
        with np.errstate(invalid="ignore"):
            values = reduce(a, axis=axis, keepdims=True)
            filled = np.where(np.isnan(a), -np.inf if name == "max" else np.inf, a)
            where = (np.argmax if name == "max" else np.argmin)(filled, axis=axis)
        return [values, (where.reshape(values.shape) + 1).astype(float)][: max(nargout, 1)]

    return f


BUILTINS["max"] = Builtin("max", _extremum("max", np.fmax, np.fmax.reduce), 1, 2, 2)
BUILTINS["min"] = Builtin("min", _extremum("min", np.fmin, np.fmin.reduce), 1, 2, 2)


# -- strings, structs and cells ------------------------------------------------------------------
def _char_rows(rows: list[str], budget: Budget, what: str) -> Char:
    if not rows:
        return Char.from_text("")
    width = max(len(r) for r in rows)
    budget.check_string(width * len(rows), what)
    if len(rows) == 1:
        return Char.from_text(rows[0])
    codes = np.array([[float(ord(c)) for c in r.ljust(width)] for r in rows])
    return Char(codes.reshape(len(rows), width))


def _precision(v: Value, name: str) -> int:
    """A number of significant digits, at most 400 (a double has 17)."""
    digits = _count(_scalar(v, name, "precision"), name)
    if digits > 400:
        raise EvalError(f"{name}(): a precision of {digits} digits is more than 400", name)
    return digits


@builtin("num2str", 1, 2)
def _num2str(args, nargout, budget):
    if isinstance(args[0], Char):
        return [args[0]]
    a = _real(args[0], "num2str")
    fmt = None
    if len(args) > 1:
        if isinstance(args[1], Char):
            fmt = as_text(args[1], "num2str() format")
        else:
            digits = _precision(args[1], "num2str")
            fmt = f"%{max(digits, 1) + 7}.{max(digits, 1)}g" if a.size != 1 else \
                f"%.{max(digits, 1)}g"
    return [_char_rows(_num2str_rows(a, budget, fmt), budget, "num2str()")]


@builtin("sprintf", 1, 256)
def _sprintf_builtin(args, nargout, budget):
    text = _sprintf(as_text(args[0], "sprintf() format"), args[1:], budget)
    budget.check_string(len(text), "sprintf()")
    return [Char.from_text(text)]


@builtin("mat2str", 1, 2)
def _mat2str(args, nargout, budget):
    a = _real(args[0], "mat2str")
    digits = _precision(args[1], "mat2str") if len(args) > 1 else 15
    budget.charge(a.size, "mat2str()")

    def number(x):
        return "NaN" if math.isnan(x) else ("Inf" if x > 0 else "-Inf") if math.isinf(x) \
            else f"{x:.{max(digits, 1)}g}"

    if a.size == 1:
        text = "true" if a.dtype == bool and a[0, 0] else number(float(a[0, 0]))
    else:
        text = "[" + ";".join(" ".join(number(float(x)) for x in row) for row in a) + "]"
    budget.check_string(len(text), "mat2str()")
    return [Char.from_text(text)]


@builtin("int2str")
def _int2str(args, nargout, budget):
    a = _real(args[0], "int2str")
    return _num2str([_round(a)], 1, budget)


@builtin("strcmp", 2)
def _strcmp(args, nargout, budget):
    a, b = args
    same = isinstance(a, Char) and isinstance(b, Char) and a.codes.shape == b.codes.shape \
        and bool(np.all(a.codes == b.codes))
    return [np.array([[same]])]


@builtin("struct", 0, 64)
def _struct(args, nargout, budget):
    if len(args) % 2:
        raise EvalError("struct(): needs pairs of field names and values", "struct")
    fields: dict[str, Value] = {}
    for name, value in zip(args[::2], args[1::2]):
        key = as_text(name, "struct")
        if isinstance(value, Cell):
            if value.items.size != 1:
                raise EvalError("struct(): a cell value other than 1x1 would make a struct array, "
                                "which is not supported", "struct array")
            value = value.element(0)
        fields[key] = value
    return [Struct(fields)]


@builtin("cell", 0, 2)
def _cell(args, nargout, budget):
    return [Cell(np.empty(_dims(args, "cell", budget), dtype=object))]


@builtin("isfield", 2)
def _isfield(args, nargout, budget):
    s, names = args
    fields = s.fields if isinstance(s, Struct) else {}
    if isinstance(names, Cell):
        flags = [isinstance(n, Char) and n.text in fields for n in names.elements()]
        return [np.array(flags, dtype=bool).reshape(names.items.shape, order="F")]
    return [np.array([[isinstance(names, Char) and names.text in fields]])]


for _name, _test in (("isstruct", lambda v: isinstance(v, Struct)),
                     ("iscell", lambda v: isinstance(v, Cell)),
                     ("ischar", lambda v: isinstance(v, Char)),
                     ("isnumeric", lambda v: isinstance(v, np.ndarray) and v.dtype != bool),
                     ("islogical", lambda v: isinstance(v, np.ndarray) and v.dtype == bool),
                     ("isuncertain", lambda v: isinstance(v, UMat))):
    BUILTINS[_name] = Builtin(
        _name, (lambda t: lambda a, n, b: [np.array([[t(a[0])]])])(_test), 1, 1
    )


# -- uncertain parameters (the guide's section 3.9; see .uncertain) -------------------------------
BUILTINS["ureal"] = Builtin("ureal", _ureal, 2, 64)

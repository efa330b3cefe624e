"""Uncertain real parameters in data files: MATLAB's ``ureal`` (SDT guide, section 3.9).

SDT v1.3 lets the numbers of ``MB`` and ``SA{i}`` be uncertain parameters of the
Robust Control Toolbox::

    MB_m = ureal('MB_m', 100, 'Percentage', 10);    % 90 to 110
    SA1_Px = ureal('SA1_Px', 0, 'Range', [-0.01 0.01]);
    SA{1}.P = [SA1_Px; 1; 0];

``ureal(name, nominal)`` varies by PlusMinus 1, as in MATLAB; the options are
``'Percentage', p``, ``'Range', [low high]`` and ``'PlusMinus', d``, where ``p`` and
``d`` may be ``[low high]`` (offsets below and above the nominal value) for an
asymmetric variability.  Option names ignore case and may be shortened while
unambiguous (``'percent'``), as MATLAB allows.

Representation
--------------
A data file only *places* uncertain parameters into fields, so the interpreter
needs no uncertain algebra.  A parameter is an immutable element,
:class:`~.values.UReal`; a value holding at least one is a :class:`~.values.UMat`,
a 2-D object array of floats and ``UReal`` (MATLAB's ``ureal`` when 1x1, ``umat``
otherwise).  It can be assigned, copied, concatenated (``[SA1_CGx; 0; 0]``),
indexed, assigned into (``SA{1}.P(2) = SA1_Py``), transposed, reshaped and
displayed.  :func:`make` turns a ``UMat`` left with no ``UReal`` back into a
double, so the numeric code (operators, builtins) only ever meets float arrays,
and :func:`~.values.to_numeric` refuses a ``UMat`` with "arithmetic on the uncertain
parameter ... is not supported".  Arithmetic, unary minus included, is refused
rather than approximated: ``2*m`` or ``-m`` is a new uncertain quantity tied to
``m``, which the description format (one named parameter in place of one number)
cannot express; unary plus is allowed.

:func:`to_description` gives a parameter's inline uncertain number of the
description format, e.g. ``{"name": "MB_m", "nominal": 100.0, "percentage": 10.0}``.
"""

from __future__ import annotations

import difflib
import re

import numpy as np

from . import indexing
from .limits import Budget, EvalError
from .values import EMPTY, Char, UMat, UReal, Value, describe, type_name

__all__ = ["ureal", "make", "as_items", "read", "write", "disp_text", "to_description"]

_KINDS = {"percentage": "Percentage", "range": "Range", "plusminus": "PlusMinus"}
#: Properties of MATLAB's ureal that a data file has no use for here.
_UNSUPPORTED = {"mode": "Mode", "autosimplify": "AutoSimplify", "name": "Name",
                "nominalvalue": "NominalValue"}
_NAME = re.compile(r"[A-Za-z][A-Za-z0-9_]{0,62}\Z")
_CHOICES = "'Percentage', 'Range' or 'PlusMinus'"


def _fail(message: str) -> EvalError:
    return EvalError(f"ureal(): {message}", "ureal")


def _numbers(v: Value, what: str) -> np.ndarray:
    """The finite real numbers of the argument ``what``."""
    if not isinstance(v, np.ndarray) or v.dtype == bool:
        raise _fail(f"{what} must be numeric; got {describe(v)}")
    if not np.isfinite(v).all():
        raise _fail(f"{what} must be finite; got {describe(v)}")
    return v.astype(float).ravel(order="F")


def _option(v: Value) -> str:
    """The kind named by an option argument (case ignored, unambiguous prefixes allowed)."""
    if not isinstance(v, Char) or v.codes.shape[0] > 1:
        raise _fail(f"an option name must be a string ({_CHOICES}); got {describe(v)}")
    given = v.text
    key = given.lower()
    known = {**_KINDS, **_UNSUPPORTED}
    matches = [k for k in known if k == key] or [k for k in known if key and k.startswith(key)]
    if len(matches) > 1:
        names = " or ".join(f"'{known[k]}'" for k in matches)
        raise _fail(f"option '{given}' is ambiguous ({names})")
    if not matches:
        close = difflib.get_close_matches(key, list(_KINDS), n=1, cutoff=0.6)
        hint = f"; did you mean '{_KINDS[close[0]]}'?" if close else ""
        raise _fail(f"unknown option '{given}'; expected {_CHOICES}{hint}")
    if matches[0] in _UNSUPPORTED:
        raise _fail(f"option '{_UNSUPPORTED[matches[0]]}' is not supported in data files "
                    f"(only {_CHOICES})")
    return matches[0]


def _spread(kind: str, v: Value) -> tuple[float, float]:
    label = f"'{_KINDS[kind]}'"
    x = _numbers(v, label)
    if kind != "range" and x.size == 1:
        if not x[0] > 0:
            raise _fail(f"{label} must be positive; got {describe(v)}")
        return (-float(x[0]), float(x[0]))
    if x.size != 2 or min(v.shape) != 1:
        form = "[low high]" if kind == "range" else "a positive number or [low high]"
        raise _fail(f"{label} must be {form}; got {describe(v)}")
    lo, hi = float(x[0]), float(x[1])
    if not lo < hi:
        raise _fail(f"{label} [low high] must have low < high; got {describe(v)}")
    return (lo, hi)


def ureal(args: list[Value], nargout: int, budget: Budget) -> list[Value]:
    """The builtin ``ureal(name, nominal, option, value)``: a 1x1 :class:`~.values.UMat`.

    Examples
    --------
    >>> from satdyn.legacy.mlang.limits import Limits
    >>> [m] = ureal([Char.from_text("MB_m"), np.array([[100.0]]), Char.from_text("Percentage"),
    ...              np.array([[10.0]])], 1, Budget(Limits()))
    >>> m.items[0, 0].bounds
    (90.0, 110.0)
    """
    budget.charge(len(args), "ureal()")
    name_arg = args[0]
    if not isinstance(name_arg, Char) or name_arg.codes.shape[0] > 1:
        raise _fail(f"the first argument must be the parameter's name, a string; got "
                    f"{describe(name_arg)}")
    name = name_arg.text
    if not _NAME.match(name):
        raise _fail(f"the name must be a letter followed by letters, digits or '_' (it names "
                    f"the parameter in the description); got {name!r}")
    nominal_arg = args[1]
    nominal = _numbers(nominal_arg, "the nominal value")
    if nominal.size != 1:
        raise _fail(f"the nominal value must be a real scalar; got {describe(nominal_arg)}")
    u = UReal(name, float(nominal[0]), "plusminus", (-1.0, 1.0))
    options = args[2:]
    if len(options) % 2:
        raise _fail(f"option {describe(options[-1])} has no value (options come in pairs, a "
                    f"name and a value: 'Percentage', 10)")
    given: list[str] = []
    for key, value in zip(options[::2], options[1::2]):
        kind = _option(key)
        given.append(_KINDS[kind])
        if len(given) > 1:
            raise _fail(f"give only one of {_CHOICES}; got {' and '.join(given)}")
        u = UReal(name, u.nominal, kind, _spread(kind, value))
    low, high = u.bounds
    if u.kind == "percentage" and u.nominal == 0:
        raise _fail(f"a percentage of the nominal value 0 gives no variability to '{name}'; "
                    "use 'Range' or 'PlusMinus'")
    if not low < u.nominal < high:
        raise _fail(f"the nominal value {_g(u.nominal)} of '{name}' is not inside its range "
                    f"[{_g(low)}, {_g(high)}] (it must lie strictly between the bounds)")
    items = np.empty((1, 1), dtype=object)
    items[0, 0] = u
    return [UMat(items)]


def _g(x: float) -> str:
    return f"{x:.6g}"


# -- values holding uncertain parameters ---------------------------------------------------
def make(items: np.ndarray) -> Value:
    """A :class:`~.values.UMat` of ``items`` if one of them is uncertain, else a double."""
    if any(isinstance(x, UReal) for x in items.flat):
        return UMat(items)
    return items.astype(float) if items.size else np.zeros(items.shape)


def as_items(v: Value, what: str) -> np.ndarray:
    """The elements of a numeric or uncertain value as an object array (floats and UReal)."""
    if isinstance(v, UMat):
        return v.items
    if isinstance(v, np.ndarray):
        return v.astype(float).astype(object)
    raise EvalError(f"{what}: cannot put a {type_name(v)} ({describe(v)}) and an uncertain "
                    "parameter in one array", "ureal")


def read(v: UMat, args: list, budget: Budget | None = None) -> Value:
    """``v(args{:})``."""
    return make(indexing.read(v.items, args, budget))


def write(current: Value | None, args: list, rhs: Value, budget: Budget, label: str) -> Value:
    """``current(args{:}) = rhs`` where ``current`` or ``rhs`` is uncertain (grows with zeros)."""
    if isinstance(current, Char):
        raise EvalError(f"{label}(...) = ...: cannot put an uncertain parameter into text",
                        "ureal")
    base = np.empty((0, 0), dtype=object) if current is None else as_items(current, label)
    if isinstance(rhs, np.ndarray) and rhs.shape == (0, 0):
        if base.size and indexing.read(base, args, budget).size:
            raise EvalError(f"deleting elements ({label}(...) = []) is not supported", "deletion")
        return EMPTY if current is None else current
    new, _ = indexing.write(base, args, as_items(rhs, f"{label}(...) = ..."), budget, label)
    holes = np.frompyfunc(lambda x: x is None, 1, 1)(new).astype(bool)
    new[holes] = 0.0  # a grown array is filled with zeros, as a double is
    return make(new)


# -- display and conversion -----------------------------------------------------------------
def _number(x: float) -> str:
    return str(int(x)) if float(x).is_integer() and abs(x) < 1e15 else f"{x:.6g}"


def disp_text(v: UMat, budget: Budget) -> str:
    """What ``disp`` prints for an uncertain value, worded as MATLAB's display.

    Examples
    --------
    >>> from satdyn.legacy.mlang.limits import Limits
    >>> items = np.empty((1, 1), dtype=object)
    >>> items[0, 0] = UReal("MB_m", 100.0, "percentage", (-10.0, 10.0))
    >>> print(disp_text(UMat(items), Budget(Limits())), end="")
    Uncertain real parameter "MB_m" with nominal value 100 and variability [-10,10]%.
    """
    budget.charge(v.items.size, "disp()")
    if v.items.shape == (1, 1):
        u = v.items[0, 0]
        return (f'Uncertain real parameter "{u.name}" with nominal value {_number(u.nominal)} '
                f"and {u.variability()}.\n")
    m, n = v.items.shape
    flat = list(v.items.ravel(order="F"))
    lines = [f"Uncertain matrix with {m} rows and {n} columns.",
             "The uncertainty consists of the following blocks:"]
    for u in sorted(v.parameters(), key=lambda p: p.name):
        words, spread = u.variability().split(" ", 1)
        lines.append(f"  {u.name}: Uncertain real, nominal = {_number(u.nominal)}, {words} = "
                     f"{spread}, {flat.count(u)} occurrences")
    return "".join(line + "\n" for line in lines)


def to_description(u: UReal) -> dict:
    """The inline uncertain number of the description format.

    A symmetric percentage or plus-minus is one number, an asymmetric one
    ``[low, high]``; a range is always ``[low, high]``.

    Examples
    --------
    >>> to_description(UReal("SA2_Py", -1.0, "percentage", (-10.0, 10.0)))
    {'name': 'SA2_Py', 'nominal': -1.0, 'percentage': 10.0}
    >>> to_description(UReal("k", 2.0, "plusminus", (-0.5, 1.0)))
    {'name': 'k', 'nominal': 2.0, 'plusminus': [-0.5, 1.0]}
    """
    lo, hi = u.spread
    spread: float | list[float] = [lo, hi]
    if u.kind != "range" and lo == -hi:
        spread = hi
    return {"name": u.name, "nominal": u.nominal, u.kind: spread}

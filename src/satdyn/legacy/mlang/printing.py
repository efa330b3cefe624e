"""MATLAB's text formatting: ``num2str``, ``disp``, ``sprintf``/``fprintf``.

Data files print progress lines such as ``Angular configuration: 0 30 120 0 0 0``
(the SDT guide, sections 3.7 and 3.8).  The library never prints: what a file
prints is appended to an :class:`Output` and returned to the caller as lines
(``SdtFile.messages``).

The formats follow MATLAB's documented behaviour:

- ``num2str`` of integers right-aligns every number in a field of ``digits + 2``
  characters (one more when a number is negative) and removes the leading blanks
  (``num2str([1 2 3])`` is ``'1  2  3'``); of other numbers, 4 significant digits
  after the largest integer part (``num2str(pi)`` is ``'3.1416'``);
  ``num2str(x, format)`` is ``sprintf(format, x)`` without leading blanks.
- ``disp`` shows numbers as MATLAB's ``format short``: integers right-aligned in
  columns, other numbers with 4 decimals; uncertain parameters as MATLAB words
  them (``Uncertain real parameter "m" with nominal value 100 and variability
  [-10,10]%.``).
- a struct shows one field a line, the names right-aligned after 4 blanks, each value
  in its short form (``100``, ``'Platform'``, ``[0 0 1]`` for a short row,
  ``[3x1 double]``, ``[1x1 struct]``, ``{1x2 cell}``), as MATLAB R2013a's ``disp``; a
  cell array shows its elements in that short form, in columns;
- a statement that does not end with ``;`` shows its result as MATLAB does,
  ``name =``, a blank line, the value as ``disp`` shows it, a blank line
  (:func:`display_text`);
- ``sprintf(format, a, b, ...)`` uses the format again until all the elements of the
  arguments (column by column) are used; a char argument met by ``%s`` is used whole;
  ``%d`` given a non-integer uses ``%e``, as MATLAB does.
"""

from __future__ import annotations

import math
import re

import numpy as np

from . import uncertain
from .limits import Budget, EvalError
from .values import Cell, Char, Struct, UMat, Value, describe, shape_of

__all__ = ["Output", "num2str", "disp_text", "display_text", "sprintf"]


class Output:
    """The text printed by the files of one read, bounded by ``max_chars``.

    Examples
    --------
    >>> out = Output()
    >>> out.write("a\\nb"); out.write("c\\n")
    >>> out.lines()
    ['a', 'bc']
    """

    def __init__(self, max_chars: int = 1_000_000):
        self.max_chars = max_chars
        self.parts: list[str] = []
        self.size = 0

    def write(self, text: str) -> None:
        """Append ``text`` (refused past ``max_chars`` in all)."""
        self.size += len(text)
        if self.size > self.max_chars:
            raise EvalError(f"the data files print more than {self.max_chars} characters",
                            "output limit")
        self.parts.append(text)

    def lines(self) -> list[str]:
        """The printed text as lines (a last line without a newline counts)."""
        return "".join(self.parts).splitlines()


# -- num2str -----------------------------------------------------------------------------
def _special(x: float) -> str | None:
    if math.isnan(x):
        return "NaN"
    if math.isinf(x):
        return "Inf" if x > 0 else "-Inf"
    return None


def _g(x: float, digits: int) -> str:
    """C's ``%.{digits}g`` as MATLAB writes it (``1e+10``, two-digit exponents)."""
    return _special(x) or f"{x:.{digits}g}"


def num2str(value: np.ndarray, budget: Budget, fmt: str | None = None) -> list[str]:
    """The rows of ``num2str(value)`` (``num2str(value, fmt)`` when ``fmt`` is given).

    Examples
    --------
    >>> from satdyn.legacy.mlang.limits import Limits
    >>> b = Budget(Limits())
    >>> num2str(np.array([[0.0, 30, 120, 0, 0, 0]]), b)
    ['0   30  120    0    0    0']
    >>> num2str(np.array([[10.0, 20, -5, -25]]), b), num2str(np.array([[np.pi]]), b)
    (['10   20   -5  -25'], ['3.1416'])
    >>> num2str(np.array([[0.0, 30, 120]]), b, "%g  ")
    ['0  30  120']
    """
    a = value.astype(float) if value.dtype == bool else value
    budget.charge(a.size, "num2str()")
    if a.size == 0:
        return []
    if fmt is not None:
        rows = [sprintf(fmt, [row.reshape(1, -1)], budget).strip() for row in a]
        return _pad(rows)
    finite = a[np.isfinite(a)]
    if np.all(a[np.isfinite(a)] == np.floor(finite)):
        top = float(np.max(np.abs(finite))) if finite.size else 0.0
        digits = 1 if top == 0 else int(math.floor(math.log10(top))) + 1
        width = digits + 2 + (1 if (a < 0).any() else 0)
        cells = [[_special(float(x)) or f"{int(x)}" for x in row] for row in a]
    else:
        top = float(np.max(np.abs(finite))) if finite.size else 0.0
        precision = max(int(math.floor(math.log10(top))) + 5 if top else 5, 5)
        precision = min(precision, 16)
        if a.size == 1:
            return [_g(float(a[0, 0]), precision)]
        width = precision + 7 + (1 if (a < 0).any() else 0)
        cells = [[_g(float(x), precision) for x in row] for row in a]
    if a.size == 1:
        return [cells[0][0]]
    rows = ["".join(c.rjust(width) for c in row) for row in cells]
    lead = min(len(r) - len(r.lstrip(" ")) for r in rows)  # blanks common to all rows
    return [r[lead:].rstrip() for r in rows]


def _pad(rows: list[str]) -> list[str]:
    width = max((len(r) for r in rows), default=0)
    return [r.ljust(width) for r in rows]


# -- disp ----------------------------------------------------------------------------------
def _short(x: float) -> str:
    special = _special(x)
    if special:
        return special
    if x != 0 and (abs(x) >= 1e5 or abs(x) < 1e-3):
        return f"{x:.4e}"
    return f"{x:.4f}"


def disp_text(value: Value, budget: Budget) -> str:
    """The text ``disp(value)`` prints, with its final newline (nothing for ``[]``).

    Examples
    --------
    >>> from satdyn.legacy.mlang.limits import Limits
    >>> b = Budget(Limits())
    >>> disp_text(Char.from_text("Angular configuration:"), b)
    'Angular configuration:\\n'
    >>> disp_text(np.array([[10.0, 20, -5, -25]]), b)
    '    10    20    -5   -25\\n'
    >>> disp_text(np.array([[1.5], [-2.0]]), b)
    '    1.5000\\n   -2.0000\\n'
    """
    if isinstance(value, Char):
        return "".join(line + "\n" for line in value.text.split("\n")) if value.codes.size else ""
    if isinstance(value, Struct):
        return _struct_text(value, budget)
    if isinstance(value, Cell):
        return _cell_text(value, budget)
    if isinstance(value, UMat):
        return uncertain.disp_text(value, budget)
    a = value
    budget.charge(a.size, "disp()")
    if a.size == 0:
        return ""
    if a.dtype == bool:
        cells = [[str(int(x)) for x in row] for row in a]
        width = 4
    else:
        finite = a[np.isfinite(a)]
        if np.all(finite == np.floor(finite)) and (finite.size == 0
                                                   or np.max(np.abs(finite)) < 1e9):
            cells = [[_special(float(x)) or str(int(x)) for x in row] for row in a]
            width = max(6, max(len(c) for row in cells for c in row) + 3)
        else:
            cells = [[_short(float(x)) for x in row] for row in a]
            width = max(10, max(len(c) for row in cells for c in row) + 3)
    return "".join("".join(c.rjust(width) for c in row) + "\n" for row in cells)


def display_text(name: str, value: Value, budget: Budget) -> str:
    """What MATLAB prints for a statement without ``;`` that sets ``name`` to ``value``.

    Examples
    --------
    >>> from satdyn.legacy.mlang.limits import Limits
    >>> display_text("m", np.array([[100.0]]), Budget(Limits()))
    'm =\\n\\n   100\\n\\n'
    >>> print(display_text("MB", Struct({"Name": Char.from_text("Bus"), "cg": np.zeros((3, 1))}),
    ...                    Budget(Limits())), end="")
    MB =
    <BLANKLINE>
        Name: 'Bus'
          cg: [3x1 double]
    <BLANKLINE>
    """
    if isinstance(value, np.ndarray) and value.size == 0:
        return f"{name} =\n\n     []\n\n"
    body = disp_text(value, budget)
    if isinstance(value, np.ndarray) and value.size == 1:
        body = "   " + body.lstrip(" ")  # a scalar: MATLAB's 3 blanks, not a column
    return f"{name} =\n\n{body}\n"


def _brief(value: Value) -> str:
    """A value as a struct field or a cell element shows it: short numbers and text in full."""
    m, n = shape_of(value)
    if isinstance(value, Char) and m <= 1:
        return f"'{value.text}'"
    if isinstance(value, np.ndarray) and value.dtype != object:
        if value.size == 0:
            return "[]"
        if m == 1 and n <= 10:
            cells = [str(int(x)) if value.dtype == bool else _short_g(float(x)) for x in value.ravel()]
            return cells[0] if n == 1 else "[" + " ".join(cells) + "]"
        kind = "logical" if value.dtype == bool else "double"
        return f"[{m}x{n} {kind}]"
    if isinstance(value, Struct):
        return "[1x1 struct]"
    if isinstance(value, Cell):
        return f"{{{m}x{n} cell}}"
    if isinstance(value, UMat):
        return f"[{m}x{n} ureal]" if (m, n) == (1, 1) else f"[{m}x{n} umat]"
    return f"[{m}x{n} char]"


def _short_g(x: float) -> str:
    """A number as MATLAB shows it in a struct field: ``100``, ``0.5000``, ``1.0000e-05``."""
    if _special(x):
        return _special(x)
    return str(int(x)) if x == math.floor(x) and abs(x) < 1e9 else _short(x)


def _struct_text(value: Struct, budget: Budget) -> str:
    budget.charge(len(value.fields), "disp()")
    if not value.fields:
        return ""
    width = max(len(k) for k in value.fields)
    return "".join(f"    {k:>{width}}: {_brief(v)}\n" for k, v in value.fields.items())


def _cell_text(value: Cell, budget: Budget) -> str:
    items = value.items
    budget.charge(items.size, "disp()")
    if items.size == 0:
        return ""
    cells = [[_brief(np.zeros((0, 0)) if x is None else x) if not isinstance(x, np.ndarray) or x.size != 1
              else f"[{_short_g(float(x.flat[0]))}]" for x in row] for row in items]
    width = max(len(c) for row in cells for c in row)
    return "".join("    " + "    ".join(c.ljust(width) for c in row).rstrip() + "\n" for row in cells)


# -- sprintf -------------------------------------------------------------------------------
_SPEC = re.compile(r"%(?P<flags>[-+ 0#]*)(?P<width>\*|\d+)?(?:\.(?P<prec>\*|\d+))?"
                   r"(?P<conv>[diouxXfeEgGcs%])")
_ESCAPES = {"n": "\n", "t": "\t", "\\": "\\", "r": "\r", "a": "\a", "b": "\b", "f": "\f",
            "v": "\v", "'": "'", '"': '"'}


def _unescape(fmt: str) -> str:
    out, i = [], 0
    while i < len(fmt):
        c = fmt[i]
        if c == "\\" and i + 1 < len(fmt) and fmt[i + 1] in _ESCAPES:
            out.append(_ESCAPES[fmt[i + 1]])
            i += 2
            continue
        out.append(c)
        i += 1
    return "".join(out)


def _items(args: list[Value]) -> list:
    """The elements the conversions use: numbers, and char arrays as whole strings."""
    items: list = []
    for arg in args:
        if isinstance(arg, Char):
            if arg.codes.size:
                items.append(arg)
        elif isinstance(arg, (Cell, Struct)):
            raise EvalError(f"sprintf()/fprintf(): a {describe(arg)} argument is not supported "
                            "(only numbers and text)", "sprintf")
        elif isinstance(arg, UMat):
            raise EvalError(f"sprintf()/fprintf(): the uncertain parameter "
                            f"'{arg.parameters()[0].name}' cannot be formatted as a number; "
                            "display it with disp", "ureal")
        else:
            items.extend(float(x) for x in arg.astype(float).ravel(order="F"))
    return items


#: Largest precision of a conversion (a double has 17 significant digits; '%.340f' shows
#: every digit of the smallest one).
_MAX_PRECISION = 400


def _convert(spec: re.Match, item, width, prec) -> str:
    flags = spec["flags"]
    conv = spec["conv"]
    if isinstance(item, Char):
        if conv in "sc":
            text = item.text if conv == "s" else item.text
            if prec is not None and conv == "s":
                text = text[:prec]
            return _justify(text, flags, width)
        raise AssertionError("unreachable")  # numeric conversions expand the codes
    x = float(item)
    if conv in "sc":
        if math.isfinite(x) and x == math.floor(x) and 0 <= x <= 0x10FFFF:
            return _justify(chr(int(x)), flags, width)
        conv, prec = "e", prec  # MATLAB writes a non-integer met by %s with %e
    if conv in "diuoxX":
        if not math.isfinite(x) or x != math.floor(x) or (conv in "ouxX" and x < 0):
            conv = "e"  # MATLAB: %d of a non-integer is written as %e
        else:
            n = int(x)
            if conv in "di" or conv == "u":
                conv = "d"
            pyfmt = "%" + flags + (str(width) if width is not None else "") + conv
            return pyfmt % n
    special = _special(x)
    if special:
        return _justify(special, flags.replace("0", ""), width)
    pyfmt = ("%" + flags + (str(width) if width is not None else "")
             + (f".{prec}" if prec is not None else "") + conv)
    return pyfmt % x


def _justify(text: str, flags: str, width: int | None) -> str:
    if width is None:
        return text
    return text.ljust(width) if "-" in flags else text.rjust(width)


def sprintf(fmt: str, args: list[Value], budget: Budget) -> str:
    """MATLAB's ``sprintf(fmt, args{:})``.

    Examples
    --------
    >>> from satdyn.legacy.mlang.limits import Limits
    >>> b = Budget(Limits())
    >>> sprintf("Angular configuration:", [], b) + sprintf(" %g", [np.array([[10.0], [-5.0]])], b)
    'Angular configuration: 10 -5'
    >>> sprintf("%s = %5.2f\\\\n", [Char.from_text("m"), np.array([[3.14159]])], b)
    'm =  3.14\\n'
    >>> sprintf("%d|", [np.array([[1.0, 2.5]])], b)
    '1|2.500000e+00|'
    """
    fmt = _unescape(fmt)
    specs = [m for m in _SPEC.finditer(fmt)]
    uses = [m for m in specs if m["conv"] != "%"]
    items = _items(args)
    budget.charge(len(items) + len(fmt), "sprintf()")
    out: list[str] = []
    size = 0
    k = 0
    while True:
        pos = 0
        for m in specs:
            literal = fmt[pos:m.start()]
            pos = m.end()
            if m["conv"] == "%":
                out.append(literal + "%")
                continue
            if k >= len(items) and (items or k > 0):
                out.append(literal)  # MATLAB stops at the first conversion without data
                return _finish(out)
            out.append(literal)
            width = prec = None
            star = []
            for key in ("width", "prec"):
                if m[key] == "*":
                    if k >= len(items) or isinstance(items[k], Char):
                        raise EvalError("sprintf(): '*' needs a number", "sprintf")
                    given = float(items[k])
                    if not math.isfinite(given) or given != math.floor(given):
                        raise EvalError(f"sprintf(): a '*' {key.replace('prec', 'precision')} must be an "
                                        f"integer; got {given:g}", "sprintf")
                    star.append(int(given))
                    k += 1
                elif m[key] is not None:
                    star.append(int(m[key]))
                else:
                    star.append(None)
            width, prec = star
            # charged before formatting: '%*d' with a width of 3e9 would build the string first
            budget.check_string(size + abs(width or 0), "sprintf()")
            if prec is not None and prec > _MAX_PRECISION:
                raise EvalError(f"sprintf(): a precision of {prec} is more than {_MAX_PRECISION} digits",
                                "sprintf")
            if k < len(items):
                item = items[k]
                k += 1
                if isinstance(item, Char) and m["conv"] not in "sc":
                    # a number conversion takes the character codes one by one
                    codes = [float(c) for c in item.codes.ravel(order="F")]
                    items[k:k] = codes[1:]
                    item = codes[0]
                text = _convert(m, item, width, prec)
            else:
                text = ""  # no argument at all: the conversion prints nothing
            out.append(text)
            size += len(text)
            budget.check_string(size, "sprintf()")
        out.append(fmt[pos:])
        if not uses or k >= len(items):
            return _finish(out)


def _finish(parts: list[str]) -> str:
    return "".join(parts)

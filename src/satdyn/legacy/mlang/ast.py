"""Syntax tree of the MATLAB subset.

Every node carries the 1-based ``line`` and ``column`` of its first token (of its
operator for operations), and ``depth``: how deep the interpreter recurses to
evaluate it.  The parser refuses a node deeper than ``Limits.max_depth``, so the
interpreter can evaluate any tree it gets without exhausting Python's stack.
Left-associative chains such as ``1+2+3+...`` are evaluated iteratively and only
count their right operands (see :func:`binary_depth`).

The control-flow statements are ``if``/``elseif``/``else``, ``for`` and ``global``;
the parser refuses the others (``while``, ``switch``, ``function``...) by name.
"""

from __future__ import annotations

from dataclasses import dataclass

__all__ = [
    "Node", "Expr", "Number", "String", "Name", "Colon", "End", "Unary", "Postfix",
    "Binary", "Range", "Matrix", "CellArray", "Index", "Field",
    "Stmt", "Step", "Target", "Assign", "ExprStmt", "Command", "If", "For", "Global", "Program",
    "binary_depth", "node_depth",
]  # fmt: skip


@dataclass(frozen=True, slots=True)
class Node:
    """Base of every node: its position and evaluation depth."""

    line: int
    column: int


@dataclass(frozen=True, slots=True)
class Expr(Node):
    """Base of the expressions."""

    depth: int


@dataclass(frozen=True, slots=True)
class Number(Expr):
    """A numeric literal, e.g. ``1.0e+03``."""

    value: float


@dataclass(frozen=True, slots=True)
class String(Expr):
    """A string literal; ``double_quoted`` for ``"..."`` (read as a char array)."""

    text: str
    double_quoted: bool = False


@dataclass(frozen=True, slots=True)
class Name(Expr):
    """A variable, or a function called without arguments (``pi``)."""

    name: str


@dataclass(frozen=True, slots=True)
class Colon(Expr):
    """A bare ``:`` as an index (all elements along a dimension)."""


@dataclass(frozen=True, slots=True)
class End(Expr):
    """``end`` inside an index: the last index along that dimension."""


@dataclass(frozen=True, slots=True)
class Unary(Expr):
    """A prefix operation: ``op`` is ``-``, ``+`` or ``~``."""

    op: str
    operand: Expr


@dataclass(frozen=True, slots=True)
class Postfix(Expr):
    """A transpose: ``op`` is ``'`` or ``.'``."""

    op: str
    operand: Expr


@dataclass(frozen=True, slots=True)
class Binary(Expr):
    """A binary operation, including the short-circuit ``&&`` and ``||``."""

    op: str
    left: Expr
    right: Expr


@dataclass(frozen=True, slots=True)
class Range(Expr):
    """``start:stop`` or ``start:step:stop``."""

    start: Expr
    step: Expr | None
    stop: Expr


@dataclass(frozen=True, slots=True)
class Matrix(Expr):
    """A matrix literal ``[a b; c d]``: rows of elements, concatenated."""

    rows: tuple[tuple[Expr, ...], ...]


@dataclass(frozen=True, slots=True)
class CellArray(Expr):
    """A cell literal ``{a, b; c, d}``."""

    rows: tuple[tuple[Expr, ...], ...]


@dataclass(frozen=True, slots=True)
class Index(Expr):
    """``target(args)`` (``brace`` false) or ``target{args}`` (``brace`` true).

    When ``target`` is a :class:`Name` that is not a variable, ``target(args)`` is a
    function call.
    """

    target: Expr
    args: tuple[Expr, ...]
    brace: bool = False


@dataclass(frozen=True, slots=True)
class Field(Expr):
    """``target.name``."""

    target: Expr
    name: str


@dataclass(frozen=True, slots=True)
class Stmt(Node):
    """Base of the statements."""


@dataclass(frozen=True, slots=True)
class Step(Node):
    """One step of an assignment target: ``kind`` is ``"field"`` (``.name``),
    ``"paren"`` (``(args)``) or ``"brace"`` (``{args}``)."""

    kind: str
    name: str = ""
    args: tuple[Expr, ...] = ()


@dataclass(frozen=True, slots=True)
class Target(Node):
    """The left side of an assignment: a variable and a chain of steps, e.g.
    ``SA{i}.P(3)``; ``name`` is ``"~"`` for an ignored output of ``[~, n] = size(x)``."""

    name: str
    steps: tuple[Step, ...]


@dataclass(frozen=True, slots=True)
class Assign(Stmt):
    """``target = value`` or ``[t1, t2] = f(...)``."""

    targets: tuple[Target, ...]
    value: Expr
    echo: bool = False  # no ';' after it: MATLAB shows the values assigned


@dataclass(frozen=True, slots=True)
class ExprStmt(Stmt):
    """An expression evaluated for display (its value goes to ``ans``)."""

    expr: Expr
    echo: bool = False  # no ';' after it: MATLAB shows the value


@dataclass(frozen=True, slots=True)
class Command(Stmt):
    """Command syntax, e.g. ``clear all`` (``name`` ``clear``, ``words`` ``all``)."""

    name: str
    words: str


@dataclass(frozen=True, slots=True)
class If(Stmt):
    """``if c1 ... elseif c2 ... else ... end``: ``clauses`` pairs conditions and bodies."""

    clauses: tuple[tuple[Expr, tuple[Stmt, ...]], ...]
    orelse: tuple[Stmt, ...]


@dataclass(frozen=True, slots=True)
class For(Stmt):
    """``for var = values ... end``."""

    var: str
    values: Expr
    body: tuple[Stmt, ...]


@dataclass(frozen=True, slots=True)
class Global(Stmt):
    """``global a b`` (``persistent`` is refused by the parser)."""

    names: tuple[str, ...]


@dataclass(frozen=True, slots=True)
class Program:
    """A parsed script."""

    source: str
    body: tuple[Stmt, ...]


def node_depth(*children: Expr | None) -> int:
    """Depth of a node whose children are ``children``."""
    return 1 + max((c.depth for c in children if c is not None), default=0)


def binary_depth(left: Expr, right: Expr) -> int:
    """Depth of a :class:`Binary`: its left spine is evaluated iteratively."""
    return max(left.depth, right.depth + 1)

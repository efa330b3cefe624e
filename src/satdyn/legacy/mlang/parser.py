"""Recursive-descent parser of the MATLAB subset.

Operator precedence, lowest first (MATLAB's "Operator Precedence" table)::

    ||   &&   |   &   < <= > >= == ~=   :   + -   * / \\ .* ./ .\\
    unary + - ~   ^ .^ ' .' (left to right; ``2^-1`` allows a sign in the exponent)
    indexing () {} and fields .name

Inside ``[ ]`` and ``{ }`` white space separates elements: a ``+``/``-`` with a
space before and none after starts a new element (``[1 -2]`` is two elements,
``[1 - 2]`` one), and so does a ``(`` with a space before it (``[x (1)]``).

Every nesting (parentheses, brackets, arguments, unary operators, blocks) is
counted and limited by ``Limits.max_depth``, so deep input gives an
:class:`~satdyn.errors.MFileError` rather than a ``RecursionError``.
"""

from __future__ import annotations

import dataclasses

from ...errors import MFileError
from . import ast
from .lexer import Token, tokenize
from .limits import Limits

__all__ = ["parse"]

_BINARY = {
    "||": 1, "&&": 2, "|": 3, "&": 4,
    "<": 5, "<=": 5, ">": 5, ">=": 5, "==": 5, "~=": 5,
    ":": 6, "+": 7, "-": 7,
    "*": 8, "/": 8, "\\": 8, ".*": 8, "./": 8, ".\\": 8,
}  # fmt: skip
_PREFIX = ("-", "+", "~")
_UNSUPPORTED_KEYWORDS = {
    "while": "'while' loops are not supported",
    "function": "function definitions ('function') are not supported in data files",
    "switch": "'switch' statements are not supported",
    "try": "'try' blocks are not supported",
    "parfor": "'parfor' loops are not supported",
    "spmd": "'spmd' blocks are not supported",
    "classdef": "class definitions ('classdef') are not supported",
    "persistent": "'persistent' variables are not supported (they exist only in functions)",
    "return": "'return' is not supported",
    "break": "'break' is not supported",
    "continue": "'continue' is not supported",
}


def _describe(tok: Token) -> str:
    if tok.kind == "eof":
        return "end of file"
    if tok.kind == "newline":
        return "end of line"
    if tok.kind == "string":
        return f"string '{tok.text[:20]}'"
    if tok.kind == "name":
        return f"name '{tok.text}'"
    if tok.kind == "number":
        return f"number {tok.text}"
    if tok.kind == "command":
        return f"'{tok.text.split()[0]}'"
    return f"'{tok.text}'"


class _Parser:
    def __init__(self, tokens: list[Token], source: str, limits: Limits):
        self.tokens = tokens
        self.source = source
        self.limits = limits
        self.i = 0
        self.nesting = 0
        self.contexts: list[str] = []  # "paren" or "matrix"
        self.index_depth = 0

    # -- token helpers -------------------------------------------------------------
    @property
    def tok(self) -> Token:
        return self.tokens[self.i]

    def peek(self, k: int = 1) -> Token:
        return self.tokens[min(self.i + k, len(self.tokens) - 1)]

    def advance(self) -> Token:
        tok = self.tokens[self.i]
        if tok.kind != "eof":
            self.i += 1
        return tok

    def is_op(self, text: str, tok: Token | None = None) -> bool:
        tok = self.tok if tok is None else tok
        return tok.kind == "op" and tok.text == text

    def error(self, message: str, tok: Token | None = None, construct: str | None = None):
        tok = self.tok if tok is None else tok
        return MFileError(message, self.source, tok.line, tok.column, construct)

    def expect(self, text: str, what: str) -> Token:
        if not self.is_op(text):
            tok = self.tok
            hint = " (use '...' to continue a line)" if tok.kind == "newline" else ""
            raise self.error(f"expected '{text}' {what}, found {_describe(tok)}{hint}")
        return self.advance()

    def enter(self, tok: Token) -> None:
        self.nesting += 1
        if self.nesting > self.limits.max_depth:
            raise self.error(
                f"nested too deeply (limit {self.limits.max_depth} levels)", tok, "nesting"
            )

    def leave(self) -> None:
        self.nesting -= 1

    def check(self, node: ast.Expr) -> ast.Expr:
        if node.depth > self.limits.max_depth:
            raise MFileError(
                f"expression nested too deeply (limit {self.limits.max_depth} levels)",
                self.source, node.line, node.column, "nesting",
            )
        return node

    def in_matrix(self) -> bool:
        return bool(self.contexts) and self.contexts[-1] == "matrix"

    # -- statements ----------------------------------------------------------------
    def program(self) -> ast.Program:
        body = self.block(frozenset(), None)
        return ast.Program(self.source, body)

    def block(self, terminators: frozenset[str], opener: Token | None) -> tuple[ast.Stmt, ...]:
        body: list[ast.Stmt] = []
        while True:
            tok = self.tok
            if tok.kind == "newline" or (tok.kind == "op" and tok.text in ",;"):
                self.advance()
                continue
            if tok.kind == "eof":
                if opener is not None:
                    raise self.error(
                        f"'{opener.text}' is never closed by 'end'", opener, opener.text
                    )
                return tuple(body)
            if tok.kind == "keyword" and tok.text in terminators:
                return tuple(body)
            stmt = self.statement()
            self.end_of_statement()
            if isinstance(stmt, (ast.Assign, ast.ExprStmt)) and not self.is_op(";"):
                stmt = dataclasses.replace(stmt, echo=True)
            body.append(stmt)

    def end_of_statement(self) -> None:
        tok = self.tok
        if tok.kind in ("newline", "eof") or (tok.kind == "op" and tok.text in ",;"):
            return
        if tok.kind == "keyword" and tok.text in ("end", "else", "elseif"):
            return
        if self.is_op("="):
            raise self.error(
                "unexpected '=': only a variable, a field or an indexed element can be assigned"
            )
        raise self.error(f"unexpected {_describe(tok)} after the end of a statement")

    def statement(self) -> ast.Stmt:
        tok = self.tok
        if tok.kind == "keyword":
            return self.keyword_statement(tok)
        if tok.kind == "command":
            name, _, words = tok.text.partition(" ")
            self.advance()
            return ast.Command(tok.line, tok.column, name, words)
        if self.is_op("[") and self.multiple_assignment_ahead():
            return self.multiple_assignment()
        expr = self.expr()
        if self.is_op("="):
            target = self.target(expr)
            self.advance()
            value = self.expr()
            return ast.Assign(tok.line, tok.column, (target,), value)
        return ast.ExprStmt(tok.line, tok.column, expr)

    def keyword_statement(self, tok: Token) -> ast.Stmt:
        word = tok.text
        if word in _UNSUPPORTED_KEYWORDS:
            raise self.error(_UNSUPPORTED_KEYWORDS[word], tok, word)
        if word == "if":
            return self.if_statement(tok)
        if word == "for":
            return self.for_statement(tok)
        if word == "global":
            self.advance()
            names = []
            while self.tok.kind == "name":
                names.append(self.advance().text)
            if not names:
                raise self.error("'global' needs the names of the variables", tok, "global")
            return ast.Global(tok.line, tok.column, tuple(names))
        raise self.error(f"unexpected '{word}'", tok, word)

    def if_statement(self, tok: Token) -> ast.If:
        self.enter(tok)
        clauses = []
        orelse: tuple[ast.Stmt, ...] = ()
        self.advance()
        cond = self.expr()
        body = self.block(frozenset({"elseif", "else", "end"}), tok)
        clauses.append((cond, body))
        while self.tok.kind == "keyword" and self.tok.text == "elseif":
            self.advance()
            cond = self.expr()
            clauses.append((cond, self.block(frozenset({"elseif", "else", "end"}), tok)))
        if self.tok.kind == "keyword" and self.tok.text == "else":
            self.advance()
            orelse = self.block(frozenset({"end"}), tok)
        self.advance()  # "end"
        self.leave()
        return ast.If(tok.line, tok.column, tuple(clauses), orelse)

    def for_statement(self, tok: Token) -> ast.For:
        self.enter(tok)
        self.advance()
        if self.tok.kind != "name":
            raise self.error(f"expected a loop variable after 'for', found {_describe(self.tok)}")
        var = self.advance().text
        self.expect("=", "after the loop variable")
        values = self.expr()
        body = self.block(frozenset({"end"}), tok)
        self.advance()  # "end"
        self.leave()
        return ast.For(tok.line, tok.column, var, values, body)

    def multiple_assignment_ahead(self) -> bool:
        depth = 0
        for k in range(self.i, len(self.tokens)):
            t = self.tokens[k]
            if t.kind in ("newline", "eof"):
                return False
            if t.kind == "op" and t.text in "([{":
                depth += 1
            elif t.kind == "op" and t.text in ")]}":
                depth -= 1
                if depth == 0:
                    nxt = self.tokens[k + 1]
                    return nxt.kind == "op" and nxt.text == "="
        return False

    def multiple_assignment(self) -> ast.Assign:
        start = self.advance()
        self.contexts.append("matrix")
        targets = []
        while not self.is_op("]"):
            if self.is_op(","):
                self.advance()
                continue
            tok = self.tok
            if self.is_op("~") and (self.is_op(",", self.peek()) or self.is_op("]", self.peek())):
                self.advance()
                targets.append(ast.Target(tok.line, tok.column, "~", ()))
                continue
            targets.append(self.target(self.postfix()))
        self.contexts.pop()
        self.advance()  # "]"
        self.expect("=", "after the list of outputs")
        value = self.expr()
        return ast.Assign(start.line, start.column, tuple(targets), value)

    def target(self, expr: ast.Expr) -> ast.Target:
        steps: list[ast.Step] = []
        node = expr
        while True:
            if isinstance(node, ast.Field):
                steps.append(ast.Step(node.line, node.column, "field", name=node.name))
                node = node.target
            elif isinstance(node, ast.Index):
                kind = "brace" if node.brace else "paren"
                steps.append(ast.Step(node.line, node.column, kind, args=node.args))
                node = node.target
            elif isinstance(node, ast.Name):
                return ast.Target(node.line, node.column, node.name, tuple(reversed(steps)))
            else:
                raise MFileError(
                    "only a variable, a field or an indexed element can be assigned",
                    self.source, node.line, node.column,
                )

    # -- expressions ---------------------------------------------------------------
    def expr(self) -> ast.Expr:
        return self.binary(1)

    def element_break(self, tok: Token) -> bool:
        """In brackets, ``a -b`` is two elements: a sign after a space and before none."""
        if not (self.in_matrix() and tok.space_before and tok.text in ("+", "-")):
            return False
        return not self.peek().space_before

    def binary(self, min_prec: int) -> ast.Expr:
        left = self.unary()
        while True:
            tok = self.tok
            prec = _BINARY.get(tok.text) if tok.kind == "op" else None
            if prec is None or prec < min_prec or self.element_break(tok):
                return left
            self.advance()
            if tok.text == ":":
                second = self.binary(prec + 1)
                if self.is_op(":") and not self.element_break(self.tok):
                    self.advance()
                    stop = self.binary(prec + 1)
                    depth = ast.node_depth(left, second, stop)
                    left = ast.Range(tok.line, tok.column, depth, left, second, stop)
                else:
                    depth = ast.node_depth(left, second)
                    left = ast.Range(tok.line, tok.column, depth, left, None, second)
            else:
                right = self.binary(prec + 1)
                depth = ast.binary_depth(left, right)
                left = ast.Binary(tok.line, tok.column, depth, tok.text, left, right)
            self.check(left)

    def unary(self) -> ast.Expr:
        tok = self.tok
        if tok.kind == "op" and tok.text in _PREFIX:
            self.advance()
            self.enter(tok)
            operand = self.unary_operand()
            self.leave()
            return self.check(ast.Unary(tok.line, tok.column, operand.depth + 1, tok.text, operand))
        return self.power()

    def unary_operand(self) -> ast.Expr:
        # "-a^b" is -(a^b) but "-a*b" is (-a)*b: a prefix binds looser than ^ only.
        if self.tok.kind == "op" and self.tok.text in _PREFIX:
            return self.unary()
        return self.power()

    def power(self) -> ast.Expr:
        base = self.postfix()
        while True:
            tok = self.tok
            if tok.kind != "op":
                return base
            if tok.text in ("^", ".^"):
                self.advance()
                exponent = self.exponent()
                depth = ast.binary_depth(base, exponent)
                base = self.check(ast.Binary(tok.line, tok.column, depth, tok.text, base, exponent))
            elif tok.text in ("'", ".'"):
                self.advance()
                base = self.check(ast.Postfix(tok.line, tok.column, base.depth + 1, tok.text, base))
            else:
                return base

    def exponent(self) -> ast.Expr:
        tok = self.tok
        if tok.kind == "op" and tok.text in _PREFIX:  # 2^-1
            self.advance()
            self.enter(tok)
            operand = self.exponent()
            self.leave()
            return self.check(ast.Unary(tok.line, tok.column, operand.depth + 1, tok.text, operand))
        return self.postfix()

    def postfix(self) -> ast.Expr:
        node = self.primary()
        if not isinstance(node, ast.Name):
            return node
        while True:
            tok = self.tok
            if tok.kind != "op" or (self.in_matrix() and tok.space_before):
                return node
            if tok.text in ("(", "{"):
                args = self.arguments(tok)
                depth = ast.node_depth(node, *args)
                node = ast.Index(node.line, node.column, depth, node, args, tok.text == "{")
            elif tok.text == ".":
                self.advance()
                name = self.tok
                if self.is_op("("):
                    raise self.error("dynamic field names 's.(name)' are not supported",
                                     name, "dynamic field")
                if name.kind not in ("name", "keyword"):
                    raise self.error(f"expected a field name after '.', found {_describe(name)}")
                self.advance()
                node = ast.Field(node.line, node.column, node.depth + 1, node, name.text)
            else:
                return node
            self.check(node)

    def arguments(self, open_tok: Token) -> tuple[ast.Expr, ...]:
        closing = ")" if open_tok.text == "(" else "}"
        self.advance()
        self.enter(open_tok)
        self.contexts.append("paren")
        self.index_depth += 1
        args: list[ast.Expr] = []
        if self.is_op(closing):
            self.advance()
        else:
            while True:
                tok = self.tok
                nxt = self.peek()
                if self.is_op(":") and nxt.kind == "op" and nxt.text in (",", closing):
                    self.advance()
                    args.append(ast.Colon(tok.line, tok.column, 1))
                else:
                    args.append(self.expr())
                if self.is_op(","):
                    self.advance()
                    continue
                self.expect(closing, f"to close the '{open_tok.text}' of line {open_tok.line}")
                break
        self.index_depth -= 1
        self.contexts.pop()
        self.leave()
        return tuple(args)

    def primary(self) -> ast.Expr:
        tok = self.tok
        if tok.kind == "number":
            self.advance()
            return ast.Number(tok.line, tok.column, 1, tok.value)
        if tok.kind == "string":
            self.advance()
            return ast.String(tok.line, tok.column, 1, tok.text, tok.value == 1.0)
        if tok.kind == "name":
            self.advance()
            return ast.Name(tok.line, tok.column, 1, tok.text)
        if tok.kind == "keyword" and tok.text == "end" and self.index_depth > 0:
            self.advance()
            return ast.End(tok.line, tok.column, 1)
        if self.is_op("("):
            self.advance()
            self.enter(tok)
            self.contexts.append("paren")
            node = self.expr()
            self.expect(")", f"to close the '(' of line {tok.line}")
            self.contexts.pop()
            self.leave()
            return node
        if self.is_op("[") or self.is_op("{"):
            return self.literal(tok)
        if tok.kind == "command":
            raise self.error(f"unexpected {_describe(tok)}")
        raise self.error(f"unexpected {_describe(tok)} in an expression")

    def literal(self, open_tok: Token) -> ast.Expr:
        closing = "]" if open_tok.text == "[" else "}"
        self.advance()
        self.enter(open_tok)
        self.contexts.append("matrix")
        rows: list[tuple[ast.Expr, ...]] = []
        row: list[ast.Expr] = []
        separated = True  # a comma (or the start of the row) precedes
        while True:
            tok = self.tok
            if self.is_op(closing):
                self.advance()
                break
            if tok.kind == "eof":
                raise self.error(f"'{open_tok.text}' is never closed by '{closing}'", open_tok)
            if tok.kind == "newline" or self.is_op(";"):
                if row:
                    rows.append(tuple(row))
                row, separated = [], True
                self.advance()
                continue
            if self.is_op(","):
                if separated:
                    raise self.error("unexpected ',' (empty element)")
                self.advance()
                separated = True
                continue
            if not separated and not tok.space_before:
                raise self.error(
                    f"unexpected {_describe(tok)}: separate elements with ',' or a space"
                )
            row.append(self.expr())
            separated = False
        if row:
            rows.append(tuple(row))
        self.contexts.pop()
        self.leave()
        depth = ast.node_depth(*(e for r in rows for e in r))
        cls = ast.Matrix if closing == "]" else ast.CellArray
        return self.check(cls(open_tok.line, open_tok.column, depth, tuple(rows)))


def parse(text: str, source: str = "<string>", limits: Limits | None = None) -> ast.Program:
    """Parse a MATLAB script of the supported subset.

    Parameters
    ----------
    text:
        The source code.
    source:
        File name used in error messages.
    limits:
        Resource limits (:class:`Limits` defaults when omitted).

    Returns
    -------
    satdyn.legacy.mlang.ast.Program
        The syntax tree.

    Raises
    ------
    satdyn.errors.MFileError
        On syntax outside the subset (naming the construct, e.g. ``while``), or past
        a limit.

    Examples
    --------
    >>> program = parse("x = [1 -2];")
    >>> [len(row) for row in program.body[0].value.rows]
    [2]
    >>> parse("y = -2^2;").body[0].value.op
    '-'
    """
    limits = limits or Limits()
    try:
        tokens = tokenize(text, source, limits)
        return _Parser(tokens, source, limits).program()
    except MFileError:
        raise
    except RecursionError:  # pragma: no cover - the nesting limit comes first
        raise MFileError("nested too deeply", source, None, None, "nesting") from None
    except Exception as err:  # pragma: no cover - a safety net: no traceback for any input
        raise MFileError(f"internal error while parsing ({type(err).__name__}: {err}); "
                         "please report it", source) from err

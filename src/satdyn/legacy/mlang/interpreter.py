"""Interpreter of the MATLAB subset: runs a parsed script into a :class:`Workspace`.

The interpreter only evaluates the syntax tree: it never calls Python's ``eval``
or ``exec`` and never opens a file (reading sub-files is the caller's business).
Every statement, evaluated node, allocation and element operation is counted
against a shared :class:`~.limits.Budget`, so loops are bounded.

``global`` names are bound to a :class:`~.globals.Globals` shared with the other
files of the read and the caller; ``disp``, ``fprintf`` and ``warning`` write to an
:class:`~.printing.Output` (never to the screen); ``error`` stops the read with the
file's message; ``exist`` looks at the workspace only.

Besides the variables, the :class:`~.workspace.Workspace` records where each
variable path was last assigned (see :mod:`.workspace`).
"""

from __future__ import annotations

import difflib
from pathlib import Path

import numpy as np

from ...errors import MFileError
from . import ast
from . import indexing, operators, uncertain
from .builtins import BUILTINS, REFUSED, Builtin
from .globals import Globals
from .limits import Budget, EvalError, Limits
from .parser import parse
from .printing import Output, disp_text, display_text, sprintf
from .values import (
    EMPTY, Cell, Char, Struct, UMat, Value, as_text, describe, numel, shape_of, to_numeric, type_name,
)
from .workspace import Position, Workspace

__all__ = ["Position", "Workspace", "Interpreter", "run_source", "run_file", "read_source"]

_MAX_RECORDED = 1000  # a cell assignment to more elements records the whole cell
#: Commands a data file may use with command syntax (``clear all``, ``close all``, ``clc``).
_COMMANDS = frozenset({"clear", "clc", "close"})
#: ``clear`` forms that reach beyond the file's own variables.
_CLEAR_REFUSED = frozenset({"global", "functions", "classes", "java", "import", "mex"})


def _suggest(name: str, candidates, prefixes: bool = False) -> str:
    candidates = list(candidates)
    match = [c for c in candidates if c.lower() == name.lower()]
    match = match or difflib.get_close_matches(name, candidates, n=1, cutoff=0.6)
    if not match and prefixes:  # a field written in full: MB.mass for MB.m
        match = [c for c in candidates if name.startswith(c) or c.startswith(name)]
    return f"; did you mean '{match[0]}'?" if match else ""


def _label(node: ast.Expr) -> str:
    if isinstance(node, ast.Name):
        return node.name
    if isinstance(node, ast.Field):
        return f"{_label(node.target)}.{node.name}"
    if isinstance(node, ast.Index):
        inner = ",".join(
            f"{a.value:g}" if isinstance(a, ast.Number)
            else ":" if isinstance(a, ast.Colon) else "..."
            for a in node.args
        )
        opening, closing = ("{", "}") if node.brace else ("(", ")")
        return f"{_label(node.target)}{opening}{inner}{closing}"
    return "the value"


class Interpreter:
    """Runs programs of the MATLAB subset.

    Parameters
    ----------
    source:
        File name used in positions and error messages.
    limits:
        Resource limits (defaults when omitted).
    budget:
        Counters to share with other files of the same read (a new one when omitted).
    globals:
        The global variables shared with the other files of the same read and set
        by the caller (a new, empty set when omitted).
    output:
        Where ``disp``, ``fprintf`` and ``warning`` write (a new one when omitted).
    """

    def __init__(self, source: str, limits: Limits | None = None, budget: Budget | None = None,
                 *, globals: Globals | None = None, output: Output | None = None):
        self.source = source
        self.limits = limits or (budget.limits if budget else Limits())
        self.budget = budget or Budget(self.limits)
        self.globals = globals if globals is not None else Globals()
        self.output = output if output is not None else Output(self.limits.max_output)
        self.workspace = Workspace(source)
        self.variables = self.workspace.variables
        self.global_names: set[str] = set()
        self._functions = {
            "disp": Builtin("disp", self._disp, 1, 1, 0),
            "fprintf": Builtin("fprintf", self._fprintf, 1, 256, 1),
            "warning": Builtin("warning", self._warning, 1, 256, 0),
            "error": Builtin("error", self._error, 1, 256, 0),
            "exist": Builtin("exist", self._exist, 1, 2, 1),
            "clear": Builtin("clear", self._clear, 0, 256, 0),
            "clc": Builtin("clc", lambda args, nargout, budget: [EMPTY], 0, 0, 0),  # the screen: nothing to do
            "close": Builtin("close", lambda args, nargout, budget: [EMPTY], 0, 256, 0),  # no figures
        }
        self._ends: list[tuple[tuple[int, int], int, int]] = []
        self._eval = {
            ast.Number: lambda n: np.array([[n.value]]),
            ast.String: lambda n: Char.from_text(n.text),
            ast.Name: self._name,
            ast.Colon: self._colon,
            ast.End: self._end,
            ast.Unary: lambda n: operators.unary(n.op, self.eval(n.operand), self.budget),
            ast.Postfix: lambda n: operators.transpose(self.eval(n.operand), self.budget),
            ast.Binary: self._binary,
            ast.Range: self._range,
            ast.Matrix: self._matrix,
            ast.CellArray: self._cell_array,
            ast.Index: self._index,
            ast.Field: self._field,
        }

    # -- statements --------------------------------------------------------------------
    def run(self, program: ast.Program) -> Workspace:
        """Execute ``program`` and return the workspace it leaves.

        Raises
        ------
        satdyn.errors.MFileError
            On any runtime error or limit, with the position of the construct.
        """
        self._block(program.body)
        return self.workspace

    def _block(self, body: tuple[ast.Stmt, ...]) -> None:
        for stmt in body:
            try:
                self.execute(stmt)
            except MFileError:
                raise
            except EvalError as err:
                raise self.error(err.message, stmt, err.construct) from None
            except RecursionError:
                raise self.error("nested too deeply", stmt, "nesting") from None
            except Exception as err:  # a safety net: no Python traceback for any input
                raise self.error(
                    f"internal error while evaluating this statement ({type(err).__name__}: "
                    f"{err}); please report it", stmt,
                ) from err

    def error(self, message: str, node: ast.Node, construct: str | None = None) -> MFileError:
        """An :class:`MFileError` at the position of ``node``."""
        return MFileError(message, self.source, node.line, node.column, construct)

    def execute(self, stmt: ast.Stmt) -> None:
        """Execute one statement."""
        self.budget.statement()
        if isinstance(stmt, ast.Assign):
            if len(stmt.targets) == 1:
                values = [self.eval(stmt.value)]
            else:
                values = self._outputs(stmt.value, len(stmt.targets))
            for target, value in zip(stmt.targets, values):
                if target.name != "~":
                    self.assign(target, value)
            if stmt.echo:  # no ';': MATLAB shows each variable assigned, whole
                for target in stmt.targets:
                    if target.name != "~":
                        self.output.write(display_text(target.name, self.variables[target.name], self.budget))
        elif isinstance(stmt, ast.ExprStmt):
            expr = stmt.expr
            call = None
            if isinstance(expr, ast.Index) and isinstance(expr.target, ast.Name) \
                    and expr.target.name not in self.variables:
                call = (expr.target.name, expr.target, expr.args, expr.brace)
            elif isinstance(expr, ast.Name) and expr.name not in self.variables:
                call = (expr.name, expr, (), False)
            if call is not None:  # a function called as a statement asks for no output
                self.budget.operation()
                values = self._call(call[0], call[1], call[2], 0, call[3])
                fn = self._functions.get(call[0]) or BUILTINS.get(call[0])
                if fn is not None and fn.max_out == 0:
                    return
                value = values[0]
            else:
                value = self.eval(expr)
            name = expr.name if isinstance(expr, ast.Name) and expr.name in self.variables else "ans"
            if name == "ans":
                self.variables["ans"] = value
                self.workspace.record(("ans",), Position(self.source, stmt.line, stmt.column))
            if stmt.echo:
                self.output.write(display_text(name, value, self.budget))
        elif isinstance(stmt, ast.Command) and stmt.name in _COMMANDS:
            self.budget.operation()
            self._call(stmt.name, stmt, (), 0, words=stmt.words.split())
        elif isinstance(stmt, ast.Command):
            reason = REFUSED.get(stmt.name, "is not supported")
            raise self.error(
                f"command syntax '{stmt.name} {stmt.words}' is not supported ('{stmt.name}' "
                f"{reason})", stmt, stmt.name,
            )
        elif isinstance(stmt, ast.If):
            for condition, body in stmt.clauses:
                if self._truth(condition):
                    self._block(body)
                    return
            self._block(stmt.orelse)
        elif isinstance(stmt, ast.For):
            self._for(stmt)
        elif isinstance(stmt, ast.Global):
            self._global(stmt)
        else:  # pragma: no cover - the parser makes no other statement
            raise self.error(f"unsupported statement {type(stmt).__name__}", stmt)

    def assign(self, target: ast.Target, value: Value) -> None:
        """``target = value``, creating structs and cells and growing arrays as needed."""
        position = Position(self.source, target.line, target.column)
        current = self.variables.get(target.name)
        new, tails = self._assign_into(current, target.steps, 0, value, target.name)
        self._set(target.name, new)
        for tail in tails:
            self.workspace.record((target.name,) + tail, position)

    def _set(self, name: str, value: Value) -> None:
        self.variables[name] = value
        if name in self.global_names:
            self.globals.set(name, value)

    def _truth(self, node: ast.Expr) -> bool:
        """MATLAB's truth of an ``if`` condition: not empty and every element nonzero."""
        value = self.eval(node)
        if isinstance(value, (Cell, Struct)):
            raise self.error(f"the condition must be numeric or logical; got "
                             f"{describe(value)}", node, "if")
        a = to_numeric(value, "condition")
        if a.dtype != bool and np.isnan(a).any():
            raise self.error("the condition is NaN, which cannot be converted to a logical "
                             "value", node, "if")
        return bool(a.size) and bool(np.all(a != 0))

    def _for(self, stmt: ast.For) -> None:
        """``for var = values``: one iteration per column of ``values``."""
        values = self.eval(stmt.values)
        position = Position(self.source, stmt.line, stmt.column)
        if isinstance(values, Struct):
            columns = [values]
        else:
            m, n = shape_of(values)
            columns = []
            if m * n:
                self.budget.charge(m * n, "for loop")
                for k in range(n):
                    if isinstance(values, np.ndarray):
                        columns.append(values[:, k:k + 1])
                    elif isinstance(values, Char):
                        columns.append(Char(values.codes[:, k:k + 1]))
                    elif isinstance(values, UMat):
                        columns.append(uncertain.make(values.items[:, k:k + 1]))
                    else:
                        columns.append(Cell(values.items[:, k:k + 1]))
        if not columns:
            self._set(stmt.var, EMPTY)
            self.workspace.record((stmt.var,), position)
        for column in columns:
            self._set(stmt.var, column)
            self.workspace.record((stmt.var,), position)
            self._block(stmt.body)

    def _global(self, stmt: ast.Global) -> None:
        for name in stmt.names:
            if name in self.global_names:
                continue
            if name in self.variables:
                raise self.error(
                    f"'{name}' already has a value in this file: declare it with 'global "
                    f"{name}' before assigning it", stmt, "global",
                )
            self.globals.declare(name, self.source)
            self.global_names.add(name)
            value = self.globals.get(name)
            self.globals.set(name, value)
            self.variables[name] = value
            self.workspace.record((name,), Position(self.source, stmt.line, stmt.column))

    def _assign_into(self, current, steps, k, rhs, label):
        if k == len(steps):
            return rhs, [()]
        step = steps[k]
        vacant = current is None or (isinstance(current, np.ndarray) and current.shape == (0, 0))
        if step.kind == "field":
            if vacant:
                current = Struct()
            if not isinstance(current, Struct):
                raise EvalError(
                    f"cannot set field '{step.name}': {label} is a {type_name(current)}, "
                    "not a struct", "field",
                )
            child = current.fields.get(step.name)
            new, tails = self._assign_into(child, steps, k + 1, rhs, f"{label}.{step.name}")
            return current.with_field(step.name, new), [(step.name,) + t for t in tails]
        if step.kind == "brace":
            if vacant:
                current = Cell.empty()
            if not isinstance(current, Cell):
                raise EvalError(
                    f"brace indexing '{{}}' needs a cell array; {label} is a {type_name(current)}",
                    "brace index",
                )
            args = self._index_args(step.args, current.items.shape)
            probe = np.empty((1, 1), dtype=object)
            items, pos = indexing.write(current.items, args, probe, self.budget, label)
            if pos.size != 1:
                raise EvalError(
                    f"{label}{{...}} = ...: the index must select exactly one cell; "
                    f"it selects {pos.size}", "brace index",
                )
            r, c = np.unravel_index(int(pos[0]), items.shape, order="F")
            inside = r < current.items.shape[0] and c < current.items.shape[1]
            old = current.items[r, c] if inside else None
            new, tails = self._assign_into(old, steps, k + 1, rhs, f"{label}{{{int(pos[0]) + 1}}}")
            items[r, c] = new
            return Cell(items), [(int(pos[0]) + 1,) + t for t in tails]
        # "paren"
        args = self._index_args(step.args, shape_of(current) if current is not None else (0, 0))
        if k + 1 < len(steps) or isinstance(current, Struct) or isinstance(rhs, Struct):
            # s(1).a and s(1) = t are the scalar struct s itself; other indices would
            # make a struct array.
            first = all(a is not indexing.COLON and a.size == 1 and a.dtype != bool
                        and float(a.flat[0]) == 1 for a in args)
            if first and (vacant or isinstance(current, Struct)):
                return self._assign_into(None if vacant else current, steps, k + 1, rhs, label)
            raise EvalError("struct arrays (s(i).field) are not supported; use a cell array "
                            "s{i}.field", "struct array")
        return self._assign_elements(current, vacant, args, rhs, label)

    def _assign_elements(self, current, vacant, args, rhs, label):
        if isinstance(current, Cell) or (vacant and isinstance(rhs, Cell)):
            items = current.items if isinstance(current, Cell) else np.empty((0, 0), dtype=object)
            if not isinstance(rhs, Cell):
                raise EvalError(
                    f"{label}(...) = ...: a cell array takes a cell value in '()' "
                    f"(use {label}{{...}} to set a cell's content)", "index",
                )
            new, pos = indexing.write(items, args, rhs.items, self.budget, label)
            if pos.size > _MAX_RECORDED:
                return Cell(new), [()]
            return Cell(new), [(int(p) + 1,) for p in pos]
        if isinstance(rhs, Cell):
            raise EvalError(f"{label}(...) = ...: cannot put a cell into a {type_name(current)}",
                            "index")
        if isinstance(current, UMat) or isinstance(rhs, UMat):
            return uncertain.write(current, args, rhs, self.budget, label), [()]
        values = to_numeric(rhs, "assignment")
        if isinstance(rhs, np.ndarray) and rhs.shape == (0, 0):
            base = EMPTY if current is None else to_numeric(current, "assignment")
            count = indexing.read(base, args, self.budget).size if base.size else 0
            if count:
                raise EvalError(f"deleting elements ({label}(...) = []) is not supported",
                                "deletion")
            return (EMPTY if current is None else current), [()]
        is_char = isinstance(current, Char) or (current is None and isinstance(rhs, Char))
        base = EMPTY if current is None else to_numeric(current, "assignment")
        both_bool = base.dtype == bool and values.dtype == bool and current is not None
        dtype = bool if both_bool else float
        new, _ = indexing.write(base.astype(dtype), args, values.astype(dtype), self.budget, label)
        if is_char:
            self.budget.check_string(new.size, label)
            return Char(new), [()]
        return new, [()]

    # -- expressions ---------------------------------------------------------------------
    def eval(self, node: ast.Expr) -> Value:
        """The value of an expression."""
        try:
            self.budget.operation()
            return self._eval[type(node)](node)
        except EvalError as err:
            raise self.error(err.message, node, err.construct) from None

    def _name(self, node: ast.Name) -> Value:
        value = self.variables.get(node.name)
        if value is not None:
            return value
        return self._call(node.name, node, (), 1)[0]

    def _colon(self, node: ast.Colon) -> Value:
        raise EvalError("':' alone is only valid as an index", ":")

    def _end(self, node: ast.End) -> Value:
        if not self._ends:
            raise EvalError("'end' is only valid inside the index of a variable", "end")
        shape, k, n = self._ends[-1]
        return np.array([[float(indexing.end_value(shape, k, n))]])

    def _binary(self, node: ast.Binary) -> Value:
        spine = []
        while isinstance(node, ast.Binary):  # left-deep chains without recursion
            spine.append(node)
            node = node.left
        value = self.eval(node)
        for b in reversed(spine):
            try:
                if b.op in ("&&", "||"):
                    left = operators.scalar_truth(value, b.op)
                    if left == (b.op == "||"):
                        value = np.array([[left]])
                    else:
                        value = np.array([[operators.scalar_truth(self.eval(b.right), b.op)]])
                else:
                    value = operators.binary(b.op, value, self.eval(b.right), self.budget)
            except EvalError as err:
                raise self.error(err.message, b, err.construct) from None
        return value

    def _range(self, node: ast.Range) -> Value:
        start = self.eval(node.start)
        step = None if node.step is None else self.eval(node.step)
        return operators.colon(start, step, self.eval(node.stop), self.budget)

    def _matrix(self, node: ast.Matrix) -> Value:
        rows = [[self.eval(e) for e in row] for row in node.rows]
        return operators.concatenate(rows, self.budget)

    def _cell_array(self, node: ast.CellArray) -> Value:
        rows = [[self.eval(e) for e in row] for row in node.rows]
        return operators.cell_literal(rows, self.budget)

    def _index_args(self, nodes, shape) -> list:
        args = []
        for k, node in enumerate(nodes):
            if isinstance(node, ast.Colon):
                args.append(indexing.COLON)
                continue
            self._ends.append((shape, k, len(nodes)))
            try:
                value = self.eval(node)
            finally:
                self._ends.pop()
            if not isinstance(value, np.ndarray):
                raise EvalError(f"an index must be numeric or logical; got {type_name(value)}",
                                "index")
            args.append(value)
        return args

    def _index(self, node: ast.Index) -> Value:
        target = node.target
        if isinstance(target, ast.Name) and target.name not in self.variables:
            return self._call(target.name, target, node.args, 1, node.brace)[0]
        value = self.eval(target)
        args = self._index_args(node.args, shape_of(value))
        if node.brace:
            if not isinstance(value, Cell):
                raise EvalError(
                    f"brace indexing '{{}}' needs a cell array; {_label(target)} is a "
                    f"{type_name(value)}", "brace index",
                )
            selected = indexing.read(value.items, args, self.budget)
            if selected.size != 1:
                raise EvalError(
                    f"{_label(node)} must select exactly one cell; it selects {selected.size} "
                    "(comma-separated lists are not supported)", "brace index",
                )
            item = selected.flat[0]
            return EMPTY if item is None else item
        if isinstance(value, np.ndarray):
            return indexing.read(value, args, self.budget)
        if isinstance(value, Char):
            return Char(indexing.read(value.codes, args, self.budget))
        if isinstance(value, Cell):
            return Cell(indexing.read(value.items, args, self.budget))
        if isinstance(value, UMat):
            return uncertain.read(value, args, self.budget)
        indexing.read(np.zeros((1, 1)), args, self.budget)  # checks the index is 1
        return value

    def _field(self, node: ast.Field) -> Value:
        value = self.eval(node.target)
        if not isinstance(value, Struct):
            raise EvalError(
                f"cannot read field '{node.name}': {_label(node.target)} is a "
                f"{type_name(value)}, not a struct", "field",
            )
        if node.name not in value.fields:
            raise EvalError(
                f"{_label(node.target)} has no field '{node.name}'"
                f"{_suggest(node.name, value.fields, prefixes=True)}", "field",
            )
        return value.fields[node.name]

    def _outputs(self, expr: ast.Expr, nargout: int) -> list[Value]:
        if isinstance(expr, ast.Index) and isinstance(expr.target, ast.Name) \
                and expr.target.name not in self.variables:
            return self._call(expr.target.name, expr.target, expr.args, nargout, expr.brace)
        if isinstance(expr, ast.Name) and expr.name not in self.variables:
            return self._call(expr.name, expr, (), nargout)
        raise self.error(f"only a function call can give {nargout} outputs", expr)

    def _call(self, name, node, arg_nodes, nargout, brace=False, words=None) -> list[Value]:
        if name in REFUSED:
            raise self.error(f"'{name}' {REFUSED[name]}", node, name)
        fn = self._functions.get(name) or BUILTINS.get(name)
        if fn is None:
            hint = _suggest(name, list(self.variables) + list(BUILTINS) + list(self._functions))
            raise self.error(f"undefined function or variable '{name}'{hint}", node, name)
        if brace:
            raise self.error(f"'{name}' is a function: it cannot be indexed with '{{}}'", node,
                             name)
        # command syntax (clear a b): the words are char arguments
        args = [Char.from_text(w) for w in words] if words is not None else [self.eval(a) for a in arg_nodes]
        if not fn.min_args <= len(args) <= fn.max_args:
            expected = (f"{fn.min_args}" if fn.min_args == fn.max_args
                        else f"{fn.min_args} to {fn.max_args}")
            raise self.error(
                f"{name}() takes {expected} argument{'s' if fn.max_args != 1 else ''}; "
                f"got {len(args)}", node, name,
            )
        if nargout > fn.max_out:
            if fn.max_out == 0:
                raise self.error(f"{name}() gives no output value", node, name)
            raise self.error(f"{name}() gives at most {fn.max_out} output(s); {nargout} asked",
                             node, name)
        # every builtin reads its arguments at least once: charged before it runs, a cell's
        # and a text's elements at the cost of the Python steps that visit them one by one
        self.budget.charge(sum(numel(a) * _VISIT_COST.get(type(a), 1) for a in args), f"{name}()")
        try:
            return fn.fn(args, nargout, self.budget)
        except EvalError as err:
            raise self.error(err.message, node, err.construct or name) from None
        except (ArithmeticError, ValueError, np.linalg.LinAlgError) as err:
            # numpy's own refusal of arguments outside what it can compute (an overflowing
            # size, an SVD of NaN): the builtin's error, as MATLAB would give one
            raise self.error(f"{name}(): cannot compute this for these arguments "
                             f"({_first_line(err)})", node, name) from None

    # -- functions that print or look at the workspace ---------------------------------------
    def _clear(self, args, nargout, budget):
        """``clear``, ``clear all``, ``clear variables``, ``clear a b``: remove variables from this file's
        workspace (a global stays global: what the caller gave is kept, as for a script that ``clear``-s
        its own variables)."""
        names = [as_text(a, "clear() argument") for a in args]
        if any(n.startswith("-") or n in _CLEAR_REFUSED for n in names):
            bad = next(n for n in names if n.startswith("-") or n in _CLEAR_REFUSED)
            raise EvalError(f"'clear {bad}' is not supported in a data file (clear, clear all, "
                            "clear variables or clear NAME ...)", "clear")
        if not names or names[0] in ("all", "variables"):
            names = list(self.variables)
        for name in names:
            self.workspace.forget(name)
            self.global_names.discard(name)
        return [EMPTY]

    def _disp(self, args, nargout, budget):
        self.output.write(disp_text(args[0], budget))
        return [EMPTY]

    def _fprintf(self, args, nargout, budget):
        first = args[0]
        if isinstance(first, np.ndarray) and len(args) >= 1 and not isinstance(first, Char):
            if first.size == 1 and float(first.flat[0]) in (1.0, 2.0) and len(args) >= 2:
                args = args[1:]  # fprintf(1, ...) and fprintf(2, ...): the screen
            else:
                raise EvalError("fprintf(): writing to a file is not allowed in a data file "
                                "(only fprintf(format, ...) or fprintf(1, format, ...))",
                                "fprintf")
        text = sprintf(as_text(args[0], "fprintf() format"), args[1:], budget)
        self.output.write(text)
        return [np.array([[float(len(text.encode("utf-8")))]])]

    def _message(self, args, budget, name):
        texts = [a for a in args]
        if len(texts) >= 2 and isinstance(texts[0], Char) and ":" in texts[0].text \
                and " " not in texts[0].text and "%" not in texts[0].text:
            texts = texts[1:]  # error('pkg:id', 'message', ...): the identifier is dropped
        if not isinstance(texts[0], Char):
            raise EvalError(f"{name}(): the message must be text; got {describe(texts[0])}", name)
        if len(texts) == 1:
            return texts[0].text  # a single argument is not a format (no escapes either)
        return sprintf(texts[0].text, texts[1:], budget)

    def _warning(self, args, nargout, budget):
        if len(args) == 1 and isinstance(args[0], Char) and args[0].text in ("on", "off"):
            return [EMPTY]  # warning('off') and warning('on'): nothing to do here
        self.output.write(f"Warning: {self._message(args, budget, 'warning')}\n")
        return [EMPTY]

    def _error(self, args, nargout, budget):
        raise EvalError(f"error() in the data file: {self._message(args, budget, 'error')}",
                        "error")

    def _exist(self, args, nargout, budget):
        name = as_text(args[0], "exist()")
        kind = as_text(args[1], "exist()") if len(args) > 1 else None
        if kind not in (None, "var", "builtin"):
            raise EvalError(f"exist(name, '{kind}') would look for files, which a data file "
                            "may not do; use exist(name) or exist(name, 'var')", "exist")
        if kind in (None, "var") and name in self.variables:
            return [np.array([[1.0]])]
        if kind in (None, "builtin") and (name in BUILTINS or name in self._functions):
            return [np.array([[5.0]])]
        return [np.array([[0.0]])]


def read_source(path: str | Path, limits: Limits | None = None) -> str:
    """The text of a data file, refusing anything but a regular file within the size limit.

    The text is decoded as UTF-8, or Latin-1 when it is not valid UTF-8 (files
    written by MATLAB on Windows).

    Raises
    ------
    satdyn.errors.MFileError
        When the file cannot be read or is too large.

    Examples
    --------
    >>> import pathlib, tempfile
    >>> path = pathlib.Path(tempfile.mkdtemp()) / "big.m"
    >>> _ = path.write_text("x = 1;\\n" * 100)
    >>> try:
    ...     read_source(path, Limits(max_file_bytes=50))
    ... except MFileError as err:
    ...     print(err.line, err.column, err.message)
    8 2 data file is larger than the limit of 50 bytes
    """
    limits = limits or Limits()
    path = Path(path)
    try:
        if not path.is_file():
            what = "does not exist" if not path.exists() else "is not a regular file"
            raise MFileError(f"data file {what}", str(path))
        with path.open("rb") as f:
            data = f.read(limits.max_file_bytes + 1)
    except OSError as err:
        raise MFileError(f"cannot read the data file: {err.strerror or err}", str(path)) from err
    if len(data) > limits.max_file_bytes:
        cut = limits.max_file_bytes
        line = data.count(b"\n", 0, cut) + 1
        column = cut - (data.rfind(b"\n", 0, cut) + 1) + 1
        raise MFileError(f"data file is larger than the limit of {cut} bytes", str(path), line,
                         column, "file size limit")
    try:
        text = data.decode("utf-8")
    except UnicodeDecodeError:
        text = data.decode("latin-1")
    return text[1:] if text.startswith("\ufeff") else text


def run_source(text: str, source: str = "<string>", limits: Limits | None = None,
               budget: Budget | None = None, *, globals: Globals | None = None,
               output: Output | None = None) -> Workspace:
    """Parse and run MATLAB source text.

    Parameters
    ----------
    text:
        The script.
    source:
        File name used in positions and error messages.
    limits:
        Resource limits (defaults when omitted).
    budget:
        Counters shared with other files of the same read.
    globals:
        Global variables shared with the other files of the read (and the caller).
    output:
        Where the script's ``disp``/``fprintf`` text goes.

    Returns
    -------
    Workspace
        The variables the script leaves, with where each was assigned.

    Raises
    ------
    satdyn.errors.MFileError
        On syntax outside the subset, a runtime error or a limit.

    Examples
    --------
    >>> ws = run_source("SA{2}.P = [0; 1; 0]; v = antisym([1 2 3])^2;")
    >>> ws.variables["SA"]
    Cell(1x2)
    >>> ws.variables["v"][0].tolist()
    [-13.0, 2.0, 3.0]
    """
    limits = limits or (budget.limits if budget else Limits())
    if len(text) > limits.max_file_bytes:
        raise MFileError(f"source is larger than the limit of {limits.max_file_bytes} characters",
                         source, None, None, "file size limit")
    program = parse(text, source, limits)
    return Interpreter(source, limits, budget, globals=globals, output=output).run(program)


def run_file(path: str | Path, limits: Limits | None = None,
             budget: Budget | None = None, *, globals: Globals | None = None,
             output: Output | None = None) -> Workspace:
    """Read, parse and run a ``.m`` data file (see :func:`run_source`).

    Examples
    --------
    >>> import pathlib, tempfile
    >>> path = pathlib.Path(tempfile.mkdtemp()) / "hub.m"
    >>> _ = path.write_text("MB.m = 905.6290;\\nMB.cg = [0.0063; -0.0200; 1.7744];\\n")
    >>> ws = run_file(path)
    >>> ws.variables["MB"].fields["m"], ws.position(("MB", "cg")).line
    (array([[905.629]]), 2)
    """
    limits = limits or (budget.limits if budget else Limits())
    return run_source(read_source(path, limits), str(path), limits, budget, globals=globals,
                      output=output)


#: Work charged per element of a builtin's argument: numpy arrays 1, the elements that
#: builtins visit in Python (cells, the characters of a text) about as much as that many
#: numpy element operations.
_VISIT_COST = {Cell: 100, Char: 10}


def _first_line(err: Exception) -> str:
    text = str(err).strip().splitlines()
    return (text[0] if text else type(err).__name__)[:200]

"""Resource limits of the MATLAB-subset interpreter, and the budget that enforces them.

A data file is untrusted input: it must not be able to make the reader loop, recurse
or allocate without bound.  Every limit below is checked *before* the work or the
allocation it guards, and hitting one raises :class:`satdyn.errors.MFileError`
with the position of the offending construct.
"""

from __future__ import annotations

from dataclasses import dataclass

__all__ = ["Limits", "Budget", "EvalError"]


@dataclass(frozen=True)
class Limits:
    """Upper bounds on what one read of a data file (with its sub-files) may use.

    Attributes
    ----------
    max_file_bytes:
        Size of one ``.m`` file.
    max_tokens:
        Tokens in one file.
    max_depth:
        Nesting of one expression or assignment target (parentheses, brackets,
        unary operators, index and field chains).
    max_statements:
        Statements executed, all files together.
    max_operations:
        Expression nodes evaluated, all files together.
    max_elements:
        Elements of any one array (numeric, char or cell), checked before allocating.
    max_work:
        Element operations (copies, element-wise arithmetic, ``n^3`` for a matrix
        product, inverse or determinant), all files together.
    max_string_length:
        Characters of one string literal or char array.
    max_file_depth:
        Nesting of sub-files (``SA{i}.filename``).
    max_bodies:
        Appendages in the whole tree of sub-assemblies (the same sub-file used
        several times counts each time).
    max_output:
        Characters printed (``disp``, ``fprintf``, ``warning``), all files together.
    max_yaml_bytes:
        Size of one YAML description file (characters).
    max_yaml_nodes:
        Values (mappings, lists, scalars) of one YAML document once its aliases are
        expanded, counted before anything is built.
    max_yaml_depth:
        Nesting of one YAML document.
    """

    max_file_bytes: int = 1_000_000
    max_tokens: int = 200_000
    max_depth: int = 64
    max_statements: int = 100_000
    max_operations: int = 1_000_000
    max_elements: int = 1_000_000
    max_work: int = 50_000_000
    max_string_length: int = 100_000
    max_file_depth: int = 32
    max_bodies: int = 10_000
    max_output: int = 1_000_000
    max_yaml_bytes: int = 64_000_000
    max_yaml_nodes: int = 10_000_000
    max_yaml_depth: int = 200


class EvalError(Exception):
    """A runtime error without a position yet.

    Raised by the value, operator and builtin code; the interpreter adds the
    file, line and column of the node being evaluated and re-raises it as
    :class:`satdyn.errors.MFileError`.
    """

    def __init__(self, message: str, construct: str | None = None):
        super().__init__(message)
        self.message = message
        self.construct = construct


class Budget:
    """Counters shared by every file of one read, checked against :class:`Limits`.

    Parameters
    ----------
    limits:
        The limits to enforce.
    """

    def __init__(self, limits: Limits):
        self.limits = limits
        self.statements = 0
        self.operations = 0
        self.work = 0

    def statement(self) -> None:
        """Count one executed statement."""
        self.statements += 1
        if self.statements > self.limits.max_statements:
            raise EvalError(
                f"too many statements executed (limit {self.limits.max_statements})",
                "statement limit",
            )

    def operation(self) -> None:
        """Count one evaluated expression node."""
        self.operations += 1
        if self.operations > self.limits.max_operations:
            raise EvalError(
                f"too many operations evaluated (limit {self.limits.max_operations})",
                "operation limit",
            )

    def charge(self, work: int, what: str) -> None:
        """Count ``work`` element operations of ``what`` before doing them."""
        self.work += max(int(work), 1)
        if self.work > self.limits.max_work:
            raise EvalError(
                f"{what}: too much computation for a data file "
                f"(limit {self.limits.max_work} element operations)",
                "work limit",
            )

    def check_elements(self, count: int, what: str) -> None:
        """Refuse an array of ``count`` elements made by ``what`` before it is allocated."""
        if count > self.limits.max_elements:
            raise EvalError(
                f"{what}: an array of {count} elements exceeds the limit of "
                f"{self.limits.max_elements} elements",
                "element limit",
            )

    def check_string(self, length: int, what: str) -> None:
        """Refuse a char array of ``length`` characters."""
        if length > self.limits.max_string_length:
            raise EvalError(
                f"{what}: a string of {length} characters exceeds the limit of "
                f"{self.limits.max_string_length} characters",
                "string limit",
            )

"""Arithmetic on uncertain elements: each one acts as the uncertain matrix (or system) it is.

``2 * ureal("k", 1)``, ``k * control.tf(...)`` or ``ultidyn(...) + 1`` turn the
element into an :class:`~satdyn.uncertain.system.UncertainMatrix` (an
``ultidyn``: an :class:`~satdyn.uncertain.system.UncertainSystem`) first.
"""

from __future__ import annotations

__all__ = ["Arithmetic"]


def _u(x):
    from .system import as_uncertain

    return as_uncertain(x)


def _binary(name):
    def op(self, other):
        return getattr(_u(self), name)(other)

    op.__name__ = name
    return op


class Arithmetic:
    """Operators of uncertain objects for an element (a mixin)."""

    __array_ufunc__ = None
    __array_priority__ = 1000

    __add__ = _binary("__add__")
    __radd__ = _binary("__radd__")
    __sub__ = _binary("__sub__")
    __rsub__ = _binary("__rsub__")
    __mul__ = _binary("__mul__")
    __rmul__ = _binary("__rmul__")
    __matmul__ = _binary("__matmul__")
    __rmatmul__ = _binary("__rmatmul__")
    __truediv__ = _binary("__truediv__")
    __rtruediv__ = _binary("__rtruediv__")

    def __neg__(self):
        return -_u(self)

    def inv(self):
        return _u(self).inv()

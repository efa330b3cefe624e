"""Uncertain elements: real parameters, complex parameters, unmodelled dynamics (MATLAB's atoms).

Each element is a named block of ``Delta`` over a normalised value:

* :func:`ureal`: a real parameter, ``d`` in [-1, 1] (the bilinear map of
  :class:`~satdyn.uncertain.parameters.Parameter`, the same as the uncertain
  numbers of descriptions);
* :func:`ucomplex`: a complex parameter ``nominal + radius d``, ``|d| <= 1``;
* :func:`ultidyn`: an unknown stable system ``bound * Delta(s)``, Delta p x q
  with ``||Delta||_inf <= 1`` (a full complex block at each frequency).

Every element has ``name``, ``kind`` ("real", "complex" or "full"), ``lft()``
(its value as an LFT of its block), ``normalise``/``denormalise`` and
``describe()``.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import pydantic

from ..core import lft
from ..description.uncertain import UncertainReal
from ..errors import ModelError
from .arithmetic import Arithmetic
from .parameters import Parameter

__all__ = ["ureal", "ucomplex", "ultidyn", "UComplex", "ULtiDyn", "kind_of"]


def ureal(name: str, nominal: float, *, percentage=None, range=None, plusminus=None) -> Parameter:  # noqa: A002
    """An uncertain real parameter, as MATLAB's ``ureal``.

    Give one of ``percentage`` (of ``|nominal|``), ``range=(low, high)`` or
    ``plusminus``; the two last ones also take ``(minus, plus)`` pairs.
    Without any, ``plusminus=1`` as in MATLAB.

    Examples
    --------
    >>> k = ureal("k", 1.0, percentage=20)
    >>> k.low, k.high
    (0.8, 1.2)
    """
    if percentage is None and range is None and plusminus is None:
        plusminus = 1.0
    try:
        spec = UncertainReal(name=name, nominal=nominal, percentage=percentage, range=range, plusminus=plusminus)
    except pydantic.ValidationError as err:
        problems = "; ".join(f"{'.'.join(str(x) for x in e['loc']) or name}: {e['msg']}" for e in err.errors())
        raise ModelError(f"ureal {name!r}: {problems}") from None
    return Parameter(spec, ())


@dataclass(frozen=True)
class UComplex(Arithmetic):
    """An uncertain complex parameter ``nominal + radius d``, ``|d| <= 1``."""

    name: str
    nominal: complex
    radius: float
    kind = "complex"

    def lft(self) -> lft.Lft:
        return lft.Lft([[0.0]], [[self.radius]], [[1.0]], [[self.nominal]], [(self.name, 1)])

    def normalise(self, value) -> np.ndarray:
        return (np.asarray(value, dtype=complex) - self.nominal) / self.radius

    def denormalise(self, d) -> np.ndarray:
        return self.nominal + self.radius * np.asarray(d, dtype=complex)

    def describe(self) -> str:
        return f"{self.name}: complex, nominal {self.nominal:g}, radius {self.radius:g}"

    @property
    def size(self) -> int:
        return 1


def ucomplex(name: str, nominal: complex, *, radius=None, percentage=None) -> UComplex:
    """An uncertain complex parameter, as MATLAB's ``ucomplex`` (radius 1 by default)."""
    _check_name(name)
    if radius is not None and percentage is not None:
        raise ModelError(f"ucomplex {name!r}: give radius or percentage, not both")
    if percentage is not None:
        radius = abs(complex(nominal)) * float(percentage) / 100.0
    radius = 1.0 if radius is None else float(radius)
    if not radius > 0:
        raise ModelError(f"ucomplex {name!r}: radius: must be > 0; got {radius}")
    return UComplex(name, complex(nominal), radius)


@dataclass(frozen=True)
class ULtiDyn(Arithmetic):
    """Unmodelled dynamics ``bound * Delta(s)``: Delta stable, p x q, ``||Delta||_inf <= 1``.

    Its block in the LFT is square, ``max(p, q)`` on a side (a full block
    padded with zeros, which changes neither mu nor the perturbations).
    """

    name: str
    shape: tuple[int, int]
    bound: float
    kind = "full"

    @property
    def size(self) -> int:
        return max(self.shape)

    def lft(self) -> lft.Lft:
        p, q = self.shape
        n = self.size
        return lft.Lft(np.zeros((n, n)), np.eye(n, q), self.bound * np.eye(p, n), np.zeros((p, q)),
                       [(self.name, n)])

    def pad(self, delta) -> np.ndarray:
        """The square block of a p x q value of Delta (normalised)."""
        delta = np.atleast_2d(np.asarray(delta))
        if delta.shape != self.shape:
            raise ModelError(f"{self.name}: a value of this {self.shape[0]}x{self.shape[1]} ultidyn must be a "
                             f"{self.shape[0]}x{self.shape[1]} matrix; got shape {delta.shape}")
        out = np.zeros((self.size, self.size), dtype=delta.dtype)
        out[:self.shape[0], :self.shape[1]] = delta
        return out

    def normalise(self, value):
        return np.asarray(value) / self.bound

    def denormalise(self, d):
        return self.bound * np.asarray(d)

    def describe(self) -> str:
        return f"{self.name}: uncertain {self.shape[0]}x{self.shape[1]} LTI, peak gain = {self.bound:g}"


def ultidyn(name: str, shape=(1, 1), *, bound: float = 1.0) -> ULtiDyn:
    """Unmodelled dynamics, as MATLAB's ``ultidyn(name, [outputs inputs], 'Bound', bound)``."""
    _check_name(name)
    shape = (int(shape), int(shape)) if np.isscalar(shape) else tuple(int(x) for x in shape)
    if len(shape) != 2 or min(shape) < 1:
        raise ModelError(f"ultidyn {name!r}: shape must be (outputs, inputs) >= 1; got {shape}")
    if not float(bound) > 0:
        raise ModelError(f"ultidyn {name!r}: bound: must be > 0; got {bound}")
    return ULtiDyn(name, shape, float(bound))


def kind_of(element) -> str:
    """"real", "complex" or "full"."""
    return getattr(element, "kind", "real")


def size_of(element) -> int:
    """Side of an element's block for one repetition (1 for scalars)."""
    return getattr(element, "size", 1) if kind_of(element) == "full" else 1


def _check_name(name) -> None:
    import re

    if not isinstance(name, str) or not re.fullmatch(r"[A-Za-z][A-Za-z0-9_]*", name):
        raise ModelError(f"an uncertain element's name is a letter followed by letters, digits or _; got {name!r}")

"""The uncertain parameters of a description, their normalisation and their samples.

Each parameter has a normalised value ``d`` in [-1, 1], ``d = 0`` at the
nominal value, as the blocks of MATLAB's uncertain models. The map from d to
the parameter is affine for a range centred on the nominal value and
bilinear otherwise, ``v(d) = (v0 + a d) / (1 + c d)`` with ``v(-1) = low``
and ``v(1) = high``, so that it stays an LFT with one repetition.

An uncertain *angle* (a joint's tilt) goes through ``t = tan(theta / k)``: the
rotation is a rational function of t, so the models stay LFTs in d, and d
maps to t as above. ``k = 2`` (``sin theta = 2t/(1 + t^2)``, ``1 - cos theta =
2t^2/(1 + t^2)``: the Cayley transform, degree 2 in t) when the range stays
within one turn that does not reach +-180 deg, which halves the angle's
repetitions; ``k = 4`` otherwise (a range across 180 deg: only 360 deg is
singular then). Samples are drawn uniformly in the parameter's own range
(degrees for angles).
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass

import numpy as np

from ..core import lft
from ..description.uncertain import UncertainReal
from ..errors import ModelError
from .arithmetic import Arithmetic

__all__ = ["Parameter", "parameters_of", "as_values", "random_values", "grid_values", "vertex_values"]


@dataclass(frozen=True)
class Parameter(Arithmetic):
    """One uncertain parameter and the fields of the description it sets.

    Attributes
    ----------
    spec : UncertainReal
    paths : tuple of str
        Field paths of every occurrence in the description.
    angle : bool
        A joint angle (deg), normalised through tan(theta/k) (:attr:`angle_factor`).
    """

    spec: UncertainReal
    paths: tuple[str, ...]
    angle: bool = False
    kind = "real"

    @property
    def name(self) -> str:
        return self.spec.name

    @property
    def nominal(self) -> float:
        return self.spec.nominal

    @property
    def low(self) -> float:
        return self.spec.low

    @property
    def high(self) -> float:
        return self.spec.high

    @property
    def angle_factor(self) -> int:
        """k of an angle's variable ``tan(theta/k)``: 2 when [low, high] avoids every odd multiple of 180 deg, else 4.

        0 for a parameter that is not an angle.
        """
        if not self.angle:
            return 0
        turn = np.floor((self.low + 180.0) / 360.0)     # low in [360 turn - 180, 360 turn + 180)
        inside = self.low > 360.0 * turn - 180.0 and self.high < 360.0 * turn + 180.0
        return 2 if inside else 4

    def _variable(self, value):
        value = np.asarray(value, dtype=float)
        return np.tan(np.deg2rad(value) / self.angle_factor) if self.angle else value

    def _coefficients(self) -> tuple[float, float, float]:
        """v0, a, c of ``v(d) = (v0 + a d) / (1 + c d)`` in the LFT variable v."""
        lo, v0, hi = (float(self._variable(x)) for x in (self.low, self.nominal, self.high))
        c = (2.0 * v0 - lo - hi) / (hi - lo)
        return v0, hi * (1.0 + c) - v0, c

    def normalise(self, value) -> np.ndarray:
        """The normalised value d of parameter values (in [-1, 1] inside the range)."""
        v0, a, c = self._coefficients()
        v = self._variable(value)
        return (v - v0) / (a - c * v)

    def denormalise(self, d) -> np.ndarray:
        """The parameter values of normalised values d."""
        v0, a, c = self._coefficients()
        d = np.asarray(d, dtype=float)
        v = (v0 + a * d) / (1.0 + c * d)
        if not self.angle:
            return v
        k = self.angle_factor
        theta = np.rad2deg(k * np.arctan(v))
        if k == 2:   # arctan's branch gives (-180, 180) deg: put the angle in the turn of the range
            theta = theta + 360.0 * np.floor((self.low + 180.0) / 360.0)
        return theta

    def lft(self) -> lft.Lft:
        """The LFT variable (the value, or tan(theta/k) for an angle, see :attr:`angle_factor`) as a 1x1 LFT of d."""
        v0, a, c = self._coefficients()
        return lft.parameter(self.name, v0, a, c)

    def describe(self) -> str:
        unit = " deg" if self.angle else ""
        where = f" (in {len(self.paths)} places)" if len(self.paths) > 1 else ""
        return f"{self.spec.describe()}{unit}{where}"

    def __repr__(self) -> str:
        return f"<Parameter {self.describe()}>"


def parameters_of(spacecraft) -> tuple[Parameter, ...]:
    """The uncertain parameters of a description, in the order they first appear."""
    grouped: dict[str, list[str]] = {}
    specs: dict[str, UncertainReal] = {}
    for path, spec in spacecraft.uncertain.items():
        grouped.setdefault(spec.name, []).append(path)
        specs.setdefault(spec.name, spec)
    return tuple(Parameter(specs[name], tuple(paths), angle=all(p.endswith("joint.angle") for p in paths))
                 for name, paths in grouped.items())


def as_values(parameters, values, defaults=None) -> np.ndarray:
    """Values of ``parameters`` as an array (..., len(parameters)), from a mapping or an array.

    A mapping may name a subset of the parameters; the others take ``defaults``
    (one per parameter; the nominal values when omitted).
    """
    names = [p.name for p in parameters]
    if isinstance(values, Mapping):
        unknown = set(values) - set(names)
        if unknown:
            raise ModelError(f"unknown uncertain parameters {sorted(unknown)}; the parameters are "
                             f"{', '.join(names)}")
        defaults = [p.nominal for p in parameters] if defaults is None else defaults
        arrays = [np.asarray(values.get(p.name, x), dtype=float) for p, x in zip(parameters, defaults)]
        shape = np.broadcast_shapes(*(a.shape for a in arrays)) if arrays else ()
        out = np.stack([np.broadcast_to(a, shape) for a in arrays], axis=-1)
        _finite(out, names)
        return out
    values = np.asarray(values, dtype=float)
    if values.shape[-1:] != (len(parameters),):
        raise ModelError(f"parameter values must end with one entry per parameter ({len(parameters)}: "
                         f"{', '.join(names)}); got shape {values.shape}")
    _finite(values, names)
    return values


def _finite(values: np.ndarray, names: list) -> None:
    bad = ~np.isfinite(values)
    if bad.any():
        k = int(np.argwhere(bad)[0][-1])
        raise ModelError(f"parameter {names[k]} must be a finite number; got {values[bad][0]}")


def random_values(parameters, n: int, rng: np.random.Generator) -> np.ndarray:
    """n samples drawn uniformly in each parameter's range: shape (n, len(parameters))."""
    lows = np.array([p.low for p in parameters])
    highs = np.array([p.high for p in parameters])
    return lows + (highs - lows) * rng.random((n, len(parameters)))


def grid_values(parameters, points: int = 3) -> np.ndarray:
    """The full grid of ``points`` values per parameter (low to high): shape (points**p, p)."""
    axes = [np.linspace(p.low, p.high, points) for p in parameters]
    mesh = np.meshgrid(*axes, indexing="ij")
    return np.stack([m.ravel() for m in mesh], axis=-1)


def vertex_values(parameters) -> np.ndarray:
    """The 2**p vertices of the parameter box: shape (2**p, p)."""
    return grid_values(parameters, 2)

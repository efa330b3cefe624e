"""A straight uniform beam clamped at P, with an optional tip mass (numpy only).

Euler-Bernoulli frame elements with 12 DOF (axial and torsion linear, the two
bendings cubic Hermite), stiffness and consistent mass of Przemieniecki,
*Theory of Matrix Structural Analysis* (1968), ch. 5 and 11; or the lumped
(diagonal, translational) mass that NASTRAN and MYSTRAN use by default for
CBAR elements. The beam lies along x_a from P; bending in the (x_a, y_a) plane
is governed by ``EIz`` (the rotation about z_a), in the (x_a, z_a) plane by
``EIy``.
"""

from __future__ import annotations

from typing import Literal, Sequence

import numpy as np

from ..errors import FEError
from .cantilever import clamped_modal_data
from .modal import ModalData

__all__ = ["beam_modal_data", "beam_matrices"]


def _bending(length: float, stiffness: float, mass: float) -> tuple[np.ndarray, np.ndarray]:
    """4x4 Hermite stiffness and consistent mass on [v1, dv1/dx, v2, dv2/dx]."""
    L = length
    k = stiffness / L**3 * np.array([[12, 6 * L, -12, 6 * L],
                                      [6 * L, 4 * L**2, -6 * L, 2 * L**2],
                                      [-12, -6 * L, 12, -6 * L],
                                      [6 * L, 2 * L**2, -6 * L, 4 * L**2]])
    m = mass * L / 420.0 * np.array([[156, 22 * L, 54, -13 * L],
                                     [22 * L, 4 * L**2, 13 * L, -3 * L**2],
                                     [54, 13 * L, 156, -22 * L],
                                     [-13 * L, -3 * L**2, -22 * L, 4 * L**2]])
    return k, m


def _element(length, ea, eiy, eiz, gj, mu, mu_polar, lumped):
    k = np.zeros((12, 12))
    m = np.zeros((12, 12))
    bar_k = np.array([[1.0, -1.0], [-1.0, 1.0]]) / length
    bar_m = np.array([[2.0, 1.0], [1.0, 2.0]]) * length / 6.0
    for dofs, stiff, inertia in (([0, 6], ea, mu), ([3, 9], gj, mu_polar)):
        k[np.ix_(dofs, dofs)] += stiff * bar_k
        if not lumped:
            m[np.ix_(dofs, dofs)] += inertia * bar_m
    # (x, y) plane: v and theta_z = dv/dx; (x, z) plane: w and theta_y = -dw/dx
    for dofs, sign, stiff in (([1, 5, 7, 11], 1.0, eiz), ([2, 4, 8, 10], -1.0, eiy)):
        s = np.diag([1.0, sign, 1.0, sign])
        kb, mb = _bending(length, stiff, mu)
        k[np.ix_(dofs, dofs)] += s @ kb @ s
        if not lumped:
            m[np.ix_(dofs, dofs)] += s @ mb @ s
    if lumped:
        half = mu * length / 2.0
        for d in (0, 1, 2, 6, 7, 8):
            m[d, d] += half
        m[3, 3] += mu_polar * length / 2.0
        m[9, 9] += mu_polar * length / 2.0
    return k, m


def beam_matrices(abscissae, *, ea, eiy, eiz, gj, mass_per_length, polar_inertia_per_length=0.0,
                  mass: Literal["consistent", "lumped"] = "consistent", tip_mass=0.0, tip_inertia=None):
    """Stiffness and mass (6 n x 6 n) of a beam along x with nodes at ``abscissae`` (m), node 0 the root."""
    s = np.asarray(abscissae, dtype=float)
    n = len(s)
    k = np.zeros((6 * n, 6 * n))
    m = np.zeros((6 * n, 6 * n))
    for e in range(n - 1):
        ke, me = _element(s[e + 1] - s[e], ea, eiy, eiz, gj, mass_per_length, polar_inertia_per_length,
                          mass == "lumped")
        dofs = np.arange(6 * e, 6 * e + 12)
        k[np.ix_(dofs, dofs)] += ke
        m[np.ix_(dofs, dofs)] += me
    tip = 6 * (n - 1)
    m[tip:tip + 3, tip:tip + 3] += tip_mass * np.eye(3)
    if tip_inertia is not None:
        m[tip + 3:tip + 6, tip + 3:tip + 6] += np.asarray(tip_inertia, dtype=float).reshape(3, 3)
    return k, m


def beam_modal_data(length: float, *, n_elements: int = 20,
                    E: float | None = None, G: float | None = None, nu: float | None = None,
                    rho: float | None = None, A: float | None = None, Iy: float | None = None,
                    Iz: float | None = None, J: float | None = None,
                    mass_per_length: float | None = None, EA: float | None = None,
                    EIy: float | None = None, EIz: float | None = None, GJ: float | None = None,
                    polar_inertia_per_length: float | None = None,
                    tip_mass: float = 0.0, tip_inertia=None,
                    mass: Literal["consistent", "lumped"] = "consistent",
                    count: int | None = None, points: Sequence[float] = ()) -> ModalData:
    """Modal data at P of a straight uniform beam along x_a, clamped at P.

    Give either the material and the section (``E``, ``G`` or ``nu``, ``rho``,
    ``A``, ``Iy``, ``Iz``, ``J``) or the properties per length (``mass_per_length``,
    ``EA``, ``EIy``, ``EIz``, ``GJ``, ``polar_inertia_per_length``); a value given
    per length wins over the one computed from the section.

    Parameters
    ----------
    length : float
        Length (m).
    n_elements : int
        Number of elements (the nodes asked in ``points`` are added).
    E, G, nu, rho : float
        Young's modulus (Pa), shear modulus (Pa) or Poisson's ratio, density (kg/m^3).
    A, Iy, Iz, J : float
        Section area (m^2), second moments of area about y_a and z_a (m^4), torsion
        constant (m^4).
    mass_per_length, EA, EIy, EIz, GJ : float
        Mass per length (kg/m), axial (N), bending (N m^2) and torsion (N m^2)
        stiffnesses.
    polar_inertia_per_length : float
        Rotary inertia about the axis per length (kg m); ``rho (Iy + Iz)`` by
        default. With ``mass="lumped"`` it is lumped on the rotations about the
        axis at the nodes (as CONM2 cards would carry it).
    tip_mass : float
        A point mass at the tip (kg).
    tip_inertia : 3x3 array_like, optional
        The tip mass's inertia about the tip, in the appendage frame (kg m^2).
    mass : {"consistent", "lumped"}
        Consistent element mass, or half of each element's mass on the
        translations of its two nodes (NASTRAN's and MYSTRAN's default for CBAR)
        and half of its torsional inertia on their rotations about the axis.
    count : int, optional
        Number of modes kept; all the modes of finite frequency by default.
    points : sequence of float
        Abscissae (m, in (0, length]) where mode shapes are wanted: nodes are
        placed there and ``ModalData.point_ids`` gives their grid identifiers, in
        order.

    Returns
    -------
    ModalData
        Grid 1 is the root (at P), grid k at the k-th node along the beam.

    Examples
    --------
    >>> data = beam_modal_data(1.0, E=70e9, nu=0.33, rho=2700, A=5e-4, Iy=1.0417e-7, Iz=4.1667e-9,
    ...                        J=1.46e-8, count=4)
    >>> data.frequencies_hz.round(2)  # first bending mode in y, then in z...
    array([  8.23,  41.13,  51.55, 144.33])
    """
    if not (length > 0 and np.isfinite(length)):
        raise FEError(f"beam: length: must be > 0; got {length}")
    if int(n_elements) < 1:
        raise FEError(f"beam: elements: must be >= 1; got {n_elements}")
    if mass not in ("consistent", "lumped"):
        raise FEError(f"beam: mass: must be 'consistent' or 'lumped'; got {mass!r}")
    if G is None and E is not None and nu is not None:
        G = E / (2 * (1 + nu))

    def pick(direct, *factors, name):
        if direct is not None:
            return float(direct)
        if all(f is not None for f in factors):
            return float(np.prod(factors))
        raise FEError(f"beam: {name}: is required (or the material and section it is computed from)")

    mu = pick(mass_per_length, rho, A, name="mass_per_length")
    ea = pick(EA, E, A, name="EA")
    eiy = pick(EIy, E, Iy, name="EIy")
    eiz = pick(EIz, E, Iz, name="EIz")
    gj = pick(GJ, G, J, name="GJ")
    if polar_inertia_per_length is None:
        polar = rho * (Iy + Iz) if None not in (rho, Iy, Iz) else 0.0
    else:
        polar = float(polar_inertia_per_length)
    for name, value in (("mass_per_length", mu), ("EA", ea), ("EIy", eiy), ("EIz", eiz), ("GJ", gj)):
        if not (value > 0 and np.isfinite(value)):
            raise FEError(f"beam: {name}: must be > 0; got {value:g}")
    points = [float(p) for p in points]
    bad = [p for p in points if not 0 < p <= length]
    if bad:
        raise FEError(f"beam: points: must be in (0, length = {length:g}]; got {bad}")
    s = np.linspace(0.0, length, int(n_elements) + 1)
    if points:
        s = np.unique(np.concatenate([s, points]))
        s = s[np.concatenate([[True], np.diff(s) > 1e-9 * length])]
    point_ids = tuple(int(np.argmin(np.abs(s - p))) + 1 for p in points)
    k, m = beam_matrices(s, ea=ea, eiy=eiy, eiz=eiz, gj=gj, mass_per_length=mu,
                         polar_inertia_per_length=polar, mass=mass, tip_mass=tip_mass, tip_inertia=tip_inertia)
    positions = np.column_stack([s, np.zeros_like(s), np.zeros_like(s)])
    return clamped_modal_data(k, m, positions, fixed=range(6), count=count, point_ids=point_ids)

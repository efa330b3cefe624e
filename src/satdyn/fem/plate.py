"""A rectangular plate (a solar panel) clamped along one edge at P (numpy only).

Kirchhoff bending with the 12-DOF non-conforming rectangle of Adini, Clough and
Melosh (ACM; Zienkiewicz & Taylor, *The Finite Element Method*, vol. 2, 5th ed.,
section 4.5): w is a 12-term polynomial, the nodal DOFs are w, theta_x = dw/dy and
theta_y = -dw/dx; consistent mass. The plate lies in the (x_a, y_a) plane, from
x_a = 0 to ``length`` and y_a = -width/2 to width/2; the edge x_a = 0 is clamped
to P, the middle of that edge. Only the bending is modelled: the in-plane modes,
far higher, stay in the residual mass, and D_P is the rigid mass of the uniform
plate (thickness included).
"""

from __future__ import annotations

from typing import Sequence

import numpy as np

from ..errors import FEError
from .cantilever import clamped_modal_data
from .modal import ModalData

__all__ = ["plate_modal_data"]

_GAUSS_X, _GAUSS_W = np.polynomial.legendre.leggauss(4)


def _basis(x, y):
    """The 12 monomials of the ACM element and their derivatives at (x, y) (arrays)."""
    one, zero = np.ones_like(x), np.zeros_like(x)
    p = np.stack([one, x, y, x * x, x * y, y * y, x**3, x * x * y, x * y * y, y**3, x**3 * y, x * y**3])
    px = np.stack([zero, one, zero, 2 * x, y, zero, 3 * x * x, 2 * x * y, y * y, zero, 3 * x * x * y, y**3])
    py = np.stack([zero, zero, one, zero, x, 2 * y, zero, x * x, 2 * x * y, 3 * y * y, x**3, 3 * x * y * y])
    pxx = np.stack([zero, zero, zero, 2 * one, zero, zero, 6 * x, 2 * y, zero, zero, 6 * x * y, zero])
    pyy = np.stack([zero, zero, zero, zero, zero, 2 * one, zero, zero, 2 * x, 6 * y, zero, 6 * x * y])
    pxy = np.stack([zero, zero, zero, zero, one, zero, zero, 2 * x, 2 * y, zero, 3 * x * x, 3 * y * y])
    return p, px, py, pxx, pyy, pxy


def _element(dx, dy, bending, mass_per_area):
    """12x12 stiffness and consistent mass on [w, theta_x, theta_y] at the corners (0,0),(dx,0),(dx,dy),(0,dy)."""
    cx = np.array([0.0, dx, dx, 0.0])
    cy = np.array([0.0, 0.0, dy, dy])
    p, px, py, *_ = _basis(cx, cy)
    c = np.empty((12, 12))
    c[0::3] = p.T
    c[1::3] = py.T
    c[2::3] = -px.T
    inv = np.linalg.inv(c)
    gx, gy = np.meshgrid((_GAUSS_X + 1) * dx / 2, (_GAUSS_X + 1) * dy / 2, indexing="ij")
    gw = np.outer(_GAUSS_W, _GAUSS_W).ravel() * dx * dy / 4
    p, _, _, pxx, pyy, pxy = _basis(gx.ravel(), gy.ravel())
    n = inv.T @ p                                   # (12, gauss)
    b = np.stack([inv.T @ pxx, inv.T @ pyy, 2 * inv.T @ pxy])  # (3, 12, gauss)
    k = np.einsum("iag,ij,jbg,g->ab", b, bending, b, gw)
    m = mass_per_area * np.einsum("ag,bg,g->ab", n, n, gw)
    return k, m


def plate_modal_data(length: float, width: float, thickness: float, *, E: float, nu: float, rho: float,
                     elements: tuple[int, int] = (12, 6), count: int | None = None,
                     points: Sequence[Sequence[float]] = ()) -> ModalData:
    """Modal data at P of a uniform rectangular plate clamped along its edge x_a = 0.

    Parameters
    ----------
    length, width, thickness : float
        Size along x_a (away from the clamped edge), along y_a, and thickness (m).
    E, nu, rho : float
        Young's modulus (Pa), Poisson's ratio, density (kg/m^3).
    elements : (int, int)
        Elements along x_a and y_a.
    count : int, optional
        Number of modes kept (the lowest); all by default.
    points : sequence of (x, y)
        Points of the plate, from P in the plate frame (m, 0 < x <= length,
        |y| <= width / 2), where ports are wanted: the mesh lines x = const and
        y = const through each are added (the mesh stays a grid of rectangles), and
        ``ModalData.point_ids`` gives their grids, ``ModalData.flexibility_at`` their
        static flexibility (the bending DOFs w, theta_x, theta_y; the in-plane DOFs
        are rigid in this model and have none).

    Returns
    -------
    ModalData
        Grids numbered row by row from the corner (0, -width/2): grid
        ``1 + i + j (nx + 1)`` at the i-th mesh line in x and the j-th in y
        (x = i dx, y = -width/2 + j dy when no points are asked).

    Examples
    --------
    >>> data = plate_modal_data(1.0, 0.5, 0.002, E=70e9, nu=0.3, rho=2700, count=3)
    >>> data.frequencies_hz.round(1)
    array([ 1.7,  7.3, 10.5])
    """
    for name, value in (("length", length), ("width", width), ("thickness", thickness), ("E", E),
                        ("rho", rho)):
        if not (value > 0 and np.isfinite(value)):
            raise FEError(f"plate: {name}: must be > 0; got {value}")
    if not -1 < nu < 0.5:
        raise FEError(f"plate: nu: must be in (-1, 0.5); got {nu}")
    nx, ny = (int(e) for e in elements)
    if nx < 1 or ny < 1:
        raise FEError(f"plate: elements: must be >= 1 each; got {elements}")
    points = np.asarray(points, dtype=float).reshape(-1, 2)
    off = [p.tolist() for p in points if not (0 < p[0] <= length and abs(p[1]) <= width / 2)]
    if off:
        raise FEError(f"plate: points: must be on the plate (0 < x <= length = {length:g}, |y| <= width / 2 = "
                      f"{width / 2:g}, m from P); got {off}")
    lines_x = _lines(np.arange(nx + 1) * (length / nx), points[:, 0], length)
    lines_y = _lines(-width / 2 + np.arange(ny + 1) * (width / ny), points[:, 1], width)
    nx, ny = len(lines_x) - 1, len(lines_y) - 1
    d = E * thickness**3 / (12 * (1 - nu**2))
    bending = d * np.array([[1.0, nu, 0.0], [nu, 1.0, 0.0], [0.0, 0.0, (1 - nu) / 2]])
    elements_of: dict = {}   # one element matrix per size of rectangle
    n_nodes = (nx + 1) * (ny + 1)
    k = np.zeros((6 * n_nodes, 6 * n_nodes))
    m = np.zeros_like(k)
    for j in range(ny):
        for i in range(nx):
            size = (lines_x[i + 1] - lines_x[i], lines_y[j + 1] - lines_y[j])
            if size not in elements_of:
                elements_of[size] = _element(*size, bending, rho * thickness)
            ke, me = elements_of[size]
            corners = [i + j * (nx + 1), i + 1 + j * (nx + 1), i + 1 + (j + 1) * (nx + 1), i + (j + 1) * (nx + 1)]
            dofs = np.array([6 * c + q for c in corners for q in (2, 3, 4)])
            k[np.ix_(dofs, dofs)] += ke
            m[np.ix_(dofs, dofs)] += me
    xs = np.tile(lines_x, ny + 1)
    ys = np.repeat(lines_y, nx + 1)
    positions = np.column_stack([xs, ys, np.zeros(n_nodes)])
    fixed = [6 * node + q for node in np.flatnonzero(xs == 0.0) for q in range(6)]
    mass = rho * length * width * thickness
    inertia = mass / 12 * np.diag([width**2 + thickness**2, length**2 + thickness**2, length**2 + width**2])
    from ..core.assembly import rigid_mass_matrix

    d_p = rigid_mass_matrix(mass, np.array([length / 2, 0.0, 0.0]), inertia)
    point_ids = tuple(1 + int(np.searchsorted(lines_x, x)) + int(np.searchsorted(lines_y, y)) * (nx + 1)
                      for x, y in (_snap(p, lines_x, lines_y) for p in points))
    return clamped_modal_data(k, m, positions, fixed, count=count, rigid_mass=d_p, point_ids=point_ids)


def _lines(uniform: np.ndarray, extra: np.ndarray, size: float) -> np.ndarray:
    """The mesh lines: the uniform ones and those through the points (a point within 1e-9 of the
    plate's size of a line is on it, so that no sliver element is made)."""
    lines = list(uniform)
    for v in extra:
        if np.min(np.abs(np.asarray(lines) - v)) > 1e-9 * size:
            lines.append(float(v))
    return np.array(sorted(lines))


def _snap(point, lines_x, lines_y) -> tuple[float, float]:
    return (lines_x[np.argmin(np.abs(lines_x - point[0]))], lines_y[np.argmin(np.abs(lines_y - point[1]))])

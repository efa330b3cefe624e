"""Physical admissibility of mass and modal data (numpy only, broadcasting).

Used by the description's validation (one body at a time, with messages)
and by batched builds (masks over samples).
"""

from __future__ import annotations

import numpy as np

from .assembly import rigid_mass_matrix

__all__ = ["TOLERANCE", "inertia_message", "inertia_problems", "residual_mass_problems"]

#: Relative tolerance of the definiteness and triangle-inequality checks.
TOLERANCE = 1e-9


def _fmt(values) -> str:
    return "[" + ", ".join(f"{v:.6g}" for v in values) + "]"


def inertia_message(matrix: np.ndarray) -> str | None:
    """What is wrong with an inertia tensor (3x3), or ``None`` if it is realisable.

    Realisable: positive definite, and the principal moments satisfy the
    triangle inequality I1 + I2 >= I3 (a real mass distribution).
    """
    eig = np.linalg.eigvalsh(matrix)
    scale = max(np.abs(eig).max(), 1e-300)
    if 0 < eig[0] <= TOLERANCE * scale:
        return (f"inertia is too ill-conditioned: principal moments {_fmt(eig)}, condition number "
                f"{eig[2] / eig[0]:.3g} (the smallest moment must be more than {TOLERANCE:g} of the largest)")
    if eig[0] <= TOLERANCE * scale:
        return (f"inertia must be positive definite; smallest principal moment {eig[0]:.6g} "
                f"(principal moments {_fmt(eig)}; check the signs of the products of inertia)")
    if eig[0] + eig[1] < eig[2] * (1 - TOLERANCE):
        return (f"inertia is not physically realisable: principal moments {_fmt(eig)} violate "
                f"the triangle inequality I1 + I2 >= I3")
    return None


def inertia_problems(inertia: np.ndarray) -> tuple[np.ndarray, str]:
    """Mask of the tensors (..., 3, 3) that :func:`inertia_message` would refuse."""
    eig = np.linalg.eigvalsh(inertia)
    scale = np.maximum(np.abs(eig).max(axis=-1), 1e-300)
    bad = (eig[..., 0] <= TOLERANCE * scale) | (eig[..., 0] + eig[..., 1] < eig[..., 2] * (1 - TOLERANCE))
    return bad, "inertia must be positive definite and satisfy the triangle inequality I1 + I2 >= I3"


def residual_mass_eigenvalue(mass, cg, inertia, participation) -> tuple[np.ndarray, np.ndarray]:
    """Smallest eigenvalue of D_P - L_P^T L_P and the scale of D_P (broadcasting)."""
    d = rigid_mass_matrix(mass, cg, inertia)
    lp = np.asarray(participation, dtype=float)
    residual = d - np.swapaxes(lp, -1, -2) @ lp
    eig = np.linalg.eigvalsh(0.5 * (residual + np.swapaxes(residual, -1, -2)))
    return eig[..., 0], np.abs(np.linalg.eigvalsh(d)).max(axis=-1)


def residual_mass_problems(mass, cg, inertia, participation) -> np.ndarray:
    """Mask of the flexible bodies whose residual mass is not positive definite."""
    smallest, scale = residual_mass_eigenvalue(mass, cg, inertia, participation)
    return smallest <= TOLERANCE * scale

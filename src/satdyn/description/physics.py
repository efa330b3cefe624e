"""The physics checks of a whole description at once (numpy over all its bodies).

Each description object checks its own physics when it is made (an inertia
is realisable, a direction cosine matrix is a proper rotation, modal data
leave a positive definite residual mass: see :mod:`satdyn.description.schema`).
One 3x3 or 6x6 eigenvalue problem per body costs far more than the rest of
its validation, so validating a raw description (:func:`satdyn.validate`,
:func:`satdyn.load`) first builds the objects with these checks deferred and
then runs them in one batched pass over every body (:func:`physics_ok`).
Only when that pass finds a problem, or a value within rounding of a
threshold, is the description validated again body by body: the problems
reported, their order and their messages are those of the body-by-body
checks.
"""

from __future__ import annotations

from itertools import chain
from operator import attrgetter
from typing import Any

import numpy as np

from ..core.assembly import rigid_mass_matrix
from ..core.checks import TOLERANCE
from ..core.tree import nested_floats

__all__ = ["DEFER", "deferred", "physics_ok"]

#: Key of the pydantic validation context that defers the per-body physics checks.
DEFER = "satdyn_defer_physics"

#: Values this close (relative) to a threshold are decided by the body-by-body check.
_MARGIN = 1e-12


def deferred(info: Any) -> bool:
    """Whether the validation under way defers its physics checks to :func:`physics_ok`."""
    context = info.context  # called by three validators of every body: kept to one lookup
    return context is not None and bool(context.get(DEFER))


def physics_ok(spacecraft) -> bool:
    """Whether every body of a description built with deferred checks passes them, decided in one pass.

    ``False`` means: validate again body by body (a problem was found, or a
    value lies within rounding of a threshold).
    """
    inertias: list = []
    rotations: list = []
    flexible: list = []
    _collect(spacecraft.hub, spacecraft.appendages, inertias, rotations, flexible)
    tensors = _tensors(inertias)
    if inertias and not _inertias_ok(tensors):
        return False
    if rotations and not _rotations_ok(nested_floats(rotations, (3, 3))):
        return False
    by_count: dict[int, list] = {}
    for index, body in flexible:
        by_count.setdefault(len(body.modes.participation), []).append((index, body))
    return all(_residual_ok(group, tensors) for group in by_count.values())


#: The nine entries of an Inertia's tensor, row by row (a C-level getter: no Python call per body).
_ENTRIES = attrgetter("xx", "xy", "xz", "xy", "yy", "yz", "xz", "yz", "zz")


def _tensors(inertias: list) -> np.ndarray:
    """(n, 3, 3) tensors of n :class:`~satdyn.description.schema.Inertia` objects."""
    n = len(inertias)
    return np.fromiter(chain.from_iterable(map(_ENTRIES, inertias)), float, count=9 * n).reshape(n, 3, 3)


def _collect(hub, appendages, inertias: list, rotations: list, flexible: list) -> None:
    inertias.append(hub.inertia)
    _collect_appendages(appendages, inertias, rotations, flexible)


def _collect_appendages(appendages, inertias: list, rotations: list, flexible: list) -> None:
    for app in appendages:
        rotations.append(app.orientation)
        body = app.body
        kind = body.type
        if kind == "assembly":
            _collect(body.hub, body.appendages, inertias, rotations, flexible)
        elif kind != "spinner":
            if kind == "flexible":
                flexible.append((len(inertias), body))  # with the index of its inertia
                inertias.append(body.inertia)
                if body.appendages:  # attached at its ports
                    _collect_appendages(body.appendages, inertias, rotations, flexible)
            else:
                inertias.append(body.inertia)


def _inertias_ok(m: np.ndarray) -> bool:
    """Positive definite and the triangle inequality (see core.checks.inertia_message), with a margin."""
    eig = np.linalg.eigvalsh(m)
    scale = np.maximum(np.abs(eig).max(axis=-1), 1e-300)
    definite = eig[..., 0] > (TOLERANCE + _MARGIN) * scale
    triangle = eig[..., 0] + eig[..., 1] >= eig[..., 2] * (1 - TOLERANCE) + _MARGIN * scale
    return bool(np.all(definite & triangle))


def _rotations_ok(m: np.ndarray) -> bool:
    """Orthonormal columns within 1e-6 and det = +1 (see schema.Appendage._rotation), with a margin."""
    err = np.abs(np.swapaxes(m, -1, -2) @ m - np.eye(3)).max(axis=(-2, -1))
    return bool(np.all(err < 1e-6 * (1 - 1e-6)) and np.all(np.linalg.det(m) > 0.5))


def _residual_ok(group: list, tensors: np.ndarray) -> bool:
    """D_P - L_P^T L_P positive definite (see schema.FlexibleBody._residual_mass), with a margin.

    The body's own check asks for the smallest eigenvalue above ``TOLERANCE`` times the largest
    eigenvalue of D_P. Here a Cholesky factorisation of D_P - L_P^T L_P - t 1, with t that relative
    threshold plus twice the margin times the Frobenius norm of D_P (at least its largest eigenvalue),
    decides it: where it succeeds, the smallest eigenvalue exceeds t less the factorisation's rounding
    (a few 1e-16 of D_P), so the body's check passes too. Anything else, a body near the threshold
    included, is left to the body's check. A factorisation costs a seventh of an eigenvalue problem.
    """
    bodies = [b for _, b in group]
    mass = np.fromiter(map(_MASS, bodies), float, count=len(bodies))
    cg = nested_floats([b.cg for b in bodies], (3,))
    inertia = tensors[[i for i, _ in group]]
    lp = nested_floats([b.modes.participation for b in bodies], (len(bodies[0].modes.participation), 6))
    at_cg = np.array([b.modes.reference == "cg" for b in bodies])
    if at_cg.any():  # L_P = L_A tau_AP (schema.FlexibleBody.participation_at_anchor)
        lp[at_cg] = np.stack([b.participation_at_anchor() for b, c in zip(bodies, at_cg) if c])
    d = rigid_mass_matrix(mass, cg, inertia)
    residual = d - np.swapaxes(lp, -1, -2) @ lp
    residual = 0.5 * (residual + np.swapaxes(residual, -1, -2))
    bound = np.sqrt(np.einsum("...ij,...ij->...", d, d))  # >= the largest |eigenvalue| of D_P
    shift = (TOLERANCE + 2 * _MARGIN) * bound
    residual[..., range(6), range(6)] -= shift[..., None]
    try:
        np.linalg.cholesky(residual)
    except np.linalg.LinAlgError:
        return False
    return True


_MASS = attrgetter("mass")

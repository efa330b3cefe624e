"""Outputs at points: accelerations of named points, hub attitude and rate.

The state-space inverse model of :mod:`satdyn.core.ports` gives the accelerations of all
the extended channels u_e (hub twist, joints, modal coordinates of the bodies
with ports); the twist of a point Q of body i is ``J_Q u_e`` with

* ``J_Q = tau_{Q P_i} J_i`` for a point of a rigid body (or a flexible body's
  anchor P_i, which does not deform);
* ``J_Q = tau_{C P_i} J_i + Psi_C E_i`` for a port C of a flexible body
  (eq. 1 of core/ports.py): the deformation at C included.

Labels follow SDT's channel labels: ``Trans. X <point>`` ... ``Rot. Z <point>``
(linear acceleration of the point, m/s^2, and angular acceleration of the body
there, rad/s^2, in R_b); the hub's attitude outputs are ``Rate X <hub>`` (rad/s)
and ``Angle X <hub>`` (rad, small angles about the R_b axes), the integrals of
its angular acceleration.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Sequence

import control
import numpy as np

from .core.condensation import point_accelerations
from .core.ports import PortedModel, extended_inverse_matrices, point_jacobian, ported_model
from .core.tree import identifier
from .errors import ModelError

__all__ = ["PointOutput", "resolve_points", "point_labels", "inverse_with_outputs", "point_response"]

_TRANS = ("Trans. X", "Trans. Y", "Trans. Z", "Rot. X", "Rot. Y", "Rot. Z")
_IDS = ("accel_x", "accel_y", "accel_z", "ang_accel_x", "ang_accel_y", "ang_accel_z")


@dataclass(frozen=True)
class PointOutput:
    """A resolved output point: the body, the port (flexible bodies) or coordinates (rigid ones), a label."""

    body: int
    port: int | None
    coordinates: np.ndarray | None
    label: str


def _ported(model):
    structure = model.structure
    if isinstance(structure, PortedModel):
        return structure
    cached = getattr(model, "_ported_cache", None)
    if cached is None:
        cached = ported_model(model.tree, model.reference_point)
        model._ported_cache = cached
    return cached


def resolve_points(model, points: Sequence) -> list[PointOutput]:
    """Read output points: a port (``"Mast/tip"`` or a unique ``"tip"``), a body's name or path (its
    anchor P), or ``(body, [x, y, z])``: a point of a rigid body, in its frame from its anchor P (m)."""
    tree = model.tree
    top = tree.topology
    out = []
    for spec in points:
        if isinstance(spec, str):
            key = spec.strip()
            hits = [k for k, (path, name) in enumerate(zip(top.port_paths, top.port_names))
                    if key in (path, name, path.split("/", 1)[-1])]
            if len(hits) > 1:
                raise ModelError(f"{key!r} names several ports ({', '.join(top.port_paths[k] for k in hits)}); "
                                 "give its path")
            if hits:
                k = hits[0]
                out.append(PointOutput(int(top.port_body[k]), k, None, top.port_paths[k].split("/", 1)[-1]))
                continue
            out.append(PointOutput(_body(model, key), None, None, key))
            continue
        try:
            name, coords = spec
            coords = np.asarray(coords, dtype=float).reshape(3)
        except (TypeError, ValueError):
            raise ModelError(f"an output point is a port or body name, or (body, [x, y, z]); got {spec!r}") from None
        body = _body(model, str(name))
        if top.kind[body] == "flexible":
            raise ModelError(f"{name!r} is flexible: its points are outputs through its ports (its motion "
                             f"elsewhere is not in the modal data); got {spec!r}")
        rot = tree.rotation[..., body, :, :]
        where = tree.anchor[..., body, :] + (rot @ coords[:, None])[..., 0]
        label = f"{name} [" + ", ".join(f"{v:g}" for v in coords) + "]"
        out.append(PointOutput(body, None, where, label))
    return out


def _body(model, key: str) -> int:
    try:
        return model.tree.body_index(key)
    except KeyError as err:
        top = model.tree.topology
        if " names several" in str(err.args[0]):
            raise ModelError(err.args[0]) from None
        ports = ", ".join(top.port_paths) or "none"
        raise ModelError(f"unknown output point {key!r}: expected a port ({ports}), a body name or path, or "
                         f"(body, [x, y, z])") from None


def point_labels(points: Sequence[PointOutput]) -> tuple[list[str], list[str]]:
    """SDT-style labels and python-control signal names of the point outputs."""
    labels, names = [], []
    for p in points:
        labels += [f"{t} {p.label}" for t in _TRANS]
        names += [f"{i}_{identifier(p.label)}" for i in _IDS]
    return labels, names


def _jacobian_rows(model, pm, points) -> np.ndarray:
    rows = [point_jacobian(pm, model.tree, p.body, p.coordinates, p.port) for p in points]
    return np.concatenate(rows, axis=-2) if rows else np.zeros(pm.batch_shape + (0, pm.extended.size))


def point_response(model, omega, points: Sequence) -> np.ndarray:
    """Accelerations of points per unit force at the reference point: (6 x points, n, len(omega)).

    By the condensation from the tips and a walk down the tree
    (:func:`satdyn.core.condensation.point_accelerations`): linear in the bodies, no
    extended model formed.
    """
    pm = _ported(model)
    resolved = resolve_points(model, points)
    s = 1j * np.atleast_1d(np.asarray(omega, dtype=float))
    rows = point_accelerations(pm.tree, pm.internal, s, pm.point,
                               [(p.body, p.port, p.coordinates) for p in resolved])   # (F, 6 P, n)
    return np.moveaxis(rows, -3, -1)


def inverse_with_outputs(model, points: Sequence = (), attitude: bool = False) -> control.StateSpace:
    """The inverse model with the physical accelerations, then point accelerations, then hub rate and angle."""
    pm = _ported(model)
    resolved = resolve_points(model, points)
    a, b, c, d = extended_inverse_matrices(pm, pm.internal_labels)
    n = pm.n_physical
    rows = _jacobian_rows(model, pm, resolved)
    c_out = np.concatenate([c[:n], rows @ c], axis=0)
    d_out = np.concatenate([d[:n], rows @ d], axis=0)
    labels, names = point_labels(resolved)
    states = list(model.state_names)
    if attitude:
        nx = a.shape[0]
        aa = np.zeros((nx + 6, nx + 6))
        aa[:nx, :nx] = a
        aa[nx:nx + 3, :nx] = c[3:6]            # d(rate)/dt = hub angular acceleration
        aa[nx + 3:, nx:nx + 3] = np.eye(3)     # d(angle)/dt = rate
        bb = np.concatenate([b, d[3:6], np.zeros((3, n))], axis=0)
        c_out = np.concatenate([np.pad(c_out, ((0, 0), (0, 6))), np.eye(6, nx + 6, nx)], axis=0)
        d_out = np.concatenate([d_out, np.zeros((6, n))], axis=0)
        a, b = aa, bb
        hub = model.tree.hub_name
        labels += [f"Rate {x} {hub}" for x in "XYZ"] + [f"Angle {x} {hub}" for x in "XYZ"]
        names += ["rate_x", "rate_y", "rate_z", "angle_x", "angle_y", "angle_z"]
        states += ["rate_x", "rate_y", "rate_z", "angle_x", "angle_y", "angle_z"]
    outputs = list(model.acceleration_names) + names
    sys = control.ss(a, b, c_out, d_out, inputs=list(model.force_names), outputs=outputs,
                     states=states if len(states) == a.shape[0] else None,
                     name=f"{identifier(model.name)}_inverse")
    sys.output_labels_sdt = tuple(model.channels) + tuple(labels)
    return sys

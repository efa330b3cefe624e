"""Checks of the ports of a flexible body (the two-port data of docs/flexible-trees.md).

Each problem is one string ``<path>: <what is wrong>; got <value>`` with the
path relative to the flexible body (``ports[1].shapes``,
``appendages[0].port``), so that the description's validation reports it
after the body's own field path.
"""

from __future__ import annotations

import difflib

import numpy as np

from ..core.checks import TOLERANCE

__all__ = ["port_problems", "residual_flexibility", "GYRATION_RADII"]

#: A port farther than this many radii of gyration from the body's centre of
#: mass is taken as outside the body (a wrong unit or frame).
GYRATION_RADII = 10.0


def _fmt(values) -> str:
    return "[" + ", ".join(f"{v:.6g}" for v in np.ravel(values)) + "]"


def residual_flexibility(flexibility: np.ndarray, shapes: np.ndarray, omega: np.ndarray) -> np.ndarray:
    """F_C - Psi_C diag(1/omega^2) Psi_C^T: the static flexibility at C of the modes left out (6 x 6)."""
    modal = (shapes / omega**2) @ shapes.T
    residual = np.asarray(flexibility, dtype=float) - modal
    return 0.5 * (residual + residual.T)


def port_problems(body) -> list[str]:
    """What is wrong with the ports of a flexible body and the appendages it carries."""
    problems: list[str] = []
    n = body.modes.count
    mass = body.mass
    cg = np.array(body.cg, dtype=float)
    gyration = float(np.sqrt(np.trace(body.inertia.matrix) / (2.0 * mass)))
    names: dict[str, int] = {}
    omega = np.array(body.modes.frequencies, dtype=float)
    for i, port in enumerate(body.ports):
        here = f"ports[{i}]"
        if port.name in names:
            problems.append(f"{here}.name: duplicate port name {port.name!r} (ports[{names[port.name]}] and "
                            f"{here}); got {port.name!r}")
        names.setdefault(port.name, i)
        lengths = sorted({len(row) for row in port.shapes})
        if lengths != [n]:
            problems.append(f"{here}.shapes: must be 6 x N with N = {n}, the number of modes (rows: the "
                            f"translations and rotations of C; columns: the modes); got rows of length "
                            f"{', '.join(map(str, lengths))}")
        distance = float(np.linalg.norm(np.array(port.point) - cg))
        if distance > GYRATION_RADII * gyration:
            problems.append(
                f"{here}.point: is outside the body: {distance:.6g} m from its centre of mass, more than "
                f"{GYRATION_RADII:g} radii of gyration ({GYRATION_RADII * gyration:.6g} m); check the unit (m) and "
                f"the frame (the body frame, from P); got {_fmt(port.point)}")
        if port.flexibility is not None:
            f = np.array(port.flexibility, dtype=float)
            scale = max(np.abs(f).max(), 1e-300)
            if np.abs(f - f.T).max() > 1e-6 * scale:
                problems.append(f"{here}.flexibility: must be symmetric; got {_fmt(f)}")
            elif lengths == [n]:
                residual = residual_flexibility(f, port.shape_matrix, omega)
                smallest = float(np.linalg.eigvalsh(residual)[0])
                if smallest < -1e-6 * scale:
                    problems.append(
                        f"{here}.flexibility: the residual flexibility F_C - Psi_C diag(1/omega^2) Psi_C^T "
                        f"must be positive semi-definite (the modes given cannot be more flexible than the "
                        f"body); smallest eigenvalue {smallest:.6g} (check the shapes, their normalisation to "
                        f"unit modal mass, and the frequencies in rad/s)")
    for j, app in enumerate(body.appendages):
        here = f"appendages[{j}].port"
        if app.port is None:
            problems.append(f"{here}: required: an appendage of a flexible body is attached at one of its "
                            f"ports ({', '.join(names) or 'none defined'}); got nothing")
        elif app.port not in names:
            close = difflib.get_close_matches(app.port, list(names), n=1)
            hint = f"; did you mean {close[0]!r}?" if close else ""
            problems.append(f"{here}: no port named {app.port!r} on this body (ports: "
                            f"{', '.join(names) or 'none'}){hint}; got {app.port!r}")
    return problems


def misplaced_ports(appendages) -> list[str]:
    """Problems of appendages that name a port but whose parent is not a flexible body."""
    return [f"appendages[{j}].port: only the appendages of a flexible body are attached at ports (give anchor "
            f"instead); got {app.port!r}" for j, app in enumerate(appendages) if app.port is not None]

"""Monolithic FE reference: a hub carrying a cantilevered plate that carries a rigid body at a node.

The plate is satdyn's bending plate (the ACM rectangle of ``satdyn.fem.plate``, checked on
its own against Leissa's published frequencies and MYSTRAN in tests/fem/test_plate.py):
its element matrices are the one thing taken from satdyn. Everything that the ports
add — the clamped modes on the refined mesh, the shapes and static flexibility at the
port, the two-port assembly and its condensation — is replaced here by one free-free FE
model in the coordinates

    q = [x_O (hub twist at O, R_b, 6); free bending DOFs w, theta_x, theta_y of the plate nodes]

The clamped edge moves with the hub. The plate's bending mass matrix carries only the
bending inertia; the rest of its rigid mass (in-plane translation, rotation about its
normal, as satdyn's D_P of the uniform plate) is a rigid mass ``D_P - T^T M T`` attached at
P, so that the rigid mass of the whole plate is D_P exactly. The rigid body moves with the
twist of its node: the rigid motion of the node plus its bending DOFs (its in-plane DOFs
are rigid in this model).
"""

from __future__ import annotations

from typing import Sequence

import numpy as np
import scipy.linalg

from satdyn.fem.plate import _element

from .fem import RigidHub, twist_transport
from .fem_tree import TreeModel, _rigid_mass

__all__ = ["PlateTree", "plate_tree"]

_BENDING = (2, 3, 4)      # w, theta_x, theta_y among a node's six DOFs


class PlateTree(TreeModel):
    """The assembled model, the plate's clamped stiffness, and the maps of the nodes' twists."""

    def clamped_flexibility(self, node: int) -> np.ndarray:
        """6x6 static flexibility of the plate clamped along its edge, at a node (plate frame)."""
        out = np.zeros((6, 6))
        dofs = [self.dof_of[(node, q)] for q in _BENDING]
        inv = scipy.linalg.inv(self.K[6:, 6:])
        out[np.ix_(_BENDING, _BENDING)] = inv[np.ix_([d - 6 for d in dofs], [d - 6 for d in dofs])]
        return out


def plate_tree(hub: RigidHub, *, anchor: Sequence[float], rotation: np.ndarray, length: float, width: float,
               thickness: float, E: float, nu: float, rho: float, elements: tuple[int, int], node: int,
               body_mass: float, body_cg: Sequence[float], body_inertia: np.ndarray) -> PlateTree:
    """Hub + plate (anchored at P = ``anchor`` with frame ``rotation`` in R_b) + a rigid body at a node.

    ``node``: 0-based, numbered row by row from the corner (0, -width/2) as satdyn numbers grids
    (grid = node + 1). ``body_cg`` (from the node) and ``body_inertia`` (at the cg) in the plate frame.
    """
    nx, ny = elements
    dx, dy = length / nx, width / ny
    d = E * thickness**3 / (12 * (1 - nu**2))
    bending = d * np.array([[1.0, nu, 0.0], [nu, 1.0, 0.0], [0.0, 0.0, (1 - nu) / 2]])
    ke, me = _element(dx, dy, bending, rho * thickness)
    xs = np.tile(np.arange(nx + 1) * dx, ny + 1)
    ys = np.repeat(-width / 2 + np.arange(ny + 1) * dy, nx + 1)
    positions = np.column_stack([xs, ys, np.zeros_like(xs)])        # from P, plate frame
    free_nodes = [i for i in range(len(xs)) if xs[i] > 0]
    dof_of = {}
    for i in free_nodes:
        for q in _BENDING:
            dof_of[(i, q)] = 6 + len(dof_of)
    n = 6 + len(dof_of)
    rot = np.asarray(rotation, dtype=float)
    r6 = np.zeros((6, 6))
    r6[:3, :3] = r6[3:, 3:] = rot
    p = np.asarray(anchor, dtype=float)
    to_p = r6.T @ twist_transport(-p)      # the twist of P in the plate frame from x_O (x_P = tau_PO x_O)

    def node_map(i: int) -> np.ndarray:
        """6 x n: the twist of node i in the plate frame, from q."""
        out = np.zeros((6, n))
        out[:, :6] = twist_transport(-positions[i]) @ to_p
        for q in _BENDING:
            if (i, q) in dof_of:
                out[q, dof_of[(i, q)]] = 1.0
        return out

    maps = [node_map(i) for i in range(len(xs))]
    k = np.zeros((n, n))
    m = np.zeros((n, n))
    for j in range(ny):
        for i in range(nx):
            corners = [i + j * (nx + 1), i + 1 + j * (nx + 1), i + 1 + (j + 1) * (nx + 1), i + (j + 1) * (nx + 1)]
            a = np.vstack([maps[c][list(_BENDING)] for c in corners])   # 12 x n, the element's DOFs
            k += a.T @ ke @ a
            m += a.T @ me @ a
    # the plate's rigid mass: D_P of the uniform plate at P, less what its bending mass already holds
    mass = rho * length * width * thickness
    inertia = mass / 12 * np.diag([width**2 + thickness**2, length**2 + thickness**2, length**2 + width**2])
    d_p = _rigid_mass(mass, [length / 2, 0.0, 0.0], inertia)
    t_rigid = np.vstack([twist_transport(-positions[i])[list(_BENDING)] for i in range(len(xs))])
    bend_dofs = [6 * i + q for i in range(len(xs)) for q in _BENDING]
    m_nodes = np.zeros((6 * len(xs), 6 * len(xs)))
    for j in range(ny):
        for i in range(nx):
            corners = [i + j * (nx + 1), i + 1 + j * (nx + 1), i + 1 + (j + 1) * (nx + 1), i + (j + 1) * (nx + 1)]
            idx = [6 * c + q for c in corners for q in _BENDING]
            m_nodes[np.ix_(idx, idx)] += me
    mb = m_nodes[np.ix_(bend_dofs, bend_dofs)]
    extra = d_p - t_rigid.T @ mb @ t_rigid
    m[:6, :6] += to_p.T @ extra @ to_p
    # the hub
    m[:6, :6] += _rigid_mass(hub.mass, hub.cg, hub.inertia)
    # the rigid body at the node, in the plate frame
    body = _rigid_mass(body_mass, body_cg, np.asarray(body_inertia, dtype=float))
    m += maps[node].T @ body @ maps[node]
    model = PlateTree(M=m, K=k, G=np.zeros((n, n)), n_joints=0, frames=[], nodes={0: maps}, positions={0: positions})
    object.__setattr__(model, "dof_of", dof_of)
    return model

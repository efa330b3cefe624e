"""Monolithic finite-element reference for trees of beams, rigid bodies, joints and wheels.

Independent of satdyn (numpy/scipy and the beam elements of ``fem.py`` only):
a rigid hub carries *parts*, each attached to the hub or to a node of a beam
part, clamped or through a revolute joint. The whole tree is one FE model,
free in space, in the independent coordinates

    q = [x_O (hub twist at O, R_b, 6); joint angles; free nodal DOFs of each beam (beam frame)]

Rigid links carry a part's root to its attachment point: the twist of a
point Q of a rigid motion given at P is ``tau_QP x_P`` (fem.twist_transport).
A spinning wheel of angular momentum h about its z axis adds the velocity
term ``h omega x z = -h (*z) omega`` to the torque its carrier applies
(the derivative of ``h z`` as z turns with the carrier): a skew-symmetric
gyroscopic matrix G, so that the equations of motion are
``M q'' + G q' + K q = f``.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Sequence

import numpy as np
import scipy.linalg

from .fem import Beam, RigidHub, beam_matrices, rigid_modes, skew, twist_transport

__all__ = ["Part", "TreeModel", "tree_assembly"]


@dataclass(frozen=True)
class Part:
    """One body of the tree.

    Parameters
    ----------
    parent : int
        Index of the parent part; -1 for the hub.
    anchor : 3 floats
        Attachment point P in the parent frame: from O in R_b for the hub; for a beam
        parent, from its clamping point, in its frame (normally one of its nodes).
    orientation : 3x3
        The part's frame in the parent frame (columns: its axes).
    beam : Beam, optional
        A beam, clamped (or jointed) at P.
    mass, cg, inertia : optional
        A rigid body: mass (kg), centre of mass from P in the part frame (m), inertia at it (kg m^2).
    joint_axis : 3 floats, optional
        A revolute joint at P about this axis of the part frame.
    joint_stiffness, joint_damping : float
        A torsion spring k (N m/rad) and a damper c (N m s/rad) across the joint (0: free).
    spin_momentum : float
        Angular momentum h (N m s) of a wheel spinning about the part's z axis.
    """

    parent: int = -1
    anchor: Sequence[float] = (0.0, 0.0, 0.0)
    orientation: np.ndarray = None
    beam: Beam | None = None
    mass: float = 0.0
    cg: Sequence[float] = (0.0, 0.0, 0.0)
    inertia: np.ndarray = None
    joint_axis: Sequence[float] | None = None
    joint_stiffness: float = 0.0
    joint_damping: float = 0.0
    spin_momentum: float = 0.0


@dataclass
class TreeModel:
    """The assembled FE model: matrices and the twist maps of nodes and rigid bodies."""

    M: np.ndarray
    K: np.ndarray
    G: np.ndarray
    n_joints: int
    #: per part: (rotation in R_b, anchor in R_b, 6 x n map from q to the twist at the anchor, R_b)
    frames: list
    #: per beam part: list of 6 x n maps from q to each node's twist (R_b, at the node)
    nodes: dict
    #: per beam part: node positions in R_b
    positions: dict
    #: viscous damping (the joints' dampers), beside the gyroscopic G
    C: np.ndarray | None = None

    @property
    def n_retained(self) -> int:
        """Hub twist and joint angles: the channels of satdyn's models."""
        return 6 + self.n_joints

    def impedance(self, s: complex) -> np.ndarray:
        return s * s * self.M + s * self._velocity + self.K

    @property
    def _velocity(self) -> np.ndarray:
        return self.G if self.C is None else self.G + self.C

    def direct_model(self, s: complex, at: Sequence[float] = (0.0, 0.0, 0.0)) -> np.ndarray:
        """M_R(s) over [hub twist at R; joint accelerations]: the condensed FE model / s^2."""
        r = slice(0, self.n_retained)
        e = slice(self.n_retained, None)
        z = self.impedance(s)
        schur = z[r, r] - z[r, e] @ np.linalg.solve(z[e, e], z[e, r])
        t = np.eye(self.n_retained)
        t[:6, :6] = twist_transport(np.asarray(at, dtype=float))   # x_O = tau_OR x_R
        return t.T @ (schur / (s * s)) @ t

    def response(self, s: complex, maps: np.ndarray) -> np.ndarray:
        """Twists (rows of ``maps``) per unit force on the retained channels, hub at O: (rows, 6 + nj)."""
        f = np.zeros((self.M.shape[0], self.n_retained), dtype=complex)
        f[: self.n_retained] = np.eye(self.n_retained)
        q = np.linalg.solve(self.impedance(s), f)
        return s * s * (maps @ q)

    def frequencies(self) -> np.ndarray:
        """Free-free natural frequencies (rad/s) without gyroscopic terms; 6 + joints rigid modes dropped."""
        w2 = np.sort(scipy.linalg.eigh(self.K, self.M, eigvals_only=True))
        rigid = self.n_retained
        if np.max(np.abs(w2[:rigid])) > 1e-8 * np.max(np.abs(w2)):
            raise ValueError(f"expected {rigid} rigid-body modes; got eigenvalues {w2[:rigid + 1]}")
        return np.sqrt(w2[rigid:])

    def poles(self) -> np.ndarray:
        """Eigenvalues of the first-order form of M q'' + (G + C) q' + K q = 0 (gyroscopic, dampers)."""
        n = self.M.shape[0]
        a = np.zeros((2 * n, 2 * n))
        a[:n, n:] = np.eye(n)
        a[n:, :n] = -np.linalg.solve(self.M, self.K)
        a[n:, n:] = -np.linalg.solve(self.M, self._velocity)
        return np.linalg.eigvals(a)


def _rigid_mass(mass: float, cg: np.ndarray, inertia: np.ndarray) -> np.ndarray:
    """6x6 mass matrix at P of a body whose cg is at PA = ``cg`` (R_b), inertia at A (eq. 1.10)."""
    tau_ap = twist_transport(-np.asarray(cg, dtype=float))   # twist at A from twist at P
    d = np.zeros((6, 6))
    d[:3, :3] = mass * np.eye(3)
    d[3:, 3:] = inertia
    return tau_ap.T @ d @ tau_ap


def tree_assembly(hub: RigidHub, parts: Sequence[Part]) -> TreeModel:
    """Assemble the free-free FE model of a hub carrying a tree of parts (parents before children)."""
    n_joints = sum(p.joint_axis is not None for p in parts)
    n = 6 + n_joints + sum(6 * p.beam.n_elements for p in parts if p.beam is not None)
    m_tot = np.zeros((n, n))
    k_tot = np.zeros((n, n))
    g_tot = np.zeros((n, n))
    c_tot = np.zeros((n, n))
    hub_map = np.zeros((6, n))
    hub_map[:, :6] = np.eye(6)
    d_hub = _rigid_mass(hub.mass, np.asarray(hub.cg, dtype=float), np.asarray(hub.inertia, dtype=float))
    m_tot += hub_map.T @ d_hub @ hub_map

    frames, nodes, positions = [], {}, {}
    joint = 6
    free = 6 + n_joints
    for i, part in enumerate(parts):
        ori = np.eye(3) if part.orientation is None else np.asarray(part.orientation, dtype=float)
        if part.parent < 0:
            rot_parent, origin, master = np.eye(3), np.zeros(3), hub_map
            master_point = np.zeros(3)
        else:
            rot_parent, origin, _ = frames[part.parent]
            pos = positions[part.parent]
            anchor_local = np.asarray(part.anchor, dtype=float)
            local = np.linalg.solve(rot_parent, pos.T - origin[:, None]).T
            node = int(np.argmin(np.linalg.norm(local - anchor_local, axis=1)))
            if np.linalg.norm(local[node] - anchor_local) > 1e-9:
                raise ValueError("a part on a beam must be attached at one of its nodes")
            master, master_point = nodes[part.parent][node], pos[node]
        rot = rot_parent @ ori
        anchor = origin + rot_parent @ np.asarray(part.anchor, dtype=float)
        t_p = twist_transport(master_point - anchor) @ master      # tau_{P, node} x_node
        if part.joint_axis is not None:
            axis = np.asarray(part.joint_axis, dtype=float)
            t_p = t_p.copy()
            t_p[3:, joint] += rot @ (axis / np.linalg.norm(axis))
            k_tot[joint, joint] += part.joint_stiffness          # on the joint angle
            c_tot[joint, joint] += part.joint_damping
            joint += 1
        frames.append((rot, anchor, t_p))
        rot6 = scipy.linalg.block_diag(rot, rot)
        if part.beam is not None:
            k_b, m_b = beam_matrices(part.beam)
            local_nodes = part.beam.node_positions()
            nn = len(local_nodes)
            t = np.zeros((6 * nn, n))
            root = rigid_modes(local_nodes[:1]) @ rot6.T @ t_p       # root node DOFs in the beam frame
            t[:6] = root
            t[6:, free:free + 6 * (nn - 1)] = np.eye(6 * (nn - 1))
            m_tot += t.T @ m_b @ t
            k_tot += t.T @ k_b @ t
            nodes[i] = [rot6 @ t[6 * k:6 * k + 6] for k in range(nn)]
            positions[i] = anchor + local_nodes @ rot.T
            free += 6 * (nn - 1)
        else:
            d = _rigid_mass(part.mass, rot @ np.asarray(part.cg, dtype=float),
                            rot @ np.asarray(part.inertia, dtype=float) @ rot.T)
            m_tot += t_p.T @ d @ t_p
            if part.spin_momentum:
                z = rot[:, 2]
                g6 = np.zeros((6, 6))
                g6[3:, 3:] = -part.spin_momentum * skew(z)
                g_tot += t_p.T @ g6 @ t_p
    return TreeModel(0.5 * (m_tot + m_tot.T), 0.5 * (k_tot + k_tot.T), 0.5 * (g_tot - g_tot.T), n_joints,
                     frames, nodes, positions, c_tot)


def cantilever_with_tip(beam: Beam, mass: float, cg: Sequence[float], inertia: np.ndarray,
                        n_modes: int | None = None) -> dict:
    """Modal data of a beam carrying a rigid body at its tip node, as one flexible body.

    The body's 6x6 mass at the tip node (rigidly attached there, cg from the node in the
    beam frame) is added to the beam's mass matrix; then the rigid mass properties, the
    clamped-free modes and L_P are computed as in ``fem.cantilever_modal_data``. Returns
    ``mass``, ``cg``, ``inertia``, ``omega``, ``L_P``, ``shapes``.
    """
    k, m = beam_matrices(beam)
    m = m.copy()
    m[-6:, -6:] += _rigid_mass(mass, np.asarray(cg, dtype=float), np.asarray(inertia, dtype=float))
    t_r = rigid_modes(beam.node_positions())
    d_p = t_r.T @ m @ t_r
    d_p = 0.5 * (d_p + d_p.T)
    total = d_p[0, 0]
    pa = -np.array([d_p[2, 4], d_p[0, 5], d_p[1, 3]]) / total
    inertia_a = d_p[3:, 3:] + total * skew(pa) @ skew(pa)
    free = slice(6, None)
    w2, phi = scipy.linalg.eigh(k[free, free], m[free, free])
    if n_modes is not None:
        w2, phi = w2[:n_modes], phi[:, :n_modes]
    return {"mass": float(total), "cg": pa, "inertia": 0.5 * (inertia_a + inertia_a.T), "omega": np.sqrt(w2),
            "L_P": phi.T @ (m[free, :] @ t_r), "shapes": phi}


def static_flexibility(beam: Beam, node: int) -> np.ndarray:
    """6x6 static flexibility of the clamped beam at a node (beam frame): K_ff^-1 block."""
    k, _ = beam_matrices(beam)
    flex = np.linalg.inv(k[6:, 6:])
    s = slice(6 * (node - 1), 6 * node)
    return flex[s, s]

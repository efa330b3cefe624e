"""The direct dynamics model and the mass properties of a tree as LFTs of its uncertain numbers.

Some numbers of the flattened tree are given as scalar LFTs of normalised
parameters (an uncertain mass, anchor coordinate, modal frequency, or the
variable ``t = tan(theta/k)``, k = 2 or 4, of an uncertain joint angle); the model is then
assembled with LFT algebra (:mod:`satdyn.core.lft`) along the same route as
the guide's chapter 2, so that it is exactly the model built at any value of
the parameters:

    M(s) = sum_b J_b^T M_b(s) J_b                        (eqs. 2.4, 2.14, 2.6)

* ``J_b`` maps the model's inputs ``[a_R; dw/dt; joint accelerations]`` to the
  acceleration of body b at its anchor P_b, in b's frame (the transport
  tau_{P_b R} of eq. 2.1 and the joint axes of eq. 2.14);
* ``M_b(s)`` is the body's own model at P_b (eqs. 2.5-2.7):
  ``tau_AP^T diag(m 1, I_A) tau_AP``, minus the cantilevered modes
  ``L^T L s^2 / (s^2 + 2 zeta w s + w^2)``, plus the spinning top's
  ``-(1/s) I_w Omega (*z_a)``.

Each mode is written as in the block diagram of the guide's Figure 2.3, with
states ``(w eta, d eta / dt)``, so that its frequency appears twice and its
damping once: the fewest a second-order system allows. Every product still
adds repetitions (a position appears in the J of every body it moves);
:meth:`~satdyn.core.lft.Lft.reduced` then removes what the structure makes
redundant. What it cannot remove depends on the order in which products are
written (the blocks of an LFT do not commute in the count), so the model at G
and the inertia at G are written in the orders that give fewer: the positions
before the mass fractions in ``(*G)`` (:func:`centre_skew`), and the masses
once, in a Schur complement, in the inertia at G (:func:`pair_matrix`).
"""

from __future__ import annotations

from collections.abc import Mapping

import numpy as np

from . import lft as L
from .lft import Lft, combination, constant, hstack, vstack
from .tree import LocalData, Topology, rotations

__all__ = ["SymbolicData", "lft_tree", "direct_lft", "mass_properties_lft"]

_E = [np.zeros((3, 3)) for _ in range(3)]
for _k, (_i, _j) in enumerate(((2, 1), (0, 2), (1, 0))):  # skew(v) = sum_k v_k E_k
    _E[_k][_i, _j], _E[_k][_j, _i] = 1.0, -1.0


class SymbolicData:
    """The numbers of a :class:`LocalData`, some of them replaced by scalar LFTs.

    Parameters
    ----------
    local : LocalData
        Nominal values, without batch dimensions.
    slots : mapping of (array name, index tuple) to Lft
        The uncertain numbers. ``("joint_angle", (b,))`` holds ``t = tan(theta/k)``
        of the angle instead of the angle.
    angle_factors : mapping of body index to int
        k of each uncertain joint angle's ``t = tan(theta/k)``: 2 or 4 (default 4).
    """

    def __init__(self, local: LocalData, slots: Mapping[tuple[str, tuple], Lft],
                 angle_factors: Mapping[int, int] | None = None):
        self.local = local
        self.slots = dict(slots)
        self.angle_factors = dict(angle_factors or {})

    def scalar(self, name: str, index: tuple) -> Lft:
        x = self.slots.get((name, tuple(index)))
        return x if x is not None else constant([[getattr(self.local, name)[index]]])

    def array(self, name: str, prefix: tuple, shape: tuple) -> Lft:
        """The sub-array ``local.<name>[prefix]`` of the given shape (a vector is a column)."""
        base = np.asarray(getattr(self.local, name)[prefix], dtype=float).reshape(shape)
        groups: dict[int, tuple[Lft, np.ndarray]] = {}
        for (n, index), x in self.slots.items():
            if n != name or index[:len(prefix)] != prefix:
                continue
            rest = index[len(prefix):]
            e = np.zeros(base.size)
            e[np.ravel_multi_index(rest, getattr(self.local, name).shape[len(prefix):])] = 1.0
            entry = groups.setdefault(id(x), (x, np.zeros(shape)))
            entry[1][...] += e.reshape(shape)
            base = base.copy()
            base.flat[np.flatnonzero(e)] = 0.0
        return combination(base, groups.values())


def skew(v: Lft) -> Lft:
    """``(*v)`` of a 3x1 LFT."""
    return combination(np.zeros((3, 3)), [(v[k:k + 1, 0:1], _E[k]) for k in range(3)])


def _rotation(axis: np.ndarray, t: Lft, factor: int = 4) -> Lft:
    """Rot(axis, theta) of t = tan(theta/k): the Cayley transform C(t) (k = 2), or its square (k = 4).

    ``C(t) = (1 - t K)^-1 (1 + t K) = 2 (1 - t K)^-1 - 1`` is the rotation by
    2 atan(t) about the unit axis (K its cross-product matrix): t appears
    rank(K) = 2 times in C, the fewest a rotation allows (it is not affine in
    any variable). With k = 4 it appears 4 times, and the range of theta may
    cross 180 deg (only 360 deg is singular).
    """
    k = np.array([[0.0, -axis[2], axis[1]], [axis[2], 0.0, -axis[0]], [-axis[1], axis[0], 0.0]])
    cayley = 2.0 * combination(np.eye(3), [(t, -k)]).inv() - np.eye(3)
    return cayley if factor == 2 else cayley @ cayley


def _transport(v: Lft | None, v_skew: Lft | None = None) -> Lft:
    """The 6x6 kinematic model [[1, (*v)], [0, 1]] of eq. 2.1 for a 3x1 LFT v (or its ``(*v)``)."""
    sv = skew(v) if v_skew is None else v_skew
    return vstack([hstack([np.eye(3), sv]), hstack([np.zeros((3, 3)), np.eye(3)])])


def _blockdiag2(r: Lft) -> Lft:
    z = np.zeros((3, 3))
    return vstack([hstack([r, z]), hstack([z, r])])


class _Placed:
    """Rotations, anchors and joint axes of every body in R_b, as LFTs."""

    def __init__(self, topology: Topology, data: SymbolicData):
        local = data.local
        nb = topology.n_bodies
        self.rotation: list[Lft] = [constant(np.eye(3))] * nb
        self.anchor: list[Lft] = [constant(np.zeros((3, 1)))] * nb
        for level in topology.levels[1:]:
            for b in level:
                p = topology.parent[b]
                frame = constant(local.orientation[b])
                t = data.slots.get(("joint_angle", (b,)))
                if topology.revolute[b] or t is not None or local.joint_angle[b] != 0:   # locked joints too
                    axis = local.joint_axis[b]
                    rot = (_rotation(axis, t, data.angle_factors.get(b, 4)) if t is not None
                           else constant(rotations(axis, local.joint_angle[b])))
                    frame = frame @ rot
                self.rotation[b] = (self.rotation[p] @ frame).reduced()
                self.anchor[b] = (self.anchor[p] + self.rotation[p] @ data.array("anchor", (b,), (3, 1))).reduced()
        self.joint_axis = [(self.rotation[b] @ local.joint_axis[b].reshape(3, 1)).reduced()
                           for b in topology.joint_body]
        self._topology, self._data = topology, data
        self._cg_skews: list[Lft] | None = None

    def cg_skews(self) -> list[Lft]:
        """``(*q_b)`` of every body's centre of mass q_b in R_b, each vector's skew taken in its own frame.

        ``(*(R v)) = R (*v) R^T``: a position or centre of mass given in a turned
        frame then stands between the rotation and its transpose, as it does in
        the body's own terms ``J_b^T M_b J_b`` (written from ``(*(R v))``, it
        would follow the rotation there, and an uncertain angle and a centre of
        mass below it would each be doubled).
        """
        if self._cg_skews is None:
            topology, data = self._topology, self._data
            anchor = [constant(np.zeros((3, 3)))] * topology.n_bodies
            for level in topology.levels[1:]:
                for b in level:
                    p = topology.parent[b]
                    r = self.rotation[p]
                    anchor[b] = (anchor[p] + r @ skew(data.array("anchor", (b,), (3, 1))) @ r.T).reduced()
            self._cg_skews = [(anchor[b] + self.rotation[b] @ skew(data.array("cg", (b,), (3, 1)))
                               @ self.rotation[b].T).reduced() for b in range(topology.n_bodies)]
        return self._cg_skews


def lft_tree(topology: Topology, data: SymbolicData) -> _Placed:
    """Place every body in R_b (rotations, anchors, joint axes) with LFT arithmetic."""
    return _Placed(topology, data)


def pair_matrix(topology: Topology, data: SymbolicData) -> Lft:
    """``P = m m^T / M - diag(m)`` (n x n, m the bodies' masses, M their sum), each mass once.

    ``M (*G)^T (*G) - sum_c m_c (*q_c)^T (*q_c) = Q^T (P kron 1) Q`` with Q the
    stacked ``(*q_c)``: P holds all that the masses do to the inertia at G.
    It is the Schur complement of the (n+1) x (n+1) matrix
    ``K = -sum_c m_c w_c w_c^T``, ``w_c = [e_c; -1]`` (``[[-diag(m), m], [m^T, -M]]``),
    affine in each mass with a rank-one coefficient; the Schur complement
    keeps K's single repetition of each mass (:func:`~satdyn.core.lft.schur_complement`),
    where ``m (1/M) m^T`` would hold each mass three times.
    """
    n = topology.n_bodies
    terms = []
    base = np.zeros((n + 1, n + 1))
    for c in range(n):
        w = np.zeros((n + 1, 1))
        w[c, 0], w[n, 0] = 1.0, -1.0
        terms.append((data.scalar("mass", (c,)), -w @ w.T))
    k = combination(base, terms)
    return L.schur_complement(k, 1).reduced()


def mass_properties_lft(topology: Topology, data: SymbolicData, placed: _Placed | None = None):
    """Total mass (1x1), centre of mass G (3x1) and inertia at G (3x3) in R_b, as LFTs.

    The inertia at G is ``sum_b R_b I_b R_b^T - Q^T (P kron 1_3) Q`` (Huygens-Steiner
    summed over the bodies; P from :func:`pair_matrix`, Q the stacked ``(*q_c)`` of
    the bodies' centres of mass): the masses enter once, in P, and the positions
    once on each side, in Q.
    """
    placed = placed or _Placed(topology, data)
    n = topology.n_bodies
    mass = constant([[0.0]])
    first = constant(np.zeros((3, 1)))
    rotated = constant(np.zeros((3, 3)))
    for b in range(n):
        m = data.scalar("mass", (b,))
        r = placed.rotation[b]
        c = placed.anchor[b] + r @ data.array("cg", (b,), (3, 1))
        mass = mass + m
        first = first + c @ m
        rotated = rotated + r @ data.array("inertia", (b,), (3, 3)) @ r.T
    mass, first, rotated = mass.reduced(), first.reduced(), rotated.reduced()
    cg = (first @ mass.inv()).reduced()
    perm = (np.arange(3)[:, None] + 3 * np.arange(n)[None, :]).ravel()   # rows (c, i) -> (i, c)
    q = vstack(placed.cg_skews())[perm, :].reduced()
    inertia_g = (rotated - q.T @ pair_matrix(topology, data).kron_identity(3) @ q).reduced()
    return mass, cg, inertia_g


def _modes(data: SymbolicData, rows: np.ndarray) -> Lft:
    """-L^T L s^2/(s^2 + 2 zeta w s + w^2) of a body's modes (L: k x 6), as an LFT."""
    k = len(rows)
    lp = vstack([data.array("participation", (int(i),), (1, 6)) for i in rows])
    w = L.block_diag([data.scalar("omega", (int(i),)) for i in rows])
    z = L.block_diag([data.scalar("zeta", (int(i),)) for i in rows])
    eye, zero = np.eye(k), np.zeros((k, k))
    # x1 = w eta, x2 = d eta/dt:  dx1 = w x2,  dx2 = -w (x1 + 2 zeta x2) - L u
    inner = vstack([hstack([zero, eye, np.zeros((k, 6))]), hstack([eye, 2.0 * z, np.zeros((k, 6))])])
    q = L.block_diag([w, w]) @ inner                                  # [w x2; w (x1 + 2 zeta x2)]
    dx = vstack([hstack([eye, zero]), hstack([zero, -eye])]) @ q - vstack(
        [np.zeros((k, 2 * k + 6)), hstack([np.zeros((k, 2 * k)), lp])])
    out = vstack([hstack([np.eye(2 * k)]), hstack([np.zeros((6, k)), lp.T])]) @ dx   # [dx1; dx2; L^T dx2]
    return out.reduced().with_block(L.INTEGRATOR, 2 * k)


def _body_model(topology: Topology, data: SymbolicData, b: int) -> Lft:
    """M_b(s) at the anchor, in the body frame (eqs. 2.5, 2.6, 2.7)."""
    m = data.scalar("mass", (b,))
    c = data.array("cg", (b,), (3, 1))
    tau = _transport(-c)   # tau_AP, with [AP] = -c
    rigid = L.block_diag([m.kron_identity(3), data.array("inertia", (b,), (3, 3))])
    rows = np.flatnonzero(topology.mode_body == b)
    if len(rows):
        modal = _modes(data, rows)
        if topology.mode_at_cg[rows].any():   # L_A given: M_P = tau_AP^T M_A tau_AP
            return (tau.T @ (rigid + modal) @ tau).reduced()
        return (tau.T @ rigid @ tau).reduced() + modal
    spinner = np.flatnonzero(topology.spinner_body == b)
    if len(spinner):
        s = int(spinner[0])
        h = data.scalar("spin_inertia", (s,)) @ data.scalar("spin_rate", (s,))
        u = np.zeros((6, 2))
        u[3, 0] = u[4, 1] = 1.0   # x_a, y_a on the rotation block
        gyro = u @ (h @ L.integrator(1)).kron_identity(2) @ np.array([[0.0, 1.0], [-1.0, 0.0]]) @ u.T
        return (tau.T @ rigid @ tau).reduced() + gyro
    return (tau.T @ rigid @ tau).reduced()


def centre_of_mass_weights(topology: Topology, data: SymbolicData, placed: _Placed) -> tuple[Lft, list[Lft]]:
    """The mass fractions ``mu_c = m_c / M`` (n x 1) and every body's ``(*q_c)`` (3x3, q_c its centre of mass).

    ``G = sum_c mu_c q_c``: the centre of mass as a combination of positions
    whose weights depend on the masses alone.
    """
    masses = vstack([data.scalar("mass", (b,)) for b in range(topology.n_bodies)])
    total = constant(np.ones((1, topology.n_bodies))) @ masses
    fractions = (masses @ total.reduced().inv()).reduced()
    return fractions, placed.cg_skews()


def centre_skew(fractions: Lft, cg_skews: list[Lft]) -> Lft:
    """``(*G)`` as ``sum_c mu_c (*q_c)``: the positions enter before the mass fractions.

    ``G = u / M`` and ``sum_c mu_c q_c`` are the same function, but not the
    same LFT: repetitions count the distinct functions that precede and follow
    each occurrence of a block (the rank of its Hankel matrix over words,
    Beck & Doyle 1999), and the blocks of an LFT do not commute in that count.
    In ``(*(u / M))`` the masses are applied first and a position second, after
    the mass fractions ``m_c / M`` of the bodies it moves and those it does not
    move (two functions): each position is doubled in the model at G (8
    repetitions instead of 4 in Spacecraft1u). Here a position acts first, on
    the inputs, and the masses after it.
    """
    n = len(cg_skews)
    stack = vstack(cg_skews)                                        # rows (c, i)
    perm = (np.arange(3)[:, None] + 3 * np.arange(n)[None, :]).ravel()   # rows (i, c)
    return (fractions.T.kron_identity(3) @ stack[perm, :]).reduced()


def direct_lft(topology: Topology, data: SymbolicData, point: Lft | None = None,
               placed: _Placed | None = None, point_skew: Lft | None = None) -> Lft:
    """The direct dynamics model at ``point`` (3x1 LFT in R_b; default O), inputs and outputs in channel order.

    ``point_skew``, if given, is ``(*point)`` written otherwise than from the
    vector (:func:`centre_skew` for G) and is used in place of ``point``.
    """
    placed = placed or _Placed(topology, data)
    nj = topology.n_joints
    n = 6 + nj
    total = constant(np.zeros((n, n)))
    for b in range(topology.n_bodies):
        p = placed.anchor[b]
        cols = [constant(np.vstack([np.eye(3), np.zeros((3, 3))])), vstack([-skew(p), np.eye(3)])]
        for j in range(nj):
            if j in topology.joint_chain[b]:
                r = placed.joint_axis[j]
                lever = skew(r) @ (p - placed.anchor[topology.joint_body[j]])
                cols.append(vstack([lever, r]))
            else:
                cols.append(constant(np.zeros((6, 1))))
        jac = (_blockdiag2(placed.rotation[b].T) @ hstack(cols)).reduced()   # J_b in the body frame
        total = (total + jac.T @ _body_model(topology, data, b) @ jac).reduced()
    if point is None and point_skew is None:
        return total
    # u_O = tau u_R with a_O = a_R + (*R) dw/dt
    tau = _transport(point if point_skew is None else None, point_skew)
    if nj:
        tau = L.block_diag([tau, np.eye(nj)])
    return (tau.T @ total @ tau).reduced()

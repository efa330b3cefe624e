"""The direct model of a tree with ports by recursive condensation from the tips.

Each body i, with everything it carries, is seen from its anchor P_i as a
dynamic mass Z_i(s) over ``[x_Pi; joint accelerations]`` (x_Pi: the twist of
P_i in R_b; the joint channels are those of the whole tree, zero outside the
subtree of i). Walking the tree from the deepest level up:

* a body's own terms at P_i: its rigid mass D_i (SDT guide eq. 2.5), for a
  flexible leaf ``- L_P^T diag(s^2 / (s^2 + 2 zeta w s + w^2)) L_P`` (eq. 2.6),
  for a spinning top ``h (x y^T - y x^T) / s`` on the rotations (eq. 2.7, x, y
  the top's axes in R_b);
* a child c joins its parent through its joint and its anchor (eqs. 1.5 and
  2.14): ``x_Pc = tau_{Pc Pi} x_Pi + a_c theta_dd_c`` (a_c: the joint's axis on
  the rotations), so it adds ``T_c^T Z_c(s) T_c``;
* a flexible body with ports closes the two-port model of each port by what the
  port carries (docs/flexible-trees.md, eq. 2): with its modal coordinates
  eta and the residual-flexibility coordinates d of its ports as ``xi``, a child
  on port k moves with ``x_Pc = tau x_Pi + E_k xi + a_c theta_dd_c``,
  ``E_k = [Psi_k, U_k]``, and the body's equations over ``[x_Pi; theta_dd; xi]``

      [ A_xx   A_xxi  ]      A_xx  = D_i + sum_c T_c^T Z_c T_c
      [ A_xix  A_xixi ]      A_xix = [L_P, 0] + sum_c E_kc^T (Z_c T_c)_{x rows}
                             A_xixi = diag(1 + 2 zeta w / s + w^2 / s^2, Lambda_r^-1 / s^2) + sum_c E_kc^T Z_c E_kc

  condense onto its anchor by one Schur complement,
  ``Z_i = A_xx - A_xxi A_xixi^-1 A_xix``: the TITOP model of the body closed by
  its load (Alazard et al., AIAA 2015-1778; Chebbi et al., Multibody System
  Dynamics 41(1), 2017, for chains).

The hub's Z_0, plus ``(c s + k) / s^2`` on the channel of each joint with a
spring k or a damper c (in parallel with its actuator, as in
:mod:`satdyn.core.assembly`: the joint channels are never condensed, so the
term adds to the result), written at the reference point (eq. 2.1), is the
direct model M(s). This is the block elimination, deepest bodies first, of eq. (3) of
:mod:`satdyn.core.ports` (the extended structured model over all the internal
channels): the same M(s), at a cost linear in the bodies (each step a solve
of the size of one body's modes) instead of the cube of all the modes. At
``s = inf`` it is the elimination of the extended residual mass D_e, whose
pivots ``A_xixi(inf)`` are positive definite exactly when D_e's internal block
is: each is checked, and the first that is not is reported with its body.

A_xix is formed from Z_c itself, not as the transpose of A_xxi: Z_i(s) is
not symmetric when the subtree holds spinning tops (G/s is skew), and even
without them its rounding errors are not, and a chain amplifies a mismatch
between the two blocks (on chains of ``benchmarks/flexible_trees.py``,
taking the transpose left errors of 1e-7 to 4e-6 of the largest entry
between 10 and 100 rad/s on 12 links, and of order 1 on 20; formed as here
the result agrees with the dense condensation of eq. (3) to 3e-12 on 12
links and 2e-10 on 40).
"""

from __future__ import annotations

import numpy as np

from ..errors import ModelError
from ..kinematics import skew
from .assembly import rigid_mass_matrix
from .tree import FlatTree

__all__ = ["condensed_response", "point_accelerations"]


def _congruence(z: np.ndarray, lever: np.ndarray) -> np.ndarray:
    """T^T Z T with T = [[1, (*lever)], [0, 1]] on the first six channels (..., n, n); ``lever`` (..., 3, 3)."""
    z = z.copy()
    z[..., :, 3:6] += z[..., :, :3] @ lever
    z[..., 3:6, :] += np.swapaxes(lever, -1, -2) @ z[..., :3, :]
    return z


def _joint(z: np.ndarray, column: int, axis: np.ndarray) -> np.ndarray:
    """T^T Z T with x = y + [0; a] theta_dd (joint channel ``column``, axis a (..., 3))."""
    z = z.copy()
    z[..., :, column] += (z[..., :, 3:6] @ axis[..., :, None])[..., 0]
    z[..., column, :] += (axis[..., None, :] @ z[..., 3:6, :])[..., 0, :]
    return z


def _groups(index: np.ndarray, count: int) -> list[np.ndarray]:
    """For each of ``count`` owners, the positions of ``index`` equal to it (one pass)."""
    order = np.argsort(index, kind="stable")
    bounds = np.searchsorted(index[order], np.arange(count + 1))
    return [order[bounds[i]:bounds[i + 1]] for i in range(count)]


def condensed_response(tree: FlatTree, internal, s=None, point=None, rigid: bool = False,
                       record: dict | None = None) -> np.ndarray:
    """M(s) of a tree with ports, condensed from the tips (see the module's docstring).

    Parameters
    ----------
    tree : FlatTree
    internal : satdyn.core.ports.Internal
        The carriers' modes and the ports' residual-flexibility directions.
    s : array_like of complex, shape (F,) or (*batch, F), optional
        Laplace variables (rad/s). Omitted: ``s = inf``, the residual mass (the direct
        model's D matrix, real), with the pivots checked.
    point : array_like, shape (..., 3), optional
        Reference point in R_b, from O (m); O when omitted.
    rigid : bool
        Every body rigid (the modes frozen): the rigid mass matrix K, real.
    record : dict, optional
        Filled, for each body with ports, with ``A_xixi^-1 A_xix`` and its ports' E_k, for
        :func:`point_accelerations`.

    Returns
    -------
    ndarray, shape (*batch, F, n, n), or (*batch, n, n) when ``s`` is omitted or ``rigid``
        n = 6 + joints; inputs the accelerations at ``point``, outputs the forces.
    """
    top = tree.topology
    batch = tree.batch_shape
    nb, n = top.n_bodies, 6 + top.n_joints
    infinite = s is None or rigid
    if infinite:
        inv_s = np.zeros(batch + (1,))
    else:
        s = np.atleast_1d(np.asarray(s, dtype=complex))
        with np.errstate(divide="ignore", invalid="ignore"):
            inv_s = np.broadcast_to(1.0 / s.astype(np.result_type(tree.mass, 1j)), batch + s.shape[-1:])
    inv_s2 = inv_s**2
    frame = inv_s.shape                                             # (*batch, F)
    dtype = np.result_type(tree.mass, float) if infinite else np.result_type(tree.mass, 1j)

    d = rigid_mass_matrix(tree.mass, tree.cg - tree.anchor, tree.inertia)    # (..., nb, 6, 6) at P, R_b
    d = np.broadcast_to(d, batch + d.shape[-3:])
    anchor = np.broadcast_to(tree.anchor, batch + (nb, 3))
    omega = np.broadcast_to(tree.omega, batch + (top.n_modes,))
    zeta = np.broadcast_to(tree.zeta, batch + (top.n_modes,))
    participation = np.broadcast_to(tree.mode_participation, batch + (top.n_modes, 6))
    modes_of = _groups(np.asarray(top.mode_body, dtype=int), nb)
    spinners_of = _groups(np.asarray(top.spinner_body, dtype=int), nb)
    children_of = _groups(np.asarray(top.parent, dtype=int)[1:], nb)
    joint_of = {int(b): j for j, b in enumerate(top.joint_body)}
    attach = top.attach_port if top.attach_port is not None else -np.ones(nb, dtype=int)
    rows_of = _groups(np.asarray(top.port_row, dtype=int), top.n_ports)
    ports_of = _groups(np.asarray(top.port_body, dtype=int), nb)

    pending: dict[int, np.ndarray] = {}
    for level in reversed(top.levels):
        for b in (int(x) for x in level):
            z = np.zeros(frame + (n, n), dtype=dtype)
            z[..., :6, :6] = d[..., b, None, :, :]
            modes = modes_of[b]
            carrier = b in internal.mode_columns
            if len(modes) and not carrier and not rigid:            # a flexible leaf (eq. 2.6)
                lam = 1.0 + 2 * zeta[..., None, modes] * omega[..., None, modes] * inv_s[..., None] \
                    + omega[..., None, modes] ** 2 * inv_s2[..., None]
                lp = participation[..., None, modes, :]
                z[..., :6, :6] -= np.swapaxes(lp, -1, -2) @ (lp / lam[..., None])
            if not rigid:
                for t in spinners_of[b]:                           # eq. 2.7
                    rot = np.broadcast_to(tree.rotation[..., b, :, :], batch + (3, 3))
                    x, y = rot[..., :, 0], rot[..., :, 1]
                    g = x[..., :, None] * y[..., None, :] - y[..., :, None] * x[..., None, :]
                    h = np.broadcast_to(tree.spinner_momentum[..., t], batch)
                    z[..., 3:6, 3:6] += (h[..., None, None] * g)[..., None, :, :] * inv_s[..., None, None]
            kids = [int(c) for c in children_of[b] + 1]
            if carrier and not rigid:
                z = _close_ports(tree, internal, b, z, kids, pending, joint_of, attach, rows_of, ports_of, anchor,
                                 participation, omega, zeta, inv_s, inv_s2, check=s is None, record=record)
            else:
                for c in kids:
                    z += _congruence(_child(tree, pending.pop(c), c, b, joint_of, anchor), _lever(anchor, b, c))
            pending[b] = z
    z = pending.pop(0)
    if not rigid:   # the joints' springs and dampers, in parallel with their actuators (core/assembly.py)
        for j, (k, c) in enumerate(zip(top.joint_stiffness, top.joint_damping)):
            if k or c:
                z[..., 6 + j, 6 + j] += c * inv_s + k * inv_s2
    if point is not None:
        lever = skew(np.broadcast_to(np.asarray(point, dtype=float), batch + (3,)) - anchor[..., 0, :])
        z = _congruence(z, lever[..., None, :, :])
    return z[..., 0, :, :] if infinite else z


def _child(tree: FlatTree, z: np.ndarray, c: int, b: int, joint_of: dict, anchor: np.ndarray) -> np.ndarray:
    """A child's dynamic mass through its joint, at its own anchor: over [y; theta_dd], y = x_Pc - a_c theta_dd_c."""
    if c in joint_of:
        j = joint_of[c]
        axis = np.broadcast_to(tree.joint_axis[..., j, :], tree.batch_shape + (3,))
        z = _joint(z, 6 + j, axis[..., None, :])
    return z


def _lever(anchor: np.ndarray, b: int, c: int) -> np.ndarray:
    """(*(P_b - P_c)), shaped to broadcast over the frequencies: x_Pc = tau x_Pb."""
    return skew(anchor[..., b, :] - anchor[..., c, :])[..., None, :, :]


def _close_ports(tree, internal, b, z, kids, pending, joint_of, attach, rows_of, ports_of, anchor, participation,
                 omega, zeta, inv_s, inv_s2, check, record=None):
    """Add a carrier's children through its ports and condense its modal and residual coordinates xi."""
    top = tree.topology
    batch, frame = tree.batch_shape, inv_s.shape
    n = z.shape[-1]
    modes, cols = internal.mode_columns[b]
    nm = len(modes)
    offset, res = nm, {}
    for k in ports_of[b]:
        if int(k) in internal.residual_columns:
            rcols, u, eig = internal.residual_columns[int(k)]
            res[int(k)] = (offset, rcols, u, eig)
            offset += len(rcols)
    m = offset
    a_xi = np.zeros(frame + (n, m), dtype=z.dtype)
    a_ii = np.zeros(frame + (m, m), dtype=z.dtype)
    diag = np.arange(nm)
    a_ii[..., diag, diag] = 1.0 + 2 * zeta[..., None, modes] * omega[..., None, modes] * inv_s[..., None] \
        + omega[..., None, modes] ** 2 * inv_s2[..., None]
    for k, (o, rcols, u, eig) in res.items():
        r = np.arange(o, o + len(rcols))
        a_ii[..., r, r] = (1.0 / eig)[..., None, :] * inv_s2[..., None]
    a_xi[..., :6, :nm] = np.swapaxes(participation[..., modes, :], -1, -2)[..., None, :, :]
    a_ix = np.array(np.swapaxes(a_xi, -1, -2))
    for c in kids:
        z1 = _child(tree, pending.pop(c), c, b, joint_of, anchor)
        lever = _lever(anchor, b, c)
        z += _congruence(z1, lever)
        k = int(attach[c])
        if k < 0:
            continue
        e = _port_map(tree, k, modes, res, m, rows_of)[..., None, :, :]
        ze = z1[..., :, :6] @ e                                      # (..., F, n, m)
        ze[..., 3:6, :] += np.swapaxes(lever, -1, -2) @ ze[..., :3, :]
        a_xi += ze
        ez = np.swapaxes(e, -1, -2) @ z1[..., :6, :]                 # (..., F, m, n): see the module's docstring
        ez[..., :, 3:6] += ez[..., :, :3] @ lever
        a_ix += ez
        a_ii += np.swapaxes(e, -1, -2) @ z1[..., :6, :6] @ e
    if check:
        _check_pivot(a_ii, internal, b, res, n)
    closed = np.linalg.solve(a_ii, a_ix)
    if record is not None:
        record[b] = (closed, {int(k): _port_map(tree, int(k), modes, res, m, rows_of)[..., None, :, :]
                              for k in ports_of[b]})
    return z - a_xi @ closed


def _port_map(tree, k, modes, res, m, rows_of) -> np.ndarray:
    """E_k (*batch, 6, m): the twist of port k per unit xi of its body (Psi_k; U_k where it has a residual)."""
    e = np.zeros(tree.batch_shape + (6, m))
    rows = rows_of[k]
    e[..., :, np.searchsorted(modes, tree.topology.port_mode[rows])] = np.swapaxes(tree.port_shapes[..., rows, :],
                                                                                   -1, -2)
    if k in res:
        o, rcols, u, _ = res[k]
        e[..., :, o:o + len(rcols)] = u
    return e


def _check_pivot(a_ii, internal, b, res, n):
    """The carrier's block of the extended residual mass, after its subtree's: positive definite."""
    pivot = a_ii.reshape((-1,) + a_ii.shape[-2:])
    try:
        np.linalg.cholesky(pivot)
    except np.linalg.LinAlgError:
        bad = next(i for i in range(len(pivot)) if np.linalg.eigvalsh(pivot[i])[0] <= 0)
        eig, vec = np.linalg.eigh(pivot[bad])
        cols = list(internal.mode_columns[b][1]) + [c for _, rcols, _, _ in res.values() for c in rcols]
        where = internal.labels[int(cols[int(np.argmax(np.abs(vec[:, 0])))]) - n]
        raise ModelError(
            "the residual mass matrix of the extended channels is not positive definite (smallest eigenvalue "
            f"{eig[0]:.3g}, mostly along {where!r}): a port's residual flexibility or a mode carries no mass, "
            "or a degree of freedom has no mass or inertia") from None


def point_accelerations(tree: FlatTree, internal, s, point, targets) -> np.ndarray:
    """Accelerations of points per unit force at ``point``: the condensation, then a walk down the tree.

    With u = M(s)^-1 (the physical accelerations per unit force), each body's anchor moves with
    ``x_Pc = tau_{Pc Pb} x_Pb + E_k xi_b + a_c theta_dd_c`` and each body with ports with
    ``xi_b = -A_xixi^-1 A_xix [x_Pb; theta_dd]`` (the back-substitution of the condensation):
    linear in the bodies, as the condensation.

    Parameters
    ----------
    targets : sequence of (body, port, coordinates)
        A port (its twist, the deformation included), or a point of a body (R_b, from O; its
        anchor when None) moving with the body's anchor.

    Returns
    -------
    ndarray, shape (*batch, F, 6 len(targets), n)
        Linear then angular acceleration of each target (R_b) per unit force and torque at
        ``point`` and joint torque.
    """
    top = tree.topology
    batch = tree.batch_shape
    record: dict = {}
    z = condensed_response(tree, internal, s, point, record=record)
    u = np.linalg.inv(z)
    anchor = np.broadcast_to(tree.anchor, batch + (top.n_bodies, 3))
    lever = skew(np.broadcast_to(np.asarray(point, dtype=float), batch + (3,)) - anchor[..., 0, :])
    u_o = u.copy()                                                   # x_O = tau_{O R} x_R
    u_o[..., :3, :] += lever[..., None, :, :] @ u[..., 3:6, :]
    joints = u_o[..., 6:, :]
    joint_of = {int(b): j for j, b in enumerate(top.joint_body)}
    attach = top.attach_port if top.attach_port is not None else -np.ones(top.n_bodies, dtype=int)
    wanted = {int(b) for b, _, _ in targets} | set()
    for b, _, _ in targets:  # the path from each target's body to the hub
        b = int(b)
        while b > 0:
            b = int(top.parent[b])
            wanted.add(b)
    twist = {0: u_o[..., :6, :]}
    xi: dict = {}

    def modal(b):
        if b not in xi:
            xi[b] = -record[b][0] @ np.concatenate([twist[b], joints], axis=-2)
        return xi[b]

    for level in top.levels[1:]:
        for c in (int(x) for x in level):
            if c not in wanted:
                continue
            b = int(top.parent[c])
            x = _moved(twist[b], anchor[..., b, :], anchor[..., c, :])
            if attach[c] >= 0:
                x = x + record[b][1][int(attach[c])] @ modal(b)
            if c in joint_of:
                j = joint_of[c]
                axis = np.broadcast_to(tree.joint_axis[..., j, :], batch + (3,))
                x[..., 3:6, :] += axis[..., None, :, None] * joints[..., None, j, :]
            twist[c] = x
    rows = []
    for b, port, coordinates in targets:
        b = int(b)
        if port is not None:
            where = np.broadcast_to(tree.port_point[..., port, :], batch + (3,))
            rows.append(_moved(twist[b], anchor[..., b, :], where) + record[b][1][int(port)] @ modal(b))
        elif coordinates is None:
            rows.append(twist[b])
        else:
            rows.append(_moved(twist[b], anchor[..., b, :], np.broadcast_to(coordinates, batch + (3,))))
    return np.concatenate(rows, axis=-2) if rows else np.zeros(u.shape[:-2] + (0, u.shape[-1]), dtype=u.dtype)


def _moved(x: np.ndarray, frm: np.ndarray, to: np.ndarray) -> np.ndarray:
    """tau_{to frm} x: the twist at ``to`` of a rigid motion given at ``frm`` (..., F, 6, k)."""
    out = x.copy()
    out[..., :3, :] += skew(frm - to)[..., None, :, :] @ x[..., 3:6, :]
    return out

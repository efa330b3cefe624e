"""Flexible bodies anywhere in the tree: the two-port model, condensed exactly.

A flexible body B clamped at P whose points C_k (its *ports*) carry
appendages, or whose motions are wanted as outputs, is described by its
cantilevered modes (clamped at P, free elsewhere: omega, zeta, L_P as for a
leaf, SDT guide eq. 2.6) and, at each port, the 6 x N matrix Psi_k of the
motions of C_k per unit modal coordinate. Its nodal displacements are
``u = T_P x_P + Phi eta`` (the hybrid-cantilevered model of section 2.3.2),
so the twist of C_k is

    x_Ck = tau_{Ck P} x_P + Psi_k eta''                                  (1)

and what is attached at C_k moves with (1). This is the two-port (TITOP)
model of Alazard et al. (AIAA 2015-1778) and Perez et al. (JDSMC 138(12),
2016): with the accelerations of P and the wrenches at the C_k as inputs,
the body's own equations are

    W_P = D_P x_P'' + L_P^T eta'' - sum_k tau_{Ck P}^T W_Ck
    eta'' + 2 zeta omega eta' + omega^2 eta = -L_P x_P'' + sum_k Psi_k^T W_Ck    (2)

(W_Ck: the wrench the appendages carried at C_k apply on the body, at C_k). satdyn does
not invert the C channels body by body as a TITOP chain would: it keeps the
modal coordinates eta of every body that has ports as *internal channels*
of the tree, next to the hub's twist and the joint accelerations, with their
modal stiffness and damping, and writes the whole tree in the structured form
of :mod:`satdyn.core.assembly` over the extended channels ``u_e = [u; eta'']``:

    M_e(s) = K_e - Phi_e^T diag(s^2 / (s^2 + 2 zeta w s + w^2)) Phi_e + G_e / s

where every body i adds ``J_i^T D_i J_i`` (J_i: the twist of its anchor as a
function of u_e, built down the tree with (1)), a body with ports adds its
couplings ``L_P J_P`` and its unit modal mass, the leaves' modes and the
spinning tops enter Phi_e and G_e as before. The physical model is the exact
condensation of the internal channels, which carry no external load:

    M(s) = M_uu - M_ui (M_ii + Z_i(s))^-1 M_iu,   Z_i(s) = C_i / s + K_i / s^2  (3)

with ``K_i = diag(omega^2)``, ``C_i = diag(2 zeta omega)``. Eq. (3) is the
closing of the two-port's C channel by what the port carries (Chebbi et al.,
Multibody System Dynamics 41(1), 2017, for chains). Where a port gives the
static flexibility F_k of the body at C_k, the flexibility of the modes left
out, ``F_k - Psi_k diag(1/omega^2) Psi_k^T`` (the residual flexibility), is
added at C_k as a massless spring of r_k = rank internal channels
(Craig-Chang's residual-flexibility correction): the statics at C_k are then
exact for the data given, with any number of modes.

The state-space realisation keeps the states of the structured form plus
``[q_i; q_i']`` of the internal channels. The internal equations
``M_e(s) u_e = [y; -K_i q_i - C_i q_i']`` are solved for u_e with the
extended residual mass ``D_e = K_e - Phi_e^T Phi_e``, which must be positive
definite (the residual mass at the ports): the inverse model is exact, and its
extended outputs u_e give the acceleration of any point of any body (a port of
a flexible body, any point of a rigid one) by one more Jacobian.
"""

from __future__ import annotations

from dataclasses import dataclass, replace
from functools import cached_property

import numpy as np

from ..errors import ModelError
from ..kinematics import cross, skew
from .assembly import StructuredModel, rigid_mass_matrix
from .condensation import condensed_response
from .frequency import direct_response as _structured_direct_response
from .realization import direct_matrices as _structured_direct_matrices
from .realization import inverse_matrices as _structured_inverse_matrices
from .realization import mode_groups
from .tree import FlatTree

__all__ = ["PortedModel", "ported_model", "body_jacobians", "point_jacobian", "has_ports",
           "direct_response", "inverse_response", "direct_matrices", "inverse_matrices",
           "extended_inverse_matrices", "RESIDUAL_TOLERANCE"]

#: Directions of a residual flexibility below this fraction of its largest are taken as rigid.
RESIDUAL_TOLERANCE = 1e-9


def has_ports(tree: FlatTree) -> bool:
    """Whether the tree has flexible bodies with ports (then :func:`ported_model` builds its model)."""
    return tree.topology.n_ports > 0


@dataclass(frozen=True)
class Internal:
    """The internal channels of a tree: carriers' modes and residual-flexibility springs.

    Attributes
    ----------
    carriers : tuple of int
        Bodies with ports, whose modes are internal channels.
    mode_columns : dict
        Body -> (global mode indices, extended channel columns).
    residual_columns : dict
        Port -> (channel columns, U (..., 6, r) the directions in R_b).
    labels : tuple of str
        One label per internal channel.
    """

    carriers: tuple[int, ...]
    mode_columns: dict
    residual_columns: dict
    labels: tuple[str, ...]


@dataclass(frozen=True)
class Extended:
    """The extended structured model of eq. (3), dense in the internal channels (for realisations).

    Attributes
    ----------
    model : StructuredModel
        M_e(s) over ``[u; internal]`` (u: hub twist at the reference point and joint accelerations).
    stiffness, damping : ndarray, shape (..., ni, ni)
        K_i and C_i of the internal channels (eq. 3).
    jacobians : ndarray, shape (..., nb, 6, n_e)
        Twist of each body's anchor P (in R_b) per unit extended channel acceleration.
    port_jacobians : ndarray, shape (..., np, 6, n_e)
    """

    model: StructuredModel
    stiffness: np.ndarray
    damping: np.ndarray
    jacobians: np.ndarray
    port_jacobians: np.ndarray


@dataclass(frozen=True, eq=False)
class PortedModel:
    """The direct model of a tree with ports, at a reference point.

    Frequency responses, the residual mass (D) and the rigid mass matrix come from the
    recursive condensation of :mod:`satdyn.core.condensation` (linear in the bodies);
    the extended structured model of eq. (3), dense in the internal channels, is built
    on first use (state-space realisations, point outputs).

    Attributes
    ----------
    tree : FlatTree
    internal : Internal
        The internal channels: carriers' modes and residual-flexibility springs.
    point : ndarray, shape (..., 3)
        The reference point in R_b, from O (m).
    """

    tree: FlatTree
    internal: Internal
    point: np.ndarray

    @property
    def n_physical(self) -> int:
        """Number of physical channels n = 6 + joints."""
        return 6 + self.tree.topology.n_joints

    @property
    def size(self) -> int:
        return self.n_physical

    @property
    def internal_labels(self) -> tuple[str, ...]:
        return self.internal.labels

    @property
    def n_internal(self) -> int:
        return len(self.internal.labels)

    @property
    def batch_shape(self) -> tuple[int, ...]:
        return self.tree.batch_shape

    @property
    def _carrier_modes(self) -> np.ndarray:
        return np.concatenate([np.zeros(0, dtype=int)] + [m for m, _ in self.internal.mode_columns.values()])

    @property
    def spring_states(self) -> list[tuple[int, str]]:
        """(joint, "angle" or "rate") of each state of the joint springs and dampers (as StructuredModel's)."""
        top = self.tree.topology
        out = []
        for j, (k, c) in enumerate(zip(top.joint_stiffness, top.joint_damping)):
            out += [(j, "angle"), (j, "rate")] if k else [(j, "rate")] if c else []
        return out

    @property
    def n_states(self) -> int:
        top = self.tree.topology
        leaves = top.n_modes - len(self._carrier_modes)
        return 2 * leaves + 2 * top.n_spinners + len(self.spring_states) + 2 * self.n_internal

    @cached_property
    def mass_matrix(self) -> np.ndarray:
        """The rigid mass matrix of the physical channels (all bodies rigid)."""
        return condensed_response(self.tree, self.internal, point=self.point, rigid=True)

    @property
    def omega(self) -> np.ndarray:
        """Cantilevered frequencies of every mode (leaves' then carriers'), for plotting ranges."""
        top = self.tree.topology
        w = np.broadcast_to(self.tree.omega, self.batch_shape + (top.n_modes,))
        carriers = self._carrier_modes
        leaf = np.ones(top.n_modes, dtype=bool)
        leaf[carriers] = False
        return np.concatenate([w[..., leaf], w[..., carriers]], axis=-1)

    @property
    def gyro_momentum(self) -> np.ndarray:
        return np.asarray(self.tree.spinner_momentum).copy()

    @cached_property
    def feedthrough(self) -> np.ndarray:
        """The condensed residual mass D_uu - D_ui D_ii^-1 D_iu: the direct model's D matrix.

        Raises :class:`~satdyn.errors.ModelError` when D_ii is not positive definite.
        """
        return condensed_response(self.tree, self.internal, point=self.point)

    def at(self, point) -> PortedModel:
        """The same model written at another point of R_b (eq. 2.1 on the hub channels)."""
        point = np.array(np.broadcast_to(np.asarray(point, dtype=float), self.batch_shape + (3,)))
        return replace(self, point=point)

    # the dense extended model (eq. 3), on first use
    @cached_property
    def dense(self) -> Extended:
        return _extended_at(_extended(self.tree, self.internal), self.point)

    @property
    def extended(self) -> StructuredModel:
        return self.dense.model

    @property
    def stiffness(self) -> np.ndarray:
        return self.dense.stiffness

    @property
    def damping(self) -> np.ndarray:
        return self.dense.damping

    @property
    def jacobians(self) -> np.ndarray:
        return self.dense.jacobians

    @property
    def port_jacobians(self) -> np.ndarray:
        return self.dense.port_jacobians


def _extended_at(ext: Extended, point) -> Extended:
    """The extended model written at another point (eq. 2.1 on the hub channels).

    ``u_old = t u_new`` with t the identity but for ``t[:3, 3:6] = (*(R_new - R_old))``;
    applied to the three columns it changes, so that moving costs O(channels^2).
    """
    e = ext.model
    point = np.broadcast_to(np.asarray(point, dtype=float), e.batch_shape + (3,))
    lever = skew(point - e.point)

    def right_batched(x, extra):
        lv = lever.reshape(lever.shape[:-2] + (1,) * extra + lever.shape[-2:])
        x = x.copy()
        x[..., 3:6] += x[..., :3] @ lv
        return x

    k = right_batched(e.mass_matrix, 0)
    k = np.swapaxes(right_batched(np.swapaxes(k, -1, -2), 0), -1, -2)
    model = replace(e, point=np.array(point), mass_matrix=k, modal_inputs=right_batched(e.modal_inputs, 0),
                    gyro_inputs=right_batched(e.gyro_inputs, 0))
    return replace(ext, model=model, jacobians=right_batched(ext.jacobians, 1),
                   port_jacobians=right_batched(ext.port_jacobians, 1))


# --------------------------------------------------------------------------- assembly


def _internal(tree: FlatTree) -> Internal:
    top = tree.topology
    n0 = 6 + top.n_joints
    carriers = tuple(int(b) for b in dict.fromkeys(top.port_body.tolist()))
    mode_columns, labels = {}, []
    col = n0
    for b in carriers:
        modes = np.flatnonzero(top.mode_body == b)
        mode_columns[b] = (modes, np.arange(col, col + len(modes)))
        labels += [f"Mode {k + 1} {top.paths[b]}" for k in range(len(modes))]
        col += len(modes)
    residual_columns = {}
    attach = top.attach_port if top.attach_port is not None else np.zeros(0, dtype=int)
    loaded = set(attach[attach >= 0].tolist())
    for k in range(top.n_ports):
        flex = tree.port_flexibility[..., k, :, :]
        if k not in loaded or not np.any(flex):  # a free port takes no load: no residual deflection
            continue
        rows = np.flatnonzero(top.port_row == k)
        psi = tree.port_shapes[..., rows, :]                      # (..., N, 6) = Psi^T in R_b
        w2 = tree.omega[..., top.port_mode[rows]] ** 2
        res = flex - np.swapaxes(psi, -1, -2) @ (psi / w2[..., None])
        res = 0.5 * (res + np.swapaxes(res, -1, -2))
        eig, vec = np.linalg.eigh(res)
        first = eig.reshape(-1, 6)[0]
        keep = first > RESIDUAL_TOLERANCE * max(first.max(), 1e-300)
        if not keep.any():
            continue
        r = int(keep.sum())
        residual_columns[k] = (np.arange(col, col + r), vec[..., :, keep], eig[..., keep])
        labels += [f"Residual {j + 1} {top.port_paths[k]}" for j in range(r)]
        col += r
    return Internal(carriers, mode_columns, residual_columns, tuple(labels))


def _port_twist(tree: FlatTree, internal: Internal, k: int, n: int) -> np.ndarray:
    """(..., 6, n): the twist of port k added by the internal channels (Psi_k, residual directions)."""
    top = tree.topology
    out = np.zeros(tree.batch_shape + (6, n))
    body = int(top.port_body[k])
    rows = np.flatnonzero(top.port_row == k)
    modes, cols = internal.mode_columns[body]
    where = np.searchsorted(modes, top.port_mode[rows])
    out[..., :, cols[where]] = np.swapaxes(tree.port_shapes[..., rows, :], -1, -2)
    if k in internal.residual_columns:
        rcols, u, _ = internal.residual_columns[k]
        out[..., :, rcols] = u
    return out


def _transport(j: np.ndarray, frm: np.ndarray, to: np.ndarray) -> np.ndarray:
    """tau_{to frm} J: the twist at ``to`` of a rigid motion given at ``frm`` (..., 6, n)."""
    out = j.copy()
    lever = (frm - to)[..., None, :]                                # (to -> frm)
    out[..., :3, :] += np.swapaxes(cross(lever, np.swapaxes(j[..., 3:, :], -1, -2)), -1, -2)
    return out


def body_jacobians(tree: FlatTree, internal: Internal, n: int) -> tuple[np.ndarray, np.ndarray]:
    """Twists of every body's anchor and of every port per unit extended channel acceleration.

    Returns ``(J, J_ports)`` of shapes (..., nb, 6, n) and (..., np, 6, n), in R_b, for the
    hub channels written at O.
    """
    top = tree.topology
    batch = tree.batch_shape
    jac = np.zeros(batch + (top.n_bodies, 6, n))
    jac[..., 0, :, :6] = np.eye(6)
    ports = np.zeros(batch + (top.n_ports, 6, n))
    joint_of = {int(b): j for j, b in enumerate(top.joint_body)}
    attach = top.attach_port if top.attach_port is not None else -np.ones(top.n_bodies, dtype=int)
    for level in top.levels[1:]:
        for b in level:  # per body: ports and joints make the levels irregular
            p = int(top.parent[b])
            jb = _transport(jac[..., p, :, :], tree.anchor[..., p, :], tree.anchor[..., b, :])
            if attach[b] >= 0:
                jb += _port_twist(tree, internal, int(attach[b]), n)
            if b in joint_of:
                jb[..., 3:, 6 + joint_of[b]] += tree.joint_axis[..., joint_of[b], :]
            jac[..., b, :, :] = jb
    for k in range(top.n_ports):
        b = int(top.port_body[k])
        ports[..., k, :, :] = _transport(jac[..., b, :, :], tree.anchor[..., b, :], tree.port_point[..., k, :]) \
            + _port_twist(tree, internal, k, n)
    return jac, ports


def point_jacobian(pm: PortedModel, tree: FlatTree, body: int, point=None, port: int | None = None) -> np.ndarray:
    """(..., 6, n_e): the twist, in R_b, of a point of a body per unit extended channel acceleration.

    ``port``: a port of a flexible body (its motion includes the deformation); else
    ``point`` (R_b, from O) taken as a point of the rigid body ``body`` (its anchor when None).
    """
    if port is not None:
        return pm.port_jacobians[..., port, :, :]
    j = pm.jacobians[..., body, :, :]
    if point is None:
        return j
    return _transport(j, tree.anchor[..., body, :], np.broadcast_to(np.asarray(point, dtype=float),
                                                                    tree.batch_shape + (3,)))


def _extended(tree: FlatTree, internal: Internal) -> Extended:
    """The extended structured model of eq. (3) at O, dense in the internal channels."""
    top = tree.topology
    batch = tree.batch_shape
    n0 = 6 + top.n_joints
    n = n0 + len(internal.labels)
    jac, port_jac = body_jacobians(tree, internal, n)

    # rigid mass of every body at its anchor, in R_b (eq. 2.5)
    d = rigid_mass_matrix(tree.mass, tree.cg - tree.anchor, tree.inertia)     # (..., nb, 6, 6)
    jr = jac.reshape(batch + (top.n_bodies * 6, n))
    k = np.swapaxes(jr, -1, -2) @ (d @ jac).reshape(batch + (top.n_bodies * 6, n))

    leaf = np.ones(top.n_modes, dtype=bool)
    for b, (modes, cols) in internal.mode_columns.items():
        leaf[modes] = False
        lp = tree.mode_participation[..., modes, :]                          # (..., N, 6) at P_b, R_b
        coupling = lp @ jac[..., b, :, :]                                      # (..., N, n)
        k[..., cols, :] += coupling
        k[..., :, cols] += np.swapaxes(coupling, -1, -2)
        k[..., cols, cols] += 1.0
    k = 0.5 * (k + np.swapaxes(k, -1, -2))

    rows = np.flatnonzero(leaf)
    lp = tree.mode_participation[..., rows, :]
    phi = (lp[..., :, None, :] @ jac[..., top.mode_body[rows], :, :])[..., 0, :]  # (..., nl, n)

    ns = top.n_spinners
    gyro = np.zeros(batch + (2 * ns, n))
    if ns:
        rot = tree.rotation[..., top.spinner_body, :, :]
        axes = np.stack([rot[..., :, 0], rot[..., :, 1]], axis=-2)              # (..., ns, 2, 3)
        gyro = (axes @ jac[..., top.spinner_body, 3:, :]).reshape(batch + (2 * ns, n))

    ni = n - n0
    stiffness = np.zeros(batch + (ni, ni))
    damping = np.zeros(batch + (ni, ni))
    for b, (modes, cols) in internal.mode_columns.items():
        c = cols - n0
        stiffness[..., c, c] = tree.omega[..., modes] ** 2
        damping[..., c, c] = 2 * tree.zeta[..., modes] * tree.omega[..., modes]
    for _, (cols, _, eig) in internal.residual_columns.items():
        c = cols - n0
        stiffness[..., c, c] = 1.0 / eig

    extended = StructuredModel(
        point=np.zeros(batch + (3,)), mass_matrix=k, modal_inputs=phi,
        omega=np.array(np.broadcast_to(tree.omega, batch + (top.n_modes,))[..., rows]),
        zeta=np.array(np.broadcast_to(tree.zeta, batch + (top.n_modes,))[..., rows]),
        mode_body=np.asarray(top.mode_body)[rows].copy(), gyro_inputs=gyro,
        gyro_momentum=np.asarray(tree.spinner_momentum).copy(),
        joint_stiffness=np.asarray(top.joint_stiffness, dtype=float).copy(),
        joint_damping=np.asarray(top.joint_damping, dtype=float).copy())
    return Extended(extended, stiffness, damping, jac, port_jac)


def ported_model(tree: FlatTree, point=None) -> PortedModel:
    """The direct model of a tree whose flexible bodies may carry appendages (eq. 3).

    Every array may carry leading batch dimensions. ``point``: the reference point in R_b
    (O when omitted). Cheap: the condensations are done when asked for.
    """
    return PortedModel(tree, _internal(tree), np.zeros(tree.batch_shape + (3,))).at(
        np.zeros(3) if point is None else point)


# --------------------------------------------------------------------------- responses


def _impedance(pm: PortedModel, s) -> np.ndarray:
    """M_e(s) + [0, 0; 0, Z_i(s)]: shape (*batch, F, n_e, n_e)."""
    s = np.atleast_1d(np.asarray(s, dtype=complex))
    z = _structured_direct_response(pm.extended, s)
    n = pm.n_physical
    if pm.n_internal:
        sc = s[..., :, None, None]
        with np.errstate(divide="ignore", invalid="ignore"):
            z[..., n:, n:] += pm.damping[..., None, :, :] / sc + pm.stiffness[..., None, :, :] / sc**2
    return z


def extended_inverse_response(pm: PortedModel, s) -> np.ndarray:
    """The extended channel accelerations per unit physical force: (*batch, F, n_e, n)."""
    z = _impedance(pm, s)
    n = pm.n_physical
    rhs = np.zeros(z.shape[:-1] + (n,), dtype=complex)
    rhs[..., :n, :] = np.eye(n)
    return np.linalg.solve(z, rhs)


def direct_response(sm, s) -> np.ndarray:
    """M(s) of a :class:`PortedModel` (eq. 3, condensed from the tips) or of a :class:`StructuredModel`.

    Shape (*batch, F, n, n); linear in the bodies (:mod:`satdyn.core.condensation`).
    """
    if not isinstance(sm, PortedModel):
        return _structured_direct_response(sm, s)
    return condensed_response(sm.tree, sm.internal, np.atleast_1d(np.asarray(s, dtype=complex)), sm.point)


def inverse_response(sm, s) -> np.ndarray:
    """The inverse model at ``s``: the inverse of the (6 + joints) matrix M(s), (*batch, F, n, n)."""
    return np.linalg.inv(direct_response(sm, s))


# --------------------------------------------------------------------------- realisations


def _residual_inverse(d: np.ndarray, labels) -> np.ndarray:
    d = 0.5 * (d + np.swapaxes(d, -1, -2))
    try:
        np.linalg.cholesky(d)
    except np.linalg.LinAlgError:
        eig, vec = np.linalg.eigh(d.reshape((-1,) + d.shape[-2:])[0])
        where = labels[int(np.argmax(np.abs(vec[:, 0])))] if labels else "?"
        raise ModelError(
            "the residual mass matrix of the extended channels is not positive definite (smallest eigenvalue "
            f"{eig[0]:.3g}, mostly along {where!r}): a port's residual flexibility or a mode carries no mass, "
            "or a degree of freedom has no mass or inertia") from None
    d_inv = np.linalg.inv(d)
    return 0.5 * (d_inv + np.swapaxes(d_inv, -1, -2))


def extended_inverse_matrices(pm: PortedModel, labels=()) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
    """(A, B, C, D) from the physical forces to all the extended channel accelerations u_e.

    States: those of the extended structured model, then ``[q_i; q_i']``.
    """
    a, b, c, d = _structured_direct_matrices(pm.extended)
    batch = pm.batch_shape
    n, ni = pm.n_physical, pm.n_internal
    ne, nx = n + ni, a.shape[-1]
    g = _residual_inverse(d, labels)
    nz = nx + 2 * ni
    h = np.zeros(batch + (ne, nz))
    h[..., :, :nx] = -c
    h[..., n:, nx:nx + ni] = -pm.stiffness
    h[..., n:, nx + ni:] = -pm.damping
    gh = g @ h
    lift = np.zeros(batch + (nz, ne))
    lift[..., :nx, :] = b
    lift[..., nx + ni:, n:] = np.eye(ni)
    a_z = np.zeros(batch + (nz, nz))
    a_z[..., :nx, :nx] = a
    a_z[..., nx:nx + ni, nx + ni:] = np.eye(ni)
    a_z = a_z + lift @ gh
    g_p = g[..., :, :n]
    return a_z, lift @ g_p, gh, g_p


def inverse_matrices(sm) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
    """(A, B, C, D) of the inverse model of a :class:`PortedModel` or a :class:`StructuredModel`."""
    if not isinstance(sm, PortedModel):
        return _structured_inverse_matrices(sm)
    a, b, c, d = extended_inverse_matrices(sm)
    n = sm.n_physical
    return a, b, c[..., :n, :], d[..., :n, :]


def direct_matrices(sm) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
    """(A, B, C, D) of the direct model: the exact inverse of :func:`inverse_matrices`."""
    if not isinstance(sm, PortedModel):
        return _structured_direct_matrices(sm)
    a, b, c, d = inverse_matrices(sm)
    d_inv = np.linalg.inv(d)
    d_inv = 0.5 * (d_inv + np.swapaxes(d_inv, -1, -2))
    dc = d_inv @ c
    return a - b @ dc, b @ d_inv, -dc, d_inv


def state_groups(sm) -> list[tuple[str, int, np.ndarray]]:
    """(kind, body or internal index, indices) of the states, for naming them."""
    if not isinstance(sm, PortedModel):
        return [("modes", body, idx) for body, idx in mode_groups(sm)]
    return [("modes", body, idx) for body, idx in mode_groups(sm.extended)]

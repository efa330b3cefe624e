"""Dense state-space matrices of the direct and inverse dynamics models.

The direct model of a :class:`~satdyn.core.assembly.StructuredModel` is
realised with, per flexible body, the states ``[eta; d eta/dt]`` of its
cantilevered modes (the hybrid-cantilevered model of the guide, section
2.3.2), then two integrators per spinning top (section 2.3.3):

    d/dt eta   = eta_dot
    d/dt eta_dot = -w^2 eta - 2 zeta w eta_dot - Phi u
    d/dt z_i   = [a_i; b_i] u
    d/dt theta_j = v_j,  d/dt v_j = u_j       (joints with a spring k_j or a damper c_j)
    y = (K - Phi^T Phi) u - Phi^T (w^2 eta + 2 zeta w eta_dot) + sum_i h_i (a_i^T z_ib - b_i^T z_ia)
        + sum_j e_j (k_j theta_j + c_j v_j)

The model is biproper and its feedthrough, the residual mass, is positive
definite, so the inverse model is the exact state-space inverse
``(A - B D^-1 C, B D^-1, -D^-1 C, D^-1)``: no numerical approximation.
"""

from __future__ import annotations

import numpy as np

from ..errors import ModelError
from .assembly import StructuredModel

__all__ = ["direct_matrices", "inverse_matrices", "mode_groups"]


def mode_groups(sm: StructuredModel) -> list[tuple[int, np.ndarray]]:
    """(body, mode indices) for each flexible body, in state order."""
    body = sm.mode_body
    if not len(body):
        return []
    starts = np.flatnonzero(np.r_[True, body[1:] != body[:-1]])
    ends = np.r_[starts[1:], len(body)]
    return [(int(sm.mode_body[s]), np.arange(s, e)) for s, e in zip(starts, ends)]


def direct_matrices(sm: StructuredModel) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
    """(A, B, C, D) of the direct dynamics model (batched over the model's batch dimensions)."""
    batch = sm.batch_shape
    n = sm.size
    nx = sm.n_states
    a = np.zeros(batch + (nx, nx))
    b = np.zeros(batch + (nx, n))
    c = np.zeros(batch + (n, nx))
    offset = 0
    w2 = sm.omega**2
    dw = 2 * sm.zeta * sm.omega
    phi = sm.modal_inputs
    for _, idx in mode_groups(sm):
        k = len(idx)
        pos = offset + np.arange(k)
        vel = pos + k
        a[..., pos, vel] = 1.0
        a[..., vel, pos] = -w2[..., idx]
        a[..., vel, vel] = -dw[..., idx]
        b[..., vel, :] = -phi[..., idx, :]
        c[..., :, pos] = -np.swapaxes(phi[..., idx, :], -1, -2) * w2[..., None, idx]
        c[..., :, vel] = -np.swapaxes(phi[..., idx, :], -1, -2) * dw[..., None, idx]
        offset += 2 * k
    g = sm.gyro_inputs
    b[..., offset:offset + g.shape[-2], :] = g
    h = sm.gyro_momentum
    ng = g.shape[-2]
    c[..., :, offset:offset + ng:2] = -np.swapaxes(g[..., 1::2, :], -1, -2) * h[..., None, :]
    c[..., :, offset + 1:offset + ng:2] = np.swapaxes(g[..., 0::2, :], -1, -2) * h[..., None, :]
    offset += ng
    # joint springs and dampers: d theta = v, d v = ddtheta, torque += k theta + c v
    for i, (j, what) in enumerate(sm.spring_states):
        x = offset + i
        ch = 6 + j
        if what == "angle":
            a[..., x, x + 1] = 1.0
            c[..., ch, x] = sm.joint_stiffness[j]
        else:
            b[..., x, ch] = 1.0
            c[..., ch, x] = sm.joint_damping[j]
    return a, b, c, sm.feedthrough


def inverse_matrices(sm: StructuredModel) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
    """(A, B, C, D) of the inverse dynamics model, the exact inverse of the direct one.

    Raises
    ------
    ModelError
        If the residual mass is not positive definite (a degree of freedom without mass or inertia).
    """
    a, b, c, d = direct_matrices(sm)
    d = 0.5 * (d + np.swapaxes(d, -1, -2))
    try:
        np.linalg.cholesky(d)
    except np.linalg.LinAlgError:
        raise ModelError(
            "the residual mass matrix is not positive definite: a degree of freedom has no mass or "
            "inertia (for a joint: nothing rotates about its axis)"
        ) from None
    d_inv = np.linalg.inv(d)
    d_inv = 0.5 * (d_inv + np.swapaxes(d_inv, -1, -2))
    dc = d_inv @ c
    return a - b @ dc, b @ d_inv, -dc, d_inv

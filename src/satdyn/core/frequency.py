"""Frequency responses evaluated on the structured model, without a state matrix.

The direct model is (see :mod:`satdyn.core.assembly`)

    M(s) = K - sum_m f_m(s) phi_m phi_m^T + G / s + E diag((c s + k) / s^2) E^T,   f_m(s) = s^2 / (s^2 + 2 zeta_m w_m s + w_m^2)

so its response over F frequencies is one matrix product of the (F x nm)
fractions with the (nm x n^2) outer products of the modal input rows, in
chunks that bound the memory. The inverse model's response is the inverse of
the small (6 + joints) matrix M(s) at each frequency. Everything broadcasts
over the model's batch dimensions.
"""

from __future__ import annotations

import numpy as np

from .assembly import StructuredModel

__all__ = ["direct_response", "inverse_response", "singular_values", "refined_peak"]

#: Complex entries of the (frequencies x modes) fractions held at once.
CHUNK_ELEMENTS = 2_000_000

#: Largest squared condition number sigma_1^2 / sigma_n^2 for which the singular values come from the
#: eigenvalues of M^H M: their relative error, about n eps kappa^2, stays below 1e-13.
EIGEN_CONDITION = 75.0

#: Frequencies of a row of responses whose test decides whether the row goes through the eigenproblem.
PROBES = 8


def direct_response(sm: StructuredModel, s) -> np.ndarray:
    """M(s) at the complex frequencies ``s``: shape (*batch, F, n, n).

    ``s`` is (F,), the same frequencies for every model of the batch, or
    (*batch, F), frequencies of each model's own.
    """
    s = np.atleast_1d(np.asarray(s, dtype=complex))
    batch = sm.batch_shape
    n = sm.size
    nm = sm.omega.shape[-1]
    f = s.shape[-1]
    out = np.broadcast_to(sm.mass_matrix[..., None, :, :], batch + (f, n, n)).astype(complex)
    springs = sm.spring_states
    if springs:
        j = np.arange(len(sm.joint_stiffness))
        with np.errstate(divide="ignore", invalid="ignore"):
            term = (sm.joint_damping * s[..., :, None] + sm.joint_stiffness) / s[..., :, None] ** 2
        out[..., 6 + j, 6 + j] += term
    if sm.gyro_momentum.shape[-1]:
        with np.errstate(divide="ignore", invalid="ignore"):
            out += sm.gyroscopic_matrix[..., None, :, :] / s[..., :, None, None]
    if nm:
        phi = sm.modal_inputs
        outer = (phi[..., :, :, None] * phi[..., :, None, :]).reshape(batch + (nm, n * n))
        w = sm.omega[..., None, :]
        z = sm.zeta[..., None, :]
        step = max(1, CHUNK_ELEMENTS // max(nm * max(int(np.prod(batch)), 1), 1))
        for start in range(0, f, step):
            sc = s[..., start:start + step, None]
            frac = sc**2 / (sc**2 + 2 * z * w * sc + w**2)  # (*batch, f, nm)
            flex = frac.real @ outer + 1j * (frac.imag @ outer)
            out[..., start:start + step, :, :] -= flex.reshape(flex.shape[:-1] + (n, n))
    return out


def inverse_response(sm: StructuredModel, s) -> np.ndarray:
    """The inverse model at ``s``: the inverse of the (6 + joints) matrix M(s) at each frequency."""
    return np.linalg.inv(direct_response(sm, s))


def singular_values(m: np.ndarray) -> np.ndarray:
    """Singular values of a stack of square matrices (..., n, n), largest first: shape (..., n).

    The square roots of the eigenvalues of the Hermitian M^H M, a small
    eigenproblem about twice as fast as the SVD on batches of 6 x 6 responses;
    the eigenvalues are exact to eps |M|^2, so a singular value sigma_i comes
    out to a relative eps (sigma_1 / sigma_i)^2. Where that would exceed about
    1e-13 (sigma_1^2 / sigma_n^2 above :data:`EIGEN_CONDITION`, near the
    resonances), the matrix goes through the SVD instead, whose singular values
    are exact to eps sigma_1.

    Two shortcuts send matrices to the SVD without the eigenproblem: M^H M's
    diagonal entries further apart than that ratio (lambda_1 >= max h_ii and
    lambda_n <= min h_ii, so the test would fail), and, on a stack of
    responses (..., F, n, n), a row of F frequencies where fewer than half of
    :data:`PROBES` of them, evenly spaced, pass the test (a model whose
    responses are all ill-conditioned, as one with a light jointed body: the
    eigenproblem would be wasted). The choice for a row depends on that row
    alone, so a model's values do not depend on the others of its batch.
    """
    m = np.asarray(m)
    rows = None
    if m.ndim >= 3 and m.shape[-3] > PROBES:
        probe = m[..., ::m.shape[-3] // PROBES, :, :][..., :PROBES, :, :]
        hp = np.conj(np.swapaxes(probe, -1, -2)) @ probe
        if np.isfinite(hp).all():
            lam = np.linalg.eigvalsh(hp)
            rows = (lam[..., 0] * EIGEN_CONDITION >= lam[..., -1]).mean(axis=-1) >= 0.5
            if not rows.any():
                return np.linalg.svd(m, compute_uv=False)
    h = np.conj(np.swapaxes(m, -1, -2)) @ m
    if not np.isfinite(h).all():  # the SVD's behaviour, as before
        return np.linalg.svd(m, compute_uv=False)
    d = np.diagonal(h, axis1=-2, axis2=-1).real
    # a necessary condition of `accurate` below: the others need the SVD whatever their eigenvalues
    candidate = d.max(axis=-1) <= EIGEN_CONDITION * d.min(axis=-1)
    if rows is not None:
        candidate &= rows[..., None]
    sv = np.empty(m.shape[:-1])
    if candidate.all():
        lam = np.linalg.eigvalsh(h)[..., ::-1]
        accurate = lam[..., -1] * EIGEN_CONDITION >= lam[..., 0]  # also refuses lambda_n <= 0
        sv[...] = np.sqrt(np.maximum(lam, 0.0))
    else:
        accurate = np.zeros(candidate.shape, dtype=bool)
        if candidate.any():
            lam = np.linalg.eigvalsh(h[candidate])[..., ::-1]
            accurate[candidate] = lam[..., -1] * EIGEN_CONDITION >= lam[..., 0]
            sv[candidate] = np.sqrt(np.maximum(lam, 0.0))
    if not accurate.all():
        sv[~accurate] = np.linalg.svd(m[~accurate], compute_uv=False)
    return sv


def _any_direct_response(sm, s) -> np.ndarray:
    """M(s) of a :class:`StructuredModel` or of a tree with ports (a ``PortedModel``, condensed from the tips)."""
    from .ports import direct_response as dispatched   # core/ports.py imports this module
    return dispatched(sm, s)


def _largest_gain(sm: StructuredModel, omega: np.ndarray, model: str) -> np.ndarray:
    """The largest singular value of the model at the real frequencies ``omega`` (*batch, F), by the SVD."""
    m = _any_direct_response(sm, 1j * omega)
    sv = np.linalg.svd(m, compute_uv=False)
    return 1.0 / sv[..., -1] if model == "inverse" else sv[..., 0]


#: Power iterations of :func:`_gain_below` (each squares the error's ratio lambda_2 / lambda_1 twice).
POWER_STEPS = 8


def _gain_below(sm: StructuredModel, omega: np.ndarray, model: str) -> np.ndarray:
    """A lower bound of the largest singular value at ``omega`` (*batch, F), close to it near a resonance.

    The Rayleigh quotient of H^H H (H the model's response) after :data:`POWER_STEPS` power
    iterations from H^H H's column of largest diagonal: never above lambda_1, and equal to it to
    (lambda_2 / lambda_1)^(2 k) relative, which near a lightly damped resonance, where one mode
    dominates, is tiny. A few batched products, where the SVD costs tens of microseconds a matrix.
    """
    h = _any_direct_response(sm, 1j * omega)
    if model == "inverse":
        h = np.linalg.inv(h)
    a = np.conj(np.swapaxes(h, -1, -2)) @ h
    diag = np.diagonal(a, axis1=-2, axis2=-1).real
    v = np.take_along_axis(a, diag.argmax(axis=-1)[..., None, None], axis=-1)[..., 0]
    for _ in range(POWER_STEPS):
        v = v / np.linalg.norm(v, axis=-1, keepdims=True)
        v = np.einsum("...ij,...j->...i", a, v)
    v = v / np.linalg.norm(v, axis=-1, keepdims=True)
    rayleigh = np.einsum("...i,...ij,...j->...", np.conj(v), a, v).real
    return np.sqrt(np.maximum(rayleigh, 0.0))


#: Parabolic steps of :func:`refined_peak` around each resonance refined.
PEAK_STEPS = 3

#: Resonances of each model refined by :func:`refined_peak`: those of the largest gains at their centre.
PEAK_CANDIDATES = 2


def refined_peak(sm: StructuredModel, model: str, poles: np.ndarray, low: float, high: float,
                 grid_gain: np.ndarray, grid_frequency: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """The peak of the largest singular value over [low, high], refined at the resonances of each model.

    Near a lightly damped pole p = -a + j b the largest singular value g(w) behaves as
    1 / |jw - p|, so 1 / g^2 is close to the parabola (w - b)^2 + a^2, whose vertex is the
    peak. g is evaluated at the centre b of every resonance in [low, high]; the
    :data:`PEAK_CANDIDATES` resonances with the largest values there are refined: from three
    points at b - a, b, b + a, each of :data:`PEAK_STEPS` steps takes the vertex of the
    parabola through the three best points (successive parabolic interpolation, as in
    Brent's method), kept in [b - 4a, b + 4a] and in [low, high]. The search compares lower
    bounds of g (:func:`_gain_below`); the peak returned is g at the frequency found, from
    the SVD of M(jw) as on the grid, or the grid's peak where that is higher, so it is never
    below ``grid_gain``.

    Parameters
    ----------
    sm : StructuredModel
        The models (batch shape (B,)).
    model : {"inverse", "direct"}
    poles : ndarray, shape (B, n_states)
        The poles of each model's ``model`` (rad/s); those with a positive imaginary part
        inside [low, high] are the resonances searched.
    low, high : float
        The frequency range (rad/s), that of the user's grid.
    grid_gain, grid_frequency : ndarray, shape (B,)
        The peak on the grid and its frequency (rad/s).

    Returns
    -------
    gain, frequency : ndarray, shape (B,)
        The refined peak and its frequency (rad/s).
    """
    p = np.asarray(poles)
    b = p.imag
    a = np.maximum(-p.real, 1e-9 * np.abs(p))
    keep = (b > 0) & (b >= low) & (b <= high) & np.isfinite(b)
    if not keep.any():
        return grid_gain, grid_frequency
    # the resonances of each model, padded with copies of its grid peak (evaluated, then ignored)
    width = int(keep.sum(axis=-1).max())
    order = np.argsort(~keep, axis=-1, kind="stable")[..., :width]
    valid = np.take_along_axis(keep, order, axis=-1)
    centre = np.where(valid, np.take_along_axis(b, order, axis=-1), grid_frequency[..., None])
    half = np.where(valid, np.take_along_axis(a, order, axis=-1), 0.0)
    at_centre = np.where(valid, _gain_below(sm, centre, model), -np.inf)
    # the candidates: the resonances of the largest values at their centre
    pick = np.argsort(-at_centre, axis=-1, kind="stable")[..., :PEAK_CANDIDATES]
    valid = np.take_along_axis(valid, pick, axis=-1)
    centre, half = np.take_along_axis(centre, pick, axis=-1), np.take_along_axis(half, pick, axis=-1)
    g1 = np.take_along_axis(at_centre, pick, axis=-1)
    lo = np.clip(centre - 4 * half, low, high)
    hi = np.clip(centre + 4 * half, low, high)
    sides = np.stack([np.clip(centre - half, low, high), np.clip(centre + half, low, high)], axis=-1)
    shape = sides.shape  # (B, candidates, 2)
    g_sides = _gain_below(sm, sides.reshape(shape[0], -1), model).reshape(shape)
    x = np.stack([sides[..., 0], centre, sides[..., 1]], axis=-1)
    g = np.stack([g_sides[..., 0], np.where(valid, g1, 0.0), g_sides[..., 1]], axis=-1)
    best_g = g.max(axis=-1)
    best_x = np.take_along_axis(x, g.argmax(axis=-1)[..., None], axis=-1)[..., 0]
    for _ in range(PEAK_STEPS):
        # the parabola through (x_i, 1/g_i^2); its vertex where it opens upwards
        y = 1.0 / np.maximum(g, 1e-300) ** 2
        x0, x1, x2 = x[..., 0], x[..., 1], x[..., 2]
        y0, y1, y2 = y[..., 0], y[..., 1], y[..., 2]
        num = (x1 - x0) ** 2 * (y1 - y2) - (x1 - x2) ** 2 * (y1 - y0)
        den = (x1 - x0) * (y1 - y2) - (x1 - x2) * (y1 - y0)
        with np.errstate(divide="ignore", invalid="ignore"):
            vertex = x1 - 0.5 * num / den
        vertex = np.clip(np.where(np.isfinite(vertex), vertex, best_x), lo, hi)
        new = _gain_below(sm, vertex, model)
        better = new > best_g
        best_g = np.where(better, new, best_g)
        best_x = np.where(better, vertex, best_x)
        # keep three points: the best one and its neighbours among the four, in order
        xs = np.concatenate([x, vertex[..., None]], axis=-1)
        gs = np.concatenate([g, new[..., None]], axis=-1)
        idx = np.argsort(xs, axis=-1, kind="stable")
        xs, gs = np.take_along_axis(xs, idx, axis=-1), np.take_along_axis(gs, idx, axis=-1)
        top = np.clip(gs.argmax(axis=-1), 1, 2)[..., None] + np.array([-1, 0, 1])
        x, g = np.take_along_axis(xs, top, axis=-1), np.take_along_axis(gs, top, axis=-1)
    best_g = np.where(valid, best_g, -np.inf)
    k = best_g.argmax(axis=-1)
    frequency = np.take_along_axis(best_x, k[:, None], axis=-1)[:, 0]
    gain = _largest_gain(sm, frequency[:, None], model)[:, 0]  # the value at the peak found, by the SVD
    above = gain > grid_gain
    return np.where(above, gain, grid_gain), np.where(above, frequency, grid_frequency)

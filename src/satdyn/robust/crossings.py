"""Destabilising values of real parameters: the smallest scale of a direction of the box that loses stability.

Along a direction v of the normalised box, the closed loop's state matrix at
alpha v is ``A + B_w (I - D Delta)^-1 Delta C_z``; its spectral abscissa is
scanned and bisected in alpha. Only crossings of the imaginary axis at a
finite frequency are found here: each scan stops short of the scale where the
system is ill-posed along v (``I - D alpha Delta(v)`` singular, a pole through
infinity), which :mod:`satdyn.robust.large` and
:func:`~satdyn.robust.margins.robust_stability` bound separately (mu at
infinite frequency). The directions are the corners of the box and those of
mu's lower bound at given frequencies, improved by Nelder-Mead.
"""

from __future__ import annotations

import numpy as np
import scipy.optimize

from .mu import lower_bound

__all__ = ["posed_scale"]


def _norm(m):
    n = np.linalg.norm(m, 2)
    return n if n > 0 else 1.0


def _spectral_abscissa(data: _Data, deltas: np.ndarray) -> tuple[float, complex]:
    lam = np.linalg.eigvals(data.closed_a(deltas))
    k = int(np.argmax(lam.real))
    return float(lam[k].real), lam[k]


def _unstable(data: _Data, deltas: np.ndarray) -> bool:
    try:
        return _spectral_abscissa(data, deltas)[0] >= 0
    except np.linalg.LinAlgError:   # ill-posed (I - D Delta singular): below, the caller's range stops
        return True


def _direct(data: _Data, v: np.ndarray) -> np.ndarray:
    return np.concatenate([np.full(sl.stop - sl.start, x) for sl, x in zip(data.slices, v)])


def posed_scale(data: _Data, v: np.ndarray) -> float:
    """The smallest alpha > 0 for which ``I - D alpha Delta(v)`` is singular (inf: none).

    There the system is ill-posed: a pole leaves through infinity (the limit of
    mu at infinite frequency, ``mu(D)``), not across the imaginary axis; the
    scans of finite crossings stop below it.
    """
    d = data.d[:data.r, :data.r]
    lam = np.linalg.eigvals(d * _direct(data, v)[None, :])
    real = lam[(np.abs(lam.imag) <= 1e-9 * np.maximum(np.abs(lam), 1e-300)) & (lam.real > 0)].real
    return float(1.0 / real.max()) if real.size else np.inf


def _critical_scale(data: _Data, v: np.ndarray, lo: float, hi: float, rtol: float, scan: int = 16):
    """The first alpha in [lo, hi] with the system at alpha v unstable: (alpha, crossing pole) or None.

    Stability is known below ``lo`` (the margin's lower bound); a scan of
    [lo, hi] (geometric) brackets the first loss of stability, a bisection
    refines it. Only crossings of the imaginary axis at a finite frequency
    count: the range stops short of the scale where the system is ill-posed
    along v (:func:`posed_scale`), where a pole would leave through infinity
    and the abscissa be meaningless.
    """
    hi = min(hi, posed_scale(data, v) * (1.0 - 1e-9))
    if hi <= lo:
        return None
    prev = lo
    for a in np.geomspace(lo, hi, scan)[1:]:
        if _unstable(data, a * v):
            lo_s, hi_s = prev, a
            break
        prev = a
    else:
        return None
    while hi_s - lo_s > 1e-10 * hi_s:   # the crossing pole on the axis to rounding
        mid = 0.5 * (lo_s + hi_s)
        if _unstable(data, mid * v):
            hi_s = mid
        else:
            lo_s = mid
    try:
        pole = _spectral_abscissa(data, hi_s * v)[1]
    except np.linalg.LinAlgError:
        return None
    return hi_s, pole


def _search_real(data: _Data, m_peaks, rtol: float, seed, floor: float):
    """The smallest destabilising scale over directions of the box: (alpha, v, crossing pole) or None.

    Directions: the corners of the box (random ones past 10 parameters), and
    those of mu's lower bound at the peaks of its upper bound; then a local
    search (Nelder-Mead) over the direction from the best ones.
    """
    p = len(data.elements)
    rng = np.random.default_rng(seed)
    if p <= 10:
        dirs = list(np.array(np.meshgrid(*[[-1.0, 1.0]] * p, indexing="ij")).reshape(p, -1).T)
    else:
        dirs = list(rng.choice([-1.0, 1.0], size=(512, p)))
    for mi in m_peaks:
        _, delta = lower_bound(data.structure.pad(mi) / _norm(mi), data.structure, starts=2, seed=seed)
        v = np.array([delta[sl.start, sl.start].real for sl in data.slices])
        if np.any(v):
            dirs.append(v / np.max(np.abs(v)))
    found = []
    hi = 10.0 * floor if floor > 0 else 10.0
    # the upper bound of mu is maximised over frequency locally: its peak may sit a little above what was
    # found, so the scans start below the margin's lower bound
    start = 0.5 * floor
    for v in dirs:
        res = _critical_scale(data, v, start, hi, rtol, scan=24)
        if res is not None:
            found.append((res[0], v, res[1]))
            hi = min(hi, res[0] * 1.5)
    if not found:
        return None
    found.sort(key=lambda t: t[0])
    best = found[0]
    for alpha0, v0, _ in found[:3]:
        def cost(x, alpha0=alpha0):
            v = x / max(np.max(np.abs(x)), 1e-12)
            res = _critical_scale(data, v, start, best[0] * 1.2, rtol, scan=24)
            return res[0] if res is not None else 2.0 * best[0]

        out = scipy.optimize.minimize(cost, v0, method="Nelder-Mead",
                                      options={"maxfev": 30 * p, "xatol": 1e-7, "fatol": rtol * alpha0})
        v = out.x / np.max(np.abs(out.x))
        res = _critical_scale(data, v, start, best[0] * 1.2, rtol, scan=24)
        if res is not None and res[0] < best[0]:
            best = (res[0], v, res[1])
    return best

"""Robust stability margin of real parameters on structures too large for the semidefinite programs.

The LFTs of spacecraft loops repeat each parameter several times:
Spacecraft1u's attitude loop has 9 parameters and 33 repetitions. At 37 (the
LFT before its counts were brought down) one AB13MD call took 17 s and one
step of the D/G program of :mod:`satdyn.robust.scalings` (a cone of side 74)
from 20 s to over a minute, at each frequency. The margin is bracketed instead by asking, at each
frequency, only the question that matters:

* at infinite frequency, M tends to its real constant part D. Where
  ``I - D Delta`` is singular the system is ill-posed: a pole leaves the left
  half-plane through infinity (as MATLAB's ``robstab`` counts it: ``1/(tau s +
  1)`` is destabilised at ``tau = 0``). ``mu(D)`` is a real problem: its lower
  bound (:func:`~satdyn.robust.mu.lower_bound`) gives an actual perturbation,
  its upper bound comes from one step of the real form of the D/G program
  (side n, see :class:`~satdyn.robust.scalings.DGProgram`) at a trial value
  just above the lower bound, with Dinkelbach's iteration from there if
  that step fails;
* at the finite frequencies of a grid (the initial grid of
  :func:`~satdyn.robust.margins.robust_stability` and a dense log grid),
  the D/G bound is only needed below the target ``(1 + gap) mu*``, with
  ``mu*`` the largest bound known: the scalings of the last frequency
  certified and those of infinite frequency are tried first (one generalised
  eigenvalue each); where they fail, a descent on a smoothed largest
  eigenvalue (:func:`~satdyn.robust.scalings.descent`), started from them and
  stopped at the target. Every bound is certified by its scalings;
* where some frequency stays above the target, a destabilising value at a
  finite frequency is searched as the general method does (the corners of
  the box and the directions of mu's lower bound at those frequencies,
  then Nelder-Mead), and the frequencies above the new target are solved
  again, from cold scalings.

The bounds hold at the frequencies evaluated (as the general method's do) and
at infinity.
"""

from __future__ import annotations

import numpy as np

from .mu import balancing, lower_bound, upper_bound
from .scalings import DGProgram, certified_beta, descent

__all__ = ["LARGE", "robust_stability_large"]

#: Where a descent stops, as a fraction of the gap: lower than the target, so that its scalings certify the
#: next frequencies too (measured on Spacecraft1u's loop: 0.3 needs fewer descents than 1).
AIM = 0.3

#: Structures past this many scalars (padded) take this method when all their blocks are real.
LARGE = 24

#: Up to this many scalars, a frequency where the descent stalls above the target gets the D/G program
#: (beyond, one step of it costs from 20 s to minutes: the frequency keeps the descent's bound).
PROGRAM = 24


def robust_stability_large(data, poles, omega, *, rtol: float, seed, gap: float, dense: int = 240):
    """The margin's bounds on a large real structure: (lower, upper, w_c, normalised, pole, freq, mu_u, mu_l).

    ``data`` is :func:`~satdyn.robust.margins.analysis_data`'s, ``poles`` the
    nominal poles, ``omega`` the initial grid.
    """
    from . import margins

    struct = data.structure
    # ---- infinite frequency: ill-posedness
    alpha_inf, v_inf, ub_inf, scal_inf = _infinite(data, gap, seed)
    best = (alpha_inf, v_inf, complex("inf")) if np.isfinite(alpha_inf) else None
    mu_ref = max(ub_inf, 1.0 / alpha_inf if np.isfinite(alpha_inf) else 0.0)
    # ---- finite frequencies: certified below the target
    lo, hi = omega[omega > 0].min(), omega.max()
    grid = np.unique(np.concatenate([omega, np.geomspace(lo, hi, dense)]))
    m = data.m_delta(grid)
    ups, _ = _sweep(struct, m, (1.0 + gap) * mu_ref, scal_inf, aim=(1.0 + AIM * gap) * mu_ref)
    if np.max(ups) > (1.0 + gap) * mu_ref:
        # a finite crossing may come first: search it from the frequencies left above the target
        worst = np.argsort(ups)[::-1][:3]
        found = margins._search_real(data, m[worst], rtol, seed, 1.0 / np.max(ups))
        if found is not None and (best is None or found[0] < best[0]):
            best = found
            mu_ref = max(mu_ref, 1.0 / found[0])
        target = (1.0 + gap) * mu_ref
        again = np.flatnonzero(ups > target)
        redo, _ = _sweep(struct, m[again], target, None, cold=True, aim=(1.0 + AIM * gap) * mu_ref)
        ups[again] = np.minimum(ups[again], redo)
    mu_up = max(np.max(ups), ub_inf)
    if best is None:
        return 1.0 / mu_up if mu_up > 0 else np.inf, np.inf, float(grid[np.argmax(ups)]), {}, None, grid, ups, \
            np.full(grid.size, np.nan)
    alpha, v, pole = best
    w_c = np.inf if np.isinf(pole) else abs(pole.imag)
    if np.isfinite(w_c):      # the crossing's frequency is one of those certified
        at_c, _ = _sweep(struct, data.m_delta([w_c]), (1.0 + gap) / alpha, None, aim=(1.0 + AIM * gap) / alpha)
        k = np.searchsorted(grid, w_c)
        grid, ups = np.insert(grid, k, w_c), np.insert(ups, k, at_c[0])
        mu_up = max(mu_up, at_c[0])
    normalised = {p.name: float(alpha * x) for p, x in zip(data.elements, v)}
    mu_low = 1.0 / alpha
    mu_up = max(mu_up, mu_low)
    mu_l = np.full(grid.size, np.nan)
    return 1.0 / mu_up, alpha, float(w_c), normalised, pole, grid, ups, mu_l


def _infinite(data, gap: float, seed):
    """mu at infinite frequency: (destabilising scale, its direction, certified upper bound, scalings)."""
    struct = data.structure
    d = struct.pad(data.d[:data.r, :data.r]).real.astype(complex)
    n = np.linalg.norm(d, 2)
    eye, zero = np.eye(d.shape[0], dtype=complex), np.zeros(d.shape, complex)
    if n == 0:
        return np.inf, None, 0.0, (eye, zero)
    s = balancing(d / n, struct)
    mb = s[:, None] * (d / n) / s[None, :]
    low, delta = lower_bound(mb, struct, starts=2, seed=seed)
    prog = DGProgram.of(struct, real=True)
    beta, db, gb = certified_beta(mb, eye, zero), eye, zero
    if low > 0:
        sol = prog.step(mb, low * (1.0 + 0.25 * gap), None)
        if sol is not None and certified_beta(mb, *sol) < beta:
            beta, (db, gb) = certified_beta(mb, *sol), sol
    if beta > low * (1.0 + 0.25 * gap):
        beta, db, gb = prog.bound(mb, beta, db, gb, target=low * (1.0 + 0.25 * gap))
    scal = (s[:, None] * db * s[None, :], n * s[:, None] * gb * s[None, :])
    ub = certified_beta(d, *scal)
    if low <= 0:
        return np.inf, None, ub, scal
    # delta is that of the balanced M: the same diagonal values on the real blocks
    v = np.array([delta[sl.start, sl.start].real for sl in data.slices]) / n
    alpha = float(np.max(np.abs(v)))
    return alpha, v / alpha, ub, scal


def _sweep(struct, m, target: float, start, cold: bool = False, aim: float | None = None):
    """Certified D/G bounds at each frequency of m, sought below ``target``: (bounds, scalings).

    A descent stops below ``aim`` (default ``target``): aiming a little lower
    leaves its scalings some slack to certify the next frequencies too.
    """
    aim = target if aim is None else aim
    ups = np.empty(len(m))
    out = []
    last = None
    for i, mi in enumerate(m):
        mp = struct.pad(mi)
        tries = [x for x in (last, start) if x is not None]
        vals = [certified_beta(mp, *x) for x in tries]
        k = int(np.argmin(vals)) if vals else -1
        if vals and vals[k] <= target:
            ups[i] = vals[k]
            out.append(tries[k])
            continue
        n = np.linalg.norm(mp, 2)
        s = balancing(mp / n, struct)
        mb = s[:, None] * (mp / n) / s[None, :]
        warm = None if cold or not vals else _to_balanced(tries[k], s, n)
        beta, db, gb = descent(mb, struct, target=aim / n, start=warm)
        if beta * n > target and warm is not None:
            b2, d2, g2 = descent(mb, struct, target=aim / n)
            if b2 < beta:
                beta, db, gb = b2, d2, g2
        if beta * n > target and struct.size <= PROGRAM:
            # the descent can stall short of the D/G bound (the largest eigenvalue is not smooth); where the
            # program is affordable, the general upper bound (AB13MD, then Dinkelbach's iteration) settles the frequency
            b2, d2, g2, _ = upper_bound(mb, struct, target=aim / n)
            if b2 < beta:
                beta, db, gb = b2, d2, g2
        scal = (s[:, None] * db * s[None, :], n * s[:, None] * gb * s[None, :])
        ups[i] = min(certified_beta(mp, *scal), vals[k] if vals else np.inf)
        last = scal if certified_beta(mp, *scal) <= ups[i] else tries[k]
        out.append(last)
    return ups, out


def _to_balanced(scal, s: np.ndarray, n: float):
    d, g = scal
    return d / (s[:, None] * s[None, :]), g / (n * s[:, None] * s[None, :])


def gain_sweep(problem, m, target: float, aim: float, scale: float):
    """Certified bounds of the worst-case gain at each frequency of m, sought below ``target``.

    ``problem`` is :func:`~satdyn.robust.gain.worst_case_gain`'s skewed test
    (its ``certify`` gives the smallest gamma of given scalings D1, G1 of the
    uncertainty channels, one generalised eigenvalue). The scalings of the last
    frequency solved are tried first; where they do not reach the target, the
    scalings of the mu test of ``diag(Delta, Delta_p)`` on ``diag(I, I /
    aim) M`` (Delta_p a full complex block: the main loop theorem) come from
    :func:`~satdyn.robust.scalings.descent`, stopped once that mu is below 1,
    and are certified through ``problem.certify``. Returns the bounds.
    """
    n = problem.r
    ups = np.empty(len(m))
    last = None
    for i, mi in enumerate(m):
        mp = problem._padded(mi)
        if last is not None:
            ups[i] = problem.certify(mp, *last)
            if ups[i] <= target:
                continue
        else:
            ups[i] = np.inf
        for gamma, cold in ((aim, False), (aim, True), (target, True)):
            scaled = mp.copy()
            scaled[n:, :] /= gamma
            sq = problem._square(scaled)
            norm = np.linalg.norm(sq, 2)
            s = balancing(sq / norm, problem.aug)
            mb = s[:, None] * (sq / norm) / s[None, :]
            warm = None
            if last is not None and not cold:
                k = sq.shape[0]
                d0, g0 = np.eye(k, dtype=complex), np.zeros((k, k), complex)
                d0[:n, :n], g0[:n, :n] = last
                warm = _to_balanced((d0, g0), s, norm)
            # warm, the descent stops once below 1; cold (where warm failed), it goes to its end
            _, db, gb = descent(mb, problem.aug, target=0.0 if cold else 1.0 / norm, start=warm)
            d, g = s[:, None] * db * s[None, :], norm * s[:, None] * gb * s[None, :]
            dp = np.real(d[n, n])
            if dp <= 0:
                continue
            cand = (d[:n, :n] / dp, g[:n, :n] / dp)
            value = problem.certify(mp, *cand)
            if value < ups[i]:
                ups[i], last = value, cand
            if ups[i] <= target:
                break
        if ups[i] > target and problem.struct.size <= PROGRAM:
            ups[i] = min(ups[i], problem.bound(mi, scale))     # the semidefinite program, affordable here
    return ups

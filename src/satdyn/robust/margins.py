"""Robust stability margin of an uncertain system (MATLAB's ``robstab``), without a frequency grid trap.

The system ``F_u(M(s), Delta)`` stays stable for every Delta of the box
scaled by k as long as ``k mu(M_zw(j w)) < 1`` at every frequency (the small-mu
theorem, Zhou, Doyle & Glover, *Robust and Optimal Control*, 1996, ch. 11):
the margin is ``1 / sup_w mu(M_zw(j w))``, the factor by which the box of
normalised values can grow before some Delta destabilises the system.

Real-parameter mu is discontinuous in frequency: it peaks where a pole
crosses the imaginary axis, which a grid misses. The bounds here do not come
from a grid:

* upper margin bound (a destabilising Delta): mu lower bounds on a coarse
  grid give candidate perturbations; for real parameters each one is refined
  on the system itself, by the smallest scale of its direction for which the
  closed loop has a pole on the imaginary axis (bisection on the spectral
  abscissa) and a local search over the direction (Nelder-Mead); with
  complex or dynamic blocks, the frequency is refined by a local maximisation
  of the mu lower bound. The frequency is that of the crossing pole.
* lower margin bound: the D/G upper bound of mu at the grid points, then
  maximised locally (bounded scalar search) around its largest values and at
  the critical frequency (the D/G bound is continuous in frequency).

The destabilising values are given in physical units; the dynamic blocks as
stable all-pass systems that take the value found at the critical frequency
(Zhou, Doyle & Glover, section 11.3). Closing the loop at them puts a pole
on the imaginary axis, which :attr:`RobustStabilityResult.crossing_pole`
reports.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import control
import numpy as np
import scipy.linalg
import scipy.optimize

from ..errors import ModelError
from ..uncertain.elements import kind_of
from .blocks import Block, Structure
from .frequency import response
from .crossings import _critical_scale, _direct, _search_real, _spectral_abscissa, _unstable, posed_scale  # noqa: F401
from .large import LARGE, _infinite, robust_stability_large
from .mu import certified_beta, lower_bound, structured_singular_value, upper_bound

__all__ = ["RobustStabilityResult", "robust_stability", "robstab", "analysis_data"]


@dataclass
class RobustStabilityResult:
    """The robust stability margin and the perturbation that reaches its upper bound.

    Attributes
    ----------
    lower, upper : float
        Bounds on the margin: stable for every value in the box scaled by any
        factor below ``lower``; some value of the box scaled by ``upper`` is
        destabilising (``inf``: none found).
    critical_frequency : float
        Frequency (rad/s) of the pole that the destabilising values put on the
        imaginary axis.
    destabilizing : dict
        Element name -> value (physical units: a real or complex number, or a
        python-control system for an ``ultidyn``).
    normalised : dict
        Element name -> normalised value (matrices for the full blocks).
    crossing_pole : complex
        The pole of the system closed at the destabilising values nearest the
        imaginary axis (real part 0 to rounding).
    sensitivity : dict
        Element name -> % change of the margin for a % change of the
        element's range (at the critical frequency, from the upper bound of mu).
    frequencies, mu_upper, mu_lower : ndarray
        Where mu's bounds were computed (grid and refinements), for plots.
    """

    lower: float
    upper: float
    critical_frequency: float
    destabilizing: dict
    normalised: dict
    crossing_pole: complex
    sensitivity: dict
    frequencies: np.ndarray = field(repr=False)
    mu_upper: np.ndarray = field(repr=False)
    mu_lower: np.ndarray = field(repr=False)
    system: object = field(default=None, repr=False)

    def report(self) -> str:
        """A text report, as MATLAB's ``robstab`` gives."""
        from .reports import stability_report

        return stability_report(self)


@dataclass
class _Data:
    """An uncertain system seen by the analyses: M's matrices, the structure and the elements."""

    sys: object
    a: np.ndarray
    b: np.ndarray
    c: np.ndarray
    d: np.ndarray
    r: int
    elements: list
    structure: Structure
    slices: list

    def m(self, omega) -> np.ndarray:
        """The whole M(j w) (Delta channels first): shape (F, r + outputs, r + inputs); D at infinity."""
        omega = np.atleast_1d(np.asarray(omega, dtype=float))
        finite = np.isfinite(omega)
        out = np.broadcast_to(self.d.astype(complex), (omega.size,) + self.d.shape).copy()
        if np.any(finite):
            out[finite] = response(self.a, self.b, self.c, self.d, omega[finite])
        return out

    def m_delta(self, omega) -> np.ndarray:
        """M_zw(j w) at each frequency (rad/s); its limit D_zw at an infinite one."""
        omega = np.atleast_1d(np.asarray(omega, dtype=float))
        finite = np.isfinite(omega)
        out = np.broadcast_to(self.d[:self.r, :self.r].astype(complex), (omega.size, self.r, self.r)).copy()
        if np.any(finite):
            out[finite] = response(self.a, self.b[:, :self.r], self.c[:self.r], self.d[:self.r, :self.r],
                                   omega[finite])
        return out

    def closed_a(self, deltas: np.ndarray) -> np.ndarray:
        """State matrix at normalised real values (one per element)."""
        dd = np.concatenate([np.full(sl.stop - sl.start, x) for sl, x in zip(self.slices, deltas)])
        a, b, c, d = self.a, self.b[:, :self.r], self.c[:self.r], self.d[:self.r, :self.r]
        k = np.linalg.solve(np.eye(self.r) - dd[:, None] * d, dd[:, None] * c)
        return a + b @ k


def analysis_data(sys) -> _Data:
    """Partition an uncertain system for the analyses; refuses what they cannot take."""
    from ..uncertain.system import UncertainSystem, as_uncertain

    sys = as_uncertain(sys)
    if not isinstance(sys, UncertainSystem):
        raise ModelError("robust analyses take an uncertain system (an UncertainSystem); got an uncertain matrix")
    elements = [p for p in sys.parameters if sys.lft.count(p.name)]
    if not elements:
        raise ModelError("the system has no uncertain element")
    blocks, slices, start = [], [], 0
    for p in elements:
        n = sys.lft.count(p.name)
        if kind_of(p) == "full":
            if n != p.size:
                raise ModelError(f"{p.name}: an ultidyn that appears {n // p.size} times is not supported")
            blocks.append(Block("full", n, n))
        else:
            blocks.append(Block(kind_of(p), n, n))
        slices.append(slice(start, start + n))
        start += n
    a, b, c, d = sys.partition()
    return _Data(sys, a, b, c, d, start, elements, Structure(tuple(blocks)), slices)


def _check_nominal(data: _Data) -> np.ndarray:
    poles = np.linalg.eigvals(data.a) if data.a.size else np.zeros(0)
    scale = max(1.0, np.max(np.abs(poles), initial=0.0))
    bad = poles[poles.real >= -1e-10 * scale]
    if bad.size:
        raise ModelError(f"the system is not stable at the nominal values: pole {bad[np.argmax(bad.real)]:.6g} "
                         "(robust stability needs a stable nominal system)")
    return poles


def initial_grid(poles: np.ndarray, points: int = 40) -> np.ndarray:
    """0, a log grid two decades past the poles' frequencies, and the poles' frequencies."""
    wn = np.abs(poles[np.abs(poles) > 0])
    lo, hi = (wn.min() / 100, wn.max() * 100) if wn.size else (1e-2, 1e2)
    return np.unique(np.concatenate([[0.0], np.logspace(np.log10(lo), np.log10(hi), points), wn,
                                     np.abs(poles.imag[poles.imag > 0])]))


def robust_stability(sys, *, points: int = 40, rtol: float = 1e-4, seed=0, gap: float = 5e-3) -> RobustStabilityResult:
    """The robust stability margin of an uncertain system (MATLAB's ``robstab``).

    Parameters
    ----------
    sys : UncertainSystem
        Stable at the nominal values.
    points : int
        Points of the coarse log grid that seeds the search (the result is
        refined off the grid).
    rtol : float
        Relative tolerance of the bisections (upper bound of mu, crossings).
    seed : int
        Seed of the random starting points of the mu lower bounds.
    gap : float
        On real structures past :data:`~satdyn.robust.large.LARGE` scalars
        (see :mod:`satdyn.robust.large`): the relative gap between the
        margin's bounds sought; the D/G bound at each frequency is sought
        only below ``(1 + gap)`` times the largest bound known.

    Returns
    -------
    RobustStabilityResult
    """
    data = analysis_data(sys)
    poles = _check_nominal(data)
    omega = initial_grid(poles, points)
    all_real = all(b.kind == "real" for b in data.structure.blocks)
    if all_real and data.structure.size > LARGE:
        return _large_result(data, poles, omega, rtol, seed, gap)
    m = data.m_delta(omega)
    ab = np.array([upper_bound(data.structure.pad(mi) / _norm(mi), data.structure, rtol=np.inf)[0] * _norm(mi)
                   for mi in m])
    # ---- real parameters: a destabilising perturbation first (AB13MD's bound, above mu, bounds the scans);
    # the D/G bound then needs no more accuracy than the margin it brackets
    best, target = None, 0.0
    if all_real and np.max(ab) > 0:
        best = _search_real(data, m[_peaks(ab)], rtol, seed, 1.0 / np.max(ab))
        if best is not None:
            target = (1.0 + rtol) / best[0]
    # ---- the D/G upper bound of mu: on the grid, then maximised around its peaks
    ups = _lmi_grid(data, m, ab, rtol, target)
    ub_at = _ub_function(data, rtol)
    extra_w, extra_u = [], []
    for i in _peaks(ups):
        lo_w, hi_w = omega[max(i - 1, 0)], omega[min(i + 1, omega.size - 1)]
        floor = max(target, np.max(ups), max(extra_u, default=0.0))
        w_best, u_best = _maximise(lambda w: ub_at(w, floor), lo_w, hi_w, omega[i])
        extra_w.append(w_best)
        extra_u.append(u_best)
    mu_up = max(max(extra_u, default=0.0), np.max(ups))
    peaks = _peaks(ups)
    if all_real:
        # at infinite frequency: where the system is ill-posed, a pole leaves through infinity
        alpha_inf, v_inf, ub_inf, _ = _infinite(data, 10 * rtol, seed)
        mu_up = max(mu_up, ub_inf)
    # ---- a destabilising perturbation (the lower bound of mu), off the grid
    if all_real and mu_up > 0:
        if best is None or best[0] * mu_up > 1.0 + 1e-3:
            # not found, or a gap left: again, from the directions at the peaks of the D/G bound
            m_peaks = np.concatenate([m[peaks], data.m_delta(extra_w)])
            again = _search_real(data, m_peaks, rtol, seed, 1.0 / mu_up)
            if again is not None and (best is None or again[0] < best[0]):
                best = again
        if np.isfinite(alpha_inf) and (best is None or alpha_inf < best[0]):
            best = (alpha_inf, v_inf, complex("inf"))
        if best is not None:
            alpha, v, pole = best
            w_c = abs(pole.imag) if np.isfinite(pole) else np.inf
            normalised = {p.name: float(alpha * x) for p, x in zip(data.elements, v)}
            mu_low = 1.0 / alpha
    elif mu_up > 0:
        best = None
        for i in peaks:
            cand = _refine_mixed(data, omega, i, seed)
            if cand[0] > 0 and (best is None or cand[0] > best[0]):
                best = cand
        if best is not None:
            mu_low, w_c, delta = best
            normalised = _split(data, delta)
            pole = None
    else:
        best = None
    if best is None:
        mu_low, w_c, normalised, pole = 0.0, float(omega[peaks[0]]), {}, None
    extra_w.append(w_c)
    extra_u.append(ub_at(w_c, mu_up))
    mu_up = max(mu_up, extra_u[-1], mu_low)
    lower = 1.0 / mu_up if mu_up > 0 else np.inf
    upper = 1.0 / mu_low if mu_low > 0 else np.inf
    values = _physical(data, normalised, w_c)
    if pole is None and values:
        pole = _crossing_pole(data, values, w_c)
    sens = _sensitivity(data, w_c) if mu_up > 0 else {}
    freq = np.concatenate([omega, extra_w])
    mu_l = np.concatenate([np.full(omega.size, np.nan), [np.nan] * (len(extra_w) - 1) + [mu_low]])
    mu_u = np.concatenate([ups, extra_u])
    k = np.argsort(freq)
    return RobustStabilityResult(lower, upper, float(w_c), values, normalised,
                                 complex(pole) if pole is not None else complex("nan"), sens,
                                 freq[k], mu_u[k], mu_l[k], data.sys)


def _large_result(data: _Data, poles, omega, rtol, seed, gap) -> RobustStabilityResult:
    lower, upper, w_c, normalised, pole, freq, mu_u, mu_l = robust_stability_large(
        data, poles, omega, rtol=rtol, seed=seed, gap=gap)
    if np.isfinite(upper):
        k = int(np.argmin(np.abs(freq - w_c))) if np.isfinite(w_c) else None
        if k is not None:
            mu_l[k] = 1.0 / upper
    values = _physical(data, normalised, w_c)
    sens = _sensitivity_local(data, normalised, w_c) if np.isfinite(upper) else {}
    return RobustStabilityResult(lower, upper, float(w_c), values, normalised,
                                 complex(pole) if pole is not None else complex("nan"), sens, freq, mu_u, mu_l,
                                 data.sys)


def _peaks(values: np.ndarray, most: int = 3) -> list[int]:
    """Indices of the largest local maxima (at most ``most``)."""
    v = np.concatenate([[-np.inf], values, [-np.inf]])
    local = [i - 1 for i in range(1, v.size - 1) if v[i] >= v[i - 1] and v[i] >= v[i + 1]]
    return sorted(local, key=lambda i: -values[i])[:most]


robstab = robust_stability


# ---------------------------------------------------------------------- lower bound: mixed blocks


def _refine_mixed(data: _Data, omega, i, seed):
    lo_w, hi_w = omega[max(i - 1, 0)], omega[min(i + 1, omega.size - 1)]
    store = {}

    def neg_low(w):
        mi = data.m_delta([w])[0]
        val, delta = lower_bound(mi / _norm(mi), data.structure, starts=1, seed=seed)
        store[w] = (val * _norm(mi), delta / _norm(mi))
        return -store[w][0]

    neg_low(omega[i])
    if hi_w > lo_w:
        scipy.optimize.minimize_scalar(neg_low, bounds=(lo_w, hi_w), method="bounded",
                                       options={"xatol": 1e-6 * max(hi_w, 1.0), "maxiter": 30})
    w_best = max(store, key=lambda w: store[w][0])
    val, delta = store[w_best]
    return val, float(w_best), delta


def _norm(m):
    n = np.linalg.norm(m, 2)
    return n if n > 0 else 1.0


def _split(data: _Data, delta: np.ndarray) -> dict:
    out = {}
    for p, sl in zip(data.elements, data.slices):
        blk = delta[sl, sl]
        if kind_of(p) == "real":
            out[p.name] = float(blk[0, 0].real)
        elif kind_of(p) == "complex":
            out[p.name] = complex(blk[0, 0])
        else:
            out[p.name] = blk[:p.shape[0], :p.shape[1]]
    return out


# ---------------------------------------------------------------------- upper bound


def _ub_function(data: _Data, rtol: float):
    """The D/G bound of mu at one frequency, ``ub(w, target)``: accurate to ``rtol`` where above
    ``target``, a certified bound below ``target`` elsewhere."""
    cache = {}
    tol = rtol if _needs_lmi(data) else np.inf

    def ub(w, target=0.0):
        # a value is good for this target if below it, or if computed without stopping early (above its own)
        if w not in cache or target < cache[w][0] <= cache[w][1]:
            mi = data.m_delta([w])[0]
            n = _norm(mi)
            cache[w] = (upper_bound(data.structure.pad(mi) / n, data.structure, rtol=tol, target=target / n)[0]
                        * n, target)
        return cache[w][0]

    return ub


def _lmi_grid(data: _Data, m, ab, rtol, target: float = 0.0):
    """The D/G bound at the grid points, largest AB13MD bound first, skipping those that cannot matter.

    The D/G bound is below AB13MD's; a point whose AB13MD bound is below
    ``target`` (a known lower bound of mu) or below the largest D/G bound
    found so far cannot hold the peak. Neither can a point that the scalings
    of a point already solved prove below it (a certified bound, one
    generalised eigenvalue). Without repeated scalars the two bounds are
    the same.
    """
    if not _needs_lmi(data):
        return ab
    out = ab.copy()
    best = target
    found = []                      # scalings of the points solved (of the normalised, padded M)
    for i in np.argsort(ab)[::-1]:
        if ab[i] <= best:
            break
        n = _norm(m[i])
        mp = data.structure.pad(m[i]) / n
        for d, g in found[-4:]:
            out[i] = min(out[i], certified_beta(mp, d, g) * n)
        if out[i] > best:
            beta, d, g, _ = upper_bound(mp, data.structure, rtol=rtol, target=best / n)
            out[i] = min(out[i], beta * n)
            found.append((d, g))
        best = max(best, out[i])
    return out


def _needs_lmi(data: _Data) -> bool:
    """Repeated scalars (AB13MD splits them) or real ones (its optimisation can stall on them)."""
    return any((b.kind != "full" and b.rows > 1) or b.kind == "real" for b in data.structure.blocks)


def _maximise(f, lo, hi, start):
    if hi <= lo:
        return start, f(start)
    res = scipy.optimize.minimize_scalar(lambda w: -f(w), bounds=(lo, hi), method="bounded",
                                         options={"xatol": 1e-6 * max(hi, 1.0), "maxiter": 25})
    best = max([(start, f(start)), (float(res.x), -float(res.fun))], key=lambda t: t[1])
    return best


# ---------------------------------------------------------------------- values and checks


def _physical(data: _Data, normalised: dict, w_c: float) -> dict:
    out = {}
    for p in data.elements:
        if p.name not in normalised:
            continue
        d = normalised[p.name]
        if kind_of(p) == "full":
            out[p.name] = all_pass_system(p.denormalise(d), w_c)
        else:
            out[p.name] = complex(p.denormalise(d)) if kind_of(p) == "complex" else float(p.denormalise(d))
    return out


def all_pass_system(value: np.ndarray, omega: float) -> control.StateSpace:
    """A stable system of H-infinity norm ``||value||`` that equals ``value`` at ``j omega``.

    ``value = sigma u v^H`` (rank one, as the perturbations found are); each
    entry of u and v is matched by a first-order all-pass ``+-(b - s)/(b + s)``.
    """
    value = np.atleast_2d(np.asarray(value, dtype=complex))
    uu, s, vh = np.linalg.svd(value)
    sigma, u, v = s[0], uu[:, 0], vh[0].conj()
    if sigma == 0 or omega == 0:
        return control.ss([], [], [], np.real(value))
    col = [_all_pass(x, omega) for x in u]
    row = [_all_pass(np.conj(x), omega) for x in v]
    systems = [[sigma * cu * rv for rv in row] for cu in col]
    out = control.ss(control.tf([[np.atleast_1d(x.num[0][0]).tolist() for x in r] for r in systems],
                                [[np.atleast_1d(x.den[0][0]).tolist() for x in r] for r in systems]))
    return control.minreal(out, verbose=False) if out.nstates else out


def _all_pass(c: complex, omega: float) -> control.TransferFunction:
    mag, phase = abs(c), np.angle(c)
    if mag == 0:
        return control.tf([0.0], [1.0])
    if abs(phase) < 1e-12:
        return control.tf([mag], [1.0])
    if abs(abs(phase) - np.pi) < 1e-12:
        return control.tf([-mag], [1.0])
    if phase < 0:            # (b - s)/(b + s) has phase -2 atan(w/b), in (-pi, 0)
        b = omega / np.tan(-phase / 2)
        return control.tf([-mag, mag * b], [1.0, b])
    b = omega / np.tan((np.pi - phase) / 2)
    return control.tf([mag, -mag * b], [1.0, b])


def _crossing_pole(data: _Data, values: dict, w_c: float) -> complex:
    """The pole of the system closed at ``values`` nearest ``j w_c``."""
    sys = data.sys
    statics = {k: v for k, v in values.items() if not isinstance(v, control.StateSpace)}
    for k, v in values.items():
        if isinstance(v, control.StateSpace):
            sys = sys.substitute_system(k, v)
    try:
        closed = sys.close(statics, check=False)
        poles = closed.poles()
    except ModelError:   # complex coefficients: the eigenvalues of the state matrix still tell
        f = sys._closed(sys._deltas(statics, check=False))
        poles = np.linalg.eigvals(f.state_space()[0])
    return complex(poles[np.argmin(np.abs(poles - 1j * w_c))]) if poles.size else complex("nan")


def _sensitivity(data: _Data, w_c: float, step: float = 0.25) -> dict:
    """% change of the margin per % change of each element's range, at the critical frequency."""
    mi = data.m_delta([w_c])[0]
    base = structured_singular_value(mi, data.structure, lmi=False, starts=0).upper
    out = {}
    for p, sl in zip(data.elements, data.slices):
        scaled = mi.copy()
        scaled[sl, :] *= 1.0 + step
        mu = structured_singular_value(scaled, data.structure, lmi=False, starts=0).upper
        out[p.name] = float(100.0 * (mu / base - 1.0) / step) if base > 0 else 0.0
    return out


def _sensitivity_local(data: _Data, normalised: dict, w_c: float) -> dict:
    """The same sensitivities, to first order at the destabilising values (real parameters).

    ``Delta M`` has the eigenvalue 1 there (``det(I - M Delta) = 0``); widening
    element i's range by a factor ``1 + e`` scales its rows of M, and moves
    that eigenvalue by ``e y^H Delta E_i M x / (y^H x)`` (x, y its right and
    left eigenvectors, ``E_i`` the rows of element i): the relative change of
    mu's lower bound. The sensitivities add up to 100 %. Used on the large
    structures, where each AB13MD call of :func:`_sensitivity` takes seconds.
    """
    mi = data.m_delta([w_c])[0]
    delta = np.diag(_direct(data, np.array([normalised[p.name] for p in data.elements])))
    lam, yl, xr = scipy.linalg.eig(delta @ mi, left=True, right=True)
    k = int(np.argmin(np.abs(lam - 1.0)))
    x, y = xr[:, k], yl[:, k]
    yx = np.vdot(y, x)
    out = {}
    for p, sl in zip(data.elements, data.slices):
        rows = np.zeros_like(mi)
        rows[sl, :] = mi[sl, :]
        out[p.name] = float(100.0 * np.real(np.vdot(y, delta @ rows @ x) / yx / lam[k]))
    return out


__all__ += ["all_pass_system", "certified_beta"]

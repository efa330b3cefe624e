"""Worst-case gain of an uncertain system over its box (MATLAB's ``wcgain``).

``sup over Delta in the box and over w of sigma_max(F_u(M(j w), Delta))``.

Upper bound, by the main loop theorem (Zhou, Doyle & Glover, *Robust and
Optimal Control*, 1996, th. 11.8) and the D/G scalings of Fan, Tits & Doyle
(IEEE TAC 36(1), 1991): at a frequency w, every Delta of the box is well posed
and gives ``sigma_max(F_u(M, Delta)) <= gamma`` when there are D1 > 0 and G1
commuting with Delta (G1 zero on the complex blocks) such that

    M^H diag(D1, I / gamma^2) M + j (G M - M^H G) - diag(D1, I)  <=  0,

with ``G = diag(G1, 0)``: the D/G test of mu for ``diag(Delta, Delta_p)``,
Delta_p a full complex block from the outputs to the inputs, on
``diag(I, I / gamma) M``. The inequality is affine in ``t = 1 / gamma^2``,
so the best scalings are one semidefinite program per frequency (maximise
t; cvxpy and Clarabel, after a Schur complement), with no bisection on gamma.
The gamma returned at each frequency is recomputed from the scalings found (a
generalised eigenvalue), so it holds for them whatever the solver's accuracy.
SLICOT's AB13MD on the augmented matrix gives cheap scalings (certified the
same way) that screen the grid: only the frequencies whose cheap bound is
above the best LMI bound found so far get an LMI. The largest values are
then maximised locally in frequency (the bound is continuous in w), as for
:func:`~satdyn.robust.robust_stability`. A finite bound at every frequency
also proves robust stability over the box.

Lower bound: at the peaks, a local search (L-BFGS-B) over the values of the
elements (real scalars in [-1, 1], the phases of the complex scalars, rank-one
full blocks of norm 1) maximises the gain, alternated with a local search
over the frequency. The system closed at the worst values is evaluated
directly (one solve) at the critical frequency: that is the lower bound,
and the closed system is checked to be stable.
"""

from __future__ import annotations

import warnings
from dataclasses import dataclass, field

import numpy as np
import scipy.linalg
import scipy.optimize

from ..errors import ModelError
from .blocks import Block, Structure
from .margins import _check_nominal, _peaks, _physical, _split, analysis_data, initial_grid
from .large import LARGE, gain_sweep
from .mu import _ab13md, _Parametrisation, balancing

__all__ = ["WorstCaseGainResult", "worst_case_gain", "wcgain"]


@dataclass
class WorstCaseGainResult:
    """Bounds on the worst-case gain and the values that reach the lower one.

    Attributes
    ----------
    lower, upper : float
        ``lower <= sup over the box and over w of sigma_max(sys(j w)) <= upper``
        (the system's units). ``inf`` for both when some value of the box
        destabilises the system.
    critical_frequency : float
        Where the worst values reach ``lower`` (rad/s).
    worst : dict
        Element name -> value in physical units (an all-pass python-control
        system for an ``ultidyn``, equal at ``j critical_frequency`` to the
        matrix found).
    normalised : dict
        Element name -> normalised value (a matrix for a full block).
    nominal : float
        The nominal system's peak gain over the same frequencies.
    frequencies, gain_upper, gain_lower : ndarray
        Where the bounds were computed (NaN where not), for plots.
    """

    lower: float
    upper: float
    critical_frequency: float
    worst: dict
    normalised: dict
    nominal: float
    frequencies: np.ndarray = field(repr=False)
    gain_upper: np.ndarray = field(repr=False)
    gain_lower: np.ndarray = field(repr=False)
    system: object = field(default=None, repr=False)

    def report(self) -> str:
        """A text report, as MATLAB's ``wcgain`` gives."""
        lines = [f"Worst-case gain between {self.lower:.6g} and {self.upper:.6g} "
                 f"(nominal {self.nominal:.6g}), reached at {self.critical_frequency:.6g} rad/s by:"]
        for name, value in self.worst.items():
            shown = f"{value:.6g}" if np.isscalar(value) else "a stable all-pass system (see worst)"
            lines.append(f"  {name} = {shown}")
        return "\n".join(lines)


def worst_case_gain(sys, *, points: int = 40, rtol: float = 1e-3, seed=0, gap: float = 5e-3) -> WorstCaseGainResult:
    """Bounds on the peak gain of an uncertain system over its box (MATLAB's ``wcgain``).

    Parameters
    ----------
    sys : UncertainSystem
        Stable at the nominal values.
    points : int
        Points of the coarse log grid that seeds the frequency search (the
        result is refined off the grid).
    rtol : float
        Relative tolerance of the local frequency searches.
    seed : int
        Seed of the random starting points of the worst-value search.
    gap : float
        On real structures past :data:`~satdyn.robust.large.LARGE` scalars:
        the relative gap sought between the bounds (the upper bound is sought
        only below ``(1 + gap)`` times the lower one at each frequency; see
        :func:`~satdyn.robust.large.gain_sweep`).

    Returns
    -------
    WorstCaseGainResult

    Raises
    ------
    ModelError
        If the system is not stable at the nominal values, or has no uncertain element.
    """
    data = analysis_data(sys)
    poles = _check_nominal(data)
    omega = initial_grid(poles, points)
    m = data.m(omega)
    r = data.r
    problem = _GainLmi(data.structure, m.shape[1] - r, m.shape[2] - r)
    nominal = np.array([_norm2(mi[r:, r:]) for mi in m])
    floor = max(float(np.max(nominal)), 1e-300) * 1e-6    # the floor of the per-frequency scalings
    param = _Parametrisation(data.structure)
    rng = np.random.default_rng(seed)
    neighbours = [(omega[max(i - 1, 0)], omega[min(i + 1, omega.size - 1)]) for i in range(omega.size)]
    # ---- worst values on the grid (a few starting values each), refined where they are largest
    starts = [_nominal_start(param, rng), param.random(rng), param.random(rng)]
    if param.has_real:
        starts += param.corners(starts[0], rng, most=4)
    rough = np.array([max(_gain(data, param.delta(t), w) for t in starts) for w in omega])
    best = (0.0, float(omega[0]), starts[0])

    def improve(w0, lo_w, hi_w):
        nonlocal best
        gains = sorted(((_gain(data, param.delta(t), w0), k) for k, t in enumerate(starts)), reverse=True)
        for _, k in gains[:3]:
            cand = _local_worst(data, param, starts[k], w0, lo_w, hi_w, rtol)
            if cand[0] > best[0]:
                best = cand

    for i in dict.fromkeys(_peaks(rough) + _peaks(nominal, 2)):
        improve(omega[i], *neighbours[i])
    if not np.isfinite(best[0]) or _unstable_at(data, param.delta(best[2])) is not None:
        return _not_robustly_stable(data, omega, np.full(omega.size, np.inf), nominal)
    if all(b.kind == "real" for b in data.structure.blocks) and data.structure.size > LARGE:
        return _large_gain(data, problem, omega, best, param, nominal, floor, gap, rtol)
    # ---- the upper bound on the grid: an LMI where the scalings of the previous point do not already
    # prove the gain below the worst one found (those points cannot hold the peak)
    ups = np.full(omega.size, np.inf)
    scalings = None
    for i, mi in enumerate(m):
        if scalings is not None:
            ups[i] = problem.certify(problem._padded(mi), *scalings)
        if ups[i] > best[0] * (1 + rtol):
            value, found = problem.bound(mi, floor, scalings=True)
            if found is not None:
                scalings = found
            ups[i] = min(ups[i], value)
    if not np.all(np.isfinite(ups)):
        return _not_robustly_stable(data, omega, ups, nominal)
    # ---- both bounds maximised locally around the peaks of the upper one
    ub_at = _upper_function(data, problem, floor)
    extra_w, extra_u = [], []
    for i in _peaks(ups):
        if ups[i] <= best[0] * (1 + rtol):
            continue
        w_best, u_best = _maximise(ub_at, *neighbours[i], omega[i], rtol)
        extra_w.append(w_best)
        extra_u.append(u_best)
        improve(w_best, *neighbours[i])
    gain_low, w_c, theta = best
    delta = param.delta(theta)
    if _unstable_at(data, delta) is not None:
        return _not_robustly_stable(data, omega, ups, nominal)
    gain_low = _gain(data, delta, w_c)       # the direct evaluation at the worst values
    extra_w.append(w_c)
    extra_u.append(ub_at(w_c))
    upper = max(np.max(ups), max(extra_u), gain_low)
    normalised = _split(data, delta)
    freq = np.concatenate([omega, extra_w])
    g_u = np.concatenate([ups, extra_u])
    g_l = np.concatenate([np.full(omega.size + len(extra_w) - 1, np.nan), [gain_low]])
    k = np.argsort(freq, kind="stable")
    return WorstCaseGainResult(float(gain_low), float(upper), float(w_c), _physical(data, normalised, w_c),
                               normalised, float(np.max(nominal)), freq[k], g_u[k], g_l[k], data.sys)


wcgain = worst_case_gain


def _large_gain(data, problem, omega, best, param, nominal, floor, gap, rtol) -> WorstCaseGainResult:
    """The upper bound on large real structures: certified below (1 + gap) x the lower bound, frequency by
    frequency (a dense grid and infinity), without an LMI. Where a frequency stays above, the worst values
    are searched there (the lower bound may have missed it) and the frequencies above the new target are
    solved again."""
    lo, hi = omega[omega > 0].min(), omega.max()
    grid = np.unique(np.concatenate([omega, np.geomspace(lo, hi, 240), [best[1], np.inf]]))
    m = data.m(grid)
    todo = np.arange(grid.size)
    ups = np.full(grid.size, np.inf)
    for _ in range(3):
        gain_low = _gain(data, param.delta(best[2]), best[1])
        target = (1.0 + gap) * gain_low
        ups[todo] = np.minimum(ups[todo], gain_sweep(problem, m[todo], target, (1.0 + 0.3 * gap) * gain_low,
                                                     floor))
        todo = np.flatnonzero(ups > target)
        if todo.size == 0:
            break
        for i in todo[np.argsort(ups[todo])[::-1][:4]]:
            if not np.isfinite(grid[i]):
                continue
            w_lo, w_hi = grid[max(i - 1, 0)], grid[min(i + 1, grid.size - 1)]
            cand = _local_worst(data, param, best[2], grid[i], w_lo, min(w_hi, 1e300), rtol)
            if cand[0] > best[0] and _unstable_at(data, param.delta(cand[2])) is None:
                best = cand
    gain_low, w_c, theta = best
    delta = param.delta(theta)
    gain_low = _gain(data, delta, w_c)
    at_c = gain_sweep(problem, data.m([w_c]), (1.0 + gap) * gain_low, (1.0 + 0.3 * gap) * gain_low, floor)[0]
    k = np.searchsorted(grid, w_c)
    grid, ups = np.insert(grid, k, w_c), np.insert(ups, k, at_c)
    if not np.all(np.isfinite(ups)):
        return _not_robustly_stable(data, omega, np.full(omega.size, np.inf), nominal)
    upper = max(float(np.max(ups)), gain_low)
    normalised = _split(data, delta)
    keep = np.isfinite(grid)
    g_l = np.where(grid[keep] == w_c, gain_low, np.nan)
    return WorstCaseGainResult(float(gain_low), upper, float(w_c), _physical(data, normalised, w_c), normalised,
                               float(np.max(nominal)), grid[keep], ups[keep], g_l, data.sys)


def _norm2(x: np.ndarray) -> float:
    return float(np.linalg.norm(x, 2)) if x.size else 0.0


def _not_robustly_stable(data, omega, ups, nominal) -> WorstCaseGainResult:
    """No finite bound: the values that destabilise the system, from the robust stability margin."""
    from .margins import robust_stability

    margin = robust_stability(data.sys)
    if margin.upper <= 1.0:
        return WorstCaseGainResult(np.inf, np.inf, margin.critical_frequency, margin.destabilizing,
                                   margin.normalised, float(np.max(nominal)), omega, ups,
                                   np.full(omega.size, np.nan), data.sys)
    raise ModelError(f"no finite bound on the worst-case gain: the robust stability margin is between "
                     f"{margin.lower:.6g} and {margin.upper:.6g} and the box is not proven stable")


# ---------------------------------------------------------------------- lower bound


def _closed_response(data, delta: np.ndarray, mi: np.ndarray) -> np.ndarray:
    r = data.r
    m11, m12, m21, m22 = mi[:r, :r], mi[:r, r:], mi[r:, :r], mi[r:, r:]
    d = data.structure.unpad_delta(delta)
    return m22 + m21 @ d @ np.linalg.solve(np.eye(r) - m11 @ d, m12)


def _gain(data, delta: np.ndarray, w: float) -> float:
    """sigma_max of the system closed at (padded, normalised) ``delta``, at ``j w``: a direct solve."""
    try:
        return _norm2(_closed_response(data, delta, data.m([w])[0]))
    except np.linalg.LinAlgError:
        return np.inf


def _nominal_start(param, rng) -> np.ndarray:
    """Real scalars at their nominal value, complex ones at phase 0, random directions for the full blocks."""
    theta = param.random(rng)
    for kind, off, _, _ in param.pieces:
        if kind != "full":
            theta[off] = 0.0
    return theta


def _value_and_gradient(theta, param, blocks):
    """-sigma_max(F_u(M, Delta(theta))) and its gradient in theta.

    With ``X = (I - M11 Delta)^-1 M12`` and ``L = M21 (I - Delta M11)^-1``,
    ``dF = L dDelta X``, so ``d sigma = Re(u^H L dDelta X v)`` for the top
    singular vectors u, v of F.
    """
    m11, m12, m21, m22 = blocks
    delta = param.delta(theta)
    eye = np.eye(m11.shape[0])
    try:
        x = np.linalg.solve(eye - m11 @ delta, m12)
        left = np.linalg.solve((eye - delta @ m11).T, m21.T).T
    except np.linalg.LinAlgError:
        return 0.0, np.zeros(param.length)
    f = m22 + m21 @ delta @ x
    if not np.all(np.isfinite(f)):
        return 0.0, np.zeros(param.length)
    uu, sv, vh = np.linalg.svd(f)
    y = left.conj().T @ uu[:, 0]
    a = x @ vh[0].conj()
    grad = param.gradient(theta, y, a).real
    return -float(sv[0]), -grad


def _local_worst(data, param, theta0, w, lo_w, hi_w, rtol):
    """Alternate: the worst values at w (L-BFGS-B, analytic gradient), then the worst frequency near w."""
    theta = theta0
    r = data.r
    for _ in range(3):
        mi = data.m([w])[0]
        blocks = (mi[:r, :r], mi[:r, r:], mi[r:, :r], mi[r:, r:])
        res = scipy.optimize.minimize(_value_and_gradient, theta, args=(param, blocks), jac=True,
                                      method="L-BFGS-B", bounds=param.bounds, options={"maxiter": 100})
        theta = res.x
        delta = param.delta(theta)
        w_old = w
        if hi_w > lo_w:
            out = scipy.optimize.minimize_scalar(lambda x: -_gain(data, delta, x), bounds=(lo_w, hi_w),
                                                 method="bounded", options={"xatol": rtol * 1e-2 * max(w, 1e-3)})
            if -out.fun > -res.fun:
                w = float(out.x)
        if abs(w - w_old) <= rtol * max(w, 1e-3):
            break
    return _gain(data, param.delta(theta), w), w, theta


def _unstable_at(data, delta: np.ndarray):
    """The unstable pole of the system closed at real normalised values, or None."""
    d = data.structure.unpad_delta(delta)
    if np.any(np.abs(d.imag) > 0) or not data.a.size:
        return None
    d = d.real
    a, b, c, dd = data.a, data.b[:, :data.r], data.c[:data.r], data.d[:data.r, :data.r]
    try:
        k = np.linalg.solve(np.eye(data.r) - d @ dd, d @ c)
    except np.linalg.LinAlgError:
        return complex("inf")
    lam = np.linalg.eigvals(a + b @ k)
    return lam[np.argmax(lam.real)] if lam.real.max() >= 0 else None


# ---------------------------------------------------------------------- upper bound


#: Relative margin of the LMI's inequality (see :meth:`_GainLmi._build`).
MARGIN = 1e-4


class _GainLmi:
    """The skewed D/G test at one frequency, as a parametrised semidefinite program.

    With ``X = diag(D1, t I_p)``, ``Y = diag(D1, I_q)`` and a Schur complement
    (X > 0), the inequality of the module is

        [[j (G M - M^H G) - Y,  M^H X],
         [X M,                  -X   ]]  <=  -eps I,

    affine in the parameter M times the variables (D1, G1, t): cvxpy compiles
    it once and re-solves it at each frequency. Maximising t gives the
    best gamma = 1 / sqrt(t) of the scalings.
    """

    def __init__(self, struct: Structure, outputs: int, inputs: int):
        self.struct = struct
        self.p, self.q = outputs, inputs
        self.r = struct.size
        self.aug = Structure(struct.blocks + (Block("full", inputs, outputs),))
        self._problem = None

    # -- certification: the best gamma for given scalings (a generalised eigenvalue)

    def certify(self, mi: np.ndarray, d1: np.ndarray, g1: np.ndarray) -> float:
        """The smallest gamma for which D1 > 0 and G1 satisfy the inequality at ``mi`` (padded Delta channels)."""
        r, q = self.r, self.q
        m_top = mi[:r, :]
        m_bot = mi[r:, :]
        gm = np.zeros((r + q, r + q), complex)
        gm[:r, :] = g1 @ m_top
        a0 = m_top.conj().T @ d1 @ m_top + 1j * (gm - gm.conj().T)
        a0[:r, :r] -= d1
        a0[r:, r:] -= np.eye(q)
        a0 = 0.5 * (a0 + a0.conj().T)
        b = m_bot.conj().T @ m_bot
        try:
            lam = scipy.linalg.eigh(b, -a0, eigvals_only=True)
        except (np.linalg.LinAlgError, ValueError):
            return np.inf
        return float(np.sqrt(max(lam[-1], 0.0)))

    def _padded(self, mi: np.ndarray) -> np.ndarray:
        """M(j w) with its Delta channels padded to square blocks (the performance channels kept)."""
        n = self.r
        out = np.zeros((n + self.p, n + self.q), complex)
        rows = np.concatenate([self.struct._pad_index(lambda b: b.cols), n + np.arange(self.p)])
        cols = np.concatenate([self.struct._pad_index(lambda b: b.rows), n + np.arange(self.q)])
        out[np.ix_(rows, cols)] = mi
        return out

    def _square(self, mp: np.ndarray) -> np.ndarray:
        """The augmented matrix with the performance block padded to a square one (for AB13MD, balancing)."""
        n, p, q = self.r, self.p, self.q
        k = max(p, q)
        sq = np.zeros((n + k, n + k), complex)
        sq[:n, :n] = mp[:n, :n]
        sq[:n, n:n + q] = mp[:n, n:]
        sq[n:n + p, :n] = mp[n:, :n]
        sq[n:n + p, n:n + q] = mp[n:, n:]
        return sq

    def cheap(self, mi: np.ndarray, scale: float) -> float:
        """A certified bound from AB13MD's scalings of the augmented matrix (inf where they fail).

        The performance rows are divided by a guess of gamma (first the nominal
        gain, at least ``scale``, then AB13MD's bound times it), so that the mu
        test is done near the gamma it certifies.
        """
        mp = self._padded(mi)
        n = self.r
        guess = max(_norm2(mp[n:, n:]), scale)
        best = np.inf
        for _ in range(3):
            scaled = mp.copy()
            scaled[n:, :] /= guess
            sq = self._square(scaled)
            sv = balancing(sq, self.aug)
            fast = _ab13md(sv[:, None] * sq / sv[None, :], self.aug)
            if fast is None:
                break
            beta, d, g = fast
            d = sv[:, None] * d * sv[None, :]
            g = sv[:, None] * g * sv[None, :]
            dp = d[n, n].real
            best = min(best, self.certify(mp, d[:n, :n] / dp, g[:n, :n] / dp))
            if not np.isfinite(beta) or abs(beta - 1.0) < 1e-3:
                break
            guess *= beta
        return best

    def bound(self, mi: np.ndarray, scale: float, scalings: bool = False):
        """The best D/G bound at one frequency (the LMI), certified (and the scalings D1, G1 of M)."""
        mp = self._padded(mi)
        n = self.r
        scale = max(_norm2(mp[n:, n:]), scale)
        mp[n:, :] /= scale
        # S M S^-1 with S constant on the blocks of diag(Delta, Delta_p) keeps the bound and conditions the
        # solver; the scalings found for it map back to M (and are renormalised to d_p = 1)
        sq = self._square(mp)
        sv = balancing(sq, self.aug)
        s1, sp = sv[:n], sv[n]
        ms = mp.copy()
        ms[:n, :] *= s1[:, None]
        ms[n:, :] *= sp
        ms[:, :n] /= s1[None, :]
        ms[:, n:] /= sp
        sol = self._solve(ms)
        if sol is None:
            return (np.inf, None) if scalings else np.inf
        d1, g1 = sol
        d1 = s1[:, None] * d1 * s1[None, :] / sp**2
        g1 = s1[:, None] * g1 * s1[None, :] / sp**2
        value = self.certify(mp, d1, g1) * scale
        # (D1, G1) certify the unscaled M as well: dividing the performance rows divides gamma alike
        return (value, (d1, g1)) if scalings else value

    def _build(self):
        import cvxpy as cp

        n, p, q = self.r, self.p, self.q
        d_parts, g_parts = [], []
        for b, sl in zip(self.struct.blocks, self.struct.slices()):
            k = sl.stop - sl.start
            if b.kind == "full":
                d_parts.append((sl, cp.Variable(nonneg=True) * np.eye(k)))
            else:
                d_parts.append((sl, cp.Variable((k, k), hermitian=True)))
                if b.kind == "real":
                    g_parts.append((sl, cp.Variable((k, k), hermitian=True)))
        d1 = _assemble(cp, n, n, d_parts)
        g1 = _assemble(cp, n, n, g_parts)
        t = cp.Variable(nonneg=True)
        self._cap = cp.Parameter(nonneg=True)
        self._m = cp.Parameter((n + p, n + q), complex=True)
        m = self._m
        x = cp.bmat([[d1, np.zeros((n, p))], [np.zeros((p, n)), t * np.eye(p)]])
        y = cp.bmat([[d1, np.zeros((n, q))], [np.zeros((q, n)), np.eye(q)]])
        e_top = np.zeros((n + q, n))
        e_top[:n, :] = np.eye(n)
        gm = e_top @ (g1 @ m[:n, :]) if g_parts else None
        top = (1j * (gm - gm.H) - y) if gm is not None else -y
        big = cp.bmat([[top, m.H @ x], [x @ m, -x]])
        # a margin relative to the scalings themselves keeps the certificate (a strict inequality) valid
        # after the solver's rounding, at a cost of about MARGIN / 2 on gamma
        zero = np.zeros((n + q, n + p))
        weight = cp.bmat([[y, zero], [zero.T, x]])
        cons = [0.5 * (big + big.H) + MARGIN * 0.5 * (weight + weight.H) << 0,
                0.5 * (d1 + d1.H) >> 1e-9 * np.eye(n), t <= self._cap]
        self._vars = (d1, g1, t, bool(g_parts))
        self._problem = cp.Problem(cp.Maximize(t), cons)
        self._cp = cp

    def _solve(self, mp: np.ndarray):
        """D1, G1 of the largest t; where the solver stalls at the optimum (scalings that grow without
        bound), the largest t below a cap that it reaches, by bisection on the cap."""
        if self._problem is None:
            self._build()
        sol = self._attempt(mp, 1e6)
        if sol is not None:
            return sol[:2]
        lo, hi, found = 0.0, None, None
        cap = 1.0
        for _ in range(12):                    # the first cap that the solver reaches
            sol = self._attempt(mp, cap)
            if sol is not None:
                lo, found = cap, sol
                break
            hi, cap = cap, cap / 16.0
        if found is None:
            return None
        if hi is None:
            hi = lo * 16.0
        for _ in range(5):                     # then bisect (geometrically) towards the optimum
            cap = np.sqrt(lo * hi)
            sol = self._attempt(mp, cap)
            if sol is not None:
                lo, found = cap, sol
            else:
                hi = cap
        return found[:2]

    def _attempt(self, mp: np.ndarray, cap: float):
        cp = self._cp
        self._m.value = mp
        self._cap.value = cap
        try:
            with warnings.catch_warnings():   # cvxpy's own canonicalisation of 1 x 1 Hermitian variables
                warnings.simplefilter("ignore", UserWarning)
                self._problem.solve(solver=cp.CLARABEL)
        except cp.SolverError:
            return None
        d1, g1, t, has_g = self._vars
        if self._problem.status not in ("optimal", "optimal_inaccurate") or t.value is None:
            return None
        d = np.asarray(d1.value, complex)
        g = np.asarray(g1.value, complex) if has_g else np.zeros_like(d)
        return 0.5 * (d + d.conj().T), 0.5 * (g + g.conj().T), float(t.value)


def _assemble(cp, rows, cols, parts):
    if not parts:
        return cp.Constant(np.zeros((rows, cols)))
    out = 0
    for sl, x in parts:
        e = np.zeros((rows, sl.stop - sl.start))
        e[sl, :] = np.eye(sl.stop - sl.start)
        out = out + e @ x @ e.T
    return out


def _upper_function(data, problem: _GainLmi, scale: float):
    cache = {}

    def f(w):
        if w not in cache:
            mi = data.m([w])[0]
            cache[w] = min(problem.cheap(mi, scale), problem.bound(mi, scale))
        return cache[w]

    return f


def _maximise(f, lo, hi, start, rtol):
    if hi <= lo:
        return start, f(start)
    res = scipy.optimize.minimize_scalar(lambda w: -f(w), bounds=(lo, hi), method="bounded",
                                         options={"xatol": rtol * 1e-2 * max(start, 1e-3), "maxiter": 12})
    return max([(start, f(start)), (float(res.x), -float(res.fun))], key=lambda t: t[1])


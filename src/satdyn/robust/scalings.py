"""The best D/G scalings of the mu upper bound at one matrix: a generalised eigenvalue problem.

With D > 0 and G Hermitian, commuting with Delta (G zero on the complex
blocks), ``mu(M) <= beta`` when (Fan, Tits & Doyle, IEEE TAC 36(1), 1991)

    A(D, G) = M^H D M + j (G M - M^H G)  <=  beta^2 D.

A and D are affine in the scalings, so the smallest beta is a generalised
eigenvalue problem (GEVP; Boyd, El Ghaoui, Feron & Balakrishnan, *Linear
Matrix Inequalities in System and Control Theory*, SIAM 1994, section 2.2.3):
quasi-convex, not one convex program. It is solved by Dinkelbach's method
(the parametric method for generalised fractional programs; Crouzeix, Ferland
& Schaible, JOTA 47, 1985): from a bound beta_k whose scalings are known,
one semidefinite program

    minimise t  over (D, G, t)  such that  A(D, G) - beta_k^2 D <= t D_k,
                                            D >= eps I,  trace D = n,  t >= -1

(D_k the scalings of beta_k, as the metric of the step: Dinkelbach's own
normalisation) gives scalings with t < 0 unless beta_k is already the optimum; the
generalised eigenvalue of their inequality is the next, smaller, bound
beta_{k+1}, certified for those scalings whatever the solver's accuracy. The
steps converge to the D/G bound in a few iterations (each bound is exact for
its scalings), with none of a bisection's infeasible trials, and may stop as
soon as the bound is below a target (a value that the caller knows cannot
matter).

The program is handed to Clarabel directly: the scalings are expanded on a
real basis of the Hermitian blocks, the Hermitian inequalities embedded as
real symmetric ones (``[[Re X, -Im X], [Im X, Re X]] >= 0``). Going through
cvxpy instead costs ten times the solve itself at each frequency.
"""

from __future__ import annotations

import numpy as np
import scipy.linalg
import scipy.sparse

from .blocks import Structure

__all__ = ["DGProgram", "certified_beta", "descent"]


def certified_beta(m: np.ndarray, d: np.ndarray, g: np.ndarray) -> float:
    """The smallest beta for which given D > 0 and G satisfy the D/G inequality at M."""
    mh = m.conj().T
    h = mh @ d @ m + 1j * (g @ m - mh @ g)
    h = 0.5 * (h + h.conj().T)
    dd = 0.5 * (d + d.conj().T)
    try:
        lam = scipy.linalg.eigh(h, dd, eigvals_only=True)
    except (np.linalg.LinAlgError, ValueError):
        return np.inf
    return float(np.sqrt(max(lam[-1], 0.0)))


def _hermitian_basis(k: int, part: str = "all") -> list[np.ndarray]:
    """A real basis of the k x k Hermitian matrices (k^2 elements); ``part="symmetric"``: of the real
    symmetric ones, ``"antisymmetric"``: of j times the real antisymmetric ones (the two span the rest)."""
    if part != "all":
        out = []
        for a in range(k):
            for b in range(a if part == "symmetric" else a + 1, k):
                e = np.zeros((k, k), complex)
                if part == "symmetric":
                    e[a, b] = e[b, a] = 1.0
                else:
                    e[a, b], e[b, a] = 1j, -1j
                out.append(e)
        return out
    out = []
    for a in range(k):
        e = np.zeros((k, k), complex)
        e[a, a] = 1.0
        out.append(e)
    for a in range(k):
        for b in range(a + 1, k):
            e = np.zeros((k, k), complex)
            e[a, b] = e[b, a] = 1.0
            out.append(e)
            e = np.zeros((k, k), complex)
            e[a, b], e[b, a] = 1j, -1j
            out.append(e)
    return out


def _svec_index(n: int):
    """Rows, columns and weights of Clarabel's svec (upper triangle by columns, off-diagonals x sqrt 2)."""
    pairs = [(i, j) for j in range(n) for i in range(j + 1)]
    rows, cols = (np.array(x, dtype=int) for x in zip(*pairs))
    w = np.where(rows == cols, 1.0, np.sqrt(2.0))
    return rows, cols, w


def _metric(d: np.ndarray) -> np.ndarray | None:
    """The scalings of the last bound, trace n, as the metric of the next step (None where not definite)."""
    d = 0.5 * (d + d.conj().T)
    w = np.linalg.eigvalsh(d)
    if not np.all(np.isfinite(w)) or w[0] <= 1e-9 * w[-1]:
        return None
    return d * (d.shape[0] / np.real(np.trace(d)))


def _embed(x: np.ndarray) -> np.ndarray:
    """Real symmetric embedding of Hermitian matrices (..., n, n) -> (..., 2n, 2n)."""
    re, im = x.real, x.imag
    return np.concatenate([np.concatenate([re, -im], axis=-1), np.concatenate([im, re], axis=-1)], axis=-2)


class DGProgram:
    """The Dinkelbach step of the D/G bound for one block structure (padded, square blocks).

    With ``real=True`` the program is that of a real M (the frequencies 0 and
    infinity of a real system): there the best scalings can be taken with D
    real symmetric and G = j K, K real antisymmetric (the conjugate of a
    solution is a solution, and the LMI is convex: their mean is one too), so
    the inequality is a real symmetric one of side n instead of its
    embedding of side 2n, with half the unknowns.
    """

    _cache: dict = {}

    @classmethod
    def of(cls, struct: Structure, real: bool = False) -> DGProgram:
        """The program of a structure (kept: its basis is built once)."""
        if (struct, real) not in cls._cache:
            if len(cls._cache) > 32:
                cls._cache.clear()
            cls._cache[struct, real] = cls(struct, real=real)
        return cls._cache[struct, real]

    def __init__(self, struct: Structure, eps: float = 1e-6, real: bool = False):
        n = struct.size
        self.n, self.eps, self.real = n, eps, real
        d_basis, g_basis, d_blocks = [], [], []
        for b, sl in zip(struct.blocks, struct.slices()):
            k = sl.stop - sl.start
            first = len(d_basis)
            if b.kind == "full":
                e = np.zeros((n, n), complex)
                e[sl, sl] = np.eye(k)
                d_basis.append(e)
            else:
                for small in _hermitian_basis(k, "symmetric" if real else "all"):
                    e = np.zeros((n, n), complex)
                    e[sl, sl] = small
                    d_basis.append(e)
                    if b.kind == "real" and not real:
                        g_basis.append(e.copy())
                if b.kind == "real" and real:
                    for small in _hermitian_basis(k, "antisymmetric"):
                        e = np.zeros((n, n), complex)
                        e[sl, sl] = small
                        g_basis.append(e)
            d_blocks.append((sl, first, len(d_basis), b.kind == "full"))
        self.d_basis = np.array(d_basis)
        self.g_basis = np.array(g_basis) if g_basis else np.zeros((0, n, n), complex)
        self.d_blocks = d_blocks
        self.nd, self.ng = len(d_basis), len(g_basis)
        self._big = _svec_index(n if real else 2 * n)

    def scalings(self, x: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        d = np.tensordot(x[:self.nd], self.d_basis, axes=1)
        g = np.tensordot(x[self.nd:self.nd + self.ng], self.g_basis, axes=1) if self.ng else np.zeros_like(d)
        return d, g

    def step(self, m: np.ndarray, beta: float, metric: np.ndarray | None = None):
        """Scalings (D, G) minimising the largest eigenvalue of ``A(D, G) - beta^2 D`` (trace D = n); None
        where the solver fails."""
        import clarabel

        n, nd, ng = self.n, self.nd, self.ng
        mh = m.conj().T
        h_d = mh @ self.d_basis @ m - beta * beta * self.d_basis
        if ng:
            gm = self.g_basis @ m
            h_g = 1j * (gm - np.conj(np.swapaxes(gm, 1, 2)))
            h = np.concatenate([h_d, h_g])
        else:
            h = h_d
        rows, cols, w = self._big
        embed = (lambda x: np.real(x)) if self.real else _embed
        big = embed(h)[:, rows, cols] * w                      # (variables, svec length)
        metric = np.eye(n, dtype=complex) if metric is None else metric
        eye = embed(metric[None].astype(complex))[0][rows, cols] * w
        # s = b - A z in the cone: svec(t I - H(x)) >= 0
        blocks_a = [np.column_stack([big.T, -eye])]
        blocks_b = [np.zeros(big.shape[1])]
        cones = [clarabel.PSDTriangleConeT(n if self.real else 2 * n)]
        # trace D = n
        tr = np.zeros(nd + ng + 1)
        tr[:nd] = np.real(np.trace(self.d_basis, axis1=1, axis2=2))
        zero_a, zero_b = [tr], [float(n)]
        # t >= -1: the problem is homogeneous, G may grow without bound where mu is 0
        row = np.zeros(nd + ng + 1)
        row[-1] = -1.0
        blocks_a.append(row[None, :])
        blocks_b.append(np.array([1.0]))
        cones.append(clarabel.NonnegativeConeT(1))
        # D >= eps I, block by block
        for sl, lo, hi, full in self.d_blocks:
            k = sl.stop - sl.start
            if full:
                row = np.zeros(nd + ng + 1)
                row[lo] = -1.0
                blocks_a.append(row[None, :])
                blocks_b.append(np.array([-self.eps]))
                cones.append(clarabel.NonnegativeConeT(1))
                continue
            side = k if self.real else 2 * k
            r2, c2, w2 = _svec_index(side)
            sub = embed(self.d_basis[lo:hi][:, sl, sl])[:, r2, c2] * w2
            a = np.zeros((sub.shape[1], nd + ng + 1))
            a[:, lo:hi] = -sub.T
            blocks_a.append(a)
            blocks_b.append(-self.eps * (embed(np.eye(k)[None].astype(complex))[0][r2, c2] * w2))
            cones.append(clarabel.PSDTriangleConeT(side))
        a_all = np.vstack(zero_a + blocks_a)
        b_all = np.concatenate([zero_b] + blocks_b)
        cones = [clarabel.ZeroConeT(1)] + cones
        q = np.zeros(nd + ng + 1)
        q[-1] = 1.0
        p = scipy.sparse.csc_matrix((nd + ng + 1, nd + ng + 1))
        settings = clarabel.DefaultSettings()
        settings.verbose = False
        try:
            sol = clarabel.DefaultSolver(p, q, scipy.sparse.csc_matrix(a_all), b_all, cones, settings).solve()
        except Exception:  # noqa: BLE001 - a failure of the solver leaves the bound where it is
            return None
        x = np.asarray(sol.x, float)
        if x.size != nd + ng + 1 or not np.all(np.isfinite(x)):
            return None      # whatever the status, finite scalings are certified by the caller
        d, g = self.scalings(x)
        d, g = 0.5 * (d + d.conj().T), 0.5 * (g + g.conj().T)
        if np.linalg.eigvalsh(d)[0] <= 0:
            return None
        return d, g

    def bound(self, m: np.ndarray, beta: float, d: np.ndarray, g: np.ndarray, rtol: float = 1e-4,
              target: float = 0.0, floor: float = 1e-8, steps: int = 30):
        """Dinkelbach's iteration from the certified bound ``beta`` of (d, g): the smallest bound found and
        its scalings. Stops when a step gains less than ``rtol`` (relative), or below ``target``."""
        for _ in range(steps):
            if beta <= target or beta < floor:
                break
            # Dinkelbach's step; where the solver stalls (far from the optimum, the scalings of the step
            # are badly conditioned) a step at a smaller trial value still gives scalings to certify
            for trial in (beta, 0.5 * beta, 0.05 * beta):
                metric = _metric(d)
                sol = self.step(m, trial, metric.real if self.real and metric is not None else metric)
                new = certified_beta(m, *sol) if sol is not None else np.inf
                if new < beta * (1 - rtol):
                    break
            if new < beta:
                gain = 1.0 - new / beta
                beta, (d, g) = new, sol
                if gain < rtol:
                    break
            else:
                break
        return beta, d, g


def descent(m: np.ndarray, struct: Structure, target: float = 0.0, start=None, iters: int = 200):
    """Scalings of a D/G bound by a quasi-Newton descent, for structures too large for the program.

    Minimises the largest generalised eigenvalue lambda of ``(A(D, G), D)``
    over ``D_i = L_i L_i^H`` and Hermitian ``G_i`` (L-BFGS): with v its
    eigenvector (``v^H D v = 1``) and ``u = M v``, ``d lambda = tr(dD (u u^H -
    lambda v v^H)) + tr(dG j (u v^H - v u^H))`` (the derivative of a simple
    generalised eigenvalue). lambda is not smooth where it is multiple, so
    the descent may stop short of the optimum: the bound is certified for the
    scalings it ends at (:func:`certified_beta`), never claimed optimal. It
    stops as soon as the bound is below ``target`` (the caller's question is
    then answered) and starts from the scalings ``start = (D, G)`` if given
    (those of a neighbouring frequency). Returns (beta, D, G).
    """
    import scipy.optimize

    n = m.shape[0]
    mh = m.conj().T
    pieces, off = [], 0
    for b, sl in zip(struct.blocks, struct.slices()):
        k = sl.stop - sl.start
        if b.kind == "full":
            pieces.append(("full", sl, off, 0))
            off += 1
        else:
            pieces.append(("d", sl, off, k))
            off += 2 * k * k
            if b.kind == "real":
                pieces.append(("g", sl, off, k))
                off += 2 * k * k
    x0 = np.zeros(off)
    for kind, sl, o, k in pieces:
        if start is None:
            if kind == "full":
                x0[o] = 1.0
            elif kind == "d":
                x0[o:o + k * k] = np.eye(k).ravel()
            continue
        d0, g0 = start
        if kind == "full":
            x0[o] = np.sqrt(max(np.real(d0[sl, sl][0, 0]), 1e-12))
        elif kind == "d":
            blk = 0.5 * (d0[sl, sl] + d0[sl, sl].conj().T)
            try:
                ell = np.linalg.cholesky(blk)
            except np.linalg.LinAlgError:
                ell = np.eye(k)
            x0[o:o + k * k], x0[o + k * k:o + 2 * k * k] = ell.real.ravel(), ell.imag.ravel()
        else:
            x0[o:o + k * k], x0[o + k * k:o + 2 * k * k] = g0[sl, sl].real.ravel(), g0[sl, sl].imag.ravel()

    def unpack(x):
        d = np.zeros((n, n), complex)
        g = np.zeros((n, n), complex)
        ls = {}
        for kind, sl, o, k in pieces:
            if kind == "full":
                d[sl, sl] = x[o] ** 2 * np.eye(sl.stop - sl.start)
            elif kind == "d":
                ell = (x[o:o + k * k] + 1j * x[o + k * k:o + 2 * k * k]).reshape(k, k)
                ls[sl.start] = ell
                d[sl, sl] = ell @ ell.conj().T + 1e-12 * np.eye(k)
            else:
                p = (x[o:o + k * k] + 1j * x[o + k * k:o + 2 * k * k]).reshape(k, k)
                g[sl, sl] = 0.5 * (p + p.conj().T)
        return d, g, ls

    best = [np.inf, None]

    class _Done(Exception):
        pass

    def fun(x, sharp):
        d, g, ls = unpack(x)
        h = mh @ d @ m + 1j * (g @ m - mh @ g)
        h = 0.5 * (h + h.conj().T)
        try:
            lam, vec = scipy.linalg.eigh(h, d)
        except (np.linalg.LinAlgError, ValueError):
            return np.inf, np.zeros_like(x)
        top = float(lam[-1])
        if top < best[0]:
            best[0], best[1] = top, x.copy()
            if top < target * target:
                raise _Done
        # a smooth majorant of the largest eigenvalue (log-sum-exp, sharpness relative to it)
        tau = sharp / max(abs(top), 1e-300)
        p = np.exp(tau * (lam - top))
        value = top + np.log(np.sum(p)) / tau
        p /= np.sum(p)
        keep = p > 1e-12
        v, lam, p = vec[:, keep], lam[keep], p[keep]
        u = m @ v
        w = (u * p) @ u.conj().T - (v * (p * lam)) @ v.conj().T
        z = 1j * ((u * p) @ v.conj().T - (v * p) @ u.conj().T)
        grad = np.zeros_like(x)
        for kind, sl, o, k in pieces:
            if kind == "full":
                grad[o] = 2 * x[o] * np.real(np.trace(w[sl, sl]))
            elif kind == "d":
                c = 2 * w[sl, sl] @ ls[sl.start]
                grad[o:o + k * k] = c.real.ravel()
                grad[o + k * k:o + 2 * k * k] = c.imag.ravel()
            else:
                c = z[sl, sl]
                grad[o:o + k * k] = c.real.ravel()
                grad[o + k * k:o + 2 * k * k] = c.imag.ravel()
        return value, grad

    x = x0
    try:
        for sharp in SHARPNESS:
            res = scipy.optimize.minimize(fun, x, args=(sharp,), jac=True, method="L-BFGS-B",
                                          options={"maxiter": iters})
            x = res.x
    except _Done:
        pass
    if best[1] is None:
        return np.inf, np.eye(n, dtype=complex), np.zeros((n, n), complex)
    d, g, _ = unpack(best[1])
    d, g = 0.5 * (d + d.conj().T), 0.5 * (g + g.conj().T)
    return certified_beta(m, d, g), d, g


#: The continuation of :func:`descent`'s smoothing: log-sum-exp of the eigenvalues with these sharpnesses
#: (relative to the largest eigenvalue), each step starting where the smoother one stopped.
SHARPNESS = (30.0, 300.0, 3000.0)

"""Linear fractional transformations: matrices that depend rationally on named real parameters.

An :class:`Lft` is the upper LFT

    F(Delta) = D + C Delta (1 - A Delta)^-1 B,   Delta = diag(d_k 1_{r_k})

of a constant matrix ``[[A, B], [C, D]]`` and a block-diagonal ``Delta``
made of named scalar blocks, each repeated ``r_k`` times (its repetition
count). The integrator ``1/s`` is one more block (named :data:`INTEGRATOR`),
so that one class holds uncertain matrices and uncertain state-space models
alike: with ``Delta = diag(1/s 1_n, d_k 1_{r_k})`` the LFT is a state-space
model whose realisation depends on the ``d_k``.

Sums, products, inverses, transposes and concatenations of LFTs are LFTs
(Zhou, Doyle & Glover, *Robust and Optimal Control*, 1996, ch. 10); the
repetition counts add up, and :meth:`Lft.reduced` removes what the structure
makes redundant by structured (block-diagonal) Kalman reductions:
the smallest structured subspace that contains the range of B and is
invariant under A, then the same for the transpose (Beck & Doyle, "A
necessary and sufficient minimality condition for uncertain systems", IEEE
TAC 44(10), 1999). Both are exact: the reduced LFT is the same function of
the ``d_k``.

Blocks are kept contiguous and in a canonical order: the integrator first,
then the parameters in the order they were first combined (see
:func:`block_order`).
"""

from __future__ import annotations

from collections.abc import Iterable, Sequence

import numpy as np

__all__ = ["INTEGRATOR", "Lft", "constant", "parameter", "integrator", "hstack", "vstack", "block_diag",
           "combination", "feedback", "schur_complement"]

#: Name of the block of integrators 1/s.
INTEGRATOR = "1/s"


class Lft:
    """F(Delta) = D + C Delta (1 - A Delta)^-1 B over named repeated scalar blocks.

    Parameters
    ----------
    a, b, c, d : array_like
        Shapes (r, r), (r, q), (p, r), (p, q) with r the sum of the block sizes.
    blocks : sequence of (str, int)
        The blocks of Delta in order, each name once.

    Examples
    --------
    >>> m = parameter("m", nominal=100.0, scale=10.0)   # m = 100 + 10 d
    >>> twice = m + m
    >>> twice.blocks
    (('m', 2),)
    >>> float(twice.reduced().evaluate({"m": 0.5})[0, 0]), twice.reduced().blocks
    (210.0, (('m', 1),))
    """

    __slots__ = ("a", "b", "c", "d", "blocks")
    __array_ufunc__ = None  # ndarray @ Lft and ndarray + Lft defer to the Lft's reflected operators

    def __init__(self, a, b, c, d, blocks: Sequence[tuple[str, int]] = ()):
        self.d = np.atleast_2d(_array(d))
        p, q = self.d.shape
        r = sum(n for _, n in blocks)
        self.a = _array(a).reshape(r, r)
        self.b = _array(b).reshape(r, q)
        self.c = _array(c).reshape(p, r)
        self.blocks = tuple((str(k), int(n)) for k, n in blocks if n)
        names = [k for k, _ in self.blocks]
        if len(set(names)) != len(names):
            raise ValueError(f"each block must appear once; got {names}")

    # ------------------------------------------------------------------ basics

    @property
    def shape(self) -> tuple[int, int]:
        return self.d.shape

    @property
    def order(self) -> int:
        """Size of Delta (the sum of the repetition counts)."""
        return self.a.shape[0]

    @property
    def names(self) -> tuple[str, ...]:
        return tuple(k for k, _ in self.blocks)

    def count(self, name: str) -> int:
        """Repetition count of block ``name`` (0 when absent)."""
        return dict(self.blocks).get(name, 0)

    def slices(self) -> dict[str, slice]:
        """Where each block's channels are in A's rows and columns."""
        out, start = {}, 0
        for name, n in self.blocks:
            out[name] = slice(start, start + n)
            start += n
        return out

    @property
    def is_constant(self) -> bool:
        return self.order == 0

    def __repr__(self) -> str:
        blocks = ", ".join(f"{k} x{n}" for k, n in self.blocks) or "none"
        return f"<Lft {self.shape[0]}x{self.shape[1]}, blocks: {blocks}>"

    # ------------------------------------------------------------------ algebra

    def __neg__(self) -> Lft:
        return Lft(self.a, self.b, -self.c, -self.d, self.blocks)

    def __add__(self, other) -> Lft:
        other = _as_lft(other, self.shape)
        if other.shape != self.shape:
            raise ValueError(f"cannot add LFTs of shapes {self.shape} and {other.shape}")
        return _merge(_diag(self.a, other.a), np.vstack([self.b, other.b]), np.hstack([self.c, other.c]),
                      self.d + other.d, self.blocks, other.blocks)

    __radd__ = __add__

    def __sub__(self, other) -> Lft:
        return self + (-_as_lft(other, self.shape))

    def __rsub__(self, other) -> Lft:
        return (-self) + other

    def __matmul__(self, other) -> Lft:
        if not isinstance(other, Lft):
            k = np.atleast_2d(np.asarray(other, dtype=float))
            return Lft(self.a, self.b @ k, self.c, self.d @ k, self.blocks)
        if self.shape[1] != other.shape[0]:
            raise ValueError(f"cannot multiply LFTs of shapes {self.shape} and {other.shape}")
        # series connection u -> other -> self
        a = np.block([[self.a, self.b @ other.c], [np.zeros((other.order, self.order)), other.a]])
        b = np.vstack([self.b @ other.d, other.b])
        c = np.hstack([self.c, self.d @ other.c])
        return _merge(a, b, c, self.d @ other.d, self.blocks, other.blocks)

    def __rmatmul__(self, other) -> Lft:
        k = np.atleast_2d(np.asarray(other, dtype=float))
        return Lft(self.a, self.b, k @ self.c, k @ self.d, self.blocks)

    def __mul__(self, scalar) -> Lft:
        if isinstance(scalar, Lft):
            raise TypeError("use @ for products of LFTs (and kron_identity for a scalar LFT times a matrix)")
        s = float(scalar)
        return Lft(self.a, self.b, s * self.c, s * self.d, self.blocks)

    __rmul__ = __mul__

    @property
    def T(self) -> Lft:
        """The transpose (Delta is diagonal, so F(Delta)^T = F_u(M^T, Delta))."""
        return Lft(self.a.T, self.c.T, self.b.T, self.d.T, self.blocks)

    def inv(self) -> Lft:
        """The inverse; needs the nominal value D to be invertible."""
        if self.shape[0] != self.shape[1]:
            raise ValueError(f"only square LFTs have an inverse; got shape {self.shape}")
        di = np.linalg.inv(self.d)
        return Lft(self.a - self.b @ di @ self.c, self.b @ di, -di @ self.c, di, self.blocks)

    def __getitem__(self, key) -> Lft:
        rows, cols = key
        rows = np.arange(self.shape[0])[rows]
        cols = np.arange(self.shape[1])[cols]
        rows, cols = np.atleast_1d(rows), np.atleast_1d(cols)
        return Lft(self.a, self.b[:, cols], self.c[rows, :], self.d[np.ix_(rows, cols)], self.blocks)

    def kron_identity(self, n: int) -> Lft:
        """``kron(1_n, F)``: F repeated n times on the diagonal (its blocks repeated n times)."""
        eye = np.eye(n)
        a, b, c, d = (np.kron(eye, x) for x in (self.a, self.b, self.c, self.d))
        # the copies interleave the blocks: regroup each block's channels
        sl = self.slices()
        perm = np.concatenate([(np.arange(n)[:, None] * self.order + np.arange(sl[k].start, sl[k].stop)).ravel()
                               for k in self.names]) if self.order else np.zeros(0, int)
        blocks = [(k, m * n) for k, m in self.blocks]
        return Lft(a[np.ix_(perm, perm)], b[perm], c[:, perm], d, blocks)

    # ------------------------------------------------------------------ closing

    def close(self, values: dict[str, object]) -> Lft:
        """Substitute values for some blocks: the LFT of the blocks left.

        ``values`` maps block names to scalars (normalised values, real or
        complex: the block is that scalar times the identity) or to square
        matrices of the block's size. Blocks not named stay.
        """
        sl = self.slices()
        fixed = [k for k in self.names if k in values]
        if not fixed:
            return self
        keep = [k for k in self.names if k not in values]
        i_f = _indices(sl, fixed)
        i_k = _indices(sl, keep)
        delta = _block_matrix([(values[k], self.count(k)) for k in fixed])
        a_ff = self.a[np.ix_(i_f, i_f)]
        # w_f = Delta_f z_f;  z_f = A_ff w_f + A_fk w_k + B_f u  ->  w_f = (1 - Delta_f A_ff)^-1 Delta_f (...)
        g = np.linalg.solve(np.eye(len(i_f)) - delta @ a_ff, delta)
        a_kf, a_fk = self.a[np.ix_(i_k, i_f)], self.a[np.ix_(i_f, i_k)]
        c_f = self.c[:, i_f]
        a = self.a[np.ix_(i_k, i_k)] + a_kf @ g @ a_fk
        b = self.b[i_k] + a_kf @ g @ self.b[i_f]
        c = self.c[:, i_k] + c_f @ g @ a_fk
        d = self.d + c_f @ g @ self.b[i_f]
        return Lft(a, b, c, d, [(k, self.count(k)) for k in keep])

    def evaluate(self, values: dict[str, object]) -> np.ndarray:
        """The matrix F(Delta) for values of every block."""
        missing = [k for k in self.names if k not in values]
        if missing:
            raise KeyError(f"no value for the blocks {missing}")
        return self.close(values).d

    def state_space(self) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
        """(A, B, C, D) of an LFT whose only block is the integrator."""
        others = [k for k in self.names if k != INTEGRATOR]
        if others:
            raise ValueError(f"close the parameter blocks first; still open: {others}")
        return self.a, self.b, self.c, self.d

    def with_block(self, name: str, n: int) -> Lft:
        """Close the first ``n`` outputs onto the first ``n`` inputs through a new block ``name``.

        With ``name = INTEGRATOR`` this turns the LFT of a realisation
        ``[[A, B], [C, D]](d)`` (first n rows and columns: the states) into the
        state-space model ``D + C (s - A)^-1 B``.
        """
        if name in self.names:
            raise ValueError(f"block {name!r} already present")
        s, r = slice(0, n), slice(n, None)
        a = np.block([[self.d[s, s], self.c[s, :]], [self.b[:, s], self.a]])
        b = np.vstack([self.d[s, r], self.b[:, r]])
        c = np.hstack([self.d[r, s], self.c[r, :]])
        return _canonical(a, b, c, self.d[r, r], [(name, n), *self.blocks])

    # ------------------------------------------------------------------ reduction

    def reduced(self, tol: float = 1e-10, keep: Sequence[str] = ()) -> Lft:
        """An equal LFT with fewer repetitions: structured controllability then observability.

        The blocks named in ``keep`` (full blocks, which no change of basis
        commutes with) are left as they are, as the integrator is.
        """
        keep = (INTEGRATOR, *keep)
        out = _reduce_reachable(_balanced(self, keep=keep), tol, keep)
        out = _reduce_reachable(_balanced(out.T, keep=keep), tol, keep).T
        return out


# ---------------------------------------------------------------------- constructors


def constant(matrix) -> Lft:
    """A matrix that depends on nothing."""
    d = np.atleast_2d(np.asarray(matrix, dtype=float))
    return Lft(np.zeros((0, 0)), np.zeros((0, d.shape[1])), np.zeros((d.shape[0], 0)), d)


def parameter(name: str, nominal: float, scale: float, pole: float = 0.0) -> Lft:
    """The scalar ``(nominal + scale d) / (1 + pole d)`` of the normalised block d (one repetition).

    ``pole = 0`` gives the affine map of a symmetric range; ``|pole| < 1`` the
    bilinear map of a range that is not centred on the nominal value.
    """
    return Lft([[-pole]], [[scale - nominal * pole]], [[1.0]], [[nominal]], [(name, 1)])


def integrator(n: int = 1) -> Lft:
    """``1/s`` times the n x n identity."""
    eye = np.eye(n)
    return Lft(np.zeros((n, n)), eye, eye, np.zeros((n, n)), [(INTEGRATOR, n)])


def _as_lft(x, shape) -> Lft:
    if isinstance(x, Lft):
        return x
    x = np.asarray(x, dtype=float)
    return constant(np.broadcast_to(x, shape) if x.ndim == 0 else x)


def hstack(items: Iterable) -> Lft:
    items = [x if isinstance(x, Lft) else constant(x) for x in items]
    out = items[0]
    for x in items[1:]:
        if x.shape[0] != out.shape[0]:
            raise ValueError(f"cannot stack shapes {out.shape} and {x.shape} side by side")
        out = _merge(_diag(out.a, x.a), _diag(out.b, x.b), np.hstack([out.c, x.c]), np.hstack([out.d, x.d]),
                     out.blocks, x.blocks)
    return out


def vstack(items: Iterable) -> Lft:
    return hstack([x.T if isinstance(x, Lft) else constant(x).T for x in items]).T


def block_diag(items: Iterable) -> Lft:
    items = [x if isinstance(x, Lft) else constant(x) for x in items]
    out = items[0]
    for x in items[1:]:
        out = _merge(_diag(out.a, x.a), _diag(out.b, x.b), _diag(out.c, x.c), _diag(out.d, x.d),
                     out.blocks, x.blocks)
    return out


def combination(base, terms: Iterable[tuple[Lft, np.ndarray]]) -> Lft:
    """``base + sum_k x_k E_k`` for scalar LFTs x_k and constant matrices E_k.

    Each term costs rank(E_k) repetitions of x_k's blocks (E_k = U V, then
    ``U kron(1, x_k) V``): the fewest a matrix affine in x_k allows.
    """
    out = constant(base)
    for x, e in terms:
        e = np.asarray(e, dtype=float)
        if x.is_constant:
            out = out + float(x.d[0, 0]) * e
            continue
        u, s, vt = np.linalg.svd(e)
        rank = int(np.sum(s > 1e-12 * max(s[0], 1e-300)))
        if rank == 0:
            continue
        out = out + (u[:, :rank] * s[:rank]) @ x.kron_identity(rank) @ vt[:rank]
    return out


def feedback(g: Lft, h: Lft, sign: float = -1.0) -> Lft:
    """The closed loop ``y = g (r + sign h y)``: ``(1 - sign g h)^-1 g``, each LFT once.

    Forming ``(1 - sign g h).inv() @ g`` would hold g's blocks twice (its
    states too, unobservable but still there); the loop is closed here on the
    channels directly, so the repetition counts are those of g plus those of h.
    """
    if g.shape[::-1] != h.shape:
        raise ValueError(f"feedback of shapes {g.shape} and {h.shape}: h must be {g.shape[1]}x{g.shape[0]}")
    s = float(sign)
    ag, bg, cg, dg = g.a, g.b, g.c, g.d
    ah, bh, ch, dh = h.a, h.b, h.c, h.d
    loop = np.eye(g.shape[1]) - s * dh @ dg
    if np.linalg.cond(loop) > 1e12:
        raise ValueError("the feedback loop is not well posed: 1 - sign D_h D_g is singular")
    e = np.linalg.inv(loop)
    cg_closed = cg + s * dg @ e @ dh @ cg
    a = np.block([[ag + s * bg @ e @ dh @ cg, s * bg @ e @ ch],
                  [bh @ cg_closed, ah + s * bh @ dg @ e @ ch]])
    b = np.vstack([bg @ e, bh @ dg @ e])
    c = np.hstack([cg_closed, s * dg @ e @ ch])
    return _merge(a, b, c, dg @ e, g.blocks, h.blocks)


def schur_complement(f: Lft, n: int) -> Lft:
    """``F11 - F12 F22^-1 F21`` of a square LFT whose last ``n`` rows and columns are F22, with F's blocks.

    The Schur complement is F with its last n outputs constrained to zero and
    the last n inputs eliminated, ``[y; 0] = F(Delta) [u; x]``: solving the
    second row for x through the nominal ``D22`` (which must be invertible)
    and substituting leaves Delta as it is, so the repetition counts are
    those of F, where the formula would hold F three times.
    """
    p, q = f.shape
    if p != q or not 0 < n < p:
        raise ValueError(f"schur_complement needs a square LFT larger than n = {n}; got shape {f.shape}")
    k = p - n
    d22 = f.d[k:, k:]
    if np.linalg.cond(d22) > 1e12:
        raise ValueError("schur_complement: the nominal F22 is singular")
    solve_c = np.linalg.solve(d22, f.c[k:])          # D22^-1 C2
    solve_d = np.linalg.solve(d22, f.d[k:, :k])      # D22^-1 D21
    b2, d12 = f.b[:, k:], f.d[:k, k:]
    return Lft(f.a - b2 @ solve_c, f.b[:, :k] - b2 @ solve_d, f.c[:k] - d12 @ solve_c,
               f.d[:k, :k] - d12 @ solve_d, f.blocks)


# ---------------------------------------------------------------------- internals


def _array(x) -> np.ndarray:
    """A float array, or a complex one where the entries are complex."""
    x = np.asarray(x)
    return x.astype(complex if np.iscomplexobj(x) else float)


def _block_matrix(parts) -> np.ndarray:
    """diag of (value, n): a scalar times 1_n, or an n x n matrix."""
    n = sum(k for _, k in parts)
    values = [np.asarray(v) for v, _ in parts]
    out = np.zeros((n, n), dtype=complex if any(np.iscomplexobj(v) for v in values) else float)
    i = 0
    for v, k in zip(values, (k for _, k in parts)):
        if v.ndim == 0:
            out[i:i + k, i:i + k] = v * np.eye(k)
        elif v.shape == (k, k):
            out[i:i + k, i:i + k] = v
        else:
            raise ValueError(f"a block of size {k} takes a scalar or a {k}x{k} matrix; got shape {v.shape}")
        i += k
    return out


def _diag(x: np.ndarray, y: np.ndarray) -> np.ndarray:
    out = np.zeros((x.shape[0] + y.shape[0], x.shape[1] + y.shape[1]), dtype=np.result_type(x, y))
    out[:x.shape[0], :x.shape[1]] = x
    out[x.shape[0]:, x.shape[1]:] = y
    return out


def _indices(sl: dict[str, slice], names) -> np.ndarray:
    if not names:
        return np.zeros(0, dtype=int)
    return np.concatenate([np.arange(sl[k].start, sl[k].stop) for k in names])


def block_order(segments: Sequence[tuple[str, int]]) -> list[str]:
    """The names of ``segments`` once each: the integrator first, then in order of first appearance."""
    names: list[str] = []
    for k, _ in segments:
        if k not in names:
            names.append(k)
    return sorted(names, key=lambda k: k != INTEGRATOR)


def _merge(a, b, c, d, first, second) -> Lft:
    """An LFT whose channels are those of ``first`` then ``second``: regroup same-named blocks."""
    return _canonical(a, b, c, d, [*first, *second])


def _canonical(a, b, c, d, segments) -> Lft:
    """Permute channel segments so that each name is one contiguous block, in canonical order."""
    starts, pos = [], 0
    for _, n in segments:
        starts.append(pos)
        pos += n
    names = block_order(segments)
    perm, blocks = [], []
    for k in names:
        idx = [np.arange(st, st + n) for (kk, n), st in zip(segments, starts) if kk == k]
        idx = np.concatenate(idx)
        perm.append(idx)
        blocks.append((k, len(idx)))
    perm = np.concatenate(perm) if perm else np.zeros(0, dtype=int)
    return Lft(a[np.ix_(perm, perm)], b[perm], c[:, perm], d, blocks)


def _balanced(f: Lft, sweeps: int = 3, keep: Sequence[str] = ()) -> Lft:
    """The same LFT with each Delta channel scaled so that its row and column have equal norms.

    Scaling channel i by x_i (w_i -> x_i w_i, z_i -> x_i z_i) commutes with
    Delta, which is scalar on each block; balanced channels make the rank
    decisions of the reductions independent of the units of each parameter.
    """
    if f.is_constant:
        return f
    a, b, c = f.a.copy(), f.b.copy(), f.c.copy()
    sl = f.slices()
    fixed = _indices(sl, [k for k in f.names if k in keep and k != INTEGRATOR])
    for _ in range(sweeps):
        rows = np.sqrt(np.sum(np.abs(a) ** 2, axis=1) + np.sum(np.abs(b) ** 2, axis=1))
        cols = np.sqrt(np.sum(np.abs(a) ** 2, axis=0) + np.sum(np.abs(c) ** 2, axis=0))
        x = np.where((rows > 0) & (cols > 0), np.sqrt(cols / np.where(rows > 0, rows, 1.0)), 1.0)
        x = 2.0 ** np.round(np.log2(x))   # powers of 2: no rounding error
        x[fixed] = 1.0                       # a full block takes no channel scaling
        a = a * x[:, None] / x[None, :]
        b = b * x[:, None]
        c = c / x[None, :]
    return Lft(a, b, c, f.d, f.blocks)


def _orth(x: np.ndarray, tol: float) -> np.ndarray:
    if x.size == 0:
        return np.zeros((x.shape[0], 0), dtype=x.dtype)
    u, s, _ = np.linalg.svd(x, full_matrices=False)
    return u[:, s > tol]


def _reduce_reachable(f: Lft, tol: float, keep: Sequence[str] = (INTEGRATOR,)) -> Lft:
    """Restrict to the smallest block-structured subspace containing range(B) and invariant under A."""
    if f.is_constant:
        return f
    sl = f.slices()
    scale = max(np.abs(np.hstack([f.a, f.b])).max(initial=0.0), 1.0)
    cut = tol * scale
    bases = {k: (np.eye(n) if k in keep else _orth(f.b[sl[k]], cut)) for k, n in f.blocks}
    while True:
        t = _block_basis(f, bases)
        image = f.a @ t
        grown = False
        for k in f.names:
            if k in keep:
                continue
            q = _orth(np.hstack([bases[k], image[sl[k]]]), cut)
            if q.shape[1] > bases[k].shape[1]:
                grown = True
            bases[k] = q
        if not grown:
            break
    t = _block_basis(f, bases)
    blocks = [(k, bases[k].shape[1]) for k in f.names]
    return Lft(t.conj().T @ f.a @ t, t.conj().T @ f.b, f.c @ t, f.d, blocks)


def _block_basis(f: Lft, bases: dict[str, np.ndarray]) -> np.ndarray:
    sl = f.slices()
    cols = sum(q.shape[1] for q in bases.values())
    t = np.zeros((f.order, cols), dtype=np.result_type(*bases.values()) if bases else float)
    j = 0
    for k in f.names:
        q = bases[k]
        t[sl[k], j:j + q.shape[1]] = q
        j += q.shape[1]
    return t

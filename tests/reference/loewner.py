"""The fewest repetitions an exact LFT can give one parameter: the rank of a Loewner matrix.

An LFT in which the normalised parameter d is repeated r times is, at fixed
values of everything else, ``F(d) = D + C d (1 - A d)^-1 B`` with A r x r:
a rational matrix of McMillan degree at most r in d (the degree is invariant
under d -> 1/d, which turns it into ``D + C (x - A)^-1 B``). The degree of a
rational matrix F is the rank of its block Loewner matrix

    L_ij = (F(mu_i) - F(lambda_j)) / (mu_i - lambda_j)

on enough distinct points (Mayo & Antoulas, "A framework for the solution of
the generalized realization problem", Linear Algebra Appl. 425, 2007). The
values F(d) come from the batched numpy builder (satdyn.batch), not from the
LFT, so that the bound is independent of how the LFT is built.
"""

from __future__ import annotations

import numpy as np


def loewner_singular_values(f, n_points: int = 48, lo: float = -0.95, hi: float = 0.95) -> np.ndarray:
    """Singular values of the block Loewner matrix of ``f`` (d -> (n_points, p, q) array).

    ``f`` takes an array of points and returns the matrices at those points.
    The points are Chebyshev points of [lo, hi], split alternately between the
    left (mu) and right (lambda) sets.
    """
    x = (lo + hi) / 2 + (hi - lo) / 2 * np.cos(np.pi * (np.arange(n_points) + 0.5) / n_points)
    values = np.asarray(f(x))
    # equilibrate rows and columns (the degree does not change): entries of very different
    # sizes (a 1e-3 kg m^2 gimbal beside a 5 kg m^2 platform) would sink below the rounding
    rows = np.sqrt(np.mean(np.abs(values) ** 2, axis=(0, 2)))
    cols = np.sqrt(np.mean(np.abs(values) ** 2, axis=(0, 1)))
    rows[rows == 0] = 1.0
    cols[cols == 0] = 1.0
    values = values / rows[:, None] / cols[None, :]
    mu, lam = x[0::2], x[1::2]
    fm, fl = values[0::2], values[1::2]
    blocks = (fm[:, None] - fl[None, :]) / (mu[:, None] - lam[None, :])[..., None, None]
    n_mu, n_lam, p, q = blocks.shape
    loewner = blocks.transpose(0, 2, 1, 3).reshape(n_mu * p, n_lam * q)
    return np.linalg.svd(loewner, compute_uv=False)


def loewner_rank(f, n_points: int = 48, gap: float = 2.5, **kw) -> int:
    """The McMillan degree of ``f`` in its scalar argument: the Loewner rank (see the module).

    The values of a rational matrix are exact to rounding, so its Loewner
    singular values drop from the last genuine one (as small as 1e-10 of the
    largest here: a pole far from the sample points is weak) to a rounding
    floor (1e-14 to 1e-10), which decays slowly. The rank is cut at the last
    drop of more than ``gap`` decades between consecutive values, not counting
    drops to exact zeros (below 1e-15 of the largest) after the first. The
    caller checks that the cut is clear (:func:`loewner_gap`).
    """
    s = loewner_singular_values(f, n_points, **kw)
    return _cut(s, gap)


def _cut(s: np.ndarray, gap: float) -> int:
    if not s.size or s[0] == 0:
        return 0
    s = np.maximum(s / s[0], 1e-16)
    drops = np.log10(s[:-1]) - np.log10(s[1:])
    cuts = [i + 1 for i in np.flatnonzero(drops > gap)]
    inner = [i for i in cuts if s[i] > 1e-15]
    if inner:
        return inner[-1]
    return cuts[0] if cuts else s.size


def parameter_bound(um, name: str, quantity, others=None, n_points: int = 48) -> int:
    """The Loewner-rank bound of parameter ``name`` in a quantity of an UncertainModel's batch.

    ``quantity`` maps a ModelBatch to an array (n, p, q): e.g. the inertia at G,
    or the inverse model's response at one complex frequency. The other
    parameters stay at the normalised values ``others`` (default nominal).
    """
    k = um.names.index(name)
    base = np.zeros(len(um.names)) if others is None else np.asarray(others, dtype=float)

    def f(d):
        norm = np.tile(base, (len(d), 1))
        norm[:, k] = d
        return quantity(um.batch(um.denormalise(norm)))

    return loewner_rank(f, n_points)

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
    values = values / np.abs(values).max()
    mu, lam = x[0::2], x[1::2]
    fm, fl = values[0::2], values[1::2]
    blocks = (fm[:, None] - fl[None, :]) / (mu[:, None] - lam[None, :])[..., None, None]
    n_mu, n_lam, p, q = blocks.shape
    loewner = blocks.transpose(0, 2, 1, 3).reshape(n_mu * p, n_lam * q)
    return np.linalg.svd(loewner, compute_uv=False)


def loewner_rank(f, n_points: int = 48, rtol: float = 1e-8, **kw) -> int:
    """The McMillan degree of ``f`` in its scalar argument: the Loewner rank (see the module)."""
    s = loewner_singular_values(f, n_points, **kw)
    return int(np.sum(s > rtol * s[0])) if s.size and s[0] > 0 else 0


def parameter_bound(um, name: str, quantity, others=None, n_points: int = 48, rtol: float = 1e-8) -> int:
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

    return loewner_rank(f, n_points, rtol)

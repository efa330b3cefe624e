"""The Loewner-rank bound on functions whose McMillan degree is known in closed form."""

import numpy as np
import pytest
from reference.loewner import loewner_rank


def _matrix_function(poles, ranks, poly_ranks, seed=0, size=4):
    """sum_k R_k / (d - p_k) + sum_j d^(j+1) P_j, R_k of rank ranks[k], P_j of rank poly_ranks[j]."""
    rng = np.random.default_rng(seed)

    def low_rank(r):
        return rng.normal(size=(size, r)) @ rng.normal(size=(r, size))

    residues = [low_rank(r) for r in ranks]
    coefficients = [low_rank(r) for r in poly_ranks]
    constant = rng.normal(size=(size, size))

    def f(d):
        d = np.asarray(d)[:, None, None]
        out = constant + sum(r / (d - p) for r, p in zip(residues, poles))
        return out + sum(c * d ** (j + 1) for j, c in enumerate(coefficients))

    # degree: the residues' ranks, plus for the polynomial part the rank of its block Hankel matrix
    hankel = np.block([[coefficients[i + j] if i + j < len(coefficients) else np.zeros((size, size))
                        for j in range(len(coefficients))] for i in range(len(coefficients))]) if coefficients else None
    degree = sum(ranks) + (np.linalg.matrix_rank(hankel) if hankel is not None else 0)
    return f, degree


@pytest.mark.parametrize(("poles", "ranks", "poly_ranks"), [
    ([], [], [2]),                  # affine with a rank-2 coefficient: 2
    ([3.0], [1], []),               # one pole of rank 1: 1
    ([-18.0], [2], [3]),            # a far pole (weak on [-1, 1]) and a rank-3 slope: 5
    ([2.5, -4.0], [2, 1], [1, 1]),  # two poles, a quadratic part
])
def test_loewner_rank_is_the_mcmillan_degree(poles, ranks, poly_ranks):
    f, degree = _matrix_function(poles, ranks, poly_ranks)
    assert loewner_rank(f) == degree


def test_a_pair_of_complex_poles():
    """f + conj(f) with residues R1 at p and R2 at conj(p): R1 + R2 (rank 2) at each pole, degree 4."""
    f, _ = _matrix_function([1.5 + 0.5j, 1.5 - 0.5j], [1, 1], [])
    assert loewner_rank(lambda d: (f(d) + f(d).conj()).real) == 4


def test_a_constant_has_degree_zero_and_a_weak_term_is_still_seen():
    assert loewner_rank(lambda d: np.ones((len(d), 2, 2))) == 0
    f, _ = _matrix_function([30.0], [1], [])
    assert loewner_rank(lambda d: 1e3 * np.eye(4) + f(d)) == 1

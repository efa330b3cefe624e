"""Bounds on the structured singular value against published values and closed forms."""

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from numpy.testing import assert_allclose

from satdyn.errors import ModelError
from satdyn.robust import mussv, structure, structured_singular_value


def _slicot_ab13md_example():
    """The data of SLICOT's AB13MD example program (AB13MD.dat)."""
    rows = [[-1 + 6j, 2 - 3j, 3 + 8j, 3 + 8j, -5 - 9j, -6 + 2j],
            [4 + 2j, -2 + 5j, -6 - 7j, -4 + 11j, 8 - 7j, 12 - 1j],
            [5 - 4j, -4 - 8j, 1 - 3j, -6 + 14j, 2 - 5j, 4 + 16j]]
    z = np.array(rows + rows)
    return z, [("real", 1), ("real", 1), ("full", 2), ("complex", 1), ("complex", 1)]


def check_perturbation(m, blocks, result):
    """Delta has the structure, the norm 1/lower, and makes I - M Delta singular."""
    delta = result.delta
    struct = structure(blocks)
    assert delta.shape == (m.shape[1], m.shape[0])
    r = c = 0
    norms = []
    for b in struct.blocks:
        blk = delta[r:r + b.rows, c:c + b.cols]
        if b.kind != "full":
            assert_allclose(blk, blk[0, 0] * np.eye(b.rows), atol=1e-12)
            if b.kind == "real":
                assert abs(blk[0, 0].imag) < 1e-12
        norms.append(np.linalg.norm(blk, 2))
        r, c = r + b.rows, c + b.cols
    assert max(norms) == pytest.approx(1.0 / result.lower, rel=1e-9)
    smin = np.linalg.svd(np.eye(m.shape[0]) - m @ delta, compute_uv=False)[-1]
    assert smin < 1e-8


def test_slicot_ab13md_example():
    z, blocks = _slicot_ab13md_example()
    r = structured_singular_value(z, blocks)
    assert_allclose(r.upper, 41.74753408, rtol=1e-8)   # AB13MD.res
    assert r.lower <= r.upper * (1 + 1e-9)
    assert r.lower > 0.99 * r.upper
    check_perturbation(z, blocks, r)


def test_skogestad_postlethwaite_example_8_5():
    m = np.array([[2.0, 2.0], [-1.0, -1.0]])
    full = mussv(m, [("full", 2)])
    assert_allclose(full.bounds, (3.162, 3.162), rtol=2e-4)
    diagonal = mussv(m, [[1, 1], [1, 1]])        # MATLAB's block list: two complex scalars
    assert_allclose(diagonal.bounds, (3.000, 3.000), rtol=2e-4)
    check_perturbation(m, [("complex", 1), ("complex", 1)], diagonal)


seeds = st.integers(min_value=0, max_value=2**31)


def _complex(rng, n):
    return rng.normal(size=(n, n)) + 1j * rng.normal(size=(n, n))


@settings(max_examples=3, deadline=None)
@given(seed=seeds)
def test_full_complex_block_is_the_largest_singular_value(seed):
    rng = np.random.default_rng(seed)
    m = _complex(rng, 3)[:, :2]                     # Delta 2 x 3
    r = mussv(m, [("full", (2, 3))])
    sv = np.linalg.svd(m, compute_uv=False)[0]
    assert_allclose([r.upper, r.lower], [sv, sv], rtol=1e-6)
    check_perturbation(m, [("full", (2, 3))], r)


@settings(max_examples=3, deadline=None)
@given(seed=seeds)
def test_repeated_complex_scalar_is_the_spectral_radius(seed):
    rng = np.random.default_rng(seed)
    m = _complex(rng, 4)
    r = mussv(m, [("complex", 4)])
    rho = np.max(np.abs(np.linalg.eigvals(m)))
    assert_allclose(r.lower, rho, rtol=1e-9)
    assert_allclose(r.upper, rho, rtol=2e-3)        # D-scaling is exact for one block
    check_perturbation(m, [("complex", 4)], r)


@settings(max_examples=3, deadline=None)
@given(seed=seeds)
def test_three_complex_scalars_upper_and_lower_bounds_meet(seed):
    rng = np.random.default_rng(seed)
    m = _complex(rng, 3)
    r = mussv(m, [("complex", 1)] * 3)              # 2S + F <= 3: the D bound is mu
    assert r.lower <= r.upper * (1 + 1e-9)
    assert_allclose(r.lower, r.upper, rtol=2e-3)


@settings(max_examples=3, deadline=None)
@given(seed=seeds)
def test_one_repeated_real_parameter_is_the_largest_real_eigenvalue(seed):
    rng = np.random.default_rng(seed)
    m = rng.normal(size=(4, 4))
    eig = np.linalg.eigvals(m)
    real = eig[np.abs(eig.imag) < 1e-12].real
    r = mussv(m, [("real", 4)])
    expected = np.max(np.abs(real)) if real.size else 0.0
    assert_allclose(r.lower, expected, rtol=1e-9)
    assert r.upper >= r.lower * (1 - 1e-9)
    if expected:
        check_perturbation(m, [("real", 4)], r)


def test_single_real_scalar():
    assert_allclose(mussv(np.array([[5.34]]), [("real", 1)]).bounds, (5.34, 5.34), rtol=1e-9)
    r = mussv(np.array([[6.78j]]), [("real", 1)])     # no real delta makes 1 - 6.78j delta vanish
    assert r.lower == 0.0 and r.upper < 1e-6


def _real_mu_by_scan(m, n_angles=20000):
    """mu for two real scalars by scanning the directions of (d1, d2): largest real eigenvalue."""
    best = 0.0
    for t in np.linspace(0, np.pi, n_angles):
        v = np.array([np.cos(t), np.sin(t)])
        v /= np.abs(v).max()
        lam = np.linalg.eigvals(np.diag(v) @ m)
        real = lam[np.abs(lam.imag) < 1e-9 + 1e-6 * np.abs(lam)]
        if real.size:
            best = max(best, np.abs(real).max())
    return best


def test_two_real_scalars_against_a_scan_of_directions():
    m = np.array([[1.0, 2.0], [-3.0, 0.5]]) + 1j * np.array([[0.0, 0.0], [0.0, 0.0]])
    r = mussv(m, [("real", 1), ("real", 1)])
    assert_allclose(r.lower, _real_mu_by_scan(m.real), rtol=1e-4)
    assert r.upper >= r.lower * (1 - 1e-9)
    check_perturbation(m, [("real", 1), ("real", 1)], r)


@settings(max_examples=3, deadline=None)
@given(seed=seeds)
def test_mixed_structures_give_ordered_bounds_and_a_verified_perturbation(seed):
    rng = np.random.default_rng(seed)
    blocks = [("real", 2), ("complex", 1), ("full", (2, 1))]
    m = rng.normal(size=(4, 5)) + 1j * rng.normal(size=(4, 5))
    r = mussv(m, blocks)
    assert r.lower <= r.upper * (1 + 1e-9)
    if r.lower > 0:
        check_perturbation(m, blocks, r)


def test_block_list_that_does_not_match_m_is_refused():
    with pytest.raises(ModelError, match=r"needs M of shape 3x3; got M of shape 2x2"):
        mussv(np.eye(2), [("real", 2), ("complex", 1)])
    with pytest.raises(ModelError, match=r"blocks\[1\]: unknown kind 'imaginary'"):
        mussv(np.eye(2), [("real", 1), ("imaginary", 1)])
    with pytest.raises(ModelError, match=r"blocks\[0\]: \[0 -1\] is no MATLAB block"):
        mussv(np.eye(2), [[0, -1]])

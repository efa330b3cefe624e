"""The LFT algebra against plain matrix arithmetic on the evaluated parameters."""

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from numpy.testing import assert_allclose

from satdyn.core import lft
from satdyn.core.lft import INTEGRATOR, Lft, combination, constant, hstack, integrator, parameter, vstack

deltas = st.floats(min_value=-1.0, max_value=1.0)
seeds = st.integers(min_value=0, max_value=2**31)


def _value(nominal, scale, pole, d):
    return (nominal + scale * d) / (1.0 + pole * d)


@settings(max_examples=60, deadline=None)
@given(seed=seeds, dx=deltas, dy=deltas)
def test_expression_equals_the_same_expression_on_numbers(seed, dx, dy):
    rng = np.random.default_rng(seed)
    m0, n0 = rng.normal(size=(3, 3)), rng.normal(size=(3, 2))
    x = parameter("x", 2.0, 0.7)
    y = parameter("y", -1.5, 0.4, pole=0.3)
    # (x 1 + M) ^-1 N y  +  M N,  then transposed and stacked
    f = (x.kron_identity(3) + m0).inv() @ n0 @ y.kron_identity(2) + m0 @ n0
    g = vstack([f, hstack([y, -x])]).T
    xv, yv = _value(2.0, 0.7, 0.0, dx), _value(-1.5, 0.4, 0.3, dy)
    ref_f = np.linalg.solve(xv * np.eye(3) + m0, n0) * yv + m0 @ n0
    ref_g = np.vstack([ref_f, [[yv, -xv]]]).T
    assert_allclose(g.evaluate({"x": dx, "y": dy}), ref_g, rtol=1e-9, atol=1e-9)
    assert_allclose(g.reduced().evaluate({"x": dx, "y": dy}), ref_g, rtol=1e-9, atol=1e-9)


@settings(max_examples=40, deadline=None)
@given(seed=seeds, dx=deltas)
def test_reduction_is_exact_and_never_grows(seed, dx):
    rng = np.random.default_rng(seed)
    x = parameter("x", 1.0, 0.5)
    e = rng.normal(size=(4, 1)) @ rng.normal(size=(1, 4))   # rank 1
    f = combination(rng.normal(size=(4, 4)), [(x, e)]) @ combination(np.eye(4), [(x, e.T)])
    r = f.reduced()
    assert r.count("x") <= f.count("x")
    assert_allclose(r.evaluate({"x": dx}), f.evaluate({"x": dx}), rtol=1e-9, atol=1e-9)
    assert r.reduced().count("x") == r.count("x")


def test_a_sum_of_copies_reduces_to_one_repetition():
    m = parameter("m", 100.0, 10.0)
    total = m + m + m
    assert total.count("m") == 3
    assert total.reduced().count("m") == 1
    assert total.reduced().evaluate({"m": -1.0})[0, 0] == pytest.approx(270.0)


def test_a_second_order_mode_needs_its_frequency_twice_and_its_damping_once():
    w, z = parameter("w", 10.0, 1.0), parameter("z", 0.05, 0.01)
    # x1 = w eta, x2 = d eta/dt, output d2 eta/dt2 for an acceleration input u
    inner = vstack([hstack([0.0, 1.0, 0.0]), hstack([constant([[1.0]]), 2.0 * z, constant([[0.0]])])])
    q = lft.block_diag([w, w]) @ inner
    s = vstack([q[0:1, :], -q[1:2, :] - np.array([[0.0, 0.0, 1.0]]), -q[1:2, :] - np.array([[0.0, 0.0, 1.0]])])
    mode = s.with_block(INTEGRATOR, 2).reduced()
    assert (mode.count("w"), mode.count("z"), mode.count(INTEGRATOR)) == (2, 1, 2)
    for dw, dz in [(0.3, -0.5), (-1.0, 1.0)]:
        wv, zv = 10.0 + dw, 0.05 + 0.01 * dz
        a, b, c, d = mode.close({"w": dw, "z": dz}).state_space()
        for omega in (1.0, 9.7, 30.0):
            s_ = 1j * omega
            h = (d + c @ np.linalg.solve(s_ * np.eye(2) - a, b))[0, 0]
            assert h == pytest.approx(-s_**2 / (s_**2 + 2 * zv * wv * s_ + wv**2), rel=1e-12)


def test_integrator_and_state_space():
    g = constant([[2.0]]) @ integrator(1)   # 2/s
    a, b, c, d = g.state_space()
    assert (a.shape, (c @ b).item(), d.item()) == ((1, 1), 2.0, 0.0)
    with pytest.raises(ValueError, match="close the parameter blocks first"):
        (parameter("x", 1.0, 0.1) @ g).state_space()


def test_bilinear_parameter_reaches_the_ends_of_an_asymmetric_range():
    # nominal 1 in [0.5, 3]: v(d) = (v0 + a d)/(1 + c d)
    lo, v0, hi = 0.5, 1.0, 3.0
    c = (2 * v0 - lo - hi) / (hi - lo)
    x = parameter("x", v0, hi * (1 + c) - v0, c)
    assert [x.evaluate({"x": d})[0, 0] for d in (-1.0, 0.0, 1.0)] == pytest.approx([lo, v0, hi])


def test_errors():
    x = parameter("x", 1.0, 0.1)
    with pytest.raises(ValueError, match="cannot add LFTs of shapes"):
        x + constant(np.eye(2))
    with pytest.raises(ValueError, match="only square LFTs have an inverse"):
        hstack([x, x]).inv()
    with pytest.raises(KeyError, match="no value for the blocks"):
        x.evaluate({})
    with pytest.raises(ValueError, match="each block must appear once"):
        Lft(np.zeros((2, 2)), np.zeros((2, 1)), np.zeros((1, 2)), [[0.0]], [("x", 1), ("x", 1)])


@settings(max_examples=30, deadline=None)
@given(seed=seeds, dx=deltas, dy=deltas)
def test_schur_complement_is_the_formula_with_the_blocks_of_the_matrix(seed, dx, dy):
    rng = np.random.default_rng(seed)
    x = parameter("x", 2.0, 0.7)
    y = parameter("y", -1.5, 0.4, pole=0.3)
    e1, e2, base = rng.normal(size=(5, 5)), rng.normal(size=(5, 5)), rng.normal(size=(5, 5)) + 5 * np.eye(5)
    f = combination(base, [(x, e1), (y @ x, e2)]).reduced()
    s = lft.schur_complement(f, 2)
    assert s.blocks == f.blocks and s.shape == (3, 3)
    v = f.evaluate({"x": dx, "y": dy})
    ref = v[:3, :3] - v[:3, 3:] @ np.linalg.solve(v[3:, 3:], v[3:, :3])
    assert_allclose(s.evaluate({"x": dx, "y": dy}), ref, rtol=1e-9, atol=1e-9)


def test_pair_matrix_holds_each_mass_once():
    """P = m m^T / M - diag(m) of the inertia at G: each mass once, P 1 = 0 (a translation changes nothing)."""
    from types import SimpleNamespace

    from satdyn.core.lft_assembly import pair_matrix

    masses = [parameter("m0", 10.0, 1.0), constant([[4.0]]), parameter("m2", 3.0, 0.5, pole=0.2)]
    data = SimpleNamespace(scalar=lambda name, index: masses[index[0]])
    p = pair_matrix(SimpleNamespace(n_bodies=3), data)
    assert dict(p.blocks) == {"m0": 1, "m2": 1}
    for d0, d2 in [(0.3, -0.8), (-1.0, 1.0)]:
        m = np.array([10.0 + d0, 4.0, (3.0 + 0.5 * d2) / (1 + 0.2 * d2)])
        assert_allclose(p.evaluate({"m0": d0, "m2": d2}), np.outer(m, m) / m.sum() - np.diag(m), atol=1e-12)
        assert_allclose(p.evaluate({"m0": d0, "m2": d2}) @ np.ones(3), 0, atol=1e-12)

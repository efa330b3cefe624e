"""Ill-posedness in robstab, and the methods of robstab and wcgain for large real structures, on small cases."""

import control
import numpy as np
import pytest
from numpy.testing import assert_allclose
from reference.two_carts import two_carts

from satdyn.robust import gain, margins, robust_stability, wcgain
from satdyn.robust.blocks import structure
from satdyn.robust.mu import lower_bound
from satdyn.robust.scalings import DGProgram, certified_beta, descent
from satdyn.uncertain import feedback, ureal


def test_a_pole_leaving_through_infinity_is_a_loss_of_stability():
    # 1 / (tau s + 1), tau = 1 +- 50 %: the pole -1/tau leaves through infinity at tau = 0, the normalised
    # value -2 (MATLAB's robstab counts it so); no crossing of the imaginary axis at a finite frequency
    tau = ureal("tau", 1.0, percentage=50)
    sys = feedback((1 / tau) * control.tf([1], [1, 0]))
    r = robust_stability(sys)
    assert_allclose([r.lower, r.upper], [2.0, 2.0], rtol=1e-3)
    assert np.isinf(r.critical_frequency) and np.isinf(r.crossing_pole)
    assert_allclose(r.destabilizing["tau"], 0.0, atol=1e-9)
    assert "ill-posed" in r.report()
    # just inside, the pole is finite and stable; just outside, it is back from infinity, unstable
    assert sys.close({"tau": 1e-6}).poles().real.max() < 0
    assert sys.close({"tau": -1e-6}).poles().real.max() > 0


def test_finite_crossings_stop_short_of_ill_posedness():
    tau = ureal("tau", 1.0, percentage=50)
    data = margins.analysis_data(feedback((1 / tau) * control.tf([1], [1, 0])))
    assert_allclose(margins.posed_scale(data, np.array([-1.0])), 2.0, rtol=1e-12)
    assert margins.posed_scale(data, np.array([1.0])) == np.inf
    # the scan along -1 stops below 2 and finds no crossing (before the fix, the pole at -1e12 there
    # counted as one)
    assert margins._critical_scale(data, np.array([-1.0]), 0.5, 10.0, 1e-4) is None


def test_real_program_matches_the_complex_one_on_a_real_matrix():
    rng = np.random.default_rng(1)
    struct = structure([("real", 2), ("real", 1), ("complex", 1)])
    m = rng.normal(size=(4, 4)).astype(complex)
    m /= np.linalg.norm(m, 2)
    low, _ = lower_bound(m, struct)
    eye, zero = np.eye(4, dtype=complex), np.zeros((4, 4), complex)
    b0 = certified_beta(m, eye, zero)
    real = DGProgram.of(struct, real=True).bound(m, b0, eye, zero, rtol=1e-6)[0]
    full = DGProgram.of(struct).bound(m, b0, eye, zero, rtol=1e-6)[0]
    assert low <= real * (1 + 1e-9)
    assert_allclose(real, full, rtol=1e-3)


def test_descent_certifies_its_bound_and_stops_at_the_target():
    rng = np.random.default_rng(2)
    struct = structure([("real", 3), ("real", 2), ("complex", 1)])
    m = rng.normal(size=(6, 6)) + 1j * rng.normal(size=(6, 6))
    m /= np.linalg.norm(m, 2)
    eye, zero = np.eye(6, dtype=complex), np.zeros((6, 6), complex)
    best = DGProgram.of(struct).bound(m, certified_beta(m, eye, zero), eye, zero, rtol=1e-6)[0]
    beta, d, g = descent(m, struct)
    assert_allclose(certified_beta(m, d, g), beta, rtol=1e-12)     # the bound is that of its scalings
    assert best * (1 - 1e-6) <= beta <= best * 1.02                 # at most 2 % above the program's
    stop, _, _ = descent(m, struct, target=1.2 * best)
    assert stop <= 1.2 * best


@pytest.mark.slow
def test_large_method_on_the_two_carts(monkeypatch):
    # the method of large structures, forced on a small one: the masses' ill-posedness (m = 0, normalised
    # -5) comes after the finite crossing at 575 rad/s, which the method must still find (MATLAB: 2.8864)
    monkeypatch.setattr(margins, "LARGE", 0)
    r = robust_stability(two_carts()[0])
    assert r.lower <= 2.8864 * (1 + 5e-5) and r.upper >= 2.8864 * (1 - 5e-5)
    assert r.upper / r.lower - 1 <= 5e-3
    assert abs(r.critical_frequency - 575.0339) < 0.05
    assert abs(r.crossing_pole.real) < 1e-6 * abs(r.crossing_pole)


@pytest.mark.slow
def test_large_gain_method_on_the_two_carts(monkeypatch):
    # the two carts' sensitivity by the method of large structures, forced on this small one; the general
    # method gives 1.5154949 / 1.5154950 at 342.0 rad/s, which test_wcgain.py checks against a dense
    # sampling of the plant written out
    monkeypatch.setattr(gain, "LARGE", 0)
    _, p, c = two_carts()
    r = wcgain(feedback(1, p * c))
    assert r.lower <= 1.5154950 * (1 + 1e-6) and r.upper >= 1.5154949 * (1 - 1e-6)
    assert r.upper / r.lower - 1 <= 5e-3
    assert abs(r.critical_frequency - 342.0) < 1.0

"""Robust stability margins against MATLAB's documented two-cart result, and checks by closing the loop."""

import control
import numpy as np
import pytest
from numpy.testing import assert_allclose
from reference.two_carts import reference_plant, two_carts

from satdyn.errors import ModelError
from satdyn.robust import mu_plot, robstab, robust_stability
from satdyn.uncertain import feedback, ucomplex, ultidyn, ureal


@pytest.fixture(scope="module")
def carts():
    return two_carts()


@pytest.fixture(scope="module")
def carts_margin(carts):
    return robstab(carts[0])


def test_two_carts_matches_matlab(carts_margin):
    r = carts_margin
    # MATLAB: 2.8826 / 2.8864 at 575.0339 rad/s, k = 1.5773, m1 = m2 = 0.4227
    assert r.lower <= 2.8864 * (1 + 5e-5) and r.upper >= 2.8864 * (1 - 5e-5)
    assert r.upper / r.lower - 1 <= 5e-3
    assert abs(r.critical_frequency - 575.0339) < 0.05
    assert_allclose([r.destabilizing[k] for k in ("k", "m1", "m2")], [1.5773, 0.4227, 0.4227], atol=1e-4)


def test_two_carts_destabilizing_values_put_a_pole_on_the_axis(carts, carts_margin):
    r = carts_margin
    v = r.destabilizing
    # closed independently: the plant written out, python-control's feedback
    loop = control.feedback(reference_plant(v["m1"], v["m2"], v["k"]) * carts[2], 1)
    poles = control.ss(loop).poles()
    nearest = poles[np.argmin(np.abs(poles - 1j * r.critical_frequency))]
    assert abs(nearest.real) < 1e-6 * abs(nearest)
    assert abs(abs(nearest.imag) - r.critical_frequency) < 1e-6 * r.critical_frequency
    # and every sampled system inside the box scaled by the lower bound is stable
    t = carts[0]
    rng = np.random.default_rng(3)
    for _ in range(40):
        d = rng.uniform(-1, 1, 3) * r.lower * (1 - 1e-6)
        poles = t.close(normalised=dict(zip(["m1", "m2", "k"], d))).poles()
        assert poles.real.max() < 0


def test_two_carts_report_and_plot(carts_margin, tmp_path):
    text = carts_margin.report()
    assert "robustly stable" in text and "575.03" in text and "k = 1.577" in text
    fig = mu_plot(carts_margin)
    fig.savefig(tmp_path / "mu.png")
    assert (tmp_path / "mu.png").stat().st_size > 0


def test_single_real_parameter_margin_is_the_gain_margin():
    # loop gain 2 k / (s + 1)^3, k = 2 +- 50 %: s^3 + 3 s^2 + 3 s + 1 + 2 k is unstable past k = 4
    # (Routh), at w = sqrt(3), and below k = -1/2 (a real pole through 0)
    k = ureal("k", 2.0, percentage=50)
    loop = feedback(k * control.tf([2.0], [1, 3, 3, 1]))
    r = robust_stability(loop)
    # k = 4 is the normalised value (4 - 2) / 1 = 2; k = -1/2 is -2.5
    assert_allclose([r.lower, r.upper], [2.0, 2.0], rtol=1e-4)
    assert_allclose(r.critical_frequency, np.sqrt(3), rtol=1e-6)
    assert_allclose(r.destabilizing["k"], 4.0, rtol=1e-6)


def test_unmodelled_dynamics_margin_is_the_small_gain_bound():
    # additive uncertainty on a stable plant: margin = 1 / ||K S||_inf (small-gain theorem, exact)
    plant = control.tf([1], [1, 0.4, 1])
    ctrl = control.tf([2.0, 1.0], [0.1, 1])
    delta = ultidyn("D", (1, 1), bound=0.1)
    loop = feedback(plant + delta, ctrl)
    r = robust_stability(loop)
    w = np.logspace(-2, 3, 20001)
    ks = control.feedback(ctrl, plant)
    peak = np.max(np.abs(ks(1j * w)))
    assert_allclose(r.lower, 1 / (0.1 * peak), rtol=2e-3)
    assert r.upper / r.lower - 1 < 1e-3
    # the destabilising dynamics are a stable system whose loop has a pole on the imaginary axis
    assert np.isfinite(r.crossing_pole) and abs(r.crossing_pole.real) < 1e-5 * abs(r.crossing_pole)
    assert np.all(control.ss(r.destabilizing["D"]).poles().real < 0)


def test_errors():
    k = ureal("k", 1.0, percentage=50)
    unstable = feedback(k * control.tf([1], [1, -1]), -1)
    with pytest.raises(ModelError, match="not stable at the nominal values"):
        robstab(unstable)
    with pytest.raises(ModelError, match="no uncertain element"):
        robstab(feedback(control.tf([1], [1, 1])) * ureal("k", 1.0).lft().d[0, 0])

"""Analyses over the parameter box, checked against single builds and closed-form extremes."""

import control
import matplotlib
import numpy as np
import pytest
from numpy.testing import assert_allclose

import satdyn
from satdyn.analysis import sigma_envelope_plot
from satdyn.uncertain import uncertain_model
from satdyn.uncertain.analysis import (flexible_modes, mode_damping, mode_frequency, mode_ranges, peak_gain,
                                       peak_response, sigma_envelope, worst_case)

matplotlib.use("Agg")


@pytest.fixture(scope="module")
def um():
    return uncertain_model(satdyn.EXAMPLES / "Spacecraft1u.yaml")


def test_sigma_envelope_bounds_every_sample_and_the_nominal(um):
    omega = np.logspace(0, 1.5, 40)
    values = um.random_values(12, seed=2)
    env = sigma_envelope(um, values, omega=omega, keep=5, chunk=5)
    each = np.stack([um.model_at(v).singular_values(omega) for v in values])
    assert_allclose(env.low, np.minimum(each.min(axis=0), env.nominal), rtol=1e-12)
    assert_allclose(env.high, np.maximum(each.max(axis=0), env.nominal), rtol=1e-12)
    assert env.samples.shape == (5, 7, 40)      # Spacecraft2's 7 channels
    fig = sigma_envelope_plot(env)
    assert fig.axes[0].get_ylabel() == "Singular values (dB)"
    with pytest.raises(ValueError, match="which must be 'max' or 'all'"):
        sigma_envelope_plot(env, which="some")


def test_mode_ranges_are_the_modes_of_each_sampled_model(um):
    values = um.random_values(6, seed=4)
    ranges = mode_ranges(um, values)
    for k, v in enumerate(values):
        wn, zeta, _ = control.damp(um.model_at(v).inverse_model(), doprint=False)
        order = np.argsort(wn)
        wn, zeta = wn[order][wn[order] > 1e-6], zeta[order][wn[order] > 1e-6]
        assert_allclose(ranges.frequency[k], wn[::2], rtol=1e-8)   # damp lists each pair twice
        assert_allclose(ranges.damping[k], zeta[::2], rtol=1e-6)
    rows = ranges.rows()
    assert [r[2] for r in rows] == list(ranges.frequency.min(axis=0))
    assert [r[6] for r in rows] == list(ranges.damping.max(axis=0))
    assert "frequency (rad/s)" in str(ranges)


def test_flexible_modes_leave_out_rigid_and_integrator_poles():
    poles = np.array([[0.0, 0.0, -0.1 + 2j, -0.1 - 2j, -1.0 + 10j, -1.0 - 10j]])
    freq, zeta = flexible_modes(poles)
    assert_allclose(freq, [[np.hypot(0.1, 2), np.hypot(1, 10)]])
    assert_allclose(zeta, [[0.1 / np.hypot(0.1, 2), 1 / np.hypot(1, 10)]])
    with pytest.raises(ValueError, match="same number of oscillatory modes"):
        flexible_modes(np.array([[1j, -1j], [1.0, 2.0]]))


def test_worst_case_total_mass_is_the_corner_of_heavy_masses(um):
    wc = worst_case(um, lambda batch: batch.total_mass, samples=50, starts=1)
    assert wc.value == pytest.approx(1.1 * 170.0, rel=1e-9)
    assert wc.values["MB_m"] == pytest.approx(110.0) and wc.values["SA2_m"] == pytest.approx(22.0)
    lightest = worst_case(um, lambda batch: batch.total_mass, maximize=False, samples=50, starts=1)
    assert lightest.value == pytest.approx(0.9 * 170.0, rel=1e-9) and lightest.nominal_value == 170.0


def test_worst_case_of_a_mode_frequency_beats_every_random_sample(um):
    wc = worst_case(um, mode_frequency(1), maximize=False, samples=300, starts=2, seed=1)
    sampled = flexible_modes(um.batch(um.random_values(500, seed=9)).poles())[0][:, 1]
    assert wc.value <= sampled.min() + 1e-9
    assert wc.value == pytest.approx(flexible_modes(um.model_at(wc.values).inverse_model().poles()[None])[0][0, 1])
    assert np.all(np.abs(wc.normalised) <= 1.0)
    damping = worst_case(um, mode_damping(0), samples=100, starts=1)
    assert damping.value >= damping.nominal_value


def test_peak_gain_is_refined_between_the_grid_points(um):
    """A coarse grid finds the resonance; the peak matches a dense sweep of each sampled model."""
    coarse = np.linspace(8.25, 11.0, 6)         # above the 8 rad/s modes (grid and sample chosen with the data)
    dense = np.linspace(8.25, 11.0, 27501)
    values = um.random_values(3, seed=0)
    batch = um.batch(values)
    channel = peak_gain(coarse, output=0, input=0)(batch)
    largest, where = peak_response(batch, coarse)
    for k, v in enumerate(values):
        m = um.model_at(v)
        h00 = np.abs(m.frequency_response(dense).frdata[0, 0])
        assert channel[k] == pytest.approx(h00.max(), rel=1e-4)
        sv = m.singular_values(dense)[0]
        assert largest[k] == pytest.approx(sv.max(), rel=1e-4)
        assert where[k] == pytest.approx(dense[np.argmax(sv)], rel=1e-3)
    grid_only = batch.singular_values(coarse)[:, 0, :].max(axis=-1)
    assert np.all(largest >= grid_only) and np.all(largest > 1.5 * grid_only)   # the grid misses the resonance
    # the second sample's coarse gains only decrease: its 9.06 rad/s resonance lies between two points
    # neither of which is a local maximum, found through the poles' brackets
    gains = batch.singular_values(coarse)[1, 0, :]
    assert np.all(np.diff(gains) < 0) and where[1] == pytest.approx(9.06, abs=0.01)

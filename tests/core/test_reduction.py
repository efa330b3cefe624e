"""Exact realisations: G/s with rank(G) integrators, minimal models computed on the structure.

References: the angular momentum of the wheels summed by hand from the
description (G's hub block is -(*H)), python-control's SLICOT minimal
realisation (state counts and transfers), and closed loops built with
python-control's own feedback.
"""

from __future__ import annotations

import control
import numpy as np
import pytest
from numpy.testing import assert_allclose

import satdyn
from satdyn.analysis import minreal, modes_table
from satdyn.samples import aocs_spacecraft, flexible_spacecraft

N_MODES = 5 + 5 + 3      # two wings, the antenna


def wheel_momentum(sc) -> np.ndarray:
    """Total angular momentum of the wheels in R_b (N m s), from the description alone."""
    h = np.zeros(3)
    for app in sc.appendages:
        if app.body.type == "spinner":
            h += np.array(app.orientation)[:, 2] * app.body.spin_inertia * app.body.spin_rate
    return h


def slope_at_zero(model) -> np.ndarray:
    """lim s M(s) at s -> 0 of the direct model: its 1/s coefficient G."""
    s = 1e-7j
    return (s * model.evalfr(s, "direct")[..., 0]).real


def test_wheels_of_zero_total_momentum_get_no_integrator():
    sc = aocs_spacecraft()
    assert_allclose(wheel_momentum(sc), 0, atol=1e-12)
    model = satdyn.build_model(sc)
    for sys in (model.direct_model(), model.inverse_model()):
        assert sys.nstates == 2 * N_MODES
        assert not any("gyro" in name for name in sys.state_labels)


def test_wheels_with_momentum_get_rank_g_integrators():
    sc = aocs_spacecraft()
    data = aocs_spacecraft(as_dict=True)
    data["appendages"][3]["body"]["spin_rate"] = 400.0       # the momenta no longer cancel
    sc = satdyn.validate(data)
    h = wheel_momentum(sc)
    model = satdyn.build_model(sc)
    g = slope_at_zero(model)
    hx = np.array([[0, -h[2], h[1]], [h[2], 0, -h[0]], [-h[1], h[0], 0]])
    assert_allclose(g[3:6, 3:6], -hx, atol=1e-6 * np.abs(h).max())   # eq. 2.7: -(*H) / s
    assert np.linalg.matrix_rank(g, tol=1e-6 * np.abs(g).max()) == 2
    assert model.direct_model().nstates == 2 * N_MODES + 2           # 2 integrators, not 8
    assert model.direct_model().nstates == minreal(model.direct_model()).nstates


def test_free_spacecraft_poles_have_no_positive_real_part():
    """The user's first check: every free-floating mode is damped, to rounding of the printed digits."""
    model = satdyn.build_model(aocs_spacecraft())
    for sys in (model.inverse_model(), model.inverse_model(minimal=True)):
        p = np.linalg.eigvals(sys.A)
        assert p.real.max() < 0
        assert np.all(modes_table(sys).damping > 0)
    wn, zeta, poles = model.damp()
    assert np.all(zeta > 0) and len(poles) == 2 * N_MODES


def test_closed_attitude_loop_is_stable():
    """PD attitude control on the full inverse model, closed with python-control's feedback."""
    model = satdyn.build_model(aocs_spacecraft())
    mi = model.inverse_model()
    rot = mi[3:6, 3:6]                                   # torques -> angular accelerations
    i3, z3 = np.eye(3), np.zeros((3, 3))
    kinematics = control.ss(np.block([[z3, i3], [z3, z3]]), np.vstack([z3, i3]), np.eye(6), np.zeros((6, 3)))
    plant = kinematics * rot                             # torques -> [angles; rates]
    wc = 0.05                                            # rad/s, well below the first mode
    inertia = np.diag(model.inertia_at_cg)
    gain = np.hstack([np.diag(inertia * wc**2), np.diag(inertia * 2 * 0.7 * wc)])
    closed = control.feedback(plant, gain)
    p = closed.poles()
    assert p.real.max() < -1e-4


def test_modes_table_names_what_sits_at_zero(examples):
    model = satdyn.build_model(examples / "Spacecraft5.yaml")
    direct = modes_table(model.direct_model())
    zeros = [m for m in direct if m.kind]
    assert len(zeros) == 2 and {m.kind for m in zeros} == {"gyroscopic"}
    assert all(m.eigenvalue == 0 for m in zeros)
    assert "gyroscopic mode at 0" in str(direct)
    # integrating the accelerations gives rigid-body modes at 0, reported as such
    i3, z3 = np.eye(3), np.zeros((3, 3))
    rates = control.ss(z3, i3, i3, z3, states=["rate_x", "rate_y", "rate_z"]) * model.inverse_model()[3:6, 3:6]
    # python-control names the product's states x[k]: nothing tells its modes at 0 apart
    assert "integrator" in modes_table(rates).kinds and "rigid-body" not in modes_table(rates).kinds
    named = control.ss(rates.A, rates.B, rates.C, rates.D, states=[f"s{k}" for k in range(rates.nstates)])
    assert "rigid-body" in modes_table(named).kinds


def test_modes_table_of_a_stiff_realisation_keeps_its_slow_modes(examples):
    """Zeros are judged on the balanced A: a badly scaled realisation keeps its modes at a few rad/s."""
    rng = np.random.default_rng(4)
    modes = [(-0.02, 1.5), (-0.1, 13.0), (-1.0, 4.0e4)]     # known poles; one very fast
    a = np.zeros((7, 7))
    for k, (re, im) in enumerate(modes):
        a[2 * k:2 * k + 2, 2 * k:2 * k + 2] = [[re, im], [-im, re]]
    t = np.diag(10.0 ** rng.uniform(-5, 5, 7)) @ (np.eye(7) + 0.1 * rng.normal(size=(7, 7)))
    stiff = t @ a @ np.linalg.inv(t)                       # one pole at 0
    assert np.sqrt(np.finfo(float).eps) * np.linalg.norm(stiff, 1) > 100   # |A| would hide 1.5 and 13
    table = modes_table(stiff)
    assert [m.kind for m in table].count("integrator") == 1
    expected = np.sort(np.abs([complex(re, im) for re, im in modes]).repeat(2))
    assert_allclose(np.sort(table.frequency)[1:], expected, rtol=1e-6)
    # a flexible mast with ports: residual flexibility makes |A| about 1e10; its direct model's
    # only poles at 0 are the wheel's two gyroscopic integrators, and the mast's first
    # cantilevered mode (13.0 rad/s with the antenna it carries) is listed
    direct = modes_table(satdyn.build_model(examples / "FlexibleMast.yaml").direct_model())
    assert sum(1 for m in direct if m.kind) == 2
    assert np.min(direct.frequency[direct.frequency > 0]) == pytest.approx(13.034, rel=1e-3)


def test_modes_table_shows_zero_real_parts_of_undamped_modes(examples):
    table = modes_table(satdyn.build_model(examples / "FOUR_CMGs.yaml").inverse_model())
    assert np.all(table.eigenvalues.real == 0) and np.all(table.damping == 0)
    assert "-0.00" not in str(table)


@pytest.mark.parametrize("source", ["Spacecraft1.yaml", "Spacecraft5.yaml", "FOUR_CMGs.yaml",
                                    "SpaceRoboticArm.yaml"])
def test_structural_minimal_realisation_equals_slicot(examples, source):
    model = satdyn.build_model(examples / source)
    for kind in ("direct", "inverse"):
        full = getattr(model, f"{kind}_model")()
        ours = getattr(model, f"{kind}_model")(minimal=True)
        assert ours.nstates == minreal(full).nstates
        for s in (0.37j, 3.1j, 47j):
            ref = np.asarray(full(s))
            assert_allclose(np.asarray(ours(s)), ref, rtol=1e-9, atol=1e-9 * np.abs(ref).max())


def test_minimal_realisation_keeps_state_names(examples):
    model = satdyn.build_model(examples / "Spacecraft1.yaml")
    full = model.inverse_model()
    names = model.inverse_model(minimal=True).state_labels
    assert len(names) == full.nstates - 2
    # the antisymmetric 15 rad/s mode of the two identical appendages is combined; the rest keep their names
    assert sum(n.startswith("shared_") for n in names) == 2
    assert set(names) - {n for n in names if n.startswith("shared_")} <= set(full.state_labels)
    aocs = satdyn.build_model(aocs_spacecraft())
    assert aocs.inverse_model(minimal=True).state_labels == aocs.inverse_model().state_labels


def test_minimal_realisation_of_many_modes_without_the_dense_reduction():
    """200 states: same count and transfer as SLICOT (2,000 states take seconds, see docs/performance.md)."""
    model = satdyn.build_model(flexible_spacecraft(20, n_modes=5, seed=3))
    full = model.inverse_model()
    ours = model.inverse_model(minimal=True)
    assert ours.nstates == minreal(full).nstates == full.nstates
    assert ours.state_labels == full.state_labels

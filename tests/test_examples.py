"""The shipped examples show the behaviours the SDT user guide documents."""

from __future__ import annotations

import numpy as np
import pytest
from numpy.testing import assert_allclose

import satdyn
from satdyn.analysis import minreal

NAMES = ["Spacecraft1", "Spacecraft2", "Spacecraft3", "Spacecraft4", "Spacecraft5", "FOUR_CMGs",
         "TwoLinkArm", "SpaceRoboticArm", "Exercise_SpaceRoboticArm", "APPENDAGE1", "Spacecraft1_debris",
         "Spacecraft1u"]
#: The numbers the SDT guide prints (chapter 3); the example data come close to them.
GUIDE = {
    "Spacecraft1 inverse modes": [8.03, 9.03, 17.0, 18.0, 20.9],
    "Spacecraft1 TotalCg": [0.1909, 0.3909, 0.0],
    "Spacecraft5 gyroscopic mode": 0.0921,
    "SpaceRoboticArm TotalCg": [0.0270, -0.3741, 1.4893],
    "SpaceRoboticArm inertia at G": [[13610, -57.02, -266.3], [-57.02, 11410, 1269], [-266.3, 1269, 2934]],
}
ARM_CHANNELS = (
    "Trans. X Main_body", "Trans. Y Main_body", "Trans. Z Main_body",
    "Rot. X Main_body", "Rot. Y Main_body", "Rot. Z Main_body",
    "Joint: Link#6/Link#5", "Joint: Link#5/Link#4", "Joint: Link#4/Link#3",
    "Joint: Link#3/Link#2", "Joint: Link#2/Link#1", "Joint: Link#1/Main_body",
)


def load(examples, name, suffix=".yaml"):
    return satdyn.load(examples / f"{name}{suffix}")


def frequencies(sys):
    """Natural frequencies of the oscillating modes, one per conjugate pair."""
    ev = np.linalg.eigvals(sys.A)
    return np.sort(np.abs(ev[ev.imag > 1e-9]))


@pytest.mark.parametrize("name", NAMES)
def test_yaml_and_m_files_give_the_same_model(examples, name):
    pytest.importorskip("satdyn.legacy.sdt")
    a = satdyn.build_model(load(examples, name, ".yaml"))
    b = satdyn.build_model(load(examples, name, ".m"))
    assert a.channels == b.channels
    assert_allclose(b.total_mass, a.total_mass, rtol=1e-12)
    assert_allclose(b.total_cg, a.total_cg, atol=1e-12)
    # the same transfer (the basis of combined gyroscopic integrators is not unique)
    da, db = a.direct_model(), b.direct_model()
    assert da.nstates == db.nstates
    assert_allclose(db.D, da.D, rtol=1e-9, atol=1e-9)
    for s in (0.3j, 2.0j, 40.0j, 1.0 + 5.0j):
        assert_allclose(db(s), da(s), rtol=1e-9, atol=1e-9)


def test_spacecraft1_symmetric_appendages_leave_one_uncontrollable_mode(examples):
    """Section 3.4: 2 states removed; the inverse model keeps 5 = 6 - 1 flexible modes."""
    model = satdyn.build_model(load(examples, "Spacecraft1"))
    assert model.channels == tuple(f"{a} {b} Platform" for a in ("Trans.", "Rot.") for b in "XYZ")
    direct, inverse = model.direct_model(), model.inverse_model()
    assert direct.nstates == inverse.nstates == 12
    assert model.direct_model(minimal=True).nstates == 10
    assert model.inverse_model(minimal=True).nstates == 10
    # the removed mode is the antisymmetric torsion, at the cantilevered 20 rad/s, in both models
    kept = frequencies(model.inverse_model(minimal=True))
    assert len(kept) == 5 and not np.any(np.isclose(kept, 20.0, rtol=1e-6))
    assert np.sum(np.isclose(frequencies(inverse), 20.0, rtol=1e-9)) == 1


def test_spacecraft1_translation_from_g_to_the_hub_centre_of_mass(examples):
    """Section 3.4: MD_B = translate_dynamic_model(mod.TotalCg, MB.cg, Md)."""
    from satdyn.sdt import translate_dynamic_model

    model = satdyn.build_model(load(examples, "Spacecraft1"))
    md_b = translate_dynamic_model(model.total_cg, model.hub_cg, model.direct_model())
    at_b = model.at("B").direct_model()
    for s in (0.5j, 8.5j, 30j):
        assert_allclose(np.asarray(md_b(s)), np.asarray(at_b(s)), rtol=1e-10, atol=1e-9)


def test_spacecraft2_joint_makes_all_six_modes_controllable(examples):
    """Section 3.5: a 7x7 model; a minimal realisation removes nothing."""
    model = satdyn.build_model(load(examples, "Spacecraft2"))
    assert len(model.channels) == 7
    assert model.channels[6] == "Joint: Solar Array/Platform"
    assert model.direct_model(minimal=True).nstates == 12
    assert model.inverse_model(minimal=True).nstates == 12


def test_spacecraft5_wheels_need_a_single_pair_of_integrators(examples):
    """Section 3.6: 3 wheels -> 3 pairs of integrators, reduced to one; a slow gyroscopic mode."""
    model = satdyn.build_model(load(examples, "Spacecraft5"))
    direct = model.direct_model()
    assert direct.nstates == 12 + 2   # G/s realised with rank(G) integrators (SDT's realisation has 6)
    minimal = model.direct_model(minimal=True)
    assert minimal.nstates == 10 + 2  # one flexible mode and two pairs of integrators removed
    # the modes at 0 are the gyroscopic integrators; minreal's states carry python-control's default
    # names, which cannot tell them from a rigid-body mode: "integrator"
    from satdyn.analysis import modes_table

    assert [k for k in modes_table(minimal).kinds if k] == ["gyroscopic"] * 2
    assert [k for k in modes_table(minreal(direct)).kinds if k] == ["integrator"] * 2
    slow = frequencies(model.inverse_model(minimal=True))[0]
    assert 0.05 < slow < 0.15  # "around 0.1 rad/s" in the guide
    assert_allclose(np.linalg.eigvals(model.inverse_model(minimal=True).A).real.max(), 0, atol=1e-6)


def test_four_cmgs_zero_total_momentum_makes_the_rotation_block_static(examples):
    """Section 3.7: minreal(Md(4:6, 4:6)) is a static gain at the nominal angles."""
    model = satdyn.build_model(load(examples, "FOUR_CMGs"))
    assert model.channels[6:] == tuple(f"Joint: CMG #{i}/Platform" for i in range(1, 5))
    direct = model.direct_model()
    rotation = direct[3:6, 3:6]
    assert minreal(rotation).nstates == 0
    assert_allclose(np.asarray(rotation(1j)).real, model.inertia_at_cg, rtol=1e-9, atol=1e-12)


def test_four_cmgs_gyroscopic_modes_move_with_the_gimbal_angles(examples):
    """Section 3.7: modes near 48.5 (twice) and 84.0 rad/s at the nominal angles; they move at [10 20 -5 -25]."""
    sc = load(examples, "FOUR_CMGs")
    nominal = frequencies(satdyn.build_model(sc).inverse_model(minimal=True))
    assert_allclose(nominal, [48.5, 48.5, 84.0], rtol=0.02)
    moved = sc.model_copy(update={"appendages": [
        a.model_copy(update={"joint": a.joint.model_copy(update={"angle": angle})})
        for a, angle in zip(sc.appendages, (10, 20, -5, -25))]})
    other = frequencies(satdyn.build_model(moved).inverse_model(minimal=True))
    assert len(other) == 3 and np.all(np.abs(other - nominal) > 1.0)


def test_two_link_arm_joint_order_and_static_model(examples):
    """Section 3.8: the joints inside a sub-assembly come before its own joint; rigid links give a static model."""
    model = satdyn.build_model(load(examples, "TwoLinkArm"))
    assert model.channels[6:] == ("Joint: Link2/Link1", "Joint: Link1/Main_body")
    direct = model.direct_model()
    assert direct.nstates == 0
    assert_allclose(direct.D, direct.D.T, atol=1e-12 * np.abs(direct.D).max())


def test_spacecraft1_numbers_come_close_to_the_guides(examples):
    """Section 3.4: TotalCg = [0.1909; 0.3909; 0]; damp(Mi): 8.03, 9.03, 17.0, 18.0, 20.9 rad/s."""
    model = satdyn.build_model(load(examples, "Spacecraft1"))
    assert_allclose(model.total_cg, GUIDE["Spacecraft1 TotalCg"], atol=5e-5)
    kept = frequencies(model.inverse_model(minimal=True))
    assert_allclose(kept, GUIDE["Spacecraft1 inverse modes"], rtol=5e-3)


def test_spacecraft3_is_spacecraft2_with_the_array_in_its_own_file(examples):
    """Section 3.5, remark: APPENDAGE1 (a rigid yoke carrying the flexible panel) gives the same model."""
    sc3 = load(examples, "Spacecraft3", ".m")
    array = sc3.appendages[0]
    assert array.body.type == "assembly" and array.body.hub.name == "Yoke"
    assert [a.body.type for a in array.body.appendages] == ["flexible"]
    a = satdyn.build_model(load(examples, "Spacecraft2", ".m"))
    b = satdyn.build_model(sc3)
    assert b.channels == a.channels
    assert_allclose(b.total_mass, a.total_mass, rtol=1e-12)
    assert_allclose(b.inertia_at_cg, a.inertia_at_cg, rtol=1e-12)
    for s in (0.3j, 8.0j, 15.5j, 40j):
        assert_allclose(np.asarray(b.direct_model()(s)), np.asarray(a.direct_model()(s)), rtol=1e-9, atol=1e-9)


def test_spacecraft4_recursion_holds_the_assembly_of_spacecraft3(examples):
    """Section 3.5, remark: Spacecraft4 -> Spacecraft3 -> APPENDAGE1, three levels of data files."""
    sc4, sc3 = load(examples, "Spacecraft4", ".m"), load(examples, "Spacecraft3", ".m")
    third = sc4.appendages[2].body
    assert third.type == "assembly"
    assert third.hub == sc3.hub and third.appendages == sc3.appendages
    m4, m3 = satdyn.build_model(sc4), satdyn.build_model(sc3)
    assert m4.channels[6:] == ("Joint: Solar Array/Platform", "Joint: Solar Array/Spacecraft3")
    assert_allclose(m4.total_mass, 2 * m3.total_mass, rtol=1e-12)
    assert m4.direct_model().nstates == 2 * m3.direct_model().nstates


def test_spacecraft5_gyroscopic_mode_near_the_guides(examples):
    """Section 3.6: damp(Mi) shows the gyroscopic mode at 9.21e-02 rad/s."""
    slow = frequencies(satdyn.build_model(load(examples, "Spacecraft5")).inverse_model(minimal=True))[0]
    assert_allclose(slow, GUIDE["Spacecraft5 gyroscopic mode"], rtol=2e-3)


def test_spacecraft5_rate_integrators_absorb_the_wheels_integrators(examples):
    """Section 3.6: with the 6 integrators from accelerations to rates, minreal removes the
    gyroscopic integrators: what remains is the 6 rates and the 5 flexible modes."""
    import control

    inverse = satdyn.build_model(load(examples, "Spacecraft5")).inverse_model(minimal=True)
    assert inverse.nstates == 10 + 2  # 5 flexible modes, one pair of gyroscopic integrators
    integrators = control.ss(np.zeros((6, 6)), np.eye(6), np.eye(6), np.zeros((6, 6)))
    rates = control.series(inverse, integrators)
    assert rates.nstates == 18
    reduced = rates.minreal()
    assert reduced.nstates == 6 + 10
    # the gyroscopic (nutation) mode is physical and stays; no other slow pole is left
    poles = np.linalg.eigvals(reduced.A)
    assert np.sum(np.abs(poles) < 1e-6) == 4  # 3 translation rates + the rate about the momentum
    assert_allclose(np.sort(np.abs(poles[(np.abs(poles) > 1e-6) & (np.abs(poles) < 1)])),
                    [GUIDE["Spacecraft5 gyroscopic mode"]] * 2, rtol=2e-3)


def test_space_robotic_arm_channels_mass_and_static_model(examples):
    """Section 3.8: 12 channels in the guide's order, 1400 kg, a static model (rigid links)."""
    for suffix in (".m", ".yaml"):
        model = satdyn.build_model(load(examples, "SpaceRoboticArm", suffix))
        assert model.channels == ARM_CHANNELS
        assert_allclose(model.total_mass, 1400.0, rtol=1e-12)
        assert_allclose(model.total_cg, GUIDE["SpaceRoboticArm TotalCg"], atol=5e-5)
        direct = model.direct_model()
        assert direct.nstates == 0 and model.inverse_model().nstates == 0  # "Static gain."
        assert_allclose(direct.D[3:6, 3:6], GUIDE["SpaceRoboticArm inertia at G"], rtol=1e-4, atol=0.05)
        assert_allclose(direct.D, direct.D.T, atol=1e-9 * np.abs(direct.D).max())
        assert np.linalg.eigvalsh(direct.D).min() > 0


def test_space_robotic_arm_configuration_is_a_global(examples):
    """Section 3.8: global config, [0 30 120 0 0 0] by default, printed as the guide shows."""
    from satdyn.description.loading import load_with_messages

    nominal = load_with_messages(examples / "SpaceRoboticArm.m")
    assert nominal.messages == ["Angular configuration: 0  30  120  0  0  0"]
    assert nominal.spacecraft == load(examples, "SpaceRoboticArm", ".m")
    other = load_with_messages(examples / "SpaceRoboticArm.m", globals={"config": [0, 0, 90, 0, 45, 0]})
    assert other.messages == ["Angular configuration: 0  0  90  0  45  0"]
    angles = []
    app = other.spacecraft.appendages[0]
    while True:
        angles.append(app.joint.angle)
        if not app.body.appendages:
            break
        app = app.body.appendages[0]
    assert angles == [0, 0, 90, 0, 45, 0]
    moved = satdyn.build_model(other.spacecraft)
    assert_allclose(moved.total_mass, 1400.0)
    assert not np.allclose(moved.total_cg, GUIDE["SpaceRoboticArm TotalCg"], atol=1e-3)


def test_exercise_the_arm_holds_spacecraft1_as_a_debris(examples):
    """Section 3.10: the chaser + arm + debris; the debris's flexible modes seen through the arm."""
    sc1 = satdyn.build_model(load(examples, "Spacecraft1"))
    debris = satdyn.build_model(load(examples, "Spacecraft1_debris"))
    # the guide's edits (MB.cg + [0.3;0;1.2], ...) only move the reference point to P7
    assert_allclose(debris.total_cg, sc1.total_cg + [0.3, 0, 1.2], atol=1e-12)
    assert_allclose(debris.inertia_at_cg, sc1.inertia_at_cg, rtol=1e-12, atol=1e-9)
    for suffix in (".m", ".yaml"):
        model = satdyn.build_model(load(examples, "Exercise_SpaceRoboticArm", suffix))
        assert model.channels == ARM_CHANNELS  # the debris is clamped: no new joint
        assert_allclose(model.total_mass, 1400.0 + sc1.total_mass, rtol=1e-12)
        direct = model.direct_model()
        # the direct model's poles are the debris appendages' cantilevered modes
        assert_allclose(np.sort(np.linalg.eigvals(direct.A)), np.sort(np.linalg.eigvals(sc1.direct_model().A)),
                        rtol=1e-9)
        minimal = model.inverse_model(minimal=True)
        assert minimal.nstates == 10  # the antisymmetric torsion is still uncontrollable
        kept = frequencies(minimal)
        # held by a 1400-kg chaser, each mode lies between the cantilevered frequency and
        # the free-flying Spacecraft1's
        assert np.all(kept >= np.array([8, 8, 15, 15, 20]) - 1e-9)
        assert np.all(kept <= frequencies(sc1.inverse_model(minimal=True)) + 1e-9)


def test_exercise_debris_is_switched_by_a_global_of_segment6(examples):
    """Segment6.m carries Spacecraft1_debris.m when the global debris is set."""
    arm = satdyn.load(examples / "SpaceRoboticArm.m", globals={"debris": 1})
    exercise = satdyn.load(examples / "Exercise_SpaceRoboticArm.m")
    assert arm.hub == exercise.hub and arm.appendages == exercise.appendages

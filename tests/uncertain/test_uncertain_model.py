"""Uncertain models: the LFT closed at any parameter values is the model built at those values.

The reference is the batched numpy builder (composite rigid bodies, satdyn.core.assembly); the
LFT is assembled by another route (sum of J^T M J with LFT algebra, satdyn.core.lft_assembly).
"""

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from numpy.testing import assert_allclose

import satdyn
from satdyn.analysis import feedback
from satdyn.description.uncertain import UncertainReal
from satdyn.errors import DescriptionError, ModelError
from satdyn.uncertain import uncertain_model

EXAMPLE_FILES = ["Spacecraft1.yaml", "Spacecraft2.yaml", "Spacecraft3.yaml", "Spacecraft4.yaml",
                 "Spacecraft5.yaml", "FOUR_CMGs.yaml", "SpaceRoboticArm.yaml", "TwoLinkArm.yaml",
                 "Exercise_SpaceRoboticArm.yaml"]
# above the inverse model's double pole at s = 0 of the gyroscopic examples, whose numerical
# splitting (about 1e-5 rad/s) limits any two realisations' agreement near s = 0
OMEGA = np.logspace(-0.5, 2.0, 9)


def with_uncertainty(sc):
    """The example with one parameter of every kind it has: masses, inertia, anchor, joint angle,
    centre of mass, modal frequency, damping and participation, spin rate."""
    u = {}

    def add(path, nominal, name, **spread):
        u[path] = UncertainReal(name=name, nominal=nominal, **spread)

    add("hub.mass", sc.hub.mass, "hub_m", percentage=10)
    add("hub.inertia.xy", sc.hub.inertia.xy, "hub_ixy", plusminus=0.5)

    def walk(appendages, prefix, depth):
        for i, a in enumerate(appendages):
            p = f"{prefix}appendages[{i}]"
            if i == 0 and depth == 0:
                add(p + ".anchor[0]", a.anchor[0], "px", range=[a.anchor[0] - 0.05, a.anchor[0] + 0.1])
            if a.joint.type == "revolute" and not any(k.endswith("joint.angle") for k in u):
                add(p + ".joint.angle", a.joint.angle, "q", range=[a.joint.angle - 20, a.joint.angle + 30])
            b = a.body
            if b.type == "flexible" and not any("frequencies" in k for k in u):
                add(p + ".body.modes.frequencies[0]", b.modes.frequencies[0], "w1", percentage=10)
                add(p + ".body.modes.damping[0]", b.modes.damping[0], "z1", percentage=[-50, 20])
                add(p + ".body.modes.participation[0][2]", b.modes.participation[0][2], "l1", plusminus=0.05)
            if b.type == "spinner" and not any("spin_rate" in k for k in u):
                add(p + ".body.spin_rate", b.spin_rate, "spin", percentage=5)
            if b.type in ("rigid", "flexible") and not any("cg[1]" in k for k in u):
                add(p + ".body.cg[1]", b.cg[1], "cy", plusminus=0.1)
            if b.type == "assembly":
                walk(b.appendages, p + ".body.", depth + 1)

    walk(sc.appendages, "", 0)
    return satdyn.Spacecraft.model_validate({**sc.model_dump(exclude={"uncertain"}), "uncertain": u})


def assert_lft_matches_builds(um, values, models=("inverse", "direct")):
    for model in models:
        us = um.lft(model)
        batch = um.batch(values)
        ref = batch.evalfr(1j * OMEGA, model)
        for k, v in enumerate(values):
            got = us.close(v).frequency_response(OMEGA).frdata
            scale = np.abs(ref[k]).max(axis=(0, 1))
            # 1e-8: FOUR_CMGs' gimbals (J_g = 0.001 kg m^2 next to a 5 kg m^2 platform, 5 N m s
            # rotors) give ||B|| ~ 1e3; two realisations agree to ~1e-9 at the lowest frequency
            assert np.all(np.abs(got - ref[k]).max(axis=(0, 1)) <= 1e-8 * scale), (model, k)


@pytest.mark.parametrize("name", EXAMPLE_FILES)
def test_lft_closed_anywhere_in_the_box_is_the_model_built_there(name, examples):
    um = uncertain_model(with_uncertainty(satdyn.load(examples / name)))
    values = np.vstack([um.random_values(3, seed=7), um.vertex_values()[[0, -1]]])
    assert_lft_matches_builds(um, values)
    props = um.mass_properties_lft()
    batch = um.batch(values)
    for k, v in enumerate(values):
        assert_allclose(props["total_mass"].evaluate(v)[0, 0], batch.total_mass[k], rtol=1e-12)
        assert_allclose(props["total_cg"].evaluate(v)[:, 0], batch.total_cg[k], rtol=1e-10, atol=1e-12)
        inertia = batch.inertia_at_cg[k]
        assert_allclose(props["inertia_at_cg"].evaluate(v), inertia, atol=1e-10 * np.abs(inertia).max())


@settings(max_examples=15, deadline=None)
@given(d=st.lists(st.floats(-1, 1), min_size=9, max_size=9))
def test_spacecraft1u_lft_at_random_normalised_points(d):
    um = uncertain_model(satdyn.EXAMPLES / "Spacecraft1u.yaml")
    values = um.denormalise(np.array(d))
    assert_allclose(um.normalise(values), d, atol=1e-12)
    assert_lft_matches_builds(um, values[None, :], models=("inverse",))


def test_spacecraft1u_lists_the_guides_nine_blocks_once_each_in_the_centre_of_mass():
    um = uncertain_model(satdyn.EXAMPLES / "Spacecraft1u.yaml")
    assert sorted(um.names) == ["MB_m", "SA1_CGx", "SA1_Px", "SA1_Py", "SA1_m", "SA2_CGy", "SA2_Py",
                                "SA2_Pz", "SA2_m"]
    cg = um.mass_properties_lft()["total_cg"]
    assert cg.lft.shape == (3, 1)
    assert set(cg.counts.values()) == {1}   # "1 occurrences" each, as the guide's session prints
    assert_allclose(cg.nominal[:, 0], um.nominal.total_cg, atol=1e-14)
    assert "MB_m: nominal 100, variability [-10, 10] %" in cg.describe()[0]


def test_nominal_of_the_lft_is_the_nominal_model(examples):
    um = uncertain_model(examples / "Spacecraft1u.yaml")
    us = um.lft("inverse")
    assert us.n_states == um.nominal.structure.n_states
    ref = um.nominal.frequency_response(OMEGA).frdata
    assert_allclose(us.nominal.frequency_response(OMEGA).frdata, ref, rtol=1e-9, atol=1e-12)
    assert us.inputs == um.nominal.force_names and us.outputs == um.nominal.acceleration_names


def test_generalized_plant_closed_by_feedback_is_the_model(examples):
    um = uncertain_model(examples / "Spacecraft1u.yaml")
    us = um.lft("inverse")
    m = us.generalized_plant()
    r = sum(us.counts.values())
    d = um.normalise(um.random_values(1, seed=3)[0])
    delta = np.diag(np.concatenate([np.full(us.counts[p.name], d[k]) for k, p in enumerate(um.parameters)]))
    closed = feedback(m, delta, list(range(r)), list(range(r)), sign=+1)[r:, r:]
    ref = us.close(normalised=d).frequency_response(OMEGA).frdata
    assert_allclose(closed.frequency_response(OMEGA).frdata, ref, rtol=1e-9, atol=1e-12)
    assert m.input_labels[0] == f"{um.parameters[0].name}_w1"


def test_an_uncertain_angle_may_cross_180_degrees(examples):
    sc = satdyn.load(examples / "Spacecraft2.yaml")
    u = {"appendages[0].joint.angle": UncertainReal(name="tilt", nominal=170, range=[90, 300])}
    um = uncertain_model(sc.model_copy(update={"uncertain": u}))
    p = um.parameters[0]
    assert p.angle
    assert_allclose(p.denormalise([-1, 0, 1]), [90, 170, 300])
    assert_lft_matches_builds(um, np.array([[95.0], [180.0], [250.0], [299.0]]))


def test_values_by_name_and_errors(examples):
    um = uncertain_model(examples / "Spacecraft1u.yaml")
    m = um.model_at({"MB_m": 110.0})
    assert m.total_mass == pytest.approx(180.0)
    with pytest.raises(ModelError, match=r"unknown uncertain parameters \['MB_mass'\]"):
        um.values({"MB_mass": 1.0})
    with pytest.raises(ModelError, match="must end with one entry per parameter"):
        um.batch(np.zeros((4, 3)))


@pytest.mark.parametrize("at", ["O", "B", "Solar Array", [0.5, -0.2, 0.1]])
def test_lft_at_other_reference_points(examples, at):
    um = uncertain_model(satdyn.load(examples / "Spacecraft1u.yaml"), at=at)
    assert_lft_matches_builds(um, um.random_values(2, seed=11))


def test_documented_repetition_counts(examples):
    """The counts docs/uncertainty.md gives (at G, a position takes the repetitions it takes at O)."""
    sc = satdyn.load(examples / "Spacecraft2.yaml")
    u = {"appendages[0].joint.angle": UncertainReal(name="q", nominal=10, plusminus=20),
         "hub.mass": UncertainReal(name="m", nominal=100, percentage=10)}
    sc = sc.model_copy(update={"uncertain": u})
    assert uncertain_model(sc, at="O").lft("inverse").counts == {"q": 8, "m": 3}
    assert uncertain_model(sc).lft("inverse").counts == {"q": 12, "m": 9}
    um = uncertain_model(examples / "Spacecraft1u.yaml")
    assert um.lft("inverse").counts == {"MB_m": 9, "SA1_Px": 4, "SA1_Py": 4, "SA1_m": 9, "SA1_CGx": 6,
                                        "SA2_Py": 4, "SA2_Pz": 4, "SA2_m": 9, "SA2_CGy": 4}
    assert um.mass_properties_lft()["inertia_at_cg"].counts == {
        "MB_m": 3, "SA1_Px": 4, "SA1_Py": 4, "SA1_m": 3, "SA1_CGx": 4, "SA2_Py": 4, "SA2_Pz": 4, "SA2_m": 3,
        "SA2_CGy": 4}

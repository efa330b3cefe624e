"""Repetition counts of the shipped uncertain examples against the fewest an exact LFT allows.

For each parameter alone (the others held at one random point of the box), the bound is the
McMillan degree in d of the model built by the batched numpy builder at sampled values: the rank
of a Loewner matrix (tests/reference/loewner.py). It does not use the LFT. The LFT is exact, so
its count can never be below the bound; where satdyn's construction reaches the bound the test
says so, and where it does not (the masses in the model at G) the gap is the documented one.
"""

from functools import cache

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from numpy.testing import assert_allclose
from reference.loewner import loewner_rank

import satdyn
from satdyn.description.uncertain import UncertainReal
from satdyn.uncertain import uncertain_model

S = np.array([0.7j])            # a frequency where no pole of any example sits
OMEGA = np.logspace(-0.5, 2.0, 7)


@cache
def case(name: str):
    """The shipped uncertain examples: Spacecraft1u, FOUR_CMGs with its spin rates or gimbal angles."""
    if name == "Spacecraft1u":
        return uncertain_model(satdyn.EXAMPLES / "Spacecraft1u.yaml")
    if name == "Spacecraft2 tilt":         # an angle, and a centre of mass in the turned frame below it
        sc = satdyn.load(satdyn.EXAMPLES / "Spacecraft2.yaml")
        u = {"appendages[0].joint.angle": UncertainReal(name="tilt", nominal=10.0, range=[-10, 40]),
             "appendages[0].body.cg[1]": UncertainReal(name="cy", nominal=sc.appendages[0].body.cg[1], plusminus=0.1)}
        return uncertain_model(sc.model_copy(update={"uncertain": u}))
    sc = satdyn.load(satdyn.EXAMPLES / "FOUR_CMGs.yaml")
    if name == "FOUR_CMGs spin rates":     # as in docs/robust-workflow.md
        u = {f"appendages[{k}].body.appendages[0].body.spin_rate":
             UncertainReal(name=f"spin{k + 1}", nominal=3964.513, percentage=10) for k in range(4)}
    else:                                  # "FOUR_CMGs gimbal angles"
        u = {f"appendages[{k}].joint.angle": UncertainReal(name=f"gimbal{k + 1}", nominal=0.0, plusminus=30)
             for k in range(4)}
    return uncertain_model(sc.model_copy(update={"uncertain": u}))


#: (count, bound) of the parameters whose count is above the bound, in the inverse model at G
GAPS = {("Spacecraft1u", "MB_m"): (9, 7), ("Spacecraft1u", "SA1_m"): (9, 7), ("Spacecraft1u", "SA2_m"): (9, 7)}
#: the same for the inertia at G: each mass 3 against 2
INERTIA_GAPS = {("Spacecraft1u", m): (3, 2) for m in ("MB_m", "SA1_m", "SA2_m")}

CASES = [(c, p) for c in ("Spacecraft1u", "FOUR_CMGs spin rates", "FOUR_CMGs gimbal angles", "Spacecraft2 tilt")
         for p in {"Spacecraft1u": ["MB_m", "SA1_Px", "SA1_Py", "SA1_m", "SA1_CGx", "SA2_Py", "SA2_Pz", "SA2_m",
                                    "SA2_CGy"],
                   "Spacecraft2 tilt": ["tilt", "cy"],
                   "FOUR_CMGs spin rates": ["spin1", "spin2", "spin3", "spin4"],
                   "FOUR_CMGs gimbal angles": ["gimbal1", "gimbal2", "gimbal3", "gimbal4"]}[c]]


def bound(um, name: str, quantity, seed: int = 0) -> int:
    """The Loewner-rank bound of ``name`` in ``quantity`` (ModelBatch -> (n, p, q)), the others at random values."""
    k = um.names.index(name)
    others = np.random.default_rng(seed).uniform(-1, 1, len(um.names))

    def f(d):
        x = np.tile(others, (len(d), 1))
        x[:, k] = d
        return quantity(um.batch(um.denormalise(x)))

    return loewner_rank(f)


@pytest.mark.parametrize(("example", "name"), CASES)
def test_inverse_model_count_is_the_loewner_bound(example, name):
    um = case(example)
    count = um.lft("inverse").counts[name]
    b = bound(um, name, lambda batch: batch.evalfr(S, "inverse")[..., 0])
    assert b <= count          # an exact LFT cannot do better; a larger "bound" would be a wrong rank
    assert (count, b) == GAPS.get((example, name), (b, b))


@pytest.mark.parametrize("name", ["MB_m", "SA1_Px", "SA1_m", "SA1_CGx", "SA2_Pz"])
def test_inertia_at_g_count_is_the_loewner_bound(name):
    um = case("Spacecraft1u")
    count = um.mass_properties_lft()["inertia_at_cg"].counts[name]
    b = bound(um, name, lambda batch: batch.inertia_at_cg)
    assert b <= count
    assert (count, b) == INERTIA_GAPS.get(("Spacecraft1u", name), (b, b))


def test_the_bound_sees_what_the_guide_says_of_the_inertia_at_g():
    """I_G = C - (*u)^T (*u) / (M0 + m) has degree 2 in a mass, and is affine in an inertia term."""
    um = case("Spacecraft1u")
    assert bound(um, "SA1_m", lambda batch: batch.inertia_at_cg) == 2
    assert bound(um, "SA1_m", lambda batch: batch.total_mass[:, None, None]) == 1


def _worst_error(um, normalised: np.ndarray) -> float:
    """Largest error of the closed LFT against the builder, relative to each response's largest entry."""
    values = um.denormalise(normalised)
    worst = 0.0
    for model in ("inverse", "direct"):
        us = um.lft(model)
        ref = um.batch(values).evalfr(1j * OMEGA, model)
        for k, v in enumerate(values):
            got = us.close(v).frequency_response(OMEGA).frdata
            worst = max(worst, float((np.abs(got - ref[k]).max(axis=(0, 1)) / np.abs(ref[k]).max(axis=(0, 1))).max()))
    return worst


@pytest.mark.parametrize("example", ["Spacecraft1u", "FOUR_CMGs spin rates", "FOUR_CMGs gimbal angles", "Spacecraft2 tilt"])
def test_the_smaller_lfts_are_exact_at_the_corners(example):
    um = case(example)
    corners = np.array(np.meshgrid(*[[-1.0, 1.0]] * len(um.names))).reshape(len(um.names), -1).T
    # the gimbals' inverse model: a 1e-3 kg m^2 gimbal inertia under 5 N m s rotors (||B|| ~ 1e3)
    tol = 1e-8 if example == "FOUR_CMGs gimbal angles" else 1e-10
    assert _worst_error(um, corners[:: max(1, len(corners) // 6)]) < tol


@settings(max_examples=6, deadline=None)
@given(example=st.sampled_from(["Spacecraft1u", "FOUR_CMGs spin rates", "FOUR_CMGs gimbal angles", "Spacecraft2 tilt"]),
       seed=st.integers(0, 2**31))
def test_the_smaller_lfts_are_exact_anywhere_in_the_box(example, seed):
    um = case(example)
    d = np.random.default_rng(seed).uniform(-1, 1, (2, len(um.names)))
    tol = 1e-8 if example == "FOUR_CMGs gimbal angles" else 1e-10
    assert _worst_error(um, d) < tol


@pytest.mark.parametrize(("low", "high", "factor"), [(-20, 40, 2), (90, 179.9, 2), (90, 180, 4), (170, 300, 4),
                                                      (-180, 10, 4), (350, 530, 2), (-300, -200, 2)])
def test_an_angle_goes_through_its_half_angle_unless_the_range_reaches_180_degrees(low, high, factor):
    from satdyn.uncertain.parameters import Parameter

    p = Parameter(UncertainReal(name="q", nominal=(low + high) / 2, range=[low, high]), ("x.joint.angle",),
                  angle=True)
    assert p.angle_factor == factor
    values = np.linspace(low, high, 7)
    assert_allclose(p.denormalise(p.normalise(values)), values, rtol=1e-12, atol=1e-9)
    assert_allclose(p.normalise([low, (low + high) / 2, high]), [-1, 0, 1], atol=1e-12)

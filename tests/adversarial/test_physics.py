"""Nothing invalid is accepted: the numeric domain, booleans, and the box of the
uncertain parameters, checked when the description is validated."""

from __future__ import annotations

import copy

import numpy as np
import pytest
import yaml

import satdyn
from satdyn.description.loading import validate
from satdyn.errors import DescriptionError, ModelError
from satdyn.uncertain import uncertain_model

HUB = {"name": "Hub", "mass": 100.0, "inertia": {"xx": 10.0, "yy": 12.0, "zz": 14.0}}
SC1 = yaml.safe_load((satdyn.EXAMPLES / "Spacecraft1.yaml").read_text())


def _problems(data) -> list[str]:
    with pytest.raises(DescriptionError) as info:
        validate(data)
    return [str(p) for p in info.value.problems]


@pytest.mark.parametrize("field, value, message", [
    ("mass", True, "must be a number, not true/false"),
    ("mass", "100", "must be a number"),
    ("mass", 1e13, "outside the numeric domain"),
    ("mass", float("inf"), "finite"),
    ("cg", [0, 0, 1e200], "outside the numeric domain"),
    ("cg", [0, False, 0], "not true/false"),
])
def test_hub_numbers(field, value, message):
    assert any(message in p for p in _problems({"hub": {**HUB, field: value}}))


@pytest.mark.parametrize("path, value", [
    (("body", "modes", "frequencies", 0), 1e160), (("body", "modes", "damping", 0), 1e308),
    (("anchor", 0), 1e200), (("body", "modes", "participation", 0, 0), -1e15),
])
def test_overflowing_physics_is_refused_at_validation(path, value):
    data = copy.deepcopy(SC1)
    target = data["appendages"][0]
    for part in path[:-1]:
        target = target[part]
    target[path[-1]] = value
    assert any("outside the numeric domain" in p for p in _problems(data))


def test_ill_conditioned_inertia_says_so():
    problems = _problems({"hub": {**HUB, "inertia": {"xx": 1.0, "yy": 1.0, "zz": 1e-11}}})
    assert any("too ill-conditioned" in p and "condition number" in p for p in problems)


def _uncertain(spec_mass=None, **body):
    data = copy.deepcopy(SC1)
    if spec_mass is not None:
        data["appendages"][0]["body"]["mass"] = spec_mass
    data["appendages"][0]["body"].update(body)
    return data


def test_a_mass_at_plus_minus_200_percent_is_refused():
    data = {"hub": {**HUB, "mass": {"name": "MB_m", "nominal": 100, "percentage": 200}}}
    (problem,) = _problems(data)
    assert "hub.mass: the uncertain range leaves the physical domain: at MB_m = -100" in problem


def test_an_inertia_range_breaking_the_triangle_inequality_is_refused():
    inertia = {"xx": 10.0, "yy": 12.0, "zz": {"name": "MB_Izz", "nominal": 14, "range": [13, 30]}}
    (problem,) = _problems({"hub": {**HUB, "inertia": inertia}})
    assert "hub: the uncertain box leaves the physical domain: at its corner MB_Izz = 30 (high)" in problem


def test_spinner_radial_inertia_range_is_checked_at_its_corners():
    wheel = {"name": "Wheel", "anchor": [0, 0, 0],
             "body": {"type": "spinner", "mass": 1, "spin_rate": 100, "spin_inertia": 0.02,
                      "radial_inertia": {"name": "W_Ir", "nominal": 0.011, "range": [0.009, 0.02]}}}
    (problem,) = _problems({"hub": HUB, "appendages": [wheel]})
    assert "at its corner W_Ir = 0.009 (low)" in problem and "2 I_r >= I_w" in problem


def _smallest_valid_mass(data) -> float:
    """The least mass of the first appendage that the plain validation (no box) accepts, by bisection."""
    low, high = 1e-3, SC1["appendages"][0]["body"]["mass"]
    for _ in range(50):
        mid = 0.5 * (low + high)
        try:
            validate(_uncertain(mid))
            high = mid
        except DescriptionError:
            low = mid
    return high


def test_residual_mass_box_agrees_with_the_plain_validation():
    """Independent route: the corners' check against the validator of one description, bisected."""
    threshold = _smallest_valid_mass(SC1)
    nominal = SC1["appendages"][0]["body"]["mass"]
    ok = _uncertain({"name": "SA_m", "nominal": nominal, "range": [threshold * 1.001, nominal * 2]})
    validate(ok)
    bad = _uncertain({"name": "SA_m", "nominal": nominal, "range": [threshold * 0.999, nominal * 2]})
    (problem,) = _problems(bad)
    assert "appendages[0].body: the uncertain box leaves the physical domain: at its corner SA_m" in problem
    assert "residual mass" in problem


def test_the_nominal_of_an_uncertain_entry_must_be_the_number_at_its_path():
    data = {"hub": HUB, "uncertain": {"hub.mass": {"name": "m", "nominal": 90, "percentage": 5}}}
    (problem,) = _problems(data)
    assert "hub.mass: the nominal value of 'm' (90) differs from the number at this path (100)" in problem
    (problem,) = _problems({"hub": HUB, "uncertain": {"hub.mass": 5}})
    assert "hub.mass: must be an uncertain number" in problem


@pytest.mark.parametrize("value", [-1000.0, float("nan"), 111.0])
def test_closing_outside_the_box_is_refused(value):
    um = uncertain_model(satdyn.EXAMPLES / "Spacecraft1u.yaml")
    with pytest.raises(ModelError, match="MB_m"):
        um.lft().close({"MB_m": value})
    assert np.isfinite(um.lft().close({"MB_m": 105.0}).A).all()


def test_the_examples_are_all_still_valid():
    for path in sorted(satdyn.EXAMPLES.glob("*.yaml")):
        satdyn.load(path)

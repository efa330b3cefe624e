"""Bad descriptions give one clear problem per mistake, with its field path, all at once."""

from __future__ import annotations

import copy

import numpy as np
import pytest

import satdyn
from satdyn import DescriptionError

GOOD = {
    "hub": {"name": "Platform", "mass": 100.0, "cg": [0, 0, 0], "inertia": {"xx": 10, "yy": 12, "zz": 14}},
    "appendages": [
        {"name": "Panel", "anchor": [0, 1, 0],
         "body": {"type": "flexible", "mass": 5.0, "cg": [0, 0.5, 0], "inertia": {"xx": 1, "yy": 0.2, "zz": 1},
                  "modes": {"participation": [[0, 0, 1.0, 0.5, 0, 0]], "frequencies": [3.0], "damping": [0.01]}}},
        {"name": "Wheel", "anchor": [0, 0, 0.2],
         "body": {"type": "spinner", "mass": 2.0, "spin_rate": 100, "spin_inertia": 0.02, "radial_inertia": 0.011}},
    ],
}


def mutated(**changes):
    """GOOD with ``path=value`` changes; the path uses '__' between keys and list indices."""
    data = copy.deepcopy(GOOD)
    for path, value in changes.items():
        keys = [int(k) if k.isdigit() else k for k in path.split("__")]
        target = data
        for k in keys[:-1]:
            target = target[k]
        target[keys[-1]] = value
    return data


def problems(data) -> list[str]:
    with pytest.raises(DescriptionError) as info:
        satdyn.validate(data, source="sat.yaml")
    return [str(p) for p in info.value.problems]


def test_good_description_is_accepted():
    sc = satdyn.validate(GOOD)
    assert [a.name for a in sc.appendages] == ["Panel", "Wheel"]


@pytest.mark.parametrize(
    ("changes", "expected"),
    [
        ({"hub__mass": 0.0}, r"hub\.mass: Input should be greater than 0; got 0\.0"),
        ({"hub__mass": float("nan")}, r"hub\.mass: .*finite"),
        ({"hub__inertia": {"xx": 1, "yy": 1, "zz": 3}}, r"hub\.inertia: .*triangle inequality"),
        ({"hub__inertia": {"xx": 1, "yy": 1, "zz": 1, "xy": 2}},
         r"hub\.inertia: inertia must be positive definite; smallest principal moment -1 .*products of inertia"),
        ({"appendages__0__anchor": [0, 1]}, r"appendages\[0\]\.anchor: .*at least 3"),
        ({"appendages__0__orientation": [[1, 0, 0], [0, 1, 0], [0, 0, -1]]},
         r"appendages\[0\]\.orientation: orientation must be a proper rotation"),
        ({"appendages__0__orientation": [[1, 0.1, 0], [0, 1, 0], [0, 0, 1]]},
         r"appendages\[0\]\.orientation: orientation must be a rotation matrix"),
        ({"appendages__0__joint": {"type": "revolute", "axis": [0, 0, 0]}},
         r"appendages\[0\]\.joint\.axis: the joint axis must not be zero"),
        ({"appendages__0__joint": {"type": "hinge"}}, r"appendages\[0\]\.joint: 'type' must be one of"),
        ({"appendages__0__body__modes__participation": [[0, 0, 1.0, 0.5, 0]]},
         r"appendages\[0\]\.body\.modes\.participation\[0\]: .*at least 6"),
        ({"appendages__0__body__modes__frequencies": [3.0, 4.0]},
         r"appendages\[0\]\.body\.modes: frequencies has 2 entries for 1 modes"),
        ({"appendages__0__body__modes__frequencies": [-3.0]},
         r"appendages\[0\]\.body\.modes\.frequencies\[0\]: Input should be greater than 0; got -3\.0"),
        ({"appendages__0__body__modes__damping": [-0.1]},
         r"appendages\[0\]\.body\.modes\.damping\[0\]: .*greater than or equal to 0"),
        ({"appendages__0__body__modes__participation": [[0, 0, 3.0, 0.5, 0, 0]]},
         r"appendages\[0\]\.body: modal data are inconsistent with the body's mass: the residual mass"),
        ({"appendages__1__body__spin_inertia": 0.03},
         r"appendages\[1\]\.body: inertia is not physically realisable: .*2 I_r >= I_w"),
        ({"appendages__1__name": "Panel"}, r"appendages: duplicate appendage name 'Panel'"),
        ({"appendages__0__body__appendages": [{"name": "Box", "anchor": [0, 0, 0],
                                               "body": {"type": "rigid", "mass": 1.0,
                                                        "inertia": {"xx": 1, "yy": 1, "zz": 1}}}]},
         r"appendages\[0\]\.body: give either anchor or port|appendages\[0\]\.body: appendages\[0\]\.port: required"),
        ({"appendages__1__body__appendages": []},
         r"appendages\[1\]\.body: a spinning body cannot carry appendages"),
        ({"hub__massa": 3}, r"hub\.massa: unknown key 'massa' \(did you mean 'mass'\?\)"),
        ({"appendages__0__orientation": {"axis": [0, 0, 1]}}, r"axis-angle orientation needs both"),
    ],
)
def test_each_mistake_is_reported_with_its_path(changes, expected):
    found = problems(mutated(**changes))
    assert any(__import__("re").search(expected, p) for p in found), found
    assert all(p.startswith("sat.yaml: ") for p in found)


def test_all_problems_are_reported_at_once():
    found = problems(mutated(hub__mass=-1.0, appendages__1__body__radial_inertia=-1,
                             appendages__0__anchor=[0, 1]))
    assert len(found) == 3


def test_missing_fields_are_named():
    data = mutated()
    del data["hub"]["inertia"]
    del data["appendages"][0]["body"]["modes"]
    found = problems(data)
    assert "sat.yaml: hub.inertia: is required" in found
    assert "sat.yaml: appendages[0].body.modes: is required" in found


def test_error_message_is_one_line_per_problem():
    with pytest.raises(DescriptionError) as info:
        satdyn.validate(mutated(hub__mass=-1.0, hub__cg=[0, 0]), source="sat.yaml")
    lines = str(info.value).splitlines()
    assert lines[0] == "2 problems in the spacecraft description:"
    assert len(lines) == 3


def test_description_error_is_a_value_error():
    with pytest.raises(ValueError):
        satdyn.validate(mutated(hub__mass=-1.0))


def test_orientation_forms_agree():
    a = satdyn.validate(mutated(appendages__0__orientation={"axis": [0, 0, 1], "angle": 90}))
    b = satdyn.validate(mutated(appendages__0__orientation={"dcm": [[0, -1, 0], [1, 0, 0], [0, 0, 1]]}))
    np.testing.assert_allclose(a.appendages[0].orientation, b.appendages[0].orientation, atol=1e-15)


def test_tilt_applies_after_the_orientation():
    sc = satdyn.validate(mutated(appendages__0__orientation={"axis": [1, 0, 0], "angle": 90},
                                 appendages__0__joint={"type": "revolute", "axis": [0, 0, 1], "angle": 30}))
    expected = satdyn.rotation_matrix([1, 0, 0], 90) @ satdyn.rotation_matrix([0, 0, 1], 30)
    np.testing.assert_allclose(sc.appendages[0].frame, expected, atol=1e-15)


def test_participation_at_cg_is_moved_to_the_anchor():
    data = mutated(appendages__0__body__modes__reference="cg")
    body = satdyn.validate(data).appendages[0].body
    la = np.array(GOOD["appendages"][0]["body"]["modes"]["participation"])
    tau_ap = satdyn.kinematic_model([0, 0.5, 0], [0, 0, 0])  # maps the twist at P to the twist at A
    np.testing.assert_allclose(body.participation_at_anchor(), la @ tau_ap)


def test_descriptions_are_immutable():
    sc = satdyn.validate(GOOD)
    with pytest.raises(Exception):
        sc.hub.mass = 3.0

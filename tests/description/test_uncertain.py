"""Uncertain numbers in descriptions: the forms, where they may go, and the errors."""

import re
import shutil

import numpy as np
import pytest

import satdyn
from satdyn.description.loading import dump_yaml, loads
from satdyn.description.uncertain import UncertainReal
from satdyn.errors import DescriptionError
from satdyn.uncertain import uncertain_model

BASE = """\
name: U
hub:
  name: Platform
  mass: {mass}
  inertia: {{xx: 150, yy: 100, zz: 120}}
appendages:
  - name: Box
    anchor: [0, 1, 0]
    orientation: {orientation}
    joint: {{type: revolute, angle: {angle}}}
    body: {{type: rigid, mass: 5, inertia: {{xx: 1, yy: 1, zz: 1}}}}
"""


def sat(mass="100", orientation="{axis: [0, 0, 1], angle: 90}", angle="10", extra=""):
    return BASE.format(mass=mass, orientation=orientation, angle=angle) + extra


def test_the_three_forms_and_their_ranges():
    sc = loads(sat(mass="{name: m, nominal: 100, percentage: [-5, 10]}",
                   angle="{name: q, nominal: 10, plusminus: 5}"))
    assert sc.hub.mass == 100.0 and sc.appendages[0].joint.angle == 10.0   # the nominal values
    m, q = sc.uncertain["hub.mass"], sc.uncertain["appendages[0].joint.angle"]
    assert (m.low, m.high) == pytest.approx((95.0, 110.0))
    assert (q.low, q.high) == (5.0, 15.0)
    r = UncertainReal(name="x", nominal=-1.0, percentage=10)
    assert (r.low, r.high) == pytest.approx((-1.1, -0.9))


def test_dump_and_reload_keep_the_parameters():
    sc = loads(sat(mass="{name: m, nominal: 100, range: [90, 120]}"))
    again = loads(dump_yaml(sc))
    assert again == sc and again.uncertain["hub.mass"].range == (90.0, 120.0)


def test_the_uncertain_section_by_path():
    sc = loads(sat(extra="uncertain:\n  appendages[0].body.mass: {name: m5, nominal: 5, percentage: 20}\n"))
    assert sc.uncertain["appendages[0].body.mass"].name == "m5"


@pytest.mark.parametrize("mass, message", [
    ("{name: m, nominal: 100}", "give exactly one of 'percentage', 'range' or 'plusminus'"),
    ("{name: m, nominal: 100, percentage: 5, range: [90, 110]}", "got percentage and range"),
    ("{name: m, nominal: 100, range: [101, 110]}", "must contain the nominal value strictly inside"),
    ("{name: 2m, nominal: 100, percentage: 5}", "a parameter name is a letter followed by"),
    ("{name: m, nominal: 100, pct: 5}", "unknown key 'pct' of an uncertain number"),
    ("{name: m, nominal: 0, percentage: 5}", "must contain the nominal value strictly inside"),
    ("{name: m, nominal: 100, percentage: -10}", "a single percentage is the symmetric spread and must be > 0"),
    ("{name: m, nominal: 100, plusminus: 0}", "a single plusminus is the symmetric spread and must be > 0"),
])
def test_bad_specifications_name_the_field(mass, message):
    with pytest.raises(DescriptionError, match=message) as err:
        loads(sat(mass=mass), source="u.yaml")
    assert err.value.problems[0].path.startswith("hub.mass")
    assert err.value.problems[0].line == 4


def test_rotations_are_not_parameters_but_joint_angles_are():
    with pytest.raises(DescriptionError, match="orientations are not parameters"):
        loads(sat(extra="uncertain:\n  appendages[0].orientation[0][0]: {name: t, nominal: 0, plusminus: 1}\n"))
    with pytest.raises(DescriptionError, match="joint axes are not parameters"):
        loads(sat(extra="uncertain:\n  appendages[0].joint.axis[0]: {name: t, nominal: 0, plusminus: 1}\n"))
    with pytest.raises(DescriptionError, match="must stay within"):
        loads(sat(angle="{name: q, nominal: 10, range: [-400, 20]}"))


def test_paths_that_name_no_number():
    for path, message in [("hub.masses", "names no field"), ("appendages[3].anchor[0]", "no item 3"),
                          ("hub.name", "not a number"), ("hub..mass", "not a field path")]:
        with pytest.raises(DescriptionError, match=message):
            loads(sat(extra=f"uncertain:\n  {path}: {{name: t, nominal: 1, plusminus: 1}}\n"))


def test_one_name_one_definition():
    text = sat(mass="{name: m, nominal: 100, percentage: 5}",
               extra="uncertain:\n  appendages[0].body.mass: {name: m, nominal: 5, percentage: 5}\n")
    with pytest.raises(DescriptionError, match="parameter 'm' is defined differently elsewhere"):
        loads(text)
    with pytest.raises(DescriptionError, match="made uncertain twice"):
        loads(sat(mass="{name: m, nominal: 100, percentage: 5}",
                  extra="uncertain:\n  hub.mass: {name: m, nominal: 100, percentage: 5}\n"))


def test_a_sub_file_used_four_times_shares_its_parameter(examples, tmp_path):
    for name in ("FOUR_CMGs.yaml", "dataCMG.yaml"):
        shutil.copy(examples / name, tmp_path / name)
    data = tmp_path / "dataCMG.yaml"
    spin = satdyn.load(examples / "dataCMG.yaml").appendages[0].body.spin_rate
    text, found = re.subn(r"spin_rate: [0-9.eE+-]+", f"spin_rate: {{name: Omega, nominal: {spin!r}, percentage: 2}}",
                          data.read_text())
    assert found == 1
    data.write_text(text)
    sc = satdyn.load(tmp_path / "FOUR_CMGs.yaml")
    assert len(sc.uncertain) == 4 and {p.name for p in sc.uncertain.values()} == {"Omega"}
    um = uncertain_model(sc)
    assert len(um.parameters) == 1 and len(um.parameters[0].paths) == 4
    batch = um.batch(np.array([[spin * 0.98], [spin * 1.02]]))
    assert np.all(np.diff(np.abs(batch.poles()).max(axis=-1)) > 0)   # faster wheels, faster gyroscopic modes


def test_description_errors_pickle_with_their_problems():
    """They travel back from Dask workers."""
    import pickle

    with pytest.raises(DescriptionError) as err:
        loads(sat(mass="{name: m, nominal: 100}"), source="u.yaml")
    back = pickle.loads(pickle.dumps(err.value))
    assert str(back) == str(err.value) and back.problems == err.value.problems and back.source == "u.yaml"

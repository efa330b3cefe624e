"""Flexible bodies from FE results and built-in beams in descriptions (YAML and Python)."""

from __future__ import annotations

import shutil
import sys
from pathlib import Path

import numpy as np
import pytest
from numpy.testing import assert_allclose

import satdyn
from satdyn.description.fe import flexible_body
from satdyn.fem import beam_modal_data
from satdyn.fem.f06 import read_f06

DATA = Path(__file__).resolve().parent.parent / "fem" / "data"
sys.path.insert(0, str(DATA))
from regenerate import SOLAR_ARRAY as W  # noqa: E402
from cli_runner import satdyn_command

HUB = "hub: {name: Platform, mass: 400, inertia: {xx: 300, yy: 320, zz: 280}}\n"


@pytest.fixture
def folder(tmp_path):
    for name in ("solar_array.f06", "solar_array.bdf"):
        shutil.copy(DATA / name, tmp_path / name)
    return tmp_path


def spacecraft(folder, body: str) -> satdyn.Spacecraft:
    path = folder / "sat.yaml"
    path.write_text(HUB + "appendages:\n  - name: Wing\n    anchor: [0, 0.8, 0]\n"
                    f"    orientation: {{axis: [0, 0, 1], angle: 90}}\n    body: {body}\n")
    return satdyn.load(path)


def beam_yaml(count=6, damping=0.005, mass="lumped"):
    return (f"{{type: beam, length: {W['length']}, elements: {W['elements']}, mass_per_length: {W['mu']}, "
            f"EA: {W['EA']}, EIy: {W['EIy']}, EIz: {W['EIz']}, GJ: {W['GJ']}, "
            f"polar_inertia_per_length: {W['polar']}, tip_mass: {W['tip_mass']}, mass: {mass}, "
            f"modes: {{count: {count}, damping: {damping}}}}}")


def test_a_flexible_body_read_from_an_f06(folder):
    sc = spacecraft(folder, "{type: flexible, modes: {file: solar_array.f06, count: 6, damping: 0.005}}")
    body = sc.appendages[0].body
    data = read_f06(DATA / "solar_array.f06")
    assert body.modes.count == 6 and body.modes.damping == [0.005] * 6
    assert_allclose(body.mass, data.rigid_mass[0, 0])
    assert_allclose(body.rigid_mass_at_anchor(), data.rigid_mass, atol=1e-9 * data.rigid_mass.max())
    assert_allclose(body.participation_at_anchor(), data.participation[:6])
    # the Python route builds the same body
    assert flexible_body(data.select(6), 0.005) == body


def test_selection_by_frequency_and_effective_mass_in_yaml(folder):
    # modes up to 30 Hz: the 6th carries 8.9 % of the R1 inertia, less than 10 %
    sc = spacecraft(folder, "{type: flexible, modes: {file: solar_array.f06, max_frequency_hz: 30, "
                            "min_fraction: 0.1, damping: [0.01, 0.01, 0.02, 0.02, 0.02]}}")
    hz = np.array(sc.appendages[0].body.modes.frequencies) / (2 * np.pi)
    assert_allclose(hz, read_f06(DATA / "solar_array.f06").frequencies_hz[:5], rtol=1e-12)
    assert sc.appendages[0].body.modes.damping == [0.01, 0.01, 0.02, 0.02, 0.02]


def test_the_same_wing_from_the_f06_and_built_in_gives_the_same_model(folder):
    from_f06 = satdyn.build_model(spacecraft(folder, "{type: flexible, modes: {file: solar_array.f06, count: 6, "
                                                     "damping: 0.005}}"))
    built_in = satdyn.build_model(spacecraft(folder, beam_yaml()))
    omega = np.logspace(0, 2.5, 200)
    assert_allclose(built_in.singular_values(omega), from_f06.singular_values(omega), rtol=1e-4)
    assert_allclose(built_in.total_mass, from_f06.total_mass, rtol=1e-9)


def test_a_beam_in_yaml_is_the_python_beam(folder):
    body = spacecraft(folder, beam_yaml(count=4, mass="consistent")).appendages[0].body
    data = beam_modal_data(W["length"], n_elements=W["elements"], mass_per_length=W["mu"], EA=W["EA"],
                           EIy=W["EIy"], EIz=W["EIz"], GJ=W["GJ"], polar_inertia_per_length=W["polar"],
                           tip_mass=W["tip_mass"], count=4)
    assert body == flexible_body(data, 0.005)
    plain = spacecraft(folder, "{type: beam, length: 2, mass_per_length: 1, EA: 1e7, EIy: 100, EIz: 100, "
                               "GJ: 50, polar_inertia_per_length: 0.001, modes: 3}").appendages[0].body
    assert plain.modes.count == 3 and plain.modes.damping == [0.0] * 3


@pytest.mark.parametrize("body, message", [
    ("{type: flexible, modes: {file: nowhere.f06}}",
     r"sat\.yaml:\d+:\d+: appendages\[0\]\.body\.modes\.file: file not found: .*nowhere\.f06"),
    ("{type: flexible, modes: {file: ../outside.f06}}",
     r"appendages\[0\]\.body\.modes\.file: .*outside"),
    ("{type: flexible, mass: 3, modes: {file: solar_array.f06}}",
     r"appendages\[0\]\.body\.mass: a flexible body read from a file takes only 'type', 'modes', 'ports' and 'appendages'"),
    ("{type: flexible, modes: {file: solar_array.f06, count: 40}}",
     r"appendages\[0\]\.body\.modes\.count: 40 modes asked; .*solar_array\.f06 has 12"),
    ("{type: flexible, modes: {file: solar_array.bdf}}",
     r"modes\.file: .*solar_array\.bdf: REAL EIGENVALUES: no REAL EIGENVALUES table"),
    ("{type: beam, length: 2, mass_per_length: 1, EA: 1e7, EIy: 100, GJ: 50}",
     r"appendages\[0\]\.body: beam: EIz: is required"),
    ("{type: beam, length: -2, EIz: 1}", r"appendages\[0\]\.body\.length: Input should be greater than 0; got -2"),
    ("{type: beam, length: 2, lenght: 3}", r"appendages\[0\]\.body\.lenght: unknown key 'lenght' \(did you mean 'length'\?\)"),
    ("{type: flexible, modes: {file: solar_array.f06, damping: [0.1, 0.2]}}",
     r"appendages\[0\]\.body\.modes\.damping: 2 ratios given for 12 modes kept"),
])
def test_bad_fe_bodies_get_clear_errors(folder, body, message):
    with pytest.raises(satdyn.DescriptionError, match=message):
        spacecraft(folder, body)


def test_a_body_that_cannot_be_read_is_reported_with_the_other_problems_of_the_file(folder):
    path = folder / "sat.yaml"
    path.write_text("hub: {name: Platform, mass: -400, inertia: {xx: 300, yy: 320, zz: 280}}\n"
                    "appendages:\n"
                    "  - name: Wing\n    body: {type: flexible, modes: {file: nowhere.f06}}\n"
                    "  - name: Mast\n    body: {type: beam, length: 2, lenght: 3}\n"
                    "  - name: Box\n    body: {type: rigid, mass: 5, inertia: {xx: 1, yy: 1, zz: 3}}\n"
                    "  - name: Arm\n    body: {type: assembly, file: missing.yaml}\n")
    with pytest.raises(satdyn.DescriptionError) as err:
        satdyn.load(path)
    paths = [p.path for p in err.value.problems]
    assert paths == ["hub.mass", "appendages[0].body.modes.file", "appendages[1].body.lenght",
                     "appendages[2].body.inertia", "appendages[3].body.file"], str(err.value)
    # nothing is reported from inside the bodies that could not be read (their raw keys are not fields)
    assert "file: file not found" in str(err.value) and "triangle" in str(err.value)


def test_satdyn_model_shows_the_effective_mass_table(folder):
    path = folder / "sat.yaml"
    path.write_text(HUB + "appendages:\n  - name: Wing\n    anchor: [0, 0.8, 0]\n"
                    "    body: {type: flexible, modes: {file: solar_array.f06, count: 4, damping: 0.005}}\n")
    run = satdyn_command("model", path)
    assert run.returncode == 0, run.stderr
    lines = run.stdout.splitlines()
    head = lines.index("Wing (appendages[0]): 4 cantilevered modes at P; effective masses in % of the rigid "
                       "mass at P (appendage frame)")
    first = lines[head + 2].split()
    fraction = read_f06(DATA / "solar_array.f06").effective_mass_fraction()[0, 1]
    assert first[:3] == ["1", "1.645", "0.005"] and float(first[4]) == pytest.approx(100 * fraction, abs=0.006)
    assert lines[head + 6].split()[0] == "sum"


def test_a_plate_in_yaml(folder):
    from satdyn.fem import plate_modal_data

    body = spacecraft(folder, "{type: plate, length: 1, width: 0.5, thickness: 0.002, E: 70e9, nu: 0.3, "
                              "rho: 2700, elements: [8, 4], modes: {count: 4, damping: 0.01}}").appendages[0].body
    data = plate_modal_data(1.0, 0.5, 0.002, E=70e9, nu=0.3, rho=2700, elements=(8, 4), count=4)
    expected = flexible_body(data, 0.01)
    assert_allclose(body.modes.participation, expected.modes.participation, atol=1e-15)
    assert_allclose(body.modes.frequencies, expected.modes.frequencies, rtol=1e-13)
    assert body.modes.damping == [0.01] * 4
    assert_allclose(body.mass, 2.7)

"""satdyn's op2 reader against pyNastran's readings, the f06 of the same run and the built-in models.

* pyNastran 1.4.1 (its own environment; tests/fem/data/op2_readings.py) read every op2
  fixture: eigenvalues, eigenvectors, constraint forces, grid point weight generator.
  satdyn's tables are the same numbers (single precision, exactly);
* the op2 and the f06 of the same MYSTRAN deck (cantilever, solar array) give the same
  modal data, to the f06's printed digits: the participation factors from the constraint
  forces at P (op2.py) equal the MODAL PARTICIPATION FACTORS table;
* the panel clamped along an edge: L_P from the constraint forces of 13 grids equals
  Phi^T M T from its eigenvectors and lumped masses, in all six directions (MYSTRAN's
  printed R1 column does not, see test_plate.py);
* the same wing read from the f06, from the op2 and built in gives the same satdyn model;
* a Simcenter Nastran f06 and a NASTRAN op2 of the same beam (pyNastran's models) agree:
  eigenvalues, grid point weight matrix, mode shapes (repeated eigenvalues: the same plane);
* NX's MEFFMASS matrices (MPFACS, MEFMASS, RBMASSS) read as pyNastran reads them; MPFACS
  equals L_P from the constraint forces;
* bad input: truncated, not an op2, 64-bit, missing tables, not mass-normalised modes.
"""

from __future__ import annotations

import json
import shutil
import struct
import sys
from pathlib import Path

import numpy as np
import pytest
from numpy.testing import assert_allclose, assert_array_equal

import satdyn
from satdyn.errors import FEError
from satdyn.fem import beam_modal_data, plate_modal_data, read_f06, read_op2, read_results
from satdyn.fem.cantilever import rigid_motions
from satdyn.fem.op2 import parse_op2

DATA = Path(__file__).resolve().parent / "data"
sys.path.insert(0, str(DATA))
from regenerate import CANTILEVER, PLATE, SOLAR_ARRAY as W  # noqa: E402

OP2 = ["cantilever", "solar_array", "plate", "nastran_beam_modes", "nx_meffmass_rod"]


def readings(name):
    return json.loads((DATA / f"{name}.op2.json").read_text())


@pytest.mark.parametrize("name", OP2)
def test_the_tables_are_pynastrans_readings(name):
    ref = readings(name)
    t = parse_op2((DATA / f"{name}.op2").read_bytes(), name)
    if "lama" in ref:
        assert_array_equal(t.lama[:, 0], ref["lama"]["modes"])
        assert_array_equal(t.lama[:, 2], ref["lama"]["eigenvalues"])
        assert_array_equal(t.lama[:, 5], ref["lama"]["generalized_mass"])
    else:
        assert t.lama is None
    for table, ours in (("eigenvectors", t.eigenvectors), ("spc_forces", t.spc_forces)):
        if table not in ref:
            assert not ours
            continue
        r = ref[table]
        assert sorted(ours) == r["modes"]
        k = len(r["grids"])
        for i, mode in enumerate(r["modes"]):
            eigenvalue, ids, values = ours[mode]
            assert eigenvalue == np.float32(r["eigenvalues"][i])
            assert_array_equal(ids[:k], r["grids"])
            assert_array_equal(values[:k], r["values"][i])
    if "gpwg" in ref:
        assert t.gpwg_reference == ref["gpwg"]["reference_point"]
        assert_array_equal(t.gpwg, ref["gpwg"]["MO"])
    else:
        assert t.gpwg is None
    assert sorted(t.matrices) == sorted(ref.get("matrices", {}))
    for matrix, value in ref.get("matrices", {}).items():
        assert_array_equal(t.matrices[matrix], value)


def test_nastrans_participation_factors_are_those_of_the_constraint_forces():
    """MPFACS (NX Nastran's MEFFMASS output, double precision) against L_P from the constraint forces at P.

    The rod of nx_meffmass_rod.dat is clamped at grid 1 (the basic origin, MEFFMASS's
    default reference point) and carries 5 kg at its tip, 100 mm away: the two routes
    are independent (NASTRAN's Phi^T M T against -R_P / omega^2 of the single-precision
    forces) and agree to the forces' precision.
    """
    from satdyn.fem.op2 import _participation

    t = parse_op2((DATA / "nx_meffmass_rod.op2").read_bytes(), "rod")
    modes = sorted(t.eigenvectors)
    omega = np.sqrt(t.lama[:, 2])
    ours = _participation(t, modes, omega, 1, None, "rod")
    assert_array_equal(ours, t.matrices["MPFACS"].T)
    mpfacs = t.matrices.pop("MPFACS")
    from_forces = _participation(t, modes, omega, 1, None, "rod")
    assert_allclose(from_forces, mpfacs.T, atol=1e-7 * np.abs(mpfacs).max())
    # the first bending mode carries the 5 kg tip mass and part of the rod (0.077 kg free to move), 100 mm away
    carried = np.hypot(*mpfacs[1:3, 0]) ** 2
    assert 5.0 < carried < t.matrices["RBMASSS"][1, 1]
    assert np.hypot(*mpfacs[4:6, 0]) / np.sqrt(carried) == pytest.approx(100.0, rel=1e-2)
    # effective masses are the squares; they sum to less than the mass free to move (RBMASS, 5.0767 kg)
    assert_allclose(t.matrices["MEFMASS"], mpfacs**2, rtol=1e-12, atol=1e-30)
    assert (t.matrices["MEFMASS"].sum(axis=1) <= np.diag(t.matrices["RBMASSS"]) + 1e-9).all()
    # a MEFFMASS reference point other than P shows as a disagreement with the constraint forces
    t.matrices["MPFACS"] = mpfacs.copy()
    t.matrices["MPFACS"][5] += 10.0 * t.matrices["MPFACS"][1]   # the factors about a point 10 mm away
    with pytest.raises(FEError, match=r"rod: MPFACS: .*MEFFMASS\(GRID=1, ALL\) = YES"):
        _participation(t, modes, omega, 1, None, "rod")
    t.matrices["MPFACS"] = mpfacs
    t.matrices["MEFMASS"] = 2 * mpfacs**2
    with pytest.raises(FEError, match=r"rod: MEFMASS: .*not the squares"):
        _participation(t, modes, omega, 1, None, "rod")


def test_a_file_without_the_grid_point_weight_generator_names_the_line_and_why_not_rbmass():
    with pytest.raises(FEError, match=r"nx_meffmass_rod.op2: GRID POINT WEIGHT GENERATOR: .*RBMASS matrix is the "
                                      r"mass free to move.*PARAM,GRDPNT,<P>"):
        read_op2(DATA / "nx_meffmass_rod.op2")


@pytest.mark.parametrize("name", ["cantilever", "solar_array"])
def test_the_op2_and_the_f06_of_the_same_deck_give_the_same_modal_data(name):
    bdf = DATA / f"{name}.bdf"
    op2, f06 = read_op2(DATA / f"{name}.op2", bdf=bdf), read_f06(DATA / f"{name}.f06", bdf=bdf)
    assert_allclose(op2.omega, f06.omega, rtol=1e-6)
    # the constraint forces at P / omega^2 are the printed participation factors (7 digits, float32)
    assert_allclose(op2.participation, f06.participation, atol=5e-6 * np.abs(f06.participation).max())
    assert_allclose(op2.rigid_mass, f06.rigid_mass, rtol=1e-6, atol=1e-6 * f06.rigid_mass.max())
    assert op2.grids == f06.grids
    assert_allclose(op2.positions, f06.positions, atol=1e-12)
    assert_allclose(op2.shapes, f06.shapes, atol=2e-5 * np.abs(f06.shapes).max())


def test_the_panel_participation_from_the_constraint_forces_is_phi_transpose_m_t():
    p = PLATE
    data = read_op2(DATA / "plate.op2", bdf=DATA / "plate.bdf")
    x, y = data.positions[:, 0], data.positions[:, 1]
    share = np.where(np.isclose(x, 0) | np.isclose(x, p["length"]), 0.5, 1.0) * \
        np.where(np.isclose(np.abs(y), p["width"] / 2), 0.5, 1.0)
    masses = p["rho"] * p["thickness"] * p["length"] * p["width"] / (p["nx"] * p["ny"]) * share
    m = np.diag(np.repeat(masses, 6) * np.tile([1, 1, 1, 0, 0, 0], len(masses)))
    lp = data.shapes.reshape(-1, data.count).T @ m @ rigid_motions(data.positions)
    assert_allclose(data.participation, lp, atol=1e-5 * np.abs(lp).max())
    # the torsion mode carries 74 % of the inertia about x_a, as the built-in plate finds (converged to 1e-4
    # on this mesh already: 0.73608 on 12 x 6, 0.73601 on 24 x 12)
    ours = plate_modal_data(p["length"], p["width"], p["thickness"], E=p["E"], nu=p["nu"], rho=p["rho"],
                            elements=(12, 6), count=5)
    assert data.effective_mass_fraction()[1, 3] == pytest.approx(ours.effective_mass_fraction()[1, 3], abs=5e-3)
    assert data.effective_mass_fraction()[1, 3] > 0.7
    with pytest.raises(FEError, match=r"constrained at grids other than P .*give its deck \(bdf\)"):
        read_op2(DATA / "plate.op2")


def test_the_same_wing_from_f06_op2_and_built_in_gives_the_same_model(tmp_path):
    for name in ("solar_array.f06", "solar_array.op2", "solar_array.bdf"):
        shutil.copy(DATA / name, tmp_path / name)
    beam = (f"{{type: beam, length: {W['length']}, elements: {W['elements']}, mass_per_length: {W['mu']}, "
            f"EA: {W['EA']}, EIy: {W['EIy']}, EIz: {W['EIz']}, GJ: {W['GJ']}, polar_inertia_per_length: "
            f"{W['polar']}, tip_mass: {W['tip_mass']}, mass: lumped, modes: {{count: 6, damping: 0.005}}}}")
    models = {}
    for key, body in (("f06", "{type: flexible, modes: {file: solar_array.f06, count: 6, damping: 0.005}}"),
                      ("op2", "{type: flexible, modes: {file: solar_array.op2, bdf: solar_array.bdf, count: 6, "
                              "damping: 0.005}}"),
                      ("beam", beam)):
        path = tmp_path / f"{key}.yaml"
        path.write_text("hub: {name: Platform, mass: 400, inertia: {xx: 300, yy: 320, zz: 280}}\n"
                        "appendages:\n  - name: Wing\n    anchor: [0, 0.8, 0]\n"
                        f"    orientation: {{axis: [0, 0, 1], angle: 90}}\n    body: {body}\n")
        models[key] = satdyn.build_model(satdyn.load(path))
    omega = np.logspace(0, 2.5, 100)
    sv = models["f06"].singular_values(omega)
    # single precision (op2) against 7 printed digits (f06): 1.6e-5 at worst, next to an anti-resonance
    assert_allclose(models["op2"].singular_values(omega), sv, rtol=5e-5)
    assert_allclose(models["beam"].singular_values(omega), sv, rtol=1e-4)
    assert_allclose(models["op2"].total_mass, models["f06"].total_mass, rtol=1e-6)


def test_read_results_picks_the_reader_by_suffix():
    assert read_results(DATA / "cantilever.op2").count == read_results(DATA / "cantilever.f06").count == 20
    tip = read_results(DATA / "cantilever.op2", bdf=DATA / "cantilever.bdf")
    assert_allclose(tip.positions_at(21), [1.0, 0, 0], atol=1e-12)


# ------------------------------------------------------------------ bad input
def tables_of(data: bytes) -> list[tuple[str, bytes]]:
    """Split an op2 (as MYSTRAN writes it: a header, then tables) into (name, bytes), with plain struct."""
    pos, records = 0, []
    while pos < len(data):
        (n,) = struct.unpack("<i", data[pos:pos + 4])
        records.append((pos, data[pos + 4:pos + 4 + n]))
        pos += n + 8
    starts = [i for i in range(len(records) - 1)
              if records[i][1] == struct.pack("<i", 2) and len(records[i + 1][1]) == 8
              and records[i - 1][1] == struct.pack("<i", 0)]
    bounds = [records[i][0] for i in starts] + [len(data)]
    head = [("", data[:bounds[0]])]
    return head + [(records[i + 1][1].decode().strip(), data[bounds[k]:bounds[k + 1]])
                   for k, i in enumerate(starts)]


def without(tmp_path, table: str) -> Path:
    parts = tables_of((DATA / "cantilever.op2").read_bytes())
    path = tmp_path / f"no_{table}.op2"
    path.write_bytes(b"".join(b for name, b in parts if name != table))
    return path


@pytest.mark.parametrize("table, message", [
    ("OQGV1", r"SPC FORCES: no SPC FORCES table; request it with SPCFORCES\(PLOT\) = ALL in the case control"),
    ("OGPWG", r"GRID POINT WEIGHT GENERATOR: no GRID POINT WEIGHT GENERATOR table; request it with PARAM,GRDPNT"),
    ("OUGV1", r"REAL EIGENVALUES: no REAL EIGENVALUES table \(no LAMA nor eigenvectors"),
])
def test_a_missing_table_names_the_request_that_writes_it(tmp_path, table, message):
    with pytest.raises(FEError, match=message):
        read_op2(without(tmp_path, table))


def test_results_of_several_subcases_are_refused(tmp_path):
    parts = tables_of((DATA / "cantilever.op2").read_bytes())
    vector = next(b for name, b in parts if name == "OUGV1")
    # the same table once more, for subcase 2 (word 4 of its 146-word header)
    header = vector.index(struct.pack("<iiii", 4, 146, 4, 584)) + 16
    other = bytearray(vector)
    other[header + 12:header + 16] = struct.pack("<i", 2)
    path = tmp_path / "two.op2"
    path.write_bytes(b"".join(b for _, b in parts[:-1]) + bytes(other) + parts[-1][1])
    with pytest.raises(FEError, match=r"two\.op2: OUGV1: results of several subcases \(1, 2\); give the "
                                      r"op2 of one normal-modes subcase"):
        read_op2(path)


def test_a_truncated_or_foreign_file_is_refused(tmp_path):
    data = (DATA / "cantilever.op2").read_bytes()
    cut = tmp_path / "cut.op2"
    cut.write_bytes(data[:len(data) // 2])
    with pytest.raises(FEError, match=r"cut\.op2: the file is truncated"):
        read_op2(cut)
    text = tmp_path / "text.op2"
    text.write_bytes((DATA / "cantilever.f06").read_bytes())
    with pytest.raises(FEError, match=r"text\.op2: not an op2 file"):
        read_op2(text)
    wide = tmp_path / "wide.op2"
    wide.write_bytes(struct.pack("<iqi", 8, 3, 8) + data[16:])
    with pytest.raises(FEError, match=r"a 64-bit op2 .* is not read"):
        read_op2(wide)
    corrupt = bytearray(data)
    corrupt[-4:] = struct.pack("<i", 99)
    (tmp_path / "corrupt.op2").write_bytes(bytes(corrupt))
    with pytest.raises(FEError, match=r"corrupt \(its two lengths differ\)|truncated"):
        read_op2(tmp_path / "corrupt.op2")
    with pytest.raises(FEError, match=r"nowhere\.op2: cannot read the file"):
        read_op2(tmp_path / "nowhere.op2")


def test_nastran_modes_not_mass_normalised_are_refused():
    # NASTRAN's op2 (EIGRL with MAX normalisation): read, then refused with the card to change
    with pytest.raises(FEError, match=r"nastran_beam_modes\.op2: REAL EIGENVALUES: the modes are not mass-normalised"
                                      r".*NORM = MASS"):
        read_op2(DATA / "nastran_beam_modes.op2")


def test_an_op2_body_in_yaml_names_the_file_in_its_errors(tmp_path):
    shutil.copy(DATA / "cantilever.op2", tmp_path / "wing.op2")
    (tmp_path / "cut.op2").write_bytes((DATA / "cantilever.op2").read_bytes()[:3000])
    for name, message in (("cut.op2", r"appendages\[0\]\.body\.modes\.file: .*cut\.op2: the file is truncated"),
                          ("wing.op2", None)):
        path = tmp_path / "sat.yaml"
        path.write_text("hub: {name: Hub, mass: 100, inertia: {xx: 10, yy: 10, zz: 10}}\n"
                        "appendages:\n  - name: Beam\n    anchor: [1, 0, 0]\n"
                        f"    body: {{type: flexible, modes: {{file: {name}, "
                        "count: 3}}\n")
        if message:
            with pytest.raises(satdyn.DescriptionError, match=message):
                satdyn.load(path)
        else:
            body = satdyn.load(path).appendages[0].body
            assert body.modes.count == 3
            assert_allclose(body.participation_at_anchor(),
                            read_f06(DATA / "cantilever.f06").participation[:3], atol=5e-6)


def test_the_built_in_lumped_beam_equals_the_op2():
    c = CANTILEVER
    area, iy, iz = c["b"] * c["h"], c["h"] * c["b"] ** 3 / 12, c["b"] * c["h"] ** 3 / 12
    data = read_op2(DATA / "cantilever.op2")
    ours = beam_modal_data(c["length"], n_elements=c["elements"], E=c["E"], nu=c["nu"], rho=c["rho"], A=area,
                           Iy=iy, Iz=iz, J=c["J"], tip_mass=c["tip_mass"], mass="lumped", count=c["modes"])
    assert_allclose(ours.omega, data.omega, rtol=1e-6)
    sign = np.sign(np.sum(ours.participation * data.participation, axis=1))
    assert_allclose(ours.participation * sign[:, None], data.participation,
                    atol=2e-6 * np.abs(data.participation).max())


def test_a_simcenter_f06_and_a_nastran_op2_of_the_same_beam_agree():
    # NASTRAN's layouts, not MYSTRAN's: Simcenter's f06 headings and '0.0' zeros, the op2's LAMA and
    # geometry tables; an information message (a row of integers) follows the eigenvalue table
    from satdyn.fem.f06 import parse_f06

    f06 = parse_f06((DATA / "nastran_beam_modes.f06").read_text(encoding="latin-1"))
    op2 = parse_op2((DATA / "nastran_beam_modes.op2").read_bytes())
    assert sorted(f06.eigenvalues) == list(range(1, 11)) and f06.ended
    eig = np.array([f06.eigenvalues[m] for m in range(1, 11)])
    assert_allclose(eig[:, 0], op2.lama[:, 2], rtol=5e-7)
    assert_allclose(np.array(f06.gpwg), op2.gpwg, atol=5e-7 * np.abs(op2.gpwg).max())
    assert f06.gpwg_reference == op2.gpwg_reference == 0
    for pair in ([1, 2], [3, 4], [5], [6], [7, 8], [9, 10]):
        # a repeated eigenvalue's eigenvectors: the same plane, in another basis
        ids, _ = f06.vectors[pair[0]]
        assert_array_equal(ids, op2.eigenvectors[pair[0]][1])
        v = np.column_stack([f06.vectors[m][1].ravel() for m in pair])
        u = np.column_stack([op2.eigenvectors[m][2].ravel() for m in pair])
        fit = v @ np.linalg.lstsq(v, u, rcond=None)[0]
        assert_allclose(fit, u, atol=2e-6 * np.abs(u).max())
    with pytest.raises(FEError, match=r"nastran_beam_modes\.f06: REAL EIGENVALUES: the modes are not mass-normalised"):
        read_f06(DATA / "nastran_beam_modes.f06")


def test_a_big_endian_op2_reads_the_same(tmp_path):
    # the little-endian fixture rewritten big-endian: every word swapped, the text records (names) kept
    data = (DATA / "cantilever.op2").read_bytes()
    out, pos, previous = [], 0, None
    while pos < len(data):
        (n,) = struct.unpack("<i", data[pos:pos + 4])
        body = data[pos + 4:pos + 4 + n]
        text = (n == 8 and previous == 2) or body.startswith(b"NASTRAN FORT TAPE")
        if not text:
            body = np.frombuffer(body, dtype="<i4").astype(">i4").tobytes()
        out.append(struct.pack(">i", n) + body + struct.pack(">i", n))
        previous = struct.unpack("<i", data[pos + 4:pos + 8])[0] if n == 4 else None
        pos += n + 8
    path = tmp_path / "big_endian.op2"
    path.write_bytes(b"".join(out))
    big, little = read_op2(path), read_op2(DATA / "cantilever.op2")
    assert_array_equal(big.omega, little.omega)
    assert_array_equal(big.participation, little.participation)
    assert_array_equal(big.rigid_mass, little.rigid_mass)
    assert_array_equal(big.shapes, little.shapes)

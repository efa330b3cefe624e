"""Ports of flexible bodies from FE results and the built-in beam, against a monolithic FE model.

* a hub + built-in beam (YAML ``type: beam`` with ``ports: [{name: tip, at: L}]``) carrying a
  rigid body at its tip, all modes kept: the free-free frequencies and the direct model
  equal those of one FE model of the whole (``tests/reference/fem_tree.py``, its own
  beam elements);
* with 3 modes, the beam's static flexibility at the port (computed by the built-in
  model) equals the reference's K_ff^-1 and makes the static tip deflection PL^3/3EI
  exact;
* the same beam + tip body from the f06, from the op2 (grid 21) and built in gives the
  same model; Python and YAML build the same body;
* bad ports: a grid without shapes, an unknown position, keys of the other route.
"""

from __future__ import annotations

import shutil
import sys
from pathlib import Path

import numpy as np
import pytest
from numpy.testing import assert_allclose

import satdyn
from satdyn.core.ports import direct_response
from satdyn.description.fe import flexible_body
from satdyn.fem import beam_modal_data, read_f06

from reference.fem import Beam, RigidHub
from reference.fem_tree import Part, static_flexibility, tree_assembly

DATA = Path(__file__).resolve().parent / "data"
sys.path.insert(0, str(DATA))
from regenerate import CANTILEVER as C  # noqa: E402

HUB = RigidHub(mass=50.0, cg=[0.1, -0.05, 0.02], inertia=np.array([[10.0, 0.2, 0], [0.2, 12, 0.1], [0, 0.1, 14]]))
BEAM = Beam(length=2.0, n_elements=4, E=1e7, G=4e6, rho=1000.0, A=1e-2, Iy=2e-5, Iz=1e-5, J=2.5e-5)
TIP = {"mass": 3.0, "cg": [0.1, 0.05, -0.02], "inertia": np.diag([0.3, 0.2, 0.25])}
FREQUENCIES = (0.37j, 3.1j, 17.0j, 0.4 + 55.0j)


def hub_yaml() -> str:
    i = HUB.inertia
    return (f"hub: {{name: Hub, mass: {HUB.mass}, cg: {list(HUB.cg)}, inertia: {{xx: {i[0, 0]}, yy: {i[1, 1]}, "
            f"zz: {i[2, 2]}, xy: {i[0, 1]}, xz: {i[0, 2]}, yz: {i[1, 2]}}}}}\n")


def tip_yaml(port="tip") -> str:
    i = TIP["inertia"]
    return (f"[{{name: Mass, port: {port}, body: {{type: rigid, mass: {TIP['mass']}, cg: {TIP['cg']}, "
            f"inertia: {{xx: {i[0, 0]}, yy: {i[1, 1]}, zz: {i[2, 2]}}}}}}}]")


def beam_yaml(count=None, at=None) -> str:
    b = BEAM
    modes = f", modes: {count}" if count else ""
    return (f"{{type: beam, length: {b.length}, elements: {b.n_elements}, E: {b.E}, G: {b.G}, rho: {b.rho}, "
            f"A: {b.A}, Iy: {b.Iy}, Iz: {b.Iz}, J: {b.J}{modes}, ports: [{{name: tip, at: {at or b.length}}}], "
            f"appendages: {tip_yaml()}}}")


def load(tmp_path, body: str, anchor="[1.0, 0.5, 0.0]") -> satdyn.Spacecraft:
    path = tmp_path / "sat.yaml"
    path.write_text(hub_yaml() + f"appendages:\n  - name: Beam\n    anchor: {anchor}\n    body: {body}\n")
    return satdyn.load(path)


def free_free(model) -> np.ndarray:
    poles = np.linalg.eigvals(model.inverse_model().A)
    return np.sort(np.abs(poles[np.abs(poles) > 1e-6]))[::2]


def test_built_in_beam_with_a_tip_body_on_a_port_is_the_monolithic_fe_model(tmp_path):
    sc = load(tmp_path, beam_yaml())
    assert sc.appendages[0].body.modes.count == 24          # all the modes of 4 elements
    fe = tree_assembly(HUB, [Part(anchor=[1.0, 0.5, 0.0], beam=BEAM),
                             Part(parent=0, anchor=BEAM.node_positions()[-1], mass=TIP["mass"], cg=TIP["cg"],
                                  inertia=TIP["inertia"])])
    at = [0.3, -0.2, 0.1]
    model = satdyn.build_model(sc, at=at)
    assert_allclose(free_free(model), fe.frequencies(), rtol=1e-9)
    for s in FREQUENCIES:
        ref = fe.direct_model(s, at)
        assert_allclose(direct_response(model.structure, s)[0], ref, atol=1e-9 * np.abs(ref).max())


def test_a_port_inside_the_beam_is_a_node_of_the_fe_model(tmp_path):
    # the port at 1.5 m (a node of the 4-element mesh): the tip body there, as in one FE model
    sc = load(tmp_path, beam_yaml(at=1.5))
    fe = tree_assembly(HUB, [Part(anchor=[1.0, 0.5, 0.0], beam=BEAM),
                             Part(parent=0, anchor=BEAM.node_positions()[3], mass=TIP["mass"], cg=TIP["cg"],
                                  inertia=TIP["inertia"])])
    assert_allclose(free_free(satdyn.build_model(sc)), fe.frequencies(), rtol=1e-9)


def test_truncated_beam_ports_carry_the_static_flexibility(tmp_path):
    sc = load(tmp_path, beam_yaml(count=3), anchor="[0, 0, 0]")
    port = sc.appendages[0].body.ports[0]
    assert_allclose(np.array(port.flexibility), static_flexibility(BEAM, BEAM.n_elements), rtol=1e-8,
                    atol=1e-12)
    # static tip deflection under a tip force, the hub clamped: PL^3/3EI with 3 modes
    model = satdyn.build_model(sc)
    pm = model.structure
    j = pm.port_jacobians[0][:, pm.n_physical:]
    p = 2.0
    x = j @ np.linalg.solve(pm.stiffness, j.T @ np.array([0, p, 0, 0, 0, 0]))
    assert_allclose(x[1], p * BEAM.length**3 / (3 * BEAM.E * BEAM.Iz), rtol=1e-9)
    # with all the modes, no residual flexibility is added (it is zero)
    assert load(tmp_path, beam_yaml()).appendages[0].body.ports[0].flexibility is None


@pytest.fixture
def folder(tmp_path):
    for name in ("cantilever.f06", "cantilever.op2", "cantilever.bdf"):
        shutil.copy(DATA / name, tmp_path / name)
    return tmp_path


def test_the_same_beam_and_tip_from_f06_op2_and_built_in_give_the_same_model(folder):
    area, iy, iz = C["b"] * C["h"], C["h"] * C["b"] ** 3 / 12, C["b"] * C["h"] ** 3 / 12
    beam = (f"{{type: beam, length: {C['length']}, elements: {C['elements']}, E: {C['E']}, nu: {C['nu']}, "
            f"rho: {C['rho']}, A: {area}, Iy: {iy}, Iz: {iz}, J: {C['J']}, tip_mass: {C['tip_mass']}, "
            f"mass: lumped, modes: {{count: 6, damping: 0.02}}, ports: [{{name: tip, at: 1.0}}], "
            f"appendages: {tip_yaml()}}}")
    models = {"beam": satdyn.build_model(load(folder, beam))}
    # the FE results carry no static flexibility: give the port the one of the same (built-in) beam
    data = beam_modal_data(C["length"], n_elements=C["elements"], E=C["E"], nu=C["nu"], rho=C["rho"], A=area,
                           Iy=iy, Iz=iz, J=C["J"], tip_mass=C["tip_mass"], mass="lumped", points=[1.0])
    flexibility = np.array2string(data.flexibility_at(data.point_ids[0]), separator=", ", precision=17,
                                  max_line_width=10**6).replace("\n", "")
    for ext in ("f06", "op2"):
        body = (f"{{type: flexible, modes: {{file: cantilever.{ext}, bdf: cantilever.bdf, count: 6, damping: 0.02}}, "
                f"ports: [{{name: tip, grid: 21, flexibility: {flexibility}}}], appendages: {tip_yaml()}}}")
        models[ext] = satdyn.build_model(load(folder, body))
    omega = np.logspace(0, 3.5, 80)
    ref = models["f06"].singular_values(omega)
    assert_allclose(models["op2"].singular_values(omega), ref, rtol=5e-5)
    assert_allclose(models["beam"].singular_values(omega), ref, rtol=1e-4)
    # the first free-free modes; the poles of the residual springs (> 1e4 rad/s) rest on F_C - Psi Psi^T/omega^2,
    # a difference that the f06's 7 digits give to 3e-4 only
    for key in ("op2", "beam"):
        assert_allclose(free_free(models[key])[:6], free_free(models["f06"])[:6], rtol=1e-6)
    assert_allclose(models["beam"].total_mass, models["f06"].total_mass, rtol=1e-6)
    assert len(models["beam"].structure.port_jacobians) == 1


def test_python_and_yaml_build_the_same_body(folder):
    modal = read_f06(folder / "cantilever.f06", bdf=folder / "cantilever.bdf").select(4)
    sc = load(folder, "{type: flexible, modes: {file: cantilever.f06, bdf: cantilever.bdf, count: 4}, "
                      f"ports: [{{name: tip, grid: 21}}], appendages: {tip_yaml()}}}")
    body = flexible_body(modal, ports={"tip": 21}, appendages=sc.appendages[0].body.appendages)
    assert body == sc.appendages[0].body
    assert_allclose(body.ports[0].point, [1.0, 0, 0], atol=1e-12)
    assert_allclose(np.array(body.ports[0].shapes), modal.shapes_at(21))
    data = beam_modal_data(2.0, mass_per_length=1.0, EA=1e7, EIy=100.0, EIz=200.0, GJ=50.0,
                           polar_inertia_per_length=1e-3, count=3, points=[2.0])
    tip = data.point_ids[0]
    body = flexible_body(data, ports={"tip": tip}, flexibility={"tip": data.flexibility_at(tip)})
    assert_allclose(np.array(body.ports[0].flexibility)[1, 1], 2.0**3 / (3 * 200.0), rtol=1e-9)


@pytest.mark.parametrize("body, message", [
    ("{type: flexible, modes: {file: cantilever.f06, bdf: cantilever.bdf}, ports: [{name: tip, grid: 99}]}",
     r"appendages\[0\]\.body\.ports\[0\]\.grid: no mode shapes for grid 99"),
    ("{type: flexible, modes: {file: cantilever.op2}, ports: [{name: tip, grid: 21}]}",
     r"appendages\[0\]\.body\.ports\[0\]\.grid: the position of grid 21 is not known: give the input deck"),
    ("{type: flexible, modes: {file: cantilever.f06}, ports: [{name: tip, at: 1.0}]}",
     r"ports\[0\]\.grid: is required .*\n.*ports\[0\]\.at: is for the built-in beam"),
    ("{type: beam, length: 2, mass_per_length: 1, EA: 1e7, EIy: 100, EIz: 100, GJ: 50, ports: [{name: t, grid: 3}]}",
     r"ports\[0\]\.at: is required .*\n.*ports\[0\]\.grid: is for FE results"),
    ("{type: beam, length: 2, mass_per_length: 1, EA: 1e7, EIy: 100, EIz: 100, GJ: 50, ports: [{name: t, at: 3}]}",
     r"ports\[0\]\.at: must be in \(0, length = 2\] \(from P along the beam, m\); got 3"),
    ("{type: beam, length: 2, mass_per_length: 1, EA: 1e7, EIy: 100, EIz: 100, GJ: 50, ports: [{nme: t, at: 1}]}",
     r"ports\[0\]\.nme: unknown key 'nme' \(did you mean 'name'\?\)"),
    ("{type: beam, length: 2, mass_per_length: 1, EA: 1e7, EIy: 100, EIz: {nominal: 100, percentage: 10}, GJ: 50}",
     r"appendages\[0\]\.body\.EIz: an uncertain value is not taken here: the modes are computed from numbers"),
    ("{type: plate, length: 1, width: 0.5, thickness: 0.002, E: 70e9, nu: 0.3, rho: 2700, elements: [2, 2], "
     "ports: [{name: c, at: [1.2, 0.1]}, {name: d, at: [0.5, -0.3]}]}",
     r"ports\[0\]\.at: must be on the plate: 0 < x <= length = 1, \|y\| <= width / 2 = 0\.25 \(m, from P in the "
     r"plate frame\); got \[1\.2, 0\.1\]\n.*ports\[1\]\.at: must be on the plate.*got \[0\.5, -0\.3\]"),
    ("{type: plate, length: 1, width: 0.5, thickness: 0.002, E: 70e9, nu: 0.3, rho: 2700, ports: [{name: c, at: 1}]}",
     r"ports\[0\]\.at: on a plate is \[x, y\], the port's point in the plate frame from P \(m\); got 1"),
    ("{type: beam, length: 2, mass_per_length: 1, EA: 1e7, EIy: 100, EIz: 100, GJ: 50, ports: [{name: t, at: [1, 0]}]}",
     r"ports\[0\]\.at: on a beam is the abscissa of the port along the beam \(one number, m\); got \[1\.0, 0\.0\]"),
    ("{type: plate, length: 1, width: 0.5, thickness: 0.002, E: 70e9, nu: 0.3, rho: 2700, ports: [{name: c, grid: 4}]}",
     r"ports\[0\]\.at: is required \(\[x, y\] of the port on the plate, m from P\)\n.*ports\[0\]\.grid: is for FE "
     r"results; a port of the plate is given by 'at'"),
    ("{type: flexible, modes: {file: cantilever.f06, bdf: cantilever.bdf}, ports: [{name: tip, grid: 21}], "
     "appendages: [{name: M, port: tipp, body: {type: rigid, mass: 1, inertia: {xx: 1, yy: 1, zz: 1}}}]}",
     r"appendages\[0\]\.port: no port named 'tipp'"),
])
def test_bad_ports_get_clear_errors(folder, body, message):
    with pytest.raises(satdyn.DescriptionError, match=message):
        load(folder, body)


def test_the_mast_example_from_built_in_beams_is_the_typed_example(examples):
    # FlexibleMast.yaml types the modal data, shapes and flexibilities of two FE tubes; FlexibleMastFE.yaml
    # names the tubes (type: beam, ports at: ...): the same model, pointing output included
    sys.path.insert(0, str(examples))
    try:
        from flexible_mast import pointing
    finally:
        sys.path.pop(0)
    typed = satdyn.build_model(satdyn.load(examples / "FlexibleMast.yaml"))
    built = satdyn.build_model(satdyn.load(examples / "FlexibleMastFE.yaml"))
    omega = np.logspace(0, 3.3, 60)
    assert_allclose(built.singular_values(omega), typed.singular_values(omega), rtol=1e-6)
    assert_allclose(free_free(built), free_free(typed), rtol=1e-6)
    for s in (0.5j, 10.0j, 60.0j, 400.0j):   # off the lightly damped resonances (data of 10 digits)
        ref = pointing(typed)(s)
        assert_allclose(pointing(built)(s), ref, rtol=1e-6, atol=1e-7 * np.abs(ref).max())

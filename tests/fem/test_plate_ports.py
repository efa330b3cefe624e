"""Ports on the built-in plate, against one monolithic FE model of hub + plate + a rigid body.

satdyn: ``type: plate`` with ``ports: [{name, at: [x, y]}]`` (a mesh node placed at the
point, its mode shapes, and its static flexibility when the modes are truncated) and a
rigid body on the port. Reference: ``tests/reference/plate_tree.py``, the same plate
elements assembled with the hub and the body into one free-free model.
"""

from __future__ import annotations

import json

import numpy as np
import pytest
from numpy.testing import assert_allclose
from scipy.spatial.transform import Rotation

import satdyn
from satdyn.core.ports import direct_response
from satdyn.fem import plate_modal_data

from reference.fem import RigidHub
from reference.plate_tree import plate_tree

HUB = RigidHub(mass=40.0, cg=[0.1, -0.05, 0.02], inertia=np.array([[8.0, 0.2, 0], [0.2, 9, 0.1], [0, 0.1, 10]]))
PLATE = dict(length=1.0, width=0.6, thickness=0.004, E=70e9, nu=0.3, rho=2700.0)
ELEMENTS = (4, 2)
ANCHOR = [0.5, 0.2, -0.1]
ROTATION = Rotation.from_euler("zy", [30.0, -20.0], degrees=True).as_matrix()
BODY = dict(mass=0.8, cg=[0.02, -0.01, 0.03], inertia=np.diag([2e-3, 3e-3, 2.5e-3]))
CORNER = [PLATE["length"], PLATE["width"] / 2]
FREQUENCIES = (0.37j, 3.1j, 17.0j, 0.4 + 55.0j, 300.0j)


def spacecraft(modes) -> satdyn.Spacecraft:
    i = BODY["inertia"]
    plate = {"type": "plate", **PLATE, "elements": list(ELEMENTS), "modes": modes,
             "ports": [{"name": "corner", "at": CORNER}],
             "appendages": [{"name": "Mass", "port": "corner",
                             "body": {"type": "rigid", "mass": BODY["mass"], "cg": BODY["cg"],
                                      "inertia": {"xx": i[0, 0], "yy": i[1, 1], "zz": i[2, 2]}}}]}
    h = HUB.inertia
    data = {"hub": {"name": "Hub", "mass": HUB.mass, "cg": list(HUB.cg),
                    "inertia": {"xx": h[0, 0], "yy": h[1, 1], "zz": h[2, 2], "xy": h[0, 1], "xz": h[0, 2],
                                "yz": h[1, 2]}},
            "appendages": [{"name": "Panel", "anchor": ANCHOR, "orientation": ROTATION.tolist(), "body": plate}]}
    return satdyn.loads(json.dumps(data, default=float))   # JSON is YAML: the file path of a description


def reference():
    nx, ny = ELEMENTS
    return plate_tree(HUB, anchor=ANCHOR, rotation=ROTATION, elements=ELEMENTS, node=nx + ny * (nx + 1),
                      body_mass=BODY["mass"], body_cg=BODY["cg"], body_inertia=BODY["inertia"], **PLATE)


def test_plate_carrying_a_body_at_a_corner_is_the_monolithic_fe_model():
    fe = reference()
    model = satdyn.build_model(spacecraft({"damping": 0.0}), at="O")
    poles = np.linalg.eigvals(model.inverse_model().A)
    w = np.sort(np.abs(poles[np.abs(poles) > 1e-6]))[::2]
    assert_allclose(w, fe.frequencies(), rtol=1e-8)
    for s in FREQUENCIES:
        ref = fe.direct_model(s)
        assert_allclose(direct_response(model.structure, s)[0], ref, atol=1e-9 * np.abs(ref).max())


def test_truncated_plate_port_carries_the_static_flexibility():
    """Six modes: the port's flexibility is the clamped plate's K_ff^-1 at the corner node, and the
    static deflection of the corner under a force there is the FE model's."""
    fe = reference()
    nx, ny = ELEMENTS
    sc = spacecraft({"count": 6, "damping": 0.0})
    port = sc.appendages[0].body.ports[0]
    exact = fe.clamped_flexibility(nx + ny * (nx + 1))
    assert_allclose(np.array(port.flexibility), exact, atol=1e-9 * np.abs(exact).max())
    assert_allclose(port.point, [*CORNER, 0.0], atol=1e-15)
    model = satdyn.build_model(sc, at="O")
    pm = model.structure
    j = pm.port_jacobians[0][:, pm.n_physical:]                 # the corner's twist per internal channel, R_b
    r6 = np.kron(np.eye(2), ROTATION)
    force = r6 @ np.array([0.0, 0.0, 5.0, 0.0, 0.0, 0.0])        # 5 N along the plate's normal
    x = r6.T @ (j @ np.linalg.solve(pm.stiffness, j.T @ force))
    assert_allclose(x, exact @ np.array([0, 0, 5.0, 0, 0, 0]), atol=1e-10 * np.abs(exact).max())
    modal_only = plate_modal_data(**PLATE, elements=ELEMENTS, count=6, points=[CORNER])
    psi = modal_only.shapes_at(modal_only.point_ids[0])
    assert psi[2] @ (psi[2] / modal_only.omega**2) < 0.999 * exact[2, 2]   # the modes alone miss part of it


def test_a_port_between_mesh_lines_adds_them():
    data = plate_modal_data(**PLATE, elements=ELEMENTS, count=4, points=[(0.33, -0.1), (1.0, 0.3)])
    assert_allclose(data.positions_at(data.point_ids[0]), [0.33, -0.1, 0.0], atol=1e-15)
    assert_allclose(data.positions_at(data.point_ids[1]), [1.0, 0.3, 0.0], atol=1e-15)
    assert len(data.grids) == (ELEMENTS[0] + 2) * (ELEMENTS[1] + 2)   # one line more each way
    coarse = plate_modal_data(**PLATE, elements=ELEMENTS, count=4)
    assert_allclose(data.omega, coarse.omega, rtol=2e-2)                  # a finer mesh, the same plate


def test_a_port_off_the_plate_is_refused():
    with pytest.raises(satdyn.errors.FEError, match=r"plate: points: must be on the plate \(0 < x <= length = 1, "
                                                    r"\|y\| <= width / 2 = 0\.3, m from P\); got \[\[0\.5, 0\.4\]\]"):
        plate_modal_data(**PLATE, elements=ELEMENTS, points=[(0.5, 0.4)])

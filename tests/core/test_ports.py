"""Flexible bodies carrying appendages (two-port models) against a monolithic FE model.

Each spacecraft is modelled twice, independently:

* satdyn: every beam described by its cantilevered modal data and its mode
  shapes at a node (a port), computed by ``tests/reference/fem.py`` for the beam
  alone; the bodies it carries attached at that port;
* ``tests/reference/fem_tree.py``: the whole tree assembled as one FE model, free
  in space (hub, beams, rigid bodies, joints, a wheel's gyroscopic matrix).

With all the modes kept, satdyn's model is an exact change of coordinates of the
FE model: free-free frequencies, the condensed direct model and the response of a
node must agree to round-off.
"""

from __future__ import annotations

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from numpy.testing import assert_allclose
from scipy.spatial.transform import Rotation

import satdyn
from satdyn.core.ports import direct_response, inverse_response

from reference.fem import Beam, RigidHub, cantilever_modal_data
from reference.fem_tree import Part, cantilever_with_tip, static_flexibility, tree_assembly

HUB = RigidHub(mass=50.0, cg=[0.1, -0.05, 0.02], inertia=np.array([[10.0, 0.2, 0], [0.2, 12, 0.1], [0, 0.1, 14]]))
BEAM = Beam(length=2.0, n_elements=4, E=1e7, G=4e6, rho=1000.0, A=1e-2, Iy=2e-5, Iz=1e-5, J=2.5e-5,
            rotary_inertia=True)
TIP_INERTIA = np.diag([0.3, 0.2, 0.25])
FREQUENCIES = (0.37j, 3.1j, 17.0j, 0.4 + 55.0j)


def _inertia(m) -> dict:
    return {"xx": m[0, 0], "yy": m[1, 1], "zz": m[2, 2], "xy": m[0, 1], "xz": m[0, 2], "yz": m[1, 2]}


def tip_node(beam: Beam) -> int:
    return beam.n_elements


def flexible(beam: Beam, appendages=(), n_modes=None, ports=True, data=None, flexibility=False) -> dict:
    """A beam as a satdyn flexible body with a port ``tip`` at its last node."""
    data = cantilever_modal_data(beam, n_modes) if data is None else data
    node = tip_node(beam)
    body = {"type": "flexible", "mass": data["mass"], "cg": data["cg"].tolist(),
            "inertia": _inertia(data["inertia"]),
            "modes": {"participation": data["L_P"].tolist(), "frequencies": data["omega"].tolist(),
                      "damping": [0.0] * len(data["omega"])}}
    if ports:
        port = {"name": "tip", "point": beam.node_positions()[node].tolist(),
                "shapes": data["shapes"][6 * (node - 1):6 * node, :].tolist()}
        if flexibility:
            port["flexibility"] = static_flexibility(beam, node).tolist()
        body["ports"] = [port]
        body["appendages"] = list(appendages)
    return body


def spacecraft(appendages, **_) -> satdyn.Spacecraft:
    return satdyn.Spacecraft.model_validate({
        "hub": {"name": "Hub", "mass": HUB.mass, "cg": list(HUB.cg), "inertia": _inertia(HUB.inertia)},
        "appendages": appendages})


def rigid_tip() -> dict:
    return {"name": "Mass", "port": "tip",
            "body": {"type": "rigid", "mass": 3.0, "cg": [0.1, 0.05, -0.02], "inertia": _inertia(TIP_INERTIA)}}


def free_free(model) -> np.ndarray:
    poles = np.linalg.eigvals(model.inverse_model().A)
    return np.sort(np.abs(poles[np.abs(poles) > 1e-6]))[::2]


def assert_same_nonzero_poles(model, fe, rtol):
    """The inverse model's poles away from 0 are the FE model's first-order eigenvalues, by modulus."""
    fe_poles = fe.poles()
    fe_poles = fe_poles[np.abs(fe_poles) > 1e-3]
    poles = np.linalg.eigvals(model.inverse_model().A)
    poles = poles[np.abs(poles) > 1e-3]
    assert len(poles) == len(fe_poles)
    assert_allclose(np.sort(np.abs(poles)), np.sort(np.abs(fe_poles)), rtol=rtol)


def check_against_fe(sc, fe, at=(0.3, -0.2, 0.1)):
    model = satdyn.build_model(sc, at=list(at))
    w = fe.frequencies()
    assert_allclose(free_free(model), w, rtol=1e-9)
    for s in FREQUENCIES:
        ref = fe.direct_model(s, at)
        assert_allclose(direct_response(model.structure, s)[0], ref, atol=1e-9 * np.abs(ref).max())
        assert_allclose(model.direct_model()(s), ref, atol=1e-8 * np.abs(ref).max())
    return model


# --------------------------------------------------------------------------- FE cases


def test_beam_with_rigid_tip_mass():
    sc = spacecraft([{"name": "Beam", "anchor": [1.0, 0.5, 0.0], "body": flexible(BEAM, [rigid_tip()])}])
    fe = tree_assembly(HUB, [Part(anchor=[1.0, 0.5, 0.0], beam=BEAM),
                             Part(parent=0, anchor=BEAM.node_positions()[-1], mass=3.0, cg=[0.1, 0.05, -0.02],
                                  inertia=TIP_INERTIA)])
    check_against_fe(sc, fe)


def _l_shape(rot1, anchor, rot2):
    second = Beam(length=1.2, n_elements=3, E=2e7, G=8e6, rho=800.0, A=1e-2, Iy=1e-5, Iz=3e-5, J=2e-5,
                  rotary_inertia=True)
    sc = spacecraft([{"name": "Boom", "anchor": list(anchor), "orientation": rot1.tolist(),
                      "body": flexible(BEAM, [{"name": "Arm", "port": "tip", "orientation": rot2.tolist(),
                                               "body": flexible(second, ports=False)}])}])
    fe = tree_assembly(HUB, [Part(anchor=anchor, orientation=rot1, beam=BEAM),
                             Part(parent=0, anchor=BEAM.node_positions()[-1], orientation=rot2, beam=second)])
    return sc, fe


def test_beam_carrying_a_beam_l_shape():
    rot2 = Rotation.from_euler("z", 90, degrees=True).as_matrix()
    check_against_fe(*_l_shape(np.eye(3), (0.8, 0.0, 0.2), rot2))


@settings(max_examples=5, deadline=None)
@given(st.tuples(*[st.floats(-3.0, 3.0)] * 3), st.tuples(*[st.floats(-3.0, 3.0)] * 3),
       st.tuples(*[st.floats(-1.0, 1.0)] * 3))
def test_l_shape_any_orientation(rv1, rv2, anchor):
    rot1 = Rotation.from_rotvec(rv1).as_matrix()
    rot2 = Rotation.from_rotvec(rv2).as_matrix()
    check_against_fe(*_l_shape(rot1, anchor, rot2), at=anchor)


def test_beam_carrying_a_revolute_joint_and_a_rigid_body():
    axis = np.array([0.0, 0.6, 0.8])
    sc = spacecraft([{"name": "Beam", "anchor": [1.0, 0.0, 0.0], "body": flexible(BEAM, [
        {"name": "Arm", "port": "tip", "joint": {"type": "revolute", "axis": axis.tolist()},
         "body": {"type": "rigid", "mass": 4.0, "cg": [0.4, 0.1, 0.0], "inertia": _inertia(TIP_INERTIA)}}])}])
    fe = tree_assembly(HUB, [Part(anchor=[1.0, 0.0, 0.0], beam=BEAM),
                             Part(parent=0, anchor=BEAM.node_positions()[-1], joint_axis=axis, mass=4.0,
                                  cg=[0.4, 0.1, 0.0], inertia=TIP_INERTIA)])
    model = check_against_fe(sc, fe)
    assert model.channels[-1] == "Joint: Arm/Beam"


@pytest.mark.parametrize("k, c", [(40.0, 0.0), (0.0, 0.8), (40.0, 0.8)])
def test_beam_carrying_a_sprung_joint_and_a_rigid_body(k, c):
    """A torsion spring and/or a damper across the joint on the beam's tip: the FE model has them
    on the joint angle's stiffness and damping; satdyn in parallel with the actuator."""
    axis = np.array([0.0, 0.6, 0.8])
    sc = spacecraft([{"name": "Beam", "anchor": [1.0, 0.0, 0.0], "body": flexible(BEAM, [
        {"name": "Arm", "port": "tip",
         "joint": {"type": "revolute", "axis": axis.tolist(), "stiffness": k, "damping": c},
         "body": {"type": "rigid", "mass": 4.0, "cg": [0.4, 0.1, 0.0], "inertia": _inertia(TIP_INERTIA)}}])}])
    fe = tree_assembly(HUB, [Part(anchor=[1.0, 0.0, 0.0], beam=BEAM),
                             Part(parent=0, anchor=BEAM.node_positions()[-1], joint_axis=axis, mass=4.0,
                                  cg=[0.4, 0.1, 0.0], inertia=TIP_INERTIA, joint_stiffness=k, joint_damping=c)])
    at = (0.3, -0.2, 0.1)
    model = satdyn.build_model(sc, at=list(at))
    for s in FREQUENCIES:
        ref = fe.direct_model(s, at)
        assert_allclose(direct_response(model.structure, s)[0], ref, atol=1e-9 * np.abs(ref).max())
        assert_allclose(model.direct_model()(s), ref, atol=1e-8 * np.abs(ref).max())
        assert_allclose(model.inverse_model()(s), np.linalg.inv(ref), atol=1e-8 * np.abs(np.linalg.inv(ref)).max())
    # the free-free poles: the FE model's first-order eigenvalues (rigid modes and the free joint's at 0 dropped)
    assert_same_nonzero_poles(model, fe, rtol=1e-8)
    assert len(model.state_names) == model.inverse_model().nstates
    assert [n for n in model.state_names if n.startswith("joint_")] == (
        (["joint_angle_Beam_Arm"] if k else []) + ["joint_rate_Beam_Arm"])


def test_beam_carrying_a_spinning_wheel():
    h_w, spin = 0.05, 200.0
    wheel = {"name": "Wheel", "port": "tip", "orientation": Rotation.from_euler("x", 30, degrees=True)
             .as_matrix().tolist(),
             "body": {"type": "spinner", "mass": 2.0, "spin_rate": spin, "spin_inertia": h_w,
                      "radial_inertia": 0.03}}
    sc = spacecraft([{"name": "Beam", "anchor": [1.0, 0.0, 0.0], "body": flexible(BEAM, [wheel])}])
    fe = tree_assembly(HUB, [Part(anchor=[1.0, 0.0, 0.0], beam=BEAM),
                             Part(parent=0, anchor=BEAM.node_positions()[-1], mass=2.0,
                                  orientation=np.array(wheel["orientation"]), inertia=np.diag([0.03, 0.03, h_w]),
                                  spin_momentum=h_w * spin)])
    model = satdyn.build_model(sc, at="O")
    for s in FREQUENCIES:
        ref = fe.direct_model(s)
        assert_allclose(direct_response(model.structure, s)[0], ref, atol=1e-9 * np.abs(ref).max())
    # gyroscopic free-free poles: the non-zero eigenvalues of the FE quadratic problem
    assert_same_nonzero_poles(model, fe, rtol=1e-7)


LINK = Beam(length=0.8, n_elements=2, E=2e7, G=8e6, rho=900.0, A=1e-2, Iy=2e-5, Iz=1.5e-5, J=2e-5,
            rotary_inertia=True)


@pytest.mark.parametrize("tip", ["rigid", "wheel"])
def test_chain_of_links_condensed_from_the_tips_equals_the_fe_model(tip):
    """Eight flexible links, each on the tip port of the previous one, turning at every link.

    The direct model is condensed link by link from the tip (core/condensation.py); the FE
    model of the whole chain is one free-free assembly. With a spinning wheel at the tip,
    every link's dynamic mass is unsymmetric.
    """
    n = 8
    rotations = [Rotation.from_euler("zx", [50.0 * (-1) ** k, 20.0 * k], degrees=True).as_matrix()
                 for k in range(n)]
    h_w, spin = 0.05, 150.0
    if tip == "rigid":
        last = {"name": "Mass", "port": "tip",
                "body": {"type": "rigid", "mass": 3.0, "cg": [0.1, 0.05, -0.02], "inertia": _inertia(TIP_INERTIA)}}
        last_part = {"mass": 3.0, "cg": [0.1, 0.05, -0.02], "inertia": TIP_INERTIA}
    else:
        last = {"name": "Wheel", "port": "tip",
                "body": {"type": "spinner", "mass": 2.0, "spin_rate": spin, "spin_inertia": h_w,
                         "radial_inertia": 0.03}}
        last_part = {"mass": 2.0, "inertia": np.diag([0.03, 0.03, h_w]), "spin_momentum": h_w * spin}
    body = flexible(LINK, [last])
    for k in reversed(range(1, n)):
        body = flexible(LINK, [{"name": f"Link{k + 1}", "port": "tip", "orientation": rotations[k].tolist(),
                                "body": body}])
    sc = spacecraft([{"name": "Link1", "anchor": [0.6, 0.1, 0.0], "orientation": rotations[0].tolist(),
                      "body": body}])
    parts = [Part(anchor=[0.6, 0.1, 0.0], orientation=rotations[0], beam=LINK)]
    parts += [Part(parent=k - 1, anchor=LINK.node_positions()[-1], orientation=rotations[k], beam=LINK)
              for k in range(1, n)]
    parts.append(Part(parent=n - 1, anchor=LINK.node_positions()[-1], **last_part))
    fe = tree_assembly(HUB, parts)
    model = satdyn.build_model(sc, at=[0.3, -0.2, 0.1])
    assert model.structure.n_internal == 12 * n
    for s in FREQUENCIES:
        ref = fe.direct_model(s, (0.3, -0.2, 0.1))
        assert_allclose(direct_response(model.structure, s)[0], ref, atol=1e-9 * np.abs(ref).max())
        assert_allclose(inverse_response(model.structure, s)[0], np.linalg.inv(ref),
                        atol=1e-8 * np.abs(np.linalg.inv(ref)).max())
    # point outputs by the walk down the chain: the FE nodes' response (hub forces at O)
    at_o = model.at("O")
    lever = np.array([0.05, -0.02, 0.04])
    name = "Mass" if tip == "rigid" else "Wheel"
    from reference.fem import twist_transport
    for w in (0.37, 3.1, 17.0, 55.0):
        ports = ["/".join(f"Link{i + 1}" for i in range(last)) + "/tip" for last in (4, n)]
        got = at_o.point_response([w], ports + [(name, lever)] if tip == "rigid" else ports)[..., 0]
        rot = fe.frames[n][0]
        maps = [fe.nodes[3][LINK.n_elements], fe.nodes[n - 1][LINK.n_elements]]
        if tip == "rigid":
            maps.append(twist_transport(-rot @ lever) @ fe.nodes[n - 1][LINK.n_elements])
        for k, node in enumerate(maps):
            ref = fe.response(1j * w, node)
            assert_allclose(got[6 * k:6 * k + 6], ref, atol=1e-9 * np.abs(ref).max())


def test_point_outputs_equal_the_fe_nodes_response():
    sc = spacecraft([{"name": "Beam", "anchor": [1.0, 0.5, 0.0], "body": flexible(BEAM, [rigid_tip()])}])
    fe = tree_assembly(HUB, [Part(anchor=[1.0, 0.5, 0.0], beam=BEAM),
                             Part(parent=0, anchor=BEAM.node_positions()[-1], mass=3.0, cg=[0.1, 0.05, -0.02],
                                  inertia=TIP_INERTIA)])
    model = satdyn.build_model(sc, at="O")
    lever = np.array([0.3, 0.0, 0.1])   # a point of the tip mass, from its anchor (the tip node)
    sys = model.inverse_model(points=["Beam/tip", ("Mass", lever)], attitude=True)
    assert sys.output_labels[6:9] == ["accel_x_Beam_tip", "accel_y_Beam_tip", "accel_z_Beam_tip"]
    assert sys.output_labels_sdt[6:8] == ("Trans. X Beam/tip", "Trans. Y Beam/tip")
    assert sys.output_labels_sdt[-6:] == tuple(f"{k} {x} Hub" for k in ("Rate", "Angle") for x in "XYZ")
    node = fe.nodes[0][tip_node(BEAM)]
    from reference.fem import twist_transport
    point = twist_transport(-lever) @ node   # a rigid point beyond the node: tau_{Q node}, QN = -lever
    for s in FREQUENCIES:
        ref_tip, ref_point = fe.response(s, node), fe.response(s, point)
        out = sys(s)
        assert_allclose(out[6:12], ref_tip, atol=1e-8 * np.abs(ref_tip).max())
        assert_allclose(out[12:18], ref_point, atol=1e-8 * np.abs(ref_point).max())
        hub_rot = fe.response(s, np.eye(6, fe.M.shape[0], 3)[:3])
        assert_allclose(out[-6:-3], hub_rot / s, atol=1e-8 * np.abs(hub_rot / s).max())
        assert_allclose(out[-3:], hub_rot / s**2, atol=1e-8 * np.abs(hub_rot / s**2).max())
        structured = model.point_response([abs(s.imag)], ["Beam/tip"])[..., 0] if s.real == 0 else None
        if structured is not None:
            assert_allclose(structured, ref_tip, atol=1e-9 * np.abs(ref_tip).max())


# --------------------------------------------------------------------------- analytic


SLENDER = Beam(length=1.0, n_elements=12, E=7e10, G=2.6e10, rho=2700.0, A=1e-4, Iy=1e-9, Iz=1e-9, J=2e-9)


def test_two_chained_beams_are_one_cantilever_of_twice_the_length():
    """beta_n L = 1.8751, 4.6941, 7.8548 for a cantilever of length 2 l (Euler-Bernoulli)."""
    sc = spacecraft([{"name": "Inner", "anchor": [0.5, 0, 0],
                      "body": flexible(SLENDER, [{"name": "Outer", "port": "tip",
                                                  "body": flexible(SLENDER, ports=False)}])}])
    model = satdyn.build_model(sc)
    poles = np.linalg.eigvals(model.direct_model().A)        # the modes of the tree clamped to the hub
    w = np.unique(np.round(np.abs(poles), 6))                # Iy = Iz: the y and z bendings coincide
    length = 2 * SLENDER.length
    scale = np.sqrt(SLENDER.E * SLENDER.Iz / (SLENDER.rho * SLENDER.A * length**4))
    bending = w[:3]                                           # axial and torsion modes are far above
    assert_allclose(bending, np.array([1.8751041, 4.6940911, 7.8547574])**2 * scale, rtol=2e-5)
    assert_allclose(np.array([1.8751, 4.6941, 7.8548])**2 * scale, bending, rtol=1e-4)


def _tip_deflection(model, port: str, force: np.ndarray) -> np.ndarray:
    """Static motion of a port under a force there, the hub clamped: K_i q = J^T F, x = J q."""
    pm = model.structure
    k = [i for i, p in enumerate(model.tree.topology.port_paths) if p.endswith(port)][0]
    j = pm.port_jacobians[k][:, pm.n_physical:]
    q = np.linalg.solve(pm.stiffness, j.T @ force)
    return j @ q


def test_static_tip_deflection_of_the_chain():
    """P (2l)^3 / 3EI at the tip of two chained beams; rotation P (2l)^2 / 2EI."""
    sc = spacecraft([{"name": "Inner", "anchor": [0.0, 0, 0],
                      "body": flexible(SLENDER, [{"name": "Outer", "port": "tip",
                                                  "body": flexible(SLENDER)}])}])
    model = satdyn.build_model(sc)
    p, length, ei = 2.0, 2 * SLENDER.length, SLENDER.E * SLENDER.Iz
    x = _tip_deflection(model, "Outer/tip", np.array([0, p, 0, 0, 0, 0]))
    assert_allclose(x[1], p * length**3 / (3 * ei), rtol=1e-10)
    assert_allclose(x[5], p * length**2 / (2 * ei), rtol=1e-10)


def test_residual_flexibility_makes_truncated_statics_exact():
    """Three modes: the modal flexibility misses part of PL^3/3EI; the port's static flexibility restores it."""
    p, ei = 2.0, SLENDER.E * SLENDER.Iz
    exact = p * SLENDER.length**3 / (3 * ei)
    force = np.array([0, 0, p, 0, 0, 0])
    sensor = {"name": "Sensor", "port": "tip", "body": {"type": "rigid", "mass": 0.1,
                                                        "inertia": {"xx": 1e-4, "yy": 1e-4, "zz": 1e-4}}}
    truncated = satdyn.build_model(spacecraft([{"name": "B", "anchor": [0, 0, 0],
                                                "body": flexible(SLENDER, [sensor], n_modes=3)}]))
    corrected = satdyn.build_model(spacecraft([{"name": "B", "anchor": [0, 0, 0],
                                                "body": flexible(SLENDER, [sensor], n_modes=3, flexibility=True)}]))
    assert abs(_tip_deflection(truncated, "B/tip", force)[2] / exact - 1) > 1e-3
    assert_allclose(_tip_deflection(corrected, "B/tip", force)[2], exact, rtol=1e-9)


# --------------------------------------------------------------------------- consistency


def test_one_port_no_appendage_is_the_leaf_model():
    leaf = satdyn.build_model(spacecraft([{"name": "B", "anchor": [1, 0.2, 0], "body": flexible(BEAM, ports=False)}]))
    ported = satdyn.build_model(spacecraft([{"name": "B", "anchor": [1, 0.2, 0], "body": flexible(BEAM)}]))
    assert ported.channels == leaf.channels
    omega = np.logspace(-1, 2.5, 60)
    for kind in ("direct", "inverse"):
        ref = leaf.evalfr(1j * np.asarray(omega), kind)
        assert_allclose(ported.evalfr(1j * np.asarray(omega), kind), ref, atol=1e-10 * np.abs(ref).max())
    assert_allclose(ported.structure.feedthrough, leaf.structure.feedthrough, atol=1e-10)
    assert_allclose(np.sort(np.abs(np.linalg.eigvals(ported.inverse_model().A))),
                    np.sort(np.abs(np.linalg.eigvals(leaf.inverse_model().A))), rtol=1e-9, atol=1e-9)


def test_tip_body_on_a_port_equals_the_tip_body_in_the_beam():
    """The rigid tip in the flexible body's own mass (modes recomputed) gives the same model."""
    inner = cantilever_with_tip(BEAM, 3.0, [0.1, 0.05, -0.02], TIP_INERTIA)
    merged = satdyn.build_model(spacecraft([{"name": "B", "anchor": [1, 0.5, 0],
                                             "body": flexible(BEAM, ports=False, data=inner)}]))
    ported = satdyn.build_model(spacecraft([{"name": "B", "anchor": [1, 0.5, 0],
                                             "body": flexible(BEAM, [rigid_tip()])}]))
    assert_allclose(ported.total_mass, merged.total_mass, rtol=1e-12)
    assert_allclose(ported.inertia_at_cg, merged.inertia_at_cg, rtol=1e-10, atol=1e-10)
    for s in FREQUENCIES:
        ref = direct_response(merged.structure, s)[0]
        assert_allclose(direct_response(ported.structure, s)[0], ref, atol=1e-9 * np.abs(ref).max())
        ref = inverse_response(merged.structure, s)[0]
        assert_allclose(inverse_response(ported.structure, s)[0], ref, atol=1e-9 * np.abs(ref).max())


def test_truncated_modes_bound_the_fe_frequencies():
    """A Ritz reduction of the FE tree: each frequency at or above the exact one."""
    sc = spacecraft([{"name": "Beam", "anchor": [1.0, 0.5, 0.0], "body": flexible(BEAM, [rigid_tip()], n_modes=8)}])
    fe = tree_assembly(HUB, [Part(anchor=[1.0, 0.5, 0.0], beam=BEAM),
                             Part(parent=0, anchor=BEAM.node_positions()[-1], mass=3.0, cg=[0.1, 0.05, -0.02],
                                  inertia=TIP_INERTIA)])
    w = free_free(satdyn.build_model(sc))
    exact = fe.frequencies()
    assert np.all(w >= exact[:len(w)] * (1 - 1e-9))
    assert_allclose(w[:2], exact[:2], rtol=5e-3)
    # the residual flexibility at the port brings the frequencies closer (statics exact at C)
    sc = spacecraft([{"name": "Beam", "anchor": [1.0, 0.5, 0.0],
                      "body": flexible(BEAM, [rigid_tip()], n_modes=8, flexibility=True)}])
    corrected = free_free(satdyn.build_model(sc))
    assert np.all(np.abs(corrected[:2] / exact[:2] - 1) < np.abs(w[:2] / exact[:2] - 1))


@pytest.mark.parametrize("at", ["G", "O", "B", "Mass", [0.2, 0.4, -1.0]])
def test_reference_points_move_the_model(at):
    sc = spacecraft([{"name": "Beam", "anchor": [1.0, 0.5, 0.0], "body": flexible(BEAM, [rigid_tip()])}])
    model = satdyn.build_model(sc, at=at)
    fe = tree_assembly(HUB, [Part(anchor=[1.0, 0.5, 0.0], beam=BEAM),
                             Part(parent=0, anchor=BEAM.node_positions()[-1], mass=3.0, cg=[0.1, 0.05, -0.02],
                                  inertia=TIP_INERTIA)])
    ref = fe.direct_model(2.3j, model.reference_point)
    assert_allclose(direct_response(model.structure, 2.3j)[0], ref, atol=1e-9 * np.abs(ref).max())


# --------------------------------------------------------------------------- through the machinery


def _tip_spacecraft(**extra):
    return spacecraft([{"name": "Beam", "anchor": [1.0, 0.5, 0.0],
                        "body": flexible(BEAM, [rigid_tip()], n_modes=6)}], **extra)


def test_batch_equals_separate_builds():
    sc = _tip_spacecraft()
    mass = np.array([1.0, 3.0, 7.0])
    shape = np.array([0.5, 0.8, 1.1]) * sc.appendages[0].body.ports[0].shapes[1][0]
    assert abs(shape[0]) > 0.1
    batch = satdyn.build_batch(sc, {"appendages[0].body.appendages[0].body.mass": mass,
                                    "appendages[0].body.ports[0].shapes[1][0]": shape})
    omega = np.array([0.5, 4.0, 30.0])
    fr = batch.evalfr(1j * np.asarray(omega))
    for k in range(3):
        data = sc.model_dump()
        data["appendages"][0]["body"]["appendages"][0]["body"]["mass"] = mass[k]
        data["appendages"][0]["body"]["ports"][0]["shapes"][1][0] = shape[k]
        single = satdyn.build_model(satdyn.Spacecraft.model_validate(data))
        assert_allclose(fr[k], single.evalfr(1j * np.asarray(omega)), rtol=1e-10, atol=1e-14)
        assert_allclose(batch[k].evalfr(1j * np.asarray(omega)), fr[k], rtol=1e-10, atol=1e-14)
        assert_allclose(np.sort(np.abs(batch.poles()[k])),
                        np.sort(np.abs(np.linalg.eigvals(single.inverse_model().A))), rtol=1e-8, atol=1e-8)


def spacecraft_uncertain(appendages, uncertain):
    data = spacecraft(appendages).model_dump()
    data["uncertain"] = uncertain
    return satdyn.Spacecraft.model_validate(data)


def test_uncertain_mode_shapes_at_a_port_are_sampled():
    from satdyn.errors import ModelError
    from satdyn.uncertain import uncertain_model

    nominal = flexible(BEAM, [rigid_tip()], n_modes=6)["ports"][0]["shapes"][1][0]
    sc = spacecraft_uncertain([{"name": "Beam", "anchor": [1.0, 0.5, 0.0],
                                "body": flexible(BEAM, [rigid_tip()], n_modes=6)}],
                              {"appendages[0].body.ports[0].shapes[1][0]":
                               {"name": "psi", "nominal": nominal, "percentage": 20}})
    assert abs(nominal) > 0.1
    um = uncertain_model(sc)
    batch = um.batch(np.array([[nominal * 0.8], [nominal], [nominal * 1.2]]))
    assert_allclose(batch[1].evalfr(1j * np.asarray([2.0])), um.nominal.evalfr(1j * np.asarray([2.0])), rtol=1e-12)
    assert not np.allclose(batch[0].evalfr(1j * np.asarray([2.0])), batch[2].evalfr(1j * np.asarray([2.0])))
    with pytest.raises(ModelError, match="LFT models of flexible bodies with ports are not available"):
        from satdyn.uncertain.lft import uncertain_system
        uncertain_system(um)


def test_minimal_realisation_keeps_the_poles():
    model = satdyn.build_model(_tip_spacecraft())
    full = model.inverse_model()
    minimal = model.inverse_model(minimal=True)
    assert minimal.nstates <= full.nstates
    omega = np.array([0.7, 5.0, 40.0])
    assert_allclose(minimal.frequency_response(omega).frdata, full.frequency_response(omega).frdata, rtol=1e-7,
                    atol=1e-12)
    assert_allclose(model.evalfr(1j * np.asarray(omega)), full.frequency_response(omega).frdata, rtol=1e-9,
                    atol=1e-14)


def test_point_of_a_rigid_hub_follows_rigid_kinematics(examples):
    """a_Q = a_O + dw x OQ on a spacecraft without ports (Spacecraft1), at any frequency."""
    model = satdyn.build_model(satdyn.load(examples / "Spacecraft1.yaml"), at="O")
    q = np.array([1.0, 2.0, 0.5])
    sys = model.inverse_model(points=[("Platform", q)], attitude=True)
    n = len(model.channels)
    for s in (0.3j, 4.0j):
        out = sys(s)
        expected = out[:3] + np.cross(out[3:6].T, q).T
        assert_allclose(out[n:n + 3], expected, atol=1e-12 * np.abs(expected).max())
        assert_allclose(out[n + 3:n + 6], out[3:6], atol=1e-14)
        assert_allclose(out[-3:], out[3:6] / s**2, atol=1e-12 * np.abs(out[3:6] / s**2).max())


def test_rigid_mass_matrix_at_g_is_the_mass_properties(examples):
    """The condensation with every body rigid, at G, against the mass properties summed by subtrees."""
    model = satdyn.build_model(examples / "FlexibleMast.yaml")
    k = model.mass_matrix
    scale = np.abs(k).max()
    assert_allclose(k[:3, :3], model.total_mass * np.eye(3), atol=1e-12 * scale)
    assert_allclose(k[:3, 3:6], 0.0, atol=1e-12 * scale)
    assert_allclose(k[3:6, 3:6], model.inertia_at_cg, atol=1e-12 * scale)
    moved = model.at([1.0, -2.0, 0.5]).mass_matrix
    assert_allclose(moved[:3, 3:6], -model.total_mass * satdyn.kinematics.skew(model.total_cg - [1.0, -2.0, 0.5]),
                    atol=1e-12 * scale)

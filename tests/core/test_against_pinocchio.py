"""satdyn's direct dynamics model against an independent multibody library.

Random spacecraft trees (hypothesis) are modelled twice: by satdyn, and by
Pinocchio through ``tests/reference/pinocchio_reference.py`` (crba for the mass
matrix M, the RNEA velocity derivatives for the gyroscopic matrix G of the
spinning tops). The direct model must be ``M + G / s`` in satdyn's coordinates
at the chosen reference point.
"""

from __future__ import annotations

import numpy as np
from hypothesis import HealthCheck, assume, given, settings
from hypothesis import strategies as st
from numpy.testing import assert_allclose

import satdyn

from reference.pinocchio_reference import reference_direct_matrices

MAX_DEPTH = 3
SETTINGS = settings(
    max_examples=50,
    deadline=None,
    suppress_health_check=[HealthCheck.too_slow, HealthCheck.data_too_large],
)

# ---------------------------------------------------------------------------
# strategies: valid description dicts (the model_dump() form)
# ---------------------------------------------------------------------------

coordinate = st.floats(-3.0, 3.0, allow_nan=False, allow_infinity=False)
vector3 = st.lists(coordinate, min_size=3, max_size=3)
mass = st.floats(0.1, 100.0)


@st.composite
def rotations(draw) -> np.ndarray:
    """A proper rotation matrix, from a random unit quaternion."""
    q = np.array(draw(st.lists(st.floats(-1.0, 1.0), min_size=4, max_size=4)))
    norm = np.linalg.norm(q)
    assume(norm > 0.1)
    w, x, y, z = q / norm
    return np.array(
        [
            [1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y)],
            [2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x)],
            [2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)],
        ]
    )


@st.composite
def inertias(draw) -> dict:
    """A realisable inertia: principal moments obeying the triangle inequality, rotated."""
    a = draw(st.floats(0.05, 20.0))
    b = draw(st.floats(0.05, 20.0))
    t = draw(st.floats(0.05, 0.95))
    low, high = abs(a - b), a + b
    c = low + t * (high - low)
    rot = draw(rotations())
    m = rot @ np.diag([a, b, c]) @ rot.T
    return {
        "xx": m[0, 0], "yy": m[1, 1], "zz": m[2, 2],
        "xy": m[0, 1], "xz": m[0, 2], "yz": m[1, 2],
    }  # fmt: skip


def hubs(name: str):
    return st.fixed_dictionaries(
        {"name": st.just(name), "mass": mass, "cg": vector3, "inertia": inertias()}
    )


rigid_bodies = st.fixed_dictionaries(
    {"type": st.just("rigid"), "mass": mass, "cg": vector3, "inertia": inertias()}
)


@st.composite
def spinners(draw) -> dict:
    i_w = draw(st.floats(1e-3, 1.0))
    return {
        "type": "spinner",
        "mass": draw(st.floats(0.1, 10.0)),
        "cg": draw(vector3),
        "spin_rate": draw(st.floats(-1000.0, 1000.0)),
        "spin_inertia": i_w,
        "radial_inertia": i_w * draw(st.floats(0.51, 3.0)),
    }


def _skew(v) -> np.ndarray:
    x, y, z = v
    return np.array([[0.0, -z, y], [z, 0.0, -x], [-y, x, 0.0]])


@st.composite
def flexible_bodies(draw) -> dict:
    """A flexible leaf whose modes leave a positive definite residual mass.

    With D_P = C C^T (the rigid mass at P, in the appendage frame), L_P = A C^T
    with ||A||_2 < 1 gives D_P - L_P^T L_P = C (1 - A^T A) C^T > 0.
    """
    m = draw(mass)
    cg = np.array(draw(vector3))
    inertia = draw(inertias())
    tensor = np.array(
        [
            [inertia["xx"], inertia["xy"], inertia["xz"]],
            [inertia["xy"], inertia["yy"], inertia["yz"]],
            [inertia["xz"], inertia["yz"], inertia["zz"]],
        ]
    )
    c = _skew(cg)
    d_p = np.block([[m * np.eye(3), -m * c], [m * c, tensor - m * c @ c]])
    n = draw(st.integers(1, 3))
    a = np.array(draw(st.lists(st.floats(-1.0, 1.0), min_size=6 * n, max_size=6 * n))).reshape(n, 6)
    norm = np.linalg.norm(a, 2)
    assume(norm > 1e-3)
    l_p = draw(st.floats(0.1, 0.9)) / norm * a @ np.linalg.cholesky(d_p).T
    reference = draw(st.sampled_from(["anchor", "cg"]))
    if reference == "cg":  # L_P = L_A tau_AP, tau_AP = [[1, (*AP)], [0, 1]], AP = -cg
        tau_pa = np.eye(6)
        tau_pa[:3, 3:] = c
        l_p = l_p @ tau_pa
    return {
        "type": "flexible",
        "mass": m,
        "cg": cg.tolist(),
        "inertia": inertia,
        "modes": {
            "participation": l_p.tolist(),
            "reference": reference,
            "frequencies": draw(st.lists(st.floats(1.0, 100.0), min_size=n, max_size=n)),
            "damping": draw(st.lists(st.floats(0.0, 0.1), min_size=n, max_size=n)),
        },
    }


@st.composite
def joints(draw) -> dict:
    if draw(st.booleans()):
        return {"type": "clamped"}
    axis = np.array(draw(st.lists(st.floats(-1.0, 1.0), min_size=3, max_size=3)))
    assume(np.linalg.norm(axis) > 0.1)
    return {
        "type": "revolute",
        "axis": (axis / np.linalg.norm(axis)).tolist(),
        "angle": draw(st.floats(-180.0, 180.0)),
    }


@st.composite
def spacecraft_dicts(
    draw, spinning: bool = False, flexible: bool = False, max_appendages: int = 6
) -> dict:
    """A random tree: 1..6 appendages, depth <= 3, leaves rigid, spinning or flexible.

    ``spinning`` (resp. ``flexible``) makes at least one leaf a spinning top
    (resp. some leaves may be flexible).

    The shape is drawn first (each new appendage picks a parent among the hub
    and the appendages not yet at the maximum depth); appendages with children
    become assemblies.
    """
    count = draw(st.integers(1, max_appendages))
    parent = [-1]
    depth = [0]
    for _ in range(count):
        candidates = [i for i in range(len(parent)) if depth[i] < MAX_DEPTH]
        p = draw(st.sampled_from(candidates))
        parent.append(p)
        depth.append(depth[p] + 1)
    children = {i: [j for j in range(1, len(parent)) if parent[j] == i] for i in range(len(parent))}
    leaves = [i for i in range(1, len(parent)) if not children[i]]
    spinner_leaves = set()
    if spinning:
        spinner_leaves = set(
            draw(st.lists(st.sampled_from(leaves), min_size=1, unique=True))
        )

    flexible_leaves = set()
    if flexible:
        rest = [i for i in leaves if i not in spinner_leaves]
        flexible_leaves = set(draw(st.lists(st.sampled_from(rest), unique=True))) if rest else set()

    def appendage(i: int) -> dict:
        if children[i]:
            body = {
                "type": "assembly",
                "hub": draw(hubs(f"Body{i}")),
                "appendages": [appendage(j) for j in children[i]],
            }
        elif i in spinner_leaves:
            body = draw(spinners())
        elif i in flexible_leaves:
            body = draw(flexible_bodies())
        else:
            body = draw(rigid_bodies)
        return {
            "name": f"A{i}",
            "anchor": draw(vector3),
            "orientation": draw(rotations()).tolist(),
            "joint": draw(joints()),
            "body": body,
        }

    return {
        "name": "random",
        "hub": draw(hubs("Hub")),
        "appendages": [appendage(j) for j in children[0]],
    }


def _count_joints(appendages: list[dict]) -> int:
    n = 0
    for a in appendages:
        n += a["joint"]["type"] == "revolute"
        if a["body"]["type"] == "assembly":
            n += _count_joints(a["body"]["appendages"])
    return n


# ---------------------------------------------------------------------------
# the strategies and the reference are sound on their own
# ---------------------------------------------------------------------------


@SETTINGS
@given(spacecraft_dicts(spinning=True, flexible=True), vector3)
def test_random_descriptions_are_valid_and_reference_is_physical(d, point):
    sc = satdyn.Spacecraft.model_validate(d)
    m, g, k = reference_direct_matrices(sc.model_dump(), at=point, return_all=True)
    n = 6 + _count_joints(d["appendages"])
    assert m.shape == g.shape == (n, n)
    assert_allclose(m, m.T, rtol=0, atol=1e-12 * np.linalg.norm(m))
    assert np.linalg.eigvalsh(m).min() > 0
    scale_g = max(np.linalg.norm(g), 1.0)
    assert_allclose(g, -g.T, rtol=0, atol=1e-9 * scale_g)  # round-off of the RNEA derivatives
    assert_allclose(k, 0.0, atol=1e-10 * scale_g)


# ---------------------------------------------------------------------------
# satdyn against the reference
# ---------------------------------------------------------------------------


def _models(d: dict, point):
    sc = satdyn.Spacecraft.model_validate(d)
    model = satdyn.build_model(sc, at=point)
    m, g = reference_direct_matrices(sc.model_dump(), at=point)
    return model, m, g


@SETTINGS
@given(spacecraft_dicts(), vector3)
def test_rigid_tree_direct_model_is_the_multibody_mass_matrix(d, point):
    model, m, g = _models(d, point)
    sys = model.direct_model()
    n = 6 + _count_joints(d["appendages"])
    assert len(model.channels) == n
    assert sys.ninputs == sys.noutputs == n
    assert sys.nstates == 0
    assert_allclose(model.reference_point, point, rtol=0, atol=0)
    tol = 1e-9 * np.linalg.norm(m)
    assert_allclose(sys.D, m, rtol=0, atol=tol)
    assert_allclose(model.mass_matrix, m, rtol=0, atol=tol)
    assert_allclose(g, 0.0, atol=0)


@SETTINGS
@given(spacecraft_dicts(spinning=True), vector3)
def test_spinning_tops_direct_model_is_m_plus_g_over_s(d, point):
    model, m, g = _models(d, point)
    sys = model.direct_model()
    n = 6 + _count_joints(d["appendages"])
    assert len(model.channels) == n
    assert sys.ninputs == sys.noutputs == n
    assert_allclose(sys.D, m, rtol=0, atol=1e-9 * np.linalg.norm(m))
    for w in (0.1, 1.0, 30.0):
        s = 1j * w
        expected = m + g / s
        tol = 1e-9 * (np.linalg.norm(m) + np.linalg.norm(g) / w)
        assert_allclose(np.asarray(sys(s)).reshape(n, n), expected, rtol=0, atol=tol)


@SETTINGS
@given(spacecraft_dicts(flexible=True), vector3)
def test_flexible_bodies_weigh_their_full_rigid_mass_at_low_frequency(d, point):
    """Below the cantilevered modes, M(s) -> the rigid mass matrix (eq. 2.6 at s -> 0)."""
    model, m, _ = _models(d, point)
    sys = model.direct_model()
    n = 6 + _count_joints(d["appendages"])
    assert sys.ninputs == sys.noutputs == n
    assert_allclose(model.mass_matrix, m, rtol=0, atol=1e-9 * np.linalg.norm(m))
    # the modes are at >= 1 rad/s: at 1e-5 rad/s they add (1e-5)^2 L^T L at most
    low = np.asarray(sys(1e-5j)).reshape(n, n)
    assert_allclose(low, m, rtol=0, atol=1e-8 * np.linalg.norm(m))


@SETTINGS
@given(spacecraft_dicts(spinning=True), vector3, vector3)
def test_model_at_is_the_reference_at_the_new_point(d, first, second):
    """Writing the model at a point then moving it agrees with the reference there."""
    sc = satdyn.Spacecraft.model_validate(d)
    model = satdyn.build_model(sc, at=first).at(second)
    m, g = reference_direct_matrices(sc.model_dump(), at=second)
    n = len(m)
    assert_allclose(model.mass_matrix, m, rtol=0, atol=1e-9 * np.linalg.norm(m))
    expected = m + g / 2j
    got = np.asarray(model.direct_model()(2j)).reshape(n, n)
    assert_allclose(got, expected, rtol=0, atol=1e-9 * (np.linalg.norm(m) + np.linalg.norm(g)))

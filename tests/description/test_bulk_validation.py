"""Validation of a whole description at once gives what the body-by-body checks give.

``satdyn.validate`` builds the description objects with their physics checks
deferred, runs the checks over all bodies at once, and falls back on the
objects' own checks for any problem or any value within rounding of a
threshold. These tests hold it to ``Spacecraft.model_validate`` (every object
checking itself) and to the copying extraction of uncertain numbers it replaces.
"""

from __future__ import annotations

import copy

import numpy as np
import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st
from strategies import spacecraft_dicts

import satdyn
from satdyn import DescriptionError
from satdyn.core.tree import nested_floats
from satdyn.description.physics import physics_ok
from satdyn.description.schema import Spacecraft
from satdyn.description.uncertain import UncertainReal, extract_uncertain
from satdyn.samples import flexible_spacecraft

from .test_validation import GOOD, mutated


def copying_extraction(data, loc=()):
    """The extraction as it was: a copy of every container, uncertain numbers replaced by their nominal value."""
    found = {}

    def walk(value, here):
        if isinstance(value, UncertainReal) or (isinstance(value, dict) and "nominal" in value):
            found[here] = value
            return value.nominal if isinstance(value, UncertainReal) else value["nominal"]
        if isinstance(value, dict):
            return {k: (v if here == () and k == "uncertain" else walk(v, (*here, k))) for k, v in value.items()}
        if isinstance(value, list):
            return [walk(v, (*here, i)) for i, v in enumerate(value)]
        return value

    return walk(data, loc), found


def body_by_body(data) -> Spacecraft:
    return Spacecraft.model_validate(data)


def outcome(validate, data):
    """The description, or the text of the error."""
    try:
        return validate(data)
    except DescriptionError as err:
        return str(err)


def unbatched(data, **options) -> Spacecraft:
    """``satdyn.validate`` as it was: every object checks its own physics."""
    import satdyn.description.loading as loading

    with pytest.MonkeyPatch.context() as patch:
        patch.setattr(loading, "_model_validate", Spacecraft.model_validate)
        return satdyn.validate(data, **options)


@settings(max_examples=25, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(spacecraft_dicts())
def test_random_descriptions_validate_as_body_by_body(data):
    assert satdyn.validate(data) == body_by_body(data)


@pytest.mark.parametrize("name", ["Spacecraft1.yaml", "Spacecraft2.yaml", "Spacecraft5.yaml", "dataCMG.yaml", "TwoLinkArm.yaml", "Spacecraft1u.yaml"])
def test_examples_validate_as_body_by_body(examples, name):
    import yaml

    data = yaml.safe_load((examples / name).read_text())
    nominal, _ = copying_extraction(dict(data))
    nominal.pop("uncertain", None)
    sc = satdyn.validate(data)
    assert sc.model_copy(update={"uncertain": {}}) == body_by_body(nominal)


def test_many_flexible_appendages_validate_as_body_by_body():
    data = flexible_spacecraft(200, 4, seed=3, as_dict=True)
    assert physics_ok(Spacecraft.model_validate(data))
    assert satdyn.validate(data) == body_by_body(data)


@pytest.mark.parametrize("changes", [
    {"hub__inertia": {"xx": 1, "yy": 1, "zz": 3}},
    {"hub__inertia": {"xx": 1, "yy": 1, "zz": 1, "xy": 2}},
    {"appendages__0__orientation": [[1, 0, 0], [0, 1, 0], [0, 0, -1]]},
    {"appendages__0__orientation": [[1, 0.1, 0], [0, 1, 0], [0, 0, 1]]},
    {"appendages__0__body__modes__participation": [[0, 0, 10.0, 0.5, 0, 0]]},
    {"appendages__0__body__inertia": {"xx": 1, "yy": 0.2, "zz": 3}},
])
def test_each_physics_problem_is_found_by_the_batched_pass(changes):
    data = mutated(**changes)
    with pytest.raises(DescriptionError) as bulk:
        satdyn.validate(data, source="sat.yaml")
    with pytest.raises(DescriptionError) as single:
        unbatched(data, source="sat.yaml")
    assert str(bulk.value) == str(single.value)
    # the batched pass alone refuses it (so the fallback is what reports it)
    from satdyn.description.physics import DEFER

    assert not physics_ok(Spacecraft.model_validate(data, context={DEFER: True}))


def test_problems_everywhere_are_all_reported():
    data = mutated(hub__mass=-1.0, appendages__0__body__inertia={"xx": 1, "yy": 1, "zz": 3},
                   appendages__0__orientation=[[1, 0, 0], [0, 1, 0], [0, 0, -1]])
    with pytest.raises(DescriptionError) as info:
        satdyn.validate(data)
    paths = [p.path for p in info.value.problems]
    assert paths == ["hub.mass", "appendages[0].orientation", "appendages[0].body.inertia"]


@pytest.mark.parametrize("changes", [
    # on the triangle inequality: accepted by the object's check, decided by it (within the margin)
    {"hub__inertia": {"xx": 1, "yy": 1, "zz": 2 / (1 - 1e-9)}},
    # orthonormal within 1e-6 by a hair
    {"appendages__0__orientation": [[1, 0, 0], [0, 1, 0], [0, 0, 1 + 4.9999995e-7]]},
])
def test_values_at_a_threshold_are_decided_by_the_objects_checks(changes):
    data = mutated(**changes)
    from satdyn.description.physics import DEFER

    assert not physics_ok(Spacecraft.model_validate(data, context={DEFER: True}))
    assert outcome(satdyn.validate, data) == outcome(unbatched, data)


def _body_at_residual(c: float, seed: int) -> dict:
    """GOOD's flexible panel with 6 modes whose residual mass is ``c`` times the threshold (times 1)."""
    from satdyn.core.assembly import rigid_mass_matrix
    from satdyn.core.checks import TOLERANCE

    rng = np.random.default_rng(seed)
    cg = rng.uniform(-1, 1, 3)
    q, _ = np.linalg.qr(rng.normal(size=(3, 3)))
    inertia = (q * rng.uniform(2, 3, 3)) @ q.T  # principal moments in [2, 3]: realisable
    d = rigid_mass_matrix(np.float64(rng.uniform(2, 20)), cg, inertia)
    t = c * TOLERANCE * np.abs(np.linalg.eigvalsh(d)).max()
    w, v = np.linalg.eigh(d - t * np.eye(6))
    lp = (v * np.sqrt(w)) @ v.T  # L^T L = D - t 1: residual t 1
    body = {"type": "flexible", "mass": float(d[0, 0]), "cg": cg.tolist(),
            "inertia": {"xx": inertia[0, 0], "yy": inertia[1, 1], "zz": inertia[2, 2],
                        "xy": inertia[0, 1], "xz": inertia[0, 2], "yz": inertia[1, 2]},
            "modes": {"participation": lp.tolist(), "frequencies": [1.0 + k for k in range(6)], "damping": 0.01}}
    return mutated(appendages__0__body=body)


@settings(max_examples=15, deadline=None)
@given(st.floats(0.2, 5.0), st.integers(0, 2**16))
def test_the_batched_residual_check_accepts_only_what_the_body_accepts(c, seed):
    # the batched pass decides by a Cholesky factorisation against a bound of the scale:
    # what it accepts, the body's own eigenvalue check accepts; near the threshold it defers
    from satdyn.description.physics import DEFER

    data = _body_at_residual(c, seed)
    if physics_ok(Spacecraft.model_validate(data, context={DEFER: True})):
        assert body_by_body(data) == satdyn.validate(data)
        assert c > 1
    assert outcome(satdyn.validate, data) == outcome(unbatched, data)


def test_the_batched_residual_check_accepts_a_clear_margin():
    from satdyn.description.physics import DEFER

    for seed in range(5):
        assert physics_ok(Spacecraft.model_validate(_body_at_residual(1e3, seed), context={DEFER: True}))
        assert not physics_ok(Spacecraft.model_validate(_body_at_residual(0.5, seed), context={DEFER: True}))


def test_appendages_without_a_joint_share_the_default_one():
    sc = satdyn.validate(flexible_spacecraft(3, 2, seed=1, as_dict=True))
    joints = [a.joint for a in sc.appendages]
    assert all(j is joints[0] for j in joints) and joints[0] == satdyn.description.Clamped()


def test_bulk_allocation_moves_what_it_made_to_the_oldest_generation(monkeypatch):
    import gc

    from satdyn.core.tree import PROMOTE_AFTER, bulk_allocation

    enabled = gc.isenabled()
    with bulk_allocation():
        assert not gc.isenabled()
        made = [[k] for k in range(PROMOTE_AFTER + 1000)]
    assert gc.isenabled() == enabled
    assert gc.get_count()[0] < 100  # not left in the youngest generation to be visited again
    assert gc.is_tracked(made[0]) and gc.get_freeze_count() == 0
    gc.freeze()  # a process that freezes objects itself keeps them frozen
    try:
        frozen = gc.get_freeze_count()
        with bulk_allocation():
            more = [[k] for k in range(PROMOTE_AFTER + 1000)]
        assert gc.get_freeze_count() == frozen and more
    finally:
        gc.unfreeze()
    # a small block (a model built in a loop) leaves the young generations as they were
    calls = []
    monkeypatch.setattr(gc, "freeze", lambda: calls.append("freeze"))
    gc.collect()
    with bulk_allocation():
        few = [[k] for k in range(100)]
    assert calls == [] and few


def test_objects_made_in_python_still_check_themselves():
    from satdyn.description import Inertia

    with pytest.raises(ValueError, match="triangle inequality"):
        Inertia(xx=1, yy=1, zz=3)


# ------------------------------------------------------------- uncertain numbers

_numbers = st.one_of(st.floats(allow_nan=False, width=64), st.integers(-5, 5), st.booleans(), st.none(),
                     st.text(max_size=3))
_spec = st.fixed_dictionaries({"name": st.sampled_from(["a", "b"]), "nominal": st.floats(-10, 10)},
                              optional={"percentage": st.floats(1, 50)})
_raw = st.recursive(st.one_of(_numbers, _spec),
                    lambda inner: st.one_of(st.lists(inner, max_size=4),
                                            st.dictionaries(st.sampled_from(["x", "y", "uncertain", "z"]), inner,
                                                            max_size=3)),
                    max_leaves=30)


@settings(max_examples=80, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(st.dictionaries(st.sampled_from(["hub", "appendages", "uncertain"]), _raw, max_size=3))
def test_extraction_finds_and_replaces_what_the_copying_extraction_did(data):
    before = copy.deepcopy(data)
    nominal, found = extract_uncertain(dict(data))
    expected, expected_found = copying_extraction(dict(data))
    assert nominal == expected
    assert found == expected_found and list(found) == list(expected_found)
    assert data == before  # the input is not modified


def test_extraction_of_validated_parameters_and_subclasses():
    class Mapping(dict):
        pass

    spec = UncertainReal(name="m", nominal=3.0, percentage=10)
    data = {"hub": Mapping(mass=spec, cg=[0.0, [1.0, Mapping(nominal=2.0)], 0.0])}
    nominal, found = extract_uncertain(data)
    assert nominal == {"hub": {"mass": 3.0, "cg": [0.0, [1.0, 2.0], 0.0]}}
    assert type(nominal["hub"]) is dict
    assert list(found) == [("hub", "mass"), ("hub", "cg", 1, 1)]


@pytest.mark.parametrize("shape", [(3,), (3, 3), (6,), (2, 6)])
def test_nested_floats_equal_numpy_array(shape):
    rng = np.random.default_rng(0)
    items = [rng.normal(size=shape).tolist() for _ in range(5)]
    items[0] = np.asarray(items[0])  # arrays and lists alike
    np.testing.assert_array_equal(nested_floats(items, shape), np.array([np.asarray(i) for i in items]))

"""The algebra of uncertain systems against python-control on the systems at given values."""

import control
import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from numpy.testing import assert_allclose
from reference.two_carts import reference_plant, two_carts

import satdyn
from satdyn.errors import ModelError
from satdyn.uncertain import append, feedback, parallel, series, ucomplex, ultidyn, uncertain_model, ureal

W = np.array([0.05, 0.7, 3.0, 40.0])


def _same(a, b, rtol=1e-9):
    assert_allclose(control.ss(a)(1j * W), control.ss(b)(1j * W), rtol=rtol, atol=1e-12)


fractions = st.floats(min_value=-1.0, max_value=1.0)


@settings(max_examples=10, deadline=None)
@given(da=fractions, db=fractions)
def test_expressions_equal_the_expressions_of_the_systems_at_the_values(da, db):
    a = ureal("a", 2.0, percentage=30)
    b = ureal("b", -1.0, range=(-1.5, -0.2))
    s = control.tf("s")
    g = control.ss((s + 3) / (s**2 + 0.5 * s + 4))
    h = control.ss(1 / (s + 2))
    expr = feedback(a * g + b, h * b) / a - 2 * g
    va, vb = a.denormalise(da), b.denormalise(db)
    ref = control.feedback(va * g + vb, h * vb) * (1 / va) - 2 * g
    _same(expr.close({"a": va, "b": vb}), ref)
    assert expr.counts["a"] >= 1 and expr.counts["b"] >= 1


def test_feedback_keeps_the_uncertainty_and_each_state_once():
    k = ureal("k", 2.0, percentage=10)
    g = control.ss(control.tf([1.0], [1.0, 0.0, 0.0]))      # double integrator: unstable modes
    loop = feedback(k * g, control.tf([3.0, 1.0], [0.01, 1.0]))
    assert loop.counts == {"k": 1}
    assert loop.n_states == 3                                  # 2 + 1: nothing duplicated
    for value in (1.8, 2.0, 2.2):
        ref = control.feedback(value * g, control.tf([3.0, 1.0], [0.01, 1.0]))
        assert_allclose(np.sort_complex(loop.close({"k": value}).poles()),
                        np.sort_complex(control.ss(ref).poles()), rtol=1e-9)


def test_indexing_append_series_parallel():
    k = ureal("k", 1.0, plusminus=0.5)
    g = control.ss(control.tf([[[1.0], [2.0]], [[1.0, 1.0], [3.0]]], [[[1.0, 1.0], [1.0, 2.0]], [[1.0, 3.0], [1.0]]]))
    u = k * g
    v = {"k": 1.3}
    _same(u[1, 0].close(v), 1.3 * g[1, 0])
    _same(append(u, k).close(v), control.append(1.3 * g, control.ss([], [], [], [[1.3]])))
    _same(series(u, u).close(v), (1.3 * g) * (1.3 * g))
    _same(parallel(u, g).close(v), 1.3 * g + g)


def test_two_carts_by_interconnect_is_the_plant_written_out():
    _, plant, _ = two_carts()
    assert plant.counts == {"m1": 1, "m2": 1, "k": 1} and plant.n_states == 4
    for values in ({"m1": 0.8, "m2": 1.2, "k": 1.1}, {"m1": 1.2, "m2": 0.9, "k": 0.8}):
        _same(plant.close(values), reference_plant(values["m1"], values["m2"], values["k"]))


def test_values_samples_and_block_structure():
    a = ureal("a", 2.0, percentage=30)
    c = ucomplex("c", 1.0 + 1.0j, radius=0.5)
    d = ultidyn("D", (2, 3), bound=0.2)
    m = (a * np.ones((2, 2)) + c).evaluate({"a": 2.6, "c": 1.2 + 0.9j})
    assert_allclose(m, np.full((2, 2), 2.6 + 1.2 + 0.9j))
    sys = feedback(control.ss(control.tf([1.0], [1.0, 1.0])) * a, 1.0)
    models, values = sys.sample(20, seed=1)
    assert len(models) == 20 and np.all((values["a"] >= 1.4) & (values["a"] <= 2.6))
    for mdl, x in zip(models[:3], values["a"]):
        assert_allclose(mdl.poles(), [-(1 + x)], rtol=1e-12)
    draws, vals = (d * np.eye(3)).sample(50, seed=2)
    assert max(np.linalg.norm(x, 2) for x in vals["D"]) <= 0.2 + 1e-12
    structure = feedback(a * control.tf([1.0], [1.0, 1.0]), 1).block_structure()
    assert structure == [("a", "real", (1, 1), 1)]
    m, blocks = (a * control.tf([1.0], [1.0, 1.0])).lft_form()
    assert blocks == [("a", "real", (1, 1), 1)] and m.ninputs == 2 and m.noutputs == 2


def test_errors():
    a = ureal("a", 2.0, percentage=30)
    sys = a * control.tf([1.0], [1.0, 1.0])
    with pytest.raises(ModelError, match=r"unknown uncertain parameters \['b'\]"):
        sys.close({"b": 1.0})
    with pytest.raises(ModelError, match=r"a: outside its range .*; got 3"):
        sys.at({"a": 3.0})
    with pytest.raises(ModelError, match="two different uncertain elements are named 'a'"):
        sys + ureal("a", 1.0, percentage=5)
    with pytest.raises(ModelError, match="ureal 'x': "):
        ureal("x", 1.0, percentage=-5)
    with pytest.raises(ModelError, match="strictly proper system has no proper inverse"):
        sys.inv()


def test_satdyn_uncertain_models_close_around_a_python_control_controller():
    um = uncertain_model(satdyn.EXAMPLES / "Spacecraft1u.yaml")
    plant = um.lft("inverse")
    n = plant.shape[0]
    controller = control.append(*[control.ss(control.tf([0.5], [1.0, 2.0]))] * n)
    loop = feedback(plant, controller)
    values = um.random_values(1, seed=4)[0]
    named = dict(zip(um.names, values))
    ref = control.feedback(um.model_at(values).inverse_model(), controller)
    w = np.array([0.3, 2.0])
    assert_allclose(loop.close(named)(1j * w), control.ss(ref)(1j * w), rtol=1e-7, atol=1e-10)
    assert set(loop.counts) == set(um.names)

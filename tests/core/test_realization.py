"""The dense models: B and C built once for both, the inverse's A updated in place on B's rows.

Held to the textbook inverse of a biproper system, (A - B D^-1 C, B D^-1,
-D^-1 C, D^-1) formed with full matrix products (the way the inverse was
built before), to 1e-12 relative, single and batched.
"""

from __future__ import annotations

import numpy as np
from hypothesis import given, settings
from numpy.testing import assert_allclose
from strategies import spacecraft_dicts

import satdyn
from satdyn.batch import build_batch
from satdyn.core.realization import direct_matrices, inverse_matrices, io_matrices

RTOL = 1e-12


def textbook_inverse(a, b, c, d):
    d = 0.5 * (d + np.swapaxes(d, -1, -2))
    d_inv = np.linalg.inv(d)
    d_inv = 0.5 * (d_inv + np.swapaxes(d_inv, -1, -2))
    dc = d_inv @ c
    return a - b @ dc, b @ d_inv, -dc, d_inv


def assert_matrices_close(got, expected):
    for x, y in zip(got, expected):
        assert x.shape == y.shape
        scale = np.abs(y).max() if y.size else 1.0
        assert_allclose(x, y, rtol=RTOL, atol=RTOL * scale)


@settings(max_examples=20, deadline=None)
@given(spacecraft_dicts())
def test_inverse_equals_the_textbook_inverse(data):
    model = satdyn.build_model(satdyn.validate(data))
    sm = model.structure
    assert_matrices_close(inverse_matrices(sm), textbook_inverse(*direct_matrices(sm)))
    assert_matrices_close(inverse_matrices(sm, io_matrices(sm)), textbook_inverse(*direct_matrices(sm)))
    if sm.n_states:
        inv = model.inverse_model()
        assert_matrices_close((inv.A, inv.B, inv.C, inv.D), textbook_inverse(*direct_matrices(sm)))
        direct = model.direct_model()
        assert_matrices_close((direct.A, direct.B, direct.C, direct.D), direct_matrices(sm))


def test_batched_inverse_equals_the_textbook_inverse(examples):
    sc = satdyn.load(examples / "FOUR_CMGs.yaml")  # flexible-free, four spinning tops on joints
    angles = np.random.default_rng(2).uniform(-90, 90, (5, 4))
    sm = build_batch(sc, joint_angles=angles).structure
    assert_matrices_close(inverse_matrices(sm), textbook_inverse(*direct_matrices(sm)))
    sm = build_batch(satdyn.load(examples / "Spacecraft1.yaml"), {"hub.mass": [90.0, 100.0, 110.0]}).structure
    assert_matrices_close(inverse_matrices(sm), textbook_inverse(*direct_matrices(sm)))

"""Batched builds refuse values outside the numeric domain before any work, naming the sample."""

from __future__ import annotations

import numpy as np
import pytest

import satdyn
from satdyn.errors import DescriptionError

SC2 = satdyn.load(satdyn.EXAMPLES / "Spacecraft2.yaml")


@pytest.mark.parametrize("path, values, shown", [
    ("appendages[0].joint.angle", [0.0, np.nan, 3.0], "got nan at index [1]"),
    ("appendages[0].body.modes.frequencies[0]", np.inf, "got inf (1 value in all)"),
    ("appendages[0].body.mass", [1.0, -1e300, 2e300], "got -1e+300 at index [1] (2 values in all)"),
])
def test_values_outside_the_domain_are_refused_with_the_sample(path, values, shown):
    with pytest.raises(DescriptionError, match="must be finite numbers up to 1e\\+12") as info:
        satdyn.build_batch(SC2, {path: values})
    (problem,) = info.value.problems
    assert problem.path == path and shown in str(problem)


def test_nan_joint_angles_are_refused():
    with pytest.raises(DescriptionError, match=r"joint_angles: .* got nan at index \[1, 0\]"):
        satdyn.build_batch(SC2, joint_angles=np.array([[0.0], [np.nan]]))


def test_finite_values_still_build():
    batch = satdyn.build_batch(SC2, {"appendages[0].joint.angle": [0.0, 10.0]})
    assert batch.mass_matrix.shape == (2, 7, 7)

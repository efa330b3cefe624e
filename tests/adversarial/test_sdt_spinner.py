"""A spinning top's inertia terms that SDT's model cannot carry are refused, not dropped."""

from __future__ import annotations

import pytest

from satdyn.errors import DescriptionError
from satdyn.legacy import read_sdt_source

TOP = """
MB.Name = 'Bus'; MB.cg = [0;0;0]; MB.m = 100;
MB.Ixx = 10; MB.Iyy = 10; MB.Izz = 10; MB.Ixy = 0; MB.Ixz = 0; MB.Iyz = 0;
nappend = 1;
SA{1}.Name = 'Wheel'; SA{1}.P = [0;0;0]; SA{1}.TM = eye(3); SA{1}.pivot = 0;
SA{1}.cg = [0;0;0]; SA{1}.omega = 100; SA{1}.m = 1; SA{1}.Ixx = 0.01; SA{1}.Izz = 0.015;
"""


def _problems(extra: str) -> list[str]:
    with pytest.raises(DescriptionError) as info:
        read_sdt_source(TOP + extra, "Top.m")
    return [str(p) for p in info.value.problems]


def test_equal_radial_inertias_and_zero_products_are_accepted():
    sdt = read_sdt_source(TOP + "SA{1}.Iyy = 0.01; SA{1}.Ixy = 0; SA{1}.Ixz = 0; SA{1}.Iyz = 0;",
                          "Top.m")
    body = sdt.data["appendages"][0]["body"]
    assert body["type"] == "spinner" and body["radial_inertia"] == 0.01


def test_unequal_radial_inertias_are_refused_with_both_values():
    (problem,) = _problems("SA{1}.Iyy = 0.02;")
    assert "SA{1}.Iyy: must equal Ixx = 0.01" in problem and problem.endswith("got 0.02")
    assert problem.startswith("Top.m:7:")


@pytest.mark.parametrize("name", ["Ixy", "Ixz", "Iyz"])
def test_products_of_inertia_are_refused(name):
    (problem,) = _problems(f"SA{{1}}.{name} = 0.001;")
    assert f"SA{{1}}.{name}: must be 0: a spinning top is axisymmetric" in problem
    assert problem.endswith("got 0.001")

"""Ports of flexible bodies and the appendages on them: each mistake named by its field path."""

from __future__ import annotations

import copy

import numpy as np
import pytest
import yaml

import satdyn
from satdyn import DescriptionError

# A beam-like body: 2 modes, a port at its tip (shapes 6 x 2).
BODY = {"type": "flexible", "mass": 5.0, "cg": [1.0, 0, 0], "inertia": {"xx": 0.01, "yy": 1.7, "zz": 1.7},
        "modes": {"participation": [[0, 0, 1.2, 0, -1.6, 0], [0, 0.9, 0, 0, 0, 0.5]],
                  "frequencies": [3.0, 11.0], "damping": [0.01, 0.01]},
        "ports": [{"name": "tip", "point": [2.0, 0, 0],
                   "shapes": [[0, 0], [0, 0.6], [0.8, 0], [0, 0], [-0.6, 0], [0, 0.4]]}],
        "appendages": [{"name": "Sensor", "port": "tip",
                        "body": {"type": "rigid", "mass": 0.5, "inertia": {"xx": 1e-3, "yy": 1e-3, "zz": 1e-3}}}]}
GOOD = {"hub": {"name": "Bus", "mass": 100.0, "inertia": {"xx": 10, "yy": 12, "zz": 14}},
        "appendages": [{"name": "Boom", "anchor": [0.5, 0, 0], "body": BODY}]}


def mutated(change) -> dict:
    data = copy.deepcopy(GOOD)
    change(data["appendages"][0]["body"])
    return data


def problems(data, tmp_path) -> list[str]:
    path = tmp_path / "sat.yaml"
    path.write_text(yaml.safe_dump(data))
    with pytest.raises(DescriptionError) as info:
        satdyn.load(path)
    return [str(p) for p in info.value.problems]


def test_good_description_builds(tmp_path):
    path = tmp_path / "sat.yaml"
    path.write_text(yaml.safe_dump(GOOD))
    model = satdyn.build_model(satdyn.load(path))
    assert model.channels[-1] == "Rot. Z Bus"
    assert model.structure.internal_labels == ("Mode 1 Bus/Boom", "Mode 2 Bus/Boom")


def _set(path, value):
    def change(body):
        target = body
        for k in path[:-1]:
            target = target[k]
        target[path[-1]] = value
    return change


@pytest.mark.parametrize("change, expected", [
    (_set(("ports", 0, "point"), [50.0, 0, 0]),
     r"sat\.yaml(:\d+:\d+)?: appendages\[0\]\.body: ports\[0\]\.point: is outside the body: .*; got \[50, 0, 0\]"),
    (_set(("ports", 0, "shapes"), [[0, 0, 0]] * 6),
     r"appendages\[0\]\.body: ports\[0\]\.shapes: must be 6 x N with N = 2, .*; got rows of length 3"),
    (_set(("ports", 0, "shapes"), [[0, 0]] * 5),
     r"appendages\[0\]\.body\.ports\[0\]\.shapes: .*at least 6"),
    (_set(("appendages", 0, "port"), "tipp"),
     r"appendages\[0\]\.body: appendages\[0\]\.port: no port named 'tipp' on this body \(ports: tip\); "
     r"did you mean 'tip'\?; got 'tipp'"),
    (_set(("ports", 0, "flexibility"), (np.eye(6) * 1e-6).tolist()),
     r"appendages\[0\]\.body: ports\[0\]\.flexibility: the residual flexibility .* must be positive "
     r"semi-definite .*smallest eigenvalue"),
    (_set(("ports", 1), {"name": "tip", "point": [1, 0, 0], "shapes": [[0, 0]] * 6}) if False else
     (lambda body: body["ports"].append({"name": "tip", "point": [1, 0, 0], "shapes": [[0, 0]] * 6})),
     r"ports\[1\]\.name: duplicate port name 'tip'"),
])
def test_each_port_mistake_is_reported_with_its_path(tmp_path, change, expected):
    found = problems(mutated(change), tmp_path)
    assert any(__import__("re").search(expected, p) for p in found), found


def test_an_appendage_of_a_flexible_body_needs_a_port(tmp_path):
    found = problems(mutated(lambda b: b["appendages"][0].pop("port")), tmp_path)
    assert any("appendages[0].port: required" in p or "anchor: field required" in p for p in found), found


def test_a_port_on_a_rigid_parent_is_refused(tmp_path):
    data = copy.deepcopy(GOOD)
    data["appendages"].append({"name": "Box", "port": "tip",
                               "body": {"type": "rigid", "mass": 1.0, "inertia": {"xx": 1, "yy": 1, "zz": 1}}})
    found = problems(data, tmp_path)
    assert any("appendages[1].port: only the appendages of a flexible body are attached at ports" in p
               for p in found), found


def test_residual_flexibility_adds_internal_channels():
    """A port with a static flexibility and a load gets residual-flexibility channels."""
    data = copy.deepcopy(GOOD)
    body = data["appendages"][0]["body"]
    psi = np.array(body["ports"][0]["shapes"], dtype=float)
    modal = (psi / np.array([3.0, 11.0]) ** 2) @ psi.T
    body["ports"][0]["flexibility"] = (modal + np.eye(6) * 1e-3).tolist()
    model = satdyn.build_model(satdyn.validate(data))   # the sensor has mass and inertia: fine
    assert any(label.startswith("Residual") for label in model.structure.internal_labels)

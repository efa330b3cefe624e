"""The LFT files: what they contain rebuilds the model at any parameter values."""

import json
from pathlib import Path

import numpy as np
import pytest
import scipy.io
from numpy.testing import assert_allclose

import satdyn
from satdyn.uncertain import uncertain_model
from satdyn.uncertain.export import LFT_FORMAT, write_lft

OMEGA = np.array([1.0, 8.5, 30.0])


def close(a, b, c, d, sizes, deltas, omega):
    """F_u(M, Delta) at s = j omega, from the matrices alone (as MATLAB's lft would)."""
    r = int(sum(sizes))
    delta = np.diag(np.concatenate([np.full(int(n), dk) for n, dk in zip(sizes, deltas)]))
    out = []
    for w in omega:
        m = d + c @ np.linalg.solve(1j * w * np.eye(len(a)) - a, b)
        m11, m12, m21, m22 = m[:r, :r], m[:r, r:], m[r:, :r], m[r:, r:]
        out.append(m22 + m21 @ delta @ np.linalg.solve(np.eye(r) - m11 @ delta, m12))
    return np.moveaxis(np.array(out), 0, -1)


def normalised(p, v):
    x = np.tan(np.deg2rad(v) / p["angle_factor"]) if p["angle"] else v
    n = p["normalisation"]
    return (x - n["v0"]) / (n["a"] - n["c"] * x)


@pytest.fixture(scope="module")
def um():
    return uncertain_model(satdyn.EXAMPLES / "Spacecraft1u.yaml")


def test_json_rebuilds_the_models_at_sampled_values(um, tmp_path):
    doc = json.loads(write_lft(um, tmp_path / "u.json").read_text())
    assert doc["format"] == LFT_FORMAT and doc["channels"] == list(um.channels)
    values = um.random_values(2, seed=5)
    for name in ("inverse", "direct"):
        m = doc[name]
        sizes = [b["size"] for b in m["blocks"]]
        assert [b["name"] for b in m["blocks"]] == [p["name"] for p in doc["parameters"]]
        for v in values:
            deltas = [normalised(p, x) for p, x in zip(doc["parameters"], v)]
            got = close(*(np.array(m[k], dtype=float) for k in "ABCD"), sizes, deltas, OMEGA)
            ref = um.model_at(v).frequency_response(OMEGA, name).frdata
            assert_allclose(got, ref, rtol=1e-9, atol=1e-9 * np.abs(ref).max())


def test_mat_file_holds_what_matlab_needs(um, tmp_path):
    data = scipy.io.loadmat(write_lft(um, tmp_path / "u.mat"), squeeze_me=True, struct_as_record=False)
    inv = data["inverse"]
    assert list(inv.block_names) == list(um.names)
    p = data["parameters"]
    assert [x.name for x in p] == list(um.names)
    assert p[0].nominal == 100.0 and p[0].low == pytest.approx(90.0)
    v = um.random_values(1, seed=1)[0]
    deltas = [(x - q.v0) / (q.a - q.c * x) for q, x in zip(p, v)]
    got = close(inv.A, inv.B, inv.C, inv.D, np.atleast_1d(inv.block_sizes), deltas, OMEGA)
    ref = um.model_at(v).frequency_response(OMEGA).frdata
    assert_allclose(got, ref, rtol=1e-9, atol=1e-9 * np.abs(ref).max())


def test_npz_and_bad_suffix(um, tmp_path):
    data = np.load(write_lft(um, tmp_path / "u.npz"))
    assert list(data["parameter_names"]) == list(um.names)
    assert data["inverse_A"].shape[0] == um.nominal.structure.n_states
    with pytest.raises(ValueError, match="unknown output format '.txt'"):
        write_lft(um, tmp_path / "u.txt")


def test_npz_holds_what_the_json_holds(um, tmp_path):
    doc = json.loads(write_lft(um, tmp_path / "u.json").read_text())
    data = np.load(write_lft(um, tmp_path / "u.npz"))     # no pickled objects: allow_pickle stays off
    assert str(data["format"]) == doc["format"] and str(data["name"]) == doc["name"]
    assert list(data["channels"]) == doc["channels"]
    for name in ("direct", "inverse"):
        for k in "ABCD":
            assert_allclose(data[f"{name}_{k}"], np.array(doc[name][k], dtype=float).reshape(data[f"{name}_{k}"].shape),
                            rtol=0, atol=0)
        assert list(data[f"{name}_block_names"]) == [b["name"] for b in doc[name]["blocks"]]
        assert list(data[f"{name}_block_sizes"]) == [b["size"] for b in doc[name]["blocks"]]
    params = doc["parameters"]
    assert list(data["parameter_names"]) == [p["name"] for p in params]
    assert list(data["parameter_angle"]) == [p["angle"] for p in params]
    assert list(data["parameter_angle_factor"]) == [p["angle_factor"] for p in params]
    for key in ("nominal", "low", "high"):
        assert list(data[f"parameter_{key}"]) == [p[key] for p in params]
    for key in ("v0", "a", "c"):
        assert list(data[f"parameter_{key}"]) == [p["normalisation"][key] for p in params]
    counts = data["parameter_path_counts"]
    split = np.split(data["parameter_paths"], np.cumsum(counts)[:-1])
    assert [list(x) for x in split] == [p["paths"] for p in params]


def _matlab_block(text: str) -> list[str]:
    """The lines of the MATLAB loop that rebuilds the uss, stripped of indentation."""
    start = text.index("load out.mat")
    end = text.index("Mi = lft(blkdiag(blocks{:}), M);", start)
    return [line.strip() for line in text[start:end].splitlines() if line.strip()]


def _matlab(expr: str, **names) -> float:
    """Evaluate a one-line MATLAB expression of the block with Python's arithmetic (same syntax here)."""
    expr = expr.split("%")[0].strip().rstrip(";")
    expr = expr.replace("atand(", "_atand(")
    return eval(expr, {"_atand": lambda x: np.degrees(np.arctan(x))}, names)  # noqa: S307 - our own docs


def test_matlab_lines_normalise_as_satdyn_does_angles_included(tmp_path):
    from types import SimpleNamespace

    import satdyn.uncertain.export as export

    docs = (Path(__file__).resolve().parents[2] / "docs" / "uncertainty.md").read_text(encoding="utf-8")
    lines = _matlab_block(docs)
    assert lines[1:] == _matlab_block(export.__doc__)[1:]     # the docs and the docstring say the same
    formula = next(x for x in lines if x.startswith("d = (u"))[len("d = "):]
    angle = next(x for x in lines if "theta = p.angle_factor*atand(" in x).split("theta = ")[1].split(" deg")[0]
    assert "d = ureal(p.name, 0, 'Range', [-1 1])" in "\n".join(lines)
    src = (satdyn.EXAMPLES / "Spacecraft2.yaml").read_text(encoding="utf-8")
    src = src.replace("angle: 10}   # tilt", "angle: {name: tilt, nominal: 10, plusminus: 5}}   # tilt", 1)
    (tmp_path / "s.yaml").write_text(src, encoding="utf-8")
    um = uncertain_model(tmp_path / "s.yaml")
    doc = json.loads(write_lft(um, tmp_path / "u.json").read_text())
    (tilt,) = [p for p in um.parameters if p.angle]
    rng = np.random.default_rng(3)
    for q, p in zip(doc["parameters"], um.parameters):
        n = SimpleNamespace(**q, **q["normalisation"])
        values = np.concatenate([[p.low, p.nominal, p.high], rng.uniform(p.low, p.high, 5)])
        if q["angle"]:   # the normalised value is the ureal; the formula in the comment gives the angle
            d = p.normalise(values)
            assert_allclose([_matlab(angle, p=n, d=x) for x in d], values, rtol=1e-12)
            assert_allclose(d[:3], [-1, 0, 1], atol=1e-12)
        else:            # pasted as written: d from u, the parameter's own value
            assert_allclose([_matlab(formula, p=n, u=u) for u in values], p.normalise(values), rtol=1e-12,
                            atol=1e-15)
    assert tilt.name == "tilt"

"""docs/fe-import.md runs as written; the example spacecraft with FE solar arrays."""

from __future__ import annotations

from pathlib import Path

import numpy as np
from numpy.testing import assert_allclose

import satdyn
from doc_blocks import run_python_blocks

ROOT = Path(__file__).resolve().parent.parent.parent


def test_the_fe_import_page_runs(examples, tmp_path, monkeypatch):
    ns = run_python_blocks(ROOT / "docs" / "fe-import.md", examples, tmp_path, monkeypatch)
    assert_allclose(ns["wing"].frequencies_hz[:4], [1.645, 3.677, 8.837, 10.88], rtol=1e-3)
    assert_allclose(ns["wing"].mass, 27.0, rtol=1e-6)
    assert ns["kept"].count == 6 and ns["tip"].shape == (6, 6)
    assert_allclose(ns["kept"].positions_at(21), [4.0, 0, 0], atol=1e-9)
    assert ns["sv"].shape == (6, 400)


def test_the_example_with_fe_solar_arrays(examples):
    sc = satdyn.load(examples / "SolarArrayFE.yaml")
    model = satdyn.build_model(sc)
    assert_allclose(model.total_mass, 800 + 2 * 27.0, rtol=1e-9)
    # symmetric wings: the centre of mass stays on the z axis
    assert_allclose(model.total_cg[:2], 0.0, atol=1e-12)
    assert [a.body.modes.count for a in sc.appendages] == [6, 6]
    assert np.all(np.isfinite(model.singular_values(np.logspace(-1, 2, 50))))

"""docs/robust-workflow.md runs; its worst-case gain agrees with sampling and its margins with the checks (slow: ~2 min)."""

import numpy as np
import pytest
from doc_blocks import run_python_blocks


@pytest.mark.slow
def test_cmg_workflow_page(examples, monkeypatch, tmp_path):
    ns = run_python_blocks(examples.parent / "docs" / "robust-workflow.md", examples, tmp_path, monkeypatch,
                           min_blocks=11)
    gain, peaks = ns["gain"], ns["peaks"]
    assert ns["stable"]
    assert gain.nominal <= gain.lower <= gain.upper <= gain.lower * (1 + 1e-3)
    assert max(peaks) <= gain.upper * (1 + 1e-9)          # no sample above the upper bound
    assert peaks[-1] >= gain.lower * (1 - 1e-6)            # the worst values reach the lower bound (direct)
    assert np.all(np.array(peaks) <= gain.upper * (1 + 1e-9))
    margin = ns["margin"]
    assert 1.0 < margin.lower <= margin.upper <= margin.lower * 1.02
    assert abs(margin.crossing_pole.real) < 1e-6 * abs(margin.crossing_pole)
    # Spacecraft1u's loop: the gap, the checks through the LFT and through the rebuilt description
    sc = ns["sc_margin"]
    assert 1.0 < sc.lower <= sc.upper <= sc.lower * 1.02
    assert ns["sc_stable"]
    assert ns["near"].real.max() < 0 < ns["past"].real.max()
    assert ns["worst_gap"] < 1e-6
    assert "residual mass" in ns["_printed"] and "8 rebuilt models, all stable" in ns["_printed"]
    g = ns["sc_gain"]
    assert g.nominal <= g.lower <= g.upper <= g.lower * 1.02
    assert abs(ns["sc_worst_peak"] - g.lower) <= 1e-6 * g.lower        # the rebuilt model reaches it
    assert max(ns["sc_peaks"]) <= g.upper * (1 + 1e-9)

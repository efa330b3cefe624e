"""Every Python block of docs/uncertainty.md runs, in order."""

import matplotlib
from doc_blocks import run_python_blocks


def test_uncertainty_page_code_runs(examples, monkeypatch, tmp_path):
    matplotlib.use("Agg")
    namespace = run_python_blocks(examples.parent / "docs" / "uncertainty.md", examples, tmp_path, monkeypatch,
                                  min_blocks=4)
    assert namespace["wc"].value <= namespace["wc"].nominal_value   # the lowest first mode in the box
    assert (tmp_path / "fig3_8.png").stat().st_size > 10_000
    assert namespace["sys"].nstates == namespace["um"].nominal.structure.n_states
    # print("\n".join(um.describe())) prints lines, not a Python list
    assert "MB_m: nominal 100, variability [-10, 10] %\nw1: nominal 8, variability [-5, 5] %\n" \
        in namespace["_printed"]
    assert "['" not in namespace["_printed"]

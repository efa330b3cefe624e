"""Flexible bodies with ports as users meet them: the docs page, the example, the CLI, the exports."""

from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path

import numpy as np
from numpy.testing import assert_allclose

import satdyn
from doc_blocks import run_python_blocks
from cli_runner import satdyn_command

ROOT = Path(__file__).resolve().parent.parent


def test_docs_page_python_blocks_run(examples, monkeypatch, tmp_path):
    namespace = run_python_blocks(ROOT / "docs" / "flexible-trees.md", examples, tmp_path, monkeypatch)
    sys_ = namespace["sys"]
    assert sys_.output_labels_sdt[6:9] == ("Trans. X Mast/tip", "Trans. Y Mast/tip", "Trans. Z Mast/tip")
    assert sys_.output_labels_sdt[-6:] == ("Rate X Platform", "Rate Y Platform", "Rate Z Platform",
                                           "Angle X Platform", "Angle Y Platform", "Angle Z Platform")
    assert namespace["tip"].shape == (6, 6, 200)
    # the structured point response equals the state-space one
    omega = namespace["omega"][[10, 120]]
    ss_resp = sys_.frequency_response(omega).frdata[6:12]
    assert_allclose(namespace["tip"][..., [10, 120]], ss_resp, atol=1e-7 * np.abs(ss_resp).max())


def test_example_draws_the_pointing_plot(examples, tmp_path):
    out = tmp_path / "pointing.png"
    done = subprocess.run([sys.executable, str(examples / "flexible_mast.py"), str(out)], capture_output=True,
                          text=True, timeout=300)
    assert done.returncode == 0, done.stderr
    assert out.stat().st_size > 10_000


def test_example_instrument_moves_with_the_mast_at_low_frequency(examples):
    sys.path.insert(0, str(examples))
    try:
        from flexible_mast import pointing, rigid_mast
    finally:
        sys.path.pop(0)
    sc = satdyn.load(examples / "FlexibleMast.yaml")
    flexible, rigid = pointing(satdyn.build_model(sc)), pointing(satdyn.build_model(rigid_mast(sc)))
    assert_allclose(flexible(0.01j), rigid(0.01j), rtol=1e-4)
    omega = np.linspace(20.0, 25.0, 500)                                       # the mast's first modes
    peak = np.abs(flexible.frequency_response(omega).frdata).max()
    assert peak > 10 * np.abs(rigid.frequency_response(omega).frdata).max()


def test_cli_summary_lists_the_ports(examples):
    done = satdyn_command("model", examples / "FlexibleMast.yaml")
    assert done.returncode == 0, done.stderr
    assert "Ports (3):" in done.stdout and "Mast/Antenna/feed" in done.stdout
    assert "22 internal channels" in done.stdout


def test_json_export_lists_the_point_outputs(examples, tmp_path):
    out = tmp_path / "m.json"
    done = satdyn_command("export", examples / "FlexibleMast.yaml", "-o", out)
    assert done.returncode == 0, done.stderr
    data = json.loads(out.read_text())
    points = data["point_outputs"]
    assert points["outputs"][:6] == data["channels"]
    assert points["outputs"][6] == "Trans. X Mast/tip" and points["outputs"][-1] == "Angle Z Platform"
    assert np.array(points["C"]).shape[0] == 6 + 3 * 6 + 6
    assert_allclose(np.array(points["D"])[:6], np.array(data["inverse"]["D"]), rtol=1e-12)


def test_sdt_main_is_unchanged_without_ports(examples):
    from satdyn.sdt import main

    out = main(examples / "Spacecraft2.m")
    assert out.liste_IOs[-1] == "Joint: Solar Array/Platform"


def test_notebook_summary_of_a_tree_with_ports(examples):
    html = satdyn.build_model(examples / "FlexibleMast.yaml")._repr_html_()
    assert "<b>Model" in html and "Joint" not in html

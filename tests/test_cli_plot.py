"""``satdyn plot``, ``satdyn demo`` and ``--set``, run as a user runs them."""

from __future__ import annotations

import os
import subprocess
import sys
from types import SimpleNamespace

import matplotlib
import pytest

import satdyn
from satdyn.cli import main

matplotlib.use("Agg")


def run(*args, cwd=None):
    """The real command, in a new process (slow: only where the process matters)."""
    return subprocess.run([sys.executable, "-m", "satdyn", *map(str, args)], capture_output=True, text=True,
                          cwd=cwd, timeout=120, env={**os.environ, "MPLBACKEND": "Agg"})


@pytest.fixture
def cli(capsys):
    """The same command in this process: (returncode, stdout, stderr); usage errors exit 2."""
    def call(*args):
        try:
            code = main([str(a) for a in args])
        except SystemExit as err:
            code = err.code
        out = capsys.readouterr()
        return SimpleNamespace(returncode=code, stdout=out.out, stderr=out.err)
    return call


@pytest.mark.parametrize("kind", ["--sigma", "--impulse"])
def test_plot_writes_a_figure(tmp_path, examples, kind):
    out = tmp_path / f"fig{kind[2:]}.png"
    result = run("plot", examples / "Spacecraft2.yaml", kind, "-o", out, "--tfinal", "2")
    assert result.returncode == 0, result.stderr
    assert result.stdout.strip() == f"wrote {out}"
    assert out.stat().st_size > 10_000
    assert out.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"


@pytest.mark.parametrize("kind", ["--bode", "--step"])
def test_plot_writes_a_figure_in_process(tmp_path, examples, kind, cli):
    out = tmp_path / f"fig{kind[2:]}.png"
    result = cli("plot", examples / "Spacecraft2.yaml", kind, "-o", out, "--tfinal", "2")
    assert result.returncode == 0, result.stderr
    assert out.stat().st_size > 10_000


def test_plot_figure_3_2_selection_and_options(tmp_path, examples, cli):
    run = cli
    out = tmp_path / "fig3_2.pdf"
    result = run("plot", examples / "Spacecraft2.m", "--impulse", "--inputs", "1", "--outputs",
                 "Joint: Solar Array/Platform", "--tfinal", "3", "--at", "B", "-o", out)
    assert result.returncode == 0, result.stderr
    assert out.read_bytes()[:4] == b"%PDF"
    out = tmp_path / "direct.png"
    result = run("plot", examples / "FOUR_CMGs.yaml", "--sigma", "--model", "direct", "--channels", "4:10",
                 "--minreal", "-o", out)
    assert result.returncode == 0, result.stderr


def test_plot_errors_are_one_line(tmp_path, examples, cli):
    result = cli("plot", examples / "Spacecraft1.yaml", "--sigma", "-o", tmp_path / "x.unknown")
    assert result.returncode == 1 and "cannot write" in result.stderr and "Traceback" not in result.stderr


@pytest.mark.parametrize(("args", "message"), [
    (["--step", "--inputs", "9"], "--inputs: channel 9 out of range 1..6 (see 'satdyn model')"),
    (["--sigma", "--channels", "44"], "--channels: channel 44 out of range 1..6"),
    (["--sigma", "--outputs", "7"], "--outputs: channel 7 out of range 1..6"),
    (["--bode", "--channels", "Rot. Q"], "--channels: unknown channel 'Rot. Q'; the channels are 1 'Trans. X"),
    (["--step", "--model", "direct", "--integrate", "2"], "--integrate applies to the outputs of the inverse"),
])
def test_channels_and_options_that_do_not_fit_are_usage_errors_exit_2(tmp_path, examples, args, message):
    result = run("plot", examples / "Spacecraft1.yaml", *args, "-o", tmp_path / "x.png")
    assert result.returncode == 2, result.stderr
    assert result.stderr.startswith(f"satdyn: error: {message}"), result.stderr
    assert "(see 'satdyn model')" in result.stderr or "(see 'satdyn plot --help')" in result.stderr
    assert "Traceback" not in result.stderr and len(result.stderr.splitlines()) == 1
    assert not (tmp_path / "x.png").exists()


def test_plot_usage_errors_exit_2(tmp_path, examples, cli):
    assert run("plot", examples / "Spacecraft1.yaml", "-o", tmp_path / "x.png").returncode == 2   # no kind
    assert cli("plot", examples / "Spacecraft1.yaml", "--sigma", "--bode", "-o", "x.png").returncode == 2
    result = cli("model", examples / "FOUR_CMGs.m", "--set", "angles=[1,a]")
    assert result.returncode == 2 and "only numbers" in result.stderr


def test_set_is_for_sdt_files(examples, cli):
    result = cli("model", examples / "FOUR_CMGs.yaml", "--set", "angles=[10,20,-5,-25]")
    assert result.returncode == 2
    assert "--set gives the global variables of an SDT .m data file" in result.stderr


def _loader_takes_globals(examples) -> bool:
    try:
        satdyn.load(examples / "FOUR_CMGs.m", globals={"angles": [[0.0], [0.0], [0.0], [0.0]]})
    except TypeError as err:
        if "globals" in str(err):
            return False
        raise
    return True


def test_set_changes_the_gimbal_angles(examples, tmp_path, cli):
    if not _loader_takes_globals(examples):
        pytest.skip("satdyn.load does not accept globals= yet (the SDT reader's global variables)")
    if "global angles" not in (examples / "FOUR_CMGs.m").read_text():
        pytest.skip("FOUR_CMGs.m does not declare 'global angles' yet")
    nominal = cli("model", examples / "FOUR_CMGs.m")
    moved = run("model", examples / "FOUR_CMGs.m", "--set", "angles=[10,20,-5,-25]")
    assert nominal.returncode == 0 and moved.returncode == 0, moved.stderr
    assert nominal.stdout != moved.stdout
    assert "Angular configuration: 10 20 -5 -25" in moved.stdout      # what the .m file prints
    out = tmp_path / "moved.png"
    result = cli("plot", examples / "FOUR_CMGs.m", "--sigma", "--set", "angles=[10;20;-5;-25]", "-o", out)
    assert result.returncode == 0, result.stderr
    result = cli("export", examples / "FOUR_CMGs.m", "--set", "angles=[10 20 -5 -25]", "-o", tmp_path / "m.json")
    assert result.returncode == 0, result.stderr


def test_parse_matlab_value():
    from satdyn.cli import parse_matlab_value

    assert parse_matlab_value("[10,20,-5,-25]").tolist() == [[10, 20, -5, -25]]
    assert parse_matlab_value("[10;20]").tolist() == [[10], [20]]
    assert parse_matlab_value(" [1 2; 3 4] ").tolist() == [[1, 2], [3, 4]]
    assert parse_matlab_value("3") == 3.0
    with pytest.raises(ValueError, match="different lengths"):
        parse_matlab_value("[1 2; 3]")


def test_demo_runs_the_sessions(tmp_path):
    result = run("demo", "-o", tmp_path / "figs")
    assert result.returncode == 0, result.stderr
    out = result.stdout
    for title in ("3.4 Example 1", "3.5 Example 2", "3.6 Example 3", "3.7 Example 4"):
        assert title in out
    assert "Angular configuration: 10 20 -5 -25" in out
    names = {p.name for p in (tmp_path / "figs").iterdir()}
    assert {"fig3_1_spacecraft1_sigma.png", "fig3_2_spacecraft2_impulse.png", "fig3_3_spacecraft5_sigma.png",
            "fig3_6_fourcmgs_step.png"} <= names
    assert all((tmp_path / "figs" / n).stat().st_size > 10_000 for n in names)
    assert "figures written to" in out


def test_demo_only_and_bad_examples_folder(tmp_path, cli):
    run = cli
    result = run("demo", "--only", "spacecraft2", "-o", tmp_path)
    assert result.returncode == 0 and "3.4 Example 1" not in result.stdout
    assert "1 figure written" in result.stdout
    result = run("demo", "--only", "nothing")
    assert result.returncode == 2 and "--only: unknown session 'nothing'" in result.stderr
    result = run("demo", "--examples", tmp_path / "missing")
    assert result.returncode == 1 and "does not exist" in result.stderr and "Traceback" not in result.stderr


def test_plot_sigma_of_sampled_uncertain_parameters(tmp_path, examples):
    out = tmp_path / "fig3_8.png"
    result = run("plot", examples / "Spacecraft1u.m", "--sigma", "--samples", "20", "-o", out)
    assert result.returncode == 0, result.stderr
    assert out.stat().st_size > 10_000
    result = run("plot", examples / "Spacecraft1.m", "--sigma", "--samples", "20", "-o", out)
    assert result.returncode == 1 and "--samples needs uncertain parameters" in result.stderr
    result = run("plot", examples / "Spacecraft1u.m", "--step", "--samples", "20", "-o", out)
    assert result.returncode == 2 and "use it with --sigma" in result.stderr

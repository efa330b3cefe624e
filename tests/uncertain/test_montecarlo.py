"""Monte Carlo runs: the per-sample numbers by independent routes, reproducibility across schedulers, files, CLI."""

from __future__ import annotations

import dataclasses
import subprocess
import sys

import numpy as np
import pytest
import yaml
from cli_runner import satdyn_command, satdyn_process
from numpy.testing import assert_allclose, assert_array_equal

import satdyn
from satdyn.core.frequency import direct_response
from satdyn.errors import DescriptionError, ModelError
from satdyn.uncertain.model import uncertain_model
from satdyn.uncertain.montecarlo import FORMAT, MonteCarloResult, monte_carlo
from satdyn.uncertain.parameters import random_values

OMEGA = np.logspace(-1, 3, 40)  # a coarse grid keeps the runs short
RUN_FIELDS = ("elapsed_s", "startup_s", "scheduler")  # what may differ between two runs of the same samples


@pytest.fixture(scope="module")
def sc1u(tmp_path_factory):
    """The guide's Spacecraft1u (nine uncertain parameters) with an uncertain modal frequency too."""
    data = yaml.safe_load((satdyn.EXAMPLES / "Spacecraft1u.yaml").read_text())
    data["appendages"][0]["body"]["modes"]["frequencies"][0] = {"name": "SA1_w1", "nominal": 8.0,
                                                                "percentage": 20}  # crosses the antenna's 8 rad/s
    path = tmp_path_factory.mktemp("montecarlo") / "Spacecraft1u.yaml"
    path.write_text(yaml.safe_dump(data, sort_keys=False))
    return path


@pytest.fixture(scope="module")
def umodel(sc1u):
    return uncertain_model(sc1u)


@pytest.fixture(scope="module")
def serial(umodel):
    return monte_carlo(umodel, 2000, seed=7, chunk_size=250, omega=OMEGA)


def _column(umodel, values, name):
    return values[:, umodel.names.index(name)]


def assert_same_samples(a: MonteCarloResult, b: MonteCarloResult) -> None:
    for f in dataclasses.fields(MonteCarloResult):
        if f.name not in RUN_FIELDS:
            x, y = getattr(a, f.name), getattr(b, f.name)
            if isinstance(x, np.ndarray):
                assert_array_equal(x, y, err_msg=f.name)
            else:
                assert x == y, f.name


def test_samples_follow_the_documented_seeding(umodel, serial):
    children = np.random.SeedSequence(7).spawn(8)
    expected = np.vstack([random_values(umodel.parameters, 250, np.random.default_rng(c)) for c in children])
    assert_array_equal(serial.values, expected)
    assert serial.values.shape == (2000, 10)
    for k, p in enumerate(umodel.parameters):
        assert p.low <= serial.values[:, k].min() and serial.values[:, k].max() <= p.high


def test_mass_properties_equal_the_closed_form(umodel, serial):
    v = serial.values
    mb, m1, m2 = (_column(umodel, v, n) for n in ("MB_m", "SA1_m", "SA2_m"))
    assert_allclose(serial.total_mass, mb + m1 + m2, rtol=1e-13)
    # SA1 turned 90 deg about z (x_a along +Y) then 10 deg by its joint about z_a (Spacecraft2's tilt),
    # SA2 180 deg (y_a along -Y); hub cg [0.3245, 0.0645, 0]
    turn, cgx = np.radians(100.0), _column(umodel, v, "SA1_CGx")
    g1 = np.stack([_column(umodel, v, "SA1_Px") + cgx * np.cos(turn), _column(umodel, v, "SA1_Py") + cgx * np.sin(turn),
                   np.zeros(len(v))], axis=-1)
    g2 = np.stack([np.zeros(len(v)), _column(umodel, v, "SA2_Py") - _column(umodel, v, "SA2_CGy"),
                   _column(umodel, v, "SA2_Pz")], axis=-1)
    moment = mb[:, None] * [0.3245, 0.0645, 0.0] + m1[:, None] * g1 + m2[:, None] * g2
    assert_allclose(serial.total_cg, moment / serial.total_mass[:, None], rtol=1e-12, atol=1e-15)


def test_inverse_model_modes_are_the_eigenvalues_and_zeros_of_the_direct_model(umodel, serial):
    assert serial.n_modes == 6 and (serial.mode_count == 6).all()
    assert np.isfinite(serial.mode_frequency).all()
    assert (np.diff(serial.mode_frequency, axis=1) >= 0).all()
    for i in (0, 1, 999, 1999):
        a = umodel.model_at(serial.values[i]).inverse_model().A
        ev = np.linalg.eigvals(a)
        ev = ev[ev.imag > 0]
        ev = ev[np.argsort(np.abs(ev))]
        assert_allclose(serial.mode_frequency[i], np.abs(ev), rtol=1e-10)
        assert_allclose(serial.mode_damping[i], -ev.real / np.abs(ev), rtol=1e-8)
        # a pole of the inverse model is a zero of the direct model: M(p) is singular (frequency-domain route)
        w, z = serial.mode_frequency[i], serial.mode_damping[i]
        poles = w * (-z + 1j * np.sqrt(1 - z**2))
        m = direct_response(umodel.batch(serial.values[i][None]).structure, poles)[0]
        sv = np.linalg.svd(m, compute_uv=False)
        assert (sv[:, -1] / sv[:, 0] < 1e-8).all()


def test_direct_model_modes_are_the_cantilevered_modes(umodel):
    result = monte_carlo(umodel, 300, seed=3, omega=OMEGA, model="direct")
    w1 = _column(umodel, result.values, "SA1_w1")
    expected = np.sort(np.stack([w1, *(np.full(300, w) for w in (15, 20, 8, 15, 20))], axis=-1), axis=-1)
    assert_allclose(result.mode_frequency, expected, rtol=1e-10)
    assert_allclose(result.mode_damping, 0.005, rtol=1e-8)
    assert (w1 < 8).any() and (w1 > 8).any()


def test_peak_gain_and_envelope_equal_the_dense_models(umodel, serial):
    import control

    for i in (3, 1500):
        sys_ = umodel.model_at(serial.values[i]).inverse_model()
        response = np.asarray(control.frequency_response(sys_, OMEGA).complex)  # (n, n, F)
        sv = np.linalg.svd(np.moveaxis(response, -1, 0), compute_uv=False)[:, 0]
        assert serial.peak_gain[i] == pytest.approx(sv.max(), rel=1e-9)
        assert serial.peak_frequency[i] == OMEGA[np.argmax(sv)]
    everything = umodel.batch(serial.values).singular_values(OMEGA)  # (n, channels, F) in one go
    assert_allclose(serial.sv_min, everything.min(axis=0), rtol=1e-12)
    assert_allclose(serial.sv_max, everything.max(axis=0), rtol=1e-12)
    assert_allclose(serial.sv_mean, everything.mean(axis=0), rtol=1e-12)
    assert_allclose(serial.nominal_sv, umodel.nominal.singular_values(OMEGA), rtol=1e-12)
    assert (serial.sv_min <= serial.nominal_sv).all() and (serial.nominal_sv <= serial.sv_max).all()


@pytest.fixture(scope="module")
def refined(umodel):
    return monte_carlo(umodel, 500, seed=7, chunk_size=250, omega=OMEGA, peak="refined")


@pytest.mark.parametrize("model", ["inverse", "direct"])
def test_the_refined_peak_is_the_top_of_a_dense_scan(umodel, model):
    # independent of the search: the SVD of the dense model's response at every point of a
    # fine grid around the largest gains (python-control's frequency response)
    import control

    grid = monte_carlo(umodel, 60, seed=3, omega=OMEGA, model=model)
    fine = monte_carlo(umodel, 60, seed=3, omega=OMEGA, model=model, peak="refined")
    assert_array_equal(fine.sv_max, grid.sv_max)  # the envelope is the grid's, exactly
    assert_array_equal(fine.sv_mean, grid.sv_mean)
    assert (fine.peak_gain >= grid.peak_gain).all()
    assert ((fine.peak_frequency >= OMEGA[0]) & (fine.peak_frequency <= OMEGA[-1])).all()
    for i in (0, 17, 41):
        m = umodel.model_at(fine.values[i])
        sys_ = m.inverse_model() if model == "inverse" else m.direct_model()
        dense = np.geomspace(OMEGA[0], OMEGA[-1], 4000)
        dense = np.sort(np.concatenate([dense, fine.peak_frequency[i] * (1 + np.linspace(-2e-3, 2e-3, 401))]))
        response = np.asarray(control.frequency_response(sys_, dense).complex)
        sv = np.linalg.svd(np.moveaxis(response, -1, 0), compute_uv=False)[:, 0]
        # the value at the frequency found, and at least the top of the fine scan
        at = np.linalg.svd(np.asarray(control.frequency_response(sys_, [fine.peak_frequency[i]]).complex)[..., 0],
                           compute_uv=False)[0]
        assert fine.peak_gain[i] == pytest.approx(at, rel=1e-9)
        assert fine.peak_gain[i] >= sv.max() * (1 - 1e-6)


def test_the_refined_peak_of_a_tree_with_ports(tmp_path):
    # a flexible mast carrying bodies at its ports (a PortedModel), hub mass uncertain: the peak found
    # is the SVD of the dense state-space model's response at that frequency (a direct solve:
    # python-control's evaluation loses 4e-7 on this model, whose (jw - A) has a condition of 6e14)
    text = ((satdyn.EXAMPLES / "FlexibleMast.yaml").read_text()
            .replace("  mass: 400.0\n", "  mass: {nominal: 400.0, percentage: 10}\n", 1))
    assert "percentage" in text
    (tmp_path / "mast.yaml").write_text(text)
    um = uncertain_model(tmp_path / "mast.yaml")
    omega = np.geomspace(1.0, 1e3, 30)
    grid = monte_carlo(um, 4, seed=2, omega=omega)
    fine = monte_carlo(um, 4, seed=2, omega=omega, peak="refined")
    assert (fine.peak_gain >= grid.peak_gain).all() and fine.peak_gain.max() > 1.01 * grid.peak_gain.max()
    for i in range(4):
        sys_ = um.model_at(fine.values[i]).inverse_model()
        a, b, c, d = (np.asarray(x) for x in (sys_.A, sys_.B, sys_.C, sys_.D))
        response = c @ np.linalg.solve(1j * fine.peak_frequency[i] * np.eye(len(a)) - a, b) + d
        assert fine.peak_gain[i] == pytest.approx(np.linalg.svd(response, compute_uv=False)[0], rel=1e-10)


def test_the_refined_peak_does_not_depend_on_the_grid(umodel, refined, serial):
    # the grid's peak misses the tops of resonances between its points; refined, a coarse grid
    # (the envelope's) gives the peak of a fine one
    assert (refined.peak_gain >= serial.peak_gain[:500]).all()
    assert refined.peak_gain.min() > 1.5 * serial.peak_gain[:500].min()  # the grid missed whole resonances
    ends = monte_carlo(umodel, 500, seed=7, chunk_size=250, omega=OMEGA[[0, -1]], peak="refined")
    assert_allclose(ends.peak_gain, refined.peak_gain, rtol=1e-6)
    assert refined.peak == "refined" and serial.peak == "grid"
    text = "\n".join(refined.summary())
    assert "refined at the resonances" in text
    # the nominal's peak in parentheses is the grid's, and says so
    nominal = f"({refined.nominal_sv[0].max():.6g} on the grid)"
    assert nominal in text and nominal not in "\n".join(serial.summary())


def test_a_refined_run_resumes_and_saves(umodel, refined, tmp_path):
    first = monte_carlo(umodel, 250, seed=7, chunk_size=250, omega=OMEGA, peak="refined")
    assert_same_samples(monte_carlo(umodel, 500, resume=first), refined)
    with pytest.raises(ModelError, match=r"differs in peak 'refined' \(now 'grid'\)"):
        monte_carlo(umodel, 500, resume=first, peak="grid")
    assert_same_samples(MonteCarloResult.load(refined.save(tmp_path / "r.npz")), refined)
    with pytest.raises(ValueError, match="peak must be 'grid' or 'refined'; got 'top'"):
        monte_carlo(umodel, 10, peak="top")


def test_default_grid_and_nominal_values(umodel):
    result = monte_carlo(umodel, 5)
    assert_array_equal(result.omega, umodel.nominal.default_omega(200))
    assert result.nominal_total_mass == pytest.approx(170.0)
    assert_allclose(result.parameter_nominal, [p.nominal for p in umodel.parameters])
    assert result.parameter_names == umodel.names and result.channels == umodel.channels


def test_a_local_cluster_and_a_client_give_the_serial_arrays_bit_for_bit(umodel, serial):
    distributed = pytest.importorskip("distributed")
    local = monte_carlo(umodel, 2000, seed=7, chunk_size=250, omega=OMEGA, scheduler="local", workers=2)
    assert local.scheduler == "local cluster, 2 worker processes"
    assert_same_samples(serial, local)
    with distributed.Client(processes=False, n_workers=3, threads_per_worker=1, dashboard_address=None) as client:
        threaded = monte_carlo(umodel, 2000, seed=7, chunk_size=250, omega=OMEGA, scheduler=client)
        assert client.status == "running"  # a client given is left open
    assert_same_samples(serial, threaded)


def test_samples_depend_on_seed_and_chunk_size_only(umodel, serial):
    shorter = monte_carlo(umodel, 1130, seed=7, chunk_size=250, omega=OMEGA)  # a prefix, last chunk cut
    assert_array_equal(shorter.values, serial.values[:1130])
    assert_allclose(shorter.mode_frequency, serial.mode_frequency[:1130], rtol=1e-12)
    assert_allclose(shorter.peak_gain, serial.peak_gain[:1130], rtol=1e-12)
    other_seed = monte_carlo(umodel, 100, seed=8, chunk_size=250, omega=OMEGA)
    assert not np.isin(other_seed.values, serial.values).any()
    # chunk k draws the first samples of the k-th child stream, whatever the chunk size
    other_chunks = monte_carlo(umodel, 300, seed=7, chunk_size=100, omega=OMEGA)
    for k in range(3):
        assert_array_equal(other_chunks.values[100 * k:100 * (k + 1)], serial.values[250 * k:250 * k + 100])


def test_save_and_load_round_trip(tmp_path, serial):
    path = serial.save(tmp_path / "run.npz")
    assert path == tmp_path / "run.npz"
    back = MonteCarloResult.load(path)
    assert_same_samples(serial, back)
    assert (back.elapsed_s, back.startup_s, back.scheduler) == (serial.elapsed_s, 0.0, "serial")
    assert back.summary() == serial.summary()
    with np.load(path) as data:  # no pickles: readable anywhere numpy is
        assert str(data["format"]) == FORMAT
        assert set(data.files) == {"format"} | {f.name for f in dataclasses.fields(MonteCarloResult)}
        assert data["channels"].dtype.kind == "U" and data["values"].shape == (2000, 10)
    np.savez(tmp_path / "other.npz", x=np.zeros(3))
    with pytest.raises(ModelError, match="not a satdyn Monte Carlo file"):
        MonteCarloResult.load(tmp_path / "other.npz")


def test_summary(serial):
    text = "\n".join(serial.summary())
    assert "Monte Carlo: 2,000 samples of the inverse model of Spacecraft1u (seed 7, chunks of 250)" in text
    assert "samples/s (serial)" in text
    assert "SA1_w1" in text and "MB_m" in text
    assert "total mass" in text and "peak singular value" in text
    rows = [line.split() for line in serial.summary() if line.strip()[:1].isdigit() and len(line.split()) == 7]
    assert [int(r[0]) for r in rows] == [1, 2, 3, 4, 5, 6]
    lo, hi = float(rows[0][2]), float(rows[0][3])
    assert lo == pytest.approx(np.min(serial.mode_frequency[:, 0]), rel=1e-4)
    assert hi == pytest.approx(np.max(serial.mode_frequency[:, 0]), rel=1e-4)


def test_a_model_without_modes(tmp_path):
    sc = satdyn.loads("hub: {name: Hub, mass: {name: m, nominal: 100, percentage: 10}, cg: [0, 0, 0],\n"
                      "      inertia: {xx: 10, yy: 12, zz: 14}}\n")
    result = monte_carlo(uncertain_model(sc), 50, omega=OMEGA)
    assert result.mode_frequency.shape == (50, 0) and (result.mode_count == 0).all()
    assert_allclose(result.peak_gain, 1 / np.minimum(_column(uncertain_model(sc), result.values, "m"), 10))
    assert "has no oscillatory modes" in "\n".join(result.summary())
    MonteCarloResult.load(result.save(tmp_path / "rigid.npz"))


def test_progress_bar_on_a_stream_that_is_not_a_terminal(umodel, capsys):
    monte_carlo(umodel, 400, chunk_size=100, omega=OMEGA, progress=True)
    out, err = capsys.readouterr()
    assert out == ""
    lines = err.strip().splitlines()
    # a line at once (0 %), then one per tenth of the run: here per chunk of a quarter
    assert len(lines) == 5 and "\r" not in err
    assert "  0%  0/400 samples" in lines[0]
    assert lines[-1].startswith("[#####") and "100%  400/400 samples" in lines[-1]


def test_errors(umodel, sc1u, examples):
    with pytest.raises(ModelError, match="Spacecraft1 has no uncertain parameters to sample"):
        monte_carlo(examples / "Spacecraft1.yaml", 10)
    for kwargs, message in (({"scheduler": "threads"}, "scheduler must be 'serial', 'local'"),
                            ({"model": "sideways"}, "model must be 'inverse' or 'direct'"),
                            ({"chunk_size": 0}, "chunk_size must be an integer >= 1"),
                            ({"seed": -1}, "seed must be an integer >= 0"),
                            ({"workers": 2}, "workers applies to scheduler='local'"),
                            ({"omega": [[1.0, 2.0]]}, "omega must be a 1-D array")):
        with pytest.raises(ValueError, match=message):
            monte_carlo(umodel, 10, **kwargs)
    with pytest.raises(ValueError, match="n must be an integer >= 1"):
        monte_carlo(umodel, 0)
    bad = sc1u.read_text().replace("percentage: 10", "range: [-10, 110]", 1)  # MB_m may go negative
    # refused when the description is read, before any sample is drawn
    with pytest.raises(DescriptionError, match=r"hub\.mass: the uncertain range leaves the physical domain: "
                                               r"at MB_m = -10 \(its low end\) the mass is not > 0"):
        satdyn.loads(bad)


# ---------------------------------------------------------------------- satdyn sample


def run(*args, cwd=None):
    """``satdyn sample ARGS`` in this process (the cluster and Ctrl-C tests start real processes)."""
    return satdyn_command("sample", *args, cwd=cwd)


def test_cli_sample_writes_the_file_and_prints_the_summary(tmp_path, sc1u):
    out = tmp_path / "results.npz"
    result = run(sc1u, "-n", "300", "--seed", "4", "--chunk-size", "100", "-o", out, "--progress")
    assert result.returncode == 0, result.stderr
    assert "Monte Carlo: 300 samples of the inverse model of Spacecraft1u (seed 4, chunks of 100)" in result.stdout
    assert "SA2_CGy" in result.stdout and "natural frequency (rad/s)" in result.stdout
    assert result.stdout.rstrip().endswith(f"wrote {out}")
    assert "100%  300/300 samples" in result.stderr and "Traceback" not in result.stderr
    saved = MonteCarloResult.load(out)
    assert (saved.n, saved.seed, saved.chunk_size, saved.model) == (300, 4, 100, "inverse")
    again = monte_carlo(uncertain_model(sc1u), 300, seed=4, chunk_size=100)
    assert_array_equal(saved.mode_frequency, again.mode_frequency)


def test_cli_sample_direct_model_and_a_count_in_exponent_form(tmp_path, sc1u):
    result = run(sc1u, "-n", "2e2", "--model", "direct", "-o", tmp_path / "d.npz")
    assert result.returncode == 0, result.stderr
    assert "200 samples of the direct model" in result.stdout and result.stderr == ""


def test_cli_sample_refined_peak(tmp_path, sc1u):
    result = run(sc1u, "-n", "100", "--peak", "refined", "-o", tmp_path / "r.npz")
    assert result.returncode == 0, result.stderr
    assert "refined at the resonances" in result.stdout
    assert MonteCarloResult.load(tmp_path / "r.npz").peak == "refined"


SDT_FILE = """\
global hubmass
if isempty(hubmass), hubmass = 100; end
MB.Name = 'Hub'; MB.cg = [0; 0; 0]; MB.m = ureal('MB_m', hubmass, 'Percentage', 10);
MB.Ixx = 10; MB.Iyy = 10; MB.Izz = 10;
nappend = 1;
SA{1}.Name = 'Panel'; SA{1}.P = [0; 1; 0]; SA{1}.TM = eye(3);
SA{1}.cg = [0; 1; 0]; SA{1}.m = 20; SA{1}.Ixx = 2; SA{1}.Iyy = 1; SA{1}.Izz = 2;
"""


def test_cli_sample_of_an_sdt_file_with_ureal_and_a_global(tmp_path):
    (tmp_path / "hub.m").write_text(SDT_FILE)
    result = run("hub.m", "-n", "50", "--set", "hubmass=200", "-o", "r.npz", cwd=tmp_path)
    assert result.returncode == 0, result.stderr
    assert "Monte Carlo: 50 samples of the inverse model of hub" in result.stdout
    saved = MonteCarloResult.load(tmp_path / "r.npz")
    assert (saved.parameter_low[0], saved.parameter_high[0]) == (180.0, 220.0)
    assert saved.nominal_total_mass == 220.0 and (saved.total_mass >= 200).all() and (saved.total_mass <= 240).all()


def test_cli_sample_errors(tmp_path, sc1u, examples):
    result = run(examples / "Spacecraft1.yaml", "-n", "10", "-o", tmp_path / "r.npz")
    assert result.returncode == 1
    assert result.stderr.startswith("satdyn: error: Spacecraft1 has no uncertain parameters to sample")
    assert "Traceback" not in result.stderr and not (tmp_path / "r.npz").exists()
    result = run(sc1u, "-n", "10", "-o", tmp_path / "r.npz", "--scheduler", "threads")
    assert result.returncode == 1 and "scheduler must be 'serial', 'local'" in result.stderr
    assert "Traceback" not in result.stderr
    result = run(sc1u, "-n", "0", "-o", tmp_path / "r.npz")
    assert result.returncode == 2 and "argument -n/--samples: expected a positive integer; got '0'" in result.stderr


@pytest.mark.parametrize("args, status, message", [
    (["-n", "10", "-o", "r.csv"], 1, "-o: the results are written to an .npz file; got 'r.csv'"),
    (["-n", "10", "-o", "nowhere/r.npz"], 1, "-o: no folder 'nowhere' to write r.npz in"),
    (["-n", "10", "-o", "r.npz", "--workers", "2"], 2, "--workers sets the size of --scheduler local"),
    (["-n", "10", "-o", "r.npz", "--set", "x=1"], 2, "--set gives the global variables of an SDT .m data file"),
    (["-o", "r.npz"], 2, "-n N (the number of samples) is required, unless --resume continues a run"),
])
def test_cli_sample_refuses_before_sampling(tmp_path, sc1u, capsys, monkeypatch, args, status, message):
    from satdyn.cli import main

    monkeypatch.chdir(tmp_path)
    assert main(["sample", str(sc1u), *args]) == status
    out, err = capsys.readouterr()
    assert err.startswith(f"satdyn: error: {message}") and err.count("\n") == 1 and out == ""
    assert list(tmp_path.iterdir()) == []


def test_cli_sample_runs_on_a_local_cluster_when_there_are_several_chunks(tmp_path, sc1u):
    result = satdyn_process("sample", sc1u, "-n", "300", "--chunk-size", "100", "--workers", "2", "-o",
                            tmp_path / "r.npz")
    assert result.returncode == 0, result.stderr
    assert "(local cluster, 2 worker processes" in result.stdout
    assert result.stderr == ""        # no progress bar when stderr is not a terminal
    serial = run(sc1u, "-n", "300", "--chunk-size", "100", "--scheduler", "serial", "-o", tmp_path / "s.npz")
    assert "(serial)" in serial.stdout
    a, b = np.load(tmp_path / "r.npz"), np.load(tmp_path / "s.npz")
    np.testing.assert_array_equal(a["mode_frequency"], b["mode_frequency"])


# ------------------------------------------------------------- resume and extend


def test_a_run_extended_is_the_single_run_bit_for_bit(umodel, serial):
    first = monte_carlo(umodel, 1000, seed=7, chunk_size=250, omega=OMEGA)
    assert first.complete and first.n_requested == 1000
    extended = monte_carlo(umodel, 2000, resume=first)                  # seed, chunks, grid from the run
    assert_same_samples(extended, serial)
    # a run that ends with a short chunk: that chunk is computed again, whole
    short = monte_carlo(umodel, 1100, seed=7, chunk_size=250, omega=OMEGA)
    assert_same_samples(monte_carlo(umodel, 2000, resume=short), serial)


def test_an_interrupted_run_keeps_its_complete_chunks_and_resumes(umodel, serial, tmp_path, monkeypatch):
    from satdyn.errors import RunInterrupted
    from satdyn.uncertain import montecarlo as mc

    run_chunk = mc._run_chunk

    def stop_at_chunk_3(chunk, *args, **kwargs):
        if chunk.index == 3:
            raise KeyboardInterrupt
        return run_chunk(chunk, *args, **kwargs)

    monkeypatch.setattr(mc, "_run_chunk", stop_at_chunk_3)
    with pytest.raises(RunInterrupted, match="interrupted after 750 of 2,000 samples") as info:
        monte_carlo(umodel, 2000, seed=7, chunk_size=250, omega=OMEGA)
    partial = info.value.partial
    assert isinstance(info.value, KeyboardInterrupt)
    assert (partial.n, partial.n_requested, partial.complete) == (750, 2000, False)
    assert_array_equal(partial.values, serial.values[:750])
    assert "750 samples (interrupted: 2,000 asked for)" in partial.summary()[0]
    monkeypatch.setattr(mc, "_run_chunk", run_chunk)
    partial.save(tmp_path / "partial.npz")
    resumed = monte_carlo(umodel, resume=MonteCarloResult.load(tmp_path / "partial.npz"))
    assert_same_samples(resumed, serial)


def test_resume_refuses_a_run_of_other_samples(umodel, serial, sc1u, examples):
    for kwargs, message in (({"seed": 8}, r"differs in seed 7 \(now 8\)"),
                            ({"chunk_size": 100}, r"differs in chunk size 250 \(now 100\)"),
                            ({"model": "direct"}, r"differs in model 'inverse' \(now 'direct'\)"),
                            ({"omega": OMEGA[:-1]}, "differs in the frequency grid"),
                            ({"n": 1000}, r"has 2,000 samples already; ask for more \(got n=1,000\)")):
        with pytest.raises(ModelError, match=message):
            monte_carlo(umodel, resume=serial, **kwargs)
    other = uncertain_model(examples / "Spacecraft1u.yaml")
    with pytest.raises(ModelError, match="differs in parameters"):
        monte_carlo(other, resume=serial)


def test_cli_sample_ctrl_c_saves_and_says_how_to_resume(tmp_path, sc1u):
    import signal
    import time

    out = tmp_path / "run.npz"
    # 1,500 samples: the interrupt, sent at the first tenth, lands seconds before the run's end even on
    # a quiet machine (at 600 the run could end first), and the child takes Ctrl-C whatever the
    # disposition of SIGINT it would inherit from this process
    args = [sys.executable, "-m", "satdyn", "sample", str(sc1u), "-n", "1500", "--chunk-size", "50", "-o", str(out),
            "--scheduler", "serial", "--progress"]
    proc = subprocess.Popen(args, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True,
                            preexec_fn=lambda: signal.signal(signal.SIGINT, signal.SIG_DFL))
    lines = []
    deadline = time.monotonic() + 120
    while time.monotonic() < deadline:       # the bar shows at once (0 %), then a line per tenth
        lines.append(proc.stderr.readline())
        if "samples" in lines[-1] and "  0%" not in lines[-1]:
            break
    assert " 0%  0/1,500 samples" in lines[0], lines
    proc.send_signal(signal.SIGINT)
    stdout, stderr = proc.communicate(timeout=120)
    assert proc.returncode == 130, stderr
    assert "Traceback" not in stderr
    saved = MonteCarloResult.load(out)
    assert saved.n >= 50 and saved.n % 50 == 0 and saved.n_requested == 1500
    assert f"satdyn: interrupted: saved the first {saved.n:,} of 1,500 samples" in stderr
    assert f"resume with:  satdyn sample {sc1u} --resume {out} -o {out}" in stderr
    # the command it gives, as given: the result is the single run's
    resumed = run(sc1u, "--resume", out, "-o", out)
    assert resumed.returncode == 0, resumed.stderr
    assert "Monte Carlo: 1,500 samples" in resumed.stdout
    whole = monte_carlo(uncertain_model(sc1u), 1500, chunk_size=50)
    assert_same_samples(MonteCarloResult.load(out), whole)

"""satdyn benchmarks: every figure is a ratio measured side by side in one run.

Run from the repository root, after ``pip install ".[test]"``::

    python benchmarks/run.py                 # full run (a few minutes on 2 cores)
    python benchmarks/run.py --quick         # smaller sizes, for a smoke test
    python benchmarks/run.py -o results.json

It prints a table and writes the measurements to a JSON file
(``benchmarks/results.json`` by default). Times are the best of a few
repetitions (``time.perf_counter``); peak memory is measured with
``tracemalloc`` (numpy allocations included).
"""

from __future__ import annotations

import argparse
import json
import os
import platform
import sys
import time
import tracemalloc
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parent.parent
sys.path[:0] = [str(ROOT / "benchmarks"), str(ROOT / "tests")]

import control  # noqa: E402

import satdyn  # noqa: E402
from satdyn.batch import build_batch  # noqa: E402
from satdyn.samples import flexible_spacecraft, robotic_arm  # noqa: E402


def best(fn, repeat: int = 3):
    """Best wall time of ``repeat`` calls, and the last result."""
    times = []
    result = None
    for _ in range(repeat):
        t = time.perf_counter()
        result = fn()
        times.append(time.perf_counter() - t)
    return min(times), result


def peak_memory(fn):
    tracemalloc.start()
    tracemalloc.reset_peak()
    fn()
    _, peak = tracemalloc.get_traced_memory()
    tracemalloc.stop()
    return peak


def bench_build(sizes, n_modes=10):
    """1. A hub with N flexible appendages: validation, the model (structured), singular values at 100 frequencies.

    Peak memory covers the three (tracemalloc: Python objects and numpy arrays).
    """
    rows = []
    for n in sizes:
        data = flexible_spacecraft(n, n_modes, seed=n, as_dict=True)
        repeat = 5 if n <= 1000 else 3
        t_validate, sc = best(lambda: satdyn.validate(data), repeat)
        t_build, model = best(lambda: satdyn.build_model(sc), repeat)
        omega = np.logspace(-1, 2, 100)
        t_freq, _ = best(lambda: model.singular_values(omega), repeat)
        memory = peak_memory(lambda: satdyn.build_model(satdyn.validate(data)).singular_values(omega))
        rows.append({"appendages": n, "modes": n * n_modes, "states": model.structure.n_states,
                     "validate_s": t_validate, "build_s": t_build, "sigma_100_freqs_s": t_freq,
                     "peak_memory_MB": memory / 2**20})
    return rows


def bench_sdt_baseline(sizes, n_modes=10):
    """2. The SDT way (python-control algebra + minreal) against satdyn's dense direct and inverse models."""
    from sdt_baseline import sdt_models

    rows = []
    omega = np.array([0.3, 3.0, 17.0, 40.0])
    for n in sizes:
        sc = flexible_spacecraft(n, n_modes, seed=100 + n)
        t_sdt, (direct, inverse) = best(lambda: sdt_models(sc, minimal=True), 1 if n > 20 else 3)
        t_sdt_raw, _ = best(lambda: sdt_models(sc, minimal=False), 1 if n > 20 else 3)

        def ours():
            m = satdyn.build_model(sc)
            return m, m.direct_model(), m.inverse_model()

        t_ours, (model, _, _) = best(ours, 5)
        ref = np.stack([np.asarray(inverse(1j * w)) for w in omega], axis=-1)
        err = np.abs(model.evalfr(1j * omega) - ref).max() / np.abs(ref).max()
        rows.append({"appendages": n, "states": model.structure.n_states, "sdt_with_minreal_s": t_sdt,
                     "sdt_without_minreal_s": t_sdt_raw, "satdyn_dense_models_s": t_ours,
                     "ratio_vs_minreal": t_sdt / t_ours, "ratio_vs_no_minreal": t_sdt_raw / t_ours,
                     "max_relative_difference": err})
    return rows


def bench_frequency(n=200, n_modes=10, n_freq=1000):
    """3. Inverse-model frequency response: structured vs control.frequency_response on the dense model."""
    sc = flexible_spacecraft(n, n_modes, seed=7)
    model = satdyn.build_model(sc)
    omega = np.logspace(-1, 2.5, n_freq)
    t_ours, fast = best(lambda: model.evalfr(1j * omega), 3)
    dense = model.inverse_model()
    t_dense, ref = best(lambda: np.asarray(control.frequency_response(dense, omega).complex), 1)
    err = np.abs(fast - ref).max() / np.abs(ref).max()
    return {"appendages": n, "states": dense.nstates, "frequencies": n_freq, "satdyn_s": t_ours,
            "python_control_s": t_dense, "ratio": t_dense / t_ours, "max_relative_difference": err}


def bench_arm(n_configs=10_000):
    """4. Mass matrices of a 6-link arm at many configurations: batched vs a loop over Pinocchio's crba."""
    import pinocchio as pin
    from reference.pinocchio_reference import pinocchio_model

    rng = np.random.default_rng(4)
    angles = rng.uniform(-180, 180, (n_configs, 6))
    sc = robotic_arm(6)
    t_ours, batch = best(lambda: build_batch(sc, joint_angles=angles, at="O"), 5)
    pmodel, mapping = pinocchio_model(sc.model_dump())
    data = pmodel.createData()
    # revolute joints have one coordinate each; the free-flyer's 7 coordinates shift q by one from v
    qs = np.tile(pin.neutral(pmodel), (n_configs, 1))
    qs[:, [v + 1 for v in mapping.dofs[6:]]] = np.deg2rad(angles)

    def loop():
        out = np.empty((n_configs, pmodel.nv, pmodel.nv))
        for i in range(n_configs):
            out[i] = pin.crba(pmodel, data, qs[i])
        return out

    t_pin, mats = best(loop, 5)
    upper = np.triu(mats)
    mats = upper + np.swapaxes(np.triu(mats, 1), -1, -2)
    ref = mats[:, mapping.dofs][:, :, mapping.dofs]
    err = np.abs(batch.mass_matrix - ref).max() / np.abs(ref).max()
    return {"configurations": n_configs, "satdyn_batched_s": t_ours, "pinocchio_crba_loop_s": t_pin,
            "ratio_satdyn_over_pinocchio": t_ours / t_pin, "max_relative_difference": err}


def bench_cmg_sweep(n_configs=10_000):
    """5. FOUR_CMGs over many gimbal configurations: the gyroscopic mode frequencies."""
    sc = satdyn.load(ROOT / "examples" / "FOUR_CMGs.yaml")
    rng = np.random.default_rng(5)
    angles = rng.uniform(-90, 90, (n_configs, 4))

    def sweep():
        batch = build_batch(sc, joint_angles=angles)
        poles = batch.poles()
        freq = np.abs(poles)
        return np.sort(np.where(poles.imag > 1e-6, freq, np.nan), axis=-1)[:, :3]

    t_batch, freq = best(sweep, 3)
    # the same, one configuration at a time through the dense path, on a sample
    sample = 200
    def single():
        out = []
        for a in angles[:sample]:
            d = sc.model_dump()
            for app, t in zip(d["appendages"], a):
                app["joint"]["angle"] = float(t)
            inv = satdyn.build_model(satdyn.validate(d)).inverse_model()
            ev = np.linalg.eigvals(inv.A)
            out.append(np.sort(np.abs(ev[ev.imag > 1e-6]))[:3])
        return np.array(out)

    t_single, ref = best(single, 1)
    err = np.nanmax(np.abs(freq[:sample] - ref) / ref)
    return {"configurations": n_configs, "batched_s": t_batch, "per_configuration_us": t_batch / n_configs * 1e6,
            "one_at_a_time_per_configuration_us": t_single / sample * 1e6,
            "ratio": (t_single / sample) / (t_batch / n_configs), "max_relative_difference": err,
            "gyroscopic_frequency_range_rad_s": [float(np.nanmin(freq)), float(np.nanmax(freq))]}


def machine() -> dict:
    return {"python": platform.python_version(), "numpy": np.__version__, "control": control.__version__,
            "satdyn": satdyn.__version__, "machine": platform.machine(), "processor": platform.processor(),
            "cpus": os.cpu_count(), "system": platform.platform()}


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--quick", action="store_true", help="smaller sizes (a smoke test)")
    parser.add_argument("-o", "--output", default=str(ROOT / "benchmarks" / "results.json"))
    args = parser.parse_args(argv)
    quick = args.quick
    results = {"machine": machine(), "quick": quick}
    results["build"] = bench_build([10, 100, 1000] if quick else [10, 100, 1000, 10_000])
    results["sdt_baseline"] = bench_sdt_baseline([5, 10] if quick else [5, 10, 20, 50])
    results["frequency_response"] = bench_frequency(n=20 if quick else 200, n_freq=100 if quick else 1000)
    results["arm"] = bench_arm(1000 if quick else 10_000)
    results["cmg_sweep"] = bench_cmg_sweep(1000 if quick else 10_000)
    Path(args.output).write_text(json.dumps(results, indent=1, default=float) + "\n")
    print(render(results))
    print(f"\nwrote {args.output}")
    return 0


def render(r: dict) -> str:
    out = ["1. Build: hub + N flexible appendages (10 modes each)",
           f"   {'N':>6} {'states':>8} {'validate s':>11} {'build s':>9} {'sigma(100) s':>13} {'peak MB':>8}"]
    for row in r["build"]:
        out.append(f"   {row['appendages']:>6} {row['states']:>8} {row['validate_s']:>11.4f} {row['build_s']:>9.4f} "
                   f"{row['sigma_100_freqs_s']:>13.4f} {row['peak_memory_MB']:>8.1f}")
    b = {row["appendages"]: row for row in r["build"]}
    if 10_000 in b and 1000 in b:
        total = {n: b[n]["validate_s"] + b[n]["build_s"] for n in (1000, 10_000)}
        out.append(f"   growth 1,000 -> 10,000 (validate + build): x{total[10_000] / total[1000]:.1f} (target <= 12)")
    out.append("2. SDT-style python-control algebra vs satdyn (dense direct + inverse StateSpace)")
    out.append(f"   {'N':>4} {'states':>7} {'SDT+minreal s':>14} {'SDT s':>8} {'satdyn s':>9} {'ratio':>7} "
               f"{'ratio w/o minreal':>18} {'max rel diff':>13}")
    for row in r["sdt_baseline"]:
        out.append(f"   {row['appendages']:>4} {row['states']:>7} {row['sdt_with_minreal_s']:>14.3f} "
                   f"{row['sdt_without_minreal_s']:>8.3f} {row['satdyn_dense_models_s']:>9.4f} "
                   f"{row['ratio_vs_minreal']:>7.0f} {row['ratio_vs_no_minreal']:>18.0f} "
                   f"{row['max_relative_difference']:>13.1e}")
    f = r["frequency_response"]
    out.append(f"3. Inverse frequency response, N={f['appendages']} ({f['states']} states), {f['frequencies']} "
               f"frequencies: satdyn {f['satdyn_s']:.4f} s, control.frequency_response {f['python_control_s']:.2f} s, "
               f"ratio {f['ratio']:.0f}, max rel diff {f['max_relative_difference']:.1e}")
    a = r["arm"]
    out.append(f"4. 6-link arm mass matrices at {a['configurations']} configurations: satdyn batched "
               f"{a['satdyn_batched_s']:.4f} s, Pinocchio crba loop {a['pinocchio_crba_loop_s']:.4f} s, "
               f"satdyn/Pinocchio {a['ratio_satdyn_over_pinocchio']:.2f} (target <= 3), "
               f"max rel diff {a['max_relative_difference']:.1e}")
    c = r["cmg_sweep"]
    out.append(f"5. FOUR_CMGs gyroscopic modes at {c['configurations']} gimbal configurations: {c['batched_s']:.3f} s "
               f"({c['per_configuration_us']:.1f} us per configuration; one at a time "
               f"{c['one_at_a_time_per_configuration_us']:.0f} us, ratio {c['ratio']:.0f}); frequencies "
               f"{c['gyroscopic_frequency_range_rad_s'][0]:.1f}-{c['gyroscopic_frequency_range_rad_s'][1]:.1f} rad/s")
    return "\n".join(out)


if __name__ == "__main__":
    sys.exit(main())

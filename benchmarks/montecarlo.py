"""Monte Carlo throughput: samples per second, serial and on a local Dask cluster, measured side by side.

Run from the repository root, after ``pip install ".[test]"``::

    python benchmarks/montecarlo.py             # n = 1e5, serial and 2 workers (10 minutes or more on 2 cores)
    python benchmarks/montecarlo.py --large     # also n = 1e6 (hours on 2 loaded cores)
    python benchmarks/montecarlo.py --quick     # n = 2e4 (a few minutes)
    python benchmarks/montecarlo.py -n 5000     # any n
    python benchmarks/montecarlo.py --breakdown # the cost per sample of each step only
    python benchmarks/montecarlo.py --options 2000  # peak="refined" and coarser grids beside the default
    python benchmarks/montecarlo.py --workers 4 -o mc.json

The model is Spacecraft1u (the guide's section 3.9: Spacecraft1 with nine
uncertain masses, centres of mass and anchor coordinates), read from the
examples when the file is there and otherwise made from Spacecraft1.yaml
with the same nine parameters. Each run is the inverse model at the default
200 frequencies. Times are single runs (a run is long: minutes, not
milliseconds), with ``time.perf_counter``: ``total_s`` covers everything,
starting and closing the cluster included; ``compute_s`` is from the first
chunk sent to the last combined. Every cluster run is checked bit for bit
against the serial run of the same n. Writes ``benchmarks/montecarlo.json``
by default.
"""

from __future__ import annotations

import argparse
import json
import os
import platform
import resource
import sys
import time
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parent.parent

import satdyn  # noqa: E402
from satdyn.uncertain.model import uncertain_model  # noqa: E402
from satdyn.uncertain.montecarlo import BLOCK_ELEMENTS, DEFAULT_CHUNK_SIZE, block_size, monte_carlo  # noqa: E402

#: The nine parameters of Spacecraft1u (guide, section 3.9): path -> (name, nominal, spread).
SPACECRAFT1U = {
    ("hub", "mass"): ("MB_m", 100.0, {"percentage": 10}),
    ("appendages", 0, "anchor", 0): ("SA1_Px", 0.0, {"range": [-0.01, 0.01]}),
    ("appendages", 0, "anchor", 1): ("SA1_Py", 1.0, {"percentage": 10}),
    ("appendages", 0, "body", "mass"): ("SA1_m", 50.0, {"percentage": 10}),
    ("appendages", 0, "body", "cg", 0): ("SA1_CGx", 1.0, {"percentage": 10}),
    ("appendages", 1, "anchor", 1): ("SA2_Py", -1.0, {"percentage": 10}),
    ("appendages", 1, "anchor", 2): ("SA2_Pz", 0.0, {"range": [-0.01, 0.01]}),
    ("appendages", 1, "body", "mass"): ("SA2_m", 20.0, {"percentage": 10}),
    ("appendages", 1, "body", "cg", 1): ("SA2_CGy", 1.0, {"percentage": 10}),
}


def spacecraft1u():
    """The uncertain Spacecraft1 of the guide, and where it came from."""
    shipped = satdyn.EXAMPLES / "Spacecraft1u.yaml"
    if shipped.exists():
        return uncertain_model(shipped), "examples/Spacecraft1u.yaml"
    import yaml

    data = yaml.safe_load((satdyn.EXAMPLES / "Spacecraft1.yaml").read_text())
    for loc, (name, nominal, spread) in SPACECRAFT1U.items():
        target = data
        for part in loc[:-1]:
            target = target[part]
        target[loc[-1]] = {"name": name, "nominal": nominal, **spread}
    return uncertain_model(satdyn.validate(data)), "Spacecraft1.yaml + the nine parameters of Spacecraft1u"


def breakdown(umodel, samples: int) -> dict:
    """Where a block's time goes: the build, the singular values at 200 frequencies, the eigenvalues.

    Beside them, measured in the same loop: the singular values as they were computed before (the
    SVD of every 6 x 6 response) and the largest difference between the two.
    """
    from satdyn.model import _response
    from satdyn.threads import limited_blas

    values = umodel.random_values(samples, seed=0)
    omega = umodel.nominal.default_omega(200)
    times = {"build": [], "singular_values": [], "singular_values_svd": [], "poles": []}
    with limited_blas():
        for _ in range(5):  # best of 5
            t0 = time.perf_counter()
            batch = umodel.batch(values)
            t1 = time.perf_counter()
            sv = batch.singular_values(omega)
            t2 = time.perf_counter()
            svd = 1.0 / np.linalg.svd(_response(batch.structure, 1j * omega, "direct"), compute_uv=False)[..., ::-1]
            t3 = time.perf_counter()
            batch.poles()
            t4 = time.perf_counter()
            for key, dt in zip(times, (t1 - t0, t2 - t1, t3 - t2, t4 - t3)):
                times[key].append(dt)
    difference = float(np.abs(sv - np.moveaxis(svd, -2, -1)).max() / np.abs(svd).max())
    return {"samples": samples, **{f"{key}_us_per_sample": min(t) / samples * 1e6 for key, t in times.items()},
            "svd_over_eigen": min(times["singular_values_svd"]) / min(times["singular_values"]),
            "max_relative_difference_to_svd": difference}


def options(umodel, n: int, repeat: int = 3) -> list[dict]:
    """Serial samples/s of the peak and grid options side by side (best of ``repeat``), same samples.

    The default (200 frequencies, the grid's peak), the same grid with the peak refined at the
    resonances, and the refined peak with the envelope on 20 and on 2 frequencies (the range).
    """
    full = umodel.nominal.default_omega(200)
    cases = [("200 frequencies, grid peak", full, "grid"), ("200 frequencies, refined peak", full, "refined"),
             ("20 frequencies, refined peak", np.geomspace(full[0], full[-1], 20), "refined"),
             ("2 frequencies (the range), refined peak", full[[0, -1]], "refined")]
    times = {label: [] for label, _, _ in cases}
    results = {}
    for _ in range(repeat):  # alternated, so that the load falls on every case alike
        for label, omega, peak in cases:
            t = time.perf_counter()
            results[label] = monte_carlo(umodel, n, seed=1, omega=omega, peak=peak)
            times[label].append(time.perf_counter() - t)
    base = results[cases[0][0]]
    return [{"case": label, "n": n, "best_s": min(times[label]), "worst_s": max(times[label]),
             "samples_per_s": n / min(times[label]),
             "peak_over_grid_min": float((results[label].peak_gain / base.peak_gain).min()),
             "peak_over_grid_max": float((results[label].peak_gain / base.peak_gain).max())}
            for label, _, _ in cases]


def run(umodel, n: int, workers: int, chunk_size: int) -> dict:
    """n samples serially, then on a local cluster of ``workers`` processes; the same arrays from both."""
    t = time.perf_counter()
    serial = monte_carlo(umodel, n, chunk_size=chunk_size)
    serial_total = time.perf_counter() - t
    t = time.perf_counter()
    local = monte_carlo(umodel, n, chunk_size=chunk_size, scheduler="local", workers=workers)
    local_total = time.perf_counter() - t
    identical = all(np.array_equal(getattr(serial, k), getattr(local, k), equal_nan=True) for k in
                    ("values", "total_mass", "total_cg", "peak_gain", "peak_frequency", "mode_frequency",
                     "mode_damping", "sv_min", "sv_max", "sv_mean"))
    return {"n": n, "chunk_size": chunk_size, "chunks": -(-n // chunk_size), "workers": workers,
            "serial_total_s": serial_total, "serial_samples_per_s": n / serial_total,
            "local_total_s": local_total, "local_startup_s": local.startup_s, "local_compute_s": local.elapsed_s,
            "local_samples_per_s": n / local_total, "local_compute_samples_per_s": n / local.elapsed_s,
            "speedup": serial_total / local_total, "speedup_compute": serial_total / local.elapsed_s,
            "identical": identical, "modes": serial.n_modes,
            "peak_gain_range": [float(serial.peak_gain.min()), float(serial.peak_gain.max())]}


def machine() -> dict:
    import dask
    import distributed

    return {"python": platform.python_version(), "numpy": np.__version__, "dask": dask.__version__,
            "distributed": distributed.__version__, "satdyn": satdyn.__version__, "machine": platform.machine(),
            "cpus": os.cpu_count(), "system": platform.platform()}


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    size = parser.add_mutually_exclusive_group()
    size.add_argument("--quick", action="store_true", help="n = 2e4 only (a smoke test)")
    size.add_argument("--large", action="store_true", help="also n = 1e6 (hours on 2 loaded cores)")
    size.add_argument("--breakdown", action="store_true",
                      help="only the cost per sample of each step, and of the SVD beside it (seconds)")
    size.add_argument("-n", type=int, default=None, help="this number of samples only")
    size.add_argument("--options", type=int, default=None, metavar="N",
                      help="only the peak and grid options side by side, N samples each (serial)")
    parser.add_argument("--workers", type=int, default=2, help="worker processes of the local cluster (default 2)")
    parser.add_argument("--chunk-size", type=int, default=DEFAULT_CHUNK_SIZE)
    parser.add_argument("-o", "--output", default=str(ROOT / "benchmarks" / "montecarlo.json"))
    args = parser.parse_args(argv)
    umodel, source = spacecraft1u()
    nominal = umodel.nominal
    block = block_size(len(nominal.channels), 200, nominal.structure.n_states)
    results = {"machine": machine(), "model": source, "parameters": len(umodel.parameters),
               "channels": len(nominal.channels), "states": nominal.structure.n_states, "frequencies": 200,
               "block_samples": block, "block_elements": BLOCK_ELEMENTS,
               "breakdown": breakdown(umodel, block), "runs": []}
    load_start = os.getloadavg()[0]
    if args.options:
        rows = options(umodel, args.options)
        load = [load_start, os.getloadavg()[0]]
        Path(args.output).write_text(json.dumps({"machine": machine(), "options": rows, "load_average": load},
                                                indent=1, default=float) + "\n")
        print(f"Monte Carlo options on {source}, {args.options:,} samples each, serial, best of 3 "
              f"(load average {load[0]:.1f} -> {load[1]:.1f}):")
        for r in rows:
            print(f"   {r['case']:<42} {r['best_s']:>7.2f} s (worst {r['worst_s']:.2f})  "
                  f"{r['samples_per_s']:>7,.0f} samples/s  peak / grid peak {r['peak_over_grid_min']:.6g}"
                  f"..{r['peak_over_grid_max']:.6g}")
        return 0
    sizes = [] if args.breakdown else [args.n] if args.n else [20_000] if args.quick else \
        [100_000, 1_000_000] if args.large else [100_000]
    for n in sizes:
        results["runs"].append(run(umodel, n, args.workers, args.chunk_size))
        print(render_run(results["runs"][-1]), flush=True)
    results["load_average"] = [load_start, os.getloadavg()[0]]
    results["max_rss_MB"] = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024
    Path(args.output).write_text(json.dumps(results, indent=1, default=float) + "\n")
    print(render(results))
    print(f"\nwrote {args.output}")
    return 0


def render_run(r: dict) -> str:
    return (f"   {r['n']:>9,} {r['serial_total_s']:>9.1f} {r['serial_samples_per_s']:>9,.0f}  "
            f"{r['local_total_s']:>9.1f} {r['local_startup_s']:>6.1f} {r['local_samples_per_s']:>9,.0f} "
            f"{r['local_compute_samples_per_s']:>9,.0f}  {r['speedup']:>6.2f} {r['speedup_compute']:>6.2f}  "
            f"{'yes' if r['identical'] else 'NO'}")


def render(r: dict) -> str:
    b = r["breakdown"]
    total = b["build_us_per_sample"] + b["singular_values_us_per_sample"] + b["poles_us_per_sample"]
    workers = r["runs"][0]["workers"] if r["runs"] else "?"
    out = [f"Monte Carlo on {r['model']}: {r['parameters']} parameters, {r['channels']} channels, "
           f"{r['states']} states, inverse model at {r['frequencies']} frequencies ({r['machine']['cpus']} CPUs)",
           f"   per sample, blocks of {b['samples']}: build {b['build_us_per_sample']:.1f} us, singular values "
           f"{b['singular_values_us_per_sample']:.0f} us ({100 * b['singular_values_us_per_sample'] / total:.0f} %), "
           f"eigenvalues {b['poles_us_per_sample']:.1f} us",
           f"   singular values by the SVD as before: {b['singular_values_svd_us_per_sample']:.0f} us "
           f"(x{b['svd_over_eigen']:.2f}); largest difference {b['max_relative_difference_to_svd']:.1e} relative",
           f"   load average {r['load_average'][0]:.1f} at the start, {r['load_average'][1]:.1f} at the end",
           f"   {'n':>9} {'serial s':>9} {'samples/s':>9}  {'local s':>9} {'start':>6} {'samples/s':>9} "
           f"{'compute/s':>9}  {'speedup':>6} {'(comp)':>6}  identical   ({workers} workers)"]
    out += [render_run(row) for row in r["runs"]]
    out.append(f"   peak resident memory of this process (serial runs, results held): {r['max_rss_MB']:.0f} MB")
    return "\n".join(out)


if __name__ == "__main__":
    sys.exit(main())

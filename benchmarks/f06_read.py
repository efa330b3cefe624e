"""Reading a large f06: 200 modes of a model of 2,500 grids (about 50 MB).

Run from the repository root::

    python benchmarks/f06_read.py            # writes benchmarks/f06_read.json
    python benchmarks/f06_read.py --quick    # 20 modes, a smoke test

The file is written here in MYSTRAN's layout (the layout of the fixtures of
tests/fem/data, the formats of MYSTRAN's source): the grid point weight
generator, the real eigenvalues, one eigenvector table per mode at every grid,
the modal participation factors and effective masses. Its numbers are
synthetic (sine shapes), which changes nothing to the reading. Every time is
the median of 5 runs, given with the spread and the CPU time of the process
(which the load of a shared machine inflates less than the wall time), beside the time to read the text
alone (the floor of any reader written in Python).
"""

from __future__ import annotations

import argparse
import json
import os
import platform
import sys
import tempfile
import time
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT / "src"))

from satdyn.fem.f06 import read_f06  # noqa: E402


def _e(x: np.ndarray) -> str:
    return "".join(f"{v:14.6E}" for v in x)


def write_f06(path: Path, n_grids: int, n_modes: int) -> None:
    """A MYSTRAN-layout f06 of a 1 m uniform beam of 1 kg clamped at grid 1 (synthetic modes)."""
    x = np.linspace(0.0, 1.0, n_grids)
    omega = 2 * np.pi * (1.0 + np.arange(n_modes)) ** 2
    mass, first, second = 1.0, 0.5, 1.0 / 3.0
    d = np.zeros((6, 6))
    d[[0, 1, 2], [0, 1, 2]] = mass
    d[1, 5] = first
    d[2, 4] = -first
    d[4, 4] = d[5, 5] = second
    d[3, 3] = 1e-4
    lp = np.zeros((n_modes, 6))
    lp[:, 1] = 0.9 / (1.0 + np.arange(n_modes)) ** 1.5
    lp[:, 5] = 0.5 / (1.0 + np.arange(n_modes)) ** 2
    out = [" MYSTRAN Version 18.0.0 (layout of the benchmark)", ""]
    out += ["       O U T P U T   F R O M   T H E   G R I D   P O I N T   W E I G H T   G E N E R A T O R",
            "                                                (reference point is grid point        1)", "",
            "                             6x6 Rigid body mass matrix - about reference point in basic "
            "coordinate system"]
    for row in np.triu(d):
        out.append(f"                      * {_e(row[:3])}  * {_e(row[3:])}  *")
    out += ["", "                                            R E A L   E I G E N V A L U E S",
            "    MODE  EXTRACTION      EIGENVALUE           RADIANS              CYCLES            GENERALIZED"
            "         GENERALIZED", "   NUMBER   ORDER", ""]
    for k, w in enumerate(omega, 1):
        out.append(f"{k:9d}{k:8d}      {w * w:14.6E}      {w:14.6E}      {w / (2 * np.pi):14.6E}      "
                   f"{1.0:14.6E}      {w * w:14.6E}")
    with path.open("w") as f:
        f.write("\n".join(out) + "\n")
        for k in range(n_modes):
            shape = np.zeros((n_grids, 6))
            s = np.sin((k + 0.5) * np.pi * x)
            shape[:, 1] = s
            shape[:, 5] = (k + 0.5) * np.pi * np.cos((k + 0.5) * np.pi * x) * (x > 0)
            shape[0] = 0.0
            rows = [f" OUTPUT FOR EIGENVECTOR {k + 1:8d}", " BENCHMARK", "",
                    "                                                         E I G E N V E C T O R",
                    "           GRID     COORD      T1            T2            T3            R1            R2"
                    "            R3", "                     SYS"]
            rows += [f"{g:15d}{0:9d}{_e(v)}" for g, v in zip(range(1, n_grids + 1), shape)]
            rows += ["                         ------------- ------------- -------------", "", ""]
            f.write("\n".join(rows) + "\n")
        tail = ["", "                                        M O D A L   P A R T I C I P A T I O N   F A C T O R S",
                "                                             (dimensionless, in coordinate sys        0)",
                "                                          Reference point is the PARAM GRDPNT grid:        1", "",
                "             MODE     CYCLES          T1            T2            T3            R1            R2"
                "            R3", "              NUM"]
        tail += [f"{k + 1:17d}{w / (2 * np.pi):14.6E}{_e(-row)}" for k, (w, row) in enumerate(zip(omega, lp))]
        tail += ["", "----", " >> MYSTRAN END"]
        f.write("\n".join(tail) + "\n")


def median_spread(fn, repeat=5):
    """Median, min and max wall time, and the median CPU time of the process (s)."""
    times, cpu = [], []
    for _ in range(repeat):
        t, c = time.perf_counter(), time.process_time()
        fn()
        times.append(time.perf_counter() - t)
        cpu.append(time.process_time() - c)
    times = np.array(times)
    return float(np.median(times)), float(times.min()), float(times.max()), float(np.median(cpu))


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--quick", action="store_true")
    parser.add_argument("-o", "--output", default=str(ROOT / "benchmarks" / "f06_read.json"))
    args = parser.parse_args(argv)
    n_grids, n_modes = (2500, 200) if not args.quick else (500, 20)
    with tempfile.TemporaryDirectory() as tmp:
        path = Path(tmp) / "big.f06"
        write_f06(path, n_grids, n_modes)
        size = path.stat().st_size
        data = read_f06(path)
        assert data.count == n_modes and data.shapes.shape == (n_grids, 6, n_modes)
        read = median_spread(lambda: read_f06(path))
        text = median_spread(lambda: path.read_text(encoding="latin-1"))
        lines = median_spread(lambda: path.read_text(encoding="latin-1").splitlines())
    result = {"file_MB": size / 1e6, "grids": n_grids, "modes": n_modes,
              "read_f06_s": read, "read_text_s": text, "read_text_and_split_lines_s": lines,
              "ratio_read_f06_to_read_text": read[0] / text[0],
              "load_average": os.getloadavg(), "cpus": os.cpu_count(), "python": platform.python_version()}
    print(f"{size / 1e6:.1f} MB, {n_modes} modes x {n_grids} grids: read_f06 {read[0]:.2f} s "
          f"(min {read[1]:.2f}, max {read[2]:.2f}; CPU {read[3]:.2f} s); reading the text {text[0]:.2f} s, and splitting its lines "
          f"{lines[0]:.2f} s; ratio {read[0] / text[0]:.1f}; load average {os.getloadavg()[0]:.1f} on "
          f"{os.cpu_count()} CPUs")
    Path(args.output).write_text(json.dumps(result, indent=2) + "\n")
    return 0


if __name__ == "__main__":
    sys.exit(main())

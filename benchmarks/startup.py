"""Start-up cost of ``import satdyn`` and ``satdyn --version``: CPU seconds of a fresh interpreter.

Usage: ``python benchmarks/startup.py [--repeat 5] [--other SRC_DIR]``. With ``--other`` (the
``src`` folder of another checkout, e.g. before a change), both are measured in the same run,
alternately, so that their ratio does not depend on the machine's load. Reports the min,
median and max over the repeats, and the load average before and after.
"""

from __future__ import annotations

import argparse
import os
import resource
import statistics
import subprocess
import sys
from pathlib import Path

HERE = Path(__file__).resolve().parents[1] / "src"
COMMANDS = {"import satdyn": ["-c", "import satdyn"],
            "import satdyn; load + build_model": ["-c", "import satdyn; satdyn.build_model(satdyn.load("
                                                        "satdyn.EXAMPLES / 'Spacecraft1.yaml'))"],
            "satdyn --version": ["-m", "satdyn", "--version"]}


def cpu_seconds(src: Path, args: list[str]) -> float:
    before = resource.getrusage(resource.RUSAGE_CHILDREN)
    env = {**os.environ, "PYTHONPATH": str(src), "OPENBLAS_NUM_THREADS": "1", "OMP_NUM_THREADS": "1"}
    subprocess.run([sys.executable, *args], env=env, check=True, stdout=subprocess.DEVNULL)
    after = resource.getrusage(resource.RUSAGE_CHILDREN)
    return (after.ru_utime - before.ru_utime) + (after.ru_stime - before.ru_stime)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--repeat", type=int, default=5)
    parser.add_argument("--other", type=Path, help="src folder of another checkout, measured alongside")
    args = parser.parse_args()
    trees = {"this": HERE, **({"other": args.other.resolve()} if args.other else {})}
    print(f"load average before: {os.getloadavg()[0]:.2f}")
    for name, command in COMMANDS.items():
        times = {t: [] for t in trees}
        for _ in range(args.repeat):
            for t, src in trees.items():
                times[t].append(cpu_seconds(src, command))
        for t, values in times.items():
            print(f"{name:<36} {t:<6} CPU s: min {min(values):.3f}  median {statistics.median(values):.3f}  "
                  f"max {max(values):.3f}")
        if args.other:
            ratio = statistics.median(times["other"]) / statistics.median(times["this"])
            print(f"{'':<36} other/this (medians): {ratio:.1f}")
    print(f"load average after: {os.getloadavg()[0]:.2f}")


if __name__ == "__main__":
    main()

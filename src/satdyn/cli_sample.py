"""``satdyn sample``: a Monte Carlo run over the uncertain parameters of a description.

The command's options and its rendering, registered by :mod:`satdyn.cli`
(which stays the one entry point: parse -> call the library -> render ->
exit code). The work is :func:`satdyn.uncertain.montecarlo.monte_carlo`.
"""

from __future__ import annotations

import argparse
import math
import os
import sys
from pathlib import Path

from .cli import _AT_HELP, _UsageError, _global_assignment, _load, _point, add_subfile_root

__all__ = ["add_sample_parser", "run_sample"]


def _count(text: str) -> int:
    """A positive integer, also written 1e6 or 1_000_000 (at most 1e15: counts, not magnitudes)."""
    try:
        value = float(text.replace("_", "")) if any(c in text for c in "eE.") else int(text.replace("_", ""))
    except ValueError:
        raise argparse.ArgumentTypeError(f"expected a positive integer; got {text!r}") from None
    if not math.isfinite(value) or value > 1e15:
        raise argparse.ArgumentTypeError(f"expected a positive integer up to 1e15; got {text!r}")
    if value != int(value) or value < 1:
        raise argparse.ArgumentTypeError(f"expected a positive integer; got {text!r}")
    return int(value)


def add_sample_parser(sub) -> argparse.ArgumentParser:
    """Add ``sample`` to the subcommands of the ``satdyn`` parser."""
    from .uncertain.montecarlo import DEFAULT_CHUNK_SIZE, MAX_SAMPLES, MAX_WORKERS

    sample = sub.add_parser(
        "sample", help="Monte Carlo over the uncertain parameters: modes, peak gain, singular-value envelope",
        description="Draw N samples of the uncertain parameters (uniform in their ranges), build the model at "
                    "each and write to an .npz file, per sample, the parameter values, mass, centre of mass, "
                    "peak singular value and the frequency and damping of each mode, and over the samples the "
                    "min/max/mean of the singular values (guide, section 3.9, Figure 3.8); then print the ranges. "
                    "The samples depend on --seed and --chunk-size only, not on where they are computed. "
                    "Example: satdyn sample Spacecraft1u.yaml -n 1e5 -o results.npz")
    sample.add_argument("file", metavar="FILE", help="spacecraft description with uncertain parameters: "
                                                     ".yaml/.yml or SDT .m data file (ureal)")
    sample.add_argument("-n", "--samples", dest="n", required=True, type=_count, metavar="N",
                        help="number of samples (e.g. 100000 or 1e5)")
    sample.add_argument("-o", "--output", required=True, metavar="OUT", help="results file (.npz)")
    sample.add_argument("--seed", type=int, default=0, metavar="S", help="random seed (default 0)")
    sample.add_argument("--chunk-size", type=_count, default=DEFAULT_CHUNK_SIZE, metavar="K",
                        help=f"samples per chunk, the unit of work of a worker (default {DEFAULT_CHUNK_SIZE:,})")
    sample.add_argument("--scheduler", default="auto", metavar="WHERE",
                        help="local (a Dask cluster of --workers processes on this machine), serial (this "
                             "process) or the address of a Dask scheduler, e.g. tcp://host:8786 (its workers "
                             "need satdyn installed); default auto: local when the run has more than one chunk, "
                             "else serial")
    sample.add_argument("--workers", type=_count, metavar="W",
                        help=f"worker processes of --scheduler local (default: one per CPU, {os.cpu_count()} here; "
                             "more only with --oversubscribe)")
    sample.add_argument("--oversubscribe", action="store_true",
                        help=f"allow more --workers than CPUs (at most {MAX_WORKERS})")
    sample.add_argument("--max-samples", type=_count, default=MAX_SAMPLES, metavar="M",
                        help=f"largest -n accepted (default {MAX_SAMPLES:,}, about 1 GB of results)")
    sample.add_argument("--model", choices=("inverse", "direct"), default="inverse",
                        help="inverse (forces -> accelerations, default) or direct (accelerations -> forces)")
    sample.add_argument("--at", default="G", metavar="POINT", help=_AT_HELP)
    sample.add_argument("--set", dest="globals", action="append", default=[], metavar="NAME=VALUE",
                        type=_global_assignment,
                        help="give a global variable of an SDT .m file (repeatable): a number or a MATLAB "
                             "vector, e.g. --set angles=[10,20,-5,-25]")
    sample.add_argument("--progress", action=argparse.BooleanOptionalAction, default=None,
                        help="show a progress bar on stderr (default: when stderr is a terminal)")
    add_subfile_root(sample)
    sample.add_argument("--debug", action="store_true", help="show the Python traceback on errors")
    return sample


def _fail(message: str, status: int = 1) -> int:
    print(f"satdyn: error: {message}", file=sys.stderr)
    return status


def run_sample(args) -> int:
    """Run ``satdyn sample``; returns the exit status (SatdynError and OSError go to :func:`satdyn.cli.main`)."""
    from .uncertain.model import uncertain_model
    from .uncertain.montecarlo import MAX_WORKERS, monte_carlo

    out = Path(args.output)
    if out.suffix.lower() != ".npz":
        return _fail(f"-o: the results are written to an .npz file; got {args.output!r}")
    if not out.parent.is_dir():  # before the run, not after it
        return _fail(f"-o: no folder {str(out.parent)!r} to write {out.name} in")
    scheduler = args.scheduler
    if scheduler == "auto":
        scheduler = "local" if args.n > args.chunk_size else "serial"
    if args.workers is not None and scheduler != "local":
        return _fail("--workers sets the size of --scheduler local", status=2)
    if args.n > args.max_samples:  # before reading the description: nothing starts
        return _fail(f"-n {args.n:,} is more than --max-samples {args.max_samples:,}; raise --max-samples to "
                     "ask for it", status=2)
    cpus = os.cpu_count() or 1
    if args.workers is not None and args.workers > (MAX_WORKERS if args.oversubscribe else cpus):
        return _fail(f"--workers {args.workers:,} is more than the {cpus} CPUs of this machine; add "
                     "--oversubscribe to start more" if not args.oversubscribe else
                     f"--workers {args.workers:,} is more than {MAX_WORKERS} processes", status=2)
    progress = sys.stderr.isatty() if args.progress is None else args.progress
    try:
        spacecraft, messages = _load(args)
    except _UsageError as err:
        return _fail(str(err))
    for line in messages:  # what the SDT data file printed
        print(line)
    if spacecraft.name is None:
        spacecraft = spacecraft.model_copy(update={"name": Path(args.file).stem})
    umodel = uncertain_model(spacecraft, at=_point(args.at))
    try:
        result = monte_carlo(umodel, args.n, seed=args.seed, chunk_size=args.chunk_size, model=args.model,
                             scheduler=scheduler, workers=args.workers, progress=progress,
                             max_samples=args.max_samples, oversubscribe=args.oversubscribe)
    except KeyboardInterrupt:
        return _fail("interrupted", status=130)
    except ValueError as err:  # ModelError included: no parameters, invalid samples, a bad --scheduler
        if args.debug:
            raise
        return _fail(str(err))
    result.save(out)
    print("\n".join(result.summary()))
    print(f"\nwrote {out}")
    return 0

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
    from .uncertain.results import DEFAULT_CHUNK_SIZE, MAX_SAMPLES, MAX_WORKERS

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
    sample.add_argument("-n", "--samples", dest="n", type=_count, metavar="N",
                        help="number of samples (e.g. 100000 or 1e5); required unless --resume gives it")
    sample.add_argument("-o", "--output", required=True, metavar="OUT", help="results file (.npz)")
    sample.add_argument("--resume", metavar="RUN.npz",
                        help="continue a run stopped by Ctrl-C, or extend a finished one to -n samples: its "
                             "samples are kept and only the others computed (same file, seed and chunk size, "
                             "which it gives); the result is that of one run of N samples")
    sample.add_argument("--seed", type=int, default=None, metavar="S", help="random seed (default 0)")
    sample.add_argument("--chunk-size", type=_count, default=None, metavar="K",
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
    sample.add_argument("--model", choices=("inverse", "direct"), default=None,
                        help="inverse (forces -> accelerations, default) or direct (accelerations -> forces)")
    sample.add_argument("--peak", choices=("grid", "refined"), default=None,
                        help="the peak gain on the frequency grid (default), or refined: also searched at each "
                             "sample's resonances, never below the grid's (see monte_carlo)")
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
    from .errors import RunInterrupted
    from .uncertain.model import uncertain_model
    from .uncertain.montecarlo import DEFAULT_CHUNK_SIZE, MAX_WORKERS, MonteCarloResult, monte_carlo

    out = Path(args.output)
    if out.suffix.lower() != ".npz":
        return _fail(f"-o: the results are written to an .npz file; got {args.output!r}")
    if not out.parent.is_dir():  # before the run, not after it
        return _fail(f"-o: no folder {str(out.parent)!r} to write {out.name} in")
    if args.n is None and args.resume is None:
        raise _UsageError("-n N (the number of samples) is required, unless --resume continues a run")
    previous = MonteCarloResult.load(args.resume) if args.resume is not None else None
    n = args.n if args.n is not None else previous.n_requested
    chunk_size = args.chunk_size or (previous.chunk_size if previous is not None else DEFAULT_CHUNK_SIZE)
    scheduler = args.scheduler
    if scheduler == "auto":
        left = n - (previous.n // chunk_size * chunk_size if previous is not None else 0)
        scheduler = "local" if left > chunk_size else "serial"
    if args.workers is not None and scheduler != "local":
        raise _UsageError("--workers sets the size of --scheduler local")
    if (args.n or 0) > args.max_samples:  # before reading the description: nothing starts
        return _fail(f"-n {args.n:,} is more than --max-samples {args.max_samples:,}; raise --max-samples to "
                     "ask for it", status=2)
    cpus = os.cpu_count() or 1
    if args.workers is not None and args.workers > (MAX_WORKERS if args.oversubscribe else cpus):
        return _fail(f"--workers {args.workers:,} is more than the {cpus} CPUs of this machine; add "
                     "--oversubscribe to start more" if not args.oversubscribe else
                     f"--workers {args.workers:,} is more than {MAX_WORKERS} processes", status=2)
    progress = sys.stderr.isatty() if args.progress is None else args.progress
    spacecraft, messages = _load(args)  # _UsageError (--set on a YAML file) exits 2 in satdyn.cli.main
    for line in messages:  # what the SDT data file printed
        print(line)
    if spacecraft.name is None:
        spacecraft = spacecraft.model_copy(update={"name": Path(args.file).stem})
    umodel = uncertain_model(spacecraft, at=_point(args.at))
    try:
        result = monte_carlo(umodel, n, seed=args.seed, chunk_size=args.chunk_size, model=args.model,
                             scheduler=scheduler, workers=args.workers, progress=progress, resume=previous,
                             max_samples=args.max_samples, oversubscribe=args.oversubscribe, peak=args.peak)
    except RunInterrupted as err:
        return _interrupted(args, out, err.partial, n, chunk_size)
    except ValueError as err:  # ModelError included: no parameters, invalid samples, a bad --scheduler
        if args.debug:
            raise
        return _fail(str(err))
    result.save(out)
    print("\n".join(result.summary()))
    print(f"\nwrote {out}")
    return 0


def _interrupted(args, out: Path, partial, n: int, chunk_size: int) -> int:
    """Ctrl-C: save the complete chunks, say so and how to go on (exit 130, as a shell does)."""
    if partial is None:
        return _fail(f"interrupted before the first chunk of {chunk_size:,} samples was complete; nothing saved",
                     status=130)
    partial.save(out)
    command = ["satdyn", "sample", args.file, "--resume", str(out), "-o", str(out)]
    command += [f"--set={name}={_matlab(value)}" for name, value in args.globals]
    if args.at != "G":
        command += ["--at", args.at]
    print(f"satdyn: interrupted: saved the first {partial.n:,} of {n:,} samples ({partial.n // partial.chunk_size} "
          f"complete chunks of {partial.chunk_size:,}) to {out}\n"
          f"  resume with:  {' '.join(_quote(c) for c in command)}\n"
          f"  (add -n N to extend it to N samples; the result is the one a single run gives)", file=sys.stderr)
    return 130


def _matlab(value) -> str:
    import numpy as np

    a = np.atleast_2d(value)
    if a.size == 1 and np.ndim(value) == 0:
        return f"{float(value):g}"
    return "[" + ";".join(",".join(f"{x:g}" for x in row) for row in a) + "]"


def _quote(text: str) -> str:
    import shlex

    return shlex.quote(text)

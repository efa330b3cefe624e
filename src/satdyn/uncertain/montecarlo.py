"""Monte Carlo analysis of an uncertain model, in one process or on a Dask cluster.

The guide's Figure 3.8 (section 3.9) overlays the singular values of the
inverse model for a few random parameter values; :func:`monte_carlo` does the
same for millions of samples and keeps, per sample, the mass properties, the
peak singular value and the modes, and over all samples the envelope of the
singular values.

Reproducibility: the ``n`` samples are cut into chunks of ``chunk_size``
(the last one shorter) and chunk k draws its samples, uniformly in the
parameter box, from the k-th child of ``numpy.random.SeedSequence(seed)``.
A chunk is computed by the same function wherever it runs, and the
reductions over chunks (min, max, and the sums of the mean) are combined in
chunk order, so the result depends on ``seed`` and ``chunk_size`` only: a
serial run and a run on any number of Dask workers are bitwise identical.
As each chunk's stream is a prefix of a longer one, the samples of a run are
also the first ``n`` samples of any longer run with the same seed and chunk
size.

Memory: a chunk is computed in blocks of samples whose frequency responses
(samples x frequencies x channels^2 complex numbers) stay below
:data:`BLOCK_ELEMENTS`; only per-sample scalars and (channels x frequencies)
reductions leave a chunk.
"""

from __future__ import annotations

import contextlib
import logging
import math
import os
import re
import sys
import threading
import time
from typing import NamedTuple

import numpy as np

from ..core.frequency import refined_peak
from ..errors import DescriptionError, ModelError, RunInterrupted
from ..threads import ENVIRONMENT_VARIABLE, blas_kernel, blas_threads
from .analysis import oscillatory_modes
from .model import UncertainModel, uncertain_model
from .parameters import random_values
from .results import DEFAULT_CHUNK_SIZE, FORMAT, MAX_SAMPLES, MAX_WORKERS, MonteCarloResult

__all__ = ["MonteCarloResult", "monte_carlo", "chunk_plan", "block_size", "worker_blas_threads", "FORMAT",
           "DEFAULT_CHUNK_SIZE", "BLOCK_ELEMENTS", "MAX_SAMPLES", "MAX_WORKERS"]

#: Complex entries of the frequency responses (samples x frequencies x n x n) computed at once
#: (16 MB; blocks of about this size were the fastest on the reference spacecraft).
BLOCK_ELEMENTS = 1_000_000


class _Chunk(NamedTuple):
    index: int
    start: int
    size: int
    seed: np.random.SeedSequence


def chunk_plan(n: int, chunk_size: int, seed: int = 0) -> list[_Chunk]:
    """The chunks of a run: index, first sample, size and seed sequence of each.

    Examples
    --------
    >>> [(c.start, c.size) for c in chunk_plan(250, 100)]
    [(0, 100), (100, 100), (200, 50)]
    """
    n_chunks = max(1, math.ceil(n / chunk_size))
    seeds = np.random.SeedSequence(seed).spawn(n_chunks)
    return [_Chunk(k, k * chunk_size, min(chunk_size, n - k * chunk_size), s) for k, s in enumerate(seeds)]


def block_size(n_channels: int, n_freq: int, n_states: int) -> int:
    """Samples per block, so that a block's responses hold about :data:`BLOCK_ELEMENTS` complex entries."""
    return max(1, BLOCK_ELEMENTS // max(n_freq * n_channels**2, n_states**2, 1))


def worker_blas_threads(workers: int, cpus: int, setting: int | None) -> int:
    """BLAS threads of each worker process of a local cluster: workers x threads never exceeds the CPUs.

    ``setting`` is :func:`satdyn.threads.blas_threads` (``SATDYN_BLAS_THREADS``; ``None`` for
    ``default``, the libraries' own setting of one thread per CPU). Each worker gets that many
    threads, at most its share ``cpus // workers`` of the machine, and at least one.

    Examples
    --------
    >>> worker_blas_threads(2, 2, 1), worker_blas_threads(2, 8, None), worker_blas_threads(3, 8, 2)
    (1, 4, 2)
    """
    share = max(1, cpus // workers)
    return share if setting is None else max(1, min(setting, share))


@blas_kernel
def _run_chunk(chunk: _Chunk, umodel: UncertainModel, omega: np.ndarray, model: str, n_modes: int,
               block: int, on_block=None, peak: str = "grid") -> dict:
    """Every per-sample number and the partial reductions of one chunk (runs on a worker).

    ``on_block(samples)`` is called after each block (in this process: the progress bar).
    """
    values = random_values(umodel.parameters, chunk.size, np.random.default_rng(chunk.seed))
    n_ch = len(umodel.channels)
    out = {"values": values, "total_mass": np.empty(chunk.size), "total_cg": np.empty((chunk.size, 3)),
           "peak_gain": np.empty(chunk.size), "peak_frequency": np.empty(chunk.size),
           "mode_frequency": np.empty((chunk.size, n_modes)), "mode_damping": np.empty((chunk.size, n_modes)),
           "mode_count": np.empty(chunk.size, dtype=np.int32)}
    sv_min = np.full((n_ch, len(omega)), np.inf)
    sv_max = np.full((n_ch, len(omega)), -np.inf)
    sv_sum = np.zeros((n_ch, len(omega)))
    for start in range(0, chunk.size, block):
        stop = min(start + block, chunk.size)
        try:
            batch = umodel.batch(values[start:stop])
        except DescriptionError as err:  # sent back as text: a DescriptionError does not pickle
            raise ModelError(_invalid_samples(err, chunk.start + start)) from None
        sv = batch.singular_values(omega, model)  # (B, n, F), largest first
        np.minimum(sv_min, sv.min(axis=0), out=sv_min)
        np.maximum(sv_max, sv.max(axis=0), out=sv_max)
        sv_sum += sv.sum(axis=0)
        top = sv[:, 0, :]
        at = np.argmax(top, axis=-1)
        out["peak_gain"][start:stop] = np.take_along_axis(top, at[:, None], axis=-1)[:, 0]
        out["peak_frequency"][start:stop] = omega[at]
        out["total_mass"][start:stop] = batch.total_mass
        out["total_cg"][start:stop] = batch.total_cg
        poles = batch.poles(model)
        if peak == "refined":
            out["peak_gain"][start:stop], out["peak_frequency"][start:stop] = refined_peak(
                batch.structure, model, poles, float(omega.min()), float(omega.max()),
                out["peak_gain"][start:stop], out["peak_frequency"][start:stop])
        f, z, count = oscillatory_modes(poles, n_modes)
        out["mode_frequency"][start:stop] = f
        out["mode_damping"][start:stop] = z
        out["mode_count"][start:stop] = count
        if on_block is not None:
            on_block(stop - start)
    return {"chunk": chunk.index, "start": chunk.start, "per_sample": out, "sv_min": sv_min, "sv_max": sv_max,
            "sv_sum": sv_sum}


def _invalid_samples(err: DescriptionError, first: int) -> str:
    """The problems of a block of samples, with the samples numbered in the whole run."""
    lines = [str(p) for p in err.problems]
    renumbered = [re.sub(r"\(sample \((\d+),\)\)", lambda m: f"(sample {first + int(m.group(1))})", line)
                  for line in lines]
    note = "" if renumbered != lines else f" (samples numbered from {first})"
    return ("parameter values in their ranges make the description invalid; check the ranges of the uncertain "
            f"parameters{note}:\n" + "\n".join(f"  {line}" for line in renumbered))


class _Progress:
    """A text progress bar on stderr: redrawn in place on a terminal, a line per tenth otherwise.

    It shows at once (0 %), and on a terminal a clock thread redraws it every
    second, so that a run whose first chunk takes a minute still shows it is working.
    """

    def __init__(self, total: int, enabled: bool, stream=None, done: int = 0):
        self.total, self.done, self.enabled = total, done, enabled
        self.first = done
        self.stream = stream if stream is not None else sys.stderr
        self.start = self.last = time.perf_counter()
        self.tenth = 10 * done // max(total, 1)
        self._lock = threading.Lock()
        self._stop = threading.Event()
        self._clock = None
        try:
            self.tty = bool(self.stream.isatty())
        except (AttributeError, ValueError, OSError):
            self.tty = False

    def __enter__(self) -> _Progress:
        if self.enabled:
            self._write(("\r" if self.tty else "") + self._line(time.perf_counter()) + ("" if self.tty else "\n"))
            if self.tty:
                self._clock = threading.Thread(target=self._tick, daemon=True)
                self._clock.start()
        return self

    def __exit__(self, *exc) -> None:
        self._stop.set()
        if self._clock is not None:
            self._clock.join()
        if self.enabled and self.tty and self.done < self.total:
            self._write("\n")  # an interrupted bar: what follows starts on its own line

    def _tick(self) -> None:
        while not self._stop.wait(1.0):
            with self._lock:
                if self.enabled and self.done < self.total:
                    self._write("\r" + self._line(time.perf_counter()))

    def update(self, samples: int) -> None:
        with self._lock:
            self.done += samples
            if not self.enabled:
                return
            now = time.perf_counter()
            finished = self.done >= self.total
            if self.tty and (now - self.last > 0.2 or finished):
                self._write("\r" + self._line(now) + ("\n" if finished else ""))
                self.last = now
            elif not self.tty and (10 * self.done // self.total > self.tenth or finished):
                self.tenth = 10 * self.done // self.total
                self._write(self._line(now) + "\n")

    def _line(self, now: float) -> str:
        fraction = self.done / self.total
        elapsed = now - self.start
        rate = (self.done - self.first) / elapsed if elapsed > 0 else 0.0
        eta = (self.total - self.done) / rate if rate > 0 else math.inf
        bar = "#" * int(30 * fraction)
        eta_text = f", {eta:.0f} s left" if math.isfinite(eta) and self.done < self.total else ""
        return (f"[{bar:<30}] {100 * fraction:3.0f}%  {self.done:,}/{self.total:,} samples  "
                f"{rate:,.0f}/s{eta_text}  ({elapsed:.0f} s)")

    def _write(self, text: str) -> None:
        try:
            self.stream.write(text)
            self.stream.flush()
        except (OSError, ValueError):  # stderr closed or gone: the run matters more than the bar
            self.enabled = False


class _Combiner:
    """Collects the chunks in any order; folds the reductions in chunk order, so that they are exact.

    Only the chunks folded (0 to ``next - 1``, no gap) count: a run stopped with
    chunks done beyond a gap keeps its first complete chunks, which are also the
    first chunks of any longer run.
    """

    def __init__(self, n: int, n_params: int, n_channels: int, n_freq: int, n_modes: int, chunk_size: int):
        self.n, self.chunk_size = n, chunk_size
        self.per_sample = {"values": np.empty((n, n_params)), "total_mass": np.empty(n),
                           "total_cg": np.empty((n, 3)), "peak_gain": np.empty(n), "peak_frequency": np.empty(n),
                           "mode_frequency": np.empty((n, n_modes)), "mode_damping": np.empty((n, n_modes)),
                           "mode_count": np.empty(n, dtype=np.int32)}
        self.sv_min = np.full((n_channels, n_freq), np.inf)
        self.sv_max = np.full((n_channels, n_freq), -np.inf)
        self.sv_sum = np.zeros((n_channels, n_freq))
        self.full = None  # the reductions over the complete chunks, when the last one is short
        self.pending: dict[int, tuple] = {}
        self.next = 0

    def start_from(self, previous: MonteCarloResult, chunks: int) -> None:
        """Take the first ``chunks`` (complete) chunks of a previous run of the same samples."""
        size = chunks * self.chunk_size
        for key, value in self.per_sample.items():
            value[:size] = getattr(previous, key)[:size]
        self.sv_min[...], self.sv_max[...] = previous.full_sv_min, previous.full_sv_max
        self.sv_sum[...] = previous.full_sv_sum
        self.next = chunks

    def add(self, part: dict) -> int:
        start = part["start"]
        size = 0
        for key, value in part["per_sample"].items():
            self.per_sample[key][start:start + len(value)] = value
            size = len(value)
        self.pending[part["chunk"]] = (part["sv_min"], part["sv_max"], part["sv_sum"], size)
        while self.next in self.pending:
            low, high, total, size_k = self.pending.pop(self.next)
            if size_k < self.chunk_size:  # the short last chunk: keep what a longer run would resume from
                self.full = (self.sv_min.copy(), self.sv_max.copy(), self.sv_sum.copy())
            np.minimum(self.sv_min, low, out=self.sv_min)
            np.maximum(self.sv_max, high, out=self.sv_max)
            self.sv_sum += total
            self.next += 1
        return size

    @property
    def samples_done(self) -> int:
        """Samples of the chunks folded (a prefix of the run)."""
        return min(self.next * self.chunk_size, self.n)


def monte_carlo(umodel, n: int | None = None, *, seed: int | None = None, chunk_size: int | None = None,
                omega=None, model: str | None = None, scheduler="serial", workers: int | None = None,
                progress: bool = False, max_samples: int = MAX_SAMPLES, oversubscribe: bool = False,
                resume: MonteCarloResult | None = None, peak: str | None = None) -> MonteCarloResult:
    """Sample the uncertain parameters and compute the model at each sample.

    Samples are uniform in the box of the parameters' ranges. For each, the
    model is built (:meth:`UncertainModel.batch`, vectorised over blocks of
    samples) and gives its total mass and centre of mass, the peak over
    ``omega`` of its largest singular value, and its oscillatory modes; over
    all samples, the min, max and mean of each singular value at each
    frequency (the envelope of the guide's Figure 3.8, section 3.9).

    Parameters
    ----------
    umodel : UncertainModel or Spacecraft or str or Path
        The uncertain model (or a description or file to make one of).
    n : int
        Number of samples (with ``resume``: the total, default the number the
        resumed run asked for).
    seed : int
        Seed of ``numpy.random.SeedSequence``; chunk k draws from its k-th child
        (default 0, or the resumed run's).
    chunk_size : int
        Samples per chunk, the unit of work sent to a worker (default
        :data:`DEFAULT_CHUNK_SIZE`, or the resumed run's). The samples
        depend on ``seed`` and ``chunk_size`` only (not on the scheduler or the
        number of workers).
    omega : array_like, optional
        Frequencies (rad/s) of the singular values; default
        ``umodel.nominal.default_omega(200)`` (or the resumed run's grid).
    model : {"inverse", "direct"}
        The inverse (forces -> accelerations, default) or direct model.
    scheduler : "serial" or "local" or str or distributed.Client
        ``"serial"`` (or None): in this process. ``"local"``: a
        ``distributed.LocalCluster`` of ``workers`` single-threaded processes
        (default: one per CPU), closed at the end; each runs
        :func:`worker_blas_threads` BLAS threads (``SATDYN_BLAS_THREADS``,
        capped at its share of the CPUs). An address such as
        ``"tcp://host:8786"``: the scheduler of a running cluster, whose
        workers must have satdyn installed. A ``distributed.Client``: used
        as is (left open). A script that runs a local cluster needs the
        usual ``if __name__ == "__main__":`` guard (the workers are new
        Python processes that import the script's main module).
    workers : int, optional
        Worker processes of ``scheduler="local"``.
    progress : bool
        Draw a progress bar on stderr (in place on a terminal, one line per
        tenth of the run otherwise).
    max_samples : int
        Largest ``n`` accepted (default :data:`MAX_SAMPLES`, 10 million: about
        a gigabyte of results); raise it to ask for more.
    oversubscribe : bool
        Allow more local ``workers`` than this machine has CPUs (at most
        :data:`MAX_WORKERS`).
    resume : MonteCarloResult, optional
        A previous run of the same model (same parameters, seed, chunk size,
        model, grid and peak), interrupted or shorter: its complete chunks are kept and
        only the others computed. The result is the one a single run of ``n``
        samples gives, bit for bit (elapsed times aside).
    peak : {"grid", "refined"}
        How each sample's peak gain is found. ``"grid"`` (default): the largest
        singular value on ``omega``, which misses the top of a lightly damped
        resonance between grid points. ``"refined"``: also searched at the
        sample's resonances (the poles of ``model`` between ``omega.min()`` and
        ``omega.max()``) by successive parabolic interpolation, and the value at
        the frequency found computed by the SVD
        (:func:`satdyn.core.frequency.refined_peak`); the grid's peak where it is
        higher, so never below ``"grid"``'s. The peak then no longer depends on
        the grid's density: give a coarse ``omega`` (the envelope's grid) for
        throughput. The envelope is the same with either.

    Returns
    -------
    MonteCarloResult

    Raises
    ------
    ModelError
        If the model has no uncertain parameters, a sample makes the
        description invalid (the samples are named), or ``resume`` is a run of
        other samples.
    RunInterrupted
        On Ctrl-C (a ``KeyboardInterrupt``): its ``partial`` is the result of the
        first complete chunks (None if there are none), to save and resume.
    ValueError
        For an invalid argument.

    Examples
    --------
    >>> import satdyn
    >>> from satdyn.uncertain import uncertain_model
    >>> um = uncertain_model(satdyn.EXAMPLES / "Spacecraft1u.yaml")
    >>> result = monte_carlo(um, 100, seed=1)
    >>> result.values.shape, result.mode_frequency.shape, result.sv_max.shape
    ((100, 9), (100, 6), (7, 200))
    >>> bool(result.total_mass.min() >= 153 and result.total_mass.max() <= 187)
    True
    """
    if not isinstance(umodel, UncertainModel):
        umodel = uncertain_model(umodel)
    if not umodel.parameters:
        raise ModelError(f"{umodel.nominal.name or 'the spacecraft'} has no uncertain parameters to sample: "
                         "write a number as {name: MB_m, nominal: 100, percentage: 10} in the description")
    if resume is not None:
        n = resume.n_requested if n is None else n
        seed = resume.seed if seed is None else seed
        chunk_size = resume.chunk_size if chunk_size is None else chunk_size
        model = resume.model if model is None else model
        omega = resume.omega if omega is None else omega
        peak = resume.peak if peak is None else peak
    peak = "grid" if peak is None else peak
    if peak not in ("grid", "refined"):
        raise ValueError(f"peak must be 'grid' or 'refined'; got {peak!r}")
    if n is None:
        raise ValueError("n, the number of samples, is required (without resume)")
    seed = 0 if seed is None else seed
    chunk_size = DEFAULT_CHUNK_SIZE if chunk_size is None else chunk_size
    model = "inverse" if model is None else model
    n, chunk_size = _positive_int(n, "n"), _positive_int(chunk_size, "chunk_size")
    if n > max_samples:
        raise ValueError(f"n = {n:,} samples is more than max_samples = {max_samples:,}: give a larger "
                         "max_samples (--max-samples) to ask for it")
    if workers is not None:
        workers = _positive_int(workers, "workers")
        cpus = os.cpu_count() or 1
        if workers > (MAX_WORKERS if oversubscribe else cpus):
            raise ValueError(f"workers = {workers:,} is more than the {cpus} CPUs of this machine; pass "
                             "oversubscribe=True (--oversubscribe) to start more" if not oversubscribe else
                             f"workers = {workers:,} is more than {MAX_WORKERS} worker processes")
    if isinstance(seed, bool) or not isinstance(seed, (int, np.integer)) or seed < 0:
        raise ValueError(f"seed must be an integer >= 0; got {seed!r}")
    if model not in ("inverse", "direct"):
        raise ValueError(f"model must be 'inverse' or 'direct'; got {model!r}")
    if workers is not None and scheduler != "local":
        raise ValueError(f"workers applies to scheduler='local'; got scheduler={scheduler!r}")
    nominal = umodel.nominal
    omega = nominal.default_omega(200) if omega is None else np.atleast_1d(np.asarray(omega, dtype=float))
    if omega.ndim != 1 or not len(omega) or not np.isfinite(omega).all() or (omega < 0).any():
        raise ValueError(f"omega must be a 1-D array of frequencies >= 0 (rad/s); got shape {omega.shape}")
    plan = chunk_plan(n, chunk_size, int(seed))
    reused = 0 if resume is None else _chunks_to_reuse(resume, umodel, n, int(seed), chunk_size, model, omega,
                                                       plan, peak)
    # the workers get a fresh model (the description, no cached nominal model)
    payload = UncertainModel(umodel.spacecraft, umodel.at)
    nominal_values = np.array([p.nominal for p in umodel.parameters])
    nominal_batch = payload.batch(nominal_values[None, :])
    nominal_f, nominal_z, _ = oscillatory_modes(nominal_batch.poles(model), n_modes=nominal_batch.structure.n_states)
    n_modes = int(np.isfinite(nominal_f[0]).sum())
    block = block_size(len(umodel.channels), len(omega), nominal_batch.structure.n_states)
    combiner = _Combiner(n, len(umodel.parameters), len(umodel.channels), len(omega), n_modes, chunk_size)
    if reused:
        combiner.start_from(resume, reused)
    todo = plan[reused:]
    serial = scheduler is None or scheduler == "serial" or not todo
    where, startup, start = "serial" if serial else str(scheduler), 0.0, time.perf_counter()

    def result(samples: int, elapsed: float) -> MonteCarloResult:
        c = combiner
        full = c.full if c.full is not None and samples == n else (c.sv_min, c.sv_max, c.sv_sum)
        return MonteCarloResult(
            name=nominal.name or "", model=model, parameter_names=umodel.names, parameter_nominal=nominal_values,
            parameter_low=np.array([p.low for p in umodel.parameters]),
            parameter_high=np.array([p.high for p in umodel.parameters]), channels=tuple(umodel.channels),
            omega=omega, seed=int(seed), n=samples, chunk_size=chunk_size,
            elapsed_s=elapsed + (resume.elapsed_s if reused else 0.0), startup_s=startup, scheduler=where,
            **{k: v[:samples] for k, v in c.per_sample.items()}, sv_min=c.sv_min.copy(), sv_max=c.sv_max.copy(),
            sv_mean=c.sv_sum / samples, nominal_sv=nominal_batch.singular_values(omega, model)[0],
            nominal_total_mass=float(nominal_batch.total_mass[0]), nominal_total_cg=nominal_batch.total_cg[0],
            nominal_mode_frequency=nominal_f[0, :n_modes], nominal_mode_damping=nominal_z[0, :n_modes],
            n_requested=n, full_sv_min=full[0].copy(), full_sv_max=full[1].copy(), full_sv_sum=full[2].copy(),
            peak=peak)

    try:
        with _Progress(n, progress, done=combiner.samples_done) as bar:
            if serial:
                for chunk in todo:
                    combiner.add(_run_chunk(chunk, payload, omega, model, n_modes, block, on_block=bar.update,
                                            peak=peak))
                elapsed = time.perf_counter() - start
            else:
                where, startup, elapsed = _distributed(scheduler, workers, payload, todo, combiner, bar,
                                                       omega=omega, model=model, n_modes=n_modes, block=block,
                                                       peak=peak)
    except KeyboardInterrupt:
        done = combiner.samples_done
        raise RunInterrupted(
            f"interrupted after {done:,} of {n:,} samples (the first {combiner.next} complete chunks)",
            result(done, time.perf_counter() - start) if done else None) from None
    return result(n, elapsed)


def _chunks_to_reuse(previous: MonteCarloResult, umodel, n, seed, chunk_size, model, omega, plan,
                     peak="grid") -> int:
    """How many complete chunks of ``previous`` the run ``(n, seed, chunk_size, model, omega)`` can keep."""
    same = {"seed": (previous.seed, seed), "chunk size": (previous.chunk_size, chunk_size),
            "model": (previous.model, model), "peak": (previous.peak, peak), "parameters": (tuple(previous.parameter_names), tuple(umodel.names)),
            "channels": (tuple(previous.channels), tuple(umodel.channels))}
    differ = [f"{what} {old!r} (now {new!r})" for what, (old, new) in same.items() if old != new]
    bounds = np.array([[p.nominal, p.low, p.high] for p in umodel.parameters])
    if not differ and not np.array_equal(
            np.stack([previous.parameter_nominal, previous.parameter_low, previous.parameter_high], axis=1), bounds):
        differ.append("the parameters' nominal values or ranges")
    if not differ and not (len(previous.omega) == len(omega) and np.array_equal(previous.omega, omega)):
        differ.append("the frequency grid")
    if differ:
        raise ModelError("cannot resume a run of other samples: it differs in " + "; ".join(differ))
    if previous.full_sv_sum is None:
        raise ModelError("cannot resume this run: its file was written by a version of satdyn that did not "
                         "record what a resumed run needs")
    if n < previous.n:
        raise ModelError(f"the run to resume has {previous.n:,} samples already; ask for more (got n={n:,})")
    reused = min(previous.n // chunk_size, len(plan))
    if reused:  # the same samples: chunk 0 drawn again must give the values the file holds
        first = plan[0]
        values = random_values(umodel.parameters, first.size, np.random.default_rng(first.seed))
        if not np.array_equal(values, previous.values[:first.size]):
            raise ModelError("cannot resume this run: its samples are not those of this model, seed and chunk "
                             "size (was it computed from another description?)")
    return reused


def _reachable(address: str, timeout: float = 5.0) -> None:
    """Fail at once, with the reason, when nothing listens at a ``tcp://host:port`` address
    (Dask would retry until its 20 s timeout)."""
    import socket
    from urllib.parse import urlsplit

    try:
        parts = urlsplit(address if "://" in address else "tcp://" + address)
        host, port = parts.hostname, parts.port
    except ValueError as err:
        raise ValueError(f"scheduler: {address!r} is not an address such as tcp://host:8786 ({err})") from None
    if parts.scheme not in ("tcp", "tls") or not host or port is None:
        return  # other transports (inproc, ucx ...): left to Dask
    try:
        socket.create_connection((host, port), timeout=timeout).close()
    except OSError as err:
        raise ModelError(f"cannot reach the Dask scheduler at {address}: {err.strerror or err}") from None


def _positive_int(value, name: str) -> int:
    if isinstance(value, bool) or not isinstance(value, (int, np.integer)) or value < 1:
        raise ValueError(f"{name} must be an integer >= 1; got {value!r}")
    return int(value)


def _distributed(scheduler, workers, payload, plan, combiner, bar, **arguments) -> tuple[str, float, float]:
    """Run the chunks on a Dask cluster: (where they ran, startup time, computing time)."""
    try:
        import distributed
    except ImportError as err:  # pragma: no cover - a declared dependency
        raise ModelError("a Dask scheduler needs the 'distributed' package: pip install 'dask[distributed]'") from err
    start = time.perf_counter()
    with contextlib.ExitStack() as stack:
        if isinstance(scheduler, distributed.Client):
            client, where = scheduler, f"Dask client of {scheduler.scheduler.address}"
        elif scheduler == "local":
            n_workers = _positive_int(workers, "workers") if workers is not None else (os.cpu_count() or 1)
            # dashboard_address=None does not disable the dashboard (dask/distributed#8136): a free
            # port, so that a second cluster on the machine does not warn that 8787 is taken
            blas = worker_blas_threads(n_workers, os.cpu_count() or 1, blas_threads())
            cluster = stack.enter_context(distributed.LocalCluster(
                n_workers=n_workers, threads_per_worker=1, processes=True, dashboard_address=":0",
                silence_logs=logging.CRITICAL,  # a failing chunk raises here: no worker log on top
                env={ENVIRONMENT_VARIABLE: str(blas)}))
            client = stack.enter_context(distributed.Client(cluster))
            where = f"local cluster, {n_workers} worker process{'es' if n_workers != 1 else ''}"
        elif isinstance(scheduler, str) and ":" in scheduler:
            _reachable(scheduler)
            client = stack.enter_context(distributed.Client(scheduler, timeout="20s"))
            where = f"Dask scheduler {scheduler}"
        else:
            raise ValueError("scheduler must be 'serial', 'local', the address of a Dask scheduler "
                             f"('tcp://host:8786') or a distributed.Client; got {scheduler!r}")
        startup = time.perf_counter() - start
        start = time.perf_counter()
        futures = []
        try:
            [model_future] = client.scatter([payload], broadcast=True, hash=False)
            futures = client.map(_run_chunk, plan, umodel=model_future, pure=False, **arguments)
            for future, part in distributed.as_completed(futures, with_results=True):
                bar.update(combiner.add(part))
                future.release()
        finally:
            if futures:
                client.cancel(futures)
        elapsed = time.perf_counter() - start
    return where, startup, elapsed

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
import time
from dataclasses import dataclass, fields
from pathlib import Path
from typing import NamedTuple

import numpy as np

from ..errors import DescriptionError, ModelError
from .model import UncertainModel, uncertain_model
from .analysis import oscillatory_modes
from .parameters import random_values

__all__ = ["MonteCarloResult", "monte_carlo", "chunk_plan", "block_size", "FORMAT",
           "DEFAULT_CHUNK_SIZE", "BLOCK_ELEMENTS", "MAX_SAMPLES", "MAX_WORKERS"]

#: The ``format`` entry of the files :meth:`MonteCarloResult.save` writes.
FORMAT = "satdyn-montecarlo-1"
#: Samples per chunk (part of what makes the samples reproducible: see the module docstring).
DEFAULT_CHUNK_SIZE = 10_000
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


def _run_chunk(chunk: _Chunk, umodel: UncertainModel, omega: np.ndarray, model: str, n_modes: int,
               block: int) -> dict:
    """Every per-sample number and the partial reductions of one chunk (runs on a worker)."""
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
        peak = np.argmax(top, axis=-1)
        out["peak_gain"][start:stop] = np.take_along_axis(top, peak[:, None], axis=-1)[:, 0]
        out["peak_frequency"][start:stop] = omega[peak]
        out["total_mass"][start:stop] = batch.total_mass
        out["total_cg"][start:stop] = batch.total_cg
        f, z, count = oscillatory_modes(batch.poles(model), n_modes)
        out["mode_frequency"][start:stop] = f
        out["mode_damping"][start:stop] = z
        out["mode_count"][start:stop] = count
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


@dataclass(eq=False)
class MonteCarloResult:
    """The samples of a Monte Carlo run and what was computed at each.

    Per-sample arrays have the samples first (``n`` rows). Frequencies are
    in rad/s, masses in kg, positions in m in the hub frame R_b from O.
    The singular values are those of the ``model`` (``"inverse"``: forces
    and torques to accelerations; ``"direct"``: accelerations to forces and
    torques), in SI units, largest first at each frequency.

    Attributes
    ----------
    name : str
        The spacecraft's name.
    model : str
        ``"inverse"`` or ``"direct"``.
    parameter_names : tuple of str
    parameter_nominal, parameter_low, parameter_high : ndarray, shape (p,)
        Nominal value and range of each parameter (samples are uniform in the range).
    channels : tuple of str
        The channel labels, in the order of the model's inputs and outputs.
    omega : ndarray, shape (F,)
        The frequency grid (rad/s) of the singular values and of the peak.
    seed, n, chunk_size : int
        What the samples depend on (see :func:`monte_carlo`).
    elapsed_s : float
        Wall time of the computation (s), from the first chunk sent to the last combined.
    startup_s : float
        Wall time spent starting (``"local"``) or connecting to the cluster before (s); 0 for a serial run.
    scheduler : str
        Where it ran (``"serial"``, ``"local cluster, 2 worker processes"``, a scheduler address ...).
    values : ndarray, shape (n, p)
        The parameter values of each sample.
    total_mass : ndarray, shape (n,)
    total_cg : ndarray, shape (n, 3)
        Centre of mass G (m, hub frame, from O).
    peak_gain : ndarray, shape (n,)
        The largest singular value over the grid ``omega`` (a lightly damped
        peak between two grid points is underestimated: refine the grid to
        resolve it).
    peak_frequency : ndarray, shape (n,)
        The grid frequency of ``peak_gain`` (rad/s).
    mode_frequency, mode_damping : ndarray, shape (n, n_modes)
        Natural frequency (rad/s) and damping ratio of the oscillatory modes
        (flexible and gyroscopic) of ``model``, sorted by frequency.
        ``n_modes`` is the nominal model's number of modes; NaN where a
        sample has fewer.
    mode_count : ndarray of int, shape (n,)
        The number of oscillatory modes found in each sample (``n_modes``
        unless a mode became overdamped, or a real pair split).
    sv_min, sv_max, sv_mean : ndarray, shape (n_channels, F)
        Envelope of each singular value over the samples, at each frequency.
    nominal_sv : ndarray, shape (n_channels, F)
        Singular values of the nominal model.
    nominal_total_mass : float
    nominal_total_cg : ndarray, shape (3,)
    nominal_mode_frequency, nominal_mode_damping : ndarray, shape (n_modes,)
    """

    name: str
    model: str
    parameter_names: tuple
    parameter_nominal: np.ndarray
    parameter_low: np.ndarray
    parameter_high: np.ndarray
    channels: tuple
    omega: np.ndarray
    seed: int
    n: int
    chunk_size: int
    elapsed_s: float
    startup_s: float
    scheduler: str
    values: np.ndarray
    total_mass: np.ndarray
    total_cg: np.ndarray
    peak_gain: np.ndarray
    peak_frequency: np.ndarray
    mode_frequency: np.ndarray
    mode_damping: np.ndarray
    mode_count: np.ndarray
    sv_min: np.ndarray
    sv_max: np.ndarray
    sv_mean: np.ndarray
    nominal_sv: np.ndarray
    nominal_total_mass: float
    nominal_total_cg: np.ndarray
    nominal_mode_frequency: np.ndarray
    nominal_mode_damping: np.ndarray

    _TEXT = ("name", "model", "scheduler")
    _LABELS = ("parameter_names", "channels")
    _INTS = ("seed", "n", "chunk_size")

    @property
    def n_modes(self) -> int:
        return self.mode_frequency.shape[1]

    @property
    def samples_per_second(self) -> float:
        return self.n / self.elapsed_s if self.elapsed_s > 0 else math.inf

    def __repr__(self) -> str:
        return (f"<MonteCarloResult {self.name!r}: {self.n:,} samples of the {self.model} model, "
                f"{len(self.parameter_names)} parameters, {self.n_modes} modes>")

    # ------------------------------------------------------------------ files

    def save(self, path) -> Path:
        """Write the result to an ``.npz`` file (exactly ``path``); returns the path.

        One key per attribute (see the class: same names, shapes and units),
        plus ``format`` = ``"satdyn-montecarlo-1"``. Text (``format``,
        ``name``, ``model``, ``scheduler``) is stored as 0-d str arrays, the
        labels (``parameter_names``, ``channels``) as 1-d str arrays and the
        scalars as 0-d arrays, so ``numpy.load(path)`` reads it without pickles.
        """
        path = Path(path)
        arrays = {"format": np.array(FORMAT)}
        for f in fields(self):
            value = getattr(self, f.name)
            arrays[f.name] = np.array(list(value), dtype=str) if f.name in self._LABELS else np.asarray(value)
        with open(path, "wb") as out:
            np.savez(out, **arrays)
        return path

    @classmethod
    def load(cls, path) -> MonteCarloResult:
        """Read a file written by :meth:`save`."""
        with np.load(path, allow_pickle=False) as data:
            if "format" not in data.files or str(data["format"]) != FORMAT:
                raise ModelError(f"{path}: not a satdyn Monte Carlo file (expected format {FORMAT!r})")
            kwargs = {}
            for f in fields(cls):
                value = data[f.name]
                if f.name in cls._TEXT:
                    value = str(value)
                elif f.name in cls._LABELS:
                    value = tuple(str(v) for v in value)
                elif f.name in cls._INTS:
                    value = int(value)
                elif value.ndim == 0:
                    value = float(value)
                kwargs[f.name] = value
        return cls(**kwargs)

    # ------------------------------------------------------------------ text

    def summary(self) -> list[str]:
        """Lines of text: the run, the parameter ranges, and the ranges over the samples
        of the mass properties, of the peak singular value and of each mode's frequency and damping."""
        rate = self.samples_per_second
        out = [f"Monte Carlo: {self.n:,} samples of the {self.model} model of {self.name} (seed {self.seed}, "
               f"chunks of {self.chunk_size:,})",
               f"  {self.elapsed_s:.3g} s, {rate:,.0f} samples/s ({self.scheduler}"
               + (f", started in {self.startup_s:.2g} s)" if self.startup_s else ")"), "",
               f"Parameters ({len(self.parameter_names)}, uniform in their ranges):"]
        width = max((len(s) for s in self.parameter_names), default=4)
        out.append(f"  {'name':<{width}}  {'nominal':>10}  {'low':>10}  {'high':>10}")
        for k, name in enumerate(self.parameter_names):
            out.append(f"  {name:<{width}}  {self.parameter_nominal[k]:>10.6g}  {self.parameter_low[k]:>10.6g}  "
                       f"{self.parameter_high[k]:>10.6g}")
        nominal_peak, at = self.nominal_sv[0].max(), self.omega[np.argmax(self.nominal_sv[0])]
        out += ["", "Ranges over the samples (nominal in parentheses):",
                f"  total mass            {_range(self.total_mass)} kg ({self.nominal_total_mass:.6g})"]
        for k, axis in enumerate("xyz"):
            out.append(f"  centre of mass {axis}      {_range(self.total_cg[:, k])} m "
                       f"({self.nominal_total_cg[k]:.6g})")
        out += [f"  peak singular value   {_range(self.peak_gain)} ({nominal_peak:.6g})",
                f"    at                  {_range(self.peak_frequency)} rad/s ({at:.6g}), on a grid of "
                f"{len(self.omega)} frequencies from {self.omega.min():.3g} to {self.omega.max():.3g} rad/s"]
        out.append("")
        if not self.n_modes:
            out.append(f"The {self.model} model has no oscillatory modes.")
            return out
        out.append(f"Modes of the {self.model} model:")
        out.append(f"  {'':>4}  {'natural frequency (rad/s)':^34}   {'damping ratio':^34}".rstrip())
        out.append((f"  {'mode':>4}" + f"  {'nominal':>10}  {'min':>10}  {'max':>10} " * 2).rstrip())
        for m in range(self.n_modes):
            f, z = self.mode_frequency[:, m], self.mode_damping[:, m]
            out.append(f"  {m + 1:>4}  {self.nominal_mode_frequency[m]:>10.5g}  {_min(f):>10.5g}  {_max(f):>10.5g}"
                       f"   {self.nominal_mode_damping[m]:>10.4g}  {_min(z):>10.4g}  {_max(z):>10.4g}")
        odd = int(np.count_nonzero(self.mode_count != self.n_modes))
        if odd:
            out.append(f"  {odd:,} sample{'s' if odd != 1 else ''} with a number of oscillatory modes other than "
                       f"the nominal {self.n_modes} (overdamped or split modes; see mode_count)")
        return out


def _min(a) -> float:
    return float(np.nanmin(a)) if np.isfinite(a).any() else math.nan


def _max(a) -> float:
    return float(np.nanmax(a)) if np.isfinite(a).any() else math.nan


def _range(a) -> str:
    return f"{_min(a):.6g} to {_max(a):.6g}"


class _Progress:
    """A text progress bar on stderr: redrawn in place on a terminal, a line per tenth otherwise."""

    def __init__(self, total: int, enabled: bool, stream=None):
        self.total, self.done, self.enabled = total, 0, enabled
        self.stream = stream if stream is not None else sys.stderr
        self.start = self.last = time.perf_counter()
        self.tenth = 0
        try:
            self.tty = bool(self.stream.isatty())
        except (AttributeError, ValueError, OSError):
            self.tty = False

    def update(self, samples: int) -> None:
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
        rate = self.done / elapsed if elapsed > 0 else 0.0
        eta = (self.total - self.done) / rate if rate > 0 else math.inf
        bar = "#" * int(30 * fraction)
        eta_text = f", {eta:.0f} s left" if math.isfinite(eta) and self.done < self.total else ""
        return (f"[{bar:<30}] {100 * fraction:3.0f}%  {self.done:,}/{self.total:,} samples  "
                f"{rate:,.0f}/s{eta_text}")

    def _write(self, text: str) -> None:
        try:
            self.stream.write(text)
            self.stream.flush()
        except (OSError, ValueError):  # stderr closed or gone: the run matters more than the bar
            self.enabled = False


class _Combiner:
    """Collects the chunks in any order; folds the sums in chunk order, so that they are exact."""

    def __init__(self, n: int, n_params: int, n_channels: int, n_freq: int, n_modes: int):
        self.n = n
        self.per_sample = {"values": np.empty((n, n_params)), "total_mass": np.empty(n),
                           "total_cg": np.empty((n, 3)), "peak_gain": np.empty(n), "peak_frequency": np.empty(n),
                           "mode_frequency": np.empty((n, n_modes)), "mode_damping": np.empty((n, n_modes)),
                           "mode_count": np.empty(n, dtype=np.int32)}
        self.sv_min = np.full((n_channels, n_freq), np.inf)
        self.sv_max = np.full((n_channels, n_freq), -np.inf)
        self.sv_sum = np.zeros((n_channels, n_freq))
        self.pending: dict[int, np.ndarray] = {}
        self.next = 0

    def add(self, part: dict) -> int:
        start = part["start"]
        size = 0
        for key, value in part["per_sample"].items():
            self.per_sample[key][start:start + len(value)] = value
            size = len(value)
        np.minimum(self.sv_min, part["sv_min"], out=self.sv_min)
        np.maximum(self.sv_max, part["sv_max"], out=self.sv_max)
        self.pending[part["chunk"]] = part["sv_sum"]
        while self.next in self.pending:
            self.sv_sum += self.pending.pop(self.next)
            self.next += 1
        return size


#: Largest number of samples :func:`monte_carlo` draws unless asked for more.
MAX_SAMPLES = 10_000_000
#: Largest number of local worker processes, even when oversubscribing.
MAX_WORKERS = 1024


def monte_carlo(umodel, n: int, *, seed: int = 0, chunk_size: int = DEFAULT_CHUNK_SIZE, omega=None,
                model: str = "inverse", scheduler="serial", workers: int | None = None,
                progress: bool = False, max_samples: int = MAX_SAMPLES,
                oversubscribe: bool = False) -> MonteCarloResult:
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
        Number of samples.
    seed : int
        Seed of ``numpy.random.SeedSequence``; chunk k draws from its k-th child.
    chunk_size : int
        Samples per chunk, the unit of work sent to a worker. The samples
        depend on ``seed`` and ``chunk_size`` only (not on the scheduler or the
        number of workers).
    omega : array_like, optional
        Frequencies (rad/s) of the singular values; default
        ``umodel.nominal.default_omega(200)``.
    model : {"inverse", "direct"}
        The inverse (forces -> accelerations) or direct model.
    scheduler : "serial" or "local" or str or distributed.Client
        ``"serial"`` (or None): in this process. ``"local"``: a
        ``distributed.LocalCluster`` of ``workers`` single-threaded processes
        (default: one per CPU), closed at the end. An address such as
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

    Returns
    -------
    MonteCarloResult

    Raises
    ------
    ModelError
        If the model has no uncertain parameters, or a sample makes the
        description invalid (the samples are named).
    ValueError
        For an invalid argument.

    Examples
    --------
    >>> import satdyn
    >>> from satdyn.uncertain import uncertain_model
    >>> um = uncertain_model(satdyn.EXAMPLES / "Spacecraft1u.yaml")
    >>> result = monte_carlo(um, 100, seed=1)
    >>> result.values.shape, result.mode_frequency.shape, result.sv_max.shape
    ((100, 9), (100, 6), (6, 200))
    >>> bool(result.total_mass.min() >= 153 and result.total_mass.max() <= 187)
    True
    """
    if not isinstance(umodel, UncertainModel):
        umodel = uncertain_model(umodel)
    if not umodel.parameters:
        raise ModelError(f"{umodel.nominal.name or 'the spacecraft'} has no uncertain parameters to sample: "
                         "write a number as {name: MB_m, nominal: 100, percentage: 10} in the description")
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
    # the workers get a fresh model (the description, no cached nominal model)
    payload = UncertainModel(umodel.spacecraft, umodel.at)
    nominal_values = np.array([p.nominal for p in umodel.parameters])
    nominal_batch = payload.batch(nominal_values[None, :])
    nominal_f, nominal_z, _ = oscillatory_modes(nominal_batch.poles(model), n_modes=nominal_batch.structure.n_states)
    n_modes = int(np.isfinite(nominal_f[0]).sum())
    block = block_size(len(umodel.channels), len(omega), nominal_batch.structure.n_states)
    plan = chunk_plan(n, chunk_size, int(seed))
    combiner = _Combiner(n, len(umodel.parameters), len(umodel.channels), len(omega), n_modes)
    if scheduler is None or scheduler == "serial":
        where, startup, start = "serial", 0.0, time.perf_counter()
        bar = _Progress(n, progress)
        for chunk in plan:
            bar.update(combiner.add(_run_chunk(chunk, payload, omega, model, n_modes, block)))
        elapsed = time.perf_counter() - start
    else:
        where, startup, elapsed = _distributed(scheduler, workers, payload, plan, combiner, progress,
                                               omega=omega, model=model, n_modes=n_modes, block=block)
    c = combiner
    return MonteCarloResult(
        name=nominal.name or "", model=model, parameter_names=umodel.names, parameter_nominal=nominal_values,
        parameter_low=np.array([p.low for p in umodel.parameters]),
        parameter_high=np.array([p.high for p in umodel.parameters]), channels=tuple(umodel.channels),
        omega=omega, seed=int(seed), n=n, chunk_size=chunk_size, elapsed_s=elapsed,
        startup_s=startup, scheduler=where,
        **c.per_sample, sv_min=c.sv_min, sv_max=c.sv_max, sv_mean=c.sv_sum / n,
        nominal_sv=nominal_batch.singular_values(omega, model)[0],
        nominal_total_mass=float(nominal_batch.total_mass[0]), nominal_total_cg=nominal_batch.total_cg[0],
        nominal_mode_frequency=nominal_f[0, :n_modes], nominal_mode_damping=nominal_z[0, :n_modes])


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


def _distributed(scheduler, workers, payload, plan, combiner, progress, **arguments) -> tuple[str, float, float]:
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
            cluster = stack.enter_context(distributed.LocalCluster(
                n_workers=n_workers, threads_per_worker=1, processes=True, dashboard_address=None,
                silence_logs=logging.CRITICAL))  # a failing chunk raises here: no worker log on top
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
        bar = _Progress(combiner.n, progress)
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

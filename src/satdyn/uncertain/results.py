"""The result of a Monte Carlo run (:func:`satdyn.uncertain.montecarlo.monte_carlo`): arrays, file, summary."""

from __future__ import annotations

import math
from dataclasses import dataclass, fields
from pathlib import Path

import numpy as np

from ..errors import ModelError

__all__ = ["MonteCarloResult", "FORMAT", "DEFAULT_CHUNK_SIZE"]

#: The ``format`` entry of the files :meth:`MonteCarloResult.save` writes.
FORMAT = "satdyn-montecarlo-1"
#: Samples per chunk (part of what makes the samples reproducible: see :mod:`.montecarlo`).
DEFAULT_CHUNK_SIZE = 10_000
#: Largest number of samples :func:`monte_carlo` draws unless asked for more.
MAX_SAMPLES = 10_000_000
#: Largest number of local worker processes, even when oversubscribing.
MAX_WORKERS = 1024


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
        The largest singular value over the grid ``omega`` (``peak="grid"``: a
        lightly damped peak between two grid points is underestimated), or also
        searched at the sample's resonances in the grid's range (``peak="refined"``).
    peak_frequency : ndarray, shape (n,)
        The frequency of ``peak_gain`` (rad/s).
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
    n_requested : int
        The number of samples asked for: ``n`` unless the run was interrupted
        (then ``n`` counts the samples of its first complete chunks).
    full_sv_min, full_sv_max, full_sv_sum : ndarray, shape (n_channels, F), or None
        The min, max and sum of the singular values over the samples of the
        complete chunks (all of them when ``n`` is a multiple of ``chunk_size``):
        what a resumed run starts from, so that its result is the one a single
        run of the same samples gives, bit for bit. None in files of older versions.
    peak : str
        How the peak gain was found: ``"grid"`` or ``"refined"`` (see :func:`monte_carlo`).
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
    n_requested: int = 0
    full_sv_min: np.ndarray | None = None
    full_sv_max: np.ndarray | None = None
    full_sv_sum: np.ndarray | None = None
    peak: str = "grid"

    _TEXT = ("name", "model", "scheduler", "peak")
    _LABELS = ("parameter_names", "channels")
    _INTS = ("seed", "n", "chunk_size", "n_requested")
    _OPTIONAL = ("n_requested", "full_sv_min", "full_sv_max", "full_sv_sum", "peak")

    def __post_init__(self):
        if not self.n_requested:
            self.n_requested = self.n

    @property
    def complete(self) -> bool:
        """Whether every sample asked for was computed (False for a run stopped by Ctrl-C)."""
        return self.n >= self.n_requested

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
        ``name``, ``model``, ``scheduler``, ``peak``) is stored as 0-d str arrays, the
        labels (``parameter_names``, ``channels``) as 1-d str arrays and the
        scalars as 0-d arrays, so ``numpy.load(path)`` reads it without pickles.
        """
        path = Path(path)
        arrays = {"format": np.array(FORMAT)}
        for f in fields(self):
            value = getattr(self, f.name)
            if value is None:
                continue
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
                if f.name not in data.files and f.name in cls._OPTIONAL:
                    continue  # a file of an older version: it cannot be resumed, it reads as before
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
        of_requested = "" if self.complete else f" (interrupted: {self.n_requested:,} asked for)"
        out = [f"Monte Carlo: {self.n:,} samples{of_requested} of the {self.model} model of {self.name} "
               f"(seed {self.seed}, chunks of {self.chunk_size:,})",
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
        on_grid = " on the grid" if self.peak == "refined" else ""   # the nominal's peak is not refined
        out += [f"  peak singular value   {_range(self.peak_gain)} ({nominal_peak:.6g}{on_grid})",
                f"    at                  {_range(self.peak_frequency)} rad/s ({at:.6g}{on_grid}), on a grid of "
                f"{len(self.omega)} frequencies from {self.omega.min():.3g} to {self.omega.max():.3g} rad/s"
                + (", refined at the resonances" if self.peak == "refined" else "")]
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

"""Text reports and plots of robust analyses (as MATLAB's ``robstab`` and ``wcgain`` reports)."""

from __future__ import annotations

import numpy as np

__all__ = ["stability_report", "gain_report", "mu_plot"]


def _value(v) -> str:
    if isinstance(v, complex):
        return f"{v:.6g}"
    if isinstance(v, float):
        return f"{v:.6g}"
    return f"{type(v).__name__} ({getattr(v, 'noutputs', '?')}x{getattr(v, 'ninputs', '?')}, "\
           f"{getattr(v, 'nstates', 0)} states)"


def stability_report(result) -> str:
    """MATLAB-like text: the margin, the frequency, the destabilising values, the sensitivities."""
    lines = []
    if np.isinf(result.upper):
        lines.append(f"The system is robustly stable for the modeled uncertainty: it can tolerate up to at least "
                     f"{100 * result.lower:.4g}% of the modeled uncertainty (no destabilising value found).")
    elif result.lower >= 1.0:
        lines.append(f"The system is robustly stable for the modeled uncertainty.")
        lines.append(f" -- It can tolerate up to {100 * result.lower:.4g}% of the modeled uncertainty.")
    elif result.upper < 1.0:
        lines.append("The system is not robustly stable for the modeled uncertainty.")
        lines.append(f" -- It can tolerate up to {100 * result.lower:.4g}% of the modeled uncertainty.")
    else:
        lines.append("The robust stability of the system is not settled: the margin's bounds bracket 1.")
    if np.isfinite(result.upper):
        lines.append(f" -- There is a destabilizing perturbation amounting to {100 * result.upper:.4g}% of the "
                     "modeled uncertainty.")
        if np.isinf(result.critical_frequency):
            lines.append(" -- This perturbation makes the system ill-posed (I - D Delta singular): a pole leaves "
                         "the left half-plane through infinity.")
        else:
            lines.append(f" -- This perturbation causes an instability at the frequency "
                         f"{result.critical_frequency:.6g} rad/seconds (pole {result.crossing_pole:.4g}).")
    lines.append(f" -- Margin bounds: lower {result.lower:.6g}, upper {result.upper:.6g}.")
    if result.destabilizing:
        lines.append(" -- Destabilizing values:")
        for k, v in result.destabilizing.items():
            lines.append(f"      {k} = {_value(v)}")
    if result.sensitivity:
        lines.append(" -- Sensitivity with respect to each uncertain element (% change of the margin per % "
                     "change of its range):")
        for k, v in sorted(result.sensitivity.items(), key=lambda kv: -abs(kv[1])):
            lines.append(f"      {k}: {v:.3g}%")
    return "\n".join(lines)


def gain_report(result) -> str:
    """MATLAB-like text of a worst-case gain."""
    lines = [f"The worst-case gain over the uncertainty box is between {result.lower:.6g} and {result.upper:.6g}",
             f" -- It is reached at the frequency {result.critical_frequency:.6g} rad/seconds.",
             f" -- Nominal peak gain: {result.nominal:.6g}."]
    if result.worst:
        lines.append(" -- Worst values:")
        for k, v in result.worst.items():
            lines.append(f"      {k} = {_value(v)}")
    return "\n".join(lines)


def mu_plot(result, ax=None):
    """mu's bounds against frequency, the critical frequency marked. Returns the figure."""
    import matplotlib.pyplot as plt

    if ax is None:
        fig, ax = plt.subplots(figsize=(7, 4))
    else:
        fig = ax.figure
    w = result.frequencies
    keep = (w > 0) & np.isfinite(w)
    up = result.mu_upper
    low = result.mu_lower
    ax.semilogx(w[keep], up[keep], "-", color="C0", label="upper bound")
    ok = keep & np.isfinite(low)
    if np.count_nonzero(ok) > 1:
        ax.semilogx(w[ok], low[ok], "--", color="C1", label="lower bound")
    if np.isfinite(result.upper) and np.isfinite(result.critical_frequency):
        ax.plot([result.critical_frequency], [1.0 / result.upper], "o", color="C3",
                label=f"lower bound (destabilizing values), {result.critical_frequency:.5g} rad/s")
    elif np.isfinite(result.upper):
        ax.axhline(1.0 / result.upper, ls=":", color="C3",
                   label="lower bound (destabilizing values: ill-posed, at infinite frequency)")
    ax.set_xlabel("frequency (rad/s)")
    ax.set_ylabel("mu")
    ax.set_title(f"mu bounds: margin in [{result.lower:.4g}, {result.upper:.4g}]")
    ax.grid(True, which="both", alpha=0.3)
    ax.legend()
    fig.tight_layout()
    return fig

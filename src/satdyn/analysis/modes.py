"""Modes of a state-space model, as MATLAB's ``damp`` reports them."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

__all__ = ["Mode", "ModesTable", "modes_table"]


#: Eigenvalues below this times the norm of the balanced A are at 0 (a double integrator perturbed by
#: rounding moves by about ``sqrt(eps) |A|``); real parts below :data:`REAL_RTOL` times it are 0.
#: The norm is that of A balanced by a diagonal similarity (LAPACK's gebal, which ``eig`` itself
#: applies first): a stiff realisation (a port's residual flexibility) has |A| of 1e10 where its
#: balanced form has 1e5, and its modes at a few rad/s must not pass for zeros.
ZERO_RTOL = float(np.sqrt(np.finfo(float).eps))
REAL_RTOL = 1e3 * float(np.finfo(float).eps)


@dataclass(frozen=True)
class Mode:
    """One eigenvalue of a state matrix with its damping ratio and frequency (rad/s).

    ``kind`` is ``""`` for a mode, or, for an eigenvalue at 0 (within
    rounding), what it is: ``"gyroscopic"`` (an integrator of the gyroscopic
    coupling, seen from states named ``*gyro*``), ``"rigid-body"`` (any other
    integrator, e.g. of a rate or an angle) or ``"integrator"`` when the
    model has no state names to tell.
    """

    eigenvalue: complex
    damping: float
    frequency: float
    kind: str = ""


class ModesTable(tuple):
    """The modes of a model, sorted by frequency, printable like MATLAB's ``damp``.

    A tuple of :class:`Mode`; ``str(table)`` is the text table and
    :meth:`to_dict` a JSON-ready form.
    """

    def __new__(cls, modes):
        return super().__new__(cls, modes)

    @property
    def eigenvalues(self) -> np.ndarray:
        return np.array([m.eigenvalue for m in self], dtype=complex)

    @property
    def damping(self) -> np.ndarray:
        return np.array([m.damping for m in self])

    @property
    def frequency(self) -> np.ndarray:
        return np.array([m.frequency for m in self])

    @property
    def kinds(self) -> list[str]:
        """:attr:`Mode.kind` of each entry."""
        return [m.kind for m in self]

    def to_dict(self) -> dict:
        """``{"eigenvalue_real", "eigenvalue_imag", "damping", "frequency", "kind"}`` lists."""
        ev = self.eigenvalues
        return {"eigenvalue_real": ev.real.tolist(), "eigenvalue_imag": ev.imag.tolist(),
                "damping": self.damping.tolist(), "frequency": self.frequency.tolist(), "kind": self.kinds}

    def _rows(self) -> list[tuple[str, str, str, str]]:
        rows = []
        for m in self:
            lam = m.eigenvalue
            if m.kind:
                rows.append(("0", "-", "0", f"{m.kind} mode at 0" if m.kind != "integrator" else "integrator at 0"))
                continue
            if lam.imag == 0:
                text = f"{lam.real: .2e}"
            else:
                sign = "+" if lam.imag > 0 else "-"
                text = f"{lam.real: .2e} {sign} {abs(lam.imag):.2e}i"
            rows.append((text, f"{m.damping: .2e}", f"{m.frequency: .2e}", ""))
        return rows

    def __str__(self) -> str:
        if not self:
            return "(no states: static gain)"
        lines = [f"{'Eigenvalue':>26}  {'Damping':>10}  {'Frequency':>10}"]
        for text, damping, frequency, note in self._rows():
            lines.append(f"{text:>26}  {damping:>9}  {frequency:>9}" + (f"  {note}" if note else ""))
        lines.append("(Frequencies expressed in rad/seconds)")
        return "\n".join(lines)

    def __repr__(self) -> str:
        if len(self) <= 12:
            return str(self)
        return "\n".join(str(ModesTable(self[:12])).splitlines()[:-1]
                         + [f"... {len(self) - 12} more (print() or .to_dict() for all)",
                            "(Frequencies expressed in rad/seconds)"])

    def _repr_html_(self) -> str:
        """A table for Jupyter."""
        import html

        if not self:
            return "<p>(no states: static gain)</p>"
        body = "".join(f"<tr><td>{html.escape(t)}</td><td>{d}</td><td>{f}</td><td>{html.escape(n)}</td></tr>"
                       for t, d, f, n in self._rows())
        return ("<table><thead><tr><th>Eigenvalue</th><th>Damping</th><th>Frequency (rad/s)</th><th></th></tr>"
                f"</thead><tbody>{body}</tbody></table>")


def modes_table(sys_or_a) -> ModesTable:
    """Eigenvalues, damping ratios and natural frequencies of a model.

    Parameters
    ----------
    sys_or_a : control.StateSpace or array_like
        A state-space model or its state matrix.

    Returns
    -------
    ModesTable
        Sorted by increasing frequency; damping is ``-cos(angle(eigenvalue))``
        as in MATLAB. Eigenvalues within rounding of 0
        (``|lambda| <= sqrt(eps) |A|``, A balanced) are listed as exactly 0 with what they
        are (:attr:`Mode.kind`: a gyroscopic or rigid-body mode at 0, damping
        -1 as MATLAB's ``damp`` gives it, printed "-"), and real parts within
        rounding (``1e3 eps |A|``) of an oscillatory mode's as 0, so that the
        signs printed are those of the physics, not of the round-off.

    Examples
    --------
    >>> print(modes_table([[0.0, 1.0], [-4.0, -0.4]]))
                    Eigenvalue     Damping   Frequency
         -2.00e-01 + 1.99e+00i   1.00e-01   2.00e+00
         -2.00e-01 - 1.99e+00i   1.00e-01   2.00e+00
    (Frequencies expressed in rad/seconds)
    """
    a = getattr(sys_or_a, "A", sys_or_a)
    a = np.asarray(a, dtype=float)
    if a.size == 0:
        return ModesTable([])
    names = list(getattr(sys_or_a, "state_labels", []) or [])
    if all(n == f"x[{k}]" for k, n in enumerate(names)):
        names = []      # python-control's default labels (a reduced model's): nothing tells a mode at 0 apart
    eig, vec = np.linalg.eig(a)
    from scipy.linalg import matrix_balance

    scale = max(np.linalg.norm(matrix_balance(a, permute=False)[0], 1), np.finfo(float).tiny)
    zero = np.abs(eig) <= ZERO_RTOL * scale
    eig = np.where(zero, 0.0, eig)
    eig = np.where(np.abs(eig.real) <= REAL_RTOL * scale, 1j * eig.imag, eig)
    gyro = np.array(["gyro" in n for n in names]) if len(names) == len(a) else None
    kinds = {}
    for k in np.flatnonzero(zero):
        if gyro is None:
            kinds[k] = "integrator"
        else:
            weight = np.abs(vec[:, k]) ** 2
            kinds[k] = "gyroscopic" if weight[gyro].sum() > 0.5 * weight.sum() else "rigid-body"
    # eigenvalues of a real matrix come in conjugate pairs: list each pair together
    order = np.flatnonzero(eig.imag >= 0)
    order = order[np.lexsort((eig[order].real, np.abs(eig[order])))]
    modes = []
    for k in order:
        lam = complex(eig[k])
        damping = -lam.real / abs(lam) if lam != 0 else -1.0     # -cos(angle(lam)), exact for lam on an axis
        modes.append(Mode(lam, float(damping) + 0.0, float(abs(lam)), kinds.get(k, "")))
        if lam.imag > 0:
            modes.append(Mode(lam.conjugate(), modes[-1].damping, modes[-1].frequency))
    return ModesTable(modes)

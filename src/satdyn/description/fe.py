"""Flexible bodies of a description from modal data (FE results or built-in models).

``flexible_body(modal_data, damping=...)`` turns a :class:`satdyn.fem.ModalData`
into a :class:`~satdyn.description.FlexibleBody`: the rigid mass properties
come from D_P (the grid point weight generator of an FE run), the participation
factors are L_P at the anchor (SDT's ``flex=2``).
"""

from __future__ import annotations

from typing import Sequence

import numpy as np

from ..errors import FEError
from ..fem.modal import ModalData
from .schema import FlexibleBody, Inertia, Modes

__all__ = ["flexible_body", "damping_ratios"]


def damping_ratios(damping: float | Sequence[float], count: int, source: str | None = None) -> list[float]:
    """One damping ratio per mode from a single ratio or a list (one per mode kept)."""
    values = np.atleast_1d(np.asarray(damping, dtype=float))
    if values.size == 1:
        values = np.full(count, float(values[0]))
    if values.size != count:
        raise FEError(f"modes.damping: {values.size} ratios given for {count} modes kept (give one ratio "
                      "for all, or one per mode kept)", source=source)
    if not np.all(np.isfinite(values)) or np.any(values < 0):
        raise FEError(f"modes.damping: must be >= 0; got {values.tolist()}", source=source)
    return values.tolist()


def flexible_body(modal: ModalData, damping: float | Sequence[float] = 0.0) -> FlexibleBody:
    """The flexible body of a description from modal data clamped at its anchor P.

    Parameters
    ----------
    modal : ModalData
        The modes kept (select them first with :meth:`ModalData.select`).
    damping : float or sequence of float
        Damping ratio of every mode, or one per mode.

    Returns
    -------
    FlexibleBody
        Mass, centre of mass (from P) and inertia (at the centre of mass) from
        D_P; participation factors L_P at the anchor.

    Raises
    ------
    FEError
        When the model is not clamped at P or its residual mass is not positive
        definite (see :meth:`ModalData.check`).

    Examples
    --------
    >>> from satdyn.fem import beam_modal_data
    >>> body = flexible_body(beam_modal_data(2.0, mass_per_length=1.0, EA=1e7, EIy=100.0, EIz=100.0, GJ=50.0,
    ...                                      polar_inertia_per_length=1e-3, count=4), damping=0.005)
    >>> round(body.mass, 6), body.modes.count
    (2.0, 4)
    """
    modal.check()
    mass, cg, inertia = modal.mass_properties()
    return FlexibleBody(
        mass=mass, cg=cg.tolist(), inertia=Inertia.model_validate(inertia.tolist()),
        modes=Modes(participation=modal.participation.tolist(), reference="anchor",
                    frequencies=modal.omega.tolist(),
                    damping=damping_ratios(damping, modal.count, modal.source)))

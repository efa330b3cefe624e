"""Frequency responses of dense state-space models by direct solves.

``D + C (j w - A)^-1 B`` by one LU solve per frequency (numpy's batched
``solve``), not by python-control's ``horner`` (SLICOT TB05AD), whose
Hessenberg route loses accuracy on stiff closed loops.
"""

from __future__ import annotations

import numpy as np

__all__ = ["response", "CHUNK"]

#: Frequencies solved at once.
CHUNK = 64


def response(a: np.ndarray, b: np.ndarray, c: np.ndarray, d: np.ndarray, omega) -> np.ndarray:
    """``D + C (j omega - A)^-1 B`` at each frequency (rad/s): shape (F, outputs, inputs)."""
    omega = np.atleast_1d(np.asarray(omega, dtype=float))
    n = a.shape[0]
    out = np.broadcast_to(d.astype(complex), (omega.size,) + d.shape).copy()
    if n == 0:
        return out
    eye = np.eye(n)
    for start in range(0, omega.size, CHUNK):
        w = omega[start:start + CHUNK]
        x = np.linalg.solve(1j * w[:, None, None] * eye - a, np.broadcast_to(b, (w.size,) + b.shape))
        out[start:start + CHUNK] += c @ x
    return out

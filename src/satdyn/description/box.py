"""The box of the uncertain parameters must stay physical at every point.

An uncertain description stands for every description whose parameters lie in
their ranges: all of them must be valid, not only the nominal one. Checked
when the description is validated, body by body:

- a field that must be positive (a mass, a modal frequency, a spin or radial
  inertia) or non-negative (a damping ratio) must be so at the end of its
  range; every number must stay in the numeric domain;
- at every corner of the box of the parameters a body depends on, its inertia
  must be positive definite and realisable (triangle inequality; for a
  spinning top 2 I_r >= I_w), and the residual mass D_P - L_P^T L_P of its
  modal data positive definite.

These sets are convex in the mass, the inertia terms and the participation
factors' Gram matrix is fixed by them: the residual mass and the inertia
conditions are affine in mass and inertia, so checking the corners proves
them over the whole box when only those are uncertain. With an uncertain
centre of mass or participation factor (quadratic terms) the corners are the
natural test points, not a proof. The checks are vectorised over corners
(:mod:`satdyn.core.checks`); a body depending on more than
:data:`MAX_CORNER_PARAMETERS` parameters is checked at the corners of the
first ones only (said in the docs).
"""

from __future__ import annotations

import itertools
from typing import Any

import numpy as np

from ..core.checks import TOLERANCE, inertia_problems, residual_mass_eigenvalue
from .schema import MAX_MAGNITUDE
from .uncertain import UncertainReal, parse_path

__all__ = ["box_problems", "MAX_CORNER_PARAMETERS"]

#: Corners are enumerated for at most this many parameters per body (2**12 = 4096 corners).
MAX_CORNER_PARAMETERS = 12

_POSITIVE = {"mass": "kg", "frequencies": "rad/s", "spin_inertia": "kg m^2", "radial_inertia": "kg m^2"}
_NON_NEGATIVE = {"damping": ""}
_BODY_FIELDS = {"mass", "cg", "inertia", "modes", "spin_inertia", "radial_inertia"}
_INERTIA_KEYS = {"xx": (0, 0), "yy": (1, 1), "zz": (2, 2), "xy": (0, 1), "xz": (0, 2), "yz": (1, 2)}


def box_problems(spacecraft, uncertain: dict[str, UncertainReal]) -> list[tuple[tuple, str, Any]]:
    """``(location, message, value)`` for each way the box of parameters leaves the physical domain.

    Examples
    --------
    >>> import satdyn
    >>> from satdyn.description.loading import validate
    >>> data = {"hub": {"name": "Hub", "mass": {"name": "MB_m", "nominal": 100, "percentage": 200},
    ...                 "inertia": {"xx": 10, "yy": 10, "zz": 10}}}
    >>> try:
    ...     validate(data)
    ... except satdyn.DescriptionError as err:
    ...     print(err.problems[0].path, err.problems[0].message[:62])
    hub.mass the uncertain range leaves the physical domain: at MB_m = -1
    """
    problems: list[tuple[tuple, str, Any]] = []
    bodies: dict[tuple, list[tuple[tuple, UncertainReal]]] = {}
    for path, spec in uncertain.items():
        loc = parse_path(path)
        problems += _interval_problems(loc, spec)
        body = _body_of(loc)
        if body is not None:
            bodies.setdefault(body[0], []).append((body[1], spec))
    for prefix, fields in bodies.items():
        obj = _lookup(spacecraft, prefix)
        if obj is None or getattr(obj, "type", "hub") == "assembly":
            continue
        message = _corner_problem(obj, fields)
        if message:
            problems.append((prefix, message, None))
    return problems


def _interval_problems(loc: tuple, spec: UncertainReal) -> list:
    low, high = spec.low, spec.high
    field = next((p for p in reversed(loc) if isinstance(p, str)), "")
    if max(abs(low), abs(high)) > MAX_MAGNITUDE:
        return [(loc, f"the uncertain range leaves the numeric domain (magnitudes up to {MAX_MAGNITUDE:g})",
                 [low, high])]
    if field in _POSITIVE and not low > 0:
        return [(loc, f"the uncertain range leaves the physical domain: at {spec.name} = {low:.6g} (its low "
                      f"end) the {field.replace('_', ' ')} is not > 0", [low, high])]
    if field in _NON_NEGATIVE and not low >= 0:
        return [(loc, f"the uncertain range leaves the physical domain: at {spec.name} = {low:.6g} (its low "
                      f"end) the {field} is < 0", [low, high])]
    return []


def _body_of(loc: tuple):
    """``(location of the body, path inside it)`` of a field of a hub or a body, else ``None``."""
    for j in range(len(loc) - 2, -1, -1):
        if loc[j] in ("hub", "body") and loc[j + 1] in _BODY_FIELDS:
            return loc[:j + 1], loc[j + 1:]
    return None


def _lookup(obj, loc: tuple):
    for part in loc:
        try:
            obj = obj[part] if isinstance(part, int) else getattr(obj, part)
        except (IndexError, AttributeError, TypeError):
            return None
    return obj


def _corner_problem(body, fields: list[tuple[tuple, UncertainReal]]) -> str | None:
    """The first corner of the box at which ``body`` is not physical, said in words."""
    names = list(dict.fromkeys(spec.name for _, spec in fields))[:MAX_CORNER_PARAMETERS]
    specs = {spec.name: spec for _, spec in fields}
    corners = np.array(list(itertools.product((0, 1), repeat=len(names))), dtype=bool).reshape(-1, len(names))
    values = {n: np.where(corners[:, k], specs[n].high, specs[n].low) for k, n in enumerate(names)}
    count = len(corners)
    kind = getattr(body, "type", "hub")
    mass = np.full(count, body.mass)
    cg = np.tile(np.array(body.cg, dtype=float), (count, 1))
    if kind == "spinner":
        radial, spin = np.full(count, body.radial_inertia), np.full(count, body.spin_inertia)
    else:
        inertia = np.tile(body.inertia.matrix, (count, 1, 1))
    modes = np.tile(np.array(body.modes.participation, dtype=float), (count, 1, 1)) if kind == "flexible" else None
    for inner, spec in fields:
        if spec.name not in values:
            continue
        v = values[spec.name]
        if inner == ("mass",):
            mass = v
        elif inner[0] == "cg" and len(inner) == 2:
            cg[:, inner[1]] = v
        elif inner == ("radial_inertia",):
            radial = v
        elif inner == ("spin_inertia",):
            spin = v
        elif inner[0] == "inertia" and len(inner) == 2 and inner[1] in _INERTIA_KEYS:
            i, j = _INERTIA_KEYS[inner[1]]
            inertia[:, i, j] = inertia[:, j, i] = v
        elif inner[:2] == ("modes", "participation") and len(inner) == 4 and modes is not None:
            modes[:, inner[2], inner[3]] = v
    if kind == "spinner":
        bad = (mass <= 0) | (2 * radial < spin * (1 - TOLERANCE))
        what = "the spinning top's inertia is not realisable (2 I_r >= I_w is needed)"
    else:
        bad, what = inertia_problems(inertia)
        what = f"the {what}"
        if modes is not None and not bad.any():
            lp = modes
            if body.modes.reference == "cg":  # L_P = L_A tau_AP, tau_AP with AP = -PA
                tau = np.tile(np.eye(6), (count, 1, 1))
                c = -cg
                tau[:, 0, 4], tau[:, 0, 5] = -c[:, 2], c[:, 1]
                tau[:, 1, 3], tau[:, 1, 5] = c[:, 2], -c[:, 0]
                tau[:, 2, 3], tau[:, 2, 4] = -c[:, 1], c[:, 0]
                lp = modes @ tau
            smallest, scale = residual_mass_eigenvalue(mass, cg, inertia, lp)
            bad = smallest <= TOLERANCE * scale
            what = "the residual mass D_P - L_P^T L_P of the modal data is not positive definite"
    if not bad.any():
        return None
    k = int(np.argmax(bad))
    at = ", ".join(f"{n} = {values[n][k]:.6g} ({'high' if corners[k, i] else 'low'})" for i, n in enumerate(names))
    return f"the uncertain box leaves the physical domain: at its corner {at}, {what}"

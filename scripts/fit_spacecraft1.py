"""Fit the Spacecraft1 family of example data to the guide's listings of sections 3.4 and 3.6.

The SDT data files are not public; the guide prints, for Spacecraft1 (3.4),
``damp(Mi)`` of the inverse model: five free-free modes (frequency, damping
ratio, real part, 3 significant digits each), TotalCg, and for Spacecraft5
(3.6, Spacecraft1 with three wheels) the cantilevered modes of the direct
model, the same five modes barely moved and the gyroscopic mode at
0.0921 rad/s. This script chooses the data so that satdyn prints those
numbers and writes the files that share them::

    python scripts/fit_spacecraft1.py            # fit and print guide vs fitted
    python scripts/fit_spacecraft1.py --write    # and rewrite the data files

(a few minutes). The files written: Spacecraft1, 2, 3, 4, 5, 1u, 1_debris and
APPENDAGE1 (.m and .yaml); only the numbers change, comments are kept.

What the listings fix (derivations in docs/examples.md, guide chapter 2, eq. 2.37-2.40):

* 3.6's direct model prints the cantilevered modes: 8, 15 and 20 rad/s, 0.5 %, the same for
  both appendages (one 20 rad/s mode is removed: the antisymmetric torsion);
* 3.9 prints the nominal masses (100, 50, 20 kg), the appendages' centres of mass (1 m along
  their span) and anchors (+-1 m on Y); with them TotalCg fixes the hub's centre of mass;
* the free-free modes are those of ``(I - W) q'' + C q' + K q = 0`` with
  ``W = L_G D_G^-1 L_G^T``, the Gram matrix of the participation factors seen from G
  (``D_G`` the rigid mass at G): ``K`` and ``C`` are fixed above, so the listing fixes ``W``'s
  action; a mode's damping ratio against its frequency tells which cantilevered modes it
  mixes (``zeta_k / (zeta Omega_k) = sum_j u_j^2 / omega_j``, ``u`` the mode in the
  stiffness-normalised basis): 8.03 and 17.0 rad/s are pure 8 and 15 rad/s modes, 9.03 needs
  about 1 % of a 15 or 20 rad/s mode, 18.0 and 20.9 a share of a lower mode;
* 3.6: the wheels barely move the modes (9.03 -> 9.02, 17.0's real part -9.64e-2 -> -9.62e-2):
  they are light and close to G; their momentum ``h`` gives the gyroscopic mode
  ``omega_g^2 = h^T J_G h / det J_G`` (solved for the spin rate).

Free, and how they were chosen: the hub's inertia at B and the appendages' inertias at their
centres of mass (kept physical: positive definite with the triangle inequalities, >= 10 kg m^2
for the hub), the participation factors at P (the torsion rows kept pure, so that the two
torsions seen from G stay parallel and one mode stays uncontrollable; the other entries start
from the earlier, hand-written pattern and are weakly drawn back to it), the wheels' mass and
distance from O along their axes. Every residual mass ``D_P - L_P^T L_P`` stays positive
definite (margin 0.05) at the corners of Spacecraft1u's box (masses and centres of mass +-10 %)
and for APPENDAGE1's panel. The fit minimises the residuals in units of half the last printed
digit, in least squares, then near-minimax (cubed residuals). The computation is independent of
satdyn's assembly: rigid-body sums and the 12x12 modal state matrix here.
"""

from __future__ import annotations

import argparse
import re
from pathlib import Path

import numpy as np
from scipy.optimize import least_squares

EXAMPLES = Path(__file__).resolve().parents[1] / "src" / "satdyn" / "examples"

HUB_MASS, HUB_CG = 100.0, np.array([0.3245, 0.0645, 0.0])
#: (anchor P in the hub frame, TM: the appendage axes in the hub frame, mass, [PA] in R_a)
ARRAY = (np.array([0.0, 1.0, 0.0]), np.array([[0.0, -1, 0], [1, 0, 0], [0, 0, 1]]), 50.0, np.array([1.0, 0, 0]))
ANTENNA = (np.array([0.0, -1.0, 0.0]), np.array([[-1.0, 0, 0], [0, -1, 0], [0, 0, 1]]), 20.0, np.array([0, 1.0, 0]))
YOKE = (5.0, np.array([0.1, 0, 0]), 0.05 * np.eye(3))       # APPENDAGE1's rigid root, in R_a from P
OMEGA = np.array([8.0, 15.0, 20.0, 8.0, 15.0, 20.0])           # cantilevered modes, rad/s (3.6)
ZETA = 0.005
WHEEL_RADIAL, WHEEL_SPIN = 0.025, 0.045                        # I_r, I_w (kg m^2)
GYRO = 0.0921                                                  # rad/s (3.6)
TOTAL_CG = np.array([0.1909, 0.3909, 0.0])

#: damp(Mi): (real part, frequency, damping ratio) of the five modes, 3.4 and 3.6.
LISTING_34 = [(-4.03e-2, 8.03, 5.02e-3), (-5.07e-2, 9.03, 5.61e-3), (-9.64e-2, 17.0, 5.67e-3),
              (-1.09e-1, 18.0, 6.02e-3), (-1.11e-1, 20.9, 5.29e-3)]
LISTING_36 = [(-4.03e-2, 8.03, 5.02e-3), (-5.06e-2, 9.02, 5.61e-3), (-9.62e-2, 17.0, 5.67e-3),
              (-1.09e-1, 18.0, 6.02e-3), (-1.11e-1, 20.9, 5.29e-3)]

#: The earlier, hand-written data: the start of the fit and the pattern it is drawn to.
START = np.r_[150, 100, 120, 2, 0, 0,                        # hub inertia at B: xx yy zz xy xz yz
              0, 0, 3.5, 0, -5.5, 0, 0, 4.94, 0, 0, 0, 4.18, 2.6,   # array: 2 bending rows, torsion
              0, 0, 0.3, 2.0, 0, 0, 3.7, 0, 0, 0, 0, -3.32, 1.7,    # antenna: 2 bending rows, torsion
              5.0, 0.3,                                             # wheels: mass (kg), distance (m)
              8.0, 16.7, 20.8, 6.7, 4.0, 7.5]                       # appendage inertias at A (diagonal)
BOX = 0.1                                                      # Spacecraft1u's box: masses and centres of mass +-10 %
PULL = 0.01                                                    # weight of the pull to START's factors
LOW = np.r_[[1.0] * 3, [-50.0] * 3, [-10.0] * 26, 1.5, 0.05, [0.5] * 6]
HIGH = np.r_[[1000.0] * 3, [50.0] * 3, [10.0] * 26, 20.0, 1.0, [100.0] * 6]


def skew(v) -> np.ndarray:
    """The cross-product matrices of vectors ``v`` (..., 3) -> (..., 3, 3)."""
    v = np.asarray(v, dtype=float)
    out = np.zeros(v.shape + (3,))
    out[..., 0, 1], out[..., 0, 2], out[..., 1, 2] = -v[..., 2], v[..., 1], -v[..., 0]
    out[..., 1, 0], out[..., 2, 0], out[..., 2, 1] = v[..., 2], -v[..., 1], v[..., 0]
    return out


def rigid_mass_at(point_to_cg, mass, inertia) -> np.ndarray:
    """The 6x6 rigid mass of a body at a point P, ``[PA]`` its centre of mass (guide eq. 1.17); batched."""
    s = skew(point_to_cg)
    mass = np.asarray(mass, dtype=float)[..., None, None]
    shape = np.broadcast_shapes(s.shape[:-2], mass.shape[:-2], np.shape(inertia)[:-2])
    out = np.zeros(shape + (6, 6))
    out[..., :3, :3] = mass * np.eye(3)
    out[..., :3, 3:], out[..., 3:, :3] = -mass * s, mass * s
    out[..., 3:, 3:] = inertia - mass * s @ s
    return out


def unpack(p):
    """Hub inertia at B, L_P of the array and the antenna (3x6), wheel mass and distance, inertias at A.

    ``p`` is one parameter vector or a stack of them (..., 40).
    """
    p = np.asarray(p, dtype=float)
    hub = np.stack([p[..., [0, 3, 4]], p[..., [3, 1, 5]], p[..., [4, 5, 2]]], axis=-2)
    l1, l2 = np.zeros(p.shape[:-1] + (3, 6)), np.zeros(p.shape[:-1] + (3, 6))
    l1[..., 0, :], l1[..., 1, :], l1[..., 2, 3] = p[..., 6:12], p[..., 12:18], p[..., 18]
    l2[..., 0, :], l2[..., 1, :], l2[..., 2, 4] = p[..., 19:25], p[..., 25:31], p[..., 31]
    diag = np.eye(3)
    return (hub, l1, l2, p[..., 32], p[..., 33], p[..., 34:37, None] * diag, p[..., 37:40, None] * diag)


WHEEL_AXES = [np.array([[0.0, 0, 1], [0, 1, 0], [-1, 0, 0]]), np.array([[1.0, 0, 0], [0, 0, 1], [0, -1, 0]]),
              np.eye(3)]                                        # z_a along +X, +Y, +Z


def bodies(p, wheels: bool):
    """The hub inertia and the appendages' (P, TM, mass, [PA], inertia at A, L_P), batched like ``p``."""
    hub_inertia, l1, l2, wheel_mass, distance, i1, i2 = unpack(p)
    out = [(ARRAY[0], ARRAY[1], ARRAY[2], ARRAY[3], i1, l1), (ANTENNA[0], ANTENNA[1], ANTENNA[2], ANTENNA[3], i2, l2)]
    if wheels:
        out += [(distance[..., None] * tm[:, 2], tm, wheel_mass, np.zeros(3),
                 np.diag([WHEEL_RADIAL, WHEEL_RADIAL, WHEEL_SPIN]), None) for tm in WHEEL_AXES]
    return hub_inertia, out


def free_free(p, wheels: bool):
    """Total centre of mass G, inertia at G, and the free-flying eigenvalues (upper half-plane, by modulus).

    Eq. 2.37-2.40 of the guide with the appendages cantilevered and the hub free: the rigid
    velocities v at G and the modal coordinates q obey ``D_G v' + L_G^T q'' + H v = 0`` and
    ``L_G v' + q'' + C q' + K q = 0``, ``L_G = L_P T_a tau_PG``; ``H`` is the wheels' gyroscopic
    coupling ``-[h x]`` on the angular velocity (section 2.3.3). Eliminating v' gives
    ``(I - W) q'' + ... `` with ``W = L_G D_G^-1 L_G^T``, the Gram matrix of the participation factors.
    ``p`` may be a stack (..., 40): the eigenvalues are then a list, one array per vector.
    """
    hub_inertia, apps = bodies(p, wheels)
    batch = hub_inertia.shape[:-2]
    mass = HUB_MASS + sum(np.asarray(a[2]) for a in apps) * np.ones(batch)
    first_moment = sum(np.asarray(m)[..., None] * (pa + tm @ c) for pa, tm, m, c, _, _ in apps)
    g = (HUB_MASS * HUB_CG + first_moment) / mass[..., None]
    s = skew(HUB_CG - g)
    j = hub_inertia - HUB_MASS * s @ s
    rows = []
    for pa, tm, m, c, inertia, lp in apps:
        s = skew(pa + tm @ c - g)
        j = j + tm @ inertia @ tm.T - np.asarray(m)[..., None, None] * s @ s
        if lp is None:
            continue
        tau = np.broadcast_to(np.eye(6), batch + (6, 6)).copy()
        tau[..., :3, 3:] = -skew(pa - g)                   # accelerations at P from those at G
        rows.append(lp @ np.kron(np.eye(2), tm.T) @ tau)   # hub-frame accelerations into R_a
    lg = np.concatenate(rows, axis=-2)
    n = len(OMEGA)
    mass_matrix = np.zeros(batch + (6 + 2 * n, 6 + 2 * n))           # acts on (v', q'', q')
    mass_matrix[..., :3, :3] = mass[..., None, None] * np.eye(3)
    mass_matrix[..., 3:6, 3:6] = j
    mass_matrix[..., :6, 6:6 + n] = np.swapaxes(lg, -1, -2)
    mass_matrix[..., 6:6 + n, :6] = lg
    mass_matrix[..., 6:, 6:] = np.eye(2 * n)
    force = np.zeros(batch + (6 + 2 * n, 6 + 2 * n))                 # on (v, q', q)
    if wheels:
        force[..., 3:6, 3:6] = skew(WHEEL_SPIN * spin_rate_for(j)[..., None] * np.ones(3))
    force[..., 6:6 + n, 6:6 + n] = -np.diag(2 * ZETA * OMEGA)
    force[..., 6:6 + n, 6 + n:] = -np.diag(OMEGA ** 2)
    force[..., 6 + n:, 6:6 + n] = np.eye(n)
    ev = np.linalg.eigvals(np.linalg.solve(mass_matrix, force))
    ev = [e[e.imag > 1e-9] for e in ev.reshape(-1, ev.shape[-1])]
    ev = [e[np.argsort(np.abs(e))] for e in ev]
    return g, j, (ev if batch else ev[0])


def spin_rate_for(j) -> np.ndarray:
    """The wheels' spin rate that puts the gyroscopic mode at 0.0921 rad/s: ``omega_g^2 = h^T J h / det J``."""
    u = np.ones(3)                                     # h = I_w Omega (1, 1, 1)
    return GYRO / WHEEL_SPIN * np.sqrt(np.linalg.det(j) / np.einsum("i,...ij,j->...", u, j, u))


def spin_rate(p) -> float:
    """The fitted wheels' spin rate (rad/s)."""
    return float(spin_rate_for(free_free(p, True)[1]))


def controllable(ev) -> np.ndarray:
    """The five modes the inverse model keeps: all but the antisymmetric torsion (20 rad/s, 0.5 %)."""
    ev = ev[np.abs(ev) > 1.0]                          # not the gyroscopic mode
    k = np.argmin(np.abs(ev - (-ZETA * 20 + 1j * 20 * np.sqrt(1 - ZETA ** 2))))
    return np.delete(ev, k)


def half_unit(v: float) -> float:
    """Half a unit of the last digit of ``v`` printed with 3 significant digits (MATLAB's damp)."""
    return 0.5 * 10.0 ** (int(f"{abs(v):.2e}".split("e")[1]) - 2)


def listing_residuals(ev, listing) -> list:
    out = []
    for e, (re_, freq, zeta) in zip(ev, listing):
        out += [(e.real - re_) / half_unit(re_), (abs(e) - freq) / half_unit(freq),
                (-e.real / abs(e) - zeta) / half_unit(zeta)]
    return out


def triangle(inertias) -> np.ndarray:
    """Principal moments of each inertia and the triangle inequality's margin (smallest two minus the largest)."""
    lam = np.linalg.eigvalsh(inertias)
    return np.concatenate([lam, lam[..., :1] + lam[..., 1:2] - lam[..., 2:]], axis=-1)


def constraints(p, margin: float = 0.05) -> np.ndarray:
    """Physical margins, all >= 0 when the data are physical (batched like ``p``).

    The hub's principal moments >= 10 kg m^2 and its triangle inequality by 2 kg m^2 (not a flat
    plate), the appendages' and the panel's >= 0.5 kg m^2 and their triangle inequalities, and
    the residual masses ``D_P - L_P^T L_P`` (smallest eigenvalue >= ``margin``) of both appendages at the corners of Spacecraft1u's box (masses and centres of
    mass +-10 %) and of APPENDAGE1's panel.
    """
    hub_inertia, l1, l2, wheel_mass, distance, i1, i2 = unpack(p)
    t = triangle(np.stack([hub_inertia, i1, i2, panel_inertia(i1)], axis=-3))
    t -= np.array([[10.0, 10.0, 10.0, 2.0], [0.5, 0.5, 0.5, 0.0], [0.5, 0.5, 0.5, 0.0], [0.5, 0.5, 0.5, 0.0]])
    gram = [np.swapaxes(lp, -1, -2) @ lp for lp in (l1, l2)]
    residual = [rigid_mass_at(fc * c, fm * m, inertia) - lpl
                for (_, _, m, c), inertia, lpl in ((ARRAY, i1, gram[0]), (ANTENNA, i2, gram[1]))
                for fm in (1 - BOX, 1 + BOX) for fc in (1 - BOX, 1 + BOX)]
    residual.append(rigid_mass_at(ARRAY[3], ARRAY[2], i1) - rigid_mass_at(YOKE[1], YOKE[0], YOKE[2]) - gram[0])
    smallest = np.linalg.eigvalsh(np.stack(residual, axis=-3))[..., 0] - margin
    return np.concatenate([t.reshape(t.shape[:-2] + (-1,)), smallest], axis=-1)


def panel_inertia(i1) -> np.ndarray:
    """APPENDAGE1's panel inertia at its centre of mass: the array's less the yoke's (Huygens)."""
    m_p = ARRAY[2] - YOKE[0]
    c_p = (ARRAY[2] * ARRAY[3] - YOKE[0] * YOKE[1]) / m_p
    out = i1 - YOKE[2]
    for m, c in ((YOKE[0], YOKE[1]), (m_p, c_p)):
        r = c - ARRAY[3]
        out = out - m * (r @ r * np.eye(3) - np.outer(r, r))
    return out


def residuals(p, power: int = 1) -> np.ndarray:
    """The printed numbers' residuals (half-units of the last digit), the physical margins, the pull to START.

    Batched: ``p`` (k, 40) gives (k, n).
    """
    p = np.asarray(p, dtype=float)
    single = p.ndim == 1
    p = np.atleast_2d(p)
    e4, e6 = free_free(p, False)[2], free_free(p, True)[2]
    r = np.array([listing_residuals(controllable(a), LISTING_34) + listing_residuals(controllable(b), LISTING_36)
                  for a, b in zip(e4, e6)])
    out = np.concatenate([np.sign(r) * np.abs(r) ** power, 100 * np.minimum(constraints(p), 0),
                          PULL * (p[:, 6:32] - START[6:32])], axis=1)
    return out[0] if single else out


def _jacobian(p, power: int = 1) -> np.ndarray:
    """Forward differences, all the columns in one batched evaluation."""
    step = 1e-7 * np.maximum(np.abs(p), 1.0)
    stack = p + np.vstack([np.zeros_like(p), np.diag(step)])
    r = residuals(stack, power)
    return ((r[1:] - r[0]) / step[:, None]).T


def fit() -> np.ndarray:
    p = least_squares(residuals, START, jac=_jacobian, bounds=(LOW, HIGH), x_scale="jac", max_nfev=2000).x
    return least_squares(residuals, p, jac=_jacobian, args=(3,), bounds=(LOW, HIGH), x_scale="jac",
                         max_nfev=1000).x


def _num(x: float, digits: int = 4) -> str:
    x = float(f"{x:.{digits}g}")
    return "0" if x == 0 else f"{x:.{digits}g}"


def rounded(p) -> np.ndarray:
    """The data as written: 4 significant digits (participation factors to 0.001)."""
    q = np.array([float(_num(x)) for x in p])
    q[6:32] = np.round(p[6:32], 3)
    return q


FILES = ["Spacecraft1", "Spacecraft2", "Spacecraft3", "Spacecraft4", "Spacecraft5", "Spacecraft1u",
         "Spacecraft1_debris", "APPENDAGE1"]


def _with_comment(old: str, code: str, indent: str | None = None) -> str:
    """``code`` in place of the code of line ``old``, its indentation (or ``indent``) and trailing comment kept."""
    if indent is None:
        indent = old[: len(old) - len(old.lstrip())]
    mark = "%" if old.lstrip().startswith(("SA{", "MB.")) or "%" in old and "#" not in old else "#"
    k = old.find(mark, len(indent))
    if k < 0:
        return indent + code
    return (indent + code).ljust(k - 1) + " " + old[k:]


def _row(values, sep: str) -> str:
    return sep.join(_num(v, 4) for v in values)


def _m_block(lines, start, i, data):
    """Rewrite appendage SA{i}'s numbers in .m lines from ``start`` (its Name line) to the next SA{.}.Name."""
    end = next((k for k in range(start + 1, len(lines)) if re.match(r"\s*SA\{\d+\}\.Name\s*=", lines[k])), len(lines))
    k = start
    while k < end:
        line = lines[k].lstrip()
        if line.startswith(f"SA{{{i}}}.Ixx =") and "inertia" in data:
            d = np.diag(data["inertia"])
            lines[k] = _with_comment(lines[k], f"SA{{{i}}}.Ixx = {_num(d[0])}; SA{{{i}}}.Iyy = {_num(d[1])}; "
                                               f"SA{{{i}}}.Izz = {_num(d[2])};")
        elif line.startswith(f"SA{{{i}}}.L = [") and "L" in data:
            start = lines[k][: len(lines[k]) - len(line)]
            for r, row in enumerate(data["L"]):          # the continuation rows aligned under the first
                code = ("" if r else f"SA{{{i}}}.L = [") + " ".join(f"{_num(v):>6}" for v in row)
                code += "];" if r == len(data["L"]) - 1 else ";"
                indent = start + ("" if r == 0 else " " * len(f"SA{{{i}}}.L = ["))
                lines[k + r] = _with_comment(lines[k + r], code, indent)
            k += len(data["L"]) - 1
        elif line.startswith(f"SA{{{i}}}.P =") and "P" in data:
            lines[k] = _with_comment(lines[k], f"SA{{{i}}}.P = [{_row(data['P'], '; ')}];")
        elif line.startswith(f"SA{{{i}}}.m =") and "m" in data:
            lines[k] = _with_comment(lines[k], f"SA{{{i}}}.m = {_num(data['m'])};")
        elif line.startswith(f"SA{{{i}}}.omega =") and "omega" in data:
            lines[k] = _with_comment(lines[k], f"SA{{{i}}}.omega = {_num(data['omega'], 5)};")
        k += 1


def _yaml_block(lines, start, data):
    """Rewrite one YAML appendage's numbers, from its ``- name:`` line to the next one of the same indent."""
    indent = len(lines[start]) - len(lines[start].lstrip())
    end = next((k for k in range(start + 1, len(lines))
                if lines[k].strip() and len(lines[k]) - len(lines[k].lstrip()) <= indent), len(lines))
    rows = []
    for k in range(start, end):
        line = lines[k].lstrip()
        if line.startswith("inertia:") and "inertia" in data:
            d = np.diag(data["inertia"])
            lines[k] = _with_comment(lines[k], f"inertia: {{xx: {_num(d[0])}, yy: {_num(d[1])}, zz: {_num(d[2])}}}")
        elif line.startswith("- [") and "L" in data:
            rows.append(k)
        elif line.startswith("anchor:") and "P" in data:
            lines[k] = _with_comment(lines[k], f"anchor: [{_row(data['P'], ', ')}]")
        elif line.startswith("mass:") and "m" in data:
            lines[k] = _with_comment(lines[k], f"mass: {_num(data['m'])}")
        elif line.startswith("spin_rate:") and "omega" in data:
            lines[k] = _with_comment(lines[k], f"spin_rate: {_num(data['omega'], 5)}")
    if "L" in data and rows:                            # (none where the body is in its own file)
        if len(rows) != len(data["L"]):
            raise SystemExit(f"expected {len(data['L'])} participation rows; found {len(rows)}")
        for k, row in zip(rows, data["L"]):
            lines[k] = _with_comment(lines[k], "- [" + _row(row, ", ") + "]")


def _hub(lines, suffix, hub_inertia):
    i = {k: _num(hub_inertia[a, b]) for k, (a, b) in
         dict(xx=(0, 0), yy=(1, 1), zz=(2, 2), xy=(0, 1), xz=(0, 2), yz=(1, 2)).items()}
    for k, line in enumerate(lines):
        s = line.lstrip()
        if suffix == ".m" and s.startswith("MB.Ixx ="):
            lines[k] = _with_comment(line, f"MB.Ixx = {i['xx']}; MB.Iyy = {i['yy']}; MB.Izz = {i['zz']};")
        elif suffix == ".m" and s.startswith("MB.Ixy ="):
            lines[k] = _with_comment(line, f"MB.Ixy = {i['xy']}; MB.Ixz = {i['xz']}; MB.Iyz = {i['yz']};")
        elif suffix == ".yaml" and s.startswith("inertia:"):
            lines[k] = _with_comment(line, "inertia: {" + ", ".join(f"{a}: {b}" for a, b in i.items()) + "}")
            return


def write(p) -> None:
    """Rewrite the eight examples' .m and .yaml files with the fitted data (only the numbers change)."""
    hub_inertia, l1, l2, wheel_mass, distance, i1, i2 = unpack(p)
    omega = float(_num(spin_rate(p), 5))
    data = {"Solar Array": {"inertia": i1, "L": l1}, "Antenna": {"inertia": i2, "L": l2},
            "Panel": {"inertia": panel_inertia(i1), "L": l1}}
    for k, axis in enumerate("XYZ"):
        data[f"Wheel {axis}"] = {"P": distance * np.eye(3)[k], "omega": omega, "m": wheel_mass}   # YAML: one &wheel
    for name in FILES:
        for suffix in (".m", ".yaml"):
            path = EXAMPLES / f"{name}{suffix}"
            lines = path.read_text().splitlines()
            if name != "APPENDAGE1":
                _hub(lines, suffix, hub_inertia)
            for k in range(len(lines)):
                if suffix == ".m":
                    m = re.match(r"\s*SA\{(\d+)\}\.Name\s*=\s*'([^']*)'", lines[k])
                    if m and m.group(2) in data:
                        _m_block(lines, k, int(m.group(1)), data[m.group(2)])
                else:
                    m = re.match(r"\s*- name:\s*(.+?)\s*(#.*)?$", lines[k])
                    if m and m.group(1) in data:
                        _yaml_block(lines, k, data[m.group(1)])
            if name == "APPENDAGE1":                   # the comment that states the sum
                lines = [re.sub(r"(array at its cg: )\[[^\]]*\]", lambda m: m.group(1) + "[" + _row(np.diag(i1), " ")
                                + "]", line) for line in lines]
            path.write_text("\n".join(lines) + "\n")


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--write", action="store_true", help="rewrite the example data files")
    args = parser.parse_args()
    p = rounded(fit())
    np.set_printoptions(precision=4, suppress=True, linewidth=120)
    for title, wheels, listing in (("3.4 Spacecraft1", False, LISTING_34), ("3.6 Spacecraft5", True, LISTING_36)):
        g, j, ev = free_free(p, wheels)
        ev = controllable(ev)
        print(f"{title}: TotalCg {g}")
        for e, (re_, freq, zeta) in zip(ev, listing):
            print(f"  {e.real:.2e} {abs(e):.2e} {-e.real / abs(e):.2e}   guide {re_:.2e} {freq:.2e} {zeta:.2e}")
    r = residuals(p)[:30]
    print(f"worst residual: {np.abs(r).max():.3f} of half a printed digit (30 numbers)")
    c = constraints(p, margin=0.0)
    print(f"smallest residual-mass eigenvalue: {c[-9:].min():.4f}; smallest inertia margin: {c[:-9].min():.4f}")
    hub_inertia, l1, l2, wheel_mass, distance, i1, i2 = unpack(p)
    print("hub inertia at B (kg m^2)\n", hub_inertia)
    print("array inertia", np.diag(i1), "L_P\n", l1)
    print("antenna inertia", np.diag(i2), "L_P\n", l2)
    print(f"wheels: {wheel_mass} kg at {distance} m, spin rate {spin_rate(p):.5g} rad/s")
    if args.write:
        write(p)
        print("wrote", ", ".join(FILES), "(.m, .yaml) in", EXAMPLES)


if __name__ == "__main__":
    main()

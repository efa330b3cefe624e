"""Fit the SpaceRoboticArm example data (SpaceRoboticArm.m/.yaml, Segment1-6.m/.yaml) to the guide's listing of section 3.8.

The SDT data files are not public; the guide prints the arm's 12x12 direct
dynamic model ``d`` (static: all links are rigid) at the configuration
``config = [0 30 120 0 0 0]``, its total mass 1400 kg and TotalCg. The OCR
text garbles the table's first block; :data:`UPPER` is the matrix rebuilt
from the clean blocks and symmetry (every entry the OCR kept, in either
triangle, agrees with its mirror). This script chooses the example's data so
that satdyn prints that matrix and writes the fourteen data files::

    python scripts/fit_space_robotic_arm.py            # fit and print guide vs fitted
    python scripts/fit_space_robotic_arm.py --write    # and rewrite the data files

What the matrix fixes (derivations in docs/examples.md). With ``c_j`` the
translation column of joint j, ``S_j`` the first moment of the bodies
outboard of it about its point ``P_j``, ``c_j = e_j x S_j``:

* joint 1 (channel 12) ``c = [523.7, 37.8, 0]``: about +Z, ``S_1 = (37.8, -523.7, .)``;
* joints 2-4 (channels 11-9) have no x component: about -X (``e x S = (0, S_z, -S_y)``);
  S_2 = (., -523.7, 1500), S_3 = 1197.4 (0, cos 30, sin 30), S_4 = 50.4 (0, cos 30, sin 30):
  link 2 points along -Y turned 30 deg about -X, links 3-4 turned 150 deg (config 30, 120);
* joint 6 (channel 7): ``c = 0``, ``d_77 = d_47 = 0.3375``: about +X, link 6 on its axis,
  its axial inertia 0.3375 kg m^2;
* joint 5 (channel 8) ``c = [0, -32.74, -18.9]``: ``S_5 = 37.8 X`` and the axis
  ``e_5 = (0, 1/2, -cos 30)``, normal to the forearm and to X: links 5-6 point along +X;
* the joint-joint block then gives the lengths: ``d(8,11) = -cos 30 L_2 S_5x`` (L_2 = 6.38 m),
  ``d(9,10) - d(9,9) = L_3 |S_4|`` (L_3 = 7.06 m), ``d(9,12) = L_4 S_5x / 2`` (L_4 = 0.630 m);
* TotalCg and the inertia at G (the rotation block) fix the main body's centre of mass and
  inertia once the arm is chosen (computed, not fitted).

Fixed choices (the fit is not unique): each link is a body of revolution about its axis
(z_a); link 6's centre of mass is half-way to the grasp point of section 3.10 (0.275 m of
0.55 m); the other links' centres of mass and transverse inertias are drawn towards a
uniform rod's (g = L/2, I_t = m L^2/12) by a weak regularisation, the axial inertia towards
5 % of the transverse; the shoulder sits above the main body's centre of mass (a penalty:
0.5 mm). The fit minimises the residuals in units of half the last printed digit, first in
least squares, then near-minimax (cubed residuals).
"""

from __future__ import annotations

import argparse
from pathlib import Path

import numpy as np
from scipy.optimize import least_squares

EXAMPLES = Path(__file__).resolve().parents[1] / "src" / "satdyn" / "examples"
CONFIG = (0.0, 30.0, 120.0, 0.0, 0.0, 0.0)
C30 = np.cos(np.pi / 6)
X, Y, Z = np.eye(3)
#: World (hub-frame) axes of joints 1..6 and directions of links 1..6 at CONFIG.
AXES = np.array([Z, -X, -X, -X, [0, 0.5, -C30], X])
DIRS = np.array([Z, [0, -C30, 0.5], [0, C30, 0.5], [0, C30, 0.5], X, X])
TOTAL_MASS = 1400.0
TOTAL_CG = np.array([0.0270, -0.3741, 1.4893])
GRASP = 0.55                       # [O6P7] along z_a6 (section 3.10)
R = None                           # a round-off entry (1e-13 and below): compared with 0
#: The guide's d, upper triangle by rows (channels: 3 translations, 3 rotations, joints 6..1).
UPPER = [
    [1400, R, R, R, R, R, 0, R, R, R, R, 523.7],
    [1400, R, R, R, R, 0, -32.74, 25.2, 598.8, 1500, 37.8],
    [1400, R, R, R, 0, -18.9, -43.65, -1037, 523.7, 0],
    [1.361e4, -57.02, -266.3, 0.3375, 202.1, -241.7, -4377, -1.07e4, -266.3],
    [1.141e4, 1269, R, 15.53, 19.45, 223.7, 57.02, 1269],
    [2934, R, -26.91, 11.23, 129.2, 225.4, 2267],
    [0.3375, R, -0.3375, -0.3375, -0.3375, R],
    [32.09, R, R, -208.9, -27.79],
    [30.01, 385.8, 225.1, 11.91],
    [7804, 3983, 145.3],
    [1.088e4, 265.9],
    [2464]]


def guide_matrix() -> np.ndarray:
    """The rebuilt 12x12 d (NaN where the guide prints round-off)."""
    d = np.full((12, 12), np.nan)
    for i, row in enumerate(UPPER):
        for k, v in enumerate(row):
            d[i, i + k] = d[i + k, i] = np.nan if v is None else v
    return d


def half_unit(v: float) -> float:
    """Half a unit of the last digit MATLAB's 4-significant-digit display prints for v."""
    text = f"{v:.4g}"
    mantissa, _, exponent = text.partition("e")
    decimals = len(mantissa.split(".")[1]) if "." in mantissa else 0
    return 0.5 * 10.0 ** (int(exponent or 0) - decimals)


def unpack(p):
    return p[0:6], p[6:12], p[12:17], p[17:23], p[23:29], p[29:32]


def world(p):
    """Masses, centres of mass, inertias at the centres of mass and joint points, in the hub frame."""
    m, g, length, axial, transverse, shoulder = unpack(p)
    points, cgs, inertias = [shoulder], [], []
    for k in range(6):
        u = DIRS[k]
        cgs.append(points[k] + g[k] * u)
        inertias.append(transverse[k] * (np.eye(3) - np.outer(u, u)) + axial[k] * np.outer(u, u))
        if k < 5:
            points.append(points[k] + length[k] * u)
    return m, np.array(cgs), np.array(inertias), np.array(points)


def main_body(p):
    """The main body's mass, centre of mass and inertia that give the guide's total, TotalCg and inertia at G."""
    m, cgs, inertias, _ = world(p)
    d = guide_matrix()
    mass = TOTAL_MASS - m.sum()
    cg = (TOTAL_MASS * TOTAL_CG - m @ cgs) / mass
    inertia = d[3:6, 3:6].copy()
    for mk, gk, ik in [*zip(m, cgs, inertias), (mass, cg, np.zeros((3, 3)))]:
        r = gk - TOTAL_CG
        inertia -= ik + mk * (r @ r * np.eye(3) - np.outer(r, r))
    return mass, cg, inertia


def arm_matrix(p) -> np.ndarray:
    """d at G from the rigid-body sums (independent of satdyn's assembly): the joint rows and columns.

    ``d[:3, j] = sum_k m_k e_j x (G_k - P_j)``, ``d[3:6, j] = sum_k I_k e_j + m_k (G_k - G) x (e_j x (G_k - P_j))``,
    ``d[i, j] = sum_k e_i . I_k e_j + m_k (e_i x (G_k - P_i)) . (e_j x (G_k - P_j))`` over the bodies outboard.
    """
    m, cgs, inertias, points = world(p)
    out = np.triu(np.ones((6, 6)))
    arms = np.cross(AXES[:, None, :], cgs[None, :, :] - points[:, None, :])
    w = out * m[None, :]
    trans = np.einsum("jk,jkx->jx", w, arms)
    rot = (np.einsum("jk,kab,jb->ja", out, inertias, AXES)
           + np.einsum("jk,jkx->jx", w, np.cross((cgs - TOTAL_CG)[None], arms)))
    both = out[:, None, :] * out[None, :, :]
    joints = (np.einsum("ijk,ia,kab,jb->ij", both, AXES, inertias, AXES)
              + np.einsum("ijk,k,ikx,jkx->ij", both, m, arms, arms))
    d = np.zeros((12, 12))
    d[:3, :3] = TOTAL_MASS * np.eye(3)
    d[3:6, 3:6] = guide_matrix()[3:6, 3:6]
    idx = 11 - np.arange(6)                       # joint 1 is channel 12, joint 6 channel 7
    d[np.ix_(range(3), idx)], d[np.ix_(range(3, 6), idx)] = trans.T, rot.T
    d[idx, :6] = np.hstack([trans, rot])
    d[np.ix_(idx, idx)] = joints
    return d


GUIDE = guide_matrix()
FITTED = np.triu(np.ones((12, 12), bool)) & ~np.pad(np.ones((6, 6), bool), ((0, 6), (0, 6)))
SCALE = np.where(np.isnan(GUIDE) | (GUIDE == 0), 1e-6, np.vectorize(half_unit)(np.nan_to_num(GUIDE, nan=1.0)))


def residuals(p, power: int = 1, weight: float = 1.0) -> np.ndarray:
    d = arm_matrix(p)
    r = (np.where(np.isnan(GUIDE), d, d - GUIDE) / SCALE)[FITTED]
    m, g, length, axial, transverse, shoulder = unpack(p)
    _, cg, _ = main_body(p)
    rod = m * np.r_[length, 2 * g[5]] ** 2 / 12
    soft = np.r_[(g[:5] - length / 2) / length, (transverse - rod) / rod, 0.1 * np.log(axial / (0.05 * transverse))]
    return np.concatenate([np.sign(r) * np.abs(r) ** power, 100 * (shoulder[:2] - cg[:2]), weight * soft])


START = np.array([20, 60, 60, 30, 20, 20, 0.2, 3, 3.5, 0.3, 0.3, GRASP / 2, 0.4, 6.38, 7.06, 0.63, 0.44,
                  0.1, 0.5, 0.5, 0.3, 0.2, 0.3375, 0.3, 200, 250, 0.5, 0.3, 0.2, 0.03, 0.04, 2.0])
LOW = np.r_[[1.0] * 6, [0.0] * 5, GRASP / 2, [0.05] * 5, [1e-3] * 12, [-5.0] * 3]
HIGH = np.r_[[300.0] * 6, [10.0] * 5, GRASP / 2 + 1e-9, [12.0] * 5, [1e4] * 12, [5.0] * 3]


def fit() -> np.ndarray:
    p = least_squares(residuals, START, bounds=(LOW, HIGH), x_scale="jac", max_nfev=4000).x
    p = least_squares(residuals, p, args=(3,), bounds=(LOW, HIGH), x_scale="jac", max_nfev=3000).x
    return p


def _num(x: float, digits: int = 6) -> str:
    x = float(f"{x:.{digits}g}")
    return "0" if x == 0 else f"{x:.{digits}g}"


def _vec(v, digits: int = 6) -> list:
    return [_num(x, digits) for x in v]


def rounded(p) -> np.ndarray:
    """The arm's data as written (6 significant digits); the main body is then computed from them."""
    return np.array([float(_num(x)) for x in p])


NAMES = ["shoulder yaw, about z_a (+Z)", "shoulder pitch, about x_a (-X)", "elbow pitch, about x_a (-X)",
         "wrist pitch, about x_a (-X)", "wrist pitch, about x_a (normal to the forearm and to X)",
         "end-effector roll, about z_a (+X)"]
#: Orientation (TM) of link k+1 in link k's frame, and the axis of its joint in its own frame.
TMS = [np.eye(3), np.array([[-1, 0, 0], [0, 0, -1], [0, -1, 0]]), np.eye(3), np.eye(3),
       np.array([[0, 0, -1], [-1, 0, 0], [0, 1, 0]]), np.eye(3)]
PIVOTS = [[0, 0, 1], [1, 0, 0], [1, 0, 0], [1, 0, 0], [1, 0, 0], [0, 0, 1]]


def _m_matrix(tm) -> str:
    if np.allclose(tm, np.eye(3)):
        return "eye(3)"
    return "[" + "; ".join(" ".join(f"{int(x)}" for x in row) for row in tm) + "]"


def write(p) -> None:
    """Rewrite SpaceRoboticArm.m/.yaml and Segment1-6.m/.yaml with the fitted data (headers kept)."""
    p = rounded(p)
    m, g, length, axial, transverse, shoulder = unpack(p)
    mass, cg, inertia = main_body(p)     # written with 10 digits: the totals stay the guide's
    hub = dict(xx=inertia[0, 0], yy=inertia[1, 1], zz=inertia[2, 2], xy=inertia[0, 1], xz=inertia[0, 2],
               yz=inertia[1, 2])
    bodies = [("Main_body", mass, cg, hub, shoulder)]
    for k in range(6):
        bodies.append((f"Link#{k + 1}", m[k], [0, 0, g[k]],
                       dict(xx=transverse[k], yy=transverse[k], zz=axial[k], xy=0, xz=0, yz=0),
                       [0, 0, length[k]] if k < 5 else None))
    files = ["SpaceRoboticArm"] + [f"Segment{k}" for k in range(1, 7)]
    exercise = EXAMPLES / "Exercise_SpaceRoboticArm.m"     # SpaceRoboticArm.m setting the global debris
    text = _replace_body(exercise.read_text(), ".m", *bodies[0][1:4], 10)
    exercise.write_text(_replace_joint(text, ".m", shoulder, TMS[0], PIVOTS[0], NAMES[0]))
    for k, (name, mk, cgk, ik, anchor) in enumerate(bodies):
        for suffix in (".m", ".yaml"):
            path = EXAMPLES / f"{files[k]}{suffix}"
            text = path.read_text()
            text = _replace_body(text, suffix, mk, cgk, ik, 10 if k == 0 else 6)
            if anchor is not None:
                text = _replace_joint(text, suffix, anchor, TMS[k], PIVOTS[k], NAMES[k])
            path.write_text(text)
    _exercise(bodies)


def _inline(name, mass, cg, inertia) -> str:
    i = ", ".join(f"{k}: {_num(v)}" for k, v in inertia.items() if k in ("xx", "yy", "zz") or v)
    return f'{{name: "{name}", mass: {_num(mass)}, cg: [{", ".join(_vec(cg))}], inertia: {{{i}}}}}'


def _exercise(bodies) -> None:
    """Exercise_SpaceRoboticArm.yaml: the arm inline (YAML has no global to switch Segment6), holding the debris."""
    path = EXAMPLES / "Exercise_SpaceRoboticArm.yaml"
    header = [line for line in path.read_text().splitlines() if line.startswith("#")]
    name, mass, cg, inertia, anchor = bodies[0]
    i = ", ".join(f"{k}: {_num(v, 10)}" for k, v in inertia.items())
    lines = [*header, "name: Exercise_SpaceRoboticArm", "hub:", "  name: Main_body", f"  mass: {_num(mass, 10)}",
             f"  cg: [{', '.join(_vec(cg, 10))}]", f"  inertia: {{{i}}}", "appendages:"]
    pad, anchor = "  ", bodies[0][4]
    for k in range(6):
        link = bodies[k + 1]
        angle = CONFIG[k]
        lines.append(f'{pad}- name: "{link[0]}"')
        lines.append(f"{pad}  anchor: [{', '.join(_vec(anchor))}]")
        if not np.allclose(TMS[k], np.eye(3)):
            lines.append(f"{pad}  orientation: {[[int(x) for x in row] for row in TMS[k]]}   # TM")
        lines.append(f"{pad}  joint: {{type: revolute, axis: {PIVOTS[k]}, angle: {angle:g}}}   # {NAMES[k]}")
        lines += [f"{pad}  body:", f"{pad}    type: assembly", f"{pad}    hub: {_inline(*link[:4])}",
                  f"{pad}    appendages:"]
        pad, anchor = pad + "      ", link[4]
    lines += [f"{pad}- name: Debris                 # P7: [O6P7] = [0 0 0.55] in R_a6",
              f"{pad}  anchor: [0, 0, 0.55]",
              f"{pad}  orientation: {{axis: [0, 1, 0], angle: 80}}   # T_a6a7",
              f"{pad}  body: {{type: assembly, file: Spacecraft1_debris.yaml}}"]
    path.write_text("\n".join(lines) + "\n")


def _replace_line(text: str, start: str, new: str) -> str:
    lines = text.splitlines()
    hits = [i for i, line in enumerate(lines) if line.lstrip().startswith(start)]
    if len(hits) != 1:
        raise SystemExit(f"expected one line starting with {start!r}; found {len(hits)}")
    old = lines[hits[0]]
    indent = old[: len(old) - len(old.lstrip())]
    mark = "%" if old.lstrip().startswith(("MB.", "SA{")) else "#"
    comment = old.find(mark, len(indent))
    if comment >= 0 and mark not in new:        # keep the line's comment, at its column
        new = (indent + new).ljust(comment - 1)[len(indent):] + " " + old[comment:]
    lines[hits[0]] = indent + new
    return "\n".join(lines) + "\n"


def _replace_body(text, suffix, mass, cg, inertia, digits):
    i = {k: _num(v, digits) for k, v in inertia.items()}
    if suffix == ".m":
        text = _replace_line(text, "MB.cg =", f"MB.cg = [{'; '.join(_vec(cg, digits))}];")
        text = _replace_line(text, "MB.m =", f"MB.m = {_num(mass, digits)};")
        text = _replace_line(text, "MB.Ixx =", f"MB.Ixx = {i['xx']}; MB.Iyy = {i['yy']}; MB.Izz = {i['zz']};")
        return _replace_line(text, "MB.Ixy =", f"MB.Ixy = {i['xy']}; MB.Ixz = {i['xz']}; MB.Iyz = {i['yz']};")
    text = _replace_line(text, "mass:", f"mass: {_num(mass, digits)}")
    text = _replace_line(text, "cg:", f"cg: [{', '.join(_vec(cg, digits))}]")
    return _replace_line(text, "inertia:", "inertia: {" + ", ".join(f"{k}: {v}" for k, v in i.items()) + "}")


def _replace_joint(text, suffix, anchor, tm, pivot, what):
    if suffix == ".m":
        text = _replace_line(text, "SA{1}.P =", f"SA{{1}}.P = [{'; '.join(_vec(anchor))}];")
        text = _replace_line(text, "SA{1}.TM =", f"SA{{1}}.TM = {_m_matrix(tm)};")
        text = _replace_line(text, "SA{1}.pivot = 1", f"SA{{1}}.pivot = 1;                  % {what}")
        return _replace_line(text, "SA{1}.pivotdir =", f"SA{{1}}.pivotdir = [{'; '.join(str(x) for x in pivot)}];")
    text = _replace_line(text, "anchor:", f"anchor: [{', '.join(_vec(anchor))}]")
    lines = text.splitlines()
    j = [i for i, line in enumerate(lines) if line.lstrip().startswith("joint:")][0]
    indent = lines[j][: len(lines[j]) - len(lines[j].lstrip())]
    angle = lines[j].split("angle:")[1].split("}")[0].strip()
    lines[j] = indent + f"joint: {{type: revolute, axis: {pivot}, angle: {angle}}}   # {what}"
    lines = [line for line in lines if not line.lstrip().startswith("orientation:")]
    if not np.allclose(tm, np.eye(3)):
        lines.insert(j, indent + f"orientation: {[[int(x) for x in row] for row in tm]}   # TM")
    return "\n".join(lines) + "\n"


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--write", action="store_true", help="rewrite the example data files")
    args = parser.parse_args()
    p = rounded(fit())
    r = residuals(p)[: FITTED.sum()]
    print(f"worst residual: {np.abs(r).max():.3f} of half a printed digit ({FITTED.sum()} entries)")
    m, g, length, axial, transverse, shoulder = unpack(p)
    mass, cg, inertia = main_body(p)
    np.set_printoptions(precision=5, suppress=True, linewidth=120)
    print("link masses (kg)", m, "main body", round(mass, 3))
    print("link lengths (m)", length, "centres of mass (m)", g)
    print("axial / transverse inertias (kg m^2)", axial, transverse)
    print("shoulder", shoulder, "main body cg", cg)
    print("main body inertia at its cg (kg m^2)\n", inertia, "\neigenvalues", np.linalg.eigvalsh(inertia))
    if args.write:
        write(p)
        print("wrote SpaceRoboticArm and Segment1-6 (.m, .yaml), Exercise_SpaceRoboticArm.yaml in", EXAMPLES)


if __name__ == "__main__":
    main()

"""Fit the FOUR_CMGs example data (FOUR_CMGs.m/.yaml, dataCMG.m/.yaml) to the guide's listing of section 3.7.

The SDT data files are not public; the guide prints what its session shows.
This script chooses the free data of the example so that satdyn's session
(``python -m satdyn.sessions.fourcmgs``) prints the guide's numbers, and
writes the four data files. Re-run it after changing a fixed choice below::

    python scripts/fit_four_cmgs.py            # fit and print guide vs fitted
    python scripts/fit_four_cmgs.py --write    # and rewrite the four data files

What the listing fixes (SDT guide, section 2.3.3 and 3.7; derivations in
docs/examples.md):

* the gimbal-rate loop ``C = k (dsigma_ref - dsigma)``, k = 0.06, gives the
  null-motion pole ``-k/J_g`` (-59.9) and the real part ``-k/(2 J_g)`` (-30.0)
  of the damped gyroscopic pairs: the inertia about each gimbal axis
  ``J_g = I_fork,zz + I_r`` ~ 0.001 kg m^2;
* the Jacobian ``J0 = -(k/h) (B B^T)^-1 B`` (B: the 3x4 matrix of the unit
  gyroscopic torque directions ``a_i x s_i``) gives ``k/(2 h cos(beta))`` =
  0.0120 and ``k/(4 h sin(beta))`` = 0.0035: the momentum h ~ 5 N m s of each
  wheel and the tilt beta ~ 60 deg of the torque directions from the
  horizontal plane (the gimbal axes 60 deg from Z);
* the gyroscopic frequencies ``w^2 = h^2 (B B^T)_kk / (J_g I_kk)`` (48.5,
  48.5, 84.0) and the static 3x3 block (5.315, 5.315, 10.61) fix the
  platform's inertia; the products -0.005015 the platform's products of
  inertia (the cluster has none);
* the frequencies at ``angles = [10, 20, -5, -25]`` (31.3, 63.2, 85.9) hold
  only with CMGs 1-2 facing each other on X, 3-4 on Y, and opposite
  gimbal-axis senses within each pair (the ``LAYOUT`` below).

Fixed choices (the fit is not unique): the tilt (60 deg), the masses, the CMGs' positions, the
fork's transverse inertia, the rotor's proportions ``I_w = 1.8 I_r`` (a real
rotor has ``I_w <= 2 I_r``) and the fork's share of ``J_g`` (the listing
does not fix it: only the sum ``I_fork,zz + I_r`` enters).
"""

from __future__ import annotations

import argparse
import copy
import math
from pathlib import Path

import control
import numpy as np
from scipy.optimize import least_squares

import satdyn
from satdyn.analysis import append, dcgain, feedback, inv
from satdyn.analysis.algebra import minreal
from satdyn.description.loading import validate

EXAMPLES = Path(__file__).resolve().parents[1] / "src" / "satdyn" / "examples"

#: Gains of the guide's control law (section 3.7).
PRECESSION_GAIN, ATTITUDE_GAIN = 0.06, 3.0
NEW_ANGLES = (10.0, 20.0, -5.0, -25.0)

# ------------------------------------------------------------ fixed choices
PLATFORM_MASS = 20.0          # kg
FORK_MASS, WHEEL_MASS = 1.5, 1.0
RADIUS, HEIGHT = 0.25, 0.0    # CMG anchors at (+-R, 0, H), (0, +-R, H) (m)
FORK_TRANSVERSE = 0.0006      # fork's inertia about its x and y axes (kg m^2)
TILT = 60.0                   # gimbal axes from Z (deg): the J0 ratio gives 59.4-60.5, a free fit 59.9996
ROTOR_RATIO = 1.8             # I_w / I_r of the rotor
FORK_SHARE = 0.3              # share of J_g that is the fork's I_zz (the listing does not fix it)
#: (azimuth of the anchor (deg), sense of the gimbal axis, sense of the spin) of CMG #1..#4.
LAYOUT = ((0.0, 1, -1), (180.0, -1, -1), (90.0, 1, -1), (270.0, -1, -1))

# ------------------------------------------------------------ the guide's listing (3.7)
#: name -> (printed value, half a unit of its last printed digit).
PRINTED = {
    "M3x3 xx": (5.315, 5e-4), "M3x3 yy": (5.315, 5e-4), "M3x3 zz": (10.61, 5e-3),
    "M3x3 xz": (-0.005015, 5e-7), "M3x3 yz": (-0.005015, 5e-7),
    "Mi w1": (48.5, 0.05), "Mi w2": (48.5, 0.05), "Mi w3": (84.0, 0.05),
    "Mi(new) w1": (31.3, 0.05), "Mi(new) w2": (63.2, 0.05), "Mi(new) w3": (85.9, 0.05),
    **{f"bf2 pair{k} {part}": value for k in (1, 2)
       for part, value in (("re", (-30.0, 0.05)), ("im", (38.1, 0.05)), ("zeta", (0.618, 5e-4)),
                           ("w", (48.5, 0.05)))},
    "bf2 real": (-59.9, 0.05),
    "bf2 pair3 re": (-30.0, 0.05), "bf2 pair3 im": (78.5, 0.05), "bf2 pair3 zeta": (0.357, 5e-4),
    "bf2 pair3 w": (84.0, 0.05),
    "J0 x1": (0.0120, 5e-5), "J0 x2": (0.0120, 5e-5), "J0 y3": (0.0120, 5e-5), "J0 y4": (0.0120, 5e-5),
    **{f"J0 z{k}": (0.0035, 5e-5) for k in (1, 2, 3, 4)},
    "bf real1": (-3.08, 5e-3), "bf real2": (-3.25, 5e-3), "bf real3": (-3.25, 5e-3), "bf real4": (-59.9, 0.05),
    **{f"bf pair{k} {part}": value for k in (1, 2)
       for part, value in (("re", (-28.4, 0.05)), ("im", (36.9, 0.05)), ("w", (46.6, 0.05)),
                           ("zeta", (0.609, 5e-4)))},
    "bf pair3 re": (-28.4, 0.05), "bf pair3 im": (78.0, 0.05),
    "bf pair3 w": (83.0, 0.05), "bf pair3 zeta": (0.343, 5e-4),
}

#: The fitted parameters: name, starting value, (lower, upper) bound.
PARAMETERS = (
    ("platform Ixx = Iyy (kg m^2)", 5.0, (1.0, 20.0)),
    ("platform Izz (kg m^2)", 9.98, (1.0, 40.0)),
    ("platform Ixz = Iyz (kg m^2)", 0.0, (-0.1, 0.1)),
    ("wheel momentum h (N m s)", 5.0, (1.0, 20.0)),
    ("gimbal-axis inertia J_g (kg m^2)", 0.001, (2e-4, 5e-3)),
)


def cmg(j_g: float, h: float) -> dict:
    """dataCMG: the fork and its rotor for a gimbal-axis inertia ``j_g`` and a momentum ``h``."""
    i_r = (1 - FORK_SHARE) * j_g
    i_w = ROTOR_RATIO * i_r
    return {"hub": {"name": "Gimbal", "mass": FORK_MASS,
                    "inertia": {"xx": FORK_TRANSVERSE, "yy": FORK_TRANSVERSE, "zz": FORK_SHARE * j_g}},
            "appendages": [{"name": "Wheel", "anchor": [0.0, 0.0, 0.0], "orientation": {"axis": [0, 1, 0], "angle": 90},
                            "body": {"type": "spinner", "mass": WHEEL_MASS, "spin_rate": h / i_w,
                                     "spin_inertia": i_w, "radial_inertia": i_r}}]}


def orientation(azimuth: float, gimbal_sense: int, spin_sense: int, tilt: float) -> np.ndarray:
    """TM of a CMG: its columns are x_a (spin axis at angle 0), y_a, z_a (gimbal axis) in the platform frame."""
    az, b = math.radians(azimuth), math.radians(tilt)
    radial = np.array([math.cos(az), math.sin(az), 0.0])
    z_a = gimbal_sense * (math.sin(b) * radial + math.cos(b) * np.array([0.0, 0.0, 1.0]))
    x_a = spin_sense * np.array([-math.sin(az), math.cos(az), 0.0])
    return np.column_stack([x_a, np.cross(z_a, x_a), z_a])


def four_cmgs(p, angles=(0.0, 0.0, 0.0, 0.0)) -> dict:
    """The FOUR_CMGs description (dataCMG inline) for the parameter vector ``p``."""
    ixx, izz, ixz, h, j_g = p
    tilt = TILT
    apps = []
    for k, ((az, gs, ss), angle) in enumerate(zip(LAYOUT, angles)):
        a = math.radians(az)
        apps.append({"name": f"CMG #{k + 1}",
                     "anchor": [RADIUS * math.cos(a), RADIUS * math.sin(a), HEIGHT],
                     "orientation": orientation(az, gs, ss, tilt).tolist(),
                     "joint": {"type": "revolute", "axis": [0, 0, 1], "angle": float(angle)},
                     "body": {"type": "assembly", **cmg(j_g, h)}})
    return {"name": "FOUR_CMGs",
            "hub": {"name": "Platform", "mass": PLATFORM_MASS,
                    "inertia": {"xx": ixx, "yy": ixx, "zz": izz, "xz": ixz, "yz": ixz}},
            "appendages": apps}


def _pairs(eig):
    """Real poles (sorted by modulus) and the upper members of the complex pairs (sorted by modulus)."""
    eig = np.asarray(eig)
    real = np.sort(eig[np.abs(eig.imag) < 1e-9].real)[::-1]
    upper = eig[eig.imag > 1e-9]
    return real, upper[np.argsort(np.abs(upper))]


def _pair_numbers(prefix: str, upper) -> dict:
    out = {}
    for k, lam in enumerate(upper, start=1):
        out.update({f"{prefix} pair{k} re": lam.real, f"{prefix} pair{k} im": lam.imag,
                    f"{prefix} pair{k} w": abs(lam), f"{prefix} pair{k} zeta": -lam.real / abs(lam)})
    return out


def session_numbers(p) -> dict:
    """The numbers the 3.7 session prints, computed as the session does (satdyn.sessions.fourcmgs)."""
    out = {}
    model = satdyn.build_model(validate(four_cmgs(p)))
    md = minreal(model.direct_model()).sys[3:10, 3:10]
    d3 = np.asarray(minreal(md[0:3, 0:3]).sys.D)
    out.update({"M3x3 xx": d3[0, 0], "M3x3 yy": d3[1, 1], "M3x3 zz": d3[2, 2],
                "M3x3 xz": d3[0, 2], "M3x3 yz": d3[1, 2]})
    mi = inv(md)
    w = np.sort(np.abs(np.linalg.eigvals(mi.A)))[::2]
    out.update({"Mi w1": w[0], "Mi w2": w[1], "Mi w3": w[2]})
    bis = satdyn.build_model(validate(four_cmgs(p, NEW_ANGLES)))
    w = np.sort(np.abs(np.linalg.eigvals(bis.inverse_model(minimal=True).A)))[::2]
    out.update({"Mi(new) w1": w[0], "Mi(new) w2": w[1], "Mi(new) w3": w[2]})
    i7, z7 = np.eye(7), np.zeros((7, 7))
    gv = minreal(control.ss(z7, i7, i7, z7) * mi).sys
    k = np.diag([1.0, 1.0, 1.0] + [PRECESSION_GAIN] * 4)
    bf2 = minreal(feedback(gv * k, np.eye(4), [3, 4, 5, 6], [3, 4, 5, 6])).sys
    real, upper = _pairs(np.linalg.eigvals(bf2.A))
    out.update(_pair_numbers("bf2", upper))
    out["bf2 real"] = real[-1]
    jac = dcgain(bf2[0:3, 3:7])
    out.update({"J0 x1": abs(jac[0, 0]), "J0 x2": abs(jac[0, 1]), "J0 y3": abs(jac[1, 2]), "J0 y4": abs(jac[1, 3])})
    out.update({f"J0 z{k}": abs(jac[2, k - 1]) for k in (1, 2, 3, 4)})
    sint = control.ss(0, 1, [[1], [0]], [[0], [1]])
    gpv = minreal(append(sint, sint, sint, np.eye(4)) * bf2).sys
    guidance = np.block([[np.eye(3), np.zeros((3, 3))], [np.zeros((4, 3)), np.linalg.pinv(jac)]])
    bf = feedback(gpv * guidance * np.diag([1.0, 1.0, 1.0] + [ATTITUDE_GAIN] * 3), np.eye(3), [3, 4, 5], [0, 2, 4])
    real, upper = _pairs(np.linalg.eigvals(bf.A))
    out.update({f"bf real{k}": r for k, r in enumerate(real, start=1)})
    out.update(_pair_numbers("bf", upper))
    out["jacobian"] = jac
    return out


def residuals(p) -> np.ndarray:
    """(computed - printed) / half a unit of the last printed digit: |r| < 1 prints the guide's digits."""
    got = session_numbers(p)
    return np.array([(got[name] - value) / half for name, (value, half) in PRINTED.items()])


def fit():
    x0 = np.array([v for _, v, _ in PARAMETERS])
    lo = np.array([b[0] for _, _, b in PARAMETERS])
    hi = np.array([b[1] for _, _, b in PARAMETERS])
    scale = np.abs(x0) + 1e-3
    u = x0 / scale
    # least squares, then near-minimax (residuals to the 4th power weigh the worst printed digit)
    for power in (1, 4, 8):
        u = least_squares(lambda v: np.sign(r := residuals(v * scale)) * np.abs(r) ** power, u,
                          bounds=(lo / scale, hi / scale), x_scale="jac", xtol=1e-12, ftol=1e-12).x
    return u * scale


def report(p) -> str:
    got = session_numbers(p)
    lines = ["fitted parameters:"]
    lines += [f"  {name:40s} {value:.7g}" for (name, _, _), value in zip(PARAMETERS, p)]
    lines.append(f"  {'spin rate (rad/s)':40s} {p[3] / (ROTOR_RATIO * (1 - FORK_SHARE) * p[4]):.7g}")
    lines.append(f"{'number':18s} {'guide':>10s} {'satdyn':>12s}  |r|")
    worst = 0.0
    for name, (value, half) in PRINTED.items():
        r = abs(got[name] - value) / half
        worst = max(worst, r)
        lines.append(f"{name:18s} {value:10.6g} {got[name]:12.6g}  {r:.2f}{'' if r < 1 else '  <- off'}")
    lines.append(f"worst |r| = {worst:.2f} (< 1: every printed digit reproduced)")
    return "\n".join(lines)


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--write", action="store_true", help="rewrite FOUR_CMGs.m/.yaml and dataCMG.m/.yaml")
    args = parser.parse_args(argv)
    p = rounded(fit())
    print(report(p))
    if args.write:
        write_files(p)
        print(f"written: {EXAMPLES}/FOUR_CMGs.m, .yaml, dataCMG.m, .yaml")
    return 0


def rounded(p) -> np.ndarray:
    """The parameters as written in the data files (7 significant digits)."""
    return np.array([float(f"{x:.7g}") for x in p])


def _token(x: float, cb: float, sb: float) -> str:
    for value, name in ((0.0, "0"), (1.0, "1"), (cb, "cb"), (sb, "sb")):
        if abs(abs(x) - value) < 1e-12:
            return name if x >= 0 or name == "0" else f"-{name}"
    raise ValueError(f"unexpected entry {x} of a CMG orientation")


def _g(x: float) -> str:
    return f"{x:.7g}"


HEADER = ("Data fitted to the guide's listing of section 3.7 by\n"
          "scripts/fit_four_cmgs.py (not the original SDT data, which are not public);\n"
          "see docs/examples.md for what each printed number fixes.")


def write_files(p, folder: Path = EXAMPLES) -> None:
    """Rewrite FOUR_CMGs.m/.yaml and dataCMG.m/.yaml with the parameters ``p``."""
    ixx, izz, ixz, h, j_g = p
    tilt = TILT
    i_r = (1 - FORK_SHARE) * j_g
    i_w = ROTOR_RATIO * i_r
    spin = h / i_w
    fork_zz = FORK_SHARE * j_g
    cb, sb = math.cos(math.radians(tilt)), math.sin(math.radians(tilt))
    m_header = "\n".join("% " + line for line in HEADER.split("\n"))
    y_header = "\n".join("# " + line for line in HEADER.split("\n"))
    where = {0.0: "+X", 180.0: "-X", 90.0: "+Y", 270.0: "-Y"}

    m = [f"""% FOUR_CMGs.m -- a platform with a pyramid of four identical CMGs (SDT user
% guide, section 3.7). Each CMG is described by dataCMG.m; its fork turns on a
% revolute joint (the gimbal, about z_a) tilted {_g(tilt)} degrees from the platform's
% Z axis, and the spin axes are horizontal and cancel at the nominal angles.
% CMGs 1-2 face each other on X, 3-4 on Y; within each pair the gimbal axes
% have opposite senses (one points up, the other down).
{m_header}
%
% The global variable angles (4x1, deg) is the configuration of the precession
% (gimbal) axes; the nominal configuration when the caller sets none:
%   >> global angles; angles = [10;20;-5;-25]; mod = main('FOUR_CMGs');
%   satdyn.sdt.main('FOUR_CMGs', angles=[10, 20, -5, -25])
%   satdyn model FOUR_CMGs.m --set angles=[10,20,-5,-25]
global angles
if isempty(angles), angles = [0; 0; 0; 0]; end
fprintf('Angular configuration:'); fprintf(' %g', angles); fprintf('\\n');

MB.Name = 'Platform';
MB.cg = [0; 0; 0];
MB.m = {_g(PLATFORM_MASS)};
MB.Ixx = {_g(ixx)}; MB.Iyy = {_g(ixx)}; MB.Izz = {_g(izz)};
MB.Ixy = 0; MB.Ixz = {_g(ixz)}; MB.Iyz = {_g(ixz)};

beta = {_g(tilt)}*pi/180;        % tilt of the gimbal axes from Z
cb = cos(beta); sb = sin(beta);
nappend = 4;
"""]
    y = [f"""# FOUR_CMGs -- a platform with a pyramid of four identical CMGs (SDT user
# guide, section 3.7). Each CMG is dataCMG.yaml: its fork turns on a revolute
# joint (the gimbal, about z_a) tilted {_g(tilt)} degrees from the platform's Z axis;
# the spin axes are horizontal and cancel at the nominal angles (joint angle 0).
# CMGs 1-2 face each other on X, 3-4 on Y; within each pair the gimbal axes
# have opposite senses (one points up, the other down).
{y_header}
# YAML has no global variables: this is the nominal configuration of
# FOUR_CMGs.m (angles = [0;0;0;0]); change the four joint angles for another.
name: FOUR_CMGs
hub:
  name: Platform
  mass: {_g(PLATFORM_MASS)}
  inertia: {{xx: {_g(ixx)}, yy: {_g(ixx)}, zz: {_g(izz)}, xz: {_g(ixz)}, yz: {_g(ixz)}}}
appendages:
"""]
    for k, (az, gs, ss) in enumerate(LAYOUT, start=1):
        tm = orientation(az, gs, ss, tilt)
        a = math.radians(az)
        anchor = [0.0 if abs(v) < 1e-12 else v for v in (RADIUS * math.cos(a), RADIUS * math.sin(a), HEIGHT)]
        rows = "; ".join(" ".join(_token(x, cb, sb) for x in row) for row in tm)
        sense = "up" if tm[2, 2] > 0 else "down"
        m.append(f"""
SA{{{k}}}.Name = 'CMG #{k}';
SA{{{k}}}.P = [{_g(anchor[0])}; {_g(anchor[1])}; {_g(anchor[2])}];      % on {where[az]}
SA{{{k}}}.TM = [{rows}];  % x_a: spin axis at 0 deg, z_a: gimbal axis ({sense})
SA{{{k}}}.pivot = 1;
SA{{{k}}}.pivotdir = [0; 0; 1];
SA{{{k}}}.angle = angles({k});
SA{{{k}}}.filename = 'dataCMG';
""")
        matrix = ", ".join("[" + ", ".join(f"{x:.15g}" if abs(x) > 1e-12 else "0" for x in row) + "]" for row in tm)
        y.append(f"""  - name: "CMG #{k}"
    anchor: [{_g(anchor[0])}, {_g(anchor[1])}, {_g(anchor[2])}]
    orientation: [{matrix}]
    joint: {{type: revolute, axis: [0, 0, 1], angle: 0.0}}
    body: {{type: assembly, file: dataCMG.yaml}}
""")
    (folder / "FOUR_CMGs.m").write_text("".join(m), encoding="utf-8")
    (folder / "FOUR_CMGs.yaml").write_text("".join(y), encoding="utf-8")
    (folder / "dataCMG.m").write_text(f"""% dataCMG.m -- one control moment gyro: a fork (the gimbal) carrying a
% spinning top whose spin axis z_w is the fork's x axis (guide, Figure 2.9).
% Used four times by FOUR_CMGs.m. The inertia about the gimbal axis is
% J_g = MB.Izz + SA{{1}}.Ixx = {_g(fork_zz + i_r)} kg m^2, the momentum
% h = SA{{1}}.Izz * SA{{1}}.omega = {_g(i_w * spin)} N m s.
{m_header}
MB.Name = 'Gimbal';
MB.cg = [0; 0; 0];
MB.m = {_g(FORK_MASS)};
MB.Ixx = {_g(FORK_TRANSVERSE)}; MB.Iyy = {_g(FORK_TRANSVERSE)}; MB.Izz = {_g(fork_zz)};
MB.Ixy = 0; MB.Ixz = 0; MB.Iyz = 0;

nappend = 1;
SA{{1}}.Name = 'Wheel';
SA{{1}}.P = [0; 0; 0];
SA{{1}}.TM = [0 0 1; 0 1 0; -1 0 0];   % z_w along the fork's x axis
SA{{1}}.pivot = 0;
SA{{1}}.cg = [0; 0; 0];
SA{{1}}.omega = {_g(spin)};               % spin rate (rad/s)
SA{{1}}.m = {_g(WHEEL_MASS)};
SA{{1}}.Ixx = {_g(i_r)};               % radial inertia I_r (kg m^2)
SA{{1}}.Izz = {_g(i_w)};               % spin inertia I_w (kg m^2)
SA{{1}}.flex = 0;
""", encoding="utf-8")
    (folder / "dataCMG.yaml").write_text(f"""# dataCMG -- one control moment gyro: a fork (the gimbal) carrying a spinning
# top whose spin axis is the fork's x axis (SDT guide, Figure 2.9).
# Used four times by FOUR_CMGs.yaml. The inertia about the gimbal axis is
# J_g = hub zz + radial_inertia = {_g(fork_zz + i_r)} kg m^2, the momentum
# h = spin_inertia * spin_rate = {_g(i_w * spin)} N m s.
{y_header}
hub:
  name: Gimbal
  mass: {_g(FORK_MASS)}
  inertia: {{xx: {_g(FORK_TRANSVERSE)}, yy: {_g(FORK_TRANSVERSE)}, zz: {_g(fork_zz)}}}
appendages:
  - name: Wheel
    anchor: [0, 0, 0]
    orientation: {{axis: [0, 1, 0], angle: 90}}   # z_w along the fork's x axis
    body:
      type: spinner
      mass: {_g(WHEEL_MASS)}
      spin_rate: {_g(spin)}           # rad/s
      spin_inertia: {_g(i_w)}          # I_w (kg m^2)
      radial_inertia: {_g(i_r)}        # I_r (kg m^2)
""", encoding="utf-8")


if __name__ == "__main__":
    raise SystemExit(main())

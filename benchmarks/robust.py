"""Robust stability and worst-case gain bounds against a Monte Carlo on the same loops, side by side in one run.

Run from the repository root, after ``pip install ".[test]"``::

    python benchmarks/robust.py                 # both loops: robstab, wcgain, the Monte Carlos
    python benchmarks/robust.py -n 1000 --repeat 3 -o robust.json
    python benchmarks/robust.py --no-robstab    # wcgain and the Monte Carlos only
    python benchmarks/robust.py --loops spacecraft1u

Two loops:

* FOUR_CMGs (the guide's section 3.7) with the four wheels' spin rates
  uncertain by +-10 % and the guide's two-loop controller (the first loop of
  docs/robust-workflow.md). ``robstab`` runs on the closed loop, ``wcgain``
  on the attitude loop's output sensitivity;
* Spacecraft1u's attitude loop (9 parameters, 33 repetitions; the second
  loop of docs/robust-workflow.md): the hub's rotations, double integrators
  and a PD with roll-off on each axis. ``robstab`` on the closed loop,
  ``wcgain`` on its output sensitivity.

``wcgain`` gives guaranteed bounds, ``robstab`` a certified lower bound of
the margin (at the frequencies it evaluates and at infinity) and values that
destabilise. The Monte Carlos give statistical answers, on the same loops
and in the same run:

* stability of the box: n samples, all stable, say that the probability that
  a random value of the box is unstable is below 3/n at 95 % confidence (the
  rule of three); that is not a margin;
* a margin estimate: along n random directions of the box (uniform in the
  cube), the smallest scale at which the loop closed by python-control's own
  state space (``sys.close``) is unstable or cannot be formed, by a scan and a
  bisection. Its minimum is an upper estimate of the margin, with no lower
  bound; its distance to robstab's upper bound shows what sampling directions
  finds;
* the largest sampled peak of the sensitivity, from
  python-control's frequency response on a log grid refined around the
  critical frequency.

Times are ``time.perf_counter`` wall-clock seconds; the load
(``os.getloadavg``) is recorded at each run. Writes ``benchmarks/robust.json``
by default.
"""

from __future__ import annotations

import argparse
import json
import os
import platform
import time
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parent.parent


def cmg_loop():
    """The uncertain closed loop and output sensitivity of docs/robust-workflow.md."""
    import control

    import satdyn
    from satdyn.uncertain import feedback, uncertain_model

    examples = ROOT / "examples"
    text = (examples / "FOUR_CMGs.yaml").read_text(encoding="utf-8") + "uncertain:\n" + "".join(
        f"  appendages[{k}].body.appendages[0].body.spin_rate: {{name: spin{k + 1}, nominal: 3964.513, "
        "percentage: 10}\n" for k in range(4))
    um = uncertain_model(satdyn.loads(text, base_dir=examples))
    mi = um.lft("inverse")[3:10, 3:10]
    i7 = np.eye(7)
    gv = control.ss(0 * i7, i7, i7, 0 * i7) * mi
    bf2 = feedback(gv * np.diag([1, 1, 1, 0.06, 0.06, 0.06, 0.06]), np.diag([0, 0, 0, 1, 1, 1, 1.0])).reduced()
    jacobian = control.dcgain(control.minreal(bf2.nominal[0:3, 3:7], verbose=False))
    sint = control.ss(0, 1, [[1], [0]], [[0], [1]])
    gpv = control.append(sint, sint, sint, control.ss([], [], [], np.eye(4))) * bf2
    guidance = np.block([[np.eye(3), np.zeros((3, 3))], [np.zeros((4, 3)), np.linalg.pinv(jacobian)]])
    open_loop = gpv * guidance * np.diag([1, 1, 1, 3, 3, 3])
    outer = np.zeros((6, 10))
    outer[[3, 4, 5], [0, 2, 4]] = 1
    closed = feedback(open_loop, outer).reduced()
    sensitivity = feedback(np.eye(3), open_loop[[0, 2, 4], [3, 4, 5]]).reduced()
    return closed, sensitivity


def spacecraft_loop():
    """The closed attitude loop of Spacecraft1u in docs/robust-workflow.md and its output sensitivity."""
    import control

    import satdyn
    from satdyn.uncertain import feedback, uncertain_model

    examples = ROOT / "examples"
    um = uncertain_model(satdyn.loads((examples / "Spacecraft1u.yaml").read_text(encoding="utf-8"),
                                      base_dir=examples))
    plant = um.lft("inverse")[3:6, 3:6].reduced()
    inertia = np.linalg.inv(control.dcgain(plant.nominal))
    s = control.tf("s")
    pd = control.append(*[control.ss(j * (0.5**2 + 2 * 0.7 * 0.5 * s) * 5 / (s + 5)) for j in np.diag(inertia)])
    z3 = np.zeros((3, 3))
    double = control.ss(np.block([[z3, np.eye(3)], [z3, z3]]), np.vstack([z3, np.eye(3)]),
                        np.hstack([np.eye(3), z3]), z3)
    loop = double * plant * pd
    return feedback(loop, np.eye(3)).reduced(), feedback(np.eye(3), loop).reduced()


def _lost(closed, normalised: dict) -> bool:
    try:
        return bool(closed.close(normalised=normalised, check=False).poles().real.max() >= 0)
    except Exception:  # noqa: BLE001 - a loop that cannot be formed there (ill-posed) is lost
        return True


def monte_carlo_stability(closed, n: int, seed: int = 2) -> dict:
    """n samples of the box: how many are unstable."""
    t = time.perf_counter()
    samples, _ = closed.sample(n, seed=seed)
    unstable = sum(int(x.poles().real.max() >= 0) for x in samples)
    return {"n": n, "seconds": time.perf_counter() - t, "unstable": unstable,
            "instability_probability_below_95": 3.0 / n}


def monte_carlo_margin(closed, n: int, hi: float, seed: int = 3, rtol: float = 1e-3) -> dict:
    """Along n random directions of the box, the smallest scale (up to ``hi``) that loses stability."""
    names = [p.name for p in closed.parameters if closed.lft.count(p.name)]
    rng = np.random.default_rng(seed)
    t = time.perf_counter()
    scales = []
    for x in rng.uniform(-1, 1, (n, len(names))):
        x = x / np.max(np.abs(x))
        grid = np.geomspace(hi / 64, hi, 13)
        lost = next((k for k, a in enumerate(grid) if _lost(closed, dict(zip(names, a * x)))), None)
        if lost is None:
            continue
        lo_s, hi_s = (grid[lost - 1] if lost else 0.0), grid[lost]
        while hi_s - lo_s > rtol * hi_s:
            mid = 0.5 * (lo_s + hi_s)
            lo_s, hi_s = (lo_s, mid) if _lost(closed, dict(zip(names, mid * x))) else (mid, hi_s)
        scales.append(hi_s)
    return {"n": n, "seconds": time.perf_counter() - t, "directions_lost": len(scales),
            "smallest_scale": min(scales) if scales else None}


def monte_carlo(sensitivity, n: int, w_c: float, seed: int = 1) -> dict:
    import control

    w = np.concatenate([np.logspace(-1, 3, 400), w_c * np.linspace(0.9, 1.1, 201)])
    t = time.perf_counter()
    samples, _ = sensitivity.sample(n, seed=seed)
    peaks, unstable = [], 0
    for x in samples:
        unstable += int(control.poles(x).real.max() >= 0)
        resp = np.moveaxis(control.frequency_response(x, w).complex, -1, 0)
        peaks.append(float(np.linalg.svd(resp, compute_uv=False).max()))
    return {"n": n, "seconds": time.perf_counter() - t, "largest_peak": max(peaks), "unstable": unstable,
            "exceedance_probability_below_95": 3.0 / n}


def _robstab(closed) -> dict:
    from satdyn.robust import robstab

    t = time.perf_counter()
    r = robstab(closed)
    return {"seconds": time.perf_counter() - t, "lower": r.lower, "upper": r.upper,
            "gap": r.upper / r.lower - 1, "critical_frequency": r.critical_frequency,
            "destabilizing": {k: float(v) for k, v in r.destabilizing.items()}}


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("-n", type=int, default=300, help="Monte Carlo samples and directions (default 300)")
    parser.add_argument("--repeat", type=int, default=1, help="runs of each (default 1)")
    parser.add_argument("--no-robstab", dest="robstab", action="store_false",
                        help="leave out robstab (and the margin estimates)")
    parser.add_argument("--loops", nargs="+", default=["four_cmgs", "spacecraft1u"],
                        choices=["four_cmgs", "spacecraft1u"], help="the loops to run (default both)")
    parser.add_argument("-o", type=Path, default=ROOT / "benchmarks" / "robust.json")
    args = parser.parse_args(argv)

    from satdyn.robust import wcgain

    loops = {}
    if "four_cmgs" in args.loops:
        loops["four_cmgs"] = cmg_loop()
    if "spacecraft1u" in args.loops:
        loops["spacecraft1u"] = spacecraft_loop()
    runs = []
    for _ in range(args.repeat):
        run = {"load": os.getloadavg()[0]}
        for name, (closed, sensitivity) in loops.items():
            res = {}
            if args.robstab:
                res["robstab"] = _robstab(closed)
                res["monte_carlo_margin"] = monte_carlo_margin(closed, args.n, 2.0 * res["robstab"]["upper"])
            res["monte_carlo_stability"] = monte_carlo_stability(closed, args.n)
            if sensitivity is not None:
                t = time.perf_counter()
                g = wcgain(sensitivity)
                res["wcgain"] = {"seconds": time.perf_counter() - t, "lower": g.lower, "upper": g.upper,
                                 "critical_frequency": g.critical_frequency, "nominal": g.nominal,
                                 "worst": {k: float(v) for k, v in g.worst.items()}}
                res["monte_carlo"] = monte_carlo(sensitivity, args.n, g.critical_frequency)
            run[name] = res
        run["load_end"] = os.getloadavg()[0]
        runs.append(run)
        print(json.dumps(run, indent=1), flush=True)
    out = {"machine": {"cpus": os.cpu_count(), "python": platform.python_version()}, "runs": runs}
    args.o.write_text(json.dumps(out, indent=1) + "\n", encoding="utf-8")
    print(f"wrote {args.o}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())

"""Benchmarks of flexible bodies with ports (docs/flexible-trees.md, docs/performance.md).

Run from the repository root::

    python benchmarks/flexible_trees.py            # chains of 100 and 1,000 links, arm batch of 10,000
    python benchmarks/flexible_trees.py --quick    # chains of 10 and 100, batch of 1,000

1. Build time of a chain of N flexible links of 5 modes each, each carried at the
   tip port of the previous one (``build_model``: flattening, placement, the extended
   model condensed from the tips at s = inf, at G), and the singular values of the
   inverse model at 20 frequencies, and the response of the last link's tip port
   (``point_response``); sizes measured side by side, best of 3.
2. A 6-link arm whose links are flexible (3 modes, a port at the tip carrying the next
   link through a revolute joint): ``build_batch`` at 10,000 random configurations, then
   the inverse model's singular values at 20 frequencies for every configuration.

The link data are those of the mast of ``examples/FlexibleMast.yaml`` (first modes, tip
port). Writes ``benchmarks/flexible_trees.json``.
"""

from __future__ import annotations

import argparse
import json
import os
import platform
import sys
import time
from pathlib import Path

import numpy as np

import satdyn
from satdyn import Appendage, FlexibleBody, Hub, Inertia, Spacecraft
from satdyn.description.schema import Modes, Port, Revolute

ROOT = Path(__file__).resolve().parent.parent


def link_data(n_modes: int) -> dict:
    """Modal data and tip port of the example's mast, truncated to ``n_modes``."""
    mast = satdyn.load(ROOT / "examples" / "FlexibleMast.yaml").appendages[0].body
    tip = mast.ports[0]
    return {"mass": mast.mass, "cg": mast.cg, "inertia": mast.inertia,
            "modes": Modes(participation=mast.modes.participation[:n_modes],
                           frequencies=mast.modes.frequencies[:n_modes], damping=mast.modes.damping[:n_modes]),
            "port": Port(name="tip", point=tip.point, shapes=[row[:n_modes] for row in tip.shapes])}


def chain(n: int, n_modes: int = 5, joint: bool = False) -> Spacecraft:
    """A hub carrying n flexible links in a chain, built from the tip inwards."""
    d = link_data(n_modes)
    body = None
    for k in reversed(range(n)):
        children = [] if body is None else [Appendage(
            name=f"Link{k + 2}", port="tip", body=body,
            joint=Revolute(axis=[0, 0, 1] if k % 2 else [0, 1, 0]) if joint else {"type": "clamped"})]
        body = FlexibleBody(mass=d["mass"], cg=d["cg"], inertia=d["inertia"], modes=d["modes"], ports=[d["port"]],
                            appendages=children)
    hub = Hub(name="Base", mass=400.0, inertia=Inertia(xx=120.0, yy=150.0, zz=140.0))
    first = Appendage(name="Link1", anchor=[0.5, 0, 0], body=body,
                      joint=Revolute(axis=[0, 0, 1]) if joint else {"type": "clamped"})
    return Spacecraft(name=f"chain{n}", hub=hub, appendages=[first])


def best(fn, repeat: int):
    times, out = [], None
    for _ in range(repeat):
        t = time.perf_counter()
        out = fn()
        times.append(time.perf_counter() - t)
    return min(times), times, out


def run(quick: bool, sizes=None, configurations=None) -> dict:
    sys.setrecursionlimit(20_000)   # descriptions 1,000 bodies deep are walked recursively
    omega = np.logspace(0, 3, 20)
    results = {"machine": {"python": platform.python_version(), "numpy": np.__version__,
                           "cpus": os.cpu_count(), "load": os.getloadavg()}, "chain": [], "arm": {}}
    sizes = sizes or ((10, 100) if quick else (100, 1000))
    for n in sizes:
        sc = chain(n)
        t_build, runs, model = best(lambda: satdyn.build_model(sc), 3)
        t_sv, sv_runs, _ = best(lambda: model.singular_values(omega), 3)
        tip = model.tree.topology.port_paths[-1].split("/", 1)[-1]
        t_pt, pt_runs, _ = best(lambda: model.point_response(omega, [tip]), 3)
        row = {"links": n, "modes": 5 * n, "build_s": t_build, "build_runs_s": runs, "sigma_s": t_sv,
               "sigma_runs_s": sv_runs, "tip_response_s": t_pt, "tip_response_runs_s": pt_runs,
               "internal_channels": model.structure.n_internal}
        results["chain"].append(row)
        print(f"chain of {n:5d} links: build {t_build:8.3f} s (runs {', '.join(f'{r:.3f}' for r in runs)}), "
              f"sigma at 20 frequencies {t_sv:8.3f} s, last tip's response {t_pt:8.3f} s", flush=True)
    a, b = results["chain"][0], results["chain"][-1]
    results["chain_ratio"] = b["build_s"] / a["build_s"]
    results["sigma_ratio"] = b["sigma_s"] / a["sigma_s"]
    results["tip_response_ratio"] = b["tip_response_s"] / a["tip_response_s"]
    print(f"{b['links']} / {a['links']} links: build x{results['chain_ratio']:.1f} (target x12), "
          f"singular values x{results['sigma_ratio']:.1f}, tip response x{results['tip_response_ratio']:.1f}")

    if configurations == 0:
        return results
    k = configurations or (1000 if quick else 10_000)
    arm = chain(6, n_modes=3, joint=True)
    angles = np.random.default_rng(0).uniform(-90, 90, (k, 6))
    t_batch, _, batch = best(lambda: satdyn.build_batch(arm, joint_angles=angles), 1)

    def sweep():
        return np.stack([batch.singular_values([w])[..., 0] for w in omega], axis=-1)

    t_sweep, _, sv = best(sweep, 1)
    results["arm"] = {"configurations": k, "channels": batch.structure.size,
                      "internal_channels": batch.structure.n_internal, "batch_build_s": t_batch,
                      "sigma_20_frequencies_s": t_sweep, "sigma_shape": list(sv.shape)}
    print(f"6-link flexible arm, {k} configurations: build_batch {t_batch:.2f} s, singular values at 20 "
          f"frequencies {t_sweep:.2f} s (shape {sv.shape})")
    return results


if __name__ == "__main__":
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--quick", action="store_true")
    parser.add_argument("--sizes", type=int, nargs="+", help="chain lengths (default 100 1000)")
    parser.add_argument("--configurations", type=int, help="arm configurations (default 10000)")
    parser.add_argument("--no-arm", action="store_true", help="the chains only")
    parser.add_argument("-o", "--output", default=str(ROOT / "benchmarks" / "flexible_trees.json"))
    args = parser.parse_args()
    out = run(args.quick, args.sizes, 0 if args.no_arm else args.configurations)
    Path(args.output).write_text(json.dumps(out, indent=1) + "\n")

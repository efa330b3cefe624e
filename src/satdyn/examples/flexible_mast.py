"""Pointing of an instrument on a flexible mast: singular values of torque -> angular acceleration.

Run from the repository root: ``python examples/flexible_mast.py [output.png]``. It builds
``FlexibleMast.yaml`` (a platform, a flexible mast carrying a rigid instrument at its tip
and a flexible antenna at mid-length, see docs/flexible-trees.md), takes the inverse
model's angular acceleration of the instrument as outputs and the platform's torques as
inputs, and draws its singular values against the same spacecraft with a rigid mast.
"""

from __future__ import annotations

import sys
from pathlib import Path

import matplotlib

matplotlib.use("Agg")

import numpy as np  # noqa: E402

import satdyn  # noqa: E402
from satdyn.analysis import sigma_plot  # noqa: E402

HERE = Path(__file__).resolve().parent


def rigid_mast(sc: satdyn.Spacecraft) -> satdyn.Spacecraft:
    """The same spacecraft with the mast (and the antenna) rigid: an assembly at the same points."""
    data = sc.model_dump(exclude_none=True)
    mast = data["appendages"][0]["body"]
    points = {p["name"]: p["point"] for p in mast["ports"]}
    hub = {"name": "Mast", "mass": mast["mass"], "cg": mast["cg"], "inertia": mast["inertia"]}
    children = []
    for app in mast["appendages"]:
        app = dict(app, anchor=points[app.pop("port")])
        if app["body"]["type"] == "flexible":
            app["body"] = {k: v for k, v in app["body"].items() if k not in ("modes", "ports", "appendages")}
            app["body"]["type"] = "rigid"
        children.append(app)
    data["appendages"][0]["body"] = {"type": "assembly", "hub": hub, "appendages": children}
    return satdyn.Spacecraft.model_validate(data)


def pointing(model: satdyn.Model):
    """Platform torques -> the instrument's angular acceleration (3 x 3)."""
    sys = model.inverse_model(points=["Instrument"])
    outputs = [f"ang_accel_{x}_Instrument" for x in "xyz"]
    return sys[[sys.output_labels.index(o) for o in outputs], [3, 4, 5]]


def main(path: str | None = None) -> Path:
    sc = satdyn.load(HERE / "FlexibleMast.yaml")
    flexible = pointing(satdyn.build_model(sc))
    rigid = pointing(satdyn.build_model(rigid_mast(sc)))
    omega = np.logspace(0, 3.5, 3000)
    fig = sigma_plot([flexible, rigid], omega, labels=["flexible mast and antenna", "rigid mast"],
                     title="Instrument pointing: platform torque -> angular acceleration")
    fig.axes[0].set_ylabel("singular values (dB, rad/s² per N m)")
    out = Path(path) if path else HERE.parent.parent.parent / "docs" / "figures" / "flexible_mast_pointing_sigma.png"
    fig.savefig(out, dpi=110, bbox_inches="tight")
    return out


if __name__ == "__main__":
    print(main(sys.argv[1] if len(sys.argv) > 1 else None))

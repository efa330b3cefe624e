"""robstab on Spacecraft1u's attitude loop (9 parameters, 33 repetitions; a slow check: about a minute).

The loop of docs/robust-workflow.md: the uncertain inverse model's rotations, double
integrators and a PD with roll-off on each axis, tuned on the nominal inertia. The
destabilising values are checked on the LFT closed independently of robstab, the box scaled
by the lower bound is sampled, and samples of the largest box the description accepts are
closed on models rebuilt from the description (satdyn's builder, not the LFT).
"""

import re
from pathlib import Path

import control
import numpy as np
import pytest

import satdyn
from satdyn.errors import DescriptionError
from satdyn.robust import robstab
from satdyn.uncertain import feedback, uncertain_model

EXAMPLES = Path(__file__).resolve().parents[2] / "examples"
TEXT = (EXAMPLES / "Spacecraft1u.yaml").read_text(encoding="utf-8")
UNCERTAIN = re.compile(r"\{name: (\w+), nominal: [^}]*\}")


def controller(inertia):
    """PD (natural frequency 0.5 rad/s, damping 0.7) with a roll-off at 5 rad/s on each axis."""
    s = control.tf("s")
    wn, zeta, roll = 0.5, 0.7, 5.0
    return control.append(*[control.ss(j * (wn**2 + 2 * zeta * wn * s) * roll / (s + roll))
                            for j in np.diag(inertia)])


def double_integrators():
    z3 = np.zeros((3, 3))
    return control.ss(np.block([[z3, np.eye(3)], [z3, z3]]), np.vstack([z3, np.eye(3)]), np.hstack([np.eye(3), z3]),
                      z3)


def rebuilt(values, text=TEXT):
    """The hub's rotational inverse model rebuilt from the description with plain numbers in place."""
    plain = UNCERTAIN.sub(lambda m: repr(float(values[m.group(1)])), text)
    return satdyn.build_model(satdyn.loads(plain, base_dir=EXAMPLES)).inverse_model()[3:6, 3:6]


def scaled_box(alpha: float) -> str:
    """The description with every range scaled by alpha about its nominal value."""
    text = re.sub(r"percentage: ([0-9.]+)", lambda m: f"percentage: {float(m.group(1)) * alpha!r}", TEXT)
    return text.replace("range: [-0.01, 0.01]", f"range: [{-0.01 * alpha!r}, {0.01 * alpha!r}]")


@pytest.fixture(scope="module")
def loop():
    um = uncertain_model(satdyn.loads(TEXT, base_dir=EXAMPLES))
    plant = um.lft("inverse")[3:6, 3:6].reduced()
    k = controller(np.linalg.inv(control.dcgain(plant.nominal)))
    closed = feedback(double_integrators() * plant * k, np.eye(3)).reduced()
    return closed, k, robstab(closed)


@pytest.mark.slow
def test_margin_bounds_and_ill_posedness(loop):
    closed, _, r = loop
    assert 1.0 < r.lower <= r.upper <= r.lower * 1.02            # the goal: a gap of 2 % at most
    # the destabilising values make I - D Delta singular: the loop closed through the LFT, rebuilt here
    # from its matrices, has a pole leaving through infinity there
    assert np.isinf(r.critical_frequency)
    a, b, c, d = closed.partition()
    nr = d.shape[0] - closed.nominal.noutputs
    reps = {p.name: closed.lft.count(p.name) for p in closed.parameters}
    names = [p.name for p in closed.parameters if reps[p.name]]
    delta = np.concatenate([np.full(reps[n], r.normalised[n]) for n in names])
    assert np.linalg.svd(np.eye(nr) - d[:nr, :nr] * delta[None, :], compute_uv=False)[-1] < 1e-8
    inside = closed.close(normalised={n: 0.999 * r.normalised[n] for n in names}, check=False).poles()
    outside = closed.close(normalised={n: 1.001 * r.normalised[n] for n in names}, check=False).poles()
    assert inside.real.max() < 0 and np.abs(inside).max() > 10 * np.abs(closed.nominal.poles()).max()
    assert outside.real.max() > 0
    # the box scaled by the lower bound is stable (random points and corners of the normalised box)
    rng = np.random.default_rng(4)
    points = list(rng.uniform(-1, 1, (30, len(names)))) + list(rng.choice([-1.0, 1.0], (30, len(names))))
    for x in points:
        poles = closed.close(normalised=dict(zip(names, r.lower * (1 - 1e-6) * x)), check=False).poles()
        assert poles.real.max() < 0


@pytest.mark.slow
def test_rebuilt_models_agree_and_the_physical_box_is_stable(loop):
    closed, k, r = loop
    # the destabilising values lie outside the physical domain: the description refuses them
    with pytest.raises(DescriptionError, match="residual mass"):
        rebuilt(r.destabilizing)
    # the largest box the description accepts (its corners keep the residual masses definite)
    lo, hi = 1.0, r.lower
    uncertain_model(satdyn.loads(scaled_box(lo), base_dir=EXAMPLES))
    for _ in range(12):
        mid = 0.5 * (lo + hi)
        try:
            uncertain_model(satdyn.loads(scaled_box(mid), base_dir=EXAMPLES))
            lo = mid
        except DescriptionError:
            hi = mid
    assert 1.0 <= lo < r.lower / 1.02     # the box itself is physical: its margin, far outside, is the LFT's
    params = {p.name: p for p in closed.parameters}
    rng = np.random.default_rng(5)
    for x in list(rng.uniform(-1, 1, (6, 9))) + list(rng.choice([-1.0, 1.0], (6, 9))):
        values = {n: float(p.denormalise(lo * x[i])) for i, (n, p) in enumerate(params.items())}
        model = control.feedback(double_integrators() * rebuilt(values) * k, np.eye(3))
        poles = np.sort_complex(control.poles(model))
        assert poles.real.max() < 0
        # the LFT closed at the same values has the same poles (the rebuilt model may keep more states)
        lft = closed.close(values, check=False).poles()
        for p in lft:
            assert np.min(np.abs(poles - p)) < 1e-6 * max(1.0, abs(p))

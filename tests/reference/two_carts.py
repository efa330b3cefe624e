"""The two-cart example of MATLAB's "Robust Stability and Worst-Case Gain of Uncertain System"."""

import control
import numpy as np

from satdyn.uncertain import UncertainSystem, as_uncertain, feedback, interconnect, ureal


def two_carts():
    """T = feedback(P C, 1): carts m1, m2 joined by a spring k, each +-20 %; C = 100 ((s+1)/(0.001 s+1))^3."""
    m1 = ureal("m1", 1.0, percentage=20)
    m2 = ureal("m2", 1.0, percentage=20)
    k = ureal("k", 1.0, percentage=20)
    s = control.tf("s")
    g1 = (control.ss(1 / s**2) / m1).rename(inputs=["f1"], outputs=["x1"])
    g2 = (control.ss(1 / s**2) / m2).rename(inputs=["f2"], outputs=["x2"])
    spring = UncertainSystem(as_uncertain(k).lft, (k,), ["dx"], ["fk"])
    p = interconnect([g1, g2, spring], [("dx", "x1"), ("dx", "-x2"), ("f1", "-fk"), ("f2", "fk")],
                     inplist=["f1"], outlist=["x2"])
    c = 100 * control.ss(((s + 1) / (0.001 * s + 1)) ** 3)
    return feedback(p * c, 1), p, c


def reference_plant(m1, m2, k):
    """The plant written out: x2 / f1 = k / (m1 m2 s^4 + k (m1 + m2) s^2)."""
    return control.tf([k], [m1 * m2, 0.0, k * (m1 + m2), 0.0, 0.0])

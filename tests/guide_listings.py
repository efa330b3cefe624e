"""The listings the SDT guide prints in its sessions (sections 3.4-3.9), number by number.

Each session is a list of ``(anchor, numbers)``: ``anchor`` is the start of
the satdyn statement (``>>> ...``) whose output answers the guide's MATLAB
statement, ``numbers`` the numbers the guide prints there, in order, as
printed (in the SDT user guide v1.3; complex eigenvalues
``a ± bi`` are written ``a ±b``). A number is compared at its printed digits.
Marks, each explained in docs/examples.md:

``~x``
    round-off (an eigenvalue's real part 1e-15, its damping 1e-17), or a trace
    as small that the listing does not fix: satdyn's number is below 1e-9 too,
    not the same.
``a>b``
    the guide prints ``a`` where satdyn prints the exact ``b`` (MATLAB's
    rank decisions in ``minreal``; an entry garbled by the extraction).
``±x``
    a sign that cannot hold (the Jacobian's signs for a zero-momentum
    cluster): the magnitude is compared.
"""

from __future__ import annotations

#: Section 3.4, Spacecraft1.m (satdyn.sessions.spacecraft1): the states removed, TotalCg, damp(Mi).
SPACECRAFT1 = [
    ("Md = minreal(model.direct_model())", "2"),
    ("model.total_cg", "0.1909 0.3909 0"),
    ("print(modes_table(Mi))", """
        -4.03e-02 8.03e+00 5.02e-03 8.03e+00
        -4.03e-02 -8.03e+00 5.02e-03 8.03e+00
        -5.07e-02 9.03e+00 5.61e-03 9.03e+00
        -5.07e-02 -9.03e+00 5.61e-03 9.03e+00
        -9.64e-02 1.70e+01 5.67e-03 1.70e+01
        -9.64e-02 -1.70e+01 5.67e-03 1.70e+01
        -1.09e-01 1.80e+01 6.02e-03 1.80e+01
        -1.09e-01 -1.80e+01 6.02e-03 1.80e+01
        -1.11e-01 2.09e+01 5.29e-03 2.09e+01
        -1.11e-01 -2.09e+01 5.29e-03 2.09e+01"""),
]

#: Section 3.6, Spacecraft5.m (satdyn.sessions.spacecraft5): damp of the minimal direct model (the
#: OCR text scatters its last two rows; rebuilt) and damp(Mi). The guide prints the direct model's
#: two gyroscopic integrators as round-off real poles, 1.36e-15 and -5.68e-15, with the damping of
#: their round-off sign (-1, +1); satdyn prints them as exact zeros with no damping ("-"): their
#: eigenvalue and frequency are compared as round-off, the sign's damping is not a number. The
#: gyroscopic mode's real part and damping (-2.14e-11, 2.32e-10) are a trace of the flexible modes'
#: damping that the data the listing fixes do not set: compared as below 1e-9 (``~``).
SPACECRAFT5 = [
    ("print(modes_table(Md))", """
        ~1.36e-15 ~1.36e-15
        ~-5.68e-15 ~5.68e-15
        -4.00e-02 8.00e+00 5.00e-03 8.00e+00
        -4.00e-02 -8.00e+00 5.00e-03 8.00e+00
        -4.00e-02 8.00e+00 5.00e-03 8.00e+00
        -4.00e-02 -8.00e+00 5.00e-03 8.00e+00
        -7.50e-02 1.50e+01 5.00e-03 1.50e+01
        -7.50e-02 -1.50e+01 5.00e-03 1.50e+01
        -7.50e-02 1.50e+01 5.00e-03 1.50e+01
        -7.50e-02 -1.50e+01 5.00e-03 1.50e+01
        -1.00e-01 2.00e+01 5.00e-03 2.00e+01
        -1.00e-01 -2.00e+01 5.00e-03 2.00e+01"""),
    ("print(modes_table(Mi))", """
        ~-2.14e-11 9.21e-02 ~2.32e-10 9.21e-02
        ~-2.14e-11 -9.21e-02 ~2.32e-10 9.21e-02
        -4.03e-02 8.03e+00 5.02e-03 8.03e+00
        -4.03e-02 -8.03e+00 5.02e-03 8.03e+00
        -5.06e-02 9.02e+00 5.61e-03 9.02e+00
        -5.06e-02 -9.02e+00 5.61e-03 9.02e+00
        -9.62e-02 1.70e+01 5.67e-03 1.70e+01
        -9.62e-02 -1.70e+01 5.67e-03 1.70e+01
        -1.09e-01 1.80e+01 6.02e-03 1.80e+01
        -1.09e-01 -1.80e+01 6.02e-03 1.80e+01
        -1.11e-01 2.09e+01 5.29e-03 2.09e+01
        -1.11e-01 -2.09e+01 5.29e-03 2.09e+01"""),
]

#: Section 3.7, FOUR_CMGs.m (satdyn.sessions.fourcmgs).
FOUR_CMGS = [
    # "Angular configuration: 0 0" in the OCR text: the four angles of the nominal configuration
    ("loaded = satdyn.load_with_messages(", "0 0 0 0"),
    # SDT realises G/s with two integrators per CMG and minreal removes 2 of the 8; satdyn
    # realises it with rank(G) = 6 integrators, so none is left to remove
    ("Md = minreal(model.direct_model())", "2>0"),
    ("M3x3 = minreal(", """
        6
        5.315 0 -0.005015
        0 5.315 -0.005015
        -0.005015 -0.005015 10.61"""),
    ("print(modes_table(Mi))", """
        ~-3.55e-15 4.85e+01 ~7.33e-17 4.85e+01
        ~-3.55e-15 -4.85e+01 ~7.33e-17 4.85e+01
        ~-5.33e-15 4.85e+01 ~1.10e-16 4.85e+01
        ~-5.33e-15 -4.85e+01 ~1.10e-16 4.85e+01
        ~-7.25e-17 8.40e+01 ~8.63e-19 8.40e+01
        ~-7.25e-17 -8.40e+01 ~8.63e-19 8.40e+01"""),
    ("loaded_bis = satdyn.load_with_messages(", "10 20 -5 -25"),
    ("print(modes_table(model_bis.inverse_model(minimal=True)))", """
        ~-1.24e-16 3.13e+01 ~3.95e-18 3.13e+01
        ~-1.24e-16 -3.13e+01 ~3.95e-18 3.13e+01
        ~7.11e-15 6.32e+01 ~-1.12e-16 6.32e+01
        ~7.11e-15 -6.32e+01 ~-1.12e-16 6.32e+01
        ~8.29e-17 8.59e+01 ~-9.65e-19 8.59e+01
        ~8.29e-17 -8.59e+01 ~-9.65e-19 8.59e+01"""),
    # MATLAB misses 3 of the 6 cancelled integrators here and catches them after the loop closes
    ("I7 = np.eye(7)", "3>6"),
    ("K = np.diag(", "3>0"),
    ("print(modes_table(bf2))", """
        -3.00e+01 3.81e+01 6.18e-01 4.85e+01
        -3.00e+01 -3.81e+01 6.18e-01 4.85e+01
        -3.00e+01 3.81e+01 6.18e-01 4.85e+01
        -3.00e+01 -3.81e+01 6.18e-01 4.85e+01
        -5.99e+01 1.00e+00 5.99e+01
        -3.00e+01 7.85e+01 3.57e-01 8.40e+01
        -3.00e+01 -7.85e+01 3.57e-01 8.40e+01"""),
    # row 2's 0.0020 is an extraction error (the cluster is symmetric); the signs of a
    # zero-momentum cluster cannot all be the printed ones
    ("J0 = dcgain(", """
        ±0.0120 -0.0120 0.0000 0.0000
        0.0000 0.0020>0.0000 -0.0120 -0.0120
        0.0035 ±0.0035 0.0035 ±0.0035"""),
    ("print(modes_table(bf))", """
        -3.08e+00 1.00e+00 3.08e+00
        -3.25e+00 1.00e+00 3.25e+00
        -3.25e+00 1.00e+00 3.25e+00
        -2.84e+01 3.69e+01 6.09e-01 4.66e+01
        -2.84e+01 -3.69e+01 6.09e-01 4.66e+01
        -2.84e+01 3.69e+01 6.09e-01 4.66e+01
        -2.84e+01 -3.69e+01 6.09e-01 4.66e+01
        -5.99e+01 1.00e+00 5.99e+01
        -2.84e+01 7.80e+01 3.43e-01 8.30e+01
        -2.84e+01 -7.80e+01 3.43e-01 8.30e+01"""),
]

#: Section 3.8, SpaceRoboticArm.m (satdyn.sessions.roboticarm). The OCR text garbles the first
#: block of d (columns u1-u4 and rows y1-y3 of u5-u8); the rows below are the matrix rebuilt
#: from the clean blocks and symmetry (docs/examples.md): every entry the OCR kept agrees with
#: its mirror; the three it dropped (d(3,7), d(7,2), d(7,3)) are the 0 of their mirrors.
SPACE_ROBOTIC_ARM = [
    ("loaded = satdyn.load_with_messages(", "0 30 120 0 0 0"),
    # the guide prints TotalCg; satdyn prints the total mass too (1400 kg, d's translation block)
    ("model.total_mass, model.total_cg", "1400 0.0270 -0.3741 1.4893"),
    ("Md = model.direct_model(minimal=True)", """
        1400 ~-6.311e-30 ~6.311e-30 ~-7.272e-31 0 ~3.411e-13 0 ~8.472e-16 ~-4.216e-15 ~-1.002e-13 ~-5.978e-14 523.7
        ~-6.311e-30 1400 ~3.864e-46 ~4.547e-13 ~3.088e-30 ~2.132e-14 0 -32.74 25.2 598.8 1500 37.8
        ~6.311e-30 ~3.864e-46 1400 ~-3.411e-13 ~-2.132e-14 ~-2.361e-30 0 -18.9 -43.65 -1037 523.7 0
        ~-7.272e-31 ~4.547e-13 ~-3.411e-13 1.361e+04 -57.02 -266.3 0.3375 202.1 -241.7 -4377 -1.07e+04 -266.3
        0 ~3.088e-30 ~-2.132e-14 -57.02 1.141e+04 1269 ~4.133e-17 15.53 19.45 223.7 57.02 1269
        ~3.411e-13 ~2.132e-14 ~-2.361e-30 -266.3 1269 2934 ~-5.646e-17 -26.91 11.23 129.2 225.4 2267
        0 0 0 0.3375 ~4.133e-17 ~-5.646e-17 0.3375 ~2.067e-17 -0.3375 -0.3375 -0.3375 ~-5.646e-17
        ~8.472e-16 -32.74 -18.9 202.1 15.53 -26.91 ~2.067e-17 32.09 ~2.562e-15 ~2.562e-15 -208.9 -27.79
        ~-4.216e-15 25.2 -43.65 -241.7 19.45 11.23 -0.3375 ~2.562e-15 30.01 385.8 225.1 11.91
        ~-1.002e-13 598.8 -1037 -4377 223.7 129.2 -0.3375 ~2.562e-15 385.8 7804 3983 145.3
        ~-5.978e-14 1500 523.7 -1.07e+04 57.02 225.4 -0.3375 -208.9 225.1 3983 1.088e+04 265.9
        523.7 37.8 0 -266.3 1269 2267 ~-5.646e-17 -27.79 11.91 145.3 265.9 2464"""),
]

#: Section 3.9, Spacecraft1u.m (satdyn.sessions.spacecraft1u): the blocks of mod.TotalCg, sorted by
#: name as MATLAB lists them (MB_m, SA1_CGx, SA1_Px, SA1_Py, SA1_m, SA2_CGy, SA2_Py, SA2_Pz, SA2_m):
#: nominal, variability or range, occurrences. The digits of the names are not numbers.
SPACECRAFT1U = [
    ("cg = um.mass_properties_lft()", """
        3 1
        100 -10 10 1
        1 -10 10 1
        0 -0.01 0.01 1
        1 -10 10 1
        50 -10 10 1
        1 -10 10 1
        -1 -10 10 1
        0 -0.01 0.01 1
        20 -10 10 1"""),
]

#: session name -> its listing.
LISTINGS = {"spacecraft1": SPACECRAFT1, "spacecraft5": SPACECRAFT5, "fourcmgs": FOUR_CMGS,
            "roboticarm": SPACE_ROBOTIC_ARM, "spacecraft1u": SPACECRAFT1U}
#: Arguments of a session's run() in the test (fewer samples for Figure 3.8: the listing has no sampled number).
RUN_ARGS = {"spacecraft1u": {"samples": 8}}

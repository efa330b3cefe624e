"""The MSC/NX layout of the f06 tables, as the MSC Nastran manuals show it.

No MSC-produced file is available to the tests: the file here is the MYSTRAN
cantilever's data written in MSC's layout (spaced headings, Fortran carriage
control in column 1, tables continued over pages with their headings repeated,
point type ``G`` in the eigenvector rows, the full 6x6 MO matrix). It checks that
the reader finds the same numbers in both layouts; it is not evidence about
files from MSC Nastran itself.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
from numpy.testing import assert_allclose

from satdyn.fem import read_f06

DATA = Path(__file__).resolve().parent / "data"


def _e(values) -> str:
    return "".join(f"  {v:13.6E}" for v in values)


def msc_f06(data) -> str:
    page = lambda n: [f"1    CANTILEVER                                   DECEMBER  16, 2026  MSC Nastran  PAGE {n:5d}",  # noqa: E731
                      "     ", "0                                                                            SUBCASE 1"]
    out = ["1                    * * * *  D I S P L A Y   O F   T H E   E X E C U T I V E   C O N T R O L  * * * *",
           "     SOL 103", *page(1),
           "                           O U T P U T   F R O M   G R I D   P O I N T   W E I G H T   G E N E R A T O R",
           "0                                                     REFERENCE POINT =        1",
           "                                                                M O"]
    out += [f"                      *{_e(row)} *" for row in data.rigid_mass]
    out += ["                                                                 S",
            "                                           *  1.000000E+00  0.000000E+00  0.000000E+00 *"]
    half = data.count // 2
    for start, stop, n in ((0, half, 2), (half, data.count, 3)):
        out += [*page(n), "                                              R E A L   E I G E N V A L U E S",
                "   MODE    EXTRACTION      EIGENVALUE            RADIANS             CYCLES            GENERALIZED"
                "         GENERALIZED", "    NO.       ORDER                                                       "
                "                MASS              STIFFNESS"]
        for k in range(start, stop):
            w = data.omega[k]
            out.append(f"    {k + 1:5d}    {k + 1:5d}      {w * w:14.6E}      {w:14.6E}      "
                       f"{w / 2 / np.pi:14.6E}      {1.0:14.6E}      {w * w:14.6E}")
    n = 4
    for k in range(data.count):
        w = data.omega[k]
        rows = [f"             {g:5d}      G   {_e(data.shapes[i, :, k])}" for i, g in enumerate(data.grids)]
        for chunk in (rows[:11], rows[11:]):   # every mode over two pages
            out += [*page(n), f"      EIGENVALUE = {w * w:13.6E}",
                    f"          CYCLES = {w / 2 / np.pi:13.6E}         R E A L   E I G E N V E C T O R   N O . "
                    f"{k + 1:10d}", "0",
                    "      POINT ID.   TYPE          T1             T2             T3             R1             R2"
                    "             R3", *chunk]
            n += 1
    out += [*page(n), "                                     MODAL PARTICIPATION FACTORS", "",
            "   MODE   FREQUENCY        T1            T2            T3            R1            R2            R3",
            "    NO."]
    out += [f"  {k + 1:5d} {data.frequencies_hz[k]:13.6E}{_e(data.participation[k])}" for k in range(data.count)]
    out += ["", "                                     MODAL EFFECTIVE MASS", "",
            "   MODE   FREQUENCY        T1            T2            T3            R1            R2            R3"]
    out += [f"  {k + 1:5d} {data.frequencies_hz[k]:13.6E}{_e(data.participation[k] ** 2)}"
            for k in range(data.count)]
    out += ["", "                                        * * * END OF JOB * * *"]
    return "\n".join(out) + "\n"


def test_the_msc_layout_gives_the_same_modal_data(tmp_path):
    mystran = read_f06(DATA / "cantilever.f06")
    path = tmp_path / "cantilever_msc.f06"
    path.write_text(msc_f06(mystran))
    msc = read_f06(path)
    assert msc.count == mystran.count and msc.grids == mystran.grids
    assert_allclose(msc.omega, mystran.omega, rtol=1e-6)
    assert_allclose(msc.participation, mystran.participation, atol=1e-6 * np.abs(mystran.participation).max())
    assert_allclose(msc.rigid_mass, mystran.rigid_mass, atol=1e-6)
    assert_allclose(msc.shapes, mystran.shapes, atol=1e-6 * np.abs(mystran.shapes).max())

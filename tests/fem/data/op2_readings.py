"""Write pyNastran's readings of the op2 fixtures as JSON (run by hand, not by the tests).

satdyn's op2 reader (satdyn.fem.op2) is tested against these readings. pyNastran
1.4.1 needs numpy < 2 and cannot share satdyn's environment, so it runs in its own::

    python3 -m venv /tmp/pnvenv && /tmp/pnvenv/bin/pip install "numpy<2" pyNastran==1.4.1
    /tmp/pnvenv/bin/python tests/fem/data/op2_readings.py

For each ``<name>.op2`` of this folder it writes ``<name>.op2.json``: the eigenvalues
(LAMA, or the eigenvalues of the eigenvector table), the mode numbers, the grid ids
and values of the eigenvectors and constraint forces (at most ``GRIDS`` grids, the
first ones, for the bigger models) and the grid point weight generator's reference
point and matrix M0, and the MEFFMASS output matrices (MPFACS, MEFMASS, RBMASS), all as
pyNastran reads them.
"""

from __future__ import annotations

import json
from pathlib import Path

HERE = Path(__file__).resolve().parent
GRIDS = 30


def _table(result) -> dict:
    return {"modes": result.modes.tolist(), "eigenvalues": [float(e) for e in result.eigns],
            "grids": result.node_gridtype[:GRIDS, 0].tolist(),
            "values": result.data[:, :GRIDS, :].astype(float).tolist()}


def readings(path: Path) -> dict:
    # imported here: the test run collects this file, in an environment without pyNastran
    from pyNastran import __version__
    from pyNastran.op2.op2 import read_op2

    op2 = read_op2(str(path), debug=None, build_dataframe=False)
    out: dict = {"pyNastran": __version__}
    if op2.eigenvalues:
        lama = next(iter(op2.eigenvalues.values()))
        out["lama"] = {"modes": lama.mode.tolist(), "eigenvalues": lama.eigenvalues.astype(float).tolist(),
                       "generalized_mass": lama.generalized_mass.astype(float).tolist()}
    if op2.eigenvectors:
        out["eigenvectors"] = _table(next(iter(op2.eigenvectors.values())))
    if op2.spc_forces:
        out["spc_forces"] = _table(next(iter(op2.spc_forces.values())))
    matrices = {name: m.data.toarray() if hasattr(m.data, "toarray") else m.data
                for name, m in op2.matrices.items() if name in ("MPFACS", "MEFMASS", "RBMASS", "RBMASSS")}
    if matrices:
        out["matrices"] = {name: value.astype(float).tolist() for name, value in sorted(matrices.items())}
    if op2.grid_point_weight:
        gpw = next(iter(op2.grid_point_weight.values()))
        out["gpwg"] = {"reference_point": int(gpw.reference_point), "MO": gpw.MO.astype(float).tolist()}
    return out


def main() -> None:
    for path in sorted(HERE.glob("*.op2")):
        target = path.with_name(path.name + ".json")
        target.write_text(json.dumps(readings(path)) + "\n")
        print(f"wrote {target.name}")


if __name__ == "__main__":
    main()

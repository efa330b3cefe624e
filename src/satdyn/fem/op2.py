"""Read the modal data of a SOL 103 run from a NASTRAN or MYSTRAN ``.op2`` file (numpy only).

A narrow reader of the few OP2 tables a clamped appendage needs, not a general
OP2 library (pyNastran is that, but it cannot share an environment with satdyn:
docs/fe-import.md). An OP2 file is a Fortran sequential file: records framed by
their byte count, in which every table reads::

    [2] name ([n] version)? [-1] [7] header(7 words)  ([-k] [1] [0] ([n] data(n words))*)*  [-k] [1] [0] [0]

and, in a table of results, the sub-tables alternate a 146-word header (the
"table 3": approach code, table code, mode, eigenvalue, number of words per
entry, titles) and its data (the "table 4"). Tables read:

* ``LAMA``: the real eigenvalues (mode, order, eigenvalue, radians, cycles,
  generalised mass, generalised stiffness per mode);
* ``OUGV1`` (table code 7): the eigenvectors, 8 words per grid (10 x grid id +
  device code, grid type, T1..R3), one sub-table per mode whose header carries
  the eigenvalue (the eigenvalues when there is no ``LAMA``, as MYSTRAN writes);
* ``OQG1`` / ``OQGV1`` (table code 3): the single-point-constraint forces of each mode;
* ``OGPWG``: the grid point weight generator, the 6x6 rigid mass matrix M0 at
  the reference grid (header word 3) first in its 78 words.

The participation factors come from the constraint forces at P. A clamped mode
(K - omega^2 M) phi = R, R the constraint forces at the clamped grids,
premultiplied by the rigid-body modes T of the appendage at P (K T = 0), gives
``sum_g T_g^T R_g = -omega^2 T^T M phi = -omega^2 L_P`` (L_P = Phi^T M T, the
same definition as NASTRAN's MEFFMASS, SDT's flex=2): no mass matrix is needed.
T_g^T R_g is the force of grid g and its moment about P, so a model clamped at
one grid only needs none of the grids' positions.

32-bit little- or big-endian files, single precision, SORT1, real results are
read; 64-bit and double-precision files, SORT2 or complex results get a clear
:class:`~satdyn.errors.FEError`.

The MEFFMASS output matrices (``MEFFMASS(GRID=P, ALL) = YES``) are read where
present: ``MPFACS`` (the participation factors, 6 x N, double precision) then gives
L_P and the constraint forces, where also written, must give the same factors (they
do not when MEFFMASS's reference point is not P); ``MEFMASS`` is checked to be their
squares. ``RBMASS`` (NX: ``RBMASSS``) is the rigid mass free to move, the A-set's: it
lacks the mass lumped at P, so D_P still comes from the grid point weight generator,
and RBMASS is checked not to exceed it.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from ..errors import FEError
from .f06 import read_grid_positions
from .modal import ModalData, check_clamped, check_total_mass

__all__ = ["read_op2", "Op2Tables", "parse_op2", "REQUESTS"]

#: The case-control or bulk data line that makes NASTRAN or MYSTRAN write each table to the op2.
REQUESTS = {
    "OP2": "PARAM,POST,-1 in the bulk data",
    "REAL EIGENVALUES": "SOL 103 with METHOD = <EIGRL id> in the case control",
    "EIGENVECTOR": "DISPLACEMENT(PLOT) = ALL (or a SET of grids including P) in the case control",
    "SPC FORCES": "SPCFORCES(PLOT) = ALL in the case control (the participation factors at P come from them)",
    "GRID POINT WEIGHT GENERATOR": "PARAM,GRDPNT,<P> in the bulk data (P the clamped interface grid)",
    "MPFACS": "MEFFMASS(GRID=<P>, ALL) = YES in the case control",
}

#: The MEFFMASS output matrices read (MSC Nastran writes RBMASS, NX/Simcenter RBMASSS).
MATRICES = ("MPFACS", "MEFMASS", "RBMASS", "RBMASSS")

_EIGENVECTOR_CODE = 7
_SPC_FORCE_CODE = 3
_REAL_EIGENVALUES = 2  # analysis code


@dataclass
class Op2Tables:
    """The raw tables of an op2 file read by :func:`parse_op2`.

    Attributes
    ----------
    names : list of str
        Every table of the file, in order (also those not read).
    lama : ndarray (N, 7) or None
        LAMA rows: mode, extraction order, eigenvalue, radians, cycles, generalised mass and stiffness.
    eigenvectors, spc_forces : dict
        Mode number -> (eigenvalue, grid ids (G,), values (G, 6)), from OUGV1 and OQG1/OQGV1.
    gpwg_reference : int or None
        The reference grid of the grid point weight generator.
    gpwg : ndarray (6, 6) or None
        Its rigid mass matrix M0 as written (MYSTRAN writes the upper block triangle only).
    subcases : set of int
        The subcases of the eigenvector and constraint-force tables (one is read).
    matrices : dict
        Name -> ndarray: the MEFFMASS output matrices of :data:`MATRICES` present in
        the file (``MPFACS`` 6 x N, ``MEFMASS`` 6 x N, ``RBMASS`` 6 x 6).
    """

    names: list = field(default_factory=list)
    lama: np.ndarray | None = None
    eigenvectors: dict = field(default_factory=dict)
    spc_forces: dict = field(default_factory=dict)
    gpwg_reference: int | None = None
    gpwg: np.ndarray | None = None
    subcases: set = field(default_factory=set)
    matrices: dict = field(default_factory=dict)


class _Records:
    """The Fortran records of a 32-bit op2, as a stream of markers (one int) and data records."""

    def __init__(self, data: bytes, source: str):
        self.source = source
        if len(data) < 8:
            raise FEError(f"not an op2 file ({len(data)} bytes)", source=source)
        first = data[:4]
        if first == b"\x04\x00\x00\x00":
            self.order = "<"
        elif first == b"\x00\x00\x00\x04":
            self.order = ">"
        elif first in (b"\x08\x00\x00\x00", b"\x00\x00\x00\x08"):
            raise FEError("a 64-bit op2 (8-byte words) is not read; write a 32-bit one (the default of "
                          "PARAM,POST,-1; MSC Nastran: drop the OP2 64-bit setting)", source=source)
        else:
            raise FEError("not an op2 file (its first record is not a Fortran record of one word)", source=source)
        self.data = memoryview(data)
        self.pos = 0

    def at_end(self) -> bool:
        return self.pos >= len(self.data)

    def record(self) -> memoryview:
        data, pos = self.data, self.pos
        if pos + 4 > len(data):
            raise self.truncated()
        n = int(np.frombuffer(data[pos:pos + 4], dtype=self.order + "i4")[0])
        end = pos + 4 + n
        if n < 0 or end + 4 > len(data):
            raise self.truncated()
        if int(np.frombuffer(data[end:end + 4], dtype=self.order + "i4")[0]) != n:
            raise FEError(f"the Fortran record at byte {pos} is corrupt (its two lengths differ)",
                          source=self.source)
        self.pos = end + 4
        return data[pos + 4:end]

    def marker(self) -> int:
        rec = self.record()
        if len(rec) != 4:
            raise FEError(f"unexpected record of {len(rec)} bytes before byte {self.pos} (not an op2 table)",
                          source=self.source)
        return int(np.frombuffer(rec, dtype=self.order + "i4")[0])

    def truncated(self) -> FEError:
        return FEError(f"the file is truncated (a record runs past its end, {len(self.data)} bytes): the run "
                       "did not finish or the file was cut", source=self.source)


def _skip_to_end_of_header(records: _Records) -> None:
    """Skip the records that may follow a label or a table name (MSC writes a version there) up to [-1]."""
    while (count := records.marker()) > 0:
        records.record()
    if count != -1:
        raise FEError(f"unexpected marker {count} after a table name (not an op2 table)", source=records.source)


def _tables(records: _Records):
    """Yield (name, [sub-table bytes, ...]) for every table of the file."""
    if not records.at_end() and records.marker() == 3:
        # the file header of PARAM,POST,-1: date, 'NASTRAN FORT TAPE ID CODE - ', label
        records.record()
        if records.marker() != 7:
            raise FEError("not an op2 file (no 'NASTRAN FORT TAPE' header)", source=records.source)
        records.record()
        records.marker()
        records.record()
        _skip_to_end_of_header(records)
        records.marker()   # 0
    else:
        records.pos = 0
    while not records.at_end():
        count = records.marker()
        if count == 0:
            break
        if count != 2:
            raise FEError(f"a table starts with a record of {count} words, not its name (not an op2 table)",
                          source=records.source)
        name = bytes(records.record()).decode("latin-1").strip()
        _skip_to_end_of_header(records)
        records.marker()   # 7
        header = bytes(records.record())   # 7 words (a matrix's trailer: ncols, nrows, form, type, ...)
        subtables = []
        while True:
            if records.marker() >= 0:
                raise FEError(f"a sub-table does not start with its negative marker",
                              source=records.source, table=name)
            records.marker()   # 1
            records.marker()   # 0
            parts = []
            while True:
                save = records.pos
                count = records.marker()
                if count <= 0:
                    break
                parts.append(bytes(records.record()))
            if count == 0 and not parts:
                break
            subtables.append(parts)
            records.pos = save
            if count == 0:
                records.marker()
                break
        yield name, header, subtables


def _matrix(header: bytes, columns: list, order: str, source: str, name: str) -> np.ndarray:
    """A DMAP matrix table: one sub-table per column, each a list of strings ``[first row, values...]``.

    Its 7-word trailer holds (number, columns, rows, form, type, ...); type 1 is real
    single precision, 2 real double precision (complex types are refused).
    """
    words = np.frombuffer(header, dtype=order + "i4")
    ncols, nrows, kind = int(words[1]), int(words[2]), int(words[4])
    if kind not in (1, 2):
        raise FEError(f"a complex matrix (type {kind}) is not read", source=source, table=name)
    if len(columns) != ncols:
        raise FEError(f"{len(columns)} columns for the {ncols} of the matrix trailer (a corrupt file)",
                      source=source, table=name)
    value = order + ("f4" if kind == 1 else "f8")
    out = np.zeros((nrows, ncols))
    for j, strings in enumerate(columns):
        for string in strings:
            first = int(np.frombuffer(string[:4], dtype=order + "i4")[0]) - 1
            values = np.frombuffer(string[4:], dtype=value)
            if first < 0 or first + values.size > nrows:
                raise FEError(f"column {j + 1} has values past row {nrows} (a corrupt file)", source=source,
                              table=name)
            out[first:first + values.size, j] = values
    return out


def parse_op2(data: bytes, source: str = "<op2>") -> Op2Tables:
    """The LAMA, OUGV1, OQG1/OQGV1 and OGPWG tables of an op2 file's bytes (other tables are skipped).

    Raises
    ------
    FEError
        For bytes that are not a 32-bit op2, a truncated or corrupt file, and
        results this reader does not read (SORT2, complex, double precision).
    """
    records = _Records(data, source)
    out = Op2Tables()
    order = records.order
    for name, header, subtables in _tables(records):
        out.names.append(name)
        if name in MATRICES:
            out.matrices[name] = _matrix(header, subtables[1:], order, source, name)
            continue
        results = [b"".join(parts) for parts in subtables[1:]]   # the first sub-table repeats the name
        headers, bodies = results[0::2], results[1::2]
        if name.startswith("LAMA"):
            rows = [np.frombuffer(b, dtype=order + "i4").reshape(-1, 7) for b in bodies if b]
            if rows and name == "LAMA":
                ints = np.concatenate(rows)
                floats = ints.view(order + "f4")
                out.lama = np.column_stack([ints[:, :2].astype(float), floats[:, 2:].astype(float)])
        elif name.startswith(("OUG", "OQG")):
            for head, body in zip(headers, bodies):
                words = np.frombuffer(head, dtype=order + "i4")
                analysis, table_code, num_wide = words[0] // 10, words[1], words[9]
                target = {_EIGENVECTOR_CODE: out.eigenvectors, _SPC_FORCE_CODE: out.spc_forces}.get(table_code % 1000)
                if target is None or analysis != _REAL_EIGENVALUES:
                    continue
                if table_code >= 1000 or num_wide != 8 or words[8] != 1:
                    raise FEError(f"results of num_wide {num_wide}, format {words[8]}, table "
                                  f"code {table_code} are not read; write real SORT1 results in single "
                                  "precision", source=source, table=name)
                mode = int(words[4])
                out.subcases.add(int(words[3]))
                if len(out.subcases) > 1:
                    raise FEError(f"results of several subcases ({', '.join(map(str, sorted(out.subcases)))}"
                                  "); give the op2 of one normal-modes subcase", source=source, table=name)
                eigenvalue = float(words[5:6].view(order + "f4")[0])
                entries = np.frombuffer(body, dtype=order + "i4").reshape(-1, 8)
                values = entries[:, 2:].view(order + "f4").astype(float)
                if mode in target:   # the same mode in several records: their grids follow each other
                    _, ids0, values0 = target[mode]
                    target[mode] = (eigenvalue, np.concatenate([ids0, entries[:, 0] // 10]),
                                    np.vstack([values0, values]))
                else:
                    target[mode] = (eigenvalue, entries[:, 0] // 10, values)
        elif name == "OGPWG" and len(headers) and len(bodies):
            words = np.frombuffer(headers[0], dtype=order + "i4")
            out.gpwg_reference = int(words[2])
            floats = np.frombuffer(bodies[0], dtype=order + "f4")
            if floats.size != 78:
                raise FEError(f"{floats.size} words, not 78 (a double-precision op2 is not read)",
                              source=source, table="GRID POINT WEIGHT GENERATOR")
            out.gpwg = floats[:36].astype(float).reshape(6, 6)
    return out


def read_op2(path: str | Path, *, bdf: str | Path | None = None) -> ModalData:
    """Modal data at the interface P from the ``.op2`` of a SOL 103 run clamped at P.

    Parameters
    ----------
    path : str or Path
        The op2 file (MSC Nastran, NX/Simcenter Nastran or MYSTRAN, ``PARAM,POST,-1``),
        with the eigenvectors (``DISPLACEMENT(PLOT) = ALL``), the constraint forces
        (``SPCFORCES(PLOT) = ALL``) or NASTRAN's participation factors
        (``MEFFMASS(GRID=P, ALL) = YES``), and the grid point weight generator (``PARAM,GRDPNT,P``).
    bdf : str or Path, optional
        The input deck, read for the positions of the grids (GRID cards in the basic
        system): needed for the mode shapes' positions, and for the participation
        factors when the model is clamped at other grids than P as well.

    Returns
    -------
    ModalData
        All the modes of the file, in the basic coordinate system of the FE model,
        with L_P from MPFACS where written (double precision), else from the
        constraint forces (single precision: about 7 digits).

    Raises
    ------
    FEError
        For a file that cannot be read, is truncated, is not an op2, lacks a table (the
        message names the case-control line that writes it), or is not clamped at P.
    """
    path = Path(path)
    source = str(path)
    try:
        data = path.read_bytes()
    except OSError as err:
        raise FEError(f"cannot read the file ({err.strerror or err})", source=path) from err
    t = parse_op2(data, source)

    def missing(table: str, why: str = "") -> FEError:
        return FEError(f"no {table} table{why}; request it with {REQUESTS[table]}", source=source, table=table)

    if t.lama is not None and len(t.lama):
        modes = t.lama[:, 0].astype(int).tolist()
        eigenvalues = t.lama[:, 2]
        if not np.allclose(t.lama[:, 5], 1.0, rtol=1e-4):
            raise FEError("the modes are not mass-normalised (GENERALIZED MASS is not 1); use NORM = MASS "
                          "on the EIGRL card", source=source, table="REAL EIGENVALUES")
    elif t.eigenvectors:
        modes = sorted(t.eigenvectors)
        eigenvalues = np.array([t.eigenvectors[m][0] for m in modes])
    else:
        raise missing("REAL EIGENVALUES", " (no LAMA nor eigenvectors: not the op2 of a SOL 103 run)")
    if modes != list(range(1, len(modes) + 1)):
        raise FEError(f"modes are missing from the table (got modes {modes[:5]}...)", source=source,
                      table="REAL EIGENVALUES")
    eigenvalues = np.asarray(eigenvalues, dtype=float)
    omega = np.sqrt(np.abs(eigenvalues)) * np.sign(eigenvalues)
    check_clamped(omega / (2 * np.pi), source)
    rbmass = t.matrices.get("RBMASS", t.matrices.get("RBMASSS"))
    if t.gpwg is None:
        raise missing("GRID POINT WEIGHT GENERATOR", "" if rbmass is None else
                      " (the file's RBMASS matrix is the mass free to move, without the mass lumped at P, "
                      "so it cannot stand for D_P)")
    rigid = np.triu(t.gpwg) + np.triu(t.gpwg, 1).T
    if rbmass is not None and np.any(np.diag(rbmass) > np.diag(rigid) * (1 + 1e-5) + 1e-12 * rigid[0, 0]):
        raise FEError("the MEFFMASS rigid mass (RBMASS) exceeds the grid point weight generator's: another "
                      "reference point or mismatched units (PARAM,WTMASS)", source=source, table="RBMASS")
    reference = t.gpwg_reference
    coords = read_grid_positions(bdf) if bdf is not None else None
    if coords is not None and reference not in coords:
        raise FEError(f"the reference grid {reference} is not in the deck", source=str(bdf))

    lp = _participation(t, modes, omega, reference, coords, source)
    check_total_mass(lp, rigid, source)

    grids: tuple = ()
    shapes = None
    positions = np.zeros((0, 3))
    if t.eigenvectors:
        if sorted(t.eigenvectors) != modes:
            raise FEError(f"eigenvectors of {len(t.eigenvectors)} modes for {len(modes)} eigenvalues",
                          source=source, table="EIGENVECTOR")
        ids0 = t.eigenvectors[1][1]
        order = np.argsort(ids0, kind="stable")
        grids = tuple(ids0[order].tolist())
        shapes = np.empty((len(grids), 6, len(modes)))
        for k, m in enumerate(modes):
            _, ids, values = t.eigenvectors[m]
            if not np.array_equal(ids, ids0):
                raise FEError(f"mode {m} has eigenvectors at other grids than mode 1", source=source,
                              table="EIGENVECTOR")
            shapes[:, :, k] = values[order]
        if reference in grids and np.abs(shapes[grids.index(reference)]).max() > 1e-6 * np.abs(shapes).max():
            raise FEError(f"the model is not clamped at the reference grid {reference}: its eigenvectors are "
                          "not zero (constrain it with SPC1 123456)", source=source, table="EIGENVECTOR")
        if coords is not None:
            absent = [g for g in grids if g not in coords]
            if absent:
                raise FEError(f"grids {absent[:5]} of the op2 are not in the deck", source=str(bdf))
            positions = np.array([coords[g] - coords[reference] for g in grids])
        else:
            positions = np.full((len(grids), 3), np.nan)
    return ModalData(omega=omega, participation=lp, rigid_mass=rigid, grids=grids, positions=positions,
                     shapes=shapes, source=source)


def _participation(t: Op2Tables, modes: list, omega: np.ndarray, reference, coords, source) -> np.ndarray:
    """L_P (N, 6): NASTRAN's MPFACS where written, else (and also, as a check) from the constraint forces."""
    forces = None
    if t.spc_forces:
        if sorted(t.spc_forces) != modes:
            raise FEError(f"constraint forces of {len(t.spc_forces)} modes for {len(modes)} eigenvalues",
                          source=source, table="SPC FORCES")
        forces = np.empty((len(modes), 6))
        for k, m in enumerate(modes):
            _, ids, values = t.spc_forces[m]
            forces[k] = -_wrench_at_p(ids, values, reference, coords, source) / omega[k] ** 2
    mpfacs = t.matrices.get("MPFACS")
    if mpfacs is None:
        if forces is None:
            raise FEError(f"no SPC FORCES table; request it with {REQUESTS['SPC FORCES']}, or the participation "
                          f"factors with {REQUESTS['MPFACS']}", source=source, table="SPC FORCES")
        return forces
    if mpfacs.shape != (6, len(modes)):
        raise FEError(f"a {mpfacs.shape[0]} x {mpfacs.shape[1]} matrix for 6 x {len(modes)} (6 directions, one "
                      "column per mode)", source=source, table="MPFACS")
    lp = mpfacs.T.copy()
    scale = max(np.abs(lp).max(axis=0).max(), 1e-300)
    if forces is not None and np.abs(forces - lp).max() > 1e-4 * scale:
        raise FEError("the participation factors (MPFACS) are not those of the constraint forces at the "
                      f"reference grid {reference}: the MEFFMASS reference point is another one; use "
                      f"MEFFMASS(GRID={reference}, ALL) = YES", source=source, table="MPFACS")
    effective = t.matrices.get("MEFMASS")
    if effective is not None and (effective.shape != mpfacs.shape or
                                  np.abs(effective - mpfacs**2).max() > 1e-4 * max(np.abs(effective).max(), 1e-300)):
        raise FEError("the effective masses (MEFMASS) are not the squares of the participation factors "
                      "(MPFACS)", source=source, table="MEFMASS")
    return lp


def _wrench_at_p(ids, forces, reference, coords, source) -> np.ndarray:
    """sum_g T_g^T R_g: the constraint forces of one mode and their moment about P (6,)."""
    loaded = np.flatnonzero(np.abs(forces).max(axis=1) > 1e-9 * max(np.abs(forces).max(), 1e-300))
    if reference not in ids:
        raise FEError(f"no constraint force at the reference grid {reference}: is it the clamped interface P?",
                      source=source, table="SPC FORCES")
    others = [int(ids[i]) for i in loaded if ids[i] != reference]
    if not others:
        return forces[list(ids).index(reference)].copy()
    if coords is None:
        raise FEError(f"the model is constrained at grids other than P ({others[:3]}...): give its deck (bdf) "
                      "for their positions", source=source, table="SPC FORCES")
    total = np.zeros(6)
    for i in loaded:
        g = int(ids[i])
        if g not in coords:
            raise FEError(f"grid {g} of the constraint forces is not in the deck", source=source, table="SPC FORCES")
        r = coords[g] - coords[reference]
        f = forces[i]
        total[:3] += f[:3]
        total[3:] += f[3:] + np.cross(r, f[:3])
    return total

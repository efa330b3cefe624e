"""Reader of the data files of the MATLAB Satellite Dynamics Toolbox (SDT).

An SDT data file is a MATLAB script that defines ``MB`` (the hub, Table 3.1 of the
SDT user guide), ``nappend`` and the cells ``SA{1..nappend}`` (the appendages,
Table 3.2).  The script is run by the safe interpreter of :mod:`.mlang`; its
workspace is then converted into the description dict of
``docs/description-format.md``.  This module reports what prevents building the
dict (a missing field, a value of the wrong type or shape, an unknown field, a
missing sub-file); the physics (positive masses, definite inertias, rotation
matrices) is checked by the description layer, which can point into the data
file through :attr:`SdtFile.locations`.

Conventions of Table 3.2 applied here:

- ``SA{i}.pivot`` (default 0): 1 makes a revolute joint about ``SA{i}.pivotdir``
  (default ``[0;0;1]``) tilted by ``SA{i}.angle`` degrees (default 0);
- ``SA{i}.filename``: the appendage is the assembly described by that data file
  (beside the file naming it, ``.m`` added); fields ``cg`` to ``z`` are disregarded;
- ``SA{i}.omega`` present: a spinning top, ``Izz`` its spin inertia, ``Ixx`` its
  radial inertia, ``flex`` must be 0;
- ``SA{i}.flex`` (default 0): 1 gives ``L`` at the centre of mass, 2 at ``P``;
- ``SA{i}.z`` is one damping ratio per mode, or one for all the modes;
- ``Ixy``, ``Ixz``, ``Iyz`` default to 0;
- an uncertain parameter (``ureal``, section 3.9) may stand for any number but those
  of the rotations ``TM`` and ``pivotdir``: the description holds, in place of the
  number, its inline uncertain form (``{"name": "MB_m", "nominal": 100.0,
  "percentage": 10.0}``, see :func:`.mlang.uncertain.to_description`).

Global variables (``global angles``) are shared by the file and its sub-files and
may be given by the caller (``read_sdt_file(path, globals={"angles": [10, 20, -5,
-25]})``); a sub-file runs once per distinct set of global values it starts with.
What the files print (``disp``, ``fprintf``, ``warning``) is returned in
:attr:`SdtFile.messages`, in the order MATLAB would print it (a sub-file used
several times prints each time).
"""

from __future__ import annotations

import difflib
import re
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Iterable

import numpy as np

from ..description.files import resolve_subfile, subfile_root as _subfile_root
from ..errors import DescriptionError, MFileError, Problem, SubfileError
from .mlang import Budget, Limits, Position, Workspace, read_source, run_source
from .mlang.globals import Globals
from .mlang.printing import Output
from .mlang.values import Cell, Struct, Value
from .sdt_fields import _REQUIRED, Location, _Fields, _Scope, _Shown, _shown

__all__ = ["Location", "SdtFile", "read_sdt_file", "read_sdt_source", "DEFAULT_IGNORED_FIELDS"]

MB_FIELDS = ("Name", "cg", "m", "Ixx", "Iyy", "Izz", "Ixy", "Ixz", "Iyz")
SA_FIELDS = ("Name", "P", "TM", "pivot", "pivotdir", "angle", "filename", "cg", "omega", "m",
             "Ixx", "Iyy", "Izz", "Ixy", "Ixz", "Iyz", "flex", "L", "wi", "z")
#: Working fields accepted and ignored: the SDT guide's own tutorial (section 3.2.2)
#: keeps the inertia at a reference point in ``MB.IO`` and the Huygens result in ``MB.I``.
DEFAULT_IGNORED_FIELDS = ("I", "IO")
_FILE_NAME = re.compile(r"[A-Za-z][A-Za-z0-9_]*(\.m)?\Z")


@dataclass(frozen=True)
class SdtFile:
    """The result of reading an SDT data file.

    Attributes
    ----------
    data:
        The spacecraft description, a plain dict (``docs/description-format.md``).
    locations:
        Description field path (e.g. ``("appendages", 1, "body", "mass")``, list
        indices 0-based) to the :class:`Location` that set it.  Fields that took
        their default have no entry: use :meth:`location`, which falls back to
        the nearest enclosing path.
    source:
        The file read.
    messages:
        The lines the files printed (``disp``, ``fprintf``, ``warning``), in order.
    """

    data: dict
    locations: dict = field(default_factory=dict)
    source: str = "<string>"
    messages: list = field(default_factory=list)

    def location(self, path: Iterable) -> Location | None:
        """The location of ``path`` or of its nearest recorded ancestor.

        Examples
        --------
        >>> sdt = read_sdt_source("MB.Name='Hub'; MB.cg=[0;0;0]; MB.m=10;\\n"
        ...                       "MB.Ixx=1; MB.Iyy=1; MB.Izz=1; nappend=0;", "sat.m")
        >>> str(sdt.location(("hub", "inertia", "xy")))
        'sat.m:2:1: MB.I**'
        """
        path = tuple(path)
        for n in range(len(path), 0, -1):
            found = self.locations.get(path[:n])
            if found is not None:
                return found
        return None


class _Reader:
    def __init__(self, limits: Limits, ignored: Iterable[str], globals: Any = None,
                 root: Path | None = None):
        self.limits = limits
        self.root = root  # the folder tree sub-files may come from
        self.budget = Budget(limits)
        self.ignored = frozenset(ignored)
        try:
            self.globals = globals if isinstance(globals, Globals) else Globals(globals)
        except ValueError as err:
            raise MFileError(str(err), None, None, None, "global") from None
        self.output = Output(limits.max_output)
        # (file, global values at its start) -> (workspace, global values after, printed text)
        self.cache: dict[tuple, tuple[Workspace, dict, str]] = {}
        self.problems: list[Problem] = []
        self.locations: dict[tuple, Location] = {}
        self.bodies = 0

    def problem(self, scope: _Scope, path: str, message: str, value: Any = None,
                pos: Position | None = None) -> None:
        self.problems.append(Problem(path, message, value, scope.source,
                                     pos.line if pos else None, pos.column if pos else None))

    def spacecraft(self, scope: _Scope, desc: tuple) -> tuple[dict | None, list]:
        """The hub and appendages of one data file."""
        variables = scope.workspace.variables
        mb = variables.get("MB")
        hub = None
        if mb is None:
            self.problem(scope, "MB", "is required: a data file defines MB, nappend and SA")
        elif not isinstance(mb, Struct):
            self.problem(scope, "MB", "must be a struct", _shown(mb),
                         scope.workspace.position(("MB",)))
        else:
            hub = self.hub(_Fields(self, scope, mb, ("MB",), "MB", desc + ("hub",)))
        return hub, self.appendages(scope, desc + ("appendages",))

    def hub(self, f: _Fields) -> dict | None:
        f.check_unknown(MB_FIELDS)
        f.locate((), None)
        hub = {"name": f.text("Name", ("name",)), "mass": f.number("m", ("mass",)),
               "cg": f.vector("cg", ("cg",)), "inertia": f.inertia(("inertia",))}
        return None if any(v is None for v in hub.values()) else hub

    def appendages(self, scope: _Scope, desc: tuple) -> list:
        ws = scope.workspace
        count = ws.variables.get("nappend")
        n = None
        if count is None:
            self.problem(scope, "nappend", "is required: a data file defines MB, nappend and SA")
        elif isinstance(count, np.ndarray) and count.size == 1 and float(count.flat[0]) >= 0 \
                and float(count.flat[0]).is_integer():
            n = int(count.flat[0])
        else:
            self.problem(scope, "nappend", "must be a non-negative integer", _shown(count),
                         ws.position(("nappend",)))
        sa = ws.variables.get("SA")
        cells: list[Value] = []
        if sa is None:
            if n:
                self.problem(scope, "SA", f"is required: nappend is {n}", None,
                             ws.position(("nappend",)))
        elif isinstance(sa, Cell) and (sa.items.size == 0 or min(sa.items.shape) == 1):
            cells = sa.elements()
        else:
            self.problem(scope, "SA", "must be a vector of cells SA{1}, SA{2}, ...", _shown(sa),
                         ws.first_position(("SA",)))
        if n is not None and isinstance(sa, Cell) and n != len(cells):
            self.problem(scope, "nappend",
                         f"must equal the number of appendages defined in SA ({len(cells)})",
                         n, ws.position(("nappend",)))
        self.bodies += len(cells)
        if self.bodies > self.limits.max_bodies:
            pos = ws.first_position(("SA",))
            raise MFileError(f"too many appendages in the tree of sub-files (limit "
                             f"{self.limits.max_bodies})", scope.source,
                             pos.line if pos else None, pos.column if pos else None, "body limit")
        return [self.appendage(scope, v, k, desc + (k - 1,)) for k, v in enumerate(cells, 1)]

    def appendage(self, scope: _Scope, value: Value, k: int, desc: tuple) -> dict | None:
        sdt = f"SA{{{k}}}"
        ws = scope.workspace
        if not isinstance(value, Struct):
            pos = ws.first_position(("SA", k)) or ws.first_position(("SA",))
            if isinstance(value, np.ndarray) and value.size == 0:
                self.problem(scope, sdt, "is not defined (SA has a gap)", None, pos)
            else:
                self.problem(scope, sdt, "must be a struct", _shown(value), pos)
            return None
        f = _Fields(self, scope, value, ("SA", k), sdt, desc)
        f.check_unknown(SA_FIELDS)
        f.locate((), None)
        from_file = f.has("filename")
        name = f.text("Name", ("name",), None if from_file else _REQUIRED)
        anchor = f.vector("P", ("anchor",))
        orientation = f.matrix("TM", ("orientation",), 3, 3, rotation="an orientation")
        joint = self.joint(f)
        if from_file:
            body, hub_name = self.assembly(f, desc + ("body",))
            if name is None and not f.has("Name"):
                name = hub_name
                where = self.locations.get(desc + ("body", "hub", "name"))
                if where is not None:
                    self.locations[desc + ("name",)] = where
        elif f.has("omega"):
            body = self.spinner(f)
        else:
            body = self.body(f)
        result = {"name": name, "anchor": anchor, "orientation": orientation, "joint": joint,
                  "body": body}
        return None if any(v is None for v in result.values()) else result

    def joint(self, f: _Fields) -> dict | None:
        pivot = f.flag("pivot", ("joint", "type"), (0, 1))
        if pivot is None:
            return None
        f.locate(("joint",), "pivot" if f.has("pivot") else None)
        if pivot == 0:
            return {"type": "clamped"}
        axis = f.vector("pivotdir", ("joint", "axis"), default=[0.0, 0.0, 1.0],
                        rotation="a joint axis")
        angle = f.number("angle", ("joint", "angle"), default=0.0)
        if axis is None or angle is None:
            return None
        return {"type": "revolute", "axis": axis, "angle": angle}

    def body(self, f: _Fields) -> dict | None:
        f.locate(("body",), None)
        mass = f.number("m", ("body", "mass"))
        cg = f.vector("cg", ("body", "cg"))
        inertia = f.inertia(("body", "inertia"))
        flex = f.flag("flex", ("body", "type"), (0, 1, 2))
        if flex in (1, 2):
            modes = self.modes(f, flex)
            if None in (mass, cg, inertia, modes):
                return None
            return {"type": "flexible", "mass": mass, "cg": cg, "inertia": inertia,
                    "modes": modes}
        if None in (mass, cg, inertia, flex):
            return None
        return {"type": "rigid", "mass": mass, "cg": cg, "inertia": inertia}

    def modes(self, f: _Fields, flex: int) -> dict | None:
        f.locate(("body", "modes"), "L")
        f.locate(("body", "modes", "reference"), "flex")
        participation = f.matrix("L", ("body", "modes", "participation"), None, 6)
        frequencies = f.vector("wi", ("body", "modes", "frequencies"), None)
        damping = f.vector("z", ("body", "modes", "damping"), None)
        if participation is None:
            return None
        count = len(participation)
        if damping is not None and len(damping) == 1:
            damping = damping * count  # one ratio for all the modes, as MATLAB's .* would spread it
        for name, values in (("wi", frequencies), ("z", damping)):
            if values is not None and len(values) != count:
                f.problem(name, f"must have {count} values, one per row (mode) of {f.sdt}.L",
                          _Shown(f"{len(values)} value{'s' if len(values) != 1 else ''}"))
                return None
        if frequencies is None or damping is None:
            return None
        return {"participation": participation, "reference": "cg" if flex == 1 else "anchor",
                "frequencies": frequencies, "damping": damping}

    def spinner(self, f: _Fields) -> dict | None:
        f.locate(("body",), "omega")
        flex = f.fields.get("flex")
        if flex is not None and not (isinstance(flex, np.ndarray) and flex.size == 1
                                     and float(flex.flat[0]) == 0):
            f.problem("flex", "must be 0 for a spinning top (omega is given)", _shown(flex))
        body = {"type": "spinner", "mass": f.number("m", ("body", "mass")),
                "cg": f.vector("cg", ("body", "cg")),
                "spin_rate": f.number("omega", ("body", "spin_rate")),
                "spin_inertia": f.number("Izz", ("body", "spin_inertia")),
                "radial_inertia": f.number("Ixx", ("body", "radial_inertia"))}
        return None if any(v is None for v in body.values()) else body

    def assembly(self, f: _Fields, desc: tuple) -> tuple[dict | None, str | None]:
        scope = f.scope
        name = f.text("filename", ("body",))
        if name is None:
            return None, None
        if not _FILE_NAME.match(name):
            f.problem("filename", "must be the name of a data file (letters, digits and _, "
                      "optionally with .m) in the directory of " + scope.names[-1], name)
            return None, None
        if scope.base_dir is None:
            f.problem("filename", f"cannot be resolved: {scope.source} has no directory "
                      "(give base_dir)", name)
            return None, None
        path = _find(scope.base_dir, name if name.endswith(".m") else name + ".m")
        chain_text = " -> ".join(scope.names)
        if path is None:
            f.problem("filename", f"data file not found in {scope.base_dir} "
                      f"(files: {chain_text} -> {name})", name)
            return None, None
        try:
            resolve_subfile(path.name, scope.base_dir, self.root or _subfile_root(scope.base_dir))
        except SubfileError as err:
            f.problem("filename", str(err), name)
            return None, None
        resolved = path.resolve()
        if resolved in scope.chain:
            f.problem("filename", f"data files form a cycle: {chain_text} -> {path.name}", name)
            return None, None
        pos = f.position("filename")
        if len(scope.chain) >= self.limits.max_file_depth:
            raise MFileError(f"sub-files nested more than {self.limits.max_file_depth} levels "
                             f"deep: {chain_text} -> {path.name}", scope.source, pos.line,
                             pos.column, "file depth limit")
        try:
            ws = self.load(path)
        except MFileError as err:
            raise MFileError(f"{err.message} (in the data file named by {f.sdt}.filename at "
                             f"{scope.source}:{pos.line}:{pos.column})", err.source, err.line,
                             err.column, err.construct) from err
        sub = _Scope(ws, str(path), path.parent, scope.chain + (resolved,),
                     scope.names + (path.name,))
        hub, appendages = self.spacecraft(sub, desc)
        if hub is None:
            return None, None
        return {"type": "assembly", "hub": hub, "appendages": appendages}, hub["name"]

    def run(self, text: str, source: str) -> Workspace:
        """Run the top file."""
        return run_source(text, source, self.limits, self.budget, globals=self.globals,
                          output=self.output)

    def load(self, path: Path) -> Workspace:
        # A sub-file used several times with the same global values runs once; what it
        # did to the globals and what it printed are replayed on the next uses.
        key = (path.resolve(), self.globals.key())
        cached = self.cache.get(key)
        if cached is None:
            text = read_source(path, self.limits)
            start = len(self.output.parts)
            ws = run_source(text, str(path), self.limits, self.budget, globals=self.globals,
                            output=self.output)
            cached = (ws, self.globals.snapshot(), "".join(self.output.parts[start:]))
            self.cache[key] = cached
        else:
            self.globals.restore(cached[1])
            if cached[2]:
                try:
                    self.output.write(cached[2])
                except Exception as err:  # the output limit
                    raise MFileError(str(err), str(path), None, None, "output limit") from None
        return cached[0]

    def finish(self, scope: _Scope, name: str | None) -> SdtFile:
        hub, appendages = self.spacecraft(scope, ())
        if self.problems:
            # A sub-file used several times reports its problems once.
            unique = list({str(p): p for p in self.problems}.values())
            raise DescriptionError(unique, scope.source)
        unknown = self.globals.undeclared()
        if unknown:
            declared = ", ".join(sorted(self.globals.declared)) or "none"
            names = ", ".join(f"'{n}'" for n in unknown)
            hint = ""
            close = difflib.get_close_matches(unknown[0], list(self.globals.declared), n=1)
            if close:
                hint = f"; did you mean '{close[0]}'?"
            raise MFileError(
                f"global variable{'s' if len(unknown) > 1 else ''} {names} given by the caller "
                f"{'are' if len(unknown) > 1 else 'is'} declared by no data file (the files "
                f"declare: {declared}){hint}", scope.source, None, None, "global")
        data = {"name": name, "hub": hub, "appendages": appendages}
        return SdtFile(data, dict(self.locations), scope.source, self.output.lines())


def _find(directory: Path, file_name: str) -> Path | None:
    """``directory/file_name``, or the one file whose name matches it ignoring case
    (MATLAB on Windows does not mind case)."""
    exact = directory / file_name
    if exact.is_file():
        return exact
    try:
        matches = [p for _, p in zip(range(10_000), directory.iterdir())
                   if p.name.lower() == file_name.lower() and p.is_file()]
    except OSError:
        return None
    return matches[0] if len(matches) == 1 else None


def read_sdt_source(text: str, name: str = "<string>", base_dir: str | Path | None = None, *,
                    globals: dict | None = None, limits: Limits | None = None,
                    ignored_fields: Iterable[str] = DEFAULT_IGNORED_FIELDS,
                    subfile_root: str | Path | None = None) -> SdtFile:
    """Read an SDT data file given as text.

    Parameters
    ----------
    text:
        The MATLAB script.
    name:
        File name used in messages and locations; its stem names the spacecraft
        (no name for ``"<...>"``).
    base_dir:
        Directory in which sub-files (``SA{i}.filename``) are looked for; without
        it, sub-files cannot be used. They must lie in its folder tree (symbolic
        links followed), or in that of ``subfile_root``.
    globals:
        Values of the global variables the files declare (see :func:`read_sdt_file`).
    limits:
        Resource limits of the interpreter (defaults when omitted).
    ignored_fields:
        Fields of ``MB``/``SA{i}`` accepted and ignored (working fields).
    subfile_root:
        A wider folder tree sub-files may come from (see :mod:`satdyn.description.files`).

    Returns
    -------
    SdtFile
        The description dict and where each of its values was set.

    Raises
    ------
    satdyn.errors.MFileError
        When the script cannot be run (syntax outside the subset, runtime error, limit).
    satdyn.errors.DescriptionError
        With every problem that prevents building the description.

    Examples
    --------
    >>> sdt = read_sdt_source('''
    ... MB.Name = 'Hub'; MB.cg = [0;0;0]; MB.m = 100;
    ... MB.Ixx = 10; MB.Iyy = 10; MB.Izz = 10;
    ... nappend = 1;
    ... SA{1}.Name = 'Wheel'; SA{1}.P = [0;0;1]; SA{1}.TM = eye(3);
    ... SA{1}.cg = [0;0;0]; SA{1}.m = 2; SA{1}.omega = 100; SA{1}.Ixx = 0.01; SA{1}.Izz = 0.02;
    ... ''', "sat.m")
    >>> sdt.data["appendages"][0]["body"]["type"]
    'spinner'
    >>> str(sdt.locations[("appendages", 0, "body", "mass")])
    'sat.m:6:21: SA{1}.m'
    """
    limits = limits or Limits()
    base = None if base_dir is None else Path(base_dir)
    root = None if base is None else _subfile_root(base, subfile_root)
    reader = _Reader(limits, ignored_fields, globals, root)
    workspace = reader.run(text, name)
    own = (base / name).resolve() if base is not None and not name.startswith("<") else name
    scope = _Scope(workspace, name, base, (own,), (Path(name).name,))
    return reader.finish(scope, None if name.startswith("<") else Path(name).stem)


def read_sdt_file(path: str | Path, *, globals: dict | None = None, limits: Limits | None = None,
                  ignored_fields: Iterable[str] = DEFAULT_IGNORED_FIELDS,
                  subfile_root: str | Path | None = None) -> SdtFile:
    """Read an SDT data file (``.m``) and its sub-files into a description dict.

    Parameters
    ----------
    path:
        The data file.  Sub-files are looked for in its directory, and must lie in
        its folder tree (symbolic links followed) or in that of ``subfile_root``.
    globals:
        Values of the global variables the files declare with ``global``, by name:
        numbers, strings, lists (a flat list is a row vector, nested lists are rows
        of a matrix) or numpy arrays.  A global the caller does not give starts as
        ``[]``, so that ``if isempty(angles), angles = [0;0;0;0]; end`` sets a
        default.  Giving a global that no file declares is an error.
    limits:
        Resource limits of the interpreter, shared by all the files read.
    ignored_fields:
        Fields of ``MB``/``SA{i}`` accepted and ignored (working fields).
    subfile_root:
        A wider folder tree sub-files may come from (see :mod:`satdyn.description.files`).

    Returns
    -------
    SdtFile
        The description dict (the spacecraft is named after the file), where
        each of its values was set, and what the files printed.

    Raises
    ------
    satdyn.errors.MFileError
        When a file cannot be read or run, or a global given is declared by no file.
    satdyn.errors.DescriptionError
        With every problem that prevents building the description.

    Examples
    --------
    >>> import pathlib, tempfile
    >>> folder = pathlib.Path(tempfile.mkdtemp())
    >>> _ = (folder / "Sat.m").write_text(
    ...     "MB.Name='Hub'; MB.cg=[0;0;0]; MB.m=-5; MB.Ixx=1; MB.Iyy=1; MB.Izz=1;\\n"
    ...     "nappend = 0;\\n")
    >>> sdt = read_sdt_file(folder / "Sat.m")
    >>> sdt.data["name"], sdt.data["hub"]["mass"]
    ('Sat', -5.0)
    >>> sdt.locations[("hub", "mass")].sdt_name
    'MB.m'
    """
    limits = limits or Limits()
    path = Path(path)
    reader = _Reader(limits, ignored_fields, globals, _subfile_root(path, subfile_root))
    workspace = reader.load(path)
    scope = _Scope(workspace, str(path), path.parent, (path.resolve(),), (path.name,))
    return reader.finish(scope, path.stem)

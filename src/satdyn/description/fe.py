"""Flexible bodies of a description from modal data (FE results or built-in models).

``flexible_body(modal_data, damping=...)`` turns a :class:`satdyn.fem.ModalData`
into a :class:`~satdyn.description.FlexibleBody`: the rigid mass properties
come from D_P (the grid point weight generator of an FE run), the participation
factors are L_P at the anchor (SDT's ``flex=2``).

In a description, two bodies are expanded into flexible bodies before
validation (:func:`expand_fe_body`)::

    body: {type: flexible, modes: {file: wing.f06, count: 10, damping: 0.005}}
    body: {type: beam, length: 5, mass_per_length: 2, EIy: 800, ..., modes: 6}
    body: {type: plate, length: 1, width: 0.5, thickness: 0.002, E: 70e9, nu: 0.3, rho: 2700, modes: 4}
"""

from __future__ import annotations

import difflib
from pathlib import Path
from typing import Annotated, Any, Callable, Literal, Mapping, Sequence, Union

import numpy as np
from pydantic import BaseModel, ConfigDict, Field, TypeAdapter, ValidationError

from ..errors import FEError
from ..fem.modal import ModalData, SelectionError
from .schema import FlexibleBody, Inertia, Modes

__all__ = ["flexible_body", "port_data", "damping_ratios", "expand_fe_body", "is_fe_body", "ModeSelection",
           "BeamSpec", "PlateSpec", "FlexibleFromFile", "PortSpec"]


def damping_ratios(damping: float | Sequence[float], count: int, source: str | None = None) -> list[float]:
    """One damping ratio per mode from a single ratio or a list (one per mode kept)."""
    values = np.atleast_1d(np.asarray(damping, dtype=float))
    if values.size == 1:
        values = np.full(count, float(values[0]))
    if values.size != count:
        raise SelectionError("damping", f"{values.size} ratios given for {count} modes kept (give one ratio "
                                        "for all, or one per mode kept)")
    if not np.all(np.isfinite(values)) or np.any(values < 0):
        raise SelectionError("damping", f"must be >= 0; got {values.tolist()}")
    return values.tolist()


def flexible_body(modal: ModalData, damping: float | Sequence[float] = 0.0, *,
                  ports: Mapping[str, int] | None = None, flexibility: Mapping[str, Any] | None = None,
                  appendages: Sequence = ()) -> FlexibleBody:
    """The flexible body of a description from modal data clamped at its anchor P.

    Parameters
    ----------
    modal : ModalData
        The modes kept (select them first with :meth:`ModalData.select`).
    damping : float or sequence of float
        Damping ratio of every mode, or one per mode.
    ports : mapping of str to int, optional
        Ports of the body (points C where appendages are attached or outputs
        read), by name: the grid whose position (from P) and mode shapes
        (:meth:`ModalData.shapes_at`) the port takes. The positions must be
        known (``read_f06(..., bdf=...)``; built-in beam: ``points=``).
    flexibility : mapping of str to 6x6, optional
        The static flexibility of the body clamped at P, at some of the ports
        (m/N, rad/(N m)), so that their statics are exact with the modes kept;
        ``modal.flexibility_at(grid)`` gives it for a built-in beam.
    appendages : sequence of Appendage or dict
        Appendages attached at the ports (each names its ``port``).

    Returns
    -------
    FlexibleBody
        Mass, centre of mass (from P) and inertia (at the centre of mass) from
        D_P; participation factors L_P at the anchor.

    Raises
    ------
    FEError
        When the model is not clamped at P or its residual mass is not positive
        definite (see :meth:`ModalData.check`).

    Examples
    --------
    >>> from satdyn.fem import beam_modal_data
    >>> body = flexible_body(beam_modal_data(2.0, mass_per_length=1.0, EA=1e7, EIy=100.0, EIz=100.0, GJ=50.0,
    ...                                      polar_inertia_per_length=1e-3, count=4), damping=0.005)
    >>> round(body.mass, 6), body.modes.count
    (2.0, 4)
    """
    data = flexible_body_data(modal, damping)
    flexibility = dict(flexibility or {})
    unknown = sorted(set(flexibility) - set(ports or {}))
    if unknown:
        raise FEError(f"flexibility: no port named {unknown[0]!r} (ports: {', '.join(ports or {}) or 'none'})")
    if ports or appendages:
        data["ports"] = [port_data(modal, name, grid, flexibility.get(name)) for name, grid in (ports or {}).items()]
        data["appendages"] = [a.model_dump() if hasattr(a, "model_dump") else a for a in appendages]
    return FlexibleBody.model_validate(data)


def port_data(modal: ModalData, name: str, grid: int, flexibility=None) -> dict:
    """A port (plain data) at a grid of modal data: its position from P and its 6 x N mode shapes.

    Raises
    ------
    FEError
        When the grid has no mode shapes or no known position.
    """
    point = modal.positions_at(grid)
    if not np.all(np.isfinite(point)):
        raise FEError(f"the position of grid {grid} is not known: give the input deck (bdf) with the results",
                      source=modal.source)
    port = {"name": name, "point": point.tolist(), "shapes": modal.shapes_at(grid).tolist()}
    if flexibility is not None:
        port["flexibility"] = np.asarray(flexibility, dtype=float).tolist()
    return port


def flexible_body_data(modal: ModalData, damping: float | Sequence[float] = 0.0) -> dict:
    """The plain data (as YAML would give it) of :func:`flexible_body`, without ports."""
    modal.check()
    mass, cg, inertia = modal.mass_properties()
    return {"type": "flexible", "mass": mass, "cg": cg.tolist(), "inertia": inertia.tolist(),
            "modes": {"participation": modal.participation.tolist(), "reference": "anchor",
                      "frequencies": modal.omega.tolist(),
                      "damping": damping_ratios(damping, modal.count, modal.source)}}


# ------------------------------------------------------------------ descriptions

_Positive = Annotated[float, Field(gt=0, allow_inf_nan=False)]
_NonNegative = Annotated[float, Field(ge=0, allow_inf_nan=False)]


class _Spec(BaseModel):
    model_config = ConfigDict(extra="forbid", frozen=True)


class ModeSelection(_Spec):
    """Which modes to keep and their damping (all the criteria given apply)."""

    count: Annotated[int, Field(ge=1)] | None = Field(default=None, description="Keep the first N modes.")
    max_frequency_hz: _Positive | None = Field(default=None, description="Keep the modes up to this frequency (Hz).")
    min_fraction: Annotated[float, Field(ge=0, lt=1)] | None = Field(
        default=None, description="Keep the modes whose effective mass exceeds this fraction of the rigid "
                                  "mass in some direction.")
    damping: Union[_NonNegative, list[_NonNegative]] = Field(
        default=0.0, description="Damping ratio of every mode kept, or one per mode kept.")

    def apply(self, modal: ModalData) -> ModalData:
        if self.count is None and self.max_frequency_hz is None and self.min_fraction is None:
            return modal
        return modal.select(self.count, max_frequency_hz=self.max_frequency_hz, min_fraction=self.min_fraction)


_Matrix6 = Annotated[list[Annotated[list[float], Field(min_length=6, max_length=6)]], Field(min_length=6, max_length=6)]


class PortSpec(_Spec):
    """A port of an FE-results or built-in beam body: the point C is a grid of the model."""

    name: Annotated[str, Field(min_length=1)]
    grid: Annotated[int, Field(ge=1)] | None = Field(
        default=None, description="FE results: the grid C (its position from the deck, its shapes from the results).")
    at: Union[_Positive, Annotated[list[Annotated[float, Field(allow_inf_nan=False)]],
                                   Field(min_length=2, max_length=2)]] | None = Field(
        default=None, description="Built-in beam: the abscissa of C along the beam, from P (m); built-in plate: "
                                  "[x, y] of C in the plate frame, from P (m).")
    flexibility: _Matrix6 | None = Field(
        default=None, description="FE results: the static flexibility of the body clamped at P, at C (6 x 6).")


_PORTS = TypeAdapter(list[PortSpec])


class FileModes(ModeSelection):
    """``modes:`` of a flexible body read from finite-element results."""

    file: Annotated[str, Field(min_length=1)] = Field(description="The .f06 or .op2 of a SOL 103 run clamped at P.")
    bdf: Annotated[str, Field(min_length=1)] | None = Field(
        default=None, description="Its input deck, for the positions of the grids (mode shapes at grids).")


class FlexibleFromFile(_Spec):
    """A flexible body whose mass and modes come from an FE run."""

    type: Literal["flexible"]
    modes: FileModes


class BeamSpec(_Spec):
    """A built-in beam along x_a from P, clamped at P (see :func:`satdyn.fem.beam_modal_data`)."""

    type: Literal["beam"]
    length: _Positive
    elements: Annotated[int, Field(ge=1, le=2000)] = 20
    E: _Positive | None = None
    G: _Positive | None = None
    nu: Annotated[float, Field(gt=-1, lt=0.5)] | None = None
    rho: _Positive | None = None
    A: _Positive | None = None
    Iy: _Positive | None = None
    Iz: _Positive | None = None
    J: _Positive | None = None
    mass_per_length: _Positive | None = None
    EA: _Positive | None = None
    EIy: _Positive | None = None
    EIz: _Positive | None = None
    GJ: _Positive | None = None
    polar_inertia_per_length: _NonNegative | None = None
    tip_mass: _NonNegative = 0.0
    tip_inertia: Annotated[list[Annotated[list[float], Field(min_length=3, max_length=3)]],
                           Field(min_length=3, max_length=3)] | None = None
    mass: Literal["consistent", "lumped"] = "consistent"
    modes: Union[Annotated[int, Field(ge=1)], ModeSelection] = Field(
        default_factory=ModeSelection, description="The number of modes kept, or a selection with damping.")

    def modal_data(self, points: Sequence[float] = ()) -> tuple[ModalData, ModeSelection]:
        modal, selection = self.all_modes(points)
        return selection.apply(modal), selection

    def all_modes(self, points: Sequence[float] = ()) -> tuple[ModalData, ModeSelection]:
        from ..fem.beam import beam_modal_data

        selection = self.modes if isinstance(self.modes, ModeSelection) else ModeSelection(count=self.modes)
        values = self.model_dump(exclude={"type", "modes", "elements"})
        return beam_modal_data(values.pop("length"), n_elements=self.elements, points=points, **values), selection


class PlateSpec(_Spec):
    """A built-in rectangular plate clamped along its edge x_a = 0 (see :func:`satdyn.fem.plate_modal_data`)."""

    type: Literal["plate"]
    length: _Positive
    width: _Positive
    thickness: _Positive
    E: _Positive
    nu: Annotated[float, Field(gt=-1, lt=0.5)]
    rho: _Positive
    elements: Annotated[list[Annotated[int, Field(ge=1, le=200)]], Field(min_length=2, max_length=2)] = [12, 6]
    modes: Union[Annotated[int, Field(ge=1)], ModeSelection] = Field(
        default_factory=ModeSelection, description="The number of modes kept, or a selection with damping.")

    def modal_data(self, points: Sequence[Sequence[float]] = ()) -> tuple[ModalData, ModeSelection]:
        modal, selection = self.all_modes(points)
        return selection.apply(modal), selection

    def all_modes(self, points: Sequence[Sequence[float]] = ()) -> tuple[ModalData, ModeSelection]:
        from ..fem.plate import plate_modal_data

        selection = self.modes if isinstance(self.modes, ModeSelection) else ModeSelection(count=self.modes)
        modal = plate_modal_data(self.length, self.width, self.thickness, E=self.E, nu=self.nu, rho=self.rho,
                                 elements=tuple(self.elements), points=points)
        return modal, selection


def is_fe_body(value: Any) -> bool:
    """Whether a body mapping of a description is expanded by :func:`expand_fe_body`."""
    if not isinstance(value, dict):
        return False
    if value.get("type") in ("beam", "plate"):
        return True
    return value.get("type") == "flexible" and isinstance(value.get("modes"), dict) and "file" in value["modes"]


def expand_fe_body(value: dict, open_file: Callable[[str, tuple], Path]) -> tuple[dict | None, list]:
    """The flexible body (plain data) of a beam or FE-results body, and the problems found.

    Parameters
    ----------
    value : dict
        The body as written.
    open_file : callable
        ``open_file(name, field_path)`` returns the path of a sub-file named by the
        description, or raises :class:`FEError` (the loader's sub-file rule).

    Returns
    -------
    (dict or None, list of (field path tuple, message, value))
        The expanded body, or None with the problems.
    """
    spec_type = {"beam": BeamSpec, "plate": PlateSpec}.get(value.get("type"), FlexibleFromFile)
    two_port = {"ports", "appendages"}
    if spec_type is FlexibleFromFile:
        extra = sorted(set(value) - {"type", "modes"} - two_port)
        if extra:
            return None, [((extra[0],), "a flexible body read from a file takes only 'type', 'modes', 'ports' and "
                           "'appendages' (its mass, centre of mass and inertia come from the file's grid point "
                           "weight generator)", None)]
    uncertain = [k for k, v in value.items() if isinstance(v, dict) and "nominal" in v]
    if uncertain:
        return None, [((k,), "an uncertain value is not taken here: the modes are computed from numbers (give the "
                            "nominal value; uncertain modal data go in a plain flexible body's modes, "
                            "docs/uncertainty.md)", None) for k in uncertain]
    ports, appendages = value.get("ports", []), value.get("appendages", [])
    value = {k: v for k, v in value.items() if k not in two_port}
    try:
        ports = _PORTS.validate_python(ports)
    except ValidationError as err:
        return None, [(("ports", *e["loc"]), _message(e),
                       None if e["type"] in ("extra_forbidden", "missing") else e.get("input"))
                      for e in err.errors()]
    wrong = []
    for i, p in enumerate(ports):
        if spec_type in (BeamSpec, PlateSpec):
            what = "beam" if spec_type is BeamSpec else "plate"
            if p.at is None:
                wrong.append((("ports", i, "at"), "is required (the abscissa of the port along the beam, m)"
                              if what == "beam" else "is required ([x, y] of the port on the plate, m from P)", None))
            elif what == "beam" and isinstance(p.at, list):
                wrong.append((("ports", i, "at"), "on a beam is the abscissa of the port along the beam (one "
                                                  "number, m)", p.at))
            elif what == "plate" and not isinstance(p.at, list):
                wrong.append((("ports", i, "at"), "on a plate is [x, y], the port's point in the plate frame "
                                                  "from P (m)", p.at))
            if p.grid is not None:
                wrong.append((("ports", i, "grid"), f"is for FE results; a port of the {what} is given by 'at'",
                               p.grid))
            if p.flexibility is not None:
                wrong.append((("ports", i, "flexibility"), f"is computed for the {what} (its static flexibility "
                                                           "at the port)", None))
        else:
            if p.grid is None:
                wrong.append((("ports", i, "grid"), "is required (the grid of the FE model at the port)", None))
            if p.at is not None:
                wrong.append((("ports", i, "at"), "is for the built-in beam and plate; a port of FE results is "
                                                  "given by 'grid'", p.at))
    if wrong:
        return None, wrong
    try:
        spec = spec_type.model_validate(value)
    except ValidationError as err:
        return None, [(tuple(p for p in e["loc"] if not isinstance(p, str) or p not in ("int", "ModeSelection")
                             and not p.startswith("list[")),
                       _message(e), None if e["type"] in ("extra_forbidden", "missing") else e.get("input"))
                      for e in err.errors()]
    try:
        full = None
        if isinstance(spec, BeamSpec):
            outside = [(("ports", i, "at"), f"must be in (0, length = {spec.length:g}] (from P along the beam, m)",
                        p.at) for i, p in enumerate(ports) if p.at > spec.length]
            if outside:
                return None, outside
            full, selection = spec.all_modes([p.at for p in ports])
            modal = selection.apply(full)
        elif isinstance(spec, PlateSpec):
            half = spec.width / 2
            outside = [(("ports", i, "at"), f"must be on the plate: 0 < x <= length = {spec.length:g}, "
                                            f"|y| <= width / 2 = {half:g} (m, from P in the plate frame)", p.at)
                       for i, p in enumerate(ports) if not (0 < p.at[0] <= spec.length and abs(p.at[1]) <= half)]
            if outside:
                return None, outside
            full, selection = spec.all_modes([p.at for p in ports])
            modal = selection.apply(full)
        else:
            path = open_file(spec.modes.file, ("modes", "file"))
            bdf = open_file(spec.modes.bdf, ("modes", "bdf")) if spec.modes.bdf else None
            from ..fem import read_results

            modal = spec.modes.apply(read_results(path, bdf=bdf))
            selection = spec.modes
        body = flexible_body_data(modal, selection.damping)
    except SelectionError as err:
        return None, [(("modes", err.field) if err.field else ("modes",), err.message, None)]
    except FEError as err:
        where = ("modes", "file") if isinstance(spec, FlexibleFromFile) else ()
        return None, [(where, str(err), None)]
    if not ports and not appendages:
        return body, []
    found, body["ports"] = [], []
    for i, p in enumerate(ports):
        try:
            if full is not None:   # the beam, the plate: a grid placed at the point; statics exact at C
                grid = full.point_ids[i]
                flexibility = full.flexibility_at(grid) if modal.count < full.count else None
            else:
                grid, flexibility = p.grid, p.flexibility
            body["ports"].append(port_data(modal, p.name, grid, flexibility))
        except FEError as err:
            found.append((("ports", i, "at" if full is not None else "grid"), err.message, None))
    body["appendages"] = appendages
    return (None, found) if found else (body, [])


_SPEC_KEYS = sorted(set(BeamSpec.model_fields) | set(PlateSpec.model_fields) | set(FileModes.model_fields)
                    | set(PortSpec.model_fields) | {"ports", "appendages"})


def _message(error: dict) -> str:
    if error["type"] == "extra_forbidden":
        key = str(error["loc"][-1])
        guess = difflib.get_close_matches(key, _SPEC_KEYS, n=1, cutoff=0.6)
        return f"unknown key {key!r}" + (f" (did you mean {guess[0]!r}?)" if guess else "")
    if error["type"] == "missing":
        return "is required"
    return error["msg"].removeprefix("Value error, ")

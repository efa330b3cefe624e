"""The spacecraft description: hub, appendages, joints, bodies, modal data.

These pydantic models are the single validated form of a spacecraft, whatever
it was read from (YAML, an SDT ``.m`` data file, Python). They are immutable.
Structural checks (types, shapes, signs, finiteness) are field constraints;
physics checks (definite and realisable inertias, proper rotations, residual
mass of the modal data) are validators of the model that owns the data, so that
each problem is reported at its own field path and all are reported at once.

Conventions (SI units, angles in degrees):

* The hub frame R_b has its origin at the reference point O.
* An appendage is anchored at P, given in its parent's frame from the parent's
  origin. Its frame R_a is ``orientation @ Rot(joint.axis, joint.angle)``:
  ``orientation`` is SDT's TM (columns are x_a, y_a, z_a in the parent frame,
  so v_parent = TM v_a) and the tilt of a revolute joint is applied after it.
* The body's centre of mass ``cg`` is [PA] in R_a, its inertia is at A in R_a;
  the positions inside a sub-assembly are in R_a, measured from P.
"""

from __future__ import annotations

import math
from typing import Annotated, Any, Literal, Union

import numpy as np
from pydantic import (
    BaseModel,
    ConfigDict,
    Field,
    field_validator,
    model_validator,
)

from ..core.assembly import rigid_mass_matrix
from ..core.checks import TOLERANCE, inertia_message, residual_mass_eigenvalue
from ..kinematics import rotation_matrix, skew

__all__ = [
    "Inertia",
    "Hub",
    "RigidBody",
    "Modes",
    "FlexibleBody",
    "SpinningTop",
    "Assembly",
    "Clamped",
    "Revolute",
    "Appendage",
    "Spacecraft",
    "Body",
    "Joint",
]


Real = Annotated[float, Field(allow_inf_nan=False)]
Positive = Annotated[float, Field(gt=0, allow_inf_nan=False)]
NonNegative = Annotated[float, Field(ge=0, allow_inf_nan=False)]
Vector3 = Annotated[list[Real], Field(min_length=3, max_length=3)]
Name = Annotated[str, Field(min_length=1)]


class _Frozen(BaseModel):
    model_config = ConfigDict(extra="forbid", frozen=True, validate_default=True)


# uncertain.py builds on _Frozen and Real above; Spacecraft below refers to its UncertainReal
from .uncertain import UncertainReal, format_path, path_problems  # noqa: E402


def _column(value: Any) -> Any:
    """Accept a 3x1 column written as nested lists (as SDT's ``[x; y; z]``)."""
    if isinstance(value, np.ndarray):
        value = value.tolist()
    if isinstance(value, (list, tuple)) and value and all(
        isinstance(v, (list, tuple)) and len(v) == 1 for v in value
    ):
        return [v[0] for v in value]
    return value


class Inertia(_Frozen):
    """Inertia tensor at a body's centre of mass, in the body's frame (kg m^2).

    The six entries of the symmetric tensor ``[[xx, xy, xz], [xy, yy, yz],
    [xz, yz, zz]]``; ``xy`` is the tensor entry I(1,2) (minus the product of
    inertia), as SDT's ``MB.Ixy``. In YAML it may also be written as a 3x3
    matrix.
    """

    xx: Real
    yy: Real
    zz: Real
    xy: Real = 0.0
    xz: Real = 0.0
    yz: Real = 0.0

    @model_validator(mode="before")
    @classmethod
    def _from_matrix(cls, value: Any) -> Any:
        if isinstance(value, (list, tuple)):
            rows = [list(r) if isinstance(r, (list, tuple)) else r for r in value]
            if len(rows) != 3 or any(not isinstance(r, list) or len(r) != 3 for r in rows):
                raise ValueError("an inertia matrix must be 3x3")
            try:
                m = np.array(rows, dtype=float)
            except (TypeError, ValueError):
                raise ValueError("an inertia matrix must contain numbers") from None
            if not np.all(np.isfinite(m)):
                raise ValueError("an inertia matrix must contain finite numbers")
            scale = max(np.abs(m).max(), 1e-300)
            if np.abs(m - m.T).max() > TOLERANCE * scale:
                raise ValueError("an inertia matrix must be symmetric")
            return {"xx": m[0, 0], "yy": m[1, 1], "zz": m[2, 2],
                    "xy": m[0, 1], "xz": m[0, 2], "yz": m[1, 2]}
        return value

    @model_validator(mode="after")
    def _physical(self) -> Inertia:
        check_inertia(self.matrix)
        return self

    @property
    def matrix(self) -> np.ndarray:
        """The 3x3 tensor (kg m^2)."""
        return np.array([[self.xx, self.xy, self.xz],
                         [self.xy, self.yy, self.yz],
                         [self.xz, self.yz, self.zz]])


def check_inertia(matrix: np.ndarray) -> None:
    """Raise ``ValueError`` unless ``matrix`` is a realisable inertia tensor (see core.checks)."""
    message = inertia_message(matrix)
    if message:
        raise ValueError(message)


class Hub(_Frozen):
    """The main body of a spacecraft or of a sub-assembly (SDT's ``MB``)."""

    name: Name = Field(description="Name used in the channel labels (MB.Name).")
    mass: Positive = Field(description="Mass (kg).")
    cg: Vector3 = Field(
        default_factory=lambda: [0.0, 0.0, 0.0],
        description="Centre of mass [OB] in the hub frame, from the reference point (m).",
    )
    inertia: Inertia = Field(description="Inertia at the centre of mass, in the hub frame (kg m^2).")

    _col = field_validator("cg", mode="before")(classmethod(lambda cls, v: _column(v)))


class RigidBody(_Frozen):
    """A rigid appendage."""

    type: Literal["rigid"] = "rigid"
    mass: Positive = Field(description="Mass (kg).")
    cg: Vector3 = Field(
        default_factory=lambda: [0.0, 0.0, 0.0],
        description="Centre of mass [PA] in the appendage frame, from the anchor P (m).",
    )
    inertia: Inertia = Field(description="Inertia at the centre of mass, in the appendage frame (kg m^2).")

    _col = field_validator("cg", mode="before")(classmethod(lambda cls, v: _column(v)))


class Modes(_Frozen):
    """Modal data of a flexible appendage cantilevered at its anchor P.

    ``participation`` is the N x 6 matrix of modal participation factors, in
    the appendage frame, at the anchor P (``reference: anchor``, L_P, SDT's
    ``flex=2``) or at the centre of mass (``reference: cg``, L_A, ``flex=1``);
    L_P = L_A tau_AP. Its columns are the translations then the rotations
    (sqrt(kg), sqrt(kg) m). Any number of modes N >= 1 (truncated modal data
    are normal).
    """

    participation: list[Annotated[list[Real], Field(min_length=6, max_length=6)]] = Field(
        min_length=1, description="N x 6 modal participation factors."
    )
    reference: Literal["anchor", "cg"] = Field(
        default="anchor", description="Point the participation factors are given at."
    )
    frequencies: list[Positive] = Field(description="Angular frequencies of the cantilevered modes (rad/s).")
    damping: list[NonNegative] = Field(description="Damping ratios of the modes.")

    @model_validator(mode="after")
    def _lengths(self) -> Modes:
        n = len(self.participation)
        problems = []
        if len(self.frequencies) != n:
            problems.append(f"frequencies has {len(self.frequencies)} entries for {n} modes")
        if len(self.damping) != n:
            problems.append(f"damping has {len(self.damping)} entries for {n} modes")
        if problems:
            raise ValueError("; ".join(problems) + " (one row of participation per mode)")
        return self

    @property
    def count(self) -> int:
        """Number of modes N."""
        return len(self.participation)


def _no_children(kind: str):
    def check(cls, value: Any) -> Any:
        if isinstance(value, dict) and "appendages" in value:
            raise ValueError(
                f"a {kind} body cannot carry appendages (only the leaves of the tree may be "
                f"{kind}); make it an assembly whose hub is rigid"
            )
        return value

    return model_validator(mode="before")(check)


class FlexibleBody(_Frozen):
    """A flexible appendage: rigid mass properties plus cantilevered modes (eq. 2.6)."""

    type: Literal["flexible"] = "flexible"
    mass: Positive = Field(description="Mass (kg).")
    cg: Vector3 = Field(
        default_factory=lambda: [0.0, 0.0, 0.0],
        description="Centre of mass [PA] in the appendage frame, from the anchor P (m).",
    )
    inertia: Inertia = Field(description="Inertia at the centre of mass, in the appendage frame (kg m^2).")
    modes: Modes

    _col = field_validator("cg", mode="before")(classmethod(lambda cls, v: _column(v)))
    _leaf = _no_children("flexible")

    @model_validator(mode="after")
    def _residual_mass(self) -> FlexibleBody:
        smallest, scale = residual_mass_eigenvalue(self.mass, np.array(self.cg), self.inertia.matrix,
                                                   self.participation_at_anchor())
        if smallest <= TOLERANCE * scale:
            raise ValueError(
                "modal data are inconsistent with the body's mass: the residual mass "
                f"D_P - L_P^T L_P must be positive definite; smallest eigenvalue {smallest:.6g} "
                "(check the participation factors, their reference point and the mass)"
            )
        return self

    def rigid_mass_at_anchor(self) -> np.ndarray:
        """The 6x6 rigid mass matrix D_P at the anchor, in the appendage frame (eq. 2.5)."""
        return rigid_mass_matrix(self.mass, np.array(self.cg), self.inertia.matrix)

    def participation_at_anchor(self) -> np.ndarray:
        """L_P (N x 6), converting L_A with L_P = L_A tau_AP when given at the cg."""
        lp = np.array(self.modes.participation, dtype=float)
        if self.modes.reference == "cg":
            tau_ap = np.eye(6)
            tau_ap[:3, 3:] = skew(-np.array(self.cg))  # (*AP), AP = -PA
            lp = lp @ tau_ap
        return lp


class SpinningTop(_Frozen):
    """A balanced spinning top (reaction wheel rotor) spinning about z_a (eq. 2.7).

    Its inertia at its centre of mass is diag(I_r, I_r, I_w); it counts in the
    rigid part, and its angular momentum I_w * spin_rate adds the gyroscopic
    term -(1/s) I_w Omega (*z_a) on the rotation block.
    """

    type: Literal["spinner"] = "spinner"
    mass: Positive = Field(description="Mass (kg).")
    cg: Vector3 = Field(
        default_factory=lambda: [0.0, 0.0, 0.0],
        description="Centre of mass [PA] in the appendage frame, on the spin axis (m).",
    )
    spin_rate: Real = Field(description="Spin rate Omega about z_a relative to the carrier (rad/s).")
    spin_inertia: Positive = Field(description="Principal inertia I_w about the spin axis (kg m^2).")
    radial_inertia: Positive = Field(description="Radial inertia I_r (kg m^2).")

    _col = field_validator("cg", mode="before")(classmethod(lambda cls, v: _column(v)))
    _leaf = _no_children("spinning")

    @model_validator(mode="after")
    def _realisable(self) -> SpinningTop:
        if 2 * self.radial_inertia < self.spin_inertia * (1 - TOLERANCE):
            raise ValueError(
                "inertia is not physically realisable: the triangle inequality requires "
                f"2 I_r >= I_w; got I_r = {self.radial_inertia:.6g}, I_w = {self.spin_inertia:.6g}"
            )
        return self

    @property
    def inertia(self) -> Inertia:
        """Inertia at the centre of mass: diag(I_r, I_r, I_w)."""
        return Inertia(xx=self.radial_inertia, yy=self.radial_inertia, zz=self.spin_inertia)

    @property
    def angular_momentum(self) -> float:
        """h = I_w Omega (N m s)."""
        return self.spin_inertia * self.spin_rate


class Clamped(_Frozen):
    """The appendage is cantilevered to its parent: a locked joint.

    A locked joint keeps its angle: ``{type: clamped, axis: [0, 1, 0], angle: 20}``
    places the appendage as a revolute joint at 20 deg would, without the
    joint's channel (the joint acceleration is zero).
    """

    type: Literal["clamped"] = "clamped"
    axis: Vector3 = Field(
        default_factory=lambda: [0.0, 0.0, 1.0],
        description="Axis of the locked angle in the appendage frame (normalised; default z_a).",
    )
    angle: Real = Field(default=0.0, description="Locked angle: tilt about the axis after TM (deg).")

    _col = field_validator("axis", mode="before")(classmethod(lambda cls, v: _column(v)))

    @field_validator("axis")
    @classmethod
    def _nonzero(cls, axis: list[float]) -> list[float]:
        return _unit_axis(axis)


def _unit_axis(axis: list[float]) -> list[float]:
    norm = math.sqrt(sum(a * a for a in axis))
    if norm < 1e-12:
        raise ValueError("the joint axis must not be zero")
    return [a / norm for a in axis]


class Revolute(_Frozen):
    """A revolute joint at the anchor P (SDT's ``pivot=1``).

    It adds a channel: input the joint acceleration, output the torque of the
    joint's actuator, applied by the parent on the appendage about the axis.
    A stiffness k and a damping c add the torque ``-k theta - c dtheta/dt``
    of a spring and a damper in parallel with the actuator (a drive
    mechanism, a hinge): the actuator's torque is then
    ``M(s) ddtheta + (c s + k) theta``, theta measured from ``angle``.
    """

    type: Literal["revolute"] = "revolute"
    axis: Vector3 = Field(
        default_factory=lambda: [0.0, 0.0, 1.0],
        description="Joint axis in the appendage frame (normalised; default z_a).",
    )
    angle: Real = Field(default=0.0, description="Joint configuration: tilt about the axis after TM (deg).")
    stiffness: Real = Field(default=0.0, ge=0.0, description="Torsional stiffness k about the axis (N m/rad).")
    damping: Real = Field(default=0.0, ge=0.0, description="Viscous damping c about the axis (N m s/rad).")

    _col = field_validator("axis", mode="before")(classmethod(lambda cls, v: _column(v)))

    @field_validator("axis")
    @classmethod
    def _nonzero(cls, axis: list[float]) -> list[float]:
        return _unit_axis(axis)


Joint = Annotated[Union[Clamped, Revolute], Field(discriminator="type")]


def _orientation(value: Any) -> Any:
    """Turn ``{axis, angle}``, ``{dcm}`` or a bare 3x3 matrix into a 3x3 list."""
    if value is None:
        return [[1.0, 0, 0], [0, 1.0, 0], [0, 0, 1.0]]
    if isinstance(value, dict):
        keys = set(value)
        if keys == {"dcm"}:
            return value["dcm"]
        if keys <= {"axis", "angle"} and keys:
            if keys != {"axis", "angle"}:
                raise ValueError("an axis-angle orientation needs both 'axis' and 'angle' (deg)")
            try:
                axis = np.array(_column(value["axis"]), dtype=float).reshape(3)
                angle = float(value["angle"])
            except (TypeError, ValueError):
                raise ValueError("axis must be 3 numbers and angle a number (deg)") from None
            if not (np.all(np.isfinite(axis)) and math.isfinite(angle)):
                raise ValueError("axis and angle must be finite")
            if np.linalg.norm(axis) < 1e-12:
                raise ValueError("the rotation axis must not be zero")
            return rotation_matrix(axis, angle).tolist()
        raise ValueError(
            "orientation must be a 3x3 direction cosine matrix, {dcm: [[...]]} or "
            f"{{axis: [x, y, z], angle: deg}}; got keys {sorted(keys)}"
        )
    return value


class Appendage(_Frozen):
    """An appendage: where and how it is attached, and what it is."""

    name: Name = Field(description="Name used in the channel labels (SA{i}.Name).")
    anchor: Vector3 = Field(description="Anchoring point P in the parent frame, from the parent's origin (m).")
    orientation: Annotated[list[Vector3], Field(min_length=3, max_length=3)] = Field(
        default_factory=lambda: [[1.0, 0, 0], [0, 1.0, 0], [0, 0, 1.0]],
        description="TM: direction cosine matrix whose columns are x_a, y_a, z_a in the parent frame.",
    )
    joint: Joint = Field(default_factory=Clamped)
    body: Body

    _col = field_validator("anchor", mode="before")(classmethod(lambda cls, v: _column(v)))
    _ori = field_validator("orientation", mode="before")(classmethod(lambda cls, v: _orientation(v)))

    @field_validator("orientation")
    @classmethod
    def _rotation(cls, rows: list[list[float]]) -> list[list[float]]:
        m = np.array(rows)
        err = np.abs(m.T @ m - np.eye(3)).max()
        if err > 1e-6:
            raise ValueError(
                f"orientation must be a rotation matrix (orthonormal columns); |TM^T TM - 1| = {err:.3g}"
            )
        if np.linalg.det(m) < 0:
            raise ValueError("orientation must be a proper rotation (det = +1), not a reflection")
        return rows

    @property
    def frame(self) -> np.ndarray:
        """Rotation of the appendage frame in the parent frame: TM @ Rot(r, angle)."""
        tm = np.array(self.orientation)
        if self.joint.angle != 0.0:
            return tm @ rotation_matrix(np.array(self.joint.axis), self.joint.angle)
        return tm


class Assembly(_Frozen):
    """A sub-assembly: the appendage is the hub of its own appendages.

    Its frame is the (tilted) appendage frame and its origin the anchor P.
    """

    type: Literal["assembly"] = "assembly"
    hub: Hub
    appendages: list[Appendage] = Field(default_factory=list)

    _unique = field_validator("appendages")(classmethod(lambda cls, v: _unique_names(v)))


Body = Annotated[Union[RigidBody, FlexibleBody, SpinningTop, Assembly], Field(discriminator="type")]


def _unique_names(appendages: list[Appendage]) -> list[Appendage]:
    seen: dict[str, int] = {}
    for i, a in enumerate(appendages):
        if a.name in seen:
            raise ValueError(
                f"duplicate appendage name {a.name!r} (appendages[{seen[a.name]}] and "
                f"appendages[{i}]); names label the channels and must differ"
            )
        seen[a.name] = i
    return appendages


class Spacecraft(_Frozen):
    """A spacecraft: a rigid hub carrying a tree of appendages.

    Examples
    --------
    >>> sc = Spacecraft(
    ...     hub=Hub(name="Platform", mass=100.0, inertia=Inertia(xx=10, yy=12, zz=14)),
    ...     appendages=[Appendage(name="Box", anchor=[1, 0, 0],
    ...                           body=RigidBody(mass=5.0, inertia=Inertia(xx=1, yy=1, zz=1)))])
    >>> sc.hub.name, len(sc.appendages)
    ('Platform', 1)
    """

    name: str | None = Field(default=None, description="Name of the spacecraft (defaults to the file name).")
    hub: Hub
    appendages: list[Appendage] = Field(default_factory=list)
    uncertain: dict[str, UncertainReal] = Field(
        default_factory=dict,
        description="Uncertain parameters, by the field path of the number they replace (its value is the "
                    "nominal one), e.g. {'hub.mass': UncertainReal(name='MB_m', nominal=100, percentage=10)}.")

    _unique = field_validator("appendages")(classmethod(lambda cls, v: _unique_names(v)))

    @model_validator(mode="after")
    def _uncertain_paths(self) -> Spacecraft:
        if self.uncertain:
            problems = path_problems(self, self.uncertain)
            if problems:
                raise ValueError("; ".join(f"{format_path(loc) or 'uncertain'}: {message}"
                                           for loc, message, _ in problems))
        return self


Appendage.model_rebuild()
Assembly.model_rebuild()
Spacecraft.model_rebuild()

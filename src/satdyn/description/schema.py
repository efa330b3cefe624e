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
    PrivateAttr,
    ValidationInfo,
    field_validator,
    model_validator,
)

from ..core.assembly import rigid_mass_matrix
from ..core.checks import TOLERANCE, inertia_message, residual_mass_eigenvalue
from ..kinematics import rotation_matrix, skew
from .physics import deferred

__all__ = [
    "Inertia",
    "Hub",
    "RigidBody",
    "Modes",
    "FlexibleBody",
    "Port",
    "SpinningTop",
    "Assembly",
    "Clamped",
    "Revolute",
    "Appendage",
    "Spacecraft",
    "Body",
    "Joint",
]


#: The numeric domain: every number of a description is finite and at most this in
#: magnitude (SI units), so that the products the models are made of stay finite
#: (a mass times a squared distance, a squared frequency times a mass ...).
MAX_MAGNITUDE = 1e12
# strict: true and false (YAML, Python) and numbers written as text are not numbers
Real = Annotated[float, Field(strict=True, allow_inf_nan=False, ge=-MAX_MAGNITUDE, le=MAX_MAGNITUDE)]
Positive = Annotated[float, Field(strict=True, gt=0, le=MAX_MAGNITUDE, allow_inf_nan=False)]
NonNegative = Annotated[float, Field(strict=True, ge=0, le=MAX_MAGNITUDE, allow_inf_nan=False)]
Vector3 = Annotated[list[Real], Field(min_length=3, max_length=3)]
Name = Annotated[str, Field(min_length=1)]


class _Frozen(BaseModel):
    model_config = ConfigDict(extra="forbid", frozen=True, validate_default=True)


# uncertain.py builds on _Frozen and Real above; Spacecraft below refers to its UncertainReal
from .uncertain import UncertainReal, format_path, path_problems, spread_damping  # noqa: E402


def _is_number(value: Any) -> bool:
    return isinstance(value, (int, float, np.integer, np.floating)) and not isinstance(value, (bool, np.bool_))


def _column(value: Any) -> Any:
    """Accept a 3x1 column written as nested lists (as SDT's ``[x; y; z]``)."""
    if isinstance(value, np.ndarray):
        value = value.tolist()
    if isinstance(value, (list, tuple)) and value and isinstance(value[0], (list, tuple)) and all(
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
    def _physical(self, info: ValidationInfo) -> Inertia:
        if not deferred(info):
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

    The frequencies are given in rad/s (``frequencies``) or in Hz
    (``frequencies_hz``, as finite-element reports give them), not both; the
    validated object holds them in rad/s. ``damping`` is one ratio per mode, or
    one number for all the modes.

    Examples
    --------
    >>> m = Modes(participation=[[0, 0, 1.0, 0, 0, 0], [0, 1.0, 0, 0, 0, 0]],
    ...           frequencies_hz=[1.0, 2.5], damping=0.005)
    >>> [round(w, 4) for w in m.frequencies], m.damping
    ([6.2832, 15.708], [0.005, 0.005])
    """

    participation: list[Annotated[list[Real], Field(min_length=6, max_length=6)]] = Field(
        min_length=1, description="N x 6 modal participation factors."
    )
    reference: Literal["anchor", "cg"] = Field(
        default="anchor", description="Point the participation factors are given at."
    )
    frequencies: list[Positive] | None = Field(
        default=None, description="Angular frequencies of the cantilevered modes (rad/s).")
    frequencies_hz: list[Positive] | None = Field(
        default=None, exclude=True, repr=False,
        description="The frequencies in Hz instead (input only: converted to ``frequencies``, 2 pi f).")
    damping: list[NonNegative] = Field(description="Damping ratios of the modes (one number: all the modes).")

    @model_validator(mode="before")
    @classmethod
    def _one_damping(cls, value: Any) -> Any:
        # a single valid ratio for all the modes; an invalid one is reported by _scalar_damping
        if isinstance(value, dict):
            d, rows = value.get("damping"), value.get("participation")
            if type(d) is list:  # the usual case, one ratio per mode: nothing to spread
                return value
            if _is_number(d) and math.isfinite(d) and d >= 0 and isinstance(rows, (list, tuple)) and rows:
                return {**value, "damping": [float(d)] * len(rows)}
        return value

    @field_validator("damping", mode="before")
    @classmethod
    def _scalar_damping(cls, value: Any) -> Any:
        if _is_number(value):
            if not (math.isfinite(value) and value >= 0):
                raise ValueError("a damping ratio must be finite and >= 0 (one for all the modes, or one per mode)")
            return [value]  # participation is invalid: its own error is reported
        return value

    @model_validator(mode="after")
    def _lengths(self) -> Modes:
        if self.frequencies is not None and self.frequencies_hz is not None:
            raise ValueError("give the frequencies in rad/s ('frequencies') or in Hz ('frequencies_hz'), "
                             "not both")
        if self.frequencies_hz is not None:
            # the validated form has one unit: frozen, so set the field directly
            self.__dict__["frequencies"] = [2.0 * math.pi * f for f in self.frequencies_hz]
            self.__dict__["frequencies_hz"] = None
        elif self.frequencies is None:
            raise ValueError("frequencies is required (rad/s; or frequencies_hz in Hz)")
        n = len(self.participation)
        problems = []
        if len(self.frequencies) != n:
            given = "frequencies_hz" if "frequencies_hz" in self.model_fields_set else "frequencies"
            problems.append(f"{given} has {len(self.frequencies)} entries for {n} modes")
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


class Port(_Frozen):
    """A point C of a flexible body where appendages are attached or outputs are read.

    ``shapes`` is the 6 x N matrix of the motions of C per unit modal
    coordinate of the body's cantilevered modes (clamped at P): rows are the
    translations (m) then the rotations (rad) of C in the body frame, columns
    the N modes, for modes normalised to unit modal mass (the normalisation of
    the participation factors). See docs/flexible-trees.md.
    """

    name: Name = Field(description="Name of the port (appendages name it; outputs are labelled by it).")
    point: Vector3 = Field(description="The point C in the body frame, from the anchor P (m).")
    shapes: Annotated[list[list[Real]], Field(min_length=6, max_length=6)] = Field(
        description="6 x N motions of C per unit modal coordinate, in the body frame (m, rad).")
    flexibility: Annotated[list[Vector3 | Annotated[list[Real], Field(min_length=6, max_length=6)]],
                           Field(min_length=6, max_length=6)] | None = Field(
        default=None,
        description="Static flexibility of the body clamped at P, at C (6 x 6, body frame: displacement and "
                    "rotation of C per unit force and torque at C; m/N, rad/(N m)). When given, the residual "
                    "flexibility of the modes left out is added, so that the statics at C are exact.")

    _col = field_validator("point", mode="before")(classmethod(lambda cls, v: _column(v)))

    @property
    def shape_matrix(self) -> np.ndarray:
        """Psi_C (6 x N)."""
        return np.array(self.shapes, dtype=float)


class FlexibleBody(_Frozen):
    """A flexible appendage: rigid mass properties plus cantilevered modes (eq. 2.6).

    With ``ports`` (points C whose motions per mode are given), it may carry
    appendages attached at its ports (the two-port model of
    docs/flexible-trees.md).
    """

    type: Literal["flexible"] = "flexible"
    mass: Positive = Field(description="Mass (kg).")
    cg: Vector3 = Field(
        default_factory=lambda: [0.0, 0.0, 0.0],
        description="Centre of mass [PA] in the appendage frame, from the anchor P (m).",
    )
    inertia: Inertia = Field(description="Inertia at the centre of mass, in the appendage frame (kg m^2).")
    modes: Modes
    ports: list[Port] = Field(default_factory=list, description="Points C of the body with their mode shapes.")
    appendages: list[Appendage] = Field(
        default_factory=list, description="Appendages attached at ports (each names its port).")

    _col = field_validator("cg", mode="before")(classmethod(lambda cls, v: _column(v)))
    _unique = field_validator("appendages")(classmethod(lambda cls, v: _unique_names(v)))

    @model_validator(mode="after")
    def _residual_mass(self, info: ValidationInfo) -> FlexibleBody:
        if not deferred(info):  # else checked for all bodies at once (description.physics)
            smallest, scale = residual_mass_eigenvalue(self.mass, np.array(self.cg), self.inertia.matrix,
                                                       self.participation_at_anchor())
            if smallest <= TOLERANCE * scale:
                raise ValueError(
                    "modal data are inconsistent with the body's mass: the residual mass "
                    f"D_P - L_P^T L_P must be positive definite; smallest eigenvalue {smallest:.6g} "
                    "(check the participation factors, their reference point and the mass)"
                )
        if not self.ports and not self.appendages:
            return self
        from .ports import port_problems

        problems = port_problems(self)
        if problems:
            raise ValueError("; ".join(problems))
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
    spin_axis: Vector3 | None = Field(
        default=None, exclude=True, repr=False,
        description="Spin axis in the appendage frame, instead of an orientation whose z_a is the axis "
                    "(input only: the appendage folds it into its orientation).")

    _col = field_validator("cg", "spin_axis", mode="before")(classmethod(lambda cls, v: _column(v)))
    _leaf = _no_children("spinning")
    #: Set when ``cg`` was rotated into the frame of a ``spin_axis`` (its components are not the ones given).
    _cg_rotated: bool = PrivateAttr(default=False)

    @field_validator("spin_axis")
    @classmethod
    def _unit_axis(cls, axis: list[float] | None) -> list[float] | None:
        if axis is None:
            return None
        norm = math.sqrt(sum(a * a for a in axis))
        if norm < 1e-12:
            raise ValueError("the spin axis must not be zero")
        return [a / norm for a in axis]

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
    stiffness: NonNegative = Field(default=0.0, description="Torsional stiffness k about the axis (N m/rad).")
    damping: NonNegative = Field(default=0.0, description="Viscous damping c about the axis (N m s/rad).")

    _col = field_validator("axis", mode="before")(classmethod(lambda cls, v: _column(v)))

    @field_validator("axis")
    @classmethod
    def _nonzero(cls, axis: list[float]) -> list[float]:
        return _unit_axis(axis)


Joint = Annotated[Union[Clamped, Revolute], Field(discriminator="type")]

#: The default joint. The objects are immutable, so every appendage without a joint can share one:
#: making one per appendage cost a tenth of validating a description of thousands of appendages.
_CLAMPED = Clamped()


def _z_onto(axis: np.ndarray) -> np.ndarray:
    """The smallest rotation taking z = [0, 0, 1] onto the unit vector ``axis`` (a half turn about x if -z)."""
    cos = float(axis[2])
    if cos < -1.0 + 1e-12:
        return np.diag([1.0, -1.0, -1.0])
    k = skew(np.cross([0.0, 0.0, 1.0], axis))  # Rodrigues with sin * k_unit = k
    return np.eye(3) + k + (k @ k) / (1.0 + cos)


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
    anchor: Vector3 | None = Field(
        default=None, description="Anchoring point P in the parent frame, from the parent's origin (m); "
                                  "omitted for an appendage attached at a port of a flexible body.")
    port: Name | None = Field(
        default=None, description="The port of the parent flexible body the appendage is attached at "
                                  "(its anchor is then the port's point).")
    orientation: Annotated[list[Vector3], Field(min_length=3, max_length=3)] = Field(
        default_factory=lambda: [[1.0, 0, 0], [0, 1.0, 0], [0, 0, 1.0]],
        description="TM: direction cosine matrix whose columns are x_a, y_a, z_a in the parent frame.",
    )
    joint: Joint = Field(default_factory=lambda: _CLAMPED)
    body: Body

    _col = field_validator("anchor", mode="before")(classmethod(lambda cls, v: _column(v)))
    _ori = field_validator("orientation", mode="before")(classmethod(lambda cls, v: _orientation(v)))

    @model_validator(mode="after")
    def _anchor_or_port(self) -> Appendage:
        if self.anchor is None and self.port is None:
            raise ValueError("anchor: field required (the anchoring point P in the parent frame, m)")
        if self.anchor is not None and self.port is not None:
            raise ValueError(f"give either anchor or port, not both (the anchor of an appendage on port "
                             f"{self.port!r} is the port's point)")
        return self

    @field_validator("orientation")
    @classmethod
    def _rotation(cls, rows: list[list[float]], info: ValidationInfo) -> list[list[float]]:
        if deferred(info):
            return rows
        m = np.array(rows)
        err = np.abs(m.T @ m - np.eye(3)).max()
        if err > 1e-6:
            raise ValueError(
                f"orientation must be a rotation matrix (orthonormal columns); |TM^T TM - 1| = {err:.3g}"
            )
        if np.linalg.det(m) < 0:
            raise ValueError("orientation must be a proper rotation (det = +1), not a reflection")
        return rows

    @model_validator(mode="after")
    def _fold_spin_axis(self) -> Appendage:
        """A spinning top's ``spin_axis`` becomes the orientation: z_a on the axis, the same physics.

        The spinner's frame is the appendage frame turned by R, the smallest rotation
        taking z onto the axis: TM' = TM R, a revolute axis r' = R^T r (so that
        TM' Rot(r', angle) = TM Rot(r, angle) R) and the centre of mass cg' = R^T cg.
        """
        body = self.body
        if not isinstance(body, SpinningTop) or body.spin_axis is None:
            return self
        rot = _z_onto(np.array(body.spin_axis))
        folded = body.model_copy(update={"cg": (rot.T @ np.array(body.cg)).tolist(), "spin_axis": None})
        folded._cg_rotated = bool(np.any(np.array(body.cg) != 0.0))
        self.__dict__["orientation"] = (np.array(self.orientation) @ rot).tolist()
        self.__dict__["body"] = folded
        if isinstance(self.joint, Revolute):
            self.__dict__["joint"] = self.joint.model_copy(
                update={"axis": (rot.T @ np.array(self.joint.axis)).tolist()})
        return self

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
    _ports = model_validator(mode="after")(lambda self: _no_ports(self))


Body = Annotated[Union[RigidBody, FlexibleBody, SpinningTop, Assembly], Field(discriminator="type")]


def _no_ports(owner):
    from .ports import misplaced_ports

    problems = misplaced_ports(owner.appendages)
    if problems:
        raise ValueError("; ".join(problems))
    return owner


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
        _no_ports(self)
        if self.uncertain:
            self.__dict__["uncertain"] = spread_damping(self, self.uncertain)
            problems = path_problems(self, self.uncertain)
            if problems:
                raise ValueError("; ".join(f"{format_path(loc) or 'uncertain'}: {message}"
                                           for loc, message, _ in problems))
        return self


Appendage.model_rebuild()
FlexibleBody.model_rebuild()
Assembly.model_rebuild()
Spacecraft.model_rebuild()

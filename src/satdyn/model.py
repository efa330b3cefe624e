"""The model users hold: mass properties, channels, direct and inverse models.

``build_model(spacecraft)`` flattens the description once and returns a
:class:`Model` written at the assembly's centre of mass G in the hub frame
R_b, as SDT's ``main`` does; ``model.at(point)`` writes it at another point.
The python-control ``StateSpace`` objects are built on demand from the
structured form, which stays available as ``model.structure``.
"""

from __future__ import annotations

from functools import cached_property
from pathlib import Path
from typing import TYPE_CHECKING, Sequence, Union

import numpy as np

from .core.assembly import MassProperties, StructuredModel, mass_properties, structured_model, subtree_moments
from .core import realization
from .core.frequency import singular_values
from .core.points import resolve_point
from .core.ports import direct_matrices, direct_response, has_ports, inverse_matrices, inverse_response, ported_model
from .core.realization import mode_groups
from .core.reduction import minimal_structure
from .core.tree import FlatTree, flatten, identifier, place
from .description.schema import MAX_MAGNITUDE
from .errors import ModelError
from .threads import blas_kernel

if TYPE_CHECKING:
    import control
else:  # python-control (and the SciPy and matplotlib it imports) when a StateSpace is first made
    from ._lazy import LazyModule

    control = LazyModule("control")

__all__ = ["Model", "build_model", "Point", "RIGID_LABELS", "MAX_DENSE_STATES"]

#: Largest model turned into a dense ``StateSpace`` without being asked explicitly
#: (its A matrix takes 800 MB).
MAX_DENSE_STATES = 10_000

Point = Union[str, Sequence[float], np.ndarray]

#: The six rigid-body channel labels of SDT, followed by the hub's name.
RIGID_LABELS = ("Trans. X", "Trans. Y", "Trans. Z", "Rot. X", "Rot. Y", "Rot. Z")
_ACCEL = ("accel_x", "accel_y", "accel_z", "ang_accel_x", "ang_accel_y", "ang_accel_z")
_FORCE = ("force_x", "force_y", "force_z", "torque_x", "torque_y", "torque_z")


@blas_kernel
def build_model(spacecraft, at: Point = "G") -> Model:
    """Build the linear dynamics model of a spacecraft.

    Parameters
    ----------
    spacecraft : Spacecraft or str or Path
        A validated description, or a YAML / SDT ``.m`` file to load.
    at : str or array_like, optional
        Reference point of the model, in the hub frame R_b: ``"G"`` (the
        assembly's centre of mass, the default, as SDT), ``"O"`` (the hub's
        reference point), ``"B"`` (the hub's centre of mass), the name or path
        of an appendage (its anchoring point P), or coordinates ``[x, y, z]``
        from O (m).

    Returns
    -------
    Model

    Examples
    --------
    >>> from satdyn import Spacecraft, Hub, Inertia
    >>> sc = Spacecraft(hub=Hub(name="Platform", mass=100.0, inertia=Inertia(xx=10, yy=10, zz=10)))
    >>> build_model(sc).channels[:2]
    ('Trans. X Platform', 'Trans. Y Platform')
    """
    if isinstance(spacecraft, (str, Path)):
        from .description.loading import load

        spacecraft = load(spacecraft)
    tree = place(*flatten(spacecraft))
    moments = subtree_moments(tree)
    props = mass_properties(tree, moments)
    structure = ported_model(tree) if has_ports(tree) else structured_model(tree, np.zeros(3), moments)
    model = Model(spacecraft, tree, props, structure, "O")
    model._check_definite()
    return model.at(at)


class Model:
    """The linear dynamics model of a spacecraft at a reference point.

    Use :func:`build_model` to make one.

    Attributes
    ----------
    name : str
        Name of the spacecraft.
    total_mass : float
        Total mass (kg), SDT's ``TotalMass``.
    total_cg : ndarray, shape (3,)
        Centre of mass G of the assembly in R_b, from O (m), SDT's ``TotalCg``.
    inertia_at_cg : ndarray, shape (3, 3)
        Inertia of the assembly (all bodies rigid) at G in R_b (kg m^2).
    reference_point : ndarray, shape (3,)
        Point the model is written at, in R_b from O (m).
    channels : tuple of str
        SDT's channel labels (``liste_IOs``): ``Trans. X <hub>`` ... ``Rot. Z <hub>``,
        then ``Joint: <appendage>/<parent>`` for each revolute joint.
    structure : StructuredModel
        The structured direct model (mass matrix, modal and gyroscopic terms).
    """

    def __init__(self, spacecraft, tree: FlatTree, props: MassProperties, structure: StructuredModel,
                 point_label: str):
        self.spacecraft = spacecraft
        self.tree = tree
        self._props = props
        self.structure = structure
        self.point_label = point_label

    # ---------------------------------------------------------- mass properties
    @property
    def name(self) -> str:
        return self.spacecraft.name or self.tree.hub_name

    @property
    def total_mass(self) -> float:
        return self._props.mass

    @property
    def total_cg(self) -> np.ndarray:
        return self._props.cg.copy()

    @property
    def inertia_at_cg(self) -> np.ndarray:
        return self._props.inertia.copy()

    @property
    def hub_cg(self) -> np.ndarray:
        """Centre of mass B of the hub in R_b, from O (m)."""
        return self.tree.cg[0].copy()

    @property
    def reference_point(self) -> np.ndarray:
        return self.structure.point.copy()

    # ---------------------------------------------------------- channels
    @cached_property
    def channels(self) -> tuple[str, ...]:
        return channel_labels(self.tree.topology)

    @cached_property
    def _joint_ids(self) -> tuple[str, ...]:
        return _unique_ids([identifier(p.split("/", 1)[-1]) for p in self.tree.joint_paths])

    @property
    def acceleration_names(self) -> tuple[str, ...]:
        """Signal names of the accelerations (direct inputs, inverse outputs)."""
        return _ACCEL + tuple(f"joint_accel_{j}" for j in self._joint_ids)

    @property
    def force_names(self) -> tuple[str, ...]:
        """Signal names of the forces (direct outputs, inverse inputs)."""
        return _FORCE + tuple(f"joint_torque_{j}" for j in self._joint_ids)

    @cached_property
    def state_names(self) -> tuple[str, ...]:
        """Names of the states of the full realisation.

        Per flexible body its modal coordinates then their rates
        (``<body>_eta<k>``, ``<body>_deta<k>``); then the gyroscopic
        integrators: ``<top>_gyro_x``, ``<top>_gyro_y`` per spinning top, or
        ``gyro_<j>`` when the tops' momenta cancel in some direction and
        fewer integrators than two per top realise G/s exactly; then, for a
        joint with a spring or a damper, ``joint_angle_<appendage>`` (with a
        spring) and ``joint_rate_<appendage>`` (rad, rad/s).
        """
        return self._state_names(self.structure, np.arange(self.structure.omega.shape[-1]))

    def _state_names(self, sm: StructuredModel, origin: np.ndarray) -> tuple[str, ...]:
        ids = _unique_ids([identifier(p.split("/", 1)[-1]) for p in self.tree.paths])
        if has_ports(self.tree):  # a flexible tree with ports: two integrators per top, internal channels
            names = []
            structured = getattr(self.structure, "extended", self.structure)
            for body, idx in mode_groups(structured):
                names += [f"{ids[body]}_eta{k + 1}" for k in range(len(idx))]
                names += [f"{ids[body]}_deta{k + 1}" for k in range(len(idx))]
            for body in self.tree.spinner_body:
                names += [f"{ids[body]}_gyro_x", f"{ids[body]}_gyro_y"]
            names += [f"joint_{what}_{self._joint_ids[j]}" for j, what in structured.spring_states]
            internal = [identifier(label) for label in getattr(self.structure, "internal_labels", ())]
            names += [f"q_{i}" for i in internal] + [f"dq_{i}" for i in internal]
            return tuple(names)
        number = {}  # original mode -> its rank k within its body
        for body, idx in mode_groups(self.structure):
            number.update({int(m): k + 1 for k, m in enumerate(idx)})
        names, shared = [], 0
        for body, idx in mode_groups(sm):
            eta, deta = [], []
            for m in idx:
                if origin[m] >= 0:
                    eta.append(f"{ids[body]}_eta{number[int(origin[m])]}")
                    deta.append(f"{ids[body]}_deta{number[int(origin[m])]}")
                else:  # a combination of identical modes of several bodies
                    shared += 1
                    eta.append(f"shared_eta{shared}")
                    deta.append(f"shared_deta{shared}")
            names += eta + deta
        for j, body in enumerate(sm.gyro_body):
            names += ([f"{ids[body]}_gyro_x", f"{ids[body]}_gyro_y"] if body >= 0
                      else [f"gyro_{2 * j + 1}", f"gyro_{2 * j + 2}"])
        names += [f"joint_{what}_{self._joint_ids[j]}" for j, what in sm.spring_states]
        return tuple(names)

    def _realisation(self, minimal: bool) -> tuple[StructuredModel, tuple[str, ...]]:
        """The structure to realise and its state names (minimal: :func:`~satdyn.core.reduction.minimal_structure`)."""
        if not minimal:
            return self.structure, self.state_names
        sm, origin = minimal_structure(self.structure)
        return sm, self._state_names(sm, origin)

    # ---------------------------------------------------------- models
    @blas_kernel
    def direct_model(self, minimal: bool = False, max_states: int | None = MAX_DENSE_STATES) -> control.StateSpace:
        """The direct dynamics model: accelerations at the reference point -> forces.

        Inputs are ``[a_R; dw/dt; joint accelerations]`` (m/s^2, rad/s^2),
        outputs ``[F; T_R; joint torques]`` (N, N m), both in R_b and in the
        order of :attr:`channels`. SDT's ``DynamicModel``.

        Parameters
        ----------
        minimal : bool
            Return a minimal realisation (as SDT's ``main`` does), computed on
            the structure (:mod:`satdyn.core.reduction`): modes that no input
            excites go, identical modes of identical appendages are combined
            (states ``shared_eta<j>``), the other states keep their names.
        max_states : int or None
            Refuse to form a dense model with more states than this (``None``:
            no limit). Large models answer :meth:`frequency_response`, :meth:`evalfr`
            and :meth:`singular_values` without one.
        """
        structural = minimal and not has_ports(self.tree)
        matrices, states = self._matrices("direct", structural, max_states)
        sys = control.ss(*matrices, inputs=list(self.acceleration_names), outputs=list(self.force_names),
                         states=list(states) or None, name=f"{identifier(self.name)}_direct")
        return _minimal(sys) if minimal and not structural else sys

    @blas_kernel
    def inverse_model(self, minimal: bool = False, max_states: int | None = MAX_DENSE_STATES, *,
                      points: Sequence = (), attitude: bool = False) -> control.StateSpace:
        """The inverse dynamics model: forces at the reference point -> accelerations.

        The exact inverse of :meth:`direct_model` (SDT's ``InverseTotalModel``),
        with the same states. Its poles are the modes of the free-floating
        spacecraft.

        Parameters
        ----------
        points : sequence, optional
            Extra outputs: the linear and angular accelerations (R_b) of points, each a port of a
            flexible body (``"Mast/tip"``), a body's name (its anchor) or ``(body, [x, y, z])`` (a
            point of a rigid body, in its frame from its anchor); labelled ``Trans. X <point>`` ...
            ``Rot. Z <point>`` (see :mod:`satdyn.outputs`).
        attitude : bool, optional
            Add the hub's rate and small-angle attitude (``Rate X <hub>``, ``Angle X <hub>``),
            the integrals of its angular acceleration.
        """
        if points or attitude:
            self._check_dense(max_states, self.structure.n_states)
            from .outputs import inverse_with_outputs

            sys = inverse_with_outputs(self, points, attitude)
            if minimal:
                labels, sys = sys.output_labels_sdt, _minimal(sys)
                sys.output_labels_sdt = labels
            return sys
        structural = minimal and not has_ports(self.tree)
        matrices, states = self._matrices("inverse", structural, max_states)
        sys = control.ss(*matrices, inputs=list(self.force_names), outputs=list(self.acceleration_names),
                         states=list(states) or None, name=f"{identifier(self.name)}_inverse")
        return _minimal(sys) if minimal and not structural else sys

    @cached_property
    def _io(self) -> tuple[np.ndarray, np.ndarray]:
        """The direct model's (B, C), shared by the dense direct and inverse models (states x channels)."""
        return realization.io_matrices(self.structure)

    def _matrices(self, model: str, structural: bool = False, max_states: int | None = None):
        """(A, B, C, D) of the direct or inverse model and its state names, without python-control.

        ``structural``: the minimal realisation computed on the structure
        (:func:`~satdyn.core.reduction.minimal_structure`; trees without ports).
        """
        if structural:
            sm, states = self._realisation(True)
            self._check_dense(max_states, sm.n_states)
            return (realization.direct_matrices if model == "direct" else realization.inverse_matrices)(sm), states
        self._check_dense(max_states, self.structure.n_states)
        return self._dense_matrices(model), self.state_names

    def _dense_matrices(self, model: str) -> tuple[np.ndarray, ...]:
        """(A, B, C, D) of the direct or inverse model; without ports, B and C are built once for both."""
        sm = self.structure
        if has_ports(self.tree):
            return direct_matrices(sm) if model == "direct" else inverse_matrices(sm)
        if model == "direct":
            return (realization.state_matrix(sm), *self._io, sm.feedthrough)
        return realization.inverse_matrices(sm, self._io)

    def _check_dense(self, max_states: int | None, nx: int) -> None:
        if max_states is None or nx <= max_states:
            return
        gib = nx * nx * 8 / 2**30
        raise ModelError(
            f"a dense state-space model of {self.name!r} would have {nx:,} states: its A matrix alone "
            f"needs {gib:,.1f} GiB. Use model.frequency_response(omega) or model.singular_values(omega), "
            f"which work on the structured form (model.structure), or pass max_states=None to build it anyway"
        )

    # ---------------------------------------------------------- frequency responses
    def point_response(self, omega, points: Sequence) -> np.ndarray:
        """Accelerations of points (see :meth:`inverse_model`) per unit force at the reference point.

        Returns an array (6 x len(points), channels, len(omega)), from the structured form.
        """
        from .outputs import point_response

        return point_response(self, omega, points)

    def frequency_response(self, omega, model: str = "inverse") -> control.FrequencyResponseData:
        """Frequency response of the direct or inverse model, computed on the structured form.

        The same meaning as python-control's ``sys.frequency_response(omega)``:
        a ``control.FrequencyResponseData`` with the models' signal names
        (``.frdata[i, j, k]`` is the gain from input j to output i at
        ``omega[k]``; ``control.bode_plot`` and :func:`satdyn.analysis.sigma_plot`
        accept it). No state matrix is formed, so it works at any size.

        Parameters
        ----------
        omega : array_like
            Angular frequencies (rad/s).
        model : {"inverse", "direct"}

        Examples
        --------
        >>> from satdyn import Spacecraft, Hub, Inertia
        >>> m = build_model(Spacecraft(hub=Hub(name="Hub", mass=2.0, inertia=Inertia(xx=1, yy=1, zz=1))))
        >>> fr = m.frequency_response([1.0, 10.0])
        >>> fr.frdata[0, 0], fr.input_labels[0], fr.output_labels[0]
        (array([0.5+0.j, 0.5+0.j]), 'force_x', 'accel_x')
        """
        omega = np.atleast_1d(np.asarray(omega, dtype=float))
        inputs, outputs = self._signals(model)
        return control.frd(self.evalfr(1j * omega, model), omega, inputs=list(inputs), outputs=list(outputs),
                           name=f"{identifier(self.name)}_{model}")

    def evalfr(self, s, model: str = "inverse") -> np.ndarray:
        """The direct or inverse model's transfer matrix at complex frequencies ``s`` (python-control's ``evalfr``).

        Parameters
        ----------
        s : complex or array_like of complex
            Laplace variables (rad/s); ``1j * omega`` on the imaginary axis.
        model : {"inverse", "direct"}

        Returns
        -------
        ndarray of complex, shape (n, n, len(s))
            Outputs, inputs, frequencies (never squeezed), channels in the
            order of :attr:`channels`: what ``frequency_response(omega).frdata``
            holds for ``s = 1j * omega``.

        Examples
        --------
        >>> from satdyn import Spacecraft, Hub, Inertia
        >>> m = build_model(Spacecraft(hub=Hub(name="Hub", mass=2.0, inertia=Inertia(xx=1, yy=1, zz=1))))
        >>> m.evalfr(1j)[0, 0]
        array([0.5+0.j])
        """
        return np.moveaxis(_response(self.structure, s, model), -3, -1)

    def poles(self, model: str = "inverse") -> np.ndarray:
        """Poles of the inverse (default) or direct model, as python-control's ``sys.poles()``.

        The inverse model's poles are the modes of the free-floating
        spacecraft; the direct model's are those of the cantilevered
        appendages and its gyroscopic integrators (at 0).
        """
        a = (inverse_matrices if model == "inverse" else direct_matrices)(self._structure_for(model))[0]
        return np.linalg.eigvals(a) if a.size else np.zeros(0, dtype=complex)

    def damp(self, model: str = "inverse") -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """``(wn, zeta, poles)`` as python-control's ``damp`` returns them (nothing is printed).

        ``wn = |p|`` (rad/s), ``zeta = -Re(p) / |p|``; for the printed table of
        MATLAB's ``damp`` use ``satdyn.analysis.modes_table(model.inverse_model())``.
        """
        p = self.poles(model)
        wn = np.abs(p)
        with np.errstate(divide="ignore", invalid="ignore"):
            zeta = np.where(wn > 0, -p.real / np.where(wn > 0, wn, 1.0), -1.0)
        return wn, zeta, p

    def _structure_for(self, model: str) -> StructuredModel:
        if model not in ("inverse", "direct"):
            raise ValueError(f"model must be 'inverse' or 'direct'; got {model!r}")
        return self.structure

    def _signals(self, model: str) -> tuple[tuple[str, ...], tuple[str, ...]]:
        """(inputs, outputs) of the inverse or direct model."""
        self._structure_for(model)
        return ((self.force_names, self.acceleration_names) if model == "inverse"
                else (self.acceleration_names, self.force_names))

    def default_omega(self, n: int = 2000) -> np.ndarray:
        """A log grid of ``n`` frequencies (rad/s) a decade beyond the modal frequencies on each side."""
        scales = np.concatenate([self.structure.omega, np.abs(self.structure.gyro_momentum)])
        scales = scales[scales > 0]
        lo, hi = (np.log10(scales.min()) - 1, np.log10(scales.max()) + 1) if len(scales) else (-2, 2)
        return np.logspace(np.floor(lo), np.ceil(hi), n)

    def singular_values(self, omega, model: str = "inverse") -> np.ndarray:
        """Singular values of the frequency response, shape (n, len(omega)), largest first."""
        return np.moveaxis(_singular_values(self.structure, omega, model), -2, -1)

    @property
    def mass_matrix(self) -> np.ndarray:
        """The rigid mass matrix (all bodies rigid) at the reference point, (6+Nr)^2."""
        return self.structure.mass_matrix.copy()

    # ---------------------------------------------------------- transport
    def point(self, at: Point) -> np.ndarray:
        """Coordinates in R_b (from O) of a named point or of given coordinates (m).

        ``"G"``, ``"O"``, ``"B"`` or the hub's name (its centre of mass B), an
        appendage's name or path (its anchoring point P), or ``[x, y, z]``;
        see :func:`satdyn.core.points.resolve_point`.
        """
        ref = resolve_point(self.tree.topology, at)
        if ref.kind == "G":
            return self.total_cg
        if ref.kind == "O":
            return np.zeros(3)
        if ref.kind == "B":
            return self.hub_cg
        if ref.kind == "anchor":
            return self.tree.anchor[ref.body].copy()
        p = ref.coordinates
        if np.abs(p).max() > MAX_MAGNITUDE:
            raise ModelError(f"a reference point is outside the numeric domain (coordinates up to "
                             f"{MAX_MAGNITUDE:g} m); got [{', '.join(f'{v:.6g}' for v in p.ravel())}]")
        return p.reshape(3).copy()

    def at(self, at: Point) -> Model:
        """The same model written at another point (eq. 2.1): a new :class:`Model`."""
        label = resolve_point(self.tree.topology, at).label
        return Model(self.spacecraft, self.tree, self._props, self.structure.at(self.point(at)), label)

    # ---------------------------------------------------------- checks
    def _check_definite(self) -> None:
        """Refuse models SDT would return with NaNs or unstable poles (its FAQ)."""
        d = self.structure.feedthrough
        scale = max(np.abs(np.diag(d)).max(), 1e-300)
        eig, vec = np.linalg.eigh(0.5 * (d + d.T))
        if eig[0] > 1e-12 * scale:
            return
        channel = self.channels[int(np.argmax(np.abs(vec[:, 0])))]
        raise ModelError(
            f"the residual mass matrix is singular or too ill-conditioned to invert (smallest eigenvalue "
            f"{eig[0]:.3g}, largest {eig[-1]:.3g}): almost nothing has mass or inertia along channel {channel!r}"
            + ("; a revolute joint must carry inertia about its axis" if channel.startswith("Joint") else "")
        )

    def __repr__(self) -> str:
        return (f"<Model {self.name!r}: {len(self.channels)} channels, {self.structure.n_states} states, "
                f"at {self.point_label}>")

    def _repr_html_(self) -> str:
        """Mass properties, channels and the realisation, for Jupyter (no matrices)."""
        import html

        def vec(v):
            return "[" + ", ".join(f"{x:.4g}" for x in v) + "]"

        s = self.structure
        rows = [("total mass", f"{self.total_mass:.6g} kg"), ("centre of mass G", vec(self.total_cg) + " m"),
                ("inertia at G", "<br>".join(vec(r) for r in self.inertia_at_cg) + " kg m<sup>2</sup>"),
                ("written at", f"{html.escape(self.point_label)} = {vec(self.reference_point)} m"),
                ("states", f"{s.n_states} ({s.omega.shape[-1]} cantilevered modes, "
                           f"{2 * s.gyro_momentum.shape[-1]} gyroscopic integrators, "
                           f"{len(s.spring_states)} joint-spring states)")]
        channels = "".join(f"<li>{html.escape(c)} <code>{a}</code> / <code>{f}</code></li>"
                           for c, a, f in zip(self.channels, self.acceleration_names, self.force_names))
        table = "".join(f"<tr><th style='text-align:left'>{k}</th><td>{v}</td></tr>" for k, v in rows)
        return (f"<p><b>Model {html.escape(self.name)}</b></p><table>{table}</table>"
                f"<p>Channels (SDT label, acceleration / force signal):</p><ol>{channels}</ol>")


def channel_labels(topology) -> tuple[str, ...]:
    """SDT's channel labels (``liste_IOs``) of a tree, in model order."""
    return tuple(f"{label} {topology.hub_name}" for label in RIGID_LABELS) + topology.joint_labels


@blas_kernel
def _response(structure: StructuredModel, s, model: str) -> np.ndarray:
    """The model at complex frequencies ``s`` (F,) or (*batch, F): shape (*batch, F, n, n)."""
    s = np.atleast_1d(np.asarray(s, dtype=complex))
    if s.ndim != 1 and s.shape[:-1] != structure.batch_shape:
        raise ValueError(f"frequencies must be a 1-D array (rad/s); got shape {s.shape}")
    if model == "inverse":
        return inverse_response(structure, s)
    if model == "direct":
        return direct_response(structure, s)
    raise ValueError(f"model must be 'inverse' or 'direct'; got {model!r}")


@blas_kernel
def _singular_values(structure: StructuredModel, omega, model: str) -> np.ndarray:
    """Singular values (..., F, n), largest first; the inverse model's are 1/sigma of the direct one's."""
    s = 1j * np.asarray(omega, dtype=float)
    if model == "inverse":
        return 1.0 / singular_values(_response(structure, s, "direct"))[..., ::-1]
    return singular_values(_response(structure, s, model))


def _unique_ids(ids: list[str]) -> tuple[str, ...]:
    seen: dict[str, int] = {}
    out = []
    for i in ids:
        if i in seen:
            seen[i] += 1
            out.append(f"{i}_{seen[i]}")
        else:
            seen[i] = 1
            out.append(i)
    return tuple(out)


def _minimal(sys: control.StateSpace) -> control.StateSpace:
    """A minimal realisation that keeps the signal names (MATLAB's tolerance, see analysis.minreal)."""
    from .analysis.algebra import minreal

    return minreal(sys)

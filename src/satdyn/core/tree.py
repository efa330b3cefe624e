"""Flatten a spacecraft description into arrays, once.

Flattening splits a description in two:

* a :class:`Topology`: the bodies (hub first, depth-first pre-order), their
  parents, the revolute joints in SDT's channel order, which bodies carry
  modes or spinning tops — what does not change when numbers change;
* a :class:`LocalData`: every number of the description in the body's own
  frame (anchors, orientations, joint angles, masses, centres of mass,
  inertias, modal data, spin rates), each array with optional leading batch
  dimensions so that K configurations or parameter samples are one array.

:func:`place` then computes the :class:`FlatTree`: positions, rotations and
mass properties in the hub frame R_b, level by level of the tree, vectorised
over the bodies of a level and over the batch.

Joints are numbered in SDT's order: depth-first post-order, i.e. the joints
inside an appendage's sub-assembly come before that appendage's own joint
(the SpaceRoboticArm listing of the guide, section 3.8).
"""

from __future__ import annotations

import gc
import math
from contextlib import contextmanager
from dataclasses import dataclass, field, replace
from itertools import chain

import numpy as np

from ..kinematics import skew
from .locations import Locations

__all__ = ["Topology", "LocalData", "FlatTree", "flatten", "place", "identifier", "rotations", "bulk_allocation"]


#: Objects left by a :func:`bulk_allocation` block above which they go to the oldest generation at once.
PROMOTE_AFTER = 50_000


@contextmanager
def bulk_allocation():
    """Pause the cyclic garbage collector while many small objects are created.

    Building tens of thousands of description objects or rows otherwise
    triggers collections whose cost grows with everything alive, which makes
    the work grow faster than linearly with the number of bodies.

    On leaving, the objects made are moved to the collector's oldest generation
    (``gc.freeze()`` then ``gc.unfreeze()``, which moves without visiting): they
    are long-lived (a description, a flattened tree), and the young-generation
    collections that would otherwise visit them all once or twice right after
    the block cost as much as a third of validating a large description. They
    are collected as usual by the next full collection. Objects of the caller
    still young at that point are promoted with them, as surviving a collection
    would have done. This is done only after a block that left more than
    :data:`PROMOTE_AFTER` new objects: a small build (a model in a loop) leaves the
    collector as it found it, so that garbage of the caller made between builds is
    collected young as usual. Where the process keeps objects frozen itself
    (``gc.get_freeze_count() > 0``), nothing is moved: unfreezing would release them.
    """
    enabled = gc.isenabled()
    gc.disable()
    try:
        yield
    finally:
        if gc.get_count()[0] > PROMOTE_AFTER and gc.get_freeze_count() == 0:
            gc.freeze()
            gc.unfreeze()
        if enabled:
            gc.enable()


def identifier(text: str) -> str:
    """A python-control signal name made of a label: letters, digits, '_' only.

    A sign that starts a word keeps its meaning (``"Wing +Y"`` -> ``Wing_plus_Y``,
    ``"Wing -Y"`` -> ``Wing_minus_Y``), so that mirror-image appendages get
    names that say which is which; other characters become ``_``.

    Examples
    --------
    >>> identifier("Wing -Y"), identifier("Solar-Array #2"), identifier("A+B")
    ('Wing_minus_Y', 'Solar_Array_2', 'A_plus_B')
    """
    chars = []
    for k, c in enumerate(text):
        before = text[k - 1] if k else " "
        after = text[k + 1] if k + 1 < len(text) else " "
        if c == "+":
            c = "_plus_"
        elif c == "-" and not before.isalnum() and after.isalnum():
            c = "_minus_"
        elif not c.isalnum():
            c = "_"
        chars.append(c)
    out = "".join(chars)
    while "__" in out:
        out = out.replace("__", "_")
    out = out.strip("_") or "body"
    return out if not out[0].isdigit() else "_" + out


@dataclass(frozen=True)
class Topology:
    """The structure of a tree of bodies.

    Attributes
    ----------
    names, paths : tuple of str
        Body names and their paths from the hub (``Platform/CMG #1/Wheel``).
    loc : tuple of tuple
        Description path of each body's appendage (``("appendages", 0, "body",
        "appendages", 1)``; ``()`` for the hub).
    parent : ndarray of int, shape (nb,)
        Index of each body's parent (-1 for the hub).
    levels : tuple of ndarray
        Body indices at each depth (levels[0] is the hub).
    kind : tuple of str
        ``hub``, ``rigid``, ``flexible``, ``spinner`` or ``assembly``.
    revolute : ndarray of bool, shape (nb,)
    joint_chain : tuple of tuple of int
        For each body, the joints it moves with (its own included), root first.
    joint_body : ndarray of int, shape (nj,)
        The body each joint carries, in SDT channel order.
    joint_labels, joint_paths : tuple of str
    mode_body : ndarray of int, shape (nm,)
        Body of each mode (modes of a body are contiguous).
    mode_at_cg : ndarray of bool, shape (nm,)
        The participation factors were given at the centre of mass (L_A).
    spinner_body : ndarray of int, shape (ns,)
    joint_stiffness, joint_damping : ndarray, shape (nj,)
        Spring and damper of each revolute joint, in parallel with its
        actuator (N m/rad, N m s/rad; 0 for a free joint). Not batch parameters.
    port_body : ndarray of int, shape (np,)
        The flexible body of each port (ports of a body are contiguous).
    port_names, port_paths : tuple of str
        Port names and their paths (``Platform/Mast/tip``).
    port_mode : ndarray of int, shape (nr,)
        For each row of ``port_shapes``: the mode (index into the modes) it belongs to;
        the rows of port k are those where ``port_row == k``.
    port_row : ndarray of int, shape (nr,)
    attach_port : ndarray of int, shape (nb,)
        The port each body is attached at (-1: at a point of a rigid parent).
    """

    names: tuple[str, ...]
    paths: tuple[str, ...]
    loc: tuple[tuple, ...]
    parent: np.ndarray
    levels: tuple[np.ndarray, ...]
    kind: tuple[str, ...]
    revolute: np.ndarray
    joint_chain: tuple[tuple[int, ...], ...]
    joint_body: np.ndarray
    joint_labels: tuple[str, ...]
    joint_paths: tuple[str, ...]
    mode_body: np.ndarray
    mode_at_cg: np.ndarray
    spinner_body: np.ndarray
    joint_stiffness: np.ndarray = field(default_factory=lambda: np.zeros(0))
    joint_damping: np.ndarray = field(default_factory=lambda: np.zeros(0))
    port_body: np.ndarray = field(default_factory=lambda: np.zeros(0, dtype=int))
    port_names: tuple[str, ...] = ()
    port_paths: tuple[str, ...] = ()
    port_mode: np.ndarray = field(default_factory=lambda: np.zeros(0, dtype=int))
    port_row: np.ndarray = field(default_factory=lambda: np.zeros(0, dtype=int))
    attach_port: np.ndarray | None = None

    @property
    def n_ports(self) -> int:
        return len(self.port_body)

    @property
    def hub_name(self) -> str:
        return self.names[0]

    @property
    def n_bodies(self) -> int:
        return len(self.names)

    @property
    def n_joints(self) -> int:
        return len(self.joint_body)

    @property
    def n_modes(self) -> int:
        return len(self.mode_body)

    @property
    def n_spinners(self) -> int:
        return len(self.spinner_body)

    def body_index(self, name: str) -> int:
        """Index of the body named ``name`` or with path ``name``; unique names only."""
        if name in self.paths:
            return self.paths.index(name)
        hits = [i for i, n in enumerate(self.names) if n == name]
        if len(hits) == 1:
            return hits[0]
        if hits:
            options = ", ".join(self.paths[i] for i in hits)
            raise KeyError(f"{name!r} names several bodies ({options}); give its path")
        raise KeyError(name)


@dataclass(frozen=True)
class LocalData:
    """The numbers of a description, in each body's own frame.

    Every array may have leading batch dimensions ``B``; the shapes below are
    for ``B = ()``. Vectors of a body are in its parent's frame (anchor,
    orientation) or in its own frame (the rest).

    Attributes
    ----------
    anchor : (nb, 3)
        P from the parent's origin, in the parent frame (the hub's is 0).
    orientation : (nb, 3, 3)
        TM (the hub's is the identity).
    joint_axis : (nb, 3)
        Unit joint axis in the body frame.
    joint_angle : (nb,)
        Joint configuration (deg), also the locked angle of a clamped joint.
    mass : (nb,)
    cg : (nb, 3)
        Centre of mass from P in the body frame.
    inertia : (nb, 3, 3)
        At the centre of mass, in the body frame.
    participation : (nm, 6)
        As given (L_P, or L_A where ``Topology.mode_at_cg``).
    omega, zeta : (nm,)
    spin_rate, spin_inertia : (ns,)
    port_point : (np, 3)
        Each port's point C from its body's anchor P, in the body frame (m).
    port_shapes : (nr, 6)
        Psi_C^T: one row per (port, mode), the motion of C per unit modal coordinate (body frame).
    port_flexibility : (np, 6, 6)
        Static flexibility at C (body frame); zero where not given.
    """

    anchor: np.ndarray
    orientation: np.ndarray
    joint_axis: np.ndarray
    joint_angle: np.ndarray
    mass: np.ndarray
    cg: np.ndarray
    inertia: np.ndarray
    participation: np.ndarray
    omega: np.ndarray
    zeta: np.ndarray
    spin_rate: np.ndarray
    spin_inertia: np.ndarray
    port_point: np.ndarray = field(default_factory=lambda: np.zeros((0, 3)))
    port_shapes: np.ndarray = field(default_factory=lambda: np.zeros((0, 6)))
    port_flexibility: np.ndarray = field(default_factory=lambda: np.zeros((0, 6, 6)))

    #: Number of trailing (per-item) dimensions of each array.
    CORE = {"anchor": 2, "orientation": 3, "joint_axis": 2, "joint_angle": 1, "mass": 1, "cg": 2, "inertia": 3,
            "participation": 2, "omega": 1, "zeta": 1, "spin_rate": 1, "spin_inertia": 1,
            "port_point": 2, "port_shapes": 2, "port_flexibility": 3}

    @property
    def batch_shape(self) -> tuple[int, ...]:
        """The batch shape all arrays broadcast to (arrays that do not vary keep no batch dimension)."""
        return np.broadcast_shapes(*(getattr(self, name).shape[:getattr(self, name).ndim - core]
                                     for name, core in self.CORE.items()))

    def expanded(self, shape: tuple[int, ...], names) -> LocalData:
        """A copy where the arrays ``names`` have the batch shape ``shape`` (writable); others are shared."""
        changes = {}
        for name in names:
            a = getattr(self, name)
            core = self.CORE[name]
            changes[name] = np.array(np.broadcast_to(a, tuple(shape) + a.shape[a.ndim - core:]))
        return replace(self, **changes)


@dataclass(frozen=True)
class FlatTree:
    """A tree placed in the hub frame R_b: every vector and tensor in R_b, from O.

    Arrays have the batch shape ``B`` of the :class:`LocalData` they come from
    in front; the shapes below are for ``B = ()``.

    Attributes
    ----------
    topology : Topology
    rotation : (nb, 3, 3)
        Body frame in R_b (columns are the body axes).
    anchor : (nb, 3)
        Anchoring point of each body (the hub's is O).
    mass : (nb,)
    cg : (nb, 3)
    inertia : (nb, 3, 3)
        At each body's centre of mass.
    joint_axis : (nj, 3)
        Unit joint axes, in SDT channel order.
    mode_participation : (nm, 6)
        L_P of each mode at its body's anchor, projected in R_b.
    omega, zeta : (nm,)
    spinner_momentum : (ns,)
        h = I_w Omega about each spinning top's z axis (N m s).
    port_point : (np, 3)
        Each port's point C in R_b, from O.
    port_shapes : (nr, 6)
        Psi_C^T of each (port, mode) row, projected in R_b.
    port_flexibility : (np, 6, 6)
        Static flexibility at C, in R_b.
    """

    topology: Topology
    rotation: np.ndarray
    anchor: np.ndarray
    mass: np.ndarray
    cg: np.ndarray
    inertia: np.ndarray
    joint_axis: np.ndarray
    mode_participation: np.ndarray
    omega: np.ndarray
    zeta: np.ndarray
    spinner_momentum: np.ndarray
    port_point: np.ndarray = field(default_factory=lambda: np.zeros((0, 3)))
    port_shapes: np.ndarray = field(default_factory=lambda: np.zeros((0, 6)))
    port_flexibility: np.ndarray = field(default_factory=lambda: np.zeros((0, 6, 6)))

    def __repr__(self) -> str:
        batch = f", batch {self.batch_shape}" if self.batch_shape else ""
        return (f"<FlatTree {self.topology.hub_name!r}: {self.topology.n_bodies} bodies, {self.topology.n_joints} "
                f"joints, {self.topology.n_modes} modes, {self.topology.n_spinners} spinning tops{batch}>")

    def __getattr__(self, name):  # the topology's attributes read through the tree
        if name == "topology":
            raise AttributeError(name)
        return getattr(self.topology, name)

    @property
    def batch_shape(self) -> tuple[int, ...]:
        return self.mass.shape[:-1]


# --------------------------------------------------------------------------- flatten


def flatten(spacecraft) -> tuple[Topology, LocalData]:
    """Split a validated :class:`~satdyn.description.Spacecraft` into topology and numbers.

    The description is read through attributes only (``hub``, ``appendages``,
    ``body.type`` ...), so this module does not depend on pydantic.
    """
    with bulk_allocation():
        return _flatten(spacecraft)


def _flatten(spacecraft) -> tuple[Topology, LocalData]:
    b = _Builder()
    hub = spacecraft.hub
    b.add("hub", hub.name, hub.name, (), -1, 0, None, hub, np.zeros(3), np.eye(3))
    b.visit(spacecraft.appendages, parent=0, depth=1, chain=())
    return b.result()


class _Builder:
    def __init__(self) -> None:
        self.rows: list[dict] = []
        self.joints: list[dict] = []  # in post-order
        self.modes: list[tuple[int, object]] = []
        self.spinners: list[tuple[int, object]] = []
        self.ports: list[tuple[int, object, str]] = []  # (body, port, path)
        self.mode_start: dict[int, int] = {}
        self.n_modes = 0  # modes of the bodies in self.modes (a running count: the build stays linear)

    def add(self, kind, name, path, loc, parent, depth, joint, mass_data, anchor, orientation, chain=(), port=-1):
        # plain Python numbers here, converted to arrays in bulk by result()
        revolute = joint is not None and joint.type == "revolute"
        i = mass_data.inertia
        self.rows.append({
            "kind": kind, "name": name, "path": path, "loc": loc, "parent": parent, "depth": depth,
            "chain": list(chain), "revolute": revolute,
            "axis": getattr(joint, "axis", (0.0, 0.0, 1.0)),
            "angle": float(getattr(joint, "angle", 0.0)),   # a locked (clamped) joint keeps its angle too
            "anchor": anchor, "orientation": orientation, "mass": float(mass_data.mass), "cg": mass_data.cg,
            "inertia": (i.xx, i.yy, i.zz, i.xy, i.xz, i.yz), "port": port,
        })
        return len(self.rows) - 1

    def visit(self, appendages, parent, depth, chain, ports=None) -> None:
        for i, app in enumerate(appendages):
            body = app.body
            here = i  # the appendage's index in its parent's list: Locations builds the path on demand
            path = f"{self.rows[parent]['path']}/{app.name}"
            token = None
            own = chain
            if app.joint.type == "revolute":
                token = {"label": f"Joint: {app.name}/{self.rows[parent]['name']}", "path": path,
                         "stiffness": float(app.joint.stiffness), "damping": float(app.joint.damping)}
                own = (*chain, id(token))
            mass_data = body.hub if body.type == "assembly" else body
            port, anchor = -1, app.anchor
            if ports is not None:  # on a port of a flexible parent: anchored at the port's point
                port = ports[app.port]
                anchor = self.ports[port][1].point
            index = self.add(body.type, app.name, path, here, parent, depth, app.joint, mass_data,
                             anchor, app.orientation, own, port)
            if token is not None:
                token["body"] = index
            if body.type == "assembly":
                self.visit(body.appendages, index, depth + 1, own)
            elif body.type == "flexible":
                self.mode_start[index] = self.n_modes
                self.modes.append((index, body))
                self.n_modes += body.modes.count
                if body.ports:
                    first = len(self.ports)
                    self.ports.extend((index, p, f"{path}/{p.name}") for p in body.ports)
                    names = {p.name: first + k for k, p in enumerate(body.ports)}
                    self.visit(body.appendages, index, depth + 1, own, names)
            elif body.type == "spinner":
                self.spinners.append((index, body))
            if token is not None:
                self.joints.append(token)  # after the sub-assembly's joints: post-order

    def result(self) -> tuple[Topology, LocalData]:
        rows = self.rows
        order = {id(tok): k for k, tok in enumerate(self.joints)}
        depth = np.array([r["depth"] for r in rows])
        nm = self.n_modes
        counts = np.array([len(b.modes.participation) for _, b in self.modes], dtype=int)
        topology = Topology(
            names=tuple(r["name"] for r in rows),
            paths=tuple(r["path"] for r in rows),
            loc=Locations(tuple(r["parent"] for r in rows), tuple(r["loc"] for r in rows)),
            parent=np.array([r["parent"] for r in rows], dtype=int),
            levels=_levels(depth),
            kind=tuple(r["kind"] for r in rows),
            revolute=np.array([r["revolute"] for r in rows], dtype=bool),
            joint_chain=tuple(tuple(map(order.__getitem__, r["chain"])) for r in rows),
            joint_body=np.array([t["body"] for t in self.joints], dtype=int),
            joint_labels=tuple(t["label"] for t in self.joints),
            joint_paths=tuple(t["path"] for t in self.joints),
            mode_body=np.repeat(np.array([i for i, _ in self.modes], dtype=int), counts),
            mode_at_cg=np.repeat(np.array([b.modes.reference == "cg" for _, b in self.modes], dtype=bool), counts),
            spinner_body=np.array([i for i, _ in self.spinners], dtype=int),
            joint_stiffness=np.array([t["stiffness"] for t in self.joints], dtype=float),
            joint_damping=np.array([t["damping"] for t in self.joints], dtype=float),
            port_body=np.array([b for b, _, _ in self.ports], dtype=int),
            port_names=tuple(p.name for _, p, _ in self.ports),
            port_paths=tuple(path for _, _, path in self.ports),
            port_mode=np.array([self.mode_start[b] + m for b, p, _ in self.ports for m in range(len(p.shapes[0]))],
                               dtype=int),
            port_row=np.array([k for k, (_, p, _) in enumerate(self.ports) for _ in range(len(p.shapes[0]))],
                              dtype=int),
            attach_port=np.array([r["port"] for r in rows], dtype=int),
        )
        local = LocalData(
            anchor=nested_floats([r["anchor"] for r in rows], (3,)),
            orientation=nested_floats([r["orientation"] for r in rows], (3, 3)),
            joint_axis=nested_floats([r["axis"] for r in rows], (3,)),
            joint_angle=np.array([r["angle"] for r in rows]),
            mass=np.array([r["mass"] for r in rows]),
            cg=nested_floats([r["cg"] for r in rows], (3,)),
            inertia=_tensors(nested_floats([r["inertia"] for r in rows], (6,))),
            participation=np.fromiter(chain.from_iterable(chain.from_iterable(b.modes.participation
                                                                              for _, b in self.modes)),
                                      float, count=6 * nm).reshape(nm, 6),
            omega=np.fromiter(chain.from_iterable(b.modes.frequencies for _, b in self.modes), float, count=nm),
            zeta=np.fromiter(chain.from_iterable(b.modes.damping for _, b in self.modes), float, count=nm),
            spin_rate=np.array([b.spin_rate for _, b in self.spinners], dtype=float),
            spin_inertia=np.array([b.spin_inertia for _, b in self.spinners], dtype=float),
            port_point=np.array([p.point for _, p, _ in self.ports], dtype=float).reshape(-1, 3),
            port_shapes=_port_rows(self.ports),
            port_flexibility=np.array([np.zeros((6, 6)) if p.flexibility is None else p.flexibility
                                       for _, p, _ in self.ports], dtype=float).reshape(-1, 6, 6),
        )
        return topology, local


def _levels(depth: np.ndarray) -> tuple[np.ndarray, ...]:
    """Body indices at each depth, in body order (one sort: a chain of N bodies has N levels)."""
    order = np.argsort(depth, kind="stable")
    return tuple(np.split(order, np.searchsorted(depth[order], np.arange(1, depth.max() + 1))))


def _port_rows(ports) -> np.ndarray:
    """(rows, 6): Psi_C^T of every port, stacked port by port."""
    blocks = [np.array(p.shapes, dtype=float).T for _, p, _ in ports]
    return np.concatenate(blocks, axis=0) if blocks else np.zeros((0, 6))


def nested_floats(items, shape: tuple[int, ...]) -> np.ndarray:
    """``np.array(items, dtype=float)`` for a sequence of equally shaped nested sequences of numbers.

    Equal values; one C-level pass over the numbers instead of numpy's parsing of every nested list,
    which dominates building a model of thousands of bodies.
    """
    flat = items
    for _ in shape:
        flat = chain.from_iterable(flat)
    count = len(items) * math.prod(shape)
    return np.fromiter(flat, float, count=count).reshape(len(items), *shape)


def _tensors(entries: np.ndarray) -> np.ndarray:
    """(n, 6) entries xx, yy, zz, xy, xz, yz -> (n, 3, 3) symmetric tensors."""
    t = np.empty((len(entries), 3, 3))
    for (i, j), k in zip(((0, 0), (1, 1), (2, 2), (0, 1), (0, 2), (1, 2)), range(6)):
        t[:, i, j] = t[:, j, i] = entries[:, k]
    return t


# --------------------------------------------------------------------------- place


def rotations(axis: np.ndarray, angle_deg: np.ndarray) -> np.ndarray:
    """Rodrigues rotations about unit ``axis`` (..., 3) by ``angle_deg`` (...): (..., 3, 3)."""
    k = skew(axis)
    theta = np.deg2rad(angle_deg)[..., None, None]
    # k @ k = a a^T - 1 for a unit axis
    outer = axis[..., :, None] * axis[..., None, :]
    c = np.cos(theta)
    return c * np.eye(3) + np.sin(theta) * k + (1.0 - c) * outer


def _compact(index: np.ndarray):
    """A slice for a run of consecutive indices (a view instead of a copy), else the indices."""
    if len(index) and index[-1] - index[0] == len(index) - 1 and np.all(np.diff(index) == 1):
        return slice(int(index[0]), int(index[-1]) + 1)
    return index


def _apply(matrices: np.ndarray, vectors: np.ndarray) -> np.ndarray:
    """``matrices @ vectors`` for stacks of 3x3 matrices and 3-vectors (matmul is fastest on stacks)."""
    return (matrices @ vectors[..., None])[..., 0]


def place(topology: Topology, local: LocalData) -> FlatTree:
    """Positions, rotations and mass properties of every body in R_b (vectorised)."""
    frame = np.array(np.broadcast_to(local.orientation, local.batch_shape + local.orientation.shape[-3:]))
    # (every array below has the batch shape in front, whatever the local arrays had)
    angle = local.joint_angle.reshape(-1, local.joint_angle.shape[-1])
    tilted = np.flatnonzero(topology.revolute | np.any(angle != 0, axis=0))
    if len(tilted):
        frame[..., tilted, :, :] = local.orientation[..., tilted, :, :] @ rotations(
            local.joint_axis[..., tilted, :], local.joint_angle[..., tilted])
    batch = local.batch_shape
    nb = topology.n_bodies
    rot = np.empty_like(frame)
    anchor = np.empty(batch + (nb, 3))
    rot[..., 0, :, :] = np.eye(3)
    anchor[..., 0, :] = 0.0
    for level in topology.levels[1:]:
        p = _compact(topology.parent[level])
        level = _compact(level)
        rot_p = rot[..., p, :, :]
        rot[..., level, :, :] = rot_p @ frame[..., level, :, :]
        anchor[..., level, :] = anchor[..., p, :] + _apply(rot_p, local.anchor[..., level, :])
    cg = anchor + _apply(rot, local.cg)
    inertia = rot @ local.inertia @ np.swapaxes(rot, -1, -2)
    jb = topology.joint_body
    joint_axis = _apply(rot[..., jb, :, :], local.joint_axis[..., jb, :])

    mb = topology.mode_body
    lp = local.participation
    if topology.n_modes and topology.mode_at_cg.any():
        # L_P = L_A tau_AP: the rotation columns pick up (*AP) = -(*PA) from the translations
        moved = lp[..., 3:] - np.cross(lp[..., :3], local.cg[..., mb, :])  # l^T (*AP) = -(l x PA)
        lp = lp.copy()
        lp[..., 3:] = np.where(topology.mode_at_cg[:, None], moved, lp[..., 3:])
    r = rot[..., mb, :, :]
    # ddx_body = blockdiag(R^T, R^T) ddx_hub, so L_hub = L_P blockdiag(R^T, R^T)
    lhub = np.concatenate([_apply(r, lp[..., :3]), _apply(r, lp[..., 3:])], axis=-1)
    def full(a: np.ndarray, core: int) -> np.ndarray:
        return np.broadcast_to(a, batch + a.shape[a.ndim - core:])

    nm = topology.n_modes
    ports = {}
    if topology.n_ports:
        pb = topology.port_body
        rp = rot[..., pb, :, :]
        ports["port_point"] = anchor[..., pb, :] + _apply(rp, local.port_point)
        rr = rot[..., pb[topology.port_row], :, :]
        sh = local.port_shapes
        ports["port_shapes"] = np.concatenate([_apply(rr, sh[..., :3]), _apply(rr, sh[..., 3:])], axis=-1)
        r6 = np.zeros(rp.shape[:-2] + (6, 6))
        r6[..., :3, :3] = rp
        r6[..., 3:, 3:] = rp
        ports["port_flexibility"] = r6 @ local.port_flexibility @ np.swapaxes(r6, -1, -2)
    return FlatTree(
        topology=topology, rotation=rot, anchor=anchor, mass=full(local.mass, 1), cg=cg, inertia=inertia,
        joint_axis=full(joint_axis, 2), mode_participation=np.broadcast_to(lhub, batch + (nm, 6)),
        omega=full(local.omega, 1), zeta=full(local.zeta, 1),
        spinner_momentum=full(local.spin_inertia * local.spin_rate, 1), **ports,
    )


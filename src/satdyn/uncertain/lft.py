"""LFT representations of uncertain models: ``F_u(M, Delta)`` with named, normalised blocks.

``UncertainModel.lft()`` returns an :class:`UncertainSystem`: a fixed
state-space system ``M`` whose first inputs and outputs connect to
``Delta = diag(d_k 1_{r_k})``, one block per parameter, ``d_k`` in [-1, 1]
(:meth:`Parameter.normalise`). It is what MATLAB's ``lft(Delta, M)`` builds
into a ``uss``: :meth:`UncertainSystem.generalized_plant` gives M as a
python-control ``StateSpace``, :meth:`close` the model at parameter values,
and :func:`satdyn.export.write_lft` writes M and the blocks to ``.mat`` or JSON.
The repetition counts ``r_k`` (:attr:`UncertainSystem.counts`) are those left
by the structured reduction of :meth:`satdyn.core.lft.Lft.reduced`.
"""

from __future__ import annotations

import numpy as np

from ..batch import _assign
from ..core.lft import INTEGRATOR, Lft, constant
from ..core.lft_assembly import SymbolicData, centre_of_mass_weights, centre_skew, direct_lft, lft_tree, mass_properties_lft
from ..core.points import resolve_point
from ..core.tree import LocalData, flatten
from ..description.uncertain import parse_path
from ..errors import ModelError
from .system import UncertainMatrix, UncertainSystem

__all__ = ["UncertainSystem", "UncertainMatrix", "uncertain_system", "uncertain_mass_properties"]


# ---------------------------------------------------------------------- building


def symbolic_data(umodel) -> tuple:
    """The flattened tree of an uncertain model, its uncertain numbers as scalar LFTs."""
    topology, local = flatten(umodel.spacecraft)
    marker = LocalData(**{name: np.zeros_like(getattr(local, name)) for name in LocalData.CORE})
    for k, p in enumerate(umodel.parameters):
        for path in p.paths:
            _assign(topology, marker, parse_path(path), float(k + 1))
    slots, factors = {}, {}
    for k, p in enumerate(umodel.parameters):
        x = p.lft()
        for name in LocalData.CORE:
            for index in np.argwhere(getattr(marker, name) == k + 1):
                slots[(name, tuple(int(i) for i in index))] = x
                if name == "joint_angle":
                    factors[int(index[0])] = p.angle_factor
    return topology, SymbolicData(local, slots, factors)


def _point(umodel, topology, data, placed, mass_props) -> Lft:
    ref = resolve_point(topology, umodel.at)
    if ref.kind == "G":
        return mass_props[1]
    if ref.kind == "O":
        return constant(np.zeros((3, 1)))
    if ref.kind == "B":
        return data.array("cg", (0,), (3, 1))
    if ref.kind == "anchor":
        return placed.anchor[ref.body]
    return constant(ref.coordinates.reshape(3, 1))


def assemble(umodel) -> tuple[Lft, tuple[Lft, Lft, Lft]]:
    """The direct model's LFT at the model's reference point, and the mass properties' LFTs."""
    topology, data = symbolic_data(umodel)
    if np.any(topology.joint_stiffness) or np.any(topology.joint_damping):
        raise ModelError("uncertain models of joints with stiffness or damping are not supported yet: "
                         "sample them with UncertainModel.batch, or set the joints' stiffness and damping to 0")
    if topology.n_ports:
        raise ModelError("LFT models of flexible bodies with ports are not available; the sampled analyses "
                         "(batch, sigma envelope, mode ranges, Monte Carlo) handle them")
    placed = lft_tree(topology, data)
    props = mass_properties_lft(topology, data, placed)
    point_skew = None
    if resolve_point(topology, umodel.at).kind == "G":
        point_skew = centre_skew(*centre_of_mass_weights(topology, data, placed))
    return direct_lft(topology, data, _point(umodel, topology, data, placed, props), placed, point_skew), props


def uncertain_system(umodel, model: str = "inverse", reduce: bool = True) -> UncertainSystem:
    """The direct or inverse model of an :class:`UncertainModel` as an LFT.

    The direct model is assembled once per :class:`UncertainModel` (each step
    of the assembly is reduced); ``reduce`` reduces the result once more.
    """
    if model not in ("inverse", "direct"):
        raise ValueError(f"model must be 'inverse' or 'direct'; got {model!r}")
    f = umodel.assembled[0]
    if model == "inverse":
        f = f.inv()
    if reduce:
        f = f.reduced()
    nominal = umodel.nominal
    inputs, outputs = ((nominal.force_names, nominal.acceleration_names) if model == "inverse"
                       else (nominal.acceleration_names, nominal.force_names))
    from ..core.tree import identifier

    return UncertainSystem(f, umodel.parameters, tuple(inputs), tuple(outputs), nominal.channels,
                           f"{identifier(nominal.name)}_{model}")


def uncertain_mass_properties(umodel, reduce: bool = True) -> dict[str, UncertainMatrix]:
    """Total mass, centre of mass and inertia at G of an :class:`UncertainModel` as LFTs."""
    mass, cg, inertia = umodel.assembled[1]
    if reduce:
        mass, cg, inertia = mass.reduced(), cg.reduced(), inertia.reduced()
    return {"total_mass": UncertainMatrix(mass, umodel.parameters),
            "total_cg": UncertainMatrix(cg, umodel.parameters),
            "inertia_at_cg": UncertainMatrix(inertia, umodel.parameters)}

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

from dataclasses import dataclass
from typing import TYPE_CHECKING

import numpy as np

from ..batch import _assign
from ..core.lft import INTEGRATOR, Lft, constant
from ..core.lft_assembly import SymbolicData, direct_lft, lft_tree, mass_properties_lft
from ..core.points import resolve_point
from ..core.tree import LocalData, flatten
from ..description.uncertain import parse_path
from ..errors import ModelError
from .parameters import as_values

if TYPE_CHECKING:
    import control
else:  # python-control when a StateSpace is first made
    from .._lazy import LazyModule

    control = LazyModule("control")

__all__ = ["UncertainSystem", "UncertainMatrix", "uncertain_system", "uncertain_mass_properties"]


class _Uncertain:
    """What uncertain matrices and systems share: the LFT and its parameters."""

    lft: Lft
    parameters: tuple

    @property
    def counts(self) -> dict[str, int]:
        """Repetition count r_k of each parameter (0: the result does not depend on it)."""
        return {p.name: self.lft.count(p.name) for p in self.parameters}

    def describe(self) -> list[str]:
        """The uncertainty blocks, one line each, as MATLAB lists them."""
        return [f"{p.describe()}, {self.counts[p.name]} occurrence" + ("s" if self.counts[p.name] != 1 else "")
                for p in self.parameters]

    def _repr_html_(self) -> str:
        """A summary and the uncertainty blocks, for Jupyter."""
        import html

        rows = "".join(f"<li>{html.escape(line)}</li>" for line in self.describe())
        return f"<p>{html.escape(repr(self))}</p><ul>{rows}</ul>"

    def _deltas(self, values=None, normalised=None) -> dict[str, float]:
        if values is not None and normalised is not None:
            raise ValueError("give values or normalised values, not both")
        if normalised is not None:
            d = as_values(self.parameters, normalised, defaults=[0.0] * len(self.parameters))
        else:
            v = as_values(self.parameters, {} if values is None else values)
            d = [p.normalise(x) for p, x in zip(self.parameters, v)]
        if np.ndim(d) != 1:
            raise ModelError(f"give one set of parameter values; got shape {np.shape(d)}")
        outside = [(p, x) for p, x in zip(self.parameters, np.reshape(d, -1)) if not abs(x) <= 1 + 1e-9]
        if outside:  # NaN included
            p, x = outside[0]
            value = p.low + (p.high - p.low) * (x + 1) / 2
            raise ModelError(f"{p.name} = {value:.6g} is outside its range [{p.low:.6g}, {p.high:.6g}]: the "
                             "description is checked physical inside the box only (widen the range there)")
        return {p.name: float(x) for p, x in zip(self.parameters, np.reshape(d, -1))}


@dataclass(frozen=True, eq=False)
class UncertainMatrix(_Uncertain):
    """A matrix that depends on the uncertain parameters (MATLAB's ``umat``)."""

    lft: Lft
    parameters: tuple

    @property
    def nominal(self) -> np.ndarray:
        return self.lft.d.copy()

    def __repr__(self) -> str:
        counts = ", ".join(f"{k} x{v}" for k, v in self.counts.items() if v) or "none"
        shape = "x".join(str(n) for n in self.lft.shape)
        return f"<UncertainMatrix {shape}: blocks {counts}; nominal {np.array2string(self.nominal, precision=4)}>"

    def evaluate(self, values=None, *, normalised=None) -> np.ndarray:
        """The matrix at parameter values (a mapping or an array; missing ones nominal)."""
        return self.lft.evaluate(self._deltas(values, normalised))


@dataclass(frozen=True, eq=False)
class UncertainSystem(_Uncertain):
    """A state-space model that depends on the uncertain parameters (MATLAB's ``uss``).

    Attributes
    ----------
    lft : Lft
        Over the integrator block ``1/s`` and one block per parameter.
    parameters : tuple of Parameter
    inputs, outputs : tuple of str
        Signal names of the model's inputs and outputs.
    channels : tuple of str
        SDT's channel labels.
    name : str
    """

    lft: Lft
    parameters: tuple
    inputs: tuple
    outputs: tuple
    channels: tuple
    name: str

    @property
    def n_states(self) -> int:
        return self.lft.count(INTEGRATOR)

    def close(self, values=None, *, normalised=None) -> control.StateSpace:
        """The model at parameter values (a mapping name -> value or an array; missing ones nominal).

        ``normalised`` gives the normalised values d instead.
        """
        a, b, c, d = self.lft.close(self._deltas(values, normalised)).state_space()
        return control.ss(a, b, c, d, inputs=list(self.inputs), outputs=list(self.outputs), name=self.name)

    @property
    def nominal(self) -> control.StateSpace:
        return self.close()

    def delta_names(self) -> tuple[list[str], list[str]]:
        """Names of M's Delta channels: outputs ``<param>_z<i>`` and inputs ``<param>_w<i>``."""
        z, w = [], []
        for p in self.parameters:
            z += [f"{p.name}_z{i + 1}" for i in range(self.counts[p.name])]
            w += [f"{p.name}_w{i + 1}" for i in range(self.counts[p.name])]
        return z, w

    def generalized_plant(self) -> control.StateSpace:
        """M, with ``F_u(M, Delta) = model``: Delta channels first, then the model's inputs and outputs.

        M's states are the integrator block; its first ``sum(r_k)`` inputs
        ``w = Delta z`` and outputs ``z`` are the parameters', in the order of
        :attr:`parameters`.
        """
        f = self.lft
        sl = f.slices()
        s = sl.get(INTEGRATOR, slice(0, 0))
        order = [sl[p.name] for p in self.parameters if p.name in sl]
        k = np.concatenate([np.arange(x.start, x.stop) for x in order]) if order else np.zeros(0, int)
        a = f.a[s, s]
        b = np.hstack([f.a[s][:, k], f.b[s]])
        c = np.vstack([f.a[k][:, s], f.c[:, s]])
        d = np.block([[f.a[np.ix_(k, k)], f.b[k]], [f.c[:, k], f.d]])
        z, w = self.delta_names()
        return control.ss(a, b, c, d, inputs=w + list(self.inputs), outputs=z + list(self.outputs),
                          name=f"{self.name}_M")

    def __repr__(self) -> str:
        counts = ", ".join(f"{k} x{v}" for k, v in self.counts.items())
        return f"<UncertainSystem {self.name!r}: {self.n_states} states, blocks {counts}>"


# ---------------------------------------------------------------------- building


def symbolic_data(umodel) -> tuple:
    """The flattened tree of an uncertain model, its uncertain numbers as scalar LFTs."""
    topology, local = flatten(umodel.spacecraft)
    marker = LocalData(**{name: np.zeros_like(getattr(local, name)) for name in LocalData.CORE})
    for k, p in enumerate(umodel.parameters):
        for path in p.paths:
            _assign(topology, marker, parse_path(path), float(k + 1))
    slots = {}
    for k, p in enumerate(umodel.parameters):
        x = p.lft()
        for name in LocalData.CORE:
            for index in np.argwhere(getattr(marker, name) == k + 1):
                slots[(name, tuple(int(i) for i in index))] = x
    return topology, SymbolicData(local, slots)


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
    return direct_lft(topology, data, _point(umodel, topology, data, placed, props), placed), props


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

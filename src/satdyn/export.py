"""Write models to JSON, NumPy ``.npz`` and MATLAB/Octave ``.mat`` files.

The JSON document is a stable format (``"format": "satdyn-model-1"``)::

    {"format": "satdyn-model-1", "name": str, "total_mass": kg,
     "total_cg": [x, y, z], "inertia_at_cg": [[3x3]], "reference_point": [x, y, z],
     "channels": [labels in model order],
     "direct":  {"A": [[...]], "B": [[...]], "C": [[...]], "D": [[...]]},
     "inverse": {"A": ..., "B": ..., "C": ..., "D": ...}}

A spacecraft whose flexible bodies have ports adds ``"point_outputs"``: the
inverse model with, after the channels, the accelerations of every port and
the hub's rate and attitude (``satdyn.outputs``), ``{"outputs": [labels],
"A": ..., "B": ..., "C": ..., "D": ...}`` (inputs: the forces of ``channels``).

Matrices are nested lists of rows (an empty ``A`` is ``[]``); the inputs and
outputs of both models follow ``channels`` (direct: accelerations in, forces
out; inverse: forces in, accelerations out). Keys may be added in later
versions of the same format, never removed or changed.
"""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np

from .model import Model

__all__ = ["FORMAT", "model_dict", "write_model"]

FORMAT = "satdyn-model-1"


def matlab_cell(items) -> np.ndarray:
    """A column cell array for ``scipy.io.savemat`` (MATLAB reads a cell of strings)."""
    out = np.empty((len(items), 1), dtype=object)
    out[:, 0] = list(items)
    return out


def _matrices(sys) -> dict[str, np.ndarray]:
    return {"A": np.asarray(sys.A), "B": np.asarray(sys.B), "C": np.asarray(sys.C), "D": np.asarray(sys.D)}


def model_dict(model: Model, minimal: bool = False) -> dict:
    """The model as a JSON-ready dict in the ``satdyn-model-1`` format."""
    direct = _matrices(model.direct_model(minimal=minimal))
    inverse = _matrices(model.inverse_model(minimal=minimal))
    return {
        "format": FORMAT,
        "name": model.name,
        "total_mass": model.total_mass,
        "total_cg": model.total_cg.tolist(),
        "inertia_at_cg": model.inertia_at_cg.tolist(),
        "reference_point": model.reference_point.tolist(),
        "channels": list(model.channels),
        "direct": {k: v.tolist() for k, v in direct.items()},
        "inverse": {k: v.tolist() for k, v in inverse.items()},
    } | _points_json(model, minimal)


def _point_outputs(model: Model, minimal: bool):
    """(labels, matrices) of the inverse model with every port and the hub attitude, or None."""
    ports = model.tree.topology.port_paths
    if not ports:
        return None
    sys = model.inverse_model(minimal=minimal, points=[p.split("/", 1)[-1] for p in ports], attitude=True)
    return list(sys.output_labels_sdt), _matrices(sys)


def _points_json(model: Model, minimal: bool) -> dict:
    points = _point_outputs(model, minimal)
    if points is None:
        return {}
    labels, matrices = points
    return {"point_outputs": {"outputs": labels, **{k: v.tolist() for k, v in matrices.items()}}}


def write_model(model: Model, path: str | Path, minimal: bool = False) -> Path:
    """Write ``model`` to ``path``; the format follows the suffix.

    ``.json``: the ``satdyn-model-1`` document. ``.npz``: arrays
    ``direct_A`` ... ``inverse_D``, ``channels``, ``total_mass``, ``total_cg``,
    ``inertia_at_cg``, ``reference_point``. ``.mat``: structs ``direct`` and
    ``inverse`` with fields A, B, C, D, a cell array ``channels`` and the mass
    properties, so that MATLAB or Octave can run
    ``load out.mat; sys = ss(direct.A, direct.B, direct.C, direct.D)``.

    Raises
    ------
    ValueError
        For an unknown suffix.
    """
    path = Path(path)
    suffix = path.suffix.lower()
    if suffix == ".json":
        path.write_text(json.dumps(model_dict(model, minimal), indent=1) + "\n", encoding="utf-8")
        return path
    direct = _matrices(model.direct_model(minimal=minimal))
    inverse = _matrices(model.inverse_model(minimal=minimal))
    common = {
        "name": model.name,
        "total_mass": model.total_mass,
        "total_cg": model.total_cg,
        "inertia_at_cg": model.inertia_at_cg,
        "reference_point": model.reference_point,
    }
    if suffix == ".npz":
        arrays = {f"direct_{k}": v for k, v in direct.items()} | {f"inverse_{k}": v for k, v in inverse.items()}
        np.savez(path, channels=np.array(model.channels), **arrays, **common)
        return path
    if suffix == ".mat":
        import scipy.io

        channels = matlab_cell(model.channels)
        points = _point_outputs(model, minimal)
        extra = {} if points is None else {"point_outputs": {**points[1], "outputs": matlab_cell(points[0])}}
        scipy.io.savemat(
            path,
            {"direct": direct, "inverse": inverse, "channels": channels, **extra,
             **{k: (np.asarray(v).reshape(-1, 1) if k in ("total_cg", "reference_point") else v)
                for k, v in common.items()}},
            oned_as="column",
        )
        return path
    raise ValueError(f"{path}: unknown output format {path.suffix!r}: expected .mat, .npz or .json")

"""Write the LFTs of an uncertain model to JSON, ``.npz`` and MATLAB/Octave ``.mat`` files.

The JSON document (``"format": "satdyn-lft-1"``)::

    {"format": "satdyn-lft-1", "name": str, "channels": [labels in model order],
     "parameters": [{"name", "nominal", "low", "high", "angle": bool, "angle_factor": k,
                     "normalisation": {"v0", "a", "c"}, "paths": [field paths]}],
     "direct":  {"A", "B", "C", "D", "blocks": [{"name", "size"}]},
     "inverse": {...}}

Each model is the generalised plant M of :meth:`UncertainSystem.generalized_plant`:
its first ``sum(size)`` inputs and outputs are the Delta channels, block by
block in the order of ``blocks``, then the model's own inputs and outputs (in
the order of ``channels``). The model is ``F_u(M, Delta)`` with ``Delta =
blkdiag(d_k eye(size_k))`` and the normalised parameters ``d = (v - v0) / (a
- c v)``, ``v`` the parameter's value (``tan(theta/k)`` for an angle, theta
in degrees converted to radians, k = ``angle_factor``: 2, or 4 for a range
that reaches 180 deg; 0 for the other parameters). In MATLAB, with the
Robust Control Toolbox::

    load out.mat                       % inverse, direct, parameters
    M = ss(inverse.A, inverse.B, inverse.C, inverse.D);
    blocks = {};
    for k = 1:numel(inverse.block_names)
        p = parameters(k);             % the same order as the blocks
        if p.angle                     % an angle enters as tan(theta/k): its normalised value is the ureal
            d = ureal(p.name, 0, 'Range', [-1 1]);   % theta = p.angle_factor*atand((p.v0 + p.a*d)/(1 + p.c*d)) deg
        else
            u = ureal(p.name, p.nominal, 'Range', [p.low p.high]);
            d = (u - p.v0) / (p.a - p.c*u);
        end
        blocks{end+1} = d*eye(double(inverse.block_sizes(k)));
    end
    Mi = lft(blkdiag(blocks{:}), M);   % the uncertain inverse model (uss)
"""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np

__all__ = ["LFT_FORMAT", "lft_dict", "write_lft"]

LFT_FORMAT = "satdyn-lft-1"


def _plant(us) -> dict:
    m = us.generalized_plant()
    blocks = [{"name": p.name, "size": us.counts[p.name]} for p in us.parameters]
    return {"A": np.asarray(m.A), "B": np.asarray(m.B), "C": np.asarray(m.C), "D": np.asarray(m.D),
            "blocks": blocks}


def _parameters(umodel) -> list[dict]:
    out = []
    for p in umodel.parameters:
        v0, a, c = p._coefficients()
        out.append({"name": p.name, "nominal": p.nominal, "low": p.low, "high": p.high, "angle": p.angle,
                    "angle_factor": p.angle_factor, "normalisation": {"v0": v0, "a": a, "c": c},
                    "paths": list(p.paths)})
    return out


def lft_dict(umodel) -> dict:
    """The LFTs of the direct and inverse models as a JSON-ready dict (``satdyn-lft-1``)."""
    models = {name: _plant(umodel.lft(name)) for name in ("direct", "inverse")}
    return {
        "format": LFT_FORMAT,
        "name": umodel.nominal.name,
        "channels": list(umodel.channels),
        "parameters": _parameters(umodel),
        **{name: {k: (v.tolist() if isinstance(v, np.ndarray) else v) for k, v in m.items()}
           for name, m in models.items()},
    }


def write_lft(umodel, path: str | Path) -> Path:
    """Write the LFTs of ``umodel``'s direct and inverse models; the format follows the suffix.

    ``.json``: the ``satdyn-lft-1`` document. ``.mat``: structs ``direct`` and
    ``inverse`` (fields A, B, C, D, ``block_names`` (cell), ``block_sizes``),
    a struct array ``parameters`` (name, nominal, low, high, angle, angle_factor, v0, a, c)
    and a cell array ``channels``; the module docstring shows the MATLAB
    lines that rebuild the ``uss`` (an angle's normalised value is itself
    the ``ureal``: ``d = (u - v0) / (a - c u)`` holds for ``u = tan(theta/k)``,
    not for theta in degrees). ``.npz``, the JSON's content as arrays:
    ``format``, ``name``, ``channels``, ``direct_A`` ... ``inverse_D``,
    ``direct_block_names``, ``direct_block_sizes`` ..., ``parameter_names``,
    ``parameter_nominal``, ``parameter_low``, ``parameter_high``,
    ``parameter_angle``, ``parameter_angle_factor``, ``parameter_v0``, ``parameter_a``, ``parameter_c``,
    and the field paths: ``parameter_paths`` (all of them, parameter after
    parameter) with ``parameter_path_counts`` (how many each has).

    Raises
    ------
    ValueError
        For an unknown suffix.
    """
    path = Path(path)
    suffix = path.suffix.lower()
    if suffix == ".json":
        path.write_text(json.dumps(lft_dict(umodel), indent=1) + "\n", encoding="utf-8")
        return path
    if suffix not in (".mat", ".npz"):
        raise ValueError(f"{path}: unknown output format {path.suffix!r}: expected .mat, .npz or .json")
    models = {name: _plant(umodel.lft(name)) for name in ("direct", "inverse")}
    params = _parameters(umodel)
    if suffix == ".npz":
        arrays = {}
        for name, m in models.items():
            arrays |= {f"{name}_{k}": m[k] for k in "ABCD"}
            arrays[f"{name}_block_names"] = np.array([b["name"] for b in m["blocks"]])
            arrays[f"{name}_block_sizes"] = np.array([b["size"] for b in m["blocks"]])
        for key in ("nominal", "low", "high"):
            arrays[f"parameter_{key}"] = np.array([p[key] for p in params], dtype=float)
        for key in ("v0", "a", "c"):
            arrays[f"parameter_{key}"] = np.array([p["normalisation"][key] for p in params], dtype=float)
        # the field paths of every parameter, flat, and how many belong to each (no pickled objects)
        arrays["parameter_paths"] = np.array([q for p in params for q in p["paths"]], dtype=str)
        arrays["parameter_path_counts"] = np.array([len(p["paths"]) for p in params], dtype=int)
        np.savez(path, format=np.array(LFT_FORMAT), name=np.array(umodel.nominal.name),
                 channels=np.array(umodel.channels), parameter_names=np.array([p["name"] for p in params]),
                 parameter_angle=np.array([p["angle"] for p in params]),
                 parameter_angle_factor=np.array([p["angle_factor"] for p in params], dtype=int), **arrays)
        return path
    import scipy.io

    from ..export import matlab_cell as cell

    mats = {name: {"A": m["A"], "B": m["B"], "C": m["C"], "D": m["D"],
                   "block_names": cell([b["name"] for b in m["blocks"]]),
                   "block_sizes": np.array([float(b["size"]) for b in m["blocks"]]).reshape(-1, 1)}
            for name, m in models.items()}
    records = np.array([tuple([p["name"], p["nominal"], p["low"], p["high"], float(p["angle"]),
                               float(p["angle_factor"]), *(p["normalisation"][k] for k in ("v0", "a", "c"))])
                        for p in params],
                       dtype=[(k, object) for k in ("name", "nominal", "low", "high", "angle", "angle_factor",
                                                    "v0", "a", "c")])
    scipy.io.savemat(path, {**mats, "parameters": records.reshape(1, -1), "channels": cell(list(umodel.channels)),
                            "name": umodel.nominal.name}, oned_as="column")
    return path

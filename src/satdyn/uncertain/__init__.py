"""Uncertain parameters and systems: sampled models, LFT representations, Monte Carlo (SDT guide, section 3.9).

MATLAB-style uncertain elements (:func:`ureal`, :func:`ucomplex`, :func:`ultidyn`)
and the algebra of uncertain systems (:class:`UncertainSystem`, :func:`feedback`,
:func:`interconnect`...) live here too; the analyses over them in :mod:`satdyn.robust`.

The names are imported on first use (PEP 562): the LFT machinery imports
python-control, the Monte Carlo runs Dask.
"""

from __future__ import annotations

import importlib
from typing import TYPE_CHECKING

_EXPORTS = {"UncertainReal": "..description.uncertain", "UncertainMatrix": ".system", "UncertainSystem": ".system",
            "UncertainModel": ".model", "uncertain_model": ".model", "MonteCarloResult": ".montecarlo",
            "monte_carlo": ".montecarlo", "Parameter": ".parameters", "ureal": ".elements",
            "ucomplex": ".elements", "ultidyn": ".elements", "feedback": ".system", "series": ".system",
            "parallel": ".system", "append": ".system", "interconnect": ".system", "as_uncertain": ".system"}

__all__ = ["UncertainReal", "UncertainModel", "uncertain_model", "UncertainSystem", "UncertainMatrix",
           "Parameter", "monte_carlo", "MonteCarloResult", "ureal", "ucomplex", "ultidyn", "feedback",
           "series", "parallel", "append", "interconnect", "as_uncertain"]

if TYPE_CHECKING:
    from ..description.uncertain import UncertainReal
    from .elements import ucomplex, ultidyn, ureal
    from .model import UncertainModel, uncertain_model
    from .montecarlo import MonteCarloResult, monte_carlo
    from .parameters import Parameter
    from .system import UncertainMatrix, UncertainSystem, append, as_uncertain, feedback, interconnect, parallel, series


def __getattr__(name: str):
    module = _EXPORTS.get(name)
    if module is None:
        raise AttributeError(f"module {__name__!r} has no attribute {name!r}")
    value = getattr(importlib.import_module(module, __name__), name)
    globals()[name] = value
    return value


def __dir__() -> list[str]:
    return sorted(set(globals()) | set(__all__))

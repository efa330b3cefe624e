"""Uncertain parameters: sampled models, LFT representations, Monte Carlo (SDT guide, section 3.9).

The names are imported on first use (PEP 562): the LFT machinery imports
python-control, the Monte Carlo runs Dask.
"""

from __future__ import annotations

import importlib
from typing import TYPE_CHECKING

_EXPORTS = {"UncertainReal": "..description.uncertain", "UncertainMatrix": ".lft", "UncertainSystem": ".lft",
            "UncertainModel": ".model", "uncertain_model": ".model", "MonteCarloResult": ".montecarlo",
            "monte_carlo": ".montecarlo", "Parameter": ".parameters"}

__all__ = ["UncertainReal", "UncertainModel", "uncertain_model", "UncertainSystem", "UncertainMatrix",
           "Parameter", "monte_carlo", "MonteCarloResult"]

if TYPE_CHECKING:
    from ..description.uncertain import UncertainReal
    from .lft import UncertainMatrix, UncertainSystem
    from .model import UncertainModel, uncertain_model
    from .montecarlo import MonteCarloResult, monte_carlo
    from .parameters import Parameter


def __getattr__(name: str):
    module = _EXPORTS.get(name)
    if module is None:
        raise AttributeError(f"module {__name__!r} has no attribute {name!r}")
    value = getattr(importlib.import_module(module, __name__), name)
    globals()[name] = value
    return value


def __dir__() -> list[str]:
    return sorted(set(globals()) | set(__all__))

"""Uncertain parameters and systems: sampled models, LFT representations, Monte Carlo (SDT guide, section 3.9).

MATLAB-style uncertain elements (:func:`ureal`, :func:`ucomplex`, :func:`ultidyn`)
and the algebra of uncertain systems (:class:`UncertainSystem`, :func:`feedback`,
:func:`interconnect`...) live here too; the analyses over them in :mod:`satdyn.robust`.
"""

from ..description.uncertain import UncertainReal
from .elements import ucomplex, ultidyn, ureal
from .lft import UncertainMatrix, UncertainSystem
from .model import UncertainModel, uncertain_model
from .montecarlo import MonteCarloResult, monte_carlo
from .parameters import Parameter
from .system import append, as_uncertain, feedback, interconnect, parallel, series

__all__ = ["UncertainReal", "UncertainModel", "uncertain_model", "UncertainSystem", "UncertainMatrix",
           "Parameter", "monte_carlo", "MonteCarloResult", "ureal", "ucomplex", "ultidyn", "feedback",
           "series", "parallel", "append", "interconnect", "as_uncertain"]

"""Heavy dependencies imported on first use.

python-control imports SciPy's signal and stats packages and matplotlib's pyplot
(about a second of CPU): a module that builds ``StateSpace`` objects names
``control`` through :class:`LazyModule` so that importing it costs nothing until
a state-space model is made.
"""

from __future__ import annotations

import importlib
from types import ModuleType

__all__ = ["LazyModule"]


class LazyModule:
    """A stand-in for a module, imported when one of its attributes is first read.

    Examples
    --------
    >>> json = LazyModule("json")
    >>> json.dumps([1])
    '[1]'
    """

    def __init__(self, name: str):
        self._name = name
        self._module: ModuleType | None = None

    def __getattr__(self, attr: str):
        if attr.startswith("__"):
            raise AttributeError(attr)
        if self._module is None:
            self._module = importlib.import_module(self._name)
        return getattr(self._module, attr)

    def __repr__(self) -> str:
        state = "imported" if self._module is not None else "not imported yet"
        return f"<lazy module {self._name!r} ({state})>"

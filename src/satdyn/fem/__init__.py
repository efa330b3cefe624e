"""Modal data of appendages from finite-element results and built-in models.

* :class:`ModalData`: frequencies, participation factors L_P, rigid mass D_P at
  the interface P, mode shapes at grid points; mode selection and effective
  masses;
* :func:`read_f06`: SOL 103 results of NASTRAN (MSC, NX/Simcenter) and MYSTRAN;
* :func:`beam_modal_data`, :func:`plate_modal_data`: a built-in beam and plate clamped at P.

Numerics on numpy arrays only; :func:`satdyn.description.fe.flexible_body`
turns modal data into a description's flexible body (docs/fe-import.md).
"""

from .beam import beam_modal_data
from .f06 import read_f06, read_grid_positions
from .modal import DIRECTIONS, ModalData, rigid_mass_properties
from .plate import plate_modal_data

__all__ = ["ModalData", "DIRECTIONS", "rigid_mass_properties", "beam_modal_data", "plate_modal_data", "read_f06",
           "read_grid_positions"]

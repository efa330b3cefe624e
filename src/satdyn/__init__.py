"""satdyn: linear dynamics models of spacecraft with flexible appendages,
joints and spinning rotors (a Python successor of the Satellite Dynamics Toolbox)."""

from pathlib import Path

from .description import (
    Appendage,
    Assembly,
    Clamped,
    FlexibleBody,
    Hub,
    Inertia,
    Modes,
    Revolute,
    RigidBody,
    Spacecraft,
    SpinningTop,
)
from .description.loading import load, loads, validate
from .errors import DescriptionError, FEError, MFileError, ModelError, SatdynError, SatdynWarning
from .kinematics import kinematic_model, rotation_matrix, skew
from .model import Model, build_model
from .batch import ModelBatch, build_batch

__version__ = "0.1.0"

#: Folder of the example spacecraft shipped with satdyn (the SDT guide's examples,
#: as ``.m`` data files and YAML descriptions; the repository's ``examples/``).
EXAMPLES = Path(__file__).resolve().parent / "examples"

__all__ = [
    "EXAMPLES",
    "build_model",
    "Model",
    "build_batch",
    "ModelBatch",
    "load",
    "loads",
    "validate",
    "skew",
    "kinematic_model",
    "rotation_matrix",
    "Appendage",
    "Assembly",
    "Clamped",
    "FlexibleBody",
    "Hub",
    "Inertia",
    "Modes",
    "Revolute",
    "RigidBody",
    "Spacecraft",
    "SpinningTop",
    "DescriptionError",
    "FEError",
    "MFileError",
    "ModelError",
    "SatdynError",
    "SatdynWarning",
]

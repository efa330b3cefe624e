"""Robust analysis: the structured singular value mu, robust stability margins, worst-case gains."""

from .blocks import Block, Structure, structure
from .mu import MuResult, mussv, structured_singular_value

__all__ = ["Block", "Structure", "structure", "MuResult", "structured_singular_value", "mussv"]

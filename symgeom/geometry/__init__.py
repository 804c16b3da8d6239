"""Geometry of curves and surfaces (Secs. III A and IV A of the review)."""
from .surface import Surface, cross, dot  # noqa: F401
from . import charts  # noqa: F401

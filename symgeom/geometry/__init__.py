"""Geometry of curves and surfaces (Secs. III A and IV A of the review).

``Surface`` and the chart catalogue live in :mod:`.surface` and :mod:`.charts`; curves, director
frames and moving surfaces in :mod:`.curve`, :mod:`.frames` and :mod:`.moving`.
"""
from .surface import Surface, cross, dot  # noqa: F401
from . import charts  # noqa: F401
from .curve import Curve, CurveError  # noqa: F401
from . import frames, moving  # noqa: F401

"""Relaxation of a bent elastic filament in resistive force theory (Sec. III E of the review).

A filament released from its n-th bending mode relaxes at (beta_n L)^4 A/(zeta_perp L^4), beta_n
from the characteristic equation of its end pair; the nonlinear RFT solver
(:mod:`symgeom.problems.rft_filament.solver`) is checked against it.
"""

from ...registry import Problem
from .rows import ROWS


def _scene_models():
    from .scene import MODELS
    return MODELS


PROBLEM = Problem(id="filament_relaxation", title="relaxation of a bent elastic filament (linear beam modes)",
                  order=30, reference="Sec. III E", rows=ROWS, models=_scene_models)

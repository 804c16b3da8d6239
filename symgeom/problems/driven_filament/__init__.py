"""A filament whose base is oscillated across its axis: the propulsive force (beyond the review).

The elastohydrodynamics of a driven elastic filament (Wiggins & Goldstein, Phys. Rev. Lett. 80,
3879 (1998)): the time-averaged force along the axis as a function of the sperm number
Sp = L (zeta_perp omega/A)^{1/4}, linear theory (:func:`symgeom.problems.driven_filament.linear.linear_force`)
against the nonlinear RFT solver.
"""

from ...registry import Problem


def _scene_models():
    from .scene import MODELS
    return MODELS


PROBLEM = Problem(id="driven_filament", title="propulsive force of a filament with an oscillated base",
                  order=50, reference="Wiggins & Goldstein, PRL 80, 3879 (1998); RFT of Sec. III D",
                  models=_scene_models)

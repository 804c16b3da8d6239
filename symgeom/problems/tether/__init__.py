"""A membrane tether pulled from a vesicle (Sec. IV B 2 of the review).

A long cylinder of radius R under tension gamma and bending rigidity kappa: n.f = 0 fixes
R = sqrt(kappa/(2 gamma)) and the Guven stress gives the holding force
(:func:`symgeom.mechanics.membrane.tether`).  The problem also owns the Helfrich force on a surface
of revolution rho(z), the tether's chart (kernel ``membrane_axisymmetric``).
"""

from ...registry import Kernel, Problem
from .kernels import membrane_axisymmetric
from .rows import ROWS



def _scene_models():
    from .scene import MODELS
    return MODELS


def _audit_checks():
    from .audit import CHECKS
    return CHECKS


PROBLEM = Problem(id="tether", title="radius and holding force of a membrane tether", order=70, reference="Sec. IV B 2",
                  rows=ROWS, models=_scene_models,
                  kernels=(Kernel("membrane_axisymmetric", membrane_axisymmetric, shipped=True),),
                  checks=_audit_checks)

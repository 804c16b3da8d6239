"""Relaxation of a ripple on a flat membrane (Sec. IV D of the review).

The Stokes flow above and below a membrane h = h_q e^{iqx} is derived in
:mod:`symgeom.problems.ripple.linear`: hdot = -(kappa q^3 + gamma q) h/(4 eta).
"""

from ...registry import Problem
from .rows import ROWS


def _scene_models():
    from .scene import MODELS
    return MODELS


def _audit_checks():
    from .audit import CHECKS
    return CHECKS


def _identities():
    from .identities import IDENTITIES
    return IDENTITIES


PROBLEM = Problem(identities=_identities, id="ripple", title="relaxation rate of a ripple on a flat membrane", order=80, reference="Sec. IV D",
                  rows=ROWS, models=_scene_models,
                  checks=_audit_checks)

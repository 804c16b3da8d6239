"""Linearization about a base state (Sec. III F, IV D-E of the review).

:mod:`~symgeom.linearize.perturb` scales jets by a small parameter epsilon and extracts the
Taylor coefficients exactly (derivatives at epsilon = 0); :mod:`~symgeom.linearize.modes`
substitutes normal modes (e^{iqz}, e^{i sigma t}), turning jets into powers of iq, i sigma.
"""

from .perturb import Perturbation, expand_atoms, taylor_coefficients
from .modes import NormalMode, LinearOperator, dimensionless_pencil

__all__ = ["Perturbation", "expand_atoms", "taylor_coefficients", "NormalMode", "LinearOperator", "dimensionless_pencil"]

"""Well-conditioned spectral discretisations and eigenproblems for linear stability.

:mod:`~symgeom.solvers.spectral` holds the ultraspherical (Olver-Townsend) operators and the plain
Chebyshev collocation baseline; :mod:`~symgeom.solvers.evp` poses polynomial-coefficient ODE
eigenproblems sum_k p_k(u) f^(k) = sigma sum_k r_k(u) f^(k) on [0, 1] with boundary conditions and
solves them (ultraspherical with boundary-condition elimination, collocation, shooting).
"""

from .evp import PolyOdeEvp, BoundaryCondition

__all__ = ["PolyOdeEvp", "BoundaryCondition"]

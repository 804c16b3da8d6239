"""The numerics engine: spectral discretisations, eigenproblems and the time-stepping layer shared by
every solver (no physics of any problem).

:mod:`~symgeom.numerics.spectral` holds the ultraspherical (Olver-Townsend) operators and the plain
Chebyshev collocation baseline; :mod:`~symgeom.numerics.evp` poses polynomial-coefficient ODE
eigenproblems sum_k p_k(u) f^(k) = sigma sum_k r_k(u) f^(k) on [0, 1] with boundary conditions and
solves them (ultraspherical with boundary-condition elimination, collocation, shooting);
:mod:`~symgeom.numerics.timestepping` registers the time-stepping schemes by name (IMEX SBDF1-3,
ETDRK2) over one integrator with a public ``step()``, and one mechanism for errors, checkpoints and
progress.

Examples
--------
>>> from symgeom.numerics import BoundaryCondition
>>> BoundaryCondition(0, 2).order
2
"""

from .evp import BoundaryCondition, PolyOdeEvp

__all__ = ["PolyOdeEvp", "BoundaryCondition"]

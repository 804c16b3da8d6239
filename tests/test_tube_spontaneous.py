"""The tube with spontaneous curvature, derived from the energy (kappa/2)(2H - c0)^2 by Guven's method:
at c0 = 0 it is the review's linearization exactly; the base tension and E(q) against the hand result."""

import sympy as sp

from symgeom.problems.tube.spontaneous import spontaneous_tube
from symgeom.problems.tube.linear import shared_linearization


def test_spontaneous_tube_reduces_to_the_review_and_shifts_the_q2_term():
    T, R = spontaneous_tube(), shared_linearization()
    for name in ("tension_base", "E_dimensionless", "growth_rate", "pearling_threshold"):
        assert sp.simplify(getattr(T, name).subs(T.c0, 0) - getattr(R, name)) == 0, name
    a, p, kappa, c0, x, pbar = T.a, T.p, T.kappa, T.c0, T.x, T.pbar
    # hand result (outward normal, 2 H_0 = -1/a): gamma = p a + kappa/(2 a^2) - kappa c0^2/2
    assert sp.expand(T.tension_base - (p * a + kappa / (2 * a**2) - kappa * c0**2 / 2)) == 0
    assert sp.expand(T.E_dimensionless - (x**4 + (pbar + 2 * c0 * a) * x**2 + 1 - pbar)) == 0
    assert T.pearling_threshold == 1


def test_the_scenes_laplace_balance_is_the_derived_one():
    from symgeom.problems.tube.scene_object import laplace_pressure, laplace_tension
    R = shared_linearization()
    assert sp.expand(laplace_tension(R.p, R.a, R.kappa) - R.tension_base) == 0
    assert sp.simplify(laplace_pressure(laplace_tension(R.p, R.a, R.kappa), R.a, R.kappa) - R.p) == 0

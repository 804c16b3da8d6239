"""Ripple on a flat membrane (Sec. IV D)."""

import sympy as sp

from symgeom.problems.ripple.linear import RippleDerivation, flow

R = RippleDerivation()


def test_flow_solves_stokes_and_boundary_conditions_exactly():
    for side in (1, -1):
        assert R.stokes_residuals(side) == [0, 0, 0]
        assert R.boundary_residuals(side) == [0, 0, 0]


def test_printed_flow_fails():
    """Mutation check: the review's u_x (no i) violates continuity; its constant p violates momentum."""
    for side in (1, -1):
        res = R.stokes_residuals(side, review=True)
        assert res[2] != 0 and res[0] != 0
        assert sp.simplify(res[2] + (1 + sp.I) * R.q**2 * R.z * R.hdot * sp.exp(sp.I * R.q * R.x - side * R.q * R.z)) == 0


def test_stress_jump_and_rate():
    assert sp.simplify(R.stress_jump + 4 * R.eta * R.q * R.hdot * sp.exp(sp.I * R.q * R.x)) == 0
    assert R.mean_curvature_first_order == R.monge.jets[0].shift(R.monge.coords[0], 2) / 2 + \
        R.monge.jets[0].shift(R.monge.coords[1], 2) / 2
    assert R.gaussian_curvature_first_order == 0
    assert sp.simplify(R.rate + (R.kappa * R.q**3 + R.gamma * R.q) / (4 * R.eta)) == 0
    assert sp.simplify(R.rate.subs(R.gamma, 0) / (R.kappa * R.q**3 / R.eta)) == sp.Rational(-1, 4)


def test_flow_decays_only_on_its_side():
    ux, uz, p = flow(1)
    assert sp.limit(uz.subs(R.x, 0), R.z, sp.oo) == 0

"""Closed planar curve with line tension at fixed area (Sec. III B, eqs. dE2d, deltads)."""

import sympy as sp

from symgeom.algebra import prove_zero
from symgeom.jets import unknown
from symgeom.mechanics.planar import PlanarCurve, circle_equilibrium_residuals, line_tension_virtual_work


def test_virtual_work_split_and_force():
    vw = line_tension_virtual_work()
    assert prove_zero(vw.residual).proved
    assert prove_zero(vw.deltads_residual).proved
    assert prove_zero(vw.force_residual).proved


def test_mutations_fail():
    vw = line_tension_virtual_work()
    c = vw.curve
    gamma, p = sp.Symbol("gamma", positive=True), sp.Symbol("p", real=True)
    # the opposite sign of the pressure term (the review's kappa >= 0, inward-normal reading)
    assert prove_zero(vw.force - (gamma * c.curvature - p) * c.normal).status == "failed"
    # a boundary term that is not the right one leaves a non-total-derivative remainder
    u = c.u
    dr = sp.Matrix([unknown("xi", u), unknown("zeta", u)])
    wrong = vw.integrand - c.d(vw.boundary + p * c.X * dr[1]) - dr.dot(vw.bulk)
    assert prove_zero(wrong).status == "failed"


def test_length_is_invariant_under_rigid_motions():
    """delta ds = r'.(delta r)' ds vanishes for translations and rotations (text after eq. deltads)."""
    c = PlanarCurve()
    vw = line_tension_virtual_work(c)
    u = c.u
    xi, ze = unknown("xi", u), unknown("zeta", u)
    a1, a2, th = sp.symbols("a1 a2 theta")
    for dx, dy in ((a1, a2), (-th * c.Y, th * c.X)):
        dw = vw.delta_speed.xreplace({xi.shift(u): c.d(dx), ze.shift(u): c.d(dy)})
        assert prove_zero(dw).proved


def test_circle_is_the_equilibrium():
    assert all(prove_zero(r).proved for r in circle_equilibrium_residuals())
    R, gamma, p = sp.symbols("R gamma p", positive=True)
    u = sp.Symbol("u", real=True)
    circ = PlanarCurve(R * sp.cos(u), R * sp.sin(u), u)
    vw = line_tension_virtual_work(circ, gamma, p)
    assert sp.solve(sp.simplify(vw.force[0]), p) == [gamma / R]
    # an ellipse has non-constant curvature: no constant p balances it
    a, b = sp.symbols("a b", positive=True)
    ell = PlanarCurve(a * sp.cos(u), b * sp.sin(u), u)
    k = sp.simplify(ell.curvature)
    assert sp.simplify(sp.diff(k, u).subs({a: 2, b: 1, u: sp.pi / 4})) != 0


def test_area_variation_is_normal_displacement():
    """delta a = N . delta r w + (total derivative): delta A = closed int N . delta r ds."""
    c = PlanarCurve()
    vw = line_tension_virtual_work(c)
    u = c.u
    dr = sp.Matrix([unknown("xi", u), unknown("zeta", u)])
    rem = vw.delta_area_density - c.speed * c.normal.dot(dr) - c.d((c.X * dr[1] - c.Y * dr[0]) / 2)
    assert prove_zero(rem).proved

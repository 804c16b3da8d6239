"""Lamb's solution and the relaxation spectrum of a quasi-spherical vesicle (issue 19): derived, then
compared with Milner & Safran (1987) and the two-viscosity form; the generated kernel against the
derivation at random points (mpmath)."""

import random

import mpmath as mp
import numpy as np
import pytest
import sympy as sp

from symgeom.algebra import prove_zero
from symgeom.problems.vesicle.stokes import SphereStokes, sphere_stokes


def test_lamb_solutions_solve_the_separated_stokes_equations():
    S = sphere_stokes()
    x = S.r / S.R
    rp = sp.Symbol("r", positive=True)
    for side in ("inside", "outside"):
        for n, (a, b, c) in S.lamb_solutions(side):
            sub = {S.f: a * x**n, S.g: b * x**n, S.Pi: c * S.eta / S.R * x**(n - 1)}
            for key, e in S.radial_equations.items():
                val = sp.expand(sp.powsimp(sp.expand(e.subs(sub).doit().xreplace({S.r: rp})), force=True))
                assert sp.simplify(val) == 0, (side, n, key)
    # regular inside, decaying outside (l >= 2)
    assert {sp.expand(n - S.l) for n in S.exponents["inside"]} == {1, -1}
    assert {sp.expand(n + S.l) for n in S.exponents["outside"]} == {0, -2}


def test_membrane_kinematics_from_the_sphere_chart():
    S = sphere_stokes()
    assert sp.simplify(S.incompressibility_ratio - 2 / (S.l * (S.l + 1))) == 0
    assert S.tension_force_parts == (-2 / S.R, 1 / S.R)


def test_rate_agrees_with_milner_safran_and_the_two_viscosity_form():
    S = sphere_stokes()
    l, sb, lam = S.l, S.sigma_bar, S.lam
    ms = (l + 2) * (l - 1) * l * (l + 1) * (l * (l + 1) + sb) / ((2 * l + 1) * (2 * l**2 + 2 * l - 1))
    assert prove_zero(S.relaxation_rate_equal_viscosities - ms).proved
    two = (l + 2) * (l - 1) * l * (l + 1) * (l * (l + 1) + sb) / (
        lam * (l - 1) * (2 * l**2 + 5 * l + 5) + (l + 2) * (2 * l**2 - l + 2))
    assert prove_zero(S.relaxation_rate - two).proved
    # a viscous interior slows every mode down; the rate vanishes as eta_in -> oo
    assert sp.limit(S.relaxation_rate.subs({l: 3, sb: 0}), lam, sp.oo) == 0


def test_no_slip_mutation_changes_the_rate():
    """Mutation: a membrane that does not conserve area locally (tangential velocity g(R) = f(R)/(l(l+1)))."""
    class Mutated(SphereStokes):
        @property
        def incompressibility_ratio(self):
            return 1 / (self.l * (self.l + 1))
    M = Mutated()
    S = sphere_stokes()
    assert not prove_zero(M.relaxation_rate - S.relaxation_rate).proved


def test_generated_kernel_matches_the_derivation_at_random_points():
    from symgeom.codegen import load
    K = load("vesicle")
    S = sphere_stokes()
    from symgeom.problems.vesicle.sphere_modes import sphere_modes
    M = sphere_modes()
    rate = sp.lambdify((S.l, S.sigma_bar, S.lam), S.relaxation_rate, "mpmath")
    stiff = sp.lambdify((M.ell, M.sigma_bar), M.mode_stiffness.subs(M.R, 1), "mpmath")
    rng = random.Random(19)
    ls = np.array([2.0, 3.0, 5.0, 10.0, 37.0])
    for _ in range(5):
        sb, lam = rng.uniform(-5, 200), rng.uniform(0.01, 50)
        out = K.relaxation_rate(l=ls, sigma_bar=sb, eta_ratio=lam)
        ks = K.mode_stiffness(l=ls, sigma_bar=sb)
        with mp.workdps(30):
            for i, l in enumerate(ls):
                ref = rate(mp.mpf(l), mp.mpf(sb), mp.mpf(lam))
                assert abs(out.omega[i] - float(ref)) <= 1e-13 * abs(float(ref))
                assert abs(out.dissipation[i] * out.omega[i] - float(stiff(mp.mpf(l), mp.mpf(sb)))) <= 1e-12 * abs(ks.k_l[i])
                assert abs(ks.variance[i] * ks.k_l[i] - 1) < 1e-14


@pytest.mark.parametrize("l,s", [(2, 0), (3, 10), (10, 10)])
def test_reproduce_rows_compute_the_kernel_value(l, s):
    from symgeom.registry import evaluate, get
    row = next(r for r in get("vesicle").row_list() if r.id == f"vesicle.relaxation.l{l}.s{s}")
    out = evaluate(row, {})
    assert out["status"] == "new"
    expected = (l + 2) * (l - 1) * l * (l + 1) * (l * (l + 1) + s) / ((2 * l + 1) * (2 * l * l + 2 * l - 1))
    assert abs(out["computed"] - expected) < 1e-12 * expected


def test_radial_collocation_reproduces_the_closed_form():
    """Independent numerics: the derived radial equations collocated inside and outside; exact (to
    round-off) once N exceeds the degree l + 2 of Lamb's polynomial solutions."""
    from symgeom.codegen import load
    from symgeom.problems.vesicle.stokes_numeric import relaxation_rate
    K = load("vesicle")
    for l, n in ((2, 8), (5, 12), (10, 16)):
        exact = float(K.relaxation_rate(l=float(l), sigma_bar=10.0, eta_ratio=3.0).omega)
        assert abs(relaxation_rate(l, 10.0, 3.0, n) - exact) < 1e-11 * exact
    assert abs(relaxation_rate(10, 10.0, 3.0, 6) - float(K.relaxation_rate(l=10.0, sigma_bar=10.0, eta_ratio=3.0).omega)) > 1e-3

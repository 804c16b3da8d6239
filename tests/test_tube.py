"""Tubular polymersome (Sec. IV E): Stokes solution, dynamical factor, growth rate, thresholds."""

import math

import mpmath as mp
import numpy as np
import pytest
import sympy as sp

from symgeom.problems.tube import evaluation as N
from symgeom.problems.tube.stokes import TubeStokes


@pytest.fixture(scope="module")
def stokes():
    return TubeStokes()


def test_stokes_flow_is_exact(stokes):
    assert stokes.stokes_residuals_zero
    assert stokes.membrane_velocity == sp.I * stokes.hdot / (stokes.q * stokes.a)


def test_dynamical_factor_agrees_with_review(stokes):
    assert stokes.agrees_with_review


def test_mutated_review_form_is_rejected(stokes):
    """Mutation: flipping the sign of the q a (I1 K0 - I0 K1) term must break the agreement."""
    x = stokes.x
    I0, I1, K0, K1 = sp.besseli(0, x), sp.besseli(1, x), sp.besselk(0, x), sp.besselk(1, x)
    wrong = -sp.Rational(1, 2) * (x * (I0**2 - I1**2) - 2 * I0 * I1) * (x * (K0**2 - K1**2) + 2 * K0 * K1) \
        / (I1 * K1 + I0 * K0 - x * (I1 * K0 - I0 * K1))
    v = sp.N((stokes.dynamical_factor - wrong).subs(x, 1.3), 20)
    assert abs(v) > 1e-3


def _ref(x):
    x = mp.mpf(x)
    return review_dynamical_factor_mp(x)


def review_dynamical_factor_mp(x):
    I0, I1, K0, K1 = mp.besseli(0, x), mp.besseli(1, x), mp.besselk(0, x), mp.besselk(1, x)
    return -(x * (I0**2 - I1**2) - 2 * I0 * I1) * (x * (K0**2 - K1**2) + 2 * K0 * K1) \
        / (I1 * K1 + I0 * K0 + x * (I1 * K0 - I0 * K1)) / 2


HARD = [1e-8, 3e-7, 1e-5, 1e-3, 0.05, 0.3, 1.0, 1.999999, 2.0, 2.000001, 7.5, 29.99999, 30.0, 30.00001,
        100.0, 699.0, 710.0, 720.0, 5000.0, 1e4]


def test_dynamical_factor_against_mpmath_50_digits():
    with mp.workdps(50):
        xs = np.array(HARD + list(np.logspace(-8, 4, 97)))
        v = N.dynamical_factor(xs)
        err = max(abs(float((mp.mpf(float(a)) - _ref(float(x))) / _ref(float(x)))) for a, x in zip(v, xs))
    assert err <= 1e-12


def test_derived_expression_is_what_numpy_evaluates(stokes):
    f = sp.lambdify(stokes.x, stokes.dynamical_factor, modules="mpmath")
    with mp.workdps(40):
        for x in (0.01, 0.7, 3.3, 45.0):
            assert abs(float(f(mp.mpf(x))) / N.dynamical_factor(x) - 1) < 1e-12


def test_naive_formula_fails_where_ours_does_not():
    x = 800.0
    with np.errstate(all="ignore"):
        naive = _naive(x)
    assert not np.isfinite(naive) or abs(naive / N.dynamical_factor(x) - 1) > 1e-6
    assert np.isfinite(N.dynamical_factor(x))


def _naive(x):
    from scipy import special
    return -0.5 * (x * (special.iv(0, x)**2 - special.iv(1, x)**2) - 2 * special.iv(0, x) * special.iv(1, x)) \
        * (x * (special.kv(0, x)**2 - special.kv(1, x)**2) + 2 * special.kv(0, x) * special.kv(1, x)) \
        / (special.iv(1, x) * special.kv(1, x) + special.iv(0, x) * special.kv(0, x)
           + x * (special.iv(1, x) * special.kv(0, x) - special.iv(0, x) * special.kv(1, x)))


def test_growth_rate_vectorized_and_limits():
    qa = np.array([1e-8, 0.5, 1.0, 10.0, 1e4])
    g = N.growth_rate(qa, 3.0, 1000.0)
    assert g.shape == qa.shape
    ginf = N.growth_rate(qa, 3.0, np.inf)
    assert np.allclose(ginf, -(qa**4 + 3 * qa**2 - 2) / 2, rtol=1e-14)
    assert abs(g[0]) < 1e-9           # the solvent forces lambda -> 0 as q -> 0 (finite l_SD)
    assert isinstance(N.growth_rate(0.5, 3.0, np.inf), float)
    with pytest.raises(ValueError):
        N.dynamical_factor(0.0)
    with pytest.raises(ValueError):
        N.growth_rate(1.0, 1.0, 0.0)


def test_growth_rate_against_mpmath():
    with mp.workdps(50):
        for x, pb, l in [(0.2, 3.0, 1000.0), (1.5, -5.0, 1000.0), (1e-3, 2.0, 10.0), (300.0, 3.0, 1000.0)]:
            La = _ref(x)
            ref = -(mp.mpf(x)**4 + pb * mp.mpf(x)**2 + 1 - pb) / (2 + 1 / (La * l))
            assert abs(float(N.growth_rate(x, pb, l) / ref) - 1) < 1e-12


@pytest.fixture(scope="module")
def lin():
    from symgeom.problems.tube.linear import TubeLinearization
    return TubeLinearization()


def test_thresholds(lin):
    assert lin.p0 == sp.Rational(-1, 2)
    assert lin.pearling_threshold == 1
    assert lin.pearling_critical_tension == sp.Rational(3, 2)
    b = lin.buckling
    assert sp.simplify(b["pbar"] + 2 * (1 + sp.sqrt(2))) == 0
    assert sp.simplify(b["qa"] - sp.sqrt(1 + sp.sqrt(2))) == 0
    # the review's q* a = 1 + sqrt 2 is not where E has its double root
    E = lin.E_dimensionless.subs(lin.pbar, b["pbar"])
    assert abs(float(E.subs(lin.x, 1 + sp.sqrt(2)))) > 1 and abs(float(E.subs(lin.x, b["qa"]))) < 1e-12


def test_growth_rate_derivation_matches_polygrowth(lin):
    assert lin.growth_rate_agrees_with_review


def test_fastest_growth():
    from symgeom.problems.tube.linear import fastest_growth
    r = fastest_growth(3, math.inf)
    assert r["qa_exact"] == 0 and r["rate_exact"] == 1
    r = fastest_growth(3, 1000.0)
    assert 0.1 < r["qa"] < 0.4
    eps = 1e-4
    assert N.growth_rate(r["qa"], 3.0, 1000.0) >= max(N.growth_rate(r["qa"] * (1 + eps), 3.0, 1000.0),
                                                       N.growth_rate(r["qa"] * (1 - eps), 3.0, 1000.0))


def test_tension_perturbation_model(lin):
    """The tangential balance fixes gamma_1; without solvent the damping is 4 mu/a^2 (dissipation
    2 mu S_ab S^ab = 4 mu hdot^2/a^2), twice that of eq. polygrowth."""
    il = sp.Symbol("il", nonnegative=True)
    g = lin.growth_rate_with_tension_perturbation
    g0 = sp.cancel(g.subs(il, 0))
    assert sp.expand(g0 + lin.E_dimensionless / 4) == 0
    # dimensionless: a and mu cancel
    v1 = sp.N(g.subs({lin.pbar: 3, il: sp.Rational(1, 1000), lin.a: 1, lin.mu: 1, lin.x: sp.Rational(3, 10)}), 20)
    v2 = sp.N(g.subs({lin.pbar: 3, il: sp.Rational(1, 1000), lin.a: 2, lin.mu: 3, lin.x: sp.Rational(3, 10)}), 20)
    assert abs(v1 - v2) < 1e-15 * abs(v1)
    # the solvent adds damping: slower than without solvent, and slower than eq. polygrowth
    assert 0 < v1 < g0.subs({lin.pbar: 3, lin.x: sp.Rational(3, 10)})
    assert v1 < N.growth_rate(0.3, 3.0, 1000.0)

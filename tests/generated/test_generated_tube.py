"""generated/tube.py against the derived Stokes solution evaluated with mpmath (50 digits)."""

import mpmath as mp
import numpy as np
import pytest
import sympy as sp

from symgeom.codegen import load

HARD = [1e-8, 3e-7, 1e-5, 1e-3, 0.05, 0.3, 1.0, 1.999999, 2.0, 2.000001, 7.5, 29.99999, 30.0, 30.00001,
        100.0, 699.0, 710.0, 720.0, 5000.0, 1e4]


@pytest.fixture(scope="module")
def tube():
    return load("tube")


@pytest.fixture(scope="module")
def reference():
    """The derived dynamical factor (not the review's printed form) as an mpmath function."""
    from symgeom.problems.tube.stokes import TubeStokes
    e = TubeStokes().dynamical_factor
    (x,) = e.free_symbols
    return sp.lambdify(x, e, modules="mpmath")


def test_dynamical_factor_hard_cases(tube, reference):
    xs = np.array(HARD + list(np.logspace(-8, 4, 60)))
    v = tube.dynamical_factor(xs)
    with mp.workdps(50):
        err = max(abs(float((mp.mpf(float(a)) - reference(mp.mpf(float(x)))) / reference(mp.mpf(float(x)))))
                  for a, x in zip(v, xs))
    assert err <= 1e-12


def test_growth_rate_against_mpmath_and_infinite_lsd(tube, reference):
    xs = np.array([1e-6, 0.2, 0.8, 1.5, 3.0, 40.0, 800.0])
    for pbar in (3.0, -5.0):
        for lsd in (1000.0, np.inf):
            g = tube.growth_rate(xs, pbar, lsd)
            with mp.workdps(50):
                for a, x in zip(g, xs):
                    X = mp.mpf(float(x))
                    E = X**4 + pbar * X**2 + 1 - pbar
                    La = reference(X)
                    ref = -E / (2 + (0 if lsd == np.inf else 1 / (mp.mpf(lsd) * La)))
                    assert abs(float((a - ref) / ref)) < 1e-12


def test_vectorized_and_errors(tube):
    assert tube.dynamical_factor(np.ones((2, 3))).shape == (2, 3)
    assert isinstance(tube.growth_rate(0.5, 3.0, np.inf), float)
    with pytest.raises(ValueError, match="positive"):
        tube.dynamical_factor(-1.0)
    with pytest.raises(ValueError, match="lsd_over_a"):
        tube.growth_rate(0.5, 3.0, 0.0)


def test_docstring_examples(tube):
    """The examples' values come from the exact Stokes solution (the spec's reference)."""
    import doctest
    res = doctest.testmod(tube)
    assert res.attempted >= 4 and res.failed == 0


def test_pieces_join_continuously(tube, reference):
    """Across the piece boundaries qa = 2 and 30 the values agree with the exact function on both sides."""
    for b in (2.0, 30.0):
        xs = b * (1 + np.array([-1e-12, 0.0, 1e-12]))
        v = tube.dynamical_factor(xs)
        with mp.workdps(50):
            ref = [reference(mp.mpf(float(x))) for x in xs]
        assert max(abs(float((a - r) / r)) for a, r in zip(v, ref)) < 3e-14


def test_imports_no_sympy():
    import subprocess
    import sys
    code = ("import sys; from symgeom.codegen import load; m = load('tube'); m.dynamical_factor(1.0); "
            "print('sympy' in sys.modules)")
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True)
    assert out.stdout.strip() == "False"


def test_elastic_factor_and_si_growth_rate_are_the_derived_expressions():
    """The generated E(q) and SI growth rate against the derivation's expressions at random points (mpmath)."""
    import mpmath as mp
    import sympy as sp

    from symgeom.generated import tube as generated
    from symgeom.problems.tube.linear import shared_linearization
    T = shared_linearization()
    x, pbar = T.x, T.pbar
    E = sp.lambdify((x, pbar), T.E_dimensionless, "mpmath")
    La, l = sp.symbols("Lambda_a l", positive=True)
    g = sp.lambdify((x, pbar, La, l), T.growth_rate, "mpmath")
    rng = np.random.default_rng(7)
    for _ in range(20):
        xv, pv = float(rng.uniform(0.05, 4.0)), float(rng.uniform(-7.0, 5.0))
        lav, kappa, a = float(rng.uniform(0.01, 0.5)), float(rng.uniform(0.5, 2.0)), float(rng.uniform(0.5, 2.0))
        eta, mu = float(rng.uniform(0.1, 3.0)), float(rng.uniform(0.1, 3.0))
        with mp.workdps(30):
            e_ref = float(E(mp.mpf(xv), mp.mpf(pv)))
            rate_ref = float(g(mp.mpf(xv), mp.mpf(pv), mp.mpf(lav), mp.mpf(mu) / (mp.mpf(eta) * a)) * kappa / (mu * a * a))
        assert float(generated.elastic_factor(x=xv, pbar=pv, c0a=0.0)) == pytest.approx(e_ref, rel=1e-12, abs=1e-12)
        got = float(generated.growth_rate_si(x=xv, pbar=pv, Lambda_a=lav, kappa=kappa, a=a, eta=eta, mu=mu, c0a=0.0))
        assert got == pytest.approx(rate_ref, rel=1e-11)
    # either viscosity zero: the limits of the derived rate
    e = float(generated.elastic_factor(x=0.7, pbar=2.0, c0a=0.0))
    assert float(generated.growth_rate_si(x=0.7, pbar=2.0, Lambda_a=0.2, kappa=1.0, a=1.0, eta=0.0, mu=1.0, c0a=0.0)) \
        == pytest.approx(-e / 2, rel=1e-14)
    assert float(generated.growth_rate_si(x=0.7, pbar=2.0, Lambda_a=0.2, kappa=1.0, a=1.0, eta=1.0, mu=0.0, c0a=0.0)) \
        == pytest.approx(-e * 0.2, rel=1e-14)

    # with spontaneous curvature c0 a: the q^2 coefficient shifts by 2 c0 a
    assert float(generated.elastic_factor(x=0.7, pbar=2.0, c0a=0.3)) == pytest.approx(e + 2 * 0.3 * 0.49, rel=1e-14)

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


def _tube_scene(c0="2e5 1/m", given='pbar = "3"'):
    from symgeom.scenes.spec import parse
    return parse(f'''
[scene]
object = "tube"
question = "stability"
[geometry]
a = "1 um"
[energy]
terms = ["bend", "tension", "pressure", "spontaneous"]
[parameters]
kappa = "1e-19 J"
eta = "1e-3 Pa*s"
eta_s = "1e-6 Pa*s*m"
c0 = "{c0}"
{given}
''', default_name="tube_c0")


def test_tube_scene_carries_spontaneous_curvature(tmp_path):
    """The pearling run with c0 a = 0.2 against the spontaneous derivation (lambdified, not the kernel)."""
    import numpy as np

    from symgeom.problems.tube.stokes import TubeStokes
    from symgeom.scenes.plan import plan
    from symgeom.scenes.run import run_scene
    p = plan(_tube_scene())
    assert p.options["spontaneous"] is True and "spontaneous" in p.kept()
    res = run_scene(p, progress=False, cache_dir=str(tmp_path))
    T = spontaneous_tube()
    a, kappa, eta, mu, c0 = 1e-6, 1e-19, 1e-3, 1e-6, 2e5
    La, l = sp.symbols("Lambda_a l", positive=True)
    rate = sp.lambdify((T.x, La), T.growth_rate.subs({T.pbar: 3, l: mu / (eta * a), T.c0: c0, T.a: a}), "mpmath")
    D = TubeStokes()
    lam = sp.lambdify(D.x, D.dynamical_factor, "mpmath")
    for x, got in list(zip(res.arrays["qa"], res.arrays["rate"]))[::80]:
        expected = float(rate(x, lam(x))) * kappa / (mu * a**2)
        assert got == pytest_approx(expected)
    # gamma given instead of pbar: the Laplace balance with c0 gives the same pbar
    g = float(T.tension_base.subs({T.p: 3 * kappa / a**3, T.a: a, T.kappa: kappa, T.c0: c0}))
    p2 = plan(_tube_scene(given=f'gamma = "{g!r} N/m"'))
    assert abs(p2.scene.parameters["pbar"] - 3.0) < 1e-9
    assert np.isfinite(res.summary["fastest_rate"])


def pytest_approx(value):
    import pytest
    return pytest.approx(value, rel=1e-9)

"""Euler buckling of a compressed filament: the derived operator, its loads and rates against closed
forms no one here computed (Euler's pi^2 n^2, the roots of tan k = k and tan(k/2) = k/2 by mpmath), an
independent method (shooting), and the scene model."""

import math

import mpmath as mp
import numpy as np
import pytest
import sympy as sp

from symgeom.errors import SceneError
from symgeom.numerics.evp import PolyOdeEvp
from symgeom.problems.filament_buckling.derivation import derivation
from symgeom.problems.filament_buckling.solve import boundary_conditions, critical_loads, growth_rates


def test_the_derived_equation_is_zeta_x_t_plus_A_x4_plus_P_x2():
    d = derivation()
    x = d.x
    expected = d.zeta_perp * x.shift(d.t) + d.A * x.shift(d.s, 4) + d.P * x.shift(d.s, 2)
    assert sp.expand(d.shape_first_order - expected) == 0
    assert sp.expand(d.tension_zeroth_order + d.Lambda0.shift(d.s)) == 0     # Lambda_0' = 0
    lhs, rhs, pbar = d.dimensionless_operator
    assert lhs.coefficients == {2: pbar, 4: 1} and rhs.coefficients == {0: -1}


def test_hinged_hinged_loads_and_rates_are_eulers():
    loads = critical_loads(("hinged", "hinged"), modes=5)
    assert np.allclose(loads / math.pi**2, [1, 4, 9, 16, 25], rtol=1e-11)
    for pbar in (0.0, 5.0, 30.0, 120.0):
        k = math.pi * np.arange(1, 5)
        exact = np.sort(pbar * k**2 - k**4)[::-1]
        assert np.allclose(growth_rates(pbar, modes=4), exact, rtol=1e-10, atol=1e-8)


def _mp_root(f, guess):
    return float(mp.findroot(f, guess) ** 2)


def test_clamped_loads_against_the_transcendental_equations():
    # clamped-hinged: k^2 with tan k = k (k = 4.4934); clamped-clamped: 4 pi^2, then k^2 with tan(k/2) = k/2
    ch = _mp_root(lambda k: mp.tan(k) - k, 4.49)
    cc2 = _mp_root(lambda k: mp.tan(k / 2) - k / 2, 8.99)
    assert critical_loads(("clamped", "hinged"))[0] == pytest.approx(ch, rel=1e-11)
    assert critical_loads(("hinged", "clamped"))[0] == pytest.approx(ch, rel=1e-11)   # mirror
    cc = critical_loads(("clamped", "clamped"), modes=2)
    assert cc[0] == pytest.approx(4 * math.pi**2, rel=1e-11) and cc[1] == pytest.approx(cc2, rel=1e-11)


def test_loads_converge_in_n_and_agree_with_shooting():
    for ends in (("clamped", "hinged"), ("clamped", "clamped")):
        assert np.allclose(critical_loads(ends, n=32, modes=3), critical_loads(ends, n=64, modes=3), rtol=1e-10)
    # an independent method: at the marginal load, the shooting determinant (scipy DOP853) of the
    # growth-rate problem f'''' + pbar f'' = -sigma f vanishes at sigma = 0 and not at a nearby sigma
    pbar = critical_loads(("clamped", "hinged"))[0]
    evp = PolyOdeEvp(((), (), (pbar,), (), (1.0,)), ((-1.0,),), boundary_conditions(("clamped", "hinged")))
    assert abs(evp.shooting_determinant(0.0)) < 1e-9 * abs(evp.shooting_determinant(1.0))


def test_a_mutated_operator_gives_other_loads():
    """Mutation check: the sign of the load term decides buckling; flipped, nothing buckles."""
    lhs = ((), (), (), (), (1.0,))
    flipped = PolyOdeEvp(lhs, ((), (), (1.0,)), boundary_conditions(("hinged", "hinged"))).eigenvalues(48)
    flipped = flipped[np.abs(flipped.imag) < 1e-8].real
    assert np.all(flipped < 0)


def test_only_held_ends():
    with pytest.raises(Exception, match="held at both ends"):
        boundary_conditions(("clamped", "free"))


# ------------------------------------------------------------------------------ scene
def _scene(tmp_path, base="hinged", tip="hinged", extra=""):
    from symgeom.scenes.spec import parse
    return parse(f'''
[scene]
object = "filament"
question = "stability"
[geometry]
L = "10 um"
a = "10 nm"
[parameters]
A = "4e-26 J*m"
eta = "1e-3 Pa*s"
compression = "1e-14 N"
{extra}
[boundary]
base = "{base}"
tip = "{tip}"
''', default_name="column")


def test_scene_plans_and_runs_buckling(tmp_path):
    from symgeom.scenes.plan import plan
    from symgeom.scenes.run import run_scene
    p = plan(_scene(tmp_path))
    assert p.model == "filament.buckling" and p.options["tip_slides"] is True
    assert p.scale("P/P_E").value == pytest.approx(1e-14 / (math.pi**2 * 4e-26 / 1e-10), rel=1e-12)
    res = run_scene(p, progress=False, cache_dir=str(tmp_path / "cache"))
    s = res.summary
    assert s["critical_load"] == pytest.approx(math.pi**2 * 4e-26 / 1e-10, rel=1e-10)
    assert s["stable"] is False and s["unstable_modes"] == 1
    zeta = p.scene.parameters["zeta_perp"]
    k = math.pi / 1e-5
    assert s["growth_rates"][0] == pytest.approx((1e-14 * k**2 - 4e-26 * k**4) / zeta, rel=1e-9)
    cc = run_scene(plan(_scene(tmp_path, "clamped", "clamped")), progress=False, cache_dir=str(tmp_path / "cache"))
    assert cc.summary["critical_load"] == pytest.approx(4 * math.pi**2 * 4e-26 / 1e-10, rel=1e-10)
    assert cc.summary["stable"] is True


def test_scene_refusals(tmp_path):
    from symgeom.scenes.plan import plan
    with pytest.raises(SceneError, match="boundary"):
        plan(_scene(tmp_path, "clamped", "free"))
    with pytest.raises(SceneError, match="not both"):
        plan(_scene(tmp_path, extra='omega0 = "10 1/s"'))

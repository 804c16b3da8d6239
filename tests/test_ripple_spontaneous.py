"""Spontaneous curvature on a flat membrane: derived from the energy, it acts as the tension kappa c0^2/2;
the ripple scene carries it when the plan says it matters, the nonlinear flat model refuses it."""

import math

import pytest
import sympy as sp

from symgeom.problems.ripple.derivation import spontaneous_ripple


def test_rate_with_spontaneous_curvature():
    d = spontaneous_ripple()
    R = d.ripple
    q, kappa, gamma, eta, c0 = R.q, R.kappa, R.gamma, R.eta, d.c0
    assert sp.simplify(d.rate - (-(kappa * q**3 + (gamma + kappa * c0**2 / 2) * q) / (4 * eta))) == 0
    # c0 = 0: the review's ripple (the hand-linearized derivation of symgeom.problems.ripple.linear)
    assert sp.simplify(d.rate.subs(c0, 0) - R.rate) == 0
    assert sp.expand(d.normal_force_orders[0]) == 0          # the flat state is an equilibrium for any c0


def test_the_derivation_sees_the_energy():
    """Mutation check: with the helfrich energy (no c0) the force has no c0 and the rate is the review's."""
    from symgeom.geometry import charts
    from symgeom.linearize import Perturbation
    from symgeom.mechanics.energies import helfrich, soap_film
    from symgeom.mechanics.membrane import normal_force
    first = Perturbation(("h",)).orders(normal_force(charts.monge(), helfrich(kappabar=0) + soap_film()), 1)[1]
    assert sp.Symbol("c_0") not in sp.expand(first).free_symbols
    assert sp.Symbol("c_0") in spontaneous_ripple().normal_force_orders[1].free_symbols


def _flat(question, c0="1 1/um", extra=""):
    from symgeom.scenes.spec import parse
    return parse(f'''
[scene]
object = "flat-membrane"
question = "{question}"
[geometry]
L = "10 um"
[energy]
terms = ["bend", "tension", "spontaneous"]
[parameters]
kappa = "1e-19 J"
eta = "1e-3 Pa*s"
gamma = "1e-8 N/m"
c0 = "{c0}"
{extra}
''', default_name="spontaneous")


def test_ripple_scene_carries_spontaneous_curvature(tmp_path):
    from symgeom.scenes.plan import plan
    from symgeom.scenes.run import run_scene
    p = plan(_flat("stability"))
    assert p.options["spontaneous"] is True and "spontaneous" in p.kept()
    s = run_scene(p, progress=False, cache_dir=str(tmp_path)).summary
    kappa, eta, gamma, c0 = 1e-19, 1e-3, 1e-8, 1e6
    for q, rate in zip(s["q"], s["rates"]):
        assert rate == pytest.approx(-(kappa * q**3 + (gamma + kappa * c0**2 / 2) * q) / (4 * eta), rel=1e-12)
    assert s["effective_tension"] == pytest.approx(gamma + kappa * c0**2 / 2)
    small = plan(_flat("stability", c0="1e-3 1/um"))          # |c0|/q_min = 1.6e-3: dropped
    assert small.options["spontaneous"] is False and "spontaneous" not in small.kept()


def test_nonlinear_flat_model_carries_spontaneous_curvature_and_agrees_with_the_ripple(tmp_path):
    """The nonlinear Monge run (the exact force of (kappa/2)(2H - c0)^2) and the ripple's linear theory (the
    spontaneous ripple derivation) give the same small-amplitude rates: two derivations, one answer."""
    from symgeom.scenes.plan import plan
    from symgeom.scenes.run import run_scene
    dynamics = plan(_flat("dynamics"))
    assert dynamics.options["spontaneous"] is True and dynamics.term("spontaneous").status == "kept"
    out = run_scene(dynamics, progress=False, cache_dir=str(tmp_path)).summary
    assert out["spontaneous"] is True and out["max_rel_diff"] < 1e-6
    ripple = run_scene(plan(_flat("stability")), progress=False, cache_dir=str(tmp_path)).summary
    L = dynamics.scene.parameters["L"]
    for (mx, my), rate in zip(out["modes"], out["measured_rates"]):
        q = 2 * math.pi * math.hypot(mx, my) / L
        kappa, eta, gamma_eff = 1e-19, 1e-3, ripple["effective_tension"]
        assert rate == pytest.approx(-(kappa * q**3 + gamma_eff * q) / (4 * eta), rel=1e-6)
    assert math.isfinite(plan(_flat("dynamics", c0="1e-3 1/um")).scale("c0 /q_min").value)
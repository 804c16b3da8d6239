"""Linearization engine (symgeom.linearize) and the tube's first-order geometry (Sec. IV E)."""

import pytest
import sympy as sp

from symgeom.algebra import prove_zero
from symgeom.jets import InverseSymbol, JetSymbol, RootSymbol, unknown
from symgeom.linearize import LinearOperator, NormalMode, Perturbation
from symgeom.linearize.modes import ModeError
from symgeom.linearize.perturb import PerturbationError, expand_atoms, taylor_coefficients

z, t, q, s = sp.symbols("z t q sigma")
a = sp.Symbol("a", positive=True)


def test_taylor_coefficients_of_a_rational_function():
    h = unknown("h", z)
    P = Perturbation(("h",))
    c = P.orders(1 / (a + h) ** 2, 2)
    assert c == (a**-2, -2 * h / a**3, 3 * h**2 / a**4)


def test_first_order_fast_path_matches_differentiation_through_atoms():
    h = unknown("h", z)
    hz = h.shift(z)
    w = RootSymbol("w", 1 + hz**2 + h)
    u = InverseSymbol("u", a**2 + h * hz + 2 * h)
    F = (w * u * (a + h) + hz**3 * w + h.shift(z, 2) * u**2) * (1 + sp.Symbol("epsilon"))
    P = Perturbation(("h",))
    slow = P.orders(F, 1)[1]
    fast = P.first_order(F)
    assert prove_zero(slow - fast).proved
    assert prove_zero(P.base(F) - P.orders(F, 1)[0]).proved
    # mutation: dropping the chain rule through the atoms changes the answer
    wrong = sum(sp.diff(F, j).xreplace(P.base_values(F)) * j for j in (h, hz, h.shift(z, 2)))
    assert not prove_zero(sp.cancel(wrong) - fast).proved


def test_term_pass_equals_derivatives_with_atoms_eps_and_nonpolynomial_factors():
    h, g = unknown("h", z), unknown("g", z)
    hz = h.shift(z)
    eps = sp.Symbol("epsilon")
    w = RootSymbol("w", a**2 + 2 * a * h + hz**2)          # base value a, first order h
    u = InverseSymbol("u", 1 + h + g)                       # g is not perturbed: base 1/(1 + g)
    F = (w**3 * u * hz + w * u**2 * (g + h.shift(z, 2)) + eps * w * g + h**2 * w + 1 / (a + h) * w
         + sp.sin(hz) * u + eps * hz + (1 + hz) ** 2 * g)
    P = Perturbation(("h",))
    for norm in (sp.cancel, None):
        fast = P.first_order(F, normalise=norm)
        ref = P.first_order(F, normalise=norm, method="derivatives")
        assert prove_zero(fast - ref).proved
    assert P.first_order(F) == P.first_order(F, method="derivatives")
    assert prove_zero(P.first_order(F) - P.orders(F, 1)[1]).proved
    # mutations: a wrong atom first order (w_1 = (square)_1 instead of (square)_1/(2 w_0)) is caught
    wrong = Perturbation(("h",))
    object.__setattr__(wrong, "_atom_orders", lambda at, cache: (
        sp.sqrt(a**2), {h: 2 * a}) if at == w else Perturbation._atom_orders(wrong, at, cache))
    assert not prove_zero(wrong.first_order(F) - P.first_order(F)).proved
    with pytest.raises(PerturbationError, match="method"):
        P.first_order(F, method="series")
    with pytest.raises(PerturbationError, match="vanishes at the base"):
        P.first_order(RootSymbol("r", h**2 + hz**2) * hz)


@pytest.fixture(scope="module")
def monge_forces():
    from symgeom.geometry import charts
    from symgeom.mechanics.energies import helfrich, spontaneous_curvature
    from symgeom.mechanics.membrane import normal_force
    M = charts.monge()
    return {"helfrich": normal_force(M, helfrich(kappabar=0)), "spontaneous": normal_force(M, spontaneous_curvature())}


def test_term_pass_equals_derivatives_on_the_monge_spontaneous_force(monge_forces):
    """The motivating case: n . f of (kappa/2)(2H - c_0)^2 on a Monge patch (431 terms)."""
    F = monge_forces["spontaneous"]
    P = Perturbation(("h",))
    fast, ref = P.first_order(F), P.first_order(F, method="derivatives")
    assert fast == ref and prove_zero(fast - ref).proved
    jets = {sym.name: sym for sym in F.free_symbols}
    j = lambda nx, ny: jets["h_" + "x" * nx + "y" * ny]
    k, c0 = sp.Symbol("kappa"), sp.Symbol("c_0")
    expect = -k * (j(4, 0) + 2 * j(2, 2) + j(0, 4)) + k * c0**2 / 2 * (j(2, 0) + j(0, 2))
    assert prove_zero(fast - expect).proved


def test_expand_atoms_and_errors():
    x = sp.Symbol("x")
    w = RootSymbol("w", 1 + x**2)
    assert expand_atoms(w + InverseSymbol("u", x)) == sp.sqrt(1 + x**2) + 1 / x
    with pytest.raises(PerturbationError):
        taylor_coefficients(x, x, -1)
    with pytest.raises(PerturbationError):
        Perturbation(())


def test_normal_mode_turns_jets_into_powers():
    h = unknown("h", z, t)
    m = NormalMode("h", {z: q, t: s})
    assert m.apply(h.shift(z, 4) - 2 * h.shift(t)) == q**4 * sp.Symbol("hhat") - 2 * sp.I * s * sp.Symbol("hhat")
    # partial mode: the remaining coordinate keeps jets of the amplitude
    m2 = NormalMode("h", {t: s}, amplitude="f")
    e = m2.apply(h.shift(z, 2).shift(t))
    assert e == sp.I * s * JetSymbol("f", (z,), (2,))
    with pytest.raises(ModeError):
        m.apply(h**2)


def test_linear_operator_reads_coefficients():
    f = unknown("f", z)
    L = LinearOperator(z * f.shift(z, 3) + 2 * f, "f", z)
    assert L.coefficients == {0: 2, 3: z} and L.order == 3
    with pytest.raises(ModeError):
        LinearOperator(f.shift(z) + 1, "f", z).coefficients


@pytest.fixture(scope="module")
def tube():
    from symgeom.problems.tube.linear import TubeLinearization
    return TubeLinearization()


def test_tube_curvatures_first_order(tube):
    h, hzz = tube.h, tube.h.shift(tube.z, 2)
    H0, H1 = tube.mean_curvature_orders
    assert prove_zero(H0 + 1 / (2 * a)).proved
    assert prove_zero(H1 - (h / a**2 + hzz) / 2).proved
    K0, K1 = tube.gaussian_curvature_orders
    assert K0 == 0 and prove_zero(K1 + hzz / a).proved
    rep = tube.curvature_report
    assert rep == {"H_base_agrees": True, "H_first_order_agrees": False, "H_first_order_opposite_sign": True,
                   "K_agrees": True}


def test_tube_continuity(tube):
    # i q V^z = -hdot/a
    Vz = tube.continuity_mode
    assert prove_zero(sp.I * tube.q * Vz + sp.Symbol("hdot__hat") / a).proved


def test_tube_forces_and_E(tube):
    k = tube.kappa
    h = tube.h
    f0, f1 = tube.bending_normal_force_orders
    assert prove_zero(f0 - k / (2 * a**3)).proved
    assert prove_zero(f1 + k * (h.shift(tube.z, 4) + h.shift(tube.z, 2) / (2 * a**2) + 3 * h / (2 * a**4))).proved
    assert tube.viscous_normal_force_orders[1] == -2 * tube.mu * tube.hdot / a**2
    rep = tube.E_report
    assert rep["agrees_q4a4"] and not rep["agrees_q4a2"]
    assert rep["degree_q4a4"] == -4 and rep["degree_q4a2"] is None
    g = tube.gispk_report
    assert g["derived_degree"] == -2 and g["review_degree"] == -3 and g["review_equals_derived_over_a"]


def test_tube_viscous_force_on_perturbed_chart_matches(tube):
    assert prove_zero(tube.viscous_normal_force_on_perturbed_chart()[1] - tube.viscous_normal_force_orders[1]).proved


@pytest.mark.slow
def test_tube_bending_force_from_guven_stress_matches(tube):
    """The mechanics layer's normal force (Guven stress of Helfrich), linearized whole."""
    f0, f1 = tube.bending_normal_force_from_mechanics()
    g0, g1 = tube.bending_normal_force_orders
    assert prove_zero(f0 - g0).proved and prove_zero(f1 - g1).proved


def test_ripple_force_from_mechanics_matches_geometry(monge_forces):
    from symgeom.problems.ripple.linear import RippleDerivation
    R = RippleDerivation()
    P = Perturbation(("h",))
    fb = P.first_order(monge_forces["helfrich"]).subs(sp.Symbol("kappa"), R.kappa)
    expected = R.normal_force_first_order.subs(R.gamma, 0)
    assert prove_zero(fb - expected).proved

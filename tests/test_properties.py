"""Property tests: the geometric identities hold exactly on random polynomial charts."""

import sympy as sp
from hypothesis import HealthCheck, given, settings, strategies as st

from symgeom.algebra import nonzero_somewhere, prove_zero
from symgeom.errors import ChartError
from symgeom.geometry import Surface
from symgeom.geometry.surface import dot

u, v = sp.symbols("u v", real=True)
MONOMIALS = [sp.S.One, u, v, u * v, u**2, v**2, u**2 * v, u * v**2]

coef = st.integers(min_value=-3, max_value=3)
poly = st.lists(coef, min_size=len(MONOMIALS), max_size=len(MONOMIALS)).map(
    lambda cs: sum(c * m for c, m in zip(cs, MONOMIALS)))


def make(p1, p2, p3):
    try:
        return Surface([u + p1 / 4, v + p2 / 4, p3], (u, v), name="random-poly")
    except ChartError:
        return None


SETTINGS = settings(max_examples=6, deadline=None, suppress_health_check=[HealthCheck.too_slow])


@SETTINGS
@given(poly, poly, poly)
def test_codazzi_and_egregium_random_charts(p1, p2, p3):
    S = make(p1, p2, p3)
    if S is None:
        return
    dK = S.second_form_tensor.covariant_derivative()
    assert prove_zero(dK[0, 1, 1] - dK[1, 0, 1]).proved
    assert prove_zero(dK[0, 1, 0] - dK[1, 0, 0]).proved
    assert prove_zero(S.intrinsic_gaussian_curvature - S.gaussian_curvature).proved


@SETTINGS
@given(poly, poly, poly)
def test_gauss_weingarten_random_charts(p1, p2, p3):
    S = make(p1, p2, p3)
    if S is None:
        return
    t, n, K, G = S.tangents, S.normal, S.second_form, S.christoffel
    for a in range(2):
        for b in range(2):
            r = S.d(t[b], a) - K[a, b] * n - sum((G[c][a][b] * t[c] for c in range(2)), sp.zeros(3, 1))
            assert prove_zero(r).proved
    assert prove_zero(dot(n, n) - 1).proved


@SETTINGS
@given(poly, poly, poly)
def test_mutated_identity_fails_on_random_curved_charts(p1, p2, p3):
    S = make(p1, p2, p3)
    if S is None or not nonzero_somewhere(S.gaussian_curvature):
        return
    assert not prove_zero(S.intrinsic_gaussian_curvature - 2 * S.gaussian_curvature).proved


# ------------------------------------------------------------------ linearization
small = st.integers(min_value=-2, max_value=2)


@SETTINGS
@given(st.lists(st.tuples(small, st.integers(0, 2), st.integers(0, 2), st.integers(-1, 2), st.integers(0, 1)),
                min_size=1, max_size=6))
def test_first_order_term_pass_equals_derivatives(terms):
    """For random sums c h^i h_x^j w^k eps^l (w = sqrt(1 + h + h_x^2)) both first-order methods agree
    exactly, and with the Taylor coefficient of the eps-scaled expansion."""
    from symgeom.jets import RootSymbol, unknown
    from symgeom.linearize import Perturbation
    x = sp.Symbol("x")
    h = unknown("h", x)
    hx = h.shift(x)
    w = RootSymbol("w", 1 + h + hx**2)
    P = Perturbation(("h",))
    F = sum(c * h**i * hx**j * w**k * P.eps**e for c, i, j, k, e in terms)
    fast = P.first_order(F)
    assert fast == P.first_order(F, method="derivatives")
    assert prove_zero(fast - P.orders(F, 1)[1]).proved


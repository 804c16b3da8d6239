"""Issue 16: any surface a user writes down -- random elementary-function charts.

Every chart is built from random elementary functions (polynomials, quotients, sin, cos, sinh,
cosh, exp, log, sqrt, rational functions of sin/cos).  The properties: building it and computing H
and K raises no internal exception (only symgeom's own errors are allowed, and none is expected
here), and H, K agree at random points with an independent evaluation that symgeom does not
compute: the classical formulas K = (LN - M^2)/(EG - F^2), H = (EN - 2FM + GL)/(2(EG - F^2)) with
the derivatives of r taken by mpmath's numerical differentiation at 40 digits.
"""

import mpmath
import pytest
import sympy as sp
from hypothesis import HealthCheck, given, settings, strategies as st

from symgeom.errors import SymgeomError
from symgeom.geometry import Surface
from symgeom.geometry.ringframe import FieldFrame, frame

u, v = sp.symbols("u v", real=True)
a = sp.Symbol("a", positive=True)

LEAVES = [u, v, u * v, u + v, u - 2 * v, a * u, v / 2]
UNARY = [
    lambda x: sp.sin(x), lambda x: sp.cos(x), lambda x: sp.exp(x / 3), lambda x: sp.sinh(x / 2),
    lambda x: sp.cosh(x / 2), lambda x: sp.sqrt(2 + x**2), lambda x: sp.log(3 + x**2),
    lambda x: 1 / (3 + sp.sin(x)), lambda x: sp.cos(x) / (2 + sp.cos(x)), lambda x: x**2 / (1 + x**2),
    lambda x: sp.tan(x / 4),
]


@st.composite
def elementary(draw, depth=1):
    """A random elementary function of (u, v) (and the parameter a)."""
    if depth == 0 or draw(st.integers(0, 3)) == 0:
        return draw(st.sampled_from(LEAVES))
    kind = draw(st.integers(0, 2))
    if kind == 0:
        return draw(st.sampled_from(UNARY))(draw(elementary(depth - 1)))
    left, right = draw(elementary(depth - 1)), draw(elementary(depth - 1))
    return left + right if kind == 1 else left * right / 2


def test_example_charts_of_each_kind():
    """One chart of each kind of function, deterministic (the random test samples their combinations)."""
    for position in ([u, v, sp.sinh(u / 2) * sp.cos(v)], [u, v, sp.log(3 + u**2) + sp.sqrt(2 + v**2)],
                     [u + sp.tan(v / 4) / 5, v, sp.exp(u / 3) * v], [u, v, u * v / (1 + u**2)]):
        check_chart(position)


@st.composite
def charts(draw):
    """A graph over (u, v), a perturbed plane, or a surface of revolution with a random profile."""
    kind = draw(st.integers(0, 2))
    f, g = draw(elementary()), draw(elementary())
    if kind == 0:
        return [u, v, f]
    if kind == 1:
        return [u + f / 5, v, g]
    rho = 3 + sp.sin(f.subs(v, 0)) if f.subs(v, 0).has(u) else 3 + sp.cos(u)
    rho = rho.subs(u, v)
    return [rho * sp.cos(u), rho * sp.sin(u), v]


def classical_HK(position, point, values):
    """H and K from the classical formulas, derivatives by mpmath finite differences (independent)."""
    syms = [u, v] + sorted(values, key=lambda s: s.name)
    fs = [sp.lambdify(syms, c, modules="mpmath") for c in position]
    extra = [values[s] for s in syms[2:]]
    with mpmath.workdps(40):
        def r(i, nu, nv):
            return mpmath.diff(lambda x, y: fs[i](x, y, *extra), (point[0], point[1]), (nu, nv))
        ru = [r(i, 1, 0) for i in range(3)]
        rv = [r(i, 0, 1) for i in range(3)]
        ruu = [r(i, 2, 0) for i in range(3)]
        ruv = [r(i, 1, 1) for i in range(3)]
        rvv = [r(i, 0, 2) for i in range(3)]
        N = [ru[1] * rv[2] - ru[2] * rv[1], ru[2] * rv[0] - ru[0] * rv[2], ru[0] * rv[1] - ru[1] * rv[0]]
        nn = mpmath.sqrt(sum(x * x for x in N))
        n = [x / nn for x in N]

        def dot(p, q):
            return sum(x * y for x, y in zip(p, q))
        E, F, G = dot(ru, ru), dot(ru, rv), dot(rv, rv)
        L, M, Nn = dot(n, ruu), dot(n, ruv), dot(n, rvv)
        K = (L * Nn - M * M) / (E * G - F * F)
        H = (E * Nn - 2 * F * M + G * L) / (2 * (E * G - F * F))
    return H, K


def field_value(Fr, element, point, values):
    """A field element evaluated at a point (its machine form, sqrtg as sqrt of its square)."""
    from symgeom.algebra import clear_inverses
    from symgeom.jets import RootSymbol
    e = clear_inverses(Fr.expr(element))
    e = e.xreplace({w: sp.sqrt(w.square) for w in e.free_symbols if isinstance(w, RootSymbol)})
    subs = {u: sp.Rational(*point[0]), v: sp.Rational(*point[1])}
    subs.update({s: sp.Rational(x) for s, x in values.items()})
    return sp.N(e.xreplace(subs), 30)


POINTS = [((1, 3), (2, 7)), ((-2, 5), (3, 11)), ((3, 4), (-1, 6))]


@settings(max_examples=8, deadline=None, suppress_health_check=[HealthCheck.too_slow], derandomize=True)
@given(charts())
def test_random_elementary_charts_H_K_against_classical_formulas(position):
    check_chart(position)


def check_chart(position):
    try:
        S = Surface(position, (u, v), name="random-elementary", symbols=(a,))
        Fr = frame(S)
    except SymgeomError as e:  # a clear refusal is allowed only for a degenerate chart
        assert "degenerate" in str(e), f"unexpected refusal of {position}: {e}"
        return
    assert isinstance(Fr, FieldFrame)
    values = {a: sp.Rational(5, 4)} if any(c.has(a) for c in position) else {}
    checked = 0
    for pt in POINTS:
        point = (mpmath.mpf(pt[0][0]) / pt[0][1], mpmath.mpf(pt[1][0]) / pt[1][1])
        H0, K0 = classical_HK(position, point, {s: mpmath.mpf(x) for s, x in values.items()})
        if not (mpmath.isfinite(H0) and mpmath.isfinite(K0)):
            continue
        H1 = field_value(Fr, Fr.H, pt, values)
        K1 = field_value(Fr, Fr.KG, pt, values)
        scale = 1 + abs(H0) + abs(K0)
        assert abs(H1 - H0) < 1e-15 * scale, (position, pt, H1, H0)
        assert abs(K1 - K0) < 1e-15 * scale, (position, pt, K1, K0)
        checked += 1
    assert checked, f"no regular point among {POINTS} for {position}"


def test_rational_in_sin_cos_chart_builds_and_agrees():
    """The chart of the issue whose sqrt(g) crashed in factor_list (rational in sin/cos)."""
    position = [sp.cos(u) / (2 + sp.sin(v)), sp.sin(u) / (2 + sp.sin(v)), v]
    S = Surface(position, (u, v), name="rational-trig")
    assert S.sqrt_g is not None  # no PolynomialError
    Fr = frame(S)
    for pt in POINTS:
        point = (mpmath.mpf(pt[0][0]) / pt[0][1], mpmath.mpf(pt[1][0]) / pt[1][1])
        H0, K0 = classical_HK(position, point, {})
        assert abs(field_value(Fr, Fr.H, pt, {}) - H0) < 1e-15 * (1 + abs(H0))
        assert abs(field_value(Fr, Fr.KG, pt, {}) - K0) < 1e-15 * (1 + abs(K0))


def test_unsupported_function_is_a_chart_error():
    """Where a chart truly cannot be handled, a ChartError says why (never an internal exception)."""
    from symgeom.errors import ChartError
    S = Surface([u, v, sp.besselj(0, u * v)], (u, v), name="bessel")
    with pytest.raises(ChartError, match="not supported"):
        frame(S)
    S = Surface([u, v, u ** sp.Rational(1, 3) + v], (u, v), name="cube-root")
    with pytest.raises(ChartError, match="half-integer"):
        frame(S)

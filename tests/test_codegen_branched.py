"""Branched functions (symgeom.codegen.branched): specs are validated, rendered modules evaluate
each point by the first piece that holds, series by Horner's rule, declared calls and bindings,
domain checks; values against mpmath, not against the printed text."""

import doctest
from fractions import Fraction

import mpmath as mp
import numpy as np
import pytest
import sympy as sp

from symgeom.codegen import load
from symgeom.codegen.branched import BranchedFunction, Call, Piece, Series
from symgeom.codegen.render import content_signature, render_module, write_atomic
from symgeom.codegen.spec import Input, ModuleSpec
from symgeom.errors import SpecError

x, y = sp.symbols("x y", real=True)
TAYLOR = Series("taylor", [Fraction(1, int(sp.factorial(k + 1))) for k in range(18)], "(e^t - 1)/t = sum t^k/(k+1)!")
EXP = Call("exp", "numpy.exp")
EXPREL = Call("exprel", "scipy.special.exprel")


def _expm1_over_x(**kw):
    """(e^x - 1)/x: its series for |x| < 1/2, numpy's exp up to 20, scipy's exprel beyond."""
    args = dict(requires=((sp.Ne(x, 0), "x must not be 0"),), series=(TAYLOR,), calls=(EXP, EXPREL),
                reference=(sp.exp(x) - 1) / x, summary="(e^x - 1)/x.", units="1", description="(e^x - 1)/x")
    args.update(kw)
    pieces = args.pop("pieces", (Piece(sp.Abs(x) < sp.Rational(1, 2), TAYLOR(x), "the series"),
                                 Piece(x < 20, (EXP(x) - 1) / x, "numpy's exp"),
                                 Piece(True, EXPREL(x), "scipy's exprel")))
    return BranchedFunction("expm1_over_x", (Input("x", x, "field", "1", "the argument"),), pieces, **args)


def _scaled():
    """y (e^x - 1)/x + 1/y through a binding calling the module's other function (y = inf allowed)."""
    f, inv = sp.Symbol("f"), sp.Symbol("inv_y")
    call = Call("expm1_over_x", "expm1_over_x")
    return BranchedFunction("scaled", (Input("x", x), Input("y", y, "parameter")),
                            (Piece(True, f * y + inv),), requires=((y > 0, "y must be positive"),),
                            bindings=((f, call(x)), (inv, 1 / y)), calls=(call,),
                            reference=y * (sp.exp(x) - 1) / x + 1 / y, summary="Scaled.")


@pytest.fixture(scope="module")
def module(tmp_path_factory):
    d = tmp_path_factory.mktemp("branched")
    which = BranchedFunction("which", (Input("x", x),), (Piece(sp.Abs(x) < sp.Rational(1, 2), 1), Piece(x < 20, 2),
                                                         Piece(True, 3)), summary="The piece taken.")
    m = ModuleSpec("demo_branched", "Branched demo.", (_expm1_over_x(), _scaled(), which), fast=False)
    write_atomic(d, "demo_branched.py", render_module(m))
    return load("demo_branched", d)


def _mp(f, v):
    with mp.workdps(40):
        return float(f(mp.mpf(float(v))))


def test_values_in_every_piece_against_mpmath(module):
    rng = np.random.default_rng(0)
    xs = np.concatenate([rng.uniform(-0.5, 0.5, 50), rng.uniform(-30, 20, 50), rng.uniform(20, 600, 50),
                         [1e-12, -1e-9, 0.4999999, 0.5, 19.999999, 20.0]])
    got = module.expm1_over_x(xs)
    ref = np.array([_mp(lambda t: mp.expm1(t) / t, v) for v in xs])
    assert got.shape == xs.shape and got.dtype == np.float64
    assert np.max(np.abs(got / ref - 1)) < 4e-15
    # the series piece is what removes the cancellation: numpy's formula alone is far off at 1e-12
    exact = 1 + 0.5e-12                                 # 1 + x/2 + O(x^2)
    assert abs((np.exp(1e-12) - 1) / 1e-12 - exact) > 1e-5 and abs(module.expm1_over_x(1e-12) - exact) < 1e-15


def test_each_point_takes_the_first_piece_that_holds(module):
    """Bitwise: points of each range get exactly that piece's formula (the pieces differ in rounding)."""
    from scipy import special
    from symgeom.generated.runtime import horner
    pts = np.array([-0.3, 0.2, 0.49, -5.0, 3.0, 19.5, 20.0, 25.0, 300.0])
    got = module.expm1_over_x(pts)
    want = [horner(module.TAYLOR, v) if abs(v) < 0.5 else (np.exp(v) - 1) / v if v < 20 else special.exprel(v)
            for v in pts]
    assert got.tolist() == [float(w) for w in want]
    # the same conditions with constant pieces: which piece each point takes
    assert module.which(pts).tolist() == [1.0, 1.0, 1.0, 2.0, 2.0, 2.0, 3.0, 3.0, 3.0]
    assert module.which(np.array([[0.0], [100.0]])).tolist() == [[1.0], [3.0]]


def test_scalars_shapes_and_broadcasting(module):
    assert isinstance(module.expm1_over_x(0.25), float)
    assert module.expm1_over_x(np.ones((2, 3))).shape == (2, 3)
    assert module.expm1_over_x(np.zeros((0,)) + 1).shape == (0,)
    xs, ys = np.linspace(-2, 40, 5).reshape(5, 1), np.array([0.5, 2.0, np.inf])
    got = module.scaled(xs, ys)
    assert got.shape == (5, 3)
    ref = np.array([[_mp(lambda t: mp.expm1(t) / t, a) * b + (0 if b == np.inf else 1 / b) if b != np.inf
                     else np.inf for b in ys] for a in xs[:, 0]])
    np.testing.assert_allclose(got, ref, rtol=4e-15)
    assert module.scaled(x=1.0, y=2.0) == pytest.approx(2 * (np.e - 1) + 0.5, rel=1e-15)   # keywords too


def test_domain_and_type_errors(module):
    with pytest.raises(ValueError, match="^expm1_over_x: x must not be 0$"):
        module.expm1_over_x(np.array([1.0, 0.0]))
    with pytest.raises(ValueError, match="^scaled: y must be positive$"):
        module.scaled(1.0, np.array([1.0, np.nan]))
    with pytest.raises(ValueError, match="expm1_over_x: x must not be 0"):  # raised by the bound call
        module.scaled(0.0, 1.0)
    with pytest.raises(TypeError, match="argument 'x' must be a real number"):
        module.expm1_over_x(1j)
    with pytest.raises(ValueError, match=r"do not broadcast: y \(3,\) against x \(2,\)"):
        module.scaled(np.ones(2), np.ones(3))


def test_docstring_examples_come_from_the_reference(module):
    res = doctest.testmod(module)
    assert res.attempted == 2 and res.failed == 0
    assert "round(expm1_over_x(0.1), 10)" in module.expm1_over_x.__doc__
    assert repr(round(float(np.expm1(0.1) / 0.1), 10)) in module.expm1_over_x.__doc__
    assert "scipy.special" in module.__doc__ and module.TAYLOR.shape == (18,)


def test_series_coefficients_are_correctly_rounded(module):
    exact = [Fraction(1, int(sp.factorial(k + 1))) for k in range(18)]
    assert [float(c) for c in exact] == list(module.TAYLOR)


def test_signatures_see_every_part():
    base = ModuleSpec("m", "M.", (_expm1_over_x(),), fast=False)
    same = ModuleSpec("m", "M.", (_expm1_over_x(),), fast=False)
    assert base.signature() == same.signature() and content_signature(base) == content_signature(same)
    other_series = Series("taylor", [Fraction(1, int(sp.factorial(k + 1))) for k in range(17)])
    changes = [dict(series=(other_series,)),
               dict(requires=((sp.Ne(x, 0), "x must not vanish"),)),
               dict(pieces=(Piece(sp.Abs(x) < sp.Rational(1, 4), TAYLOR(x)), Piece(x < 20, (EXP(x) - 1) / x),
                            Piece(True, EXPREL(x))))]
    for kw in changes:
        m = ModuleSpec("m", "M.", (_expm1_over_x(**kw),), fast=False)
        assert m.signature() != base.signature() and content_signature(m) != content_signature(base), kw


def test_invalid_specs_are_refused():
    z = sp.Symbol("z")
    F = sp.Function("F")
    cases = [
        (dict(pieces=(Piece(True, x + z),)), "undeclared free symbol.*z"),
        (dict(pieces=(Piece(True, F(x)),)), "calls F, which is neither a declared series nor a call"),
        (dict(pieces=(Piece(True, sp.Function("taylor")(x, x)),)), "series taylor takes one argument"),
        (dict(pieces=(Piece(x < 1, x), Piece(x < 2, x))), "last piece must be unconditional"),
        (dict(pieces=(Piece(sp.true, x), Piece(True, x))), "condition of piece 0 is True"),
        (dict(requires=((sp.Symbol("p", positive=True) > 0, "p > 0"),)), "not a condition on the inputs"),
        (dict(pieces=(), requires=()), "non-empty tuple of Piece"),
        (dict(reference=TAYLOR(x)), "reference must be a closed SymPy expression"),
    ]
    for kw, msg in cases:
        with pytest.raises(SpecError, match=msg):
            _expm1_over_x(**kw)
    with pytest.raises(SpecError, match="must be numpy.<name>, scipy.special.<name>"):
        Call("f", "os.system")
    with pytest.raises(SpecError, match="not a number"):
        Series("s", [True])
    with pytest.raises(SpecError, match="does not define"):
        ModuleSpec("m", "M.", (_scaled(),), fast=False)                   # calls expm1_over_x, not in it
    clash = BranchedFunction("TAYLOR", (Input("x", x),), (Piece(True, x),))
    with pytest.raises(SpecError, match="duplicate function name.*TAYLOR"):
        ModuleSpec("m", "M.", (_expm1_over_x(), clash), fast=False)

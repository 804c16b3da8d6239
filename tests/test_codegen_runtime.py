"""The shared runtime of the generated modules (symgeom.generated.runtime, source
symgeom/codegen/runtime.py): argument handling, the numba path (run uncompiled), branched
evaluation and Horner sums, against direct NumPy references at random points."""

import subprocess
import sys
import sysconfig

import numpy as np
import pytest

from symgeom.codegen import load
from symgeom.codegen.render import render_runtime
from symgeom.codegen.spec import runtime_source
from symgeom.generated import runtime as R


def test_shipped_runtime_is_the_source():
    import symgeom.codegen.runtime as source
    with open(R.__file__, encoding="utf-8") as f:
        text = f.read()
    assert text == render_runtime() and text.endswith(runtime_source())
    assert R.__all__ == source.__all__ and R.__name__ == "symgeom.generated.runtime"


# ------------------------------------------------------------------ keyword functions
def test_prepare_dtypes_shapes_and_errors():
    (a, b), shape, dtype = R.prepare("f", ("a", "b"), (np.arange(3), 2.5), False)
    assert shape == (3,) and dtype == np.float64 and a.dtype == b.dtype == np.float64
    (a, b), shape, dtype = R.prepare("f", ("a", "b"), (np.ones((2, 1)), np.array([1j, 2, 3])), False)
    assert shape == (2, 3) and dtype == np.complex128
    with pytest.raises(ValueError, match=r"f: arguments do not broadcast: b \(4,\) against a \(3,\)"):
        R.prepare("f", ("a", "b"), (np.ones(3), np.ones(4)), False)
    with pytest.raises(TypeError, match="argument 'b' must be a real or complex"):
        R.prepare("f", ("a", "b"), (1.0, "x"), False)
    with pytest.raises(ValueError, match=r"non-finite .* argument\(s\) b"):
        R.prepare("f", ("a", "b"), (1.0, [0.0, np.inf]), True)
    R.prepare("f", ("a", "b"), (1.0, [0.0, np.inf]), False)          # propagates without the check


def test_finish_copies_only_when_asked_and_broadcasts():
    a = np.arange(3.0)
    assert R.finish(a, (3,), np.float64, False) is a
    c = R.finish(a, (3,), np.float64, True)
    c[0] = 7.0
    assert a[0] == 0.0
    b = R.finish(2.0, (2, 2), np.float64, False)
    b[0, 0] = 5.0                                                   # writable, not a broadcast view
    assert b.tolist() == [[5.0, 2.0], [2.0, 2.0]]


def _loop(_n, _a_x, _a_p, _o_y, _o_z):
    for _i in range(_n):
        x = _a_x[_i]
        p = _a_p[_i]
        _o_y[_i] = p * x * x
        _o_z[_i] = x + p


def _loop_p(_n, _a_x, _a_p, _o_y, _o_z):
    p = _a_p
    for _i in range(_n):
        x = _a_x[_i]
        _o_y[_i] = p * x * x
        _o_z[_i] = x + p


class Pair(tuple):
    _fields = ("y", "z")

    def __new__(cls, y, z):
        return tuple.__new__(cls, (y, z))


def _numpy(*, x, p, check_finite=False):
    (x, p), shape, dtype = R.prepare("f", ("x", "p"), (x, p), check_finite)
    return Pair(R.finish(p * x * x, shape, dtype, False), R.finish(x + p, shape, dtype, False))


def test_elementwise_runs_the_loop_like_the_numpy_function(monkeypatch):
    """The loops run as plain Python (jit = identity): same values and shapes as the NumPy
    function, through the array loop and through the scalar-parameter loop."""
    used = []
    monkeypatch.setattr(R, "jit", lambda f: used.append(f.__name__) or f)
    rng = np.random.default_rng(0)
    x = rng.uniform(-2, 2, (4, 5))
    for p in (rng.uniform(-1, 1, (4, 1)), 1.5, np.array([[0.25]])):
        got = R.elementwise("f_fast", ("x", "p"), (x, p), False, _numpy, _loop, _loop_p, (1,), Pair)
        ref = _numpy(x=x, p=p)
        for g, r in zip(got, ref):
            assert g.shape == r.shape == (4, 5)
            np.testing.assert_allclose(g, r, rtol=1e-15)
    assert used == ["_loop", "_loop", "_loop_p", "_loop", "_loop_p"]
    def single(_n, _a_x, _a_p, _o_y):
        for _i in range(_n):
            _o_y[_i] = _a_p[_i] * _a_x[_i] * _a_x[_i]
    one = R.elementwise("f_fast", ("x", "p"), (2.0, 3.0), False, _numpy, single, None, (), None)
    assert isinstance(one, np.ndarray) and one.shape == () and float(one) == 12.0
    with pytest.raises(ValueError, match="f_fast: arguments do not broadcast"):
        R.elementwise("f_fast", ("x", "p"), (np.ones(2), np.ones(3)), False, _numpy, _loop, _loop_p, (1,), Pair)


def test_elementwise_falls_back_to_the_numpy_function(monkeypatch):
    calls = []

    def numpy_f(**kw):
        calls.append(kw)
        return "numpy result"
    monkeypatch.setitem(sys.modules, "numba", None)                 # `import numba` raises ImportError
    loop = lambda *a: None                                          # noqa: E731 - a fresh loop object
    assert R.jit(loop) is None
    assert R.elementwise("f_fast", ("x", "p"), (1.0, 2.0), True, numpy_f, loop) == "numpy result"
    assert calls == [{"x": 1.0, "p": 2.0, "check_finite": True}]


# ------------------------------------------------------------------ branched functions
def test_horner_is_the_polynomial():
    rng = np.random.default_rng(1)
    c = rng.normal(size=9)
    t = rng.uniform(-1.5, 1.5, 50)
    np.testing.assert_allclose(R.horner(c, t), np.polynomial.polynomial.polyval(t, c), rtol=1e-13, atol=1e-13)
    assert R.horner(np.array([2.0]), np.zeros(3)).tolist() == [2.0, 2.0, 2.0]


def test_piecewise_takes_the_first_matching_piece():
    rng = np.random.default_rng(2)
    x = rng.uniform(-3, 3, (6, 7))
    y = rng.uniform(-1, 1, 7)                          # broadcasts against x

    def pieces(x, y):
        return ((x < -1, lambda x, y: x * y), (y > 0.5, lambda x, y: x + y), (x < 1, lambda x, y: 0 * x + 3.0),
                (True, lambda x, y: x - y))
    got = R.piecewise((x, y), pieces(x, y))
    xb, yb = np.broadcast_arrays(x, y)
    ref = np.select([xb < -1, yb > 0.5, xb < 1], [xb * yb, xb + yb, 3.0 + 0 * xb], xb - yb)
    assert got.shape == (6, 7) and np.array_equal(got, ref)
    assert len({float(v) for v in ref.flat}) > 20 and np.any(xb < -1) and np.any((yb > 0.5) & (xb >= -1))
    # 0-d arguments give a float; empty arrays an empty result; one piece is evaluated unselected
    x0, y0 = np.asarray(-2.0), np.asarray(0.7)
    v = R.piecewise((x0, y0), pieces(x0, y0))
    assert isinstance(v, float) and v == -2.0 * 0.7
    x0, y0 = np.zeros((0, 3)), np.zeros(3)
    assert R.piecewise((x0, y0), pieces(x0, y0)).shape == (0, 3)
    seen = []
    out = R.piecewise((x, np.asarray(2.0)), ((True, lambda x, p: seen.append(x.shape) or p),))
    assert seen == [(6, 7)] and out.shape == (6, 7) and np.all(out == 2.0)


def test_require_and_real_arrays():
    R.require("f", np.array([1.0, 2.0]) > 0, "x must be positive")
    for bad in (np.array([1.0, 0.0]), np.array([1.0, np.nan])):
        with pytest.raises(ValueError, match="^f: x must be positive$"):
            R.require("f", bad > 0, "x must be positive")
    x, y = R.real_arrays("f", ("x", "y"), ([1, 2], True))
    assert x.dtype == y.dtype == np.float64 and y.shape == ()
    with pytest.raises(TypeError, match="argument 'y' must be a real number"):
        R.real_arrays("f", ("x", "y"), (1.0, 1j))
    with pytest.raises(ValueError, match=r"y \(3,\) against x \(2,\)"):
        R.real_arrays("f", ("x", "y"), (np.ones(2), np.ones(3)))


# ------------------------------------------------------------------ modules outside symgeom.generated
def test_module_in_another_directory_uses_the_shipped_runtime(tmp_path):
    from symgeom.problems.flat_membrane.kernels import membrane_monge
    from symgeom.codegen.render import write_atomic, render_module
    write_atomic(tmp_path, "membrane_monge.py", render_module(membrane_monge()))
    m = load("membrane_monge", tmp_path)
    assert m._rt is R and float(m.sqrt_g(h_x=3.0, h_y=4.0)) == pytest.approx(26**0.5, rel=1e-15)


def test_bare_source_tree_loads_by_path(tmp_path):
    """symgeom imported from a source tree that is not installed (python -S, the checkout on
    sys.path): load(name, directory) still finds symgeom.generated.runtime."""
    root = str(__import__("pathlib").Path(__file__).resolve().parents[1])
    code = ("import sys; sys.path.insert(0, sys.argv[1]); sys.path.append(sys.argv[2]); "
            "import symgeom.codegen as cg; m = cg.load('membrane_monge', sys.argv[3]); "
            "print(m._rt.__name__, float(m.sqrt_g(h_x=0.0, h_y=0.0)))")
    out = subprocess.run([sys.executable, "-S", "-c", code, root, sysconfig.get_paths()["purelib"],
                          str(__import__("symgeom.codegen", fromlist=["x"]).generated_dir())],
                         capture_output=True, text=True, check=True, cwd=tmp_path)
    assert out.stdout.split() == ["symgeom.generated.runtime", "1.0"]

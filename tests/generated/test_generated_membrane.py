"""Verification of the generated membrane modules (generated/membrane_*.py) against the symbolic
expressions evaluated with mpmath, closed forms, the small-amplitude limit and bad input."""

import json
import subprocess
import sys
from functools import lru_cache

import mpmath
import numpy as np
import pytest
import sympy as sp

from symgeom.algebra import clear_inverses
from symgeom.codegen import generated_dir, load
from symgeom.codegen.fast import numba_available
from symgeom.generated import runtime
from symgeom.geometry import charts
from symgeom.jets import RootSymbol

MODULES = ("membrane_monge", "membrane_axisymmetric")
CHART = {"membrane_monge": "monge", "membrane_axisymmetric": "revolution"}
FUNCS = ("bending_force_normal", "tension_force_normal", "mean_curvature", "gaussian_curvature", "sqrt_g",
         "membrane_forces")


@lru_cache(maxsize=None)
def reference(module):
    """Independent symbolic expressions straight from the Surface API (revolution: phi kept)."""
    S = charts.get(CHART[module])
    kappa, gamma = sp.Symbol("kappa", positive=True), sp.Symbol("gamma", real=True)
    H, K = S.mean_curvature, S.gaussian_curvature
    fb = -2 * kappa * (S.laplace_beltrami(H) + 2 * H**3 - 2 * H * K)
    exprs = {"bending_force_normal": fb, "tension_force_normal": 2 * gamma * H, "mean_curvature": H,
             "gaussian_curvature": K, "sqrt_g": S.sqrt_g}
    exprs["membrane_forces"] = [exprs[k] for k in FUNCS[:5]]
    return S, exprs


def _numeric(expr):
    e = clear_inverses(expr)
    roots = [s for s in e.free_symbols if isinstance(s, RootSymbol)]
    return e.xreplace({w: sp.sqrt(w.square) for w in roots})


@lru_cache(maxsize=None)
def mp_functions(module, name):
    """(symbols, value function, scale function) evaluated with mpmath for each output."""
    S, exprs = reference(module)
    outs = exprs[name] if isinstance(exprs[name], list) else [exprs[name]]
    vals, scales = [], []
    for e in outs:
        terms = sp.Add.make_args(sp.expand(e))
        vals.append(_numeric(e))
        scales.append(sp.Add(*[sp.Abs(_numeric(t)) for t in terms]))
    syms = sorted(set().union(*[v.free_symbols for v in vals]), key=lambda s: s.name)
    fv = sp.lambdify(syms, vals, modules="mpmath")
    fs = sp.lambdify(syms, scales, modules="mpmath")
    return syms, fv, fs, len(outs)


def _random_inputs(func, rng, n, complex_=False):
    names = func.__code__.co_varnames[:func.__code__.co_kwonlyargcount - 1]
    kw = {}
    for nm in names:
        lo, hi = {"kappa": (0.5, 2.0), "rho": (0.5, 2.0)}.get(nm, (-1.0, 1.0))
        v = rng.uniform(lo, hi, n)
        if complex_ and nm not in ("kappa", "gamma"):
            v = v + 1j * rng.uniform(-0.2, 0.2, n)
        kw[nm] = v
    return kw


def _as_list(r):
    return list(r) if isinstance(r, tuple) else [r]


@pytest.mark.parametrize("module", MODULES)
@pytest.mark.parametrize("name", FUNCS)
def test_against_mpmath(module, name):
    """>= 200 random points, relative error <= 1e-12 of the scale sum |terms|."""
    m = load(module)
    f = getattr(m, name)
    syms, fv, fs, nout = mp_functions(module, name)
    rng = np.random.default_rng(FUNCS.index(name) + 10 * MODULES.index(module))
    n = 200
    kw = _random_inputs(f, rng, n)
    got = [np.asarray(g) for g in _as_list(f(**kw))]
    assert len(got) == nout and all(g.shape == (n,) and g.dtype == np.float64 for g in got)
    phis = rng.uniform(0, 2 * np.pi, n)
    worst = 0.0
    with mpmath.workdps(40):
        for k in range(n):
            vals = {s.name: kw[s.name][k] if s.name in kw else phis[k] for s in syms}
            args = [mpmath.mpf(vals[s.name]) for s in syms]
            ref, sc = fv(*args), fs(*args)
            for o in range(nout):
                err = abs(got[o][k] - ref[o]) / (sc[o] + mpmath.mpf(1e-300))
                worst = max(worst, float(err))
    assert worst <= 1e-12, f"{module}.{name}: worst relative error {worst:.2e}"


@pytest.mark.parametrize("module", MODULES)
@pytest.mark.parametrize("name", ("bending_force_normal", "membrane_forces", "sqrt_g"))
def test_complex_against_mpmath(module, name):
    m = load(module)
    f = getattr(m, name)
    syms, fv, fs, nout = mp_functions(module, name)
    rng = np.random.default_rng(11)
    n = 50
    kw = _random_inputs(f, rng, n, complex_=True)
    got = [np.asarray(g) for g in _as_list(f(**kw))]
    assert all(g.dtype == np.complex128 for g in got)
    worst = 0.0
    with mpmath.workdps(40):
        for k in range(n):
            vals = {s.name: kw[s.name][k] if s.name in kw else 0.3 for s in syms}
            args = [mpmath.mpc(complex(vals[s.name])) for s in syms]
            ref, sc = fv(*args), fs(*args)
            for o in range(nout):
                worst = max(worst, float(abs(got[o][k] - ref[o]) / (abs(sc[o]) + 1e-300)))
    assert worst <= 1e-12


def _monge_jets(h, x, y, px, py):
    out = {}
    for i in range(5):
        for j in range(5 - i):
            if i + j == 0:
                continue
            name = "h_" + "x" * i + "y" * j
            out[name] = float(sp.diff(h, x, i, y, j).subs({x: px, y: py}) if j else sp.diff(h, x, i).subs({x: px, y: py}))
    return out


def test_closed_forms_monge():
    """Sphere (upper hemisphere, n outward): H = -1/R, K = 1/R^2, n.f_bend = 0;
    cylinder of radius a along x: H = -1/(2a), K = 0, n.f_bend = kappa/(2 a^3); to 1e-13."""
    m = load("membrane_monge")
    x, y = sp.symbols("x y")
    R, a, kappa = sp.Rational(3, 2), sp.Rational(7, 5), 1.7
    rng = np.random.default_rng(3)
    for _ in range(5):
        px, py = (sp.Rational(int(v), 100) for v in rng.uniform(-70, 70, 2))
        jets = _monge_jets(sp.sqrt(R**2 - x**2 - y**2), x, y, px, py)
        r = m.membrane_forces(**jets, kappa=kappa, gamma=0.0)
        Rf = float(R)
        assert abs(r.mean_curvature + 1 / Rf) <= 1e-13 / Rf
        assert abs(r.gaussian_curvature - 1 / Rf**2) <= 1e-13 / Rf**2
        assert abs(r.bending_force_normal) <= 1e-13 * kappa / Rf**3 * 10
        assert abs(r.sqrt_g - Rf / float(sp.sqrt(R**2 - px**2 - py**2))) <= 1e-13 * r.sqrt_g
        jets = _monge_jets(sp.sqrt(a**2 - y**2), x, y, px, py)
        jets = {k: v for k, v in jets.items()}
        af = float(a)
        fb = m.bending_force_normal(**jets, kappa=kappa)
        assert abs(fb - kappa / (2 * af**3)) <= 1e-13 * kappa / (2 * af**3)
        assert abs(m.mean_curvature(**{k: jets[k] for k in ("h_x", "h_y", "h_xx", "h_xy", "h_yy")}) + 1 / (2 * af)) \
            <= 1e-13 / af


def test_closed_forms_axisymmetric():
    """rho = a (cylinder): n.f_bend = kappa/(2 a^3); rho = sqrt(R^2 - z^2) (sphere): n.f_bend = 0."""
    m = load("membrane_axisymmetric")
    z = sp.Symbol("z")
    kappa = 0.9
    for a in (0.3, 1.0, 2.5):
        fb = m.bending_force_normal(rho=a, rho_z=0.0, rho_zz=0.0, rho_zzz=0.0, rho_zzzz=0.0, kappa=kappa)
        assert abs(fb - kappa / (2 * a**3)) <= 1e-13 * kappa / (2 * a**3)
    R = sp.Rational(6, 5)
    rho = sp.sqrt(R**2 - z**2)
    zs = np.linspace(-0.8, 0.8, 9)
    jets = {("rho" + "_" + "z" * k if k else "rho"): np.array([float(sp.diff(rho, z, k).subs(z, sp.Rational(str(zz))))
                                                          for zz in zs]) for k in range(5)}
    r = m.membrane_forces(**jets, kappa=kappa, gamma=0.0)
    Rf = float(R)
    assert np.all(np.abs(r.bending_force_normal) <= 1e-13 * kappa / Rf**3 * 10)
    assert np.allclose(r.mean_curvature, -1 / Rf, rtol=1e-13, atol=0)
    assert np.allclose(r.gaussian_curvature, 1 / Rf**2, rtol=1e-13, atol=0)


def test_small_amplitude_limit():
    """n.f_bend(eps j) / eps -> -kappa (j_xxxx + 2 j_xxyy + j_yyyy), with an O(eps^2) error."""
    m = load("membrane_monge")
    rng = np.random.default_rng(5)
    kw = _random_inputs(m.bending_force_normal, rng, 300)
    kappa = kw.pop("kappa")
    lin = -kappa * (kw["h_xxxx"] + 2 * kw["h_xxyy"] + kw["h_yyyy"])
    errs = []
    for eps in (1e-2, 1e-3):
        f = m.bending_force_normal(**{k: eps * v for k, v in kw.items()}, kappa=kappa) / eps
        errs.append(np.max(np.abs(f - lin)))
        assert errs[-1] <= 200 * eps**2
    assert 30 < errs[0] / errs[1] < 300  # the error is quadratic in the amplitude


@pytest.mark.parametrize("module", MODULES)
def test_agrees_with_mechanics_normal_force(module):
    """The divergence of the Helfrich stress (symgeom.mechanics.membrane.normal_force) agrees."""
    membrane = pytest.importorskip("symgeom.mechanics.membrane")
    energies = pytest.importorskip("symgeom.mechanics.energies")
    fn = _numeric(membrane.normal_force(charts.get(CHART[module]), energies.helfrich()))
    syms = sorted(fn.free_symbols, key=lambda s: s.name)
    f = sp.lambdify(syms, fn, modules="mpmath")
    m = load(module)
    rng = np.random.default_rng(2)
    kw = _random_inputs(m.bending_force_normal, rng, 20)
    got = m.bending_force_normal(**kw)
    with mpmath.workdps(30):
        for k in range(20):
            vals = {s.name: (kw[s.name][k] if s.name in kw else 0.7) for s in syms}
            ref = f(*[mpmath.mpf(vals[s.name]) for s in syms])
            assert abs(got[k] - ref) <= 1e-11 * (1 + abs(ref))


@pytest.mark.parametrize("module", MODULES)
def test_docstring_examples(module):
    import doctest
    m = load(module)
    res = doctest.testmod(m)
    assert res.attempted >= len(FUNCS) and res.failed == 0


@pytest.mark.parametrize("module", MODULES)
def test_import_without_sympy(module):
    """Loaded by file path (as the scene cache does) a module imports numpy and the shared runtime
    symgeom.generated.runtime, nothing else of symgeom and no sympy, numba or scipy."""
    code = ("import importlib.util, json, sys; s = importlib.util.spec_from_file_location('m', sys.argv[1]); "
            "m = importlib.util.module_from_spec(s); s.loader.exec_module(m); "
            "print(json.dumps([sorted(k for k in ('sympy', 'numba', 'scipy', 'jinja2') if k in sys.modules), "
            "sorted(k for k in sys.modules if k.startswith('symgeom')), m._rt.__name__]))")
    out = subprocess.run([sys.executable, "-c", code, str(generated_dir() / f"{module}.py")],
                         capture_output=True, text=True, check=True)
    heavy, ours, rt = json.loads(out.stdout)
    assert heavy == [] and rt == "symgeom.generated.runtime"
    assert ours == ["symgeom", "symgeom._version", "symgeom.generated", "symgeom.generated.runtime"]


def test_generated_tree_is_fresh():
    from symgeom.codegen.render import generate
    res = generate(generated_dir(), check=True)
    assert res.stale == (), f"stale generated files: {res.stale} (run `symgeom generate`)"
    assert "membrane_monge.py" in res.unchanged and "membrane_axisymmetric.py" in res.unchanged


# ------------------------------------------------------------------ broadcasting, dtypes, bad input
def test_broadcasting_shapes_and_scalars():
    m = load("membrane_monge")
    hx = np.linspace(-1, 1, 6).reshape(2, 3)
    r = m.sqrt_g(h_x=hx, h_y=np.array([[0.5], [0.25]]))
    assert r.shape == (2, 3) and np.allclose(r, np.sqrt(1 + hx**2 + np.array([[0.25], [0.0625]])))
    s = m.sqrt_g(h_x=0.0, h_y=0.0)
    assert isinstance(s, np.ndarray) and s.shape == () and s == 1.0
    assert m.sqrt_g(h_x=np.zeros((0, 4)), h_y=1.0).shape == (0, 4)
    # integer input is converted to float64
    assert m.sqrt_g(h_x=np.array([3]), h_y=4).dtype == np.float64
    # a constant output is still an array of the broadcast shape
    t = m.tension_force_normal(h_x=np.ones(4), h_y=0.0, h_xx=0.0, h_xy=0.0, h_yy=0.0, gamma=2.0)
    assert t.shape == (4,) and np.all(t == 0)


def test_bad_shapes_named():
    m = load("membrane_monge")
    with pytest.raises(ValueError, match=r"h_y \(4,\) against h_x \(3,\)"):
        m.sqrt_g(h_x=np.ones(3), h_y=np.ones(4))
    with pytest.raises(ValueError, match="do not broadcast"):
        m.bending_force_normal_fast(**{n: np.ones(3) for n in m._ARGS_bending_force_normal[:-1]},
                                    kappa=np.ones(2))


def test_missing_and_unknown_keywords():
    m = load("membrane_monge")
    with pytest.raises(TypeError, match="h_y"):
        m.sqrt_g(h_x=1.0)
    with pytest.raises(TypeError, match="h_z"):
        m.sqrt_g(h_x=1.0, h_y=1.0, h_z=2.0)
    with pytest.raises(TypeError):
        m.sqrt_g(1.0, 2.0)  # keyword-only
    with pytest.raises(TypeError, match="h_x"):
        m.sqrt_g(h_x="a", h_y=1.0)


def test_non_finite_inputs():
    m = load("membrane_monge")
    hx = np.array([0.1, np.nan, 0.3, np.inf])
    with pytest.raises(ValueError, match="h_x"):
        m.sqrt_g(h_x=hx, h_y=0.0, check_finite=True)
    r = m.sqrt_g(h_x=hx, h_y=0.0)  # documented: propagates elementwise
    assert np.isfinite(r[0]) and np.isnan(r[1]) and np.isfinite(r[2]) and np.isinf(r[3])


# ------------------------------------------------------------------ the numba fast path
@pytest.mark.parametrize("module", MODULES)
def test_loop_source_without_numba(module):
    """The loop the fast path compiles, run as plain Python on a few points, equals the NumPy function."""
    m = load(module)
    rng = np.random.default_rng(4)
    for name in FUNCS:
        f = getattr(m, name)
        kw = _random_inputs(f, rng, 5)
        ref = _as_list(f(**kw))
        outs = [np.empty(5) for _ in ref]
        getattr(m, f"_{name}_loop")(5, *[kw[n] for n in getattr(m, f"_ARGS_{name}")], *outs)
        for a, b in zip(outs, ref):
            np.testing.assert_allclose(a, b, rtol=1e-14, atol=1e-14 * np.max(np.abs(b)))


@pytest.mark.skipif(not numba_available(), reason="numba is not installed (optional extra 'fast')")
@pytest.mark.parametrize("module", MODULES)
def test_numba_fast_path(module):
    m = load(module)
    rng = np.random.default_rng(9)
    for name in ("bending_force_normal", "membrane_forces"):
        f, ff = getattr(m, name), getattr(m, f"{name}_fast")
        for cplx in (False, True):
            kw = _random_inputs(f, rng, 300, complex_=cplx)
            kw = {k: (v.reshape(30, 10) if i % 2 else v[:10]) for i, (k, v) in enumerate(kw.items())}
            a, b = _as_list(f(**kw)), _as_list(ff(**kw))
            for x, y in zip(a, b):
                assert x.shape == y.shape == (30, 10) and x.dtype == y.dtype
                np.testing.assert_allclose(y, x, rtol=1e-13, atol=1e-13 * np.max(np.abs(x)))
        # scalar parameters take the hoisted loop (_<name>_loop_p)
        kw = _random_inputs(f, rng, 50)
        kw.update({k: 1.25 for k in ("kappa", "gamma") if k in kw})
        for x, y in zip(_as_list(f(**kw)), _as_list(ff(**kw))):
            np.testing.assert_allclose(y, x, rtol=1e-13, atol=1e-13 * np.max(np.abs(x)))
    assert runtime.jit(m._bending_force_normal_loop) is not None
    assert runtime.jit(m._bending_force_normal_loop_p).signatures  # compiled by the scalar-parameter call


def test_fast_path_falls_back_without_numba(monkeypatch):
    """With numba not importable, *_fast calls the NumPy function (same result, no error)."""
    monkeypatch.setitem(sys.modules, "numba", None)  # makes `import numba` raise ImportError
    m = load("membrane_monge", generated_dir())  # fresh loop objects: not in the runtime's jit cache
    assert runtime.jit(m._bending_force_normal_loop) is None
    rng = np.random.default_rng(8)
    kw = _random_inputs(m.bending_force_normal, rng, 20)
    np.testing.assert_array_equal(m.bending_force_normal_fast(**kw), m.bending_force_normal(**kw))

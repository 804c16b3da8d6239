"""Verification of generated/filament_rft.py against symgeom.mechanics.rod_motion.rft_equations
(mpmath, >= 200 random points) and the closed form of a uniformly tense planar ring."""

from functools import lru_cache

import mpmath
import numpy as np
import pytest
import sympy as sp

from symgeom.codegen import load

rod_motion = pytest.importorskip("symgeom.mechanics.rod_motion")

FUNCS = ("elastic_force", "velocity", "tension_coefficients", "spin_rate", "twist_rate", "rft_rhs")


@lru_cache(maxsize=None)
def equations():
    return rod_motion.rft_equations()


def reference(name):
    eq = equations()
    T = eq.tension_ode
    return {
        "elastic_force": list(eq.elastic_force),
        "velocity": list(eq.velocity),
        "tension_coefficients": [T.a2, T.a1, T.a0, T.rhs],
        "spin_rate": [eq.spin_rate],
        "twist_rate": [eq.twist_rate],
        "rft_rhs": list(eq.velocity) + [eq.twist_rate, T.a1, T.a0, T.rhs],
    }[name]


@lru_cache(maxsize=None)
def mp_functions(name):
    outs = [sp.sympify(e) for e in reference(name)]
    scales = [sp.Add(*[sp.Abs(t) for t in sp.Add.make_args(sp.expand(e))]) for e in outs]
    syms = sorted(set().union(*[e.free_symbols for e in outs]), key=lambda s: s.name)
    return syms, sp.lambdify(syms, outs, "mpmath"), sp.lambdify(syms, scales, "mpmath"), len(outs)


def _names(f):
    return f.__code__.co_varnames[:f.__code__.co_kwonlyargcount - 1]


def _as_list(r):
    return list(r) if isinstance(r, tuple) else [r]


@pytest.mark.parametrize("name", FUNCS)
def test_against_mpmath(name):
    m = load("filament_rft")
    f = getattr(m, name)
    rng = np.random.default_rng(FUNCS.index(name))
    n = 200
    kw = {k: rng.uniform(0.5, 2.0, n) if k in ("A", "C") or k.startswith("zeta") else rng.uniform(-1, 1, n)
          for k in _names(f)}
    got = [np.broadcast_to(g, (n,)) for g in _as_list(f(**kw))]
    syms, fv, fs, nout = mp_functions(name)
    assert len(got) == nout
    worst = 0.0
    with mpmath.workdps(40):
        for k in range(n):
            args = [mpmath.mpf(kw[s.name][k]) for s in syms]
            ref, sc = fv(*args), fs(*args)
            for o in range(nout):
                worst = max(worst, float(abs(got[o][k] - ref[o]) / (sc[o] + mpmath.mpf(1e-300))))
    assert worst <= 1e-12, f"{name}: worst relative error {worst:.2e}"


def _ring(R, phase):
    """Jets of the unit-speed planar ring r = R (cos(s/R), sin(s/R), 0) at s = R phase."""
    out = {}
    for k in range(1, 6):
        # d^k/ds^k of R cos(s/R) = R^(1-k) cos(phase + k pi/2)
        out["x_" + "s" * k] = R ** (1 - k) * np.cos(phase + k * np.pi / 2)
        out["y_" + "s" * k] = R ** (1 - k) * np.sin(phase + k * np.pi / 2)
        out["z_" + "s" * k] = np.zeros_like(phase)
    return out


def test_ring_closed_form():
    """Ring of radius R, uniform tension Lambda, no twist: f = (A/R^2 + Lambda) r'' (inward, perpendicular),
    d_t r = f/zeta_perp, twist rate 0, a0 = -(zeta_par/zeta_perp)/R^2."""
    m = load("filament_rft")
    R, Lam, A, C, zp, zl, zr = 1.7, 0.3, 1.1, 0.8, 2.0, 1.0, 0.5
    phase = np.linspace(0, 2 * np.pi, 13)
    jets = _ring(R, phase)
    common = dict(Omega3=0.0, Omega3_s=0.0, Omega3_ss=0.0, Lambda=Lam, Lambda_s=0.0, A=A, C=C)

    def call(f):
        return f(**{k: v for k, v in {**jets, **common, "zeta_perp": zp, "zeta_par": zl, "zeta_r": zr}.items()
                    if k in _names(f)})
    fx, fy, fz = call(m.elastic_force)
    c = A / R**2 + Lam
    scale = c / R
    np.testing.assert_allclose(fx, c * jets["x_ss"], rtol=0, atol=1e-13 * scale)
    np.testing.assert_allclose(fy, c * jets["y_ss"], rtol=0, atol=1e-13 * scale)
    assert np.all(fz == 0)
    vx, vy, vz = call(m.velocity)
    np.testing.assert_allclose(vx, fx / zp, rtol=0, atol=1e-13 * scale / zp)
    np.testing.assert_allclose(vy, fy / zp, rtol=0, atol=1e-13 * scale / zp)
    tw = call(m.twist_rate)
    assert np.max(np.abs(tw)) <= 1e-13 * scale / (zp * R)
    t = call(m.tension_coefficients)
    assert np.all(t.a2 == 1) and t.a2.shape == phase.shape
    np.testing.assert_allclose(t.a0, -(zl / zp) / R**2, rtol=1e-13)
    assert call(m.spin_rate).shape == () and call(m.spin_rate) == 0  # scalar inputs only: a 0-d array


def test_loop_source_without_numba():
    m = load("filament_rft")
    rng = np.random.default_rng(4)
    for name in FUNCS:
        f = getattr(m, name)
        kw = {k: rng.uniform(-1, 1, 5) for k in _names(f)}
        ref = [np.broadcast_to(r, (5,)) for r in _as_list(f(**kw))]
        outs = [np.empty(5) for _ in ref]
        getattr(m, f"_{name}_loop")(5, *[kw[n] for n in getattr(m, f"_ARGS_{name}")], *outs)
        for a, b in zip(outs, ref):
            np.testing.assert_allclose(a, b, rtol=1e-14, atol=1e-14 * (1 + np.max(np.abs(b))))


def test_docstring_examples():
    import doctest
    res = doctest.testmod(load("filament_rft"))
    assert res.attempted >= len(FUNCS) and res.failed == 0

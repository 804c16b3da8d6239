"""Twirling and whirling (Sec. III F): derivation, spectral solver, onset."""

import numpy as np
import pytest
import sympy as sp
from scipy.optimize import brentq

from symgeom.algebra import prove_zero
from symgeom.errors import SymgeomError
from symgeom.jets import JetSymbol
from symgeom.numerics.evp import BoundaryCondition, EvpError, PolyOdeEvp
from symgeom.problems.twirling import linear as T

@pytest.fixture(scope="module")
def D():
    return T.derivation()


@pytest.fixture(scope="module")
def ref():
    return T.shooting_onset()


def test_base_twist_profile(D):
    assert prove_zero(D.base_twist - D.zeta_r * D.omega0 * (D.s - D.L) / D.C).proved


def test_tension_is_second_order(D):
    assert D.inextensibility_orders == (0, 0)
    assert D.tension_zeroth_order == {"z_equation": -D.Lambda0.shift(D.s), "lambda_equation": D.Lambda0.shift(D.s, 2)}
    assert D.tension_first_order == {"z_equation": -D.Lambda1.shift(D.s), "lambda_equation": D.Lambda1.shift(D.s, 2)}


def test_twist_perturbation_decouples(D):
    o0, o1 = D.twist_equation_orders
    assert o0 == 0
    assert prove_zero(o1 - (D.zeta_r * D.Omega1.shift(D.t) - D.C * D.Omega1.shift(D.s, 2))).proved


def test_complex_equation_is_ExComplexEqn(D):
    s = D.s
    xi = lambda *o: JetSymbol("xi", (s, D.t), o)
    # zeta_perp xi_t = -A xi'''' + i zeta_r omega0 [(s - L) xi'']'
    rhs = -D.A * xi(4, 0) + sp.I * D.zeta_r * D.omega0 * ((s - D.L) * xi(3, 0) + xi(2, 0))
    assert prove_zero(D.complex_equation - (D.zeta_perp * xi(0, 1) - rhs)).proved
    assert D.zeta_par_free
    # ExLinrEqn, x component: zeta_perp x_t = -A x'''' + C (z x (Omega r_perp''))'_x = ... - C (Omega y'')'
    e = D.shape_first_order[0]
    Om = D.base_twist
    y2 = D.y.shift(s, 2)
    expect = D.zeta_perp * D.x.shift(D.t) + D.A * D.x.shift(s, 4) + D.C * (sp.diff(Om, s) * y2 + Om * y2.shift(s))
    assert prove_zero(e - expect).proved


def test_no_rotation_spectrum_is_the_clamped_free_beam():
    ev = T.spectrum(0.0, 48)
    k1, k2 = brentq(lambda k: np.cos(k) * np.cosh(k) + 1, 1.0, 2.5, xtol=1e-15), \
        brentq(lambda k: np.cos(k) * np.cosh(k) + 1, 4.0, 5.5, xtol=1e-15)
    assert abs(ev[0] - 1j * k1**4) < 1e-11 * k1**4
    assert abs(ev[1] - 1j * k2**4) < 1e-11 * k2**4


@pytest.mark.parametrize("n", [32, 48, 64, 96])
def test_onset_converged(n, ref):
    o = T.onset(n)
    assert abs(o.omega_c - ref.omega_c) <= 1e-10 * ref.omega_c
    assert abs(o.chi - ref.chi) <= 1e-10 * ref.chi


@pytest.mark.slow
@pytest.mark.parametrize("n", [128, 192, 256])
def test_onset_stays_converged_at_large_n(n, ref):
    o = T.onset(n)
    assert abs(o.omega_c - ref.omega_c) <= 1e-10 * ref.omega_c
    assert abs(o.chi - ref.chi) <= 1e-10 * ref.chi


def test_onset_values_and_eigenfunction(ref):
    assert abs(ref.omega_c - 8.8651357625) < 1e-9 and abs(ref.chi - 22.845587767) < 1e-8
    o = T.onset(48)
    ev = T.spectrum(o.omega_c, 48)
    assert abs(ev[0].imag) < 1e-9 and ev[1].imag > 100
    u = np.array([0.0, 1e-3])
    _, f = T.eigenfunction(o, u)
    assert abs(f[0]) < 1e-12 and abs(f[1]) < 1e-5      # f(0) = f'(0) = 0
    # below onset stable, above unstable
    assert T.spectrum(o.omega_c - 0.1, 48)[0].imag > 0 > T.spectrum(o.omega_c + 0.1, 48)[0].imag


def test_hinged_base_changes_onset_and_matches_shooting():
    o = T.onset(48, "hinged")
    s = T.shooting_onset("hinged", guess=(o.omega_c * 1.01, o.chi * 1.01))
    assert abs(o.omega_c - s.omega_c) < 1e-9 * s.omega_c and abs(o.chi - s.chi) < 1e-9 * abs(s.chi)
    assert abs(o.omega_c - 8.865) > 1      # mutation: the boundary condition matters
    W, im, re = T.marginal_curve("hinged", 32, [o.omega_c - 0.5, o.omega_c + 0.5])
    assert im[0] > 0 > im[1]


def test_collocation_baseline_loses_accuracy(ref):
    e24 = abs(T.collocation_onset(24).omega_c - ref.omega_c)
    e64 = abs(T.collocation_onset(64).omega_c - ref.omega_c)
    assert e64 > 100 * e24


def test_evp_errors():
    with pytest.raises(EvpError):
        PolyOdeEvp(((), (), (1.0,)), ((1.0,),), (BoundaryCondition(0, 0),))
    with pytest.raises(EvpError):
        BoundaryCondition(2, 0)
    with pytest.raises(SymgeomError):
        T.boundary_conditions("glued")


def test_filament_layer_velocity_agrees(D):
    """symgeom.mechanics.rod_motion's d_t r (reqn + LambdaEqn + |r'| = 1), linearized, equals ours."""
    v = D.rod_module_velocity_first_order()
    E = D.shape_first_order
    for i, jt in enumerate((D.x.shift(D.t), D.y.shift(D.t))):
        xt = sp.solve(E[i], jt)[0]
        assert prove_zero(v[i] - xt).proved
    assert v[2] == 0


def _beam_mode(base):
    """First nonzero Wr = 0 mode f_0 of the beam (clamped-free or hinged-free) and f_0'."""
    if base == "clamped":
        k = brentq(lambda k: np.cos(k) * np.cosh(k) + 1, 1.0, 2.5, xtol=1e-15)
        c = (np.cos(k) + np.cosh(k)) / (np.sin(k) + np.sinh(k))
        f = lambda u: np.cosh(k * u) - np.cos(k * u) - c * (np.sinh(k * u) - np.sin(k * u))
        fp = lambda u: k * (np.sinh(k * u) + np.sin(k * u)) - c * k * (np.cosh(k * u) - np.cos(k * u))
    else:
        k = brentq(lambda k: np.tan(k) - np.tanh(k), 3.5, 4.5, xtol=1e-15)
        b = np.sin(k) / np.sinh(k)
        f = lambda u: np.sin(k * u) + b * np.sinh(k * u)
        fp = lambda u: k * np.cos(k * u) + b * k * np.cosh(k * u)
    return k, f, fp


@pytest.mark.parametrize("base", ["clamped", "hinged"])
def test_whirl_sense_from_first_order_theory_and_mirror_symmetry(base):
    """sigma_1 = (int f0'^2/2 - f0'(0)^2/2) / int f0^2: > 0 clamped, < 0 hinged (base term wins)."""
    from scipy.integrate import quad
    k, f, fp = _beam_mode(base)
    s1 = (0.5 * quad(lambda u: fp(u) ** 2, 0, 1, epsabs=1e-13)[0] - 0.5 * fp(0) ** 2) / \
        quad(lambda u: f(u) ** 2, 0, 1, epsabs=1e-13)[0]
    W = 1e-4
    ev = T.least_stable_mode(W, 48, base)
    assert abs(ev.imag - k**4) < 1e-3 * k**4
    assert abs(ev.real / W - s1) < 1e-4 * abs(s1)
    assert (s1 > 0) == (base == "clamped")
    # mirror: sigma(-Wr) = -conj(sigma(Wr)), so the sign of chi/Wr is physical
    a, b = T.spectrum(7.0, 32, base), T.spectrum(-7.0, 32, base)
    a, b = np.sort_complex(a[np.abs(a) < 1e4]), np.sort_complex(-np.conj(b[np.abs(b) < 1e4]))
    assert len(a) == len(b) and np.max(np.abs(a - b)) < 1e-6


def test_hinged_whirl_is_opposite_and_collocation_agrees():
    o = T.onset(32, "hinged")
    assert abs(o.omega_c - 12.6917899561) < 1e-8 and abs(o.chi + 65.555843032) < 1e-6
    c = T.collocation_onset(24, "hinged")
    assert abs(c.omega_c - o.omega_c) < 1e-6 * o.omega_c and abs(c.chi - o.chi) < 1e-5 * abs(o.chi)
    # the branch is continuous from the Wr = 0 hinged-free mode, Re sigma < 0 all the way
    br = T.branches("hinged", np.linspace(0.5, o.omega_c, 60), n=32, count=1)[:, 0]
    assert np.all(br.real < 0) and abs(br[-1].real - o.chi) < 1e-6 * abs(o.chi)


def test_marginal_curve_kink_is_another_mode_taking_over():
    W = np.linspace(15.0, 15.5, 51)
    br = T.branches("clamped", W, n=32, count=2)
    _, im, re = T.marginal_curve("clamped", 32, W)
    assert np.min(np.abs(br[:, 0] - br[:, 1])) > 50        # no collision: two distinct modes
    d = br[:, 0].imag - br[:, 1].imag
    i = int(np.nonzero(np.diff(np.sign(d)))[0][0])
    assert 15.25 <= W[i] <= 15.26                           # equal growth rates at Wr = 15.2566
    assert np.allclose(im, np.minimum(br[:, 0].imag, br[:, 1].imag), atol=1e-8)
    assert re[i] < 110 and re[i + 1] > 200                   # Re sigma_min jumps there
    assert br[0, 1].imag > 0 > br[-1, 1].imag and br[0, 0].imag < 0 < br[-1, 0].imag

"""Twirling and whirling (Sec. III F): derivation, spectral solver, onset."""

import numpy as np
import pytest
import sympy as sp
from scipy.optimize import brentq

from symgeom.algebra import prove_zero
from symgeom.errors import SymgeomError
from symgeom.jets import JetSymbol
from symgeom.solvers.evp import BoundaryCondition, EvpError, PolyOdeEvp
from symgeom.stability import twirling as T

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

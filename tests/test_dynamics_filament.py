"""The nonlinear RFT filament solver (generated right-hand sides) against the linear theory."""

import numpy as np
import pytest

from symgeom.dynamics.filament import (End, Filament, FilamentParams, beam_mode, planar_from_angle,
                                       straight_state)
from symgeom.dynamics.monge import DynamicsError
from symgeom.errors import SymgeomError

P = FilamentParams(A=1.0, C=1.0, zeta_perp=1.0, zeta_par=0.5, zeta_r=1.0, L=1.0, n=24)


def decay_rate(kind, base, steps=200):
    """(measured, linear) decay rates of the lowest mode, via the reproduce row's helper."""
    from symgeom.dynamics.rows import filament_decay
    return filament_decay(kind, steps)


@pytest.mark.parametrize("kind,base", [("clamped-free", End("clamped")), ("free-free", End("free"))])
def test_small_amplitude_decay_matches_beam_theory(kind, base):
    measured, linear = decay_rate(kind, base)
    assert abs(measured / linear - 1) < 1e-4
    rod = Filament(P, base=base, tip=End("free"))
    phi, beta = beam_mode(kind, rod.s, P.L)
    r0 = straight_state(P)
    r0[0] = 1e-6 * phi
    res = rod.solve(r0, None, 1.0 / beta**4, 1.0 / beta**4 / 100, save_every=100)
    assert res.length_drift.max() < 1e-8


def test_beam_roots():
    _, b1 = beam_mode("free-free", np.array([0.0]), 1.0)
    _, b2 = beam_mode("clamped-free", np.array([0.0]), 1.0)
    assert abs(np.cos(b1) * np.cosh(b1) - 1) < 1e-12 and abs(b1 - 4.730040744862704) < 1e-12
    assert abs(np.cos(b2) * np.cosh(b2) + 1) < 1e-12 and abs(b2 - 1.875104068711961) < 1e-12


def test_second_order_in_time():
    m1, l1 = decay_rate("clamped-free", End("clamped"), 50)
    e1 = abs(m1 / l1 - 1)
    m2, l2 = decay_rate("clamped-free", End("clamped"), 100)
    e2 = abs(m2 / l2 - 1)
    assert 3.0 < e1 / e2 < 5.0


def test_twist_diffuses_to_the_motor_profile():
    """eq. ExTwistProfile: a motor at the clamped base, free tip -> Omega = zeta_r omega0 (s - L)/C."""
    p = FilamentParams(A=1.0, C=2.0, zeta_perp=1.0, zeta_par=0.5, zeta_r=0.5, L=1.0, n=20)
    rod = Filament(p, base=End("clamped", omega=3.0), tip=End("free"))
    res = rod.solve(straight_state(p), None, 2.0, 0.005)
    exact = p.zeta_r * 3.0 * (rod.s - p.L) / p.C
    assert np.abs(res.Omega3[-1] - exact).max() < 1e-6 * np.abs(exact).max()
    assert res.length_drift.max() < 1e-8


def _large_run():
    rod = Filament(P, base=End("free"), tip=End("free"))
    r0 = planar_from_angle(P, lambda s: 0.8 * np.sin(2.0 * s) + 0.3 * s**2)
    return rod, rod.solve(r0, None, 0.05, 1e-3, save_every=5)


def test_large_amplitude_free_relaxation_dissipates():
    rod, res = _large_run()
    E = [rod.energy(res.r[i], res.Omega3[i]) for i in range(len(res.t))]
    assert np.all(np.diff(E) < 0)
    assert res.length_drift[-1] < 1e-8  # the penalty brings |r'| back to 1


@pytest.mark.xfail(strict=True, reason="known limitation: the explicit tension lets |r'| drift by ~1e-3 during "
                                       "the fast initial transient of a large-amplitude run (target 1e-8)")
def test_large_amplitude_inextensibility_during_transient():
    _, res = _large_run()
    assert res.length_drift.max() < 1e-8


def test_results_saved_with_parameters(tmp_path):
    rod = Filament(P, base=End("clamped"), tip=End("free"))
    res = rod.solve(straight_state(P), None, 0.01, 0.005)
    npz, js = res.save(str(tmp_path / "run"))
    data = np.load(npz)
    assert data["r"].shape == (len(res.t), 3, P.n)
    assert '"A": 1.0' in open(js).read()
    assert res.y.shape == (4 * P.n, len(res.t))


def test_bad_input():
    with pytest.raises(SymgeomError, match="zeta_perp"):
        FilamentParams(A=1.0, C=1.0, zeta_perp=0.0, zeta_par=0.5, zeta_r=1.0)
    with pytest.raises(SymgeomError, match="free, clamped or hinged"):
        End("glued")
    rod = Filament(P, base=End("clamped"), tip=End("free"))
    with pytest.raises(DynamicsError, match="shape"):
        rod.solve(np.zeros((3, 5)), None, 1.0, 0.1)
    bad = straight_state(P)
    bad[0, 3] = np.inf
    with pytest.raises(DynamicsError, match="non-finite"):
        rod.solve(bad, None, 1.0, 0.1)


def test_hinged_base_decay_matches_beam_theory():
    """Hinged-free: x(0) = x''(0) = 0; lowest flexible mode has tan(beta) = tanh(beta), beta = 3.9266."""
    from scipy.optimize import brentq
    b = brentq(lambda x: np.tan(x) - np.tanh(x), 3.5, 4.2)
    rod = Filament(P, base=End("hinged"), tip=End("free"))
    s = rod.s
    phi = np.sin(b * s) + np.sinh(b * s) * np.sin(b) / np.sinh(b)
    r0 = straight_state(P)
    r0[0] = 1e-6 * phi
    T = 1.0 / b**4
    res = rod.solve(r0, None, T, T / 200, save_every=200)
    w = rod._weights()
    measured = -np.log((w @ (res.r[-1, 0] * phi)) / (w @ (res.r[0, 0] * phi))) / T
    assert abs(measured / b**4 - 1) < 1e-4


def test_uniform_background_flow_advects_the_rod():
    """A uniform flow U moves a free rod rigidly with U (no drag, no deformation)."""
    U = np.array([0.3, -0.2, 0.1])
    rod = Filament(P, base=End("free"), tip=End("free"), flow=lambda x: U)
    r0 = straight_state(P)
    res = rod.solve(r0, None, 0.5, 0.01, save_every=50)
    assert np.allclose(res.r[-1], r0 + 0.5 * U[:, None], atol=1e-10)


def test_solver_object_is_reusable():
    """A clamped end takes its position from each initial state, not from the first solve."""
    rod = Filament(P, base=End("clamped"), tip=End("free"))
    rod.solve(straight_state(P), None, 0.01, 0.005)
    r1 = straight_state(P)
    r1[0] += 1.0
    res = rod.solve(r1, None, 0.01, 0.005)
    assert np.allclose(res.r[-1][:, 0], [1.0, 0.0, 0.0], atol=1e-12)

"""The nonlinear RFT filament solver (generated right-hand sides) against the linear theory."""

import numpy as np
import pytest

from symgeom.problems.rft_filament.solver import (End, Filament, FilamentParams, beam_mode, planar_from_angle,
                                       straight_state)
from symgeom.problems.flat_membrane.solver import DynamicsError
from symgeom.errors import SymgeomError

P = FilamentParams(A=1.0, C=1.0, zeta_perp=1.0, zeta_par=0.5, zeta_r=1.0, L=1.0, n=24)


def decay_rate(kind, base, steps=100, order=3):
    """(measured, linear) decay rates of the lowest mode, via the reproduce row's helper."""
    from symgeom.problems.filament_relaxation.rows import filament_decay
    return filament_decay(kind, steps, order)


@pytest.mark.parametrize("kind,base", [("clamped-free", End("clamped")), ("free-free", End("free"))])
def test_small_amplitude_decay_matches_beam_theory(kind, base):
    measured, linear = decay_rate(kind, base)
    assert abs(measured / linear - 1) < 1e-6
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
    m1, l1 = decay_rate("clamped-free", End("clamped"), 50, order=2)
    e1 = abs(m1 / l1 - 1)
    m2, l2 = decay_rate("clamped-free", End("clamped"), 100, order=2)
    e2 = abs(m2 / l2 - 1)
    assert 3.0 < e1 / e2 < 5.0


def test_third_order_scheme_reaches_1e6_in_few_steps():
    """SBDF3 (with its sub-stepped start) gets the clamped-free decay rate to 1e-6 in 50 steps,
    where SBDF2 is at ~1e-4; the explicit-tension variant gives the same rate (the implicit tension
    changes nothing at linear order)."""
    m3, l3 = decay_rate("clamped-free", End("clamped"), 50, order=3)
    m2, _ = decay_rate("clamped-free", End("clamped"), 50, order=2)
    assert abs(m3 / l3 - 1) < 1e-6 < abs(m2 / l3 - 1)
    rod = Filament(P, base=End("clamped"), tip=End("free"))
    phi, beta = beam_mode("clamped-free", rod.s, P.L)
    r0 = straight_state(P)
    r0[0] = 1e-6 * phi
    T = 1.0 / beta**4
    a = rod.solve(r0, None, T, T / 50, save_every=50, order=3)
    b = rod.solve(r0, None, T, T / 50, save_every=50, order=3, implicit_tension=False)
    assert np.abs(a.r[-1][0] - b.r[-1][0]).max() < 1e-6 * 1e-4
    with pytest.raises(DynamicsError, match="order"):
        rod.solve(r0, None, T, T / 50, order=4)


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
    E = np.array([rod.energy(res.r[i], res.Omega3[i]) for i in range(len(res.t))])
    assert np.all(np.diff(E) <= 1e-14 * E[0]) and E[-1] < 1e-6 * E[0]   # down to rounding
    assert res.length_drift[-1] < 1e-8  # the penalty brings |r'| back to 1


def test_large_amplitude_inextensibility_during_transient():
    """The implicit tension keeps |r'| = 1 at every point, and the length, to 1e-8 through the fast
    initial transient (the explicit tension lets |r'| drift by ~2e-2 in the first steps)."""
    _, res = _large_run()
    assert res.length_drift.max() < 1e-8
    assert np.abs(res.length_change).max() < 1e-8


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
    w = rod.weights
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


def test_implicit_tension_converges_at_second_order_at_large_amplitude():
    """The drift-free scheme is consistent with the RFT dynamics at large amplitude: final states at
    dt, dt/2, dt/4 (from a BC-compatible initial shape) converge at second order."""
    rod = Filament(FilamentParams(A=1.0, C=1.0, zeta_perp=1.0, zeta_par=0.5, zeta_r=1.0, n=16),
                   base=End("clamped"), tip=End("free"))
    p = rod.params
    r0 = planar_from_angle(p, lambda s: 0.6 * (s / p.L) ** 2 * (1 - 2 * s / (3 * p.L)) * 3)   # theta'(L) = 0
    finals = [rod.solve(r0, None, 0.02, dt, save_every=10**6).r[-1] for dt in (1e-3, 5e-4, 2.5e-4)]
    e1 = np.abs(finals[0] - finals[1]).max()
    e2 = np.abs(finals[1] - finals[2]).max()
    assert 3.0 < e1 / e2 < 5.0


def test_twist_false_freezes_the_twist_and_matches_twist_true():
    """Filament(..., twist=False): Omega_3 stays at its initial profile; near onset (linear order)
    the twirling growth and precession are the same as with the twist equation."""
    from symgeom.problems.twirling.rows import twirl_growth
    g1, w1, _, _ = twirl_growth(1.05, T=0.3, dt=4e-3)
    g0, w0, _, _ = twirl_growth(1.05, T=0.3, dt=4e-3, twist=False)
    assert abs(g0 / g1 - 1) < 1e-6 and abs(w0 / w1 - 1) < 1e-6
    rod = Filament(P, base=End("clamped", omega=3.0), tip=End("free"), twist=False)
    Om0 = 0.3 * np.sin(rod.s)
    res = rod.solve(straight_state(P), Om0, 0.05, 0.01)
    assert np.array_equal(res.Omega3[-1], Om0)


def _rod_along(d, center, n=16):
    p = FilamentParams(A=1.0, C=1.0, zeta_perp=1.0, zeta_par=0.5, zeta_r=1.0, L=1.0, n=n)
    s = straight_state(p)[2]
    d = np.asarray(d, float) / np.linalg.norm(d)
    return p, np.asarray(center, float)[:, None] + (s - p.L / 2)[None, :] * d[:, None]


def test_rod_in_rotational_flow_rotates_rigidly_with_the_fluid():
    """u = w x x (G antisymmetric): a straight rod (off the axis, tilted) moves with the fluid,
    r(t) = R(w t) r(0); the tension stays zero and no twist is generated."""
    from symgeom.problems.rft_filament.flows import LinearFlow
    W = 1.3
    flow = LinearFlow(G=((0, -W, 0), (W, 0, 0), (0, 0, 0)), U=(0, 0, 0))
    assert np.allclose(flow.angular_velocity, [0, 0, W])
    p, r0 = _rod_along((1.0, 0.0, 1.0), (0.4, -0.2, 0.1))
    rod = Filament(p, base=End("free"), tip=End("free"), flow=flow)
    T = 1.0
    res = rod.solve(r0, None, T, 0.005, save_every=200, order=3)
    c, s_ = np.cos(W * T), np.sin(W * T)
    Rz = np.array([[c, -s_, 0], [s_, c, 0], [0, 0, 1]])
    assert np.abs(res.r[-1] - Rz @ r0).max() < 1e-6
    assert np.abs(res.Omega3[-1]).max() < 1e-10
    _, Lam = rod.velocity(r0, np.zeros(p.n))
    assert np.abs(Lam).max() < 1e-10


def test_rod_in_straining_flow_keeps_its_length_and_carries_the_rft_tension():
    """u = eps (-x/2, -y/2, z): a rod on the stretching axis cannot stretch; the tension balances the
    flow, Lambda(s) = zeta_par eps (L^2/4 - (s - L/2)^2)/2, and the rod's centre moves with the fluid
    there, z_c(t) = z_c(0) e^{eps t}, keeping its length."""
    from symgeom.problems.rft_filament.flows import LinearFlow
    eps = 0.7
    flow = LinearFlow(G=((-eps / 2, 0, 0), (0, -eps / 2, 0), (0, 0, eps)))
    p, r0 = _rod_along((0.0, 0.0, 1.0), (0.0, 0.0, 0.3))
    rod = Filament(p, base=End("free"), tip=End("free"), flow=flow)
    _, Lam = rod.velocity(r0, np.zeros(p.n))
    exact = p.zeta_par * eps * (p.L**2 / 4 - (rod.s - p.L / 2) ** 2) / 2
    assert np.abs(Lam - exact).max() < 1e-10
    T = 0.5
    res = rod.solve(r0, None, T, 0.01, save_every=50, order=3)
    zc = 0.3 * np.exp(eps * T)
    assert np.abs(res.r[-1][2] - (zc + rod.s - p.L / 2)).max() < 1e-6
    assert np.abs(res.r[-1][:2]).max() < 1e-12
    assert np.abs(res.length_change).max() < 1e-10


def test_blow_up_and_inconsistent_ends_raise_and_keep_the_last_good_state(tmp_path):
    """A step that blows up (explicit tension, dt far too large at large amplitude) raises
    DynamicsError with the last good state attached and written to the checkpoint; boundary data
    that contradict the initial state raise before the first step."""
    rod = Filament(P, base=End("free"), tip=End("free"))
    r0 = planar_from_angle(P, lambda s: 0.8 * np.sin(2.0 * s) + 0.3 * s**2)
    ck = str(tmp_path / "last")
    with pytest.raises(DynamicsError, match=r"the filament run: blew up .* at t = 0.1 \(step 2\); last good state "
                                            r"at t = 0.05 written to .*last.npz") as info:
        rod.solve(r0, None, 1.0, 5e-2, implicit_tension=False, checkpoint=ck)
    r_good, Om_good, t_good = info.value.state
    assert np.all(np.isfinite(r_good)) and t_good < 1.0
    saved = np.load(ck + ".npz")
    assert np.array_equal(saved["r"][0], r_good) and '"success": false' in open(ck + ".json").read()
    bad_dir = Filament(P, base=End("clamped", direction=(0.0, 0.0, 2.0)), tip=End("free"))
    with pytest.raises(DynamicsError, match="inconsistent boundary data.*unit"):
        bad_dir.solve(straight_state(P), None, 0.1, 0.01)
    bad_pos = Filament(P, base=End("hinged", position=(0.5, 0.0, 0.0)), tip=End("free"))
    with pytest.raises(DynamicsError, match="inconsistent boundary data.*position"):
        bad_pos.solve(straight_state(P), None, 0.1, 0.01)


def test_fun_gives_the_closed_form_rates_in_a_straining_flow():
    """fun(t, y) (scipy interface): a straight rod on the stretching axis of u = eps (-x/2, -y/2, z)
    moves rigidly with the fluid at its centre, d_t r = (0, 0, eps z_c), and its twist stays put."""
    from symgeom.problems.rft_filament.flows import LinearFlow
    eps = 0.7
    p, r0 = _rod_along((0.0, 0.0, 1.0), (0.0, 0.0, 0.3))
    rod = Filament(p, base=End("free"), tip=End("free"),
                   flow=LinearFlow(G=((-eps / 2, 0, 0), (0, -eps / 2, 0), (0, 0, eps))))
    f = rod.fun(0.0, np.concatenate([r0.ravel(), np.zeros(p.n)]))
    v, tw = f[:3 * p.n].reshape(3, p.n), f[3 * p.n:]
    assert np.abs(v[:2]).max() < 1e-10 and np.abs(v[2] - eps * 0.3).max() < 1e-7
    assert np.abs(tw).max() < 1e-9


def test_progress_and_periodic_checkpoints(tmp_path, capsys):
    """One progress mechanism (a callback; True draws the bar on stderr) and checkpoints every k
    steps written to the checkpoint path, through the shared time-stepping layer."""
    rod = Filament(P, base=End("clamped"), tip=End("free"))
    phi, beta = beam_mode("clamped-free", rod.s, P.L)
    r0 = straight_state(P)
    r0[0] = 1e-3 * phi
    reports = []
    ck = str(tmp_path / "run")
    res = rod.solve(r0, None, 0.007, 1e-3, order=3, progress=reports.append, checkpoint=ck, checkpoint_every=3)
    assert [(r.step, r.total) for r in reports] == [(k, 7) for k in range(1, 8)]
    assert reports[-1].t == pytest.approx(0.007) and reports[-1].t_end == pytest.approx(0.007)
    saved = np.load(ck + ".npz")                      # the newest checkpoint: step 6
    assert saved["t"][0] == pytest.approx(0.006) and np.array_equal(saved["r"][0], res.r[6])
    assert '"success": true' in open(ck + ".json").read()
    capsys.readouterr()
    rod.solve(r0, None, 0.004, 1e-3, progress=True)
    err = capsys.readouterr().err
    assert err.count("\r[") == 4 and err.endswith("100.0%  t = 0.004\n")
    with pytest.raises(DynamicsError, match="checkpoint_every needs checkpoint"):
        rod.solve(r0, None, 0.004, 1e-3, checkpoint_every=2)

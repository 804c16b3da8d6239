"""End conditions of the filament solver against the linear beam modes, and the sliding end.

The eigenvalues are computed here from the characteristic equations of each end pair (written out
below, roots by scipy's brentq), not taken from symgeom.  Both ends pinned (clamped or hinged) the
tip slides along the axis (``End(..., slide=axis)``): an inextensible rod pinned at both ends a
fixed distance apart cannot straighten (its bent shape is shorter end to end than L), so without
the slide it sits in the Euler-buckled equilibrium instead of relaxing.
"""

import numpy as np
import pytest
from scipy.optimize import brentq

from symgeom.problems.rft_filament.solver import End, Filament, FilamentParams
from symgeom.problems.rft_filament.rodgrid import beam_eigenvalue, beam_mode, graph_state, linear_beam_mode
from symgeom.errors import SymgeomError

# characteristic equations f(beta L) = 0 of h'''' = beta^4 h, (base, tip) (the mirrored pairs share them)
CHARACTERISTIC = {
    ("free", "free"): lambda b: np.cos(b) * np.cosh(b) - 1,
    ("clamped", "clamped"): lambda b: np.cos(b) * np.cosh(b) - 1,
    ("clamped", "free"): lambda b: np.cos(b) * np.cosh(b) + 1,
    ("free", "clamped"): lambda b: np.cos(b) * np.cosh(b) + 1,
    ("hinged", "hinged"): lambda b: np.sin(b),
    ("clamped", "hinged"): lambda b: np.sin(b) * np.cosh(b) - np.cos(b) * np.sinh(b),    # tan = tanh
    ("hinged", "clamped"): lambda b: np.sin(b) * np.cosh(b) - np.cos(b) * np.sinh(b),
    ("hinged", "free"): lambda b: np.sin(b) * np.cosh(b) - np.cos(b) * np.sinh(b),       # besides b = 0
    ("free", "hinged"): lambda b: np.sin(b) * np.cosh(b) - np.cos(b) * np.sinh(b),
}
PAIRS = sorted(CHARACTERISTIC)


def reference_beta(ends, mode):
    """The mode-th positive root of the characteristic equation (brentq on a sign-change scan)."""
    f = CHARACTERISTIC[ends]
    grid = np.linspace(0.5, (mode + 1.5) * np.pi, 4000)
    vals = f(grid)
    idx = np.nonzero(np.sign(vals[:-1]) != np.sign(vals[1:]))[0]
    k = idx[mode - 1]
    return brentq(f, grid[k], grid[k + 1], xtol=1e-14)


def test_reference_roots_are_the_textbook_values():
    # beta_1 L: clamped-free 1.8751, free-free = clamped-clamped 4.7300, clamped-hinged = hinged-free 3.9266, pi
    assert reference_beta(("clamped", "free"), 1) == pytest.approx(1.875104069, abs=1e-9)
    assert reference_beta(("free", "free"), 1) == pytest.approx(4.730040745, abs=1e-9)
    assert reference_beta(("clamped", "hinged"), 1) == pytest.approx(3.926602312, abs=1e-9)
    assert reference_beta(("hinged", "hinged"), 2) == pytest.approx(2 * np.pi, abs=1e-12)


@pytest.mark.parametrize("ends", PAIRS)
def test_beam_eigenvalues_and_mode_shapes(ends):
    s = np.linspace(0.0, 1.0, 2001)
    for mode in (1, 2, 3):
        b = beam_eigenvalue(ends, mode)
        assert b == pytest.approx(reference_beta(ends, mode), rel=1e-12)
        h, b2 = linear_beam_mode(ends, s, 1.0, mode)
        assert b2 == b
        # sampled at ds = 5e-4 the maximum is within (beta ds)^2/2 < 2e-5 of the normalised 1
        assert 1 - 2e-5 < np.max(np.abs(h)) <= 1 + 1e-12
        # h'''' = beta^4 h: central differences on a coarser grid (error ~ ds^2 h^(6)/6 = (beta ds)^2 beta^4 h/6)
        c = np.linspace(0.0, 1.0, 101)
        hc, dc = linear_beam_mode(ends, c, 1.0, mode)[0], c[1] - c[0]
        d4 = (hc[4:] - 4 * hc[3:-1] + 6 * hc[2:-2] - 4 * hc[1:-3] + hc[:-4]) / dc**4
        assert np.max(np.abs(d4 - b**4 * hc[2:-2])) < (b * dc) ** 2 * b**4 / 4
        # the end conditions, by one-sided differences (second order: error <~ 2 beta^k ds^2, |h^(k)| <~ 2 beta^k)
        ds = s[1] - s[0]
        for kind, (v, sgn) in ((ends[0], (h, 1)), (ends[1], (h[::-1], -1))):
            d1 = sgn * (-3 * v[0] + 4 * v[1] - v[2]) / (2 * ds)
            d2 = (2 * v[0] - 5 * v[1] + 4 * v[2] - v[3]) / ds**2
            if kind in ("clamped", "hinged"):
                assert abs(v[0]) < 1e-12
            if kind == "clamped":
                assert abs(d1) < 2 * b**3 * ds**2
            if kind in ("hinged", "free"):
                assert abs(d2) < 2 * b**4 * ds**2
    with pytest.raises(SymgeomError, match="mode"):
        beam_eigenvalue(ends, 0)


def test_classic_beam_mode_is_twice_the_unit_mode():
    s = np.linspace(0, 1, 9)
    for kind in ("clamped-free", "free-free"):
        classic, b = beam_mode(kind, s, 1.0)
        unit, b2 = linear_beam_mode(kind, s, 1.0)
        assert b == pytest.approx(b2, rel=1e-13) and np.max(np.abs(classic - 2 * unit)) < 1e-12
    with pytest.raises(SymgeomError, match="pair"):
        linear_beam_mode(("glued", "free"), s, 1.0)


def _rod(ends, n, slide=True):
    P = FilamentParams(A=1.0, C=1.0, zeta_perp=1.0, zeta_par=0.5, zeta_r=1.0, L=1.0, n=n)
    pinned = all(e in ("clamped", "hinged") for e in ends)
    rod = Filament(P, base=End(ends[0]), tip=End(ends[1], slide=(0, 0, 1) if pinned and slide else None),
                   twist=False)
    return P, rod


def measured_rate(ends, mode, n=24, steps=100, amp=1e-6):
    """Decay rate of the projection on the mode, SBDF3, t_end = 1/beta^4 (L = A = zeta_perp = 1)."""
    P, rod = _rod(ends, n)
    h, beta = linear_beam_mode(ends, rod.s, 1.0, mode)
    T = 1.0 / beta**4
    res = rod.solve(graph_state(P, amp * h), None, T, T / steps, save_every=steps, order=3)
    w = rod.weights
    pr = [w @ (r[0] * h) for r in res.r]
    return -np.log(pr[-1] / pr[0]) / res.t[-1], res


@pytest.mark.parametrize("ends", PAIRS)
def test_each_end_pair_decays_at_the_beam_rate(ends):
    """Modes 1 and 2 decay at (beta_n L)^4 A/(zeta_perp L^4) to the time discretisation error: SBDF3
    with 100 steps over 1/rate (rate x dt = 0.01) gives 1.6e-7 for every pair and mode (n = 24
    resolves modes 1-4 below it, see the next test), so 3e-7 bounds it."""
    for mode in (1, 2):
        rate, res = measured_rate(ends, mode)
        lin = reference_beta(ends, mode) ** 4
        assert abs(rate / lin - 1) < 3e-7, (ends, mode, rate / lin - 1)
        assert res.length_drift.max() < 1e-10


def test_decay_error_is_the_time_error():
    """The 1.6e-7 is the time discretisation: it falls with dt (to 1.7e-8 at 400 steps) and does not
    change with the grid (n = 24 vs 32 agree to 1e-9)."""
    lin = (2 * np.pi) ** 4
    r100 = measured_rate(("hinged", "hinged"), 2, steps=100)[0]
    r400 = measured_rate(("hinged", "hinged"), 2, steps=400)[0]
    assert abs(r400 / lin - 1) < abs(r100 / lin - 1) / 4
    r32 = measured_rate(("hinged", "hinged"), 2, n=32, steps=100)[0]
    assert abs(r32 / r100 - 1) < 1e-9


def test_sliding_tip_straightens_a_large_deflection():
    """Hinged-hinged at amplitude 0.2 L: the tip slides along z (x = y = 0 kept), no axial force acts
    on it, |r'| stays 1, the energy decreases monotonically and the rod straightens."""
    P, rod = _rod(("hinged", "hinged"), 24)
    h, _ = linear_beam_mode(("hinged", "hinged"), rod.s, 1.0)
    r0 = graph_state(P, 0.2 * h)
    res = rod.solve(r0, None, 0.05, 1e-3, save_every=5)
    E = np.array([rod.energy(r, o) for r, o in zip(res.r, res.Omega3)])
    assert np.all(np.diff(E) <= 1e-12 * E[0]) and E[-1] < 1e-3 * E[0]
    assert res.length_drift.max() < 1e-9
    tip = res.r[:, :, -1]
    assert np.max(np.abs(tip[:, :2])) < 1e-12                 # transverse position pinned
    assert tip[0, 2] < 0.9 and tip[-1, 2] == pytest.approx(1.0, abs=1e-4)   # slid out to the straight rod
    assert np.max(np.abs(res.r[:, :, 0])) < 1e-12             # the base hinge stays at the origin
    # F.a = -A z''' + Lambda z' = 0 at the sliding tip (the base carries the reaction)
    for r in res.r[1::3]:
        _, lam = rod.velocity(r, np.zeros(P.n))
        J = rod.jets(r)
        Fz = -J["z_sss"][-1] + lam[-1] * J["z_s"][-1]
        assert abs(Fz) < 1e-8 * max(1.0, np.max(np.abs(lam)))


def test_two_fixed_pinned_ends_hold_the_euler_buckled_shape():
    """Without the slide the hinged-hinged mode does not relax: the tension settles to the Euler load
    -pi^2 A/L^2 and the bent shape (end-to-end distance < L) is an equilibrium."""
    P, rod = _rod(("hinged", "hinged"), 24, slide=False)
    h, beta = linear_beam_mode(("hinged", "hinged"), rod.s, 1.0)
    r0 = graph_state(P, 1e-2 * h)
    T = 2.0 / beta**4                                          # the sliding rod decays by e^-2 meanwhile
    res = rod.solve(r0, None, T, T / 40, save_every=40)
    w = rod.weights
    assert abs(w @ (res.r[-1][0] * h) / (w @ (r0[0] * h)) - 1) < 1e-6
    _, lam = rod.velocity(res.r[-1], np.zeros(P.n))
    assert np.mean(lam) == pytest.approx(-np.pi**2, rel=1e-3)
    slid = measured_rate(("hinged", "hinged"), 1, amp=1e-2)[0]
    assert slid == pytest.approx(np.pi**4, rel=1e-3)


def test_graph_state_and_bad_slides():
    P = FilamentParams(A=1.0, C=1.0, zeta_perp=1.0, zeta_par=0.5, zeta_r=1.0, L=1.0, n=16)
    _, rod = _rod(("clamped", "free"), 16)
    h, _ = linear_beam_mode(("clamped", "free"), rod.s, 1.0)
    r = graph_state(P, 0.3 * h)
    assert np.max(np.abs(r[0])) == pytest.approx(0.3, rel=1e-14)          # the displacement as requested
    t = np.array([rod.D[1] @ r[i] for i in range(3)])
    # unit speed up to the interpolation error of sqrt(1 - x^2) at n = 16 (1.7e-10; 1e-13 at n = 24)
    assert np.max(np.abs(np.sum(t * t, axis=0) - 1)) < 1e-9
    with pytest.raises(SymgeomError, match="not a graph"):
        graph_state(P, 2.0 * h)
    with pytest.raises(SymgeomError, match="free end"):
        End("free", slide=(0, 0, 1))
    with pytest.raises(SymgeomError, match="3-vector"):
        End("hinged", slide=(0, 0))
    assert End("hinged", slide=(0, 0, 2)).slide == (0.0, 0.0, 1.0)


def test_initial_state_off_its_end_conditions_is_moved_onto_them():
    """The driven filament's linear periodic state at Sp = 6 on n = 16 points misses the free-tip rows by
    its interpolation error (r''(L) ~ 6e-3); the homogeneous projection stalls at |r'|^2 - 1 ~ 1e-7
    (the run used to stop there), so solve() projects onto the end conditions as well and runs."""
    from symgeom.problems.driven_filament.linear import linear_solution
    from symgeom.problems.rft_filament.solver import planar_from_angle
    Sp, eps = 6.0, 0.05
    P = FilamentParams(A=1.0, C=0.0, zeta_perp=1.0, zeta_par=0.5, zeta_r=1.0, L=1.0, n=16)
    w = Sp**4
    H = linear_solution(Sp, 1.0)
    base = End("clamped", position=(eps, 0.0, 0.0), direction=(0.0, 0.0, 1.0),
               motion=lambda t: (eps * np.cos(w * t), 0.0, 0.0), velocity=lambda t: (-eps * w * np.sin(w * t), 0.0, 0.0))
    rod = Filament(P, base=base, tip=End("free"), twist=False)
    r0 = planar_from_angle(P, lambda s: np.arctan(eps * np.real(H(s, 1))))
    r0[0] += eps
    rod.resolve_ends(r0)
    rep = rod.represent(r0)
    assert rod.end_condition_residual(rep, 0.0) > 1e-3
    from symgeom.errors import DynamicsError
    with pytest.raises(DynamicsError, match="did not converge"):
        rod.project(rep)
    fixed, _ = rod.project(rep, t=0.0)
    assert rod.end_condition_residual(fixed, 0.0) < 1e-10
    period = 2 * np.pi / w
    res = rod.solve(r0, None, period, period / 50, save_every=50)
    assert res.length_drift.max() < 1e-9 and np.all(np.isfinite(res.r))

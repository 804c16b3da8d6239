"""``symgeom reproduce`` rows computed by the nonlinear solvers (not by the linear theory).

Each row runs the nonlinear solver at a coarse-but-converged setting (the convergence study is
``symgeom bench dynamics``) and reports the measured quantity; the note gives the linear-theory
value it is compared against and the relative difference.  The review states none of these
numbers except the ripple rate, so those rows have status ``new``.
"""

from __future__ import annotations

import numpy as np

from ..reproduce.rows import Computed, Row

__all__ = ["ROWS", "filament_decay", "twirl_growth", "twist_profile_error", "membrane_mode_rate"]


def _params(**kw):
    from .filament import FilamentParams
    base = dict(A=1.0, C=1.0, zeta_perp=1.0, zeta_par=0.5, zeta_r=1.0, L=1.0, n=24)
    base.update(kw)
    return FilamentParams(**base)


def filament_decay(kind: str, steps: int = 100, order: int = 3) -> tuple[float, float]:
    """(measured, linear) decay rate of the lowest bending mode, units A/(zeta_perp L^4)."""
    from .filament import End, Filament, beam_mode, straight_state
    p = _params()
    rod = Filament(p, base=End("clamped" if kind == "clamped-free" else "free"), tip=End("free"))
    phi, beta = beam_mode(kind, rod.s, p.L)
    r0 = straight_state(p)
    r0[0] = 1e-6 * phi
    T = 1.0 / beta**4
    res = rod.solve(r0, None, T, T / steps, save_every=steps, order=order)
    w = rod.weights
    measured = -np.log((w @ (res.r[-1, 0] * phi)) / (w @ (res.r[0, 0] * phi))) / T
    return float(measured), float(beta**4)


def twirl_growth(frac: float, dt: float = 2e-3, T: float = 0.6, order: int = 3,
                 twist: bool = True) -> tuple[float, float, float, float]:
    """Nonlinear twirling run at omega_0 = frac * omega_c (zeta_par/zeta_perp = 1/2).

    Returns (growth, precession, linear growth, linear precession) in units A/(zeta_perp L^4), with
    xi = x + i y ~ e^{i sigma t}: growth = -Im sigma, precession = Re sigma.
    """
    from ..stability import twirling as tw
    from .filament import End, Filament, beam_mode, straight_state
    onset = tw.onset(n=48)
    W = frac * onset.omega_c
    sig = tw._least_stable(W, 48, "clamped")
    p = _params(n=20)
    rod = Filament(p, base=End("clamped", omega=W), tip=End("free"), twist=twist)
    phi, _ = beam_mode("clamped-free", rod.s, p.L)
    r0 = straight_state(p)
    r0[0] = 1e-6 * phi
    Om0 = p.zeta_r * W * (rod.s - p.L) / p.C   # the steady twist profile (eq. ExTwistProfile)
    res = rod.solve(r0, Om0, T, dt, save_every=max(1, int(round(0.01 / dt))), order=order)
    xi = res.r[:, 0, -1] + 1j * res.r[:, 1, -1]
    k = len(res.t) // 2
    growth = np.polyfit(res.t[k:], np.log(np.abs(xi[k:])), 1)[0]
    prec = np.polyfit(res.t[k:], np.unwrap(np.angle(xi))[k:], 1)[0]
    return float(growth), float(prec), float(-sig.imag), float(sig.real)


def twist_profile_error() -> float:
    """Max relative deviation of Omega_3 from zeta_r omega_0 (s - L)/C after twist diffusion."""
    from .filament import End, Filament, straight_state
    p = _params(C=2.0, zeta_r=0.5, n=20)
    rod = Filament(p, base=End("clamped", omega=3.0), tip=End("free"))
    res = rod.solve(straight_state(p), None, 2.0, 0.005)
    exact = p.zeta_r * 3.0 * (rod.s - p.L) / p.C
    return float(np.abs(res.Omega3[-1] - exact).max() / np.abs(exact).max())


def membrane_mode_rate() -> float:
    """Measured relaxation rate of a small Fourier mode / (kappa q^3/eta), gamma = 0."""
    from .monge import MongeMembrane, MongeParams
    m = MongeMembrane(MongeParams(kappa=1.0, eta=1.0, gamma=0.0, nx=16, ny=16))
    measured, _ = m.mode_rate(2, 1, amplitude=1e-7)
    q = np.hypot(2.0, 1.0)
    return float(measured / q**3)


def _decay(kind):
    def f(ctx):
        m, lin = filament_decay(kind)
        return Computed(m, f"nonlinear SBDF3 run, n = 24, 100 steps; linear theory beta^4 = {lin:.10g} "
                           f"(rel. diff {abs(m / lin - 1):.1e})")
    return f


def _twirl(frac):
    def f(ctx):
        g, w, gl, wl = twirl_growth(frac)
        return Computed(g, f"nonlinear run at omega_0 = {frac} omega_c, zeta_par/zeta_perp = 1/2, n = 20, SBDF3, dt = 2e-3; "
                           f"linear eigenproblem -Im sigma = {gl:.6g} (rel. diff {abs(g / gl - 1):.1e}); precession "
                           f"{w:.6g} vs Re sigma = {wl:.6g}")
    return f


def _twist(ctx):
    return Computed(twist_profile_error(), "straight rod, motor at the clamped base, t = 2 zeta_r L^2/C")


def _membrane(ctx):
    return Computed(membrane_mode_rate(), "periodic Monge solver, generated kernel, mode (2, 1), amplitude 1e-7")


ROWS = (
    Row("dynamics.free_free_decay", "free-free lowest-mode decay rate, units A/(zeta_perp L^4)", None,
        _decay("free-free"), "symgeom.dynamics.filament"),
    Row("dynamics.clamped_free_decay", "clamped-free lowest-mode decay rate, units A/(zeta_perp L^4)", None,
        _decay("clamped-free"), "symgeom.dynamics.filament"),
    Row("dynamics.twirl_growth.w0.95", "Re growth rate at 0.95 omega_c, units A/(zeta_perp L^4)", None,
        _twirl(0.95), "symgeom.dynamics.filament"),
    Row("dynamics.twirl_growth.w1.05", "Re growth rate at 1.05 omega_c, units A/(zeta_perp L^4)", None,
        _twirl(1.05), "symgeom.dynamics.filament"),
    Row("dynamics.twist_profile_error", "max rel. deviation from eq. ExTwistProfile at steady state", None,
        _twist, "symgeom.dynamics.filament"),
    Row("dynamics.membrane_mode_rate", "measured hdot/h in units of kappa q^3/eta (nonlinear solver)", -0.25,
        _membrane, "symgeom.dynamics.monge", rtol=1e-6),
)

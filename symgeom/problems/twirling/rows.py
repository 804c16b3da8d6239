"""Reproduce rows of the twirling filament: the onset omega_c and whirl rate chi (linear theory), and
the nonlinear solver's growth rates and twist profile against it."""

from __future__ import annotations

import numpy as np

from ...registry import Computed, Row

__all__ = ["ROWS", "twirl_growth", "twist_profile_error"]


def _params(**overrides):
    from ...problems.rft_filament.solver import FilamentParams
    base = dict(A=1.0, C=1.0, zeta_perp=1.0, zeta_par=0.5, zeta_r=1.0, L=1.0, n=24)
    base.update(overrides)
    return FilamentParams(**base)


def _onset(ctx):
    if "twirling" not in ctx:
        from ...problems.twirling import linear as twirling
        derivation = twirling.derivation()
        checks = {"tension_second_order": derivation.tension_first_order == {
                      "z_equation": -derivation.Lambda1.shift(derivation.s),
                      "lambda_equation": derivation.Lambda1.shift(derivation.s, 2)},
                  "zeta_par_free": derivation.zeta_par_free}
        if not all(checks.values()):
            raise ArithmeticError(f"twirling derivation checks failed: {checks}")
        ctx["twirling"] = twirling.onset(n=48)
    return ctx["twirling"]


def _omega_c(ctx):
    o = _onset(ctx)
    return Computed(o.omega_c, f"clamped/free, ultraspherical n = {o.n}; derived from eqs. reqn, LambdaEqn, twisteqn")


def _chi(ctx):
    o = _onset(ctx)
    return Computed(o.chi, f"Re sigma at onset (xi ~ e^(i sigma t)), n = {o.n}")


def _hinged(what):
    def compute(ctx):
        if "twirling.hinged" not in ctx:
            from ...problems.twirling import linear as twirling
            ctx["twirling.hinged"] = twirling.onset(n=48, base="hinged")
        o = ctx["twirling.hinged"]
        return Computed(getattr(o, what), "hinged base (xi = xi'' = 0 at s = 0), free end; the exact neutral pivot "
                                          "mode sigma = 0 is excluded")
    return compute


def twirl_growth(frac: float, dt: float = 2e-3, T: float = 0.6, order: int = 3,
                 twist: bool = True) -> tuple[float, float, float, float]:
    """Nonlinear twirling run at omega_0 = frac * omega_c (zeta_par/zeta_perp = 1/2).

    Parameters
    ----------
    frac : float
        omega_0 / omega_c.
    dt, T : float
        Time step and duration, units zeta_perp L^4/A.
    order : int
        SBDF order.
    twist : bool
        Keep the twist (C Omega_3 r' x r'') force.

    Returns
    -------
    tuple of float
        (growth, precession, linear growth, linear precession) in units A/(zeta_perp L^4), with
        xi = x + i y ~ e^{i sigma t}: growth = -Im sigma, precession = Re sigma.
    """
    from ...problems.rft_filament.solver import End, Filament, beam_mode, straight_state
    from ...problems.twirling import linear as twirling
    onset = twirling.onset(n=48)
    rate = frac * onset.omega_c
    sigma = twirling.least_stable_mode(rate, 48, "clamped")
    p = _params(n=20)
    rod = Filament(p, base=End("clamped", omega=rate), tip=End("free"), twist=twist)
    phi, _ = beam_mode("clamped-free", rod.s, p.L)
    r0 = straight_state(p)
    r0[0] = 1e-6 * phi
    twist0 = p.zeta_r * rate * (rod.s - p.L) / p.C   # the steady twist profile (eq. ExTwistProfile)
    res = rod.solve(r0, twist0, T, dt, save_every=max(1, int(round(0.01 / dt))), order=order)
    xi = res.r[:, 0, -1] + 1j * res.r[:, 1, -1]
    k = len(res.t) // 2
    growth = np.polyfit(res.t[k:], np.log(np.abs(xi[k:])), 1)[0]
    prec = np.polyfit(res.t[k:], np.unwrap(np.angle(xi))[k:], 1)[0]
    return float(growth), float(prec), float(-sigma.imag), float(sigma.real)


def twist_profile_error() -> float:
    """Max relative deviation of Omega_3 from zeta_r omega_0 (s - L)/C after twist diffusion (eq. ExTwistProfile).

    Returns
    -------
    float
    """
    from ...problems.rft_filament.solver import End, Filament, straight_state
    p = _params(C=2.0, zeta_r=0.5, n=20)
    rod = Filament(p, base=End("clamped", omega=3.0), tip=End("free"))
    res = rod.solve(straight_state(p), None, 2.0, 0.005)
    exact = p.zeta_r * 3.0 * (rod.s - p.L) / p.C
    return float(np.abs(res.Omega3[-1] - exact).max() / np.abs(exact).max())


def _growth(frac):
    def compute(ctx):
        g, w, gl, wl = twirl_growth(frac)
        return Computed(g, f"nonlinear run at omega_0 = {frac} omega_c, zeta_par/zeta_perp = 1/2, n = 20, SBDF3, "
                           f"dt = 2e-3; linear eigenproblem -Im sigma = {gl:.6g} (rel. diff {abs(g / gl - 1):.1e}); "
                           f"precession {w:.6g} vs Re sigma = {wl:.6g}")
    return compute


def _twist(ctx):
    return Computed(twist_profile_error(), "straight rod, motor at the clamped base, t = 2 zeta_r L^2/C")


ROWS = (
    Row("twirling.omega_c", "omega_c zeta_r L^2/A (whirling onset)", 8.9, _omega_c, "symgeom.problems.twirling.linear",
        decimals=1),
    Row("twirling.chi", "chi zeta_perp L^4/A (whirl rate at onset)", 22.9, _chi, "symgeom.problems.twirling.linear",
        decimals=1, differs_note="the converged value (error < 1e-12, ultraspherical, cross-checked by shooting in "
                                 "`symgeom bench stability`) is 22.8456, which rounds to 22.8, not 22.9."),
    Row("twirling.hinged.omega_c", "omega_c zeta_r L^2/A, hinged base", None, _hinged("omega_c"),
        "symgeom.problems.twirling.linear"),
    Row("twirling.hinged.chi", "chi zeta_perp L^4/A at onset, hinged base", None, _hinged("chi"),
        "symgeom.problems.twirling.linear"),
    Row("dynamics.twirl_growth.w0.95", "Re growth rate at 0.95 omega_c, units A/(zeta_perp L^4)", None,
        _growth(0.95), "symgeom.problems.rft_filament.solver"),
    Row("dynamics.twirl_growth.w1.05", "Re growth rate at 1.05 omega_c, units A/(zeta_perp L^4)", None,
        _growth(1.05), "symgeom.problems.rft_filament.solver"),
    Row("dynamics.twist_profile_error", "max rel. deviation from eq. ExTwistProfile at steady state", None,
        _twist, "symgeom.problems.rft_filament.solver"),
)

"""Reproduce row of the ripple: hdot/h in units of kappa q^3/eta (eq. bendrelaxtime)."""

from __future__ import annotations

from ...registry import Computed, Row

__all__ = ["ROWS"]


def _rate(ctx):
    import sympy as sp

    from ...problems.ripple.linear import RippleDerivation
    derivation = RippleDerivation()
    if not all(all(r == 0 for r in derivation.stokes_residuals(side)) for side in (1, -1)):
        raise ArithmeticError("ripple flow does not solve Stokes")
    coefficient = sp.cancel(derivation.rate.subs(derivation.gamma, 0)
                            / (derivation.kappa * derivation.q**3 / derivation.eta))
    return Computed(coefficient, "hdot = -(kappa q^3 + gamma q) h/(4 eta) with tension; the printed u_x needs a "
                                 "factor i (incompressibility) and p^+- the factor e^(iqx -+ qz)")


def _spontaneous_tension(ctx):
    import sympy as sp

    from .derivation import spontaneous_ripple
    d = spontaneous_ripple()
    R = d.ripple
    extra = sp.cancel((d.rate - d.rate.subs(d.c0, 0)) / (-R.kappa * d.c0**2 * R.q / (4 * R.eta)))
    return Computed(extra, "the extra tension on a flat membrane in units of kappa c0^2, from the normal force of "
                           "(kappa/2)(2H - c0)^2 + gamma by Guven's method on the Monge chart, linearized")


ROWS = (Row("ripple.rate", "hdot/h in units of kappa q^3/eta", -0.25, _rate, "symgeom.problems.ripple.linear"),
        Row("ripple.spontaneous_tension", "extra tension of spontaneous curvature on a flat membrane / (kappa c0^2)",
            None, _spontaneous_tension, "symgeom.problems.ripple.derivation"))

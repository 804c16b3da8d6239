"""Reproduce rows of the tether: its radius and holding force."""

from __future__ import annotations

from ...registry import Computed, Row

__all__ = ["ROWS"]


def _tether(ctx):
    import sympy as sp

    from ...mechanics.membrane import tether
    kappa, gamma = sp.symbols("kappa gamma", positive=True)
    if "tether" not in ctx:
        ctx["tether"] = tether(kappa, gamma)
    return ctx["tether"], kappa, gamma


def _radius(ctx):
    import sympy as sp
    result, kappa, gamma = _tether(ctx)
    return Computed(sp.simplify(result.radius * sp.sqrt(2 * gamma / kappa)),
                    "root of n.f = 0 of E = gamma + (kappa/2)(2H)^2")


def _force(ctx):
    import sympy as sp
    result, kappa, gamma = _tether(ctx)
    return Computed(sp.simplify(result.total_force / (2 * sp.pi * sp.sqrt(2 * kappa * gamma))), "2 pi R F^z at equilibrium")


ROWS = (
    Row("tether.radius", "R sqrt(2 gamma/kappa)", 1.0, _radius, "symgeom.mechanics.membrane"),
    Row("tether.force", "f / (2 pi sqrt(2 kappa gamma))", "4*pi*gamma", _force, "symgeom.mechanics.membrane",
        differs_note="the review prints the holding force as 4 pi gamma (a force per length); 2 pi R F^z with "
                     "F^z = 2 gamma and R = sqrt(kappa/(2 gamma)) is 2 pi sqrt(2 kappa gamma)."),
)

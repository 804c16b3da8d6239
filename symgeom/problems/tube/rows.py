"""Reproduce rows of the tube: base pressure, pearling and buckling thresholds, fastest modes."""

from __future__ import annotations

import math

from ...registry import Computed, Row

__all__ = ["ROWS"]


def _tube(ctx):
    if "tube" not in ctx:
        from ...problems.tube.linear import shared_linearization   # the instance fastest_growth uses too
        ctx["tube"] = shared_linearization()
    return ctx["tube"]


def _p0(ctx):
    return Computed(_tube(ctx).p0, "gamma = 0 in the derived base balance")


def _pearling_pbar(ctx):
    return Computed(_tube(ctx).pearling_threshold,
                    "long waves grow when E(q -> 0) = kappa (1 - pbar)/a^4 < 0 (the review's text says 'E > 0 and "
                    "unstable': a sign slip, lambda ~ -E)")


def _pearling_tension(ctx):
    tube = _tube(ctx)
    return Computed(tube.pearling_critical_tension,
                    f"derived gamma = {tube.tension_base}: eq. gispk (gamma = p + kappa/(2a^3)) and the printed "
                    "3 kappa/(2a^3) lack a factor a (gamma must scale as kappa/a^2); the dimensionless value agrees")


def _buckling_pbar(ctx):
    return Computed(float(_tube(ctx).buckling["pbar"]), "double root of E in (qa)^2")


def _buckling_qa(ctx):
    b = _tube(ctx).buckling
    return Computed(float(b["qa"]), f"q* a = sqrt(1 + sqrt 2): (q* a)^2 = {b['qa_squared']}")


def _fastest(pbar, lsd, what):
    def compute(ctx):
        key = ("fastest", pbar, lsd)
        if key not in ctx:
            from ...problems.tube.linear import fastest_growth
            ctx[key] = fastest_growth(pbar, lsd)
        note = ("supremum at q -> 0+ (E increasing in q for pbar >= 0)" if lsd == math.inf
                else "maximum of lambda mu a^2/kappa over q a (Lambda from the derived Stokes solution)")
        return Computed(ctx[key][what], note)
    return compute


def _fastest_with_tension(pbar, lsd, what):
    def compute(ctx):
        key = ("fastest_tp", pbar, lsd)
        if key not in ctx:
            from ...problems.tube.linear import fastest_growth_with_tension_perturbation
            ctx[key] = fastest_growth_with_tension_perturbation(pbar, lsd)
        return Computed(ctx[key][what], "eq. polygrowth plus the tension perturbation gamma_1 fixed by the tangential "
                                        "force balance (omitted in the review): for l_SD = inf the damping doubles, "
                                        "lambda = -E a^2/(4 mu), as the dissipation 4 mu hdot^2/a^2 requires")
    return compute


def _spontaneous_shift(ctx):
    import sympy as sp

    from .spontaneous import spontaneous_tube
    T = spontaneous_tube()
    shift = sp.expand(T.E_dimensionless - T.E_dimensionless.subs(T.c0, 0))
    coefficient = sp.cancel(shift / (T.c0 * T.a * T.x**2))
    if coefficient.free_symbols:
        raise ArithmeticError(f"the spontaneous curvature does not shift only the q^2 term: {shift}")
    return Computed(coefficient, "E(q) a^4/kappa = x^4 + (pbar + 2 c0 a) x^2 + 1 - pbar from the Guven force of "
                                 "(kappa/2)(2H - c0)^2 on the perturbed tube (outward normal: c0 = -1/a suits the "
                                 "cylinder); the pearling threshold pbar = 1 is unchanged")


_P = "symgeom.problems.tube.linear"
ROWS = (
    Row("tube.p0", "p_0 a^3/kappa", -0.5, _p0, _P),
    Row("tube.pearling_threshold_pbar", "pearling threshold pbar = p a^3/kappa", 1.0, _pearling_pbar, _P),
    Row("tube.pearling_critical_tension", "critical tension gamma a^2/kappa", 1.5, _pearling_tension, _P),
    Row("tube.buckling_threshold_pbar", "buckling threshold pbar", -2 * (1 + math.sqrt(2)), _buckling_pbar, _P),
    Row("tube.buckling_qa", "q* a where buckling first appears", 1 + math.sqrt(2), _buckling_qa, _P,
        differs_note="the review prints q* a = 1 + sqrt 2; the minimum of E is at (q a)^2 = -pbar/2 = 1 + sqrt 2."),
    Row("tube.fastest_qa.p3_lsd1000", "fastest-growing q a, pbar = 3, l_SD/a = 1000", None, _fastest(3, 1000.0, "qa"),
        _P),
    Row("tube.fastest_qa.p3_lsdinf", "fastest-growing q a, pbar = 3, l_SD/a = inf", None,
        _fastest(3, math.inf, "qa"), _P),
    Row("tube.max_rate.p3_lsd1000", "max lambda mu a^2/kappa, pbar = 3, l_SD/a = 1000", None,
        _fastest(3, 1000.0, "rate"), _P),
    Row("tube.max_rate.p3_lsdinf", "max lambda mu a^2/kappa, pbar = 3, l_SD/a = inf", None,
        _fastest(3, math.inf, "rate"), _P),
    Row("tube.tension_perturbation.fastest_qa.p3_lsd1000", "fastest q a with gamma_1, pbar = 3, l_SD/a = 1000", None,
        _fastest_with_tension(3, 1000.0, "qa"), _P),
    Row("tube.tension_perturbation.max_rate.p3_lsd1000", "max lambda mu a^2/kappa with gamma_1, pbar = 3, l_SD/a = 1000",
        None, _fastest_with_tension(3, 1000.0, "rate"), _P),
    Row("tube.tension_perturbation.max_rate.p3_lsdinf", "max lambda mu a^2/kappa with gamma_1, pbar = 3, l_SD/a = inf",
        None, _fastest_with_tension(3, math.inf, "rate"), _P),
    Row("tube.spontaneous.q2_shift", "shift of the q^2 coefficient of E(q) a^4/kappa per c0 a", None, _spontaneous_shift,
        "symgeom.problems.tube.spontaneous"),
)

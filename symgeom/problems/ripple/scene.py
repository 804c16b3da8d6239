"""Scene model ``membrane.ripple``: the relaxation rate of a ripple on a flat membrane.
"""

from __future__ import annotations

import math

import numpy as np

from ...errors import SceneError
from ...scenemodel import Model, ModelOutput, json_values, number_option, option, parameter
from ..flat_membrane.scene import membrane_box, tension_kept

__all__ = ["MODELS", "run_ripple"]


def _q_values(plan):
    """The ripple's wavenumbers (1/m): question.q, else the first question.modes box modes 2 pi k/L."""
    q = option(plan, "q")
    if q is not None:
        q = np.atleast_1d(np.asarray(q, dtype=float))
    else:
        Lb = membrane_box(plan)
        modes = number_option(plan, "modes", 8, int)
        q = 2 * np.pi * np.arange(1, modes + 1) / Lb
    if q.size == 0 or np.any(~(q > 0)) or not np.all(np.isfinite(q)):
        raise SceneError(f"question.q: wavenumbers must be positive and finite, got {q}")
    return q


def _check_ripple(plan):
    _q_values(plan)
    if "q" in plan.scene.options and "modes" in plan.scene.options:
        return ("question.modes: not used -- question.q lists the wavenumbers (modes counts box modes "
                "2 pi k/L only when q is not given)",)
    return ()


def run_ripple(plan, ctx) -> ModelOutput:
    """Relaxation rate of a ripple h ~ e^{iqx} on a flat membrane (Sec. IV D, eq. ftot).

    The rate -(kappa q^3 + gamma q)/(4 eta) is the one derived by
    :class:`symgeom.problems.ripple.linear.RippleDerivation` (lambdified, SI throughout; gamma = 0 when the plan
    drops the tension); with the spontaneous curvature kept, the one derived from the energy
    (kappa/2)(2H - c0)^2 + gamma by :mod:`symgeom.problems.ripple.derivation`.  Returns rates and relaxation times per q, and the crossover q_c = sqrt(gamma/kappa).

    Parameters
    ----------
    plan : symgeom.scenes.plan.Plan
        The plan of a ripple scene.
    ctx : symgeom.scenemodel.RunContext

    Returns
    -------
    symgeom.scenemodel.ModelOutput
    """
    import sympy as sp

    from ...problems.ripple.linear import RippleDerivation
    tension = tension_kept(plan)
    spontaneous = bool(plan.options.get("spontaneous", False))
    kappa, eta = parameter(plan, "kappa"), parameter(plan, "eta")
    gamma = parameter(plan, "gamma", 0.0) if tension else 0.0
    c0 = parameter(plan, "c0", 0.0) if spontaneous else 0.0
    if spontaneous:
        from .derivation import spontaneous_ripple
        derived = spontaneous_ripple()
        R, rate_expr = derived.ripple, derived.rate
        f = sp.lambdify((R.q, R.kappa, R.gamma, R.eta, derived.c0), rate_expr, "numpy")
    else:
        R = RippleDerivation()
        rate_expr = R.rate
        f = sp.lambdify((R.q, R.kappa, R.gamma, R.eta), rate_expr, "numpy")
    q = _q_values(plan)
    values = (q, kappa, gamma, eta, c0) if spontaneous else (q, kappa, gamma, eta)
    rate = np.asarray(f(*values), dtype=float) * np.ones_like(q)
    effective = gamma + kappa * c0**2 / 2
    summary = json_values(rate_formula=str(rate_expr), q=[float(x) for x in q], rates=[float(x) for x in rate],
                  relaxation_times=[float(-1 / x) for x in rate], slowest_rate=float(rate.max()),
                  tension=tension, gamma=gamma, spontaneous=spontaneous, c0=c0, effective_tension=effective,
                  q_crossover=math.sqrt(effective / kappa) if effective > 0 else "inf",
                  note="hdot/h = -(kappa q^3 + (gamma + kappa c0^2/2) q)/(4 eta) (Sec. IV D; c0 through the "
                       "derived force of (kappa/2)(2H - c0)^2); relaxation time -1/rate")
    arrays = {"q": q, "rate": rate}

    def fig(plt):
        fg, ax = plt.subplots(figsize=(5, 3.5))
        ax.loglog(q, -rate, "-o", ms=3)
        ax.set_xlabel("q (1/m)")
        ax.set_ylabel("relaxation rate (1/s)")
        fg.tight_layout()
        return "rate", fg
    return ModelOutput(summary, arrays, (fig,))


MODELS = (
    Model("membrane.ripple", ("kappa", "eta"), ("gamma", "L", "c0"), run_ripple,
          "relaxation rate of a ripple on a flat membrane", options=("q", "modes"), diagram_metric=(("slowest_rate", "1/s"),), 
          plan_requires=("kappa", "eta"), boundaries=(("periodic",),),
          check=_check_ripple),
)

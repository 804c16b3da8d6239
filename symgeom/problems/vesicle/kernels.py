"""The vesicle kernel: mode stiffness, equipartition spectrum and relaxation rate of a quasi-spherical
vesicle, shipped as ``symgeom.generated.vesicle``."""

from __future__ import annotations

from functools import lru_cache

import sympy as sp

from ...codegen.spec import FunctionSpec, Input, ModuleSpec, Output
from ...errors import SpecError

__all__ = ["vesicle_spec"]


@lru_cache(maxsize=None)
def _vesicle() -> ModuleSpec:
    from .sphere_modes import sphere_modes
    from .stokes import sphere_stokes
    M, S = sphere_modes(), sphere_stokes()
    l = sp.Symbol("l", positive=True)
    sb = sp.Symbol("sigma_bar", real=True)
    lam = sp.Symbol("eta_ratio", positive=True)
    k_l = sp.factor(M.mode_stiffness.xreplace({M.ell: l, M.sigma_bar: sb, M.R: 1}))
    if k_l.free_symbols - {l, sb}:
        raise SpecError(f"vesicle: the mode stiffness depends on {k_l.free_symbols}")
    rate = sp.factor(S.relaxation_rate.xreplace({S.l: l, S.sigma_bar: sb, S.lam: lam}))
    if rate.free_symbols - {l, sb, lam}:
        raise SpecError(f"vesicle: the relaxation rate depends on {rate.free_symbols}")
    Z = sp.factor(S.dissipation_factor.xreplace({S.l: l, S.sigma_bar: sb, S.lam: lam}))
    ins = (Input("l", l, "field", "1", "spherical-harmonic degree (>= 2 for a shape mode)"),
           Input("sigma_bar", sb, "parameter", "1", "reduced tension sigma R^2/kappa"))
    stiff = FunctionSpec(
        "mode_stiffness", ins,
        (Output("k_l", k_l, "1", "k_l/kappa: F_2 = (kappa/2) sum_lm k_l |u_lm|^2"),
         Output("variance", 1 / k_l, "1", "<|u_lm|^2> kappa/(k_B T) (equipartition)")),
        kind="pointwise", summary="Mode stiffness and equipartition spectrum of the sphere r = R(1 + u) n, derived "
        "by symgeom.problems.vesicle.sphere_modes (energy to second order with the area and volume multipliers).",
        equation="(beyond the review: Sec. IV E's closed vesicle)")
    relax = FunctionSpec(
        "relaxation_rate", (*ins, Input("eta_ratio", lam, "parameter", "1", "eta_in / eta_out")),
        (Output("omega", rate, "1", "omega eta_out R^3/kappa (amplitude ~ exp(-omega t))"),
         Output("dissipation", Z, "1", "Z_l = k_l/(omega eta_out R^3/kappa)")),
        kind="pointwise", summary="Relaxation rate of the shape mode l of a quasi-spherical vesicle: Lamb's "
        "solution inside and outside, incompressible membrane, no slip, derived by "
        "symgeom.problems.vesicle.stokes.", equation="(beyond the review)")
    return ModuleSpec("vesicle", "Quasi-spherical vesicle: mode stiffness, equipartition spectrum and relaxation "
                      "rate (generated from symgeom's sphere linearization and Stokes solution).", (stiff, relax),
                      section="beyond the review (closed vesicles)", fast=False,
                      description="mode_stiffness(l, sigma_bar) and relaxation_rate(l, sigma_bar, eta_ratio), "
                                  "vectorized in l.")


def vesicle_spec() -> ModuleSpec:
    """ModuleSpec of the vesicle kernel (derived on first call, ~10 s).

    Returns
    -------
    symgeom.codegen.spec.ModuleSpec
    """
    return _vesicle()

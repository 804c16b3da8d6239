"""The generated local slender-body kernel ``filament_sbt`` (built from :mod:`.derivation`).

Three functions: the local SBT velocity of a force density, the RFT drag coefficients SBT reduces
to when its nonlocal part is dropped, and the rotational drag of a section.  The nonlocal
integral is not a pointwise kernel; it is the quadrature of :mod:`.quadrature`.
"""

from __future__ import annotations

from functools import lru_cache

import sympy as sp

from ...codegen.spec import FunctionSpec, Input, ModuleSpec, Output

__all__ = ["sbt_spec", "SBT_NOTE"]

SBT_NOTE = ("Derived by symgeom.problems.sbt_filament.derivation.local_operator() from the line "
            "integrals of Stokeslets and doublets over a slender cylinder (Keller & Rubinow 1976, Johnson "
            "1980); f is the force per length the filament exerts on the fluid, t the unit tangent, "
            "log_term = ln(4 s (L - s)/rho(s)^2) (2 ln(L/a) for the spheroidal radius profile).")


@lru_cache(maxsize=None)
def sbt_spec() -> ModuleSpec:
    """``generated/filament_sbt.py``: the local part of slender-body theory.

    Returns
    -------
    symgeom.codegen.spec.ModuleSpec
    """
    from ...mechanics.rod_motion import centerline_jets
    from .derivation import LOG_TERM, MU, local_operator
    op = local_operator()
    tangent = centerline_jets(order=1)[1]
    f = sp.Matrix(sp.symbols("f_x f_y f_z", real=True))
    tf = tangent.dot(f)
    v = (op.perpendicular * (f - tangent * tf) + op.parallel * tangent * tf) / (8 * sp.pi * MU)
    ins_t = tuple(Input(j.name, j, "jet", "1", f"d{c}/ds, unit tangent component") for j, c in zip(tangent, "xyz"))
    ins_f = tuple(Input(s.name, s, "field", "force/length", f"force per length on the fluid, {c} component")
                  for s, c in zip(f, "xyz"))
    log_in = Input("log_term", LOG_TERM, "parameter", "1", "ln(4 s (L - s)/rho^2)")
    mu_in = Input("mu", MU, "parameter", "force*time/length^2", "viscosity mu")
    rho_in = Input("rho", op.radius, "parameter", "length", "local radius rho")
    funcs = (
        FunctionSpec("local_velocity", ins_t + ins_f + (log_in, mu_in),
                     tuple(Output(f"v_{c}", v[k], "length/time", f"local SBT velocity, {c} component")
                           for k, c in enumerate("xyz")),
                     kind="rhs", summary="Local slender-body velocity [(log_term + 1)(I - tt) + (2 log_term - 2) tt] "
                     "f/(8 pi mu).", equation="Keller-Rubinow/Johnson local operator", notes=SBT_NOTE,
                     tuple_name="LocalVelocity"),
        FunctionSpec("drag_coefficients", (log_in, mu_in),
                     (Output("zeta_perp", 8 * sp.pi * MU / op.perpendicular, "force*time/length^2",
                             "perpendicular drag per length of the local theory"),
                      Output("zeta_par", 8 * sp.pi * MU / op.parallel, "force*time/length^2",
                             "parallel drag per length of the local theory")),
                     kind="pointwise", summary="The RFT drag coefficients of SBT without its nonlocal part.",
                     equation="zperpasymp, zparasymp", notes=SBT_NOTE, tuple_name="DragCoefficients"),
        FunctionSpec("rotational_drag", (rho_in, mu_in),
                     (Output("zeta_r", op.rotational_drag, "force*time", "rotational drag per length"),),
                     kind="pointwise", summary="Rotational drag per length 4 pi mu rho^2 of a line of rotlets.",
                     equation="sbhm", notes=SBT_NOTE),
    )
    return ModuleSpec("filament_sbt", "Local slender-body theory of a filament (generated from symgeom's Stokeslet "
                      "line integrals).", funcs, section="Sec. III D (slender-body theory)",
                      description="The local operator of slender-body theory and its RFT limit. " + SBT_NOTE)

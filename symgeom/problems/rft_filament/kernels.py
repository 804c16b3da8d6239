"""The RFT filament kernels: the Kirchhoff rod (shipped, ``filament_rft``) and the bend-only rod.

``filament_spec(twist=True)`` is the code-generation catalogue's spec of
:func:`symgeom.mechanics.rod_motion.rft_equations` for the energy A/2 (Omega_1^2 + Omega_2^2) +
C/2 Omega_3^2 (eq. st_rodE); ``twist=False`` derives the same equations for the bend-only energy
A/2 (Omega_1^2 + Omega_2^2): no C Omega_3 r' x r'' term in the force (eq. F), so the kernel has
neither the twist modulus nor Omega_3 among its inputs (module ``filament_rft_bend``, generated
into the user cache when a scene drops twist).
"""

from __future__ import annotations

from functools import lru_cache

from ...codegen.cache import Recipe
from ...codegen.spec import FunctionSpec, Input, ModuleSpec, Output
from ...errors import SpecError
from ...parsing import to_sympy

__all__ = ["filament_spec", "filament_recipe", "filament_rft", "FILAMENT_NOTE"]


_FILAMENT_UNITS = {"A": "energy*length", "C": "energy*length", "zeta_perp": "force*time/length^2",
                   "zeta_par": "force*time/length^2", "zeta_r": "force*time"}
_FILAMENT_DESCR = {"A": "bending modulus A", "C": "twist modulus C",
                   "zeta_perp": "perpendicular drag coefficient per length zeta_perp",
                   "zeta_par": "parallel drag coefficient per length zeta_par",
                   "zeta_r": "rotational drag coefficient per length zeta_r"}
FILAMENT_NOTE = ("Inputs are the jets of a unit-speed centerline r(s) = (x, y, z)(s) (x_s = dx/ds, ...), "
                 "of the twist density Omega3(s) and of the tension Lambda(s); |r'| = 1 was used to "
                 "simplify, so evaluate only on unit-speed data. Derived by "
                 "symgeom.mechanics.rod_motion.rft_equations() for the Kirchhoff energy.")


def _filament_jet_input(j):
    k = j.order
    if j.function == "Lambda":
        units = {0: "force", 1: "force/length", 2: "force/length^2"}[k]
    elif j.function == "Omega3":
        units = f"length^-{k + 1}"
    else:
        units = "1" if k == 1 else f"length^-{k - 1}"
    what = j.function if k == 0 else f"d^{k} {j.function} / ds^{k}"
    return Input(j.name, j, "jet" if j.function in "xyz" else "field", units, what)


@lru_cache(maxsize=None)
def filament_rft(energy=None, name: str = "filament_rft", title: str = "") -> ModuleSpec:
    """``generated/filament_rft.py``: right-hand-side pieces of the RFT filament equations (Sec. III E).

    Parameters
    ----------
    energy : symgeom.mechanics.rod.RodEnergy, optional
        The rod's energy density; default the Kirchhoff energy of ``rft_equations()``.  With another
        energy (e.g. bend only, when a scene plan drops twist) the module is named ``name`` and the
        spin rate is left out when it vanishes identically.
    name, title : str
        Module name and one-line title for a non-default energy.
    """
    from ...mechanics.rod_motion import rft_equations
    eq = rft_equations() if energy is None else rft_equations(energy)
    note = FILAMENT_NOTE if energy is None else FILAMENT_NOTE.replace(
        "for the Kirchhoff energy", f"for the energy {energy.name!r}, density {energy.density}")
    order = {s: k for k, s in enumerate(eq.inputs)}
    params = {p.name: Input(p.name, p, "parameter", _FILAMENT_UNITS.get(p.name, ""),
                            _FILAMENT_DESCR.get(p.name, p.name)) for p in eq.parameters}
    porder = [p.name for p in eq.parameters]

    def fn(fname, outs, kind, summary, equation, tuple_name=""):
        free = set()
        for o in outs:
            free |= o.expr.free_symbols
        unknown_ = free - set(order) - set(eq.parameters)
        if unknown_:
            raise SpecError(f"{name}.{fname}: rft_equations() returned unexpected symbols "
                            f"{', '.join(sorted(s.name for s in unknown_))}")
        ins = [_filament_jet_input(j) for j in sorted(free & set(order), key=order.get)]
        ins += [params[n] for n in porder if params[n].symbol in free]
        return FunctionSpec(fname, tuple(ins), tuple(outs), kind=kind, summary=summary, equation=equation,
                            notes=note, tuple_name=tuple_name)

    f = [Output(f"f_{c}", eq.elastic_force[k], "force/length", f"elastic force per length f = F', {c} component")
         for k, c in enumerate("xyz")]
    v = [Output(f"v_{c}", eq.velocity[k], "length/time", f"centerline velocity d_t r, {c} component")
         for k, c in enumerate("xyz")]
    T = eq.tension_ode
    tens = [Output("a2", T.a2, "1", "coefficient of Lambda''"),
            Output("a1", T.a1, "length^-1", "coefficient of Lambda'"),
            Output("a0", T.a0, "length^-2", "coefficient of Lambda"),
            Output("rhs", T.rhs, "force/length^2", "right-hand side")]
    spin = Output("omega3", eq.spin_rate, "1/time", "spin rate omega_3 = G'(Omega_3)'/zeta_r")
    twist = Output("Omega3_t", eq.twist_rate, "1/(length*time)", "twist rate d_t Omega_3")
    funcs = (
        fn("elastic_force", f, "rhs", "Elastic force per length f = F' with F = -A r''' + C Omega3 r' x r'' "
           "+ Lambda r'.", "F", "ElasticForce"),
        fn("velocity", v, "rhs", "Centerline velocity d_t r = f_par/zeta_par + f_perp/zeta_perp.", "reqn",
           "Velocity"),
        fn("tension_coefficients", tens, "linear_operator",
           "Coefficients of the tension equation a2 Lambda'' + a1 Lambda' + a0 Lambda = rhs.", "LambdaEqn",
           "TensionCoefficients"),
        *([fn("spin_rate", [spin], "rhs", "Spin rate omega_3 = C Omega3'/zeta_r.", "tanmbal")]
          if to_sympy(eq.spin_rate) != 0 else []),
        fn("twist_rate", [twist], "rhs", "Twist rate d_t Omega_3 = omega_3' + r' x r'' . (d_t r)'.", "twisteqn"),
        fn("rft_rhs", v + [twist] + tens[1:], "rhs",
           "Velocity, twist rate and tension-equation coefficients at once (one common-subexpression "
           "elimination).", "reqn, twisteqn, LambdaEqn", "RFTRightHandSide"),
    )
    if energy is not None:
        return ModuleSpec(name, title or f"Resistive-force-theory filament equations for the energy {energy.name!r}.",
                          funcs, section="Sec. III E, eqs. (F), (reqn), (LambdaEqn), (twisteqn)",
                          description="Right-hand-side pieces of the equations of motion of an inextensible rod "
                                      "under resistive force theory. " + note)
    return ModuleSpec("filament_rft", "Resistive-force-theory filament equations (generated from symgeom's "
                      "rod mechanics).", funcs,
                      section="Sec. III E, eqs. (F), (reqn), (LambdaEqn), (tanmbal), (twisteqn)",
                      description="Right-hand-side pieces of the equations of motion of an inextensible, "
                                  "twistable Kirchhoff rod under resistive force theory. " + FILAMENT_NOTE)




@lru_cache(maxsize=None)
def filament_spec(twist: bool = True):
    """ModuleSpec of the RFT filament equations, with (Kirchhoff) or without the twist terms.

    Parameters
    ----------
    twist : bool

    Returns
    -------
    symgeom.codegen.spec.ModuleSpec
    """
    if twist:
        return filament_rft()
    import sympy as sp

    from ...mechanics.rod import OMEGA, RodEnergy
    A = sp.Symbol("A", positive=True)
    energy = RodEnergy(A / 2 * (OMEGA[0] ** 2 + OMEGA[1] ** 2), (A,), "bend-only")
    return filament_rft(energy, "filament_rft_bend", "Resistive-force-theory equations of a bend-only filament "
                        "(twist dropped by the scene plan).")


def filament_recipe(twist: bool = True) -> Recipe:
    """The RFT filament kernel for the kernel cache, with (Kirchhoff) or without the twist terms.

    Parameters
    ----------
    twist : bool

    Returns
    -------
    symgeom.codegen.cache.Recipe
    """
    return Recipe("filament_rft", (("twist", bool(twist)),), filament_spec)

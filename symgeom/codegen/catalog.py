"""The catalogue of generated modules: one :class:`Entry` per file of ``generated/``.

Adding a module is one entry: a name and a function building its
:class:`~symgeom.codegen.spec.ModuleSpec` from the symbolic results (lazily: nothing is derived
at import time; builders are memoised, the specs being immutable).  The builders here derive their expressions from the geometry on a chart:

* ``membrane_monge``: Monge patch z = h(x, y) (:func:`symgeom.geometry.charts.monge`);
* ``membrane_axisymmetric``: surface of revolution rho(z) (:func:`symgeom.geometry.charts.revolution`),
  with the azimuth phi eliminated exactly (sin^2 phi = 1 - cos^2 phi; the builder raises if phi
  survives).

Each gives n . f_bend = -2 kappa (nabla^2 H + 2 H^3 - 2 H K) (eq. fmembrane), the normal tension
force 2 gamma H (eq. fsoap, uniform gamma), H, K, sqrt(g) and all five at once.

* ``filament_rft``: the resistive-force-theory filament equations of
  :func:`symgeom.mechanics.rod_motion.rft_equations` (Kirchhoff rod): elastic force density,
  velocity, tension-equation coefficients, spin and twist rates.

Examples
--------
>>> [e.name for e in entries()]
['membrane_monge', 'membrane_axisymmetric', 'filament_rft', 'tube']
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import lru_cache
from typing import Callable

import sympy as sp

from ..errors import SpecError
from .branched import BranchedFunction, Call, Piece, Series
from .spec import FunctionSpec, Input, ModuleSpec, Output, jet_inputs
from ..parsing import to_sympy

__all__ = ["Entry", "entries", "get", "membrane_monge", "membrane_axisymmetric", "filament_rft", "tube",
           "membrane_expressions",
           "azimuth_free", "MEMBRANE_SIGN_NOTE"]


@dataclass(frozen=True)
class Entry:
    """A catalogue entry: the module's file stem and the function building its spec."""

    name: str
    build: Callable[[], ModuleSpec]


# ---------------------------------------------------------------------------------------------
# helpers

def azimuth_free(expr, phi):
    """``expr`` with sin(phi), cos(phi) eliminated through sin^2 + cos^2 = 1 (exact).

    Raises
    ------
    SpecError
        If the result still depends on phi (the quantity is not axisymmetric).
    """
    expr = to_sympy(expr)
    if not expr.has(phi):
        return expr
    s, c = sp.Dummy("s"), sp.Dummy("c")
    e = sp.expand(expr.xreplace({sp.sin(phi): s, sp.cos(phi): c}))
    if e.has(phi):
        raise SpecError(f"azimuth_free: {phi} appears outside sin/cos in {expr}")
    p = sp.Poly(e, s)
    out = sp.S.Zero
    for (k,), coef in p.terms():
        out += coef * (1 - c**2) ** (k // 2) * s ** (k % 2)
    out = sp.expand(out)
    if out.has(s) or out.has(c):
        raise SpecError(f"azimuth_free: the expression depends on {phi}; it is not axisymmetric")
    return out


MEMBRANE_SIGN_NOTE = (
    "n is the chart's unit normal t_1 x t_2/|t_1 x t_2| and H = K^a_a/2 (docs/conventions.md), so a "
    "cylinder of radius a with the outward normal has H = -1/(2a), K = 0 and n . f_bend = kappa/(2 a^3), "
    "a sphere has n . f_bend = 0, and for small slopes n . f_bend -> -kappa nabla^4 h.")


def membrane_expressions(S, reduce=lambda e: e) -> dict:
    """H, K, sqrt(g), nabla^2 H, n . f_bend and n . f_film on chart ``S`` (symbols kappa, gamma).

    ``reduce`` is applied to H, K, sqrt(g) and the inverse metric before the Laplace-Beltrami
    operator nabla^2 f = (1/sqrt g) d_a (sqrt g g^{ab} d_b f) is taken (for the azimuth).
    """
    kappa = sp.Symbol("kappa", positive=True)
    gamma = sp.Symbol("gamma", real=True)
    H = reduce(S.mean_curvature)
    K = reduce(S.gaussian_curvature)
    sg = reduce(S.sqrt_g)
    isg = reduce(S.inv_sqrt_g)
    gi = S.inverse_metric.applyfunc(reduce)
    flux = [sg * sum(gi[a, b] * S.d(H, b) for b in range(2)) for a in range(2)]
    lap = (S.d(flux[0], 0) + S.d(flux[1], 1)) * isg
    lap = reduce(lap) if lap.has(*S.coords) else lap
    fb = -2 * kappa * (lap + 2 * H * (H**2 - K))
    ft = 2 * gamma * H
    return {"H": H, "K": K, "sqrt_g": sg, "laplace_H": lap, "bending": fb, "tension": ft,
            "kappa": kappa, "gamma": gamma}


def _membrane_module(name: str, S, reduce, *, chart_text: str, sqrt_g_units: str, jet_units: int) -> ModuleSpec:
    ex = membrane_expressions(S, reduce)
    kappa = Input("kappa", ex["kappa"], "parameter", "energy", "bending rigidity kappa")
    gamma = Input("gamma", ex["gamma"], "parameter", "energy/length^2", "tension gamma (uniform)")
    force_units = "energy/length^3"
    outs = {
        "bending_force_normal": Output("bending_force_normal", ex["bending"], force_units,
                                       "normal bending force per area n . f_bend"),
        "tension_force_normal": Output("tension_force_normal", ex["tension"], force_units,
                                       "normal tension force per area n . f_film = 2 gamma H"),
        "mean_curvature": Output("mean_curvature", ex["H"], "length^-1", "mean curvature H = K^a_a/2"),
        "gaussian_curvature": Output("gaussian_curvature", ex["K"], "length^-2",
                                     "Gaussian curvature K = det K^a_b"),
        "sqrt_g": Output("sqrt_g", ex["sqrt_g"], sqrt_g_units, "metric factor sqrt(g) = dS/(dxi^1 dxi^2)"),
    }

    def fn(fname, out_names, params, summary, equation, notes="", kind="pointwise"):
        os_ = [outs[n] for n in out_names]
        ins = list(jet_inputs([o.expr for o in os_], jet_units)) + list(params)
        return FunctionSpec(fname, tuple(ins), tuple(os_), kind=kind, summary=summary, equation=equation,
                            notes=notes, tuple_name="MembraneForces" if len(os_) > 1 else "")

    funcs = (
        fn("bending_force_normal", ["bending_force_normal"], [kappa],
           f"Normal bending force per area n . f_bend = -2 kappa (nabla^2 H + 2 H^3 - 2 H K) on {chart_text}, "
           "exact and nonlinear.", "fmembrane", MEMBRANE_SIGN_NOTE),
        fn("tension_force_normal", ["tension_force_normal"], [gamma],
           f"Normal tension force per area n . f_film = 2 gamma H on {chart_text} (uniform gamma).", "fsoap",
           "The tangential part (d_a gamma) g^{ab} t_b vanishes for uniform gamma."),
        fn("mean_curvature", ["mean_curvature"], [], f"Mean curvature H = K^a_a/2 on {chart_text}.",
           "Kab", "H is defined in the text after eq. (extremevalues); " + MEMBRANE_SIGN_NOTE.split(",")[0] + "."),
        fn("gaussian_curvature", ["gaussian_curvature"], [], f"Gaussian curvature K = det K^a_b on {chart_text}.",
           "Kab", "K is defined in the text after eq. (extremevalues)."),
        fn("sqrt_g", ["sqrt_g"], [], f"Metric factor sqrt(g), dS = sqrt(g) dxi^1 dxi^2, on {chart_text}.", "fff"),
        fn("membrane_forces", list(outs), [kappa, gamma],
           f"All of n . f_bend, n . f_film, H, K and sqrt(g) on {chart_text}, with one common-subexpression "
           "elimination.", "fmembrane, fsoap", MEMBRANE_SIGN_NOTE),
    )
    return ModuleSpec(name, f"Membrane forces and curvatures on {chart_text} (generated from symgeom's geometry).",
                      funcs, section="Sec. IV A-B, eqs. (fmembrane), (fsoap)",
                      description=(f"Exact nonlinear expressions on {chart_text}, derived from "
                                   "symgeom.geometry (Surface.mean_curvature, gaussian_curvature, "
                                   "laplace_beltrami) and printed after common-subexpression "
                                   "elimination. " + MEMBRANE_SIGN_NOTE))


@lru_cache(maxsize=None)
def membrane_monge() -> ModuleSpec:
    """``generated/membrane_monge.py``: the Monge patch r = (x, y, h(x, y))."""
    from ..geometry import charts
    return _membrane_module("membrane_monge", charts.monge(), lambda e: e,
                            chart_text="a Monge patch z = h(x, y)", sqrt_g_units="1", jet_units=1)


@lru_cache(maxsize=None)
def membrane_axisymmetric() -> ModuleSpec:
    """``generated/membrane_axisymmetric.py``: the surface of revolution r = (rho(z) cos phi, rho(z) sin phi, z)."""
    from ..geometry import charts
    S = charts.revolution()
    phi = S.coords[0]

    def reduce(e):
        if isinstance(e, sp.MatrixBase):
            return e.applyfunc(reduce)
        return azimuth_free(e, phi)
    return _membrane_module("membrane_axisymmetric", S, reduce,
                            chart_text="a surface of revolution r = (rho(z) cos phi, rho(z) sin phi, z)",
                            sqrt_g_units="length", jet_units=1)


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
    from ..mechanics.rod_motion import rft_equations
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


def _tube_parts():
    """N_I, N_K, Den of Lambda/a = N_I N_K / Den from the derived Stokes solution, in exponentially
    scaled Bessel functions i_n = e^{-x} I_n(x), k_n = e^{x} K_n(x) (every exponential cancels)."""
    from ..problems.tube.stokes import TubeStokes
    x = sp.Symbol("x", positive=True)
    La = TubeStokes().dynamical_factor
    xs = [s_ for s_ in La.free_symbols if s_.name == "x"]
    if len(xs) != 1:
        raise SpecError(f"tube: the dynamical factor must depend on x only, got {La.free_symbols}")
    La = La.xreplace({xs[0]: x})
    i0, i1, k0, k1 = sp.symbols("i0 i1 k0 k1", positive=True)
    sc = {sp.besseli(0, x): i0 * sp.exp(x), sp.besseli(1, x): i1 * sp.exp(x),
          sp.besselk(0, x): k0 * sp.exp(-x), sp.besselk(1, x): k1 * sp.exp(-x)}
    num, den = sp.fraction(La)
    NI = [f for f in sp.Mul.make_args(num) if f.has(sp.besseli) and not f.has(sp.besselk)]
    NK = [f for f in sp.Mul.make_args(num) if f.has(sp.besselk) and not f.has(sp.besseli)]
    rest = [f for f in sp.Mul.make_args(num) if f not in NI + NK]
    if len(NI) != 1 or len(NK) != 1 or sp.Mul(*rest) != 1:
        raise SpecError("tube: unexpected structure of the derived dynamical factor")
    # the small-x branch sums N_I = x (I_0^2 - I_1^2) - 2 I_0 I_1 from its series: check it is this factor
    I0_, I1_ = sp.besseli(0, x), sp.besseli(1, x)
    if sp.expand(NI[0] - (x * (I0_**2 - I1_**2) - 2 * I0_ * I1_)) != 0:
        raise SpecError("tube: the derived N_I is not the factor whose series the small-x branch sums")
    parts = {"N_I": NI[0], "N_K": NK[0], "Den": den}
    scale = {"N_I": sp.exp(-2 * x), "N_K": sp.exp(2 * x), "Den": sp.S.One}
    out = {}
    for k, e in parts.items():
        e2 = sp.powsimp(sp.expand(e.xreplace(sc) * scale[k]))
        if e2.has(sp.exp):
            raise SpecError(f"tube: exponentials do not cancel in {k}")
        out[k] = e2
    return x, (i0, i1, k0, k1), out, La


@lru_cache(maxsize=None)
def tube() -> ModuleSpec:
    """``generated/tube.py``: the tube's dynamical factor Lambda/a and growth rate (Sec. IV E), their
    numerically robust evaluation as branched functions (series, scaled Bessel functions, asymptotics)."""
    from ..problems.tube import evaluation as numerics
    from ..problems.tube.linear import TubeLinearization
    x, (i0, i1, k0, k1), P, La = _tube_parts()
    xin = Input("x", x, "field", "1", "x = q a")
    bess = [Input(n, s_, "field", "1", d) for n, s_, d in (
        ("i0", i0, "exp(-x) I_0(x)"), ("i1", i1, "exp(-x) I_1(x)"),
        ("k0", k0, "exp(x) K_0(x)"), ("k1", k1, "exp(x) K_1(x)"))]
    parts = FunctionSpec(
        "dynamical_factor_parts", (xin, *bess),
        tuple(Output(k, P[k], "1", d) for k, d in (
            ("N_I", "exp(-2x) x (I_0^2 - I_1^2) - 2 I_0 I_1 (scaled numerator factor)"),
            ("N_K", "exp(2x) [x (K_0^2 - K_1^2) + 2 K_0 K_1] (scaled numerator factor)"),
            ("Den", "the denominator (no exponential)"))),
        kind="pointwise", summary="Scaled factors of Lambda/a = N_I N_K / Den (derived axisymmetric Stokes "
        "flow inside and outside the tube, no slip at rho = a).", equation="(unlabelled, after gispk)",
        tuple_name="DynamicalFactorParts")
    T = TubeLinearization()
    g = T.growth_rate
    syms = {s_.name: s_ for s_ in g.free_symbols}
    inv_l = sp.Symbol("inv_l", nonnegative=True)
    gx = sp.Symbol("x", positive=True)
    g = sp.cancel(g.xreplace({syms["l"]: 1 / inv_l, syms["x"]: gx}))
    growth = FunctionSpec(
        "growth_rate_kernel",
        (Input("x", gx, "field", "1", "x = q a"), Input("pbar", syms["pbar"], "parameter", "1", "p a^3/kappa"),
         Input("Lambda_a", syms["Lambda_a"], "field", "1", "dynamical factor Lambda/a"),
         Input("inv_l", inv_l, "parameter", "1", "a / l_SD (0 for l_SD = inf)")),
        (Output("growth_rate", g, "1", "lambda mu a^2/kappa"),),
        kind="pointwise", summary="Growth rate lambda mu a^2/kappa from E(q) and the dynamical factor, as derived "
        "by symgeom.problems.tube.linear.", equation="polygrowth")
    # the robust evaluation as branched functions: N_I from its exact series for qa <= 2, scaled
    # Bessel functions (every exponential cancels) below 30, the asymptotic series from 30 on
    qa, pbar, lsd = sp.symbols("qa pbar lsd_over_a", real=True)
    ive, kve = Call("ive", "scipy.special.ive"), Call("kve", "scipy.special.kve")
    scaled = {x: qa, i0: ive(0, qa), i1: ive(1, qa), k0: kve(0, qa), k1: kve(1, qa)}
    NI, NK, Den = (P[k].xreplace(scaled) for k in ("N_I", "N_K", "Den"))
    ni = Series("ni_series", numerics._ni_series(), "N_I = x sum_k NI_SERIES[k] y^k, y = x^2/4 (small-x piece; "
                "removes the cancellation in N_I); exact coefficients from symgeom.problems.tube.evaluation")
    asym = Series("asym_series", numerics._asym_series(), "Lambda/a = R(1/x)/(4x), R(t) = sum_k ASYM_SERIES[k] t^k "
                  "(large-x piece; Hankel expansions combined exactly by symgeom.problems.tube.evaluation)")
    factor = BranchedFunction(
        "dynamical_factor", (Input("qa", qa, "field", "1", "x = q a"),), (
            Piece(qa <= numerics.SMALL_X, qa * ni(qa**2 / 4) * sp.exp(-2 * qa) * NK / Den,
                  "N_I from its exact power series, N_K and Den from scaled Bessel functions"),
            Piece(qa < numerics.LARGE_X, NI * NK / Den, "N_I N_K / Den in scaled Bessel functions ive, kve"),
            Piece(True, asym(1 / qa) / (4 * qa), "the asymptotic series R(1/x)/(4x)")),
        requires=((qa > 0, "qa must be positive"),), series=(ni, asym), calls=(ive, kve),
        units="1", description="Lambda/a", reference=La.xreplace({x: qa}),
        summary="Lambda/a of the tube as a function of x = q a > 0, accurate to ~1e-14.",
        equation="(unlabelled, after gispk)",
        notes="The naive Bessel formula overflows for qa > ~700 and cancels for small qa.")
    La_s, inv_s = sp.Symbol("Lambda_a"), sp.Symbol("inv_l")
    call = Call("dynamical_factor", "dynamical_factor")
    rate = BranchedFunction(
        "growth_rate", (Input("qa", qa, "field", "1", "x = q a"), Input("pbar", pbar, "parameter", "1", "p a^3/kappa"),
                        Input("lsd_over_a", lsd, "parameter", "1", "l_SD / a (numpy.inf allowed)")),
        (Piece(True, g.xreplace({gx: qa, syms["pbar"]: pbar, syms["Lambda_a"]: La_s, inv_l: inv_s}),
               "the growth-rate kernel"),),
        requires=((lsd > 0, "lsd_over_a must be positive (numpy.inf allowed)"),),
        bindings=((La_s, call(qa)), (inv_s, 1 / lsd)), calls=(call,), units="1", description="lambda mu a^2/kappa",
        reference=g.xreplace({gx: qa, syms["pbar"]: pbar, syms["Lambda_a"]: La.xreplace({x: qa}), inv_l: 1 / lsd}),
        summary="Growth rate lambda mu a^2/kappa of the tube, with lsd_over_a = numpy.inf allowed.",
        equation="polygrowth")
    return ModuleSpec("tube", "Pearling and buckling of a tubular polymersome: dynamical factor and growth rate "
                      "(generated from symgeom's Stokes solution and linearization).", (parts, growth, factor, rate),
                      section="Sec. IV E, eq. (polygrowth)", fast=False,
                      description="dynamical_factor(qa) = Lambda/a and growth_rate(qa, pbar, lsd_over_a) = "
                                  "lambda mu a^2/kappa, vectorized, with lsd_over_a = numpy.inf allowed. The "
                                  "naive Bessel formula overflows for qa > ~700 and cancels for small qa: the "
                                  "evaluation uses scaled Bessel functions, the exact power series of N_I for "
                                  "qa <= 2 and the asymptotic series for qa >= 30.")


_ENTRIES = (
    Entry("membrane_monge", membrane_monge),
    Entry("membrane_axisymmetric", membrane_axisymmetric),
    Entry("filament_rft", filament_rft),
    Entry("tube", tube),
)


def entries() -> tuple:
    """The catalogue, in generation order."""
    return _ENTRIES


def get(name: str) -> Entry:
    """The catalogue entry called ``name``."""
    for e in _ENTRIES:
        if e.name == name:
            return e
    raise SpecError(f"unknown catalogue module {name!r}; known: {', '.join(e.name for e in _ENTRIES)}")

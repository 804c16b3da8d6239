"""The tube kernel: the dynamical factor Lambda/a and the growth rate (eq. polygrowth), shipped as
``symgeom.generated.tube``."""

from __future__ import annotations

from functools import lru_cache

import sympy as sp

from ...codegen.branched import BranchedFunction, Call, Piece, Series
from ...codegen.cache import Recipe
from ...codegen.spec import FunctionSpec, Input, ModuleSpec, Output
from ...errors import SpecError

__all__ = ["tube_spec", "tube_recipe", "tube"]


def _tube_parts():
    """N_I, N_K, Den of Lambda/a = N_I N_K / Den from the derived Stokes solution, in exponentially
    scaled Bessel functions i_n = e^{-x} I_n(x), k_n = e^{x} K_n(x) (every exponential cancels)."""
    from .stokes import TubeStokes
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
    from . import evaluation as numerics
    from .linear import TubeLinearization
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
    # E(q) a^4/kappa and the SI rate of the tube with spontaneous curvature (c0 = 0: the review's; the
    # spontaneous derivation reduces to TubeLinearization there, checked in the tests), in c0a = c0 a
    from .spontaneous import spontaneous_tube
    S = spontaneous_tube()
    c0a = sp.Symbol("c0a", real=True)
    E = sp.expand(S.E_dimensionless.xreplace({S.x: gx}).subs(S.c0, c0a / S.a))
    if sp.expand(E.subs(c0a, 0) - T.E_dimensionless.xreplace({T.x: gx})) != 0:
        raise SpecError("tube: E(q) with c0 = 0 is not the review's linearization")
    E_pbar = sp.factor(E.coeff(T.pbar))
    E_form = sp.Add(E.subs(T.pbar, 0), sp.Mul(T.pbar, E_pbar, evaluate=False), evaluate=False)
    if sp.expand(E_form - E) != 0:
        raise SpecError("tube: E(q) is not affine in pbar")
    elastic = FunctionSpec(
        "elastic_factor",
        (Input("x", gx, "field", "1", "x = q a"), Input("pbar", T.pbar, "parameter", "1", "p a^3/kappa"),
         Input("c0a", c0a, "parameter", "1", "spontaneous curvature c0 a (0: none)")),
        (Output("E", E_form, "1", "E(q) a^4/kappa"),),
        kind="pointwise", summary="E(q) a^4/kappa of the tube (n.(f_bend + f_s) = -E hhat at first order), with "
        "spontaneous curvature c0 a, as derived by symgeom.problems.tube.spontaneous.", equation="polygrowth")
    # the growth rate in SI, finite when either viscosity is dropped (mu = 0 or eta = 0)
    kappa, a, eta, mu = S.kappa, S.a, S.eta, S.mu
    ssyms = {s_.name: s_ for s_ in S.growth_rate.free_symbols}
    g_si = sp.factor(sp.cancel(S.growth_rate.xreplace({ssyms["x"]: gx}).subs(ssyms["l"], mu / (eta * a))
                               .subs(S.c0, c0a / a) * kappa / (mu * a**2)))
    growth_si = FunctionSpec(
        "growth_rate_si",
        (Input("x", gx, "field", "1", "x = q a"), Input("pbar", T.pbar, "parameter", "1", "p a^3/kappa"),
         Input("Lambda_a", ssyms["Lambda_a"], "field", "1", "dynamical factor Lambda/a"),
         Input("kappa", kappa, "parameter", "energy", "bending modulus"),
         Input("a", a, "parameter", "length", "tube radius"),
         Input("eta", eta, "parameter", "pressure*time", "solvent viscosity (0: dropped)"),
         Input("mu", mu, "parameter", "pressure*time*length", "membrane surface viscosity (0: dropped)"),
         Input("c0a", c0a, "parameter", "1", "spontaneous curvature c0 a (0: none)")),
        (Output("growth_rate", g_si, "1/time", "lambda (1/s)"),),
        kind="pointwise", summary="Growth rate lambda of the tube in SI units, the derived eq. polygrowth (with "
        "spontaneous curvature c0 a) multiplied out so that either viscosity may be zero.", equation="polygrowth")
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
                      "(generated from symgeom's Stokes solution and linearization).", (parts, growth, elastic, growth_si, factor, rate),
                      section="Sec. IV E, eq. (polygrowth)", fast=False,
                      description="dynamical_factor(qa) = Lambda/a and growth_rate(qa, pbar, lsd_over_a) = "
                                  "lambda mu a^2/kappa, vectorized, with lsd_over_a = numpy.inf allowed. The "
                                  "naive Bessel formula overflows for qa > ~700 and cancels for small qa: the "
                                  "evaluation uses scaled Bessel functions, the exact power series of N_I for "
                                  "qa <= 2 and the asymptotic series for qa >= 30.")




def tube_spec():
    """ModuleSpec of the tube's dynamical factor and growth rate.

    Returns
    -------
    symgeom.codegen.spec.ModuleSpec
    """
    return tube()


def tube_recipe() -> Recipe:
    """The tube kernel for the kernel cache.

    Returns
    -------
    symgeom.codegen.cache.Recipe
    """
    return Recipe("tube", (), tube_spec)

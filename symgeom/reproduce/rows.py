"""The registry of reproduced results: one :class:`Row` per quantitative statement of the review.

A row names the quantity, the value *as the review states it* (a number, a printed expression as
a string, or None when the review gives no number) and a ``compute(ctx)`` function running
symgeom's chain; ``ctx`` is a per-run dict for sharing intermediate results between rows (e.g.
one twirling onset solve for omega_c and chi).  ``compute`` returns a :class:`Computed`.

Layers add rows in their own modules: any module listed in :data:`ROW_MODULES` that exists and
defines ``ROWS`` (a tuple of Row) is collected by :func:`all_rows`; a listed module that is not
installed is skipped, while a row whose provider fails (e.g. a mechanics module missing) shows
status ``error`` with the reason.

Status: ``new`` if the review states no number; ``agrees`` if the computed value rounds to the
stated one (``decimals`` given: |computed - review| <= 0.5 10^-decimals; ``log_decade``: the same
power of ten; otherwise relative difference <= ``rtol``); else ``differs`` (the note says why).

Examples
--------
>>> r = Row("demo.one", "one", 1.0, lambda ctx: Computed(1.0), "builtins")
>>> evaluate(r, {})["status"]
'agrees'
"""

from __future__ import annotations

import importlib
import math
import time
from dataclasses import dataclass
from typing import Callable

__all__ = ["Row", "Computed", "evaluate", "all_rows", "ROWS", "ROW_MODULES"]


@dataclass(frozen=True)
class Computed:
    """A computed value with an optional note (why it differs, how it was obtained)."""

    value: object
    note: str = ""


@dataclass(frozen=True)
class Row:
    """One reproduced result."""

    id: str
    quantity: str
    review_value: object
    compute: Callable
    provider: str
    decimals: int | None = None
    rtol: float = 1e-9
    log_decade: bool = False
    differs_note: str = ""


def _status(row: Row, value):
    rv = row.review_value
    if rv is None:
        return "new", None
    if isinstance(rv, str) or value is None:
        return "differs", None
    v, r = float(value), float(rv)
    rel = abs(v - r) / abs(r) if r != 0 else abs(v - r)
    if row.log_decade:
        ok = v > 0 and round(math.log10(v)) == round(math.log10(r))
    elif row.decimals is not None:
        ok = abs(v - r) <= 0.5 * 10.0 ** (-row.decimals) * (1 + 1e-12)
    else:
        ok = rel <= row.rtol
    return ("agrees" if ok else "differs"), rel


def evaluate(row: Row, ctx: dict) -> dict:
    """Run one row; never raises: a failure is reported as status 'error' with the reason."""
    t0 = time.perf_counter()
    try:
        out = row.compute(ctx)
        if not isinstance(out, Computed):
            out = Computed(out)
        value = out.value
        if value is not None and not isinstance(value, str):
            value = float(value)
        status, rel = _status(row, value)
        note = out.note
        if status == "differs" and row.differs_note:
            note = (row.differs_note + (" " + note if note else "")).strip()
    except Exception as e:  # noqa: BLE001 - the table must show every failure, not stop
        value, status, rel = None, "error", None
        note = f"{row.provider}: {type(e).__name__}: {e}"
    return {"id": row.id, "quantity": row.quantity, "review_value": row.review_value, "computed": value,
            "rel_diff": rel, "status": status, "seconds": time.perf_counter() - t0, "note": note}


# ---------------------------------------------------------------------------- providers
def _onset(ctx):
    if "twirling" not in ctx:
        from ..stability import twirling
        D = twirling.derivation()
        checks = {"tension_second_order": D.tension_first_order == {"z_equation": -D.Lambda1.shift(D.s),
                                                                     "lambda_equation": D.Lambda1.shift(D.s, 2)},
                  "zeta_par_free": D.zeta_par_free}
        if not all(checks.values()):
            raise ArithmeticError(f"twirling derivation checks failed: {checks}")
        ctx["twirling"] = twirling.onset(n=48)
    return ctx["twirling"]


def _twirl_omega(ctx):
    o = _onset(ctx)
    return Computed(o.omega_c, f"clamped/free, ultraspherical n = {o.n}; derived from eqs. reqn, LambdaEqn, twisteqn")


def _twirl_chi(ctx):
    o = _onset(ctx)
    return Computed(o.chi, f"Re sigma at onset (xi ~ e^(i sigma t)), n = {o.n}")


def _hinged(what):
    def f(ctx):
        if "twirling.hinged" not in ctx:
            from ..stability import twirling
            ctx["twirling.hinged"] = twirling.onset(n=48, base="hinged")
        o = ctx["twirling.hinged"]
        return Computed(getattr(o, what), "hinged base (xi = xi'' = 0 at s = 0), free end; the exact neutral pivot "
                                          "mode sigma = 0 is excluded")
    return f


def _ripple(ctx):
    import sympy as sp

    from ..stability.ripple import RippleDerivation
    R = RippleDerivation()
    if not all(all(r == 0 for r in R.stokes_residuals(s)) for s in (1, -1)):
        raise ArithmeticError("ripple flow does not solve Stokes")
    c = sp.cancel(R.rate.subs(R.gamma, 0) / (R.kappa * R.q**3 / R.eta))
    return Computed(c, "hdot = -(kappa q^3 + gamma q) h/(4 eta) with tension; the printed u_x needs a factor i "
                       "(incompressibility) and p^+- the factor e^(iqx -+ qz)")


def _tube(ctx):
    if "tube" not in ctx:
        from ..stability.tube_linear import _tube as shared   # the instance fastest_growth uses too
        ctx["tube"] = shared()
    return ctx["tube"]


def _p0(ctx):
    return Computed(_tube(ctx).p0, "gamma = 0 in the derived base balance")


def _pearl_p(ctx):
    T = _tube(ctx)
    return Computed(T.pearling_threshold, "long waves grow when E(q -> 0) = kappa (1 - pbar)/a^4 < 0 (the review's "
                                          "text says 'E > 0 and unstable': a sign slip, lambda ~ -E)")


def _pearl_gamma(ctx):
    T = _tube(ctx)
    return Computed(T.pearling_critical_tension,
                    f"derived gamma = {T.tension_base}: eq. gispk (gamma = p + kappa/(2a^3)) and the printed "
                    "3 kappa/(2a^3) lack a factor a (gamma must scale as kappa/a^2); the dimensionless value agrees")


def _buck_p(ctx):
    return Computed(float(_tube(ctx).buckling["pbar"]), "double root of E in (qa)^2")


def _buck_qa(ctx):
    b = _tube(ctx).buckling
    return Computed(float(b["qa"]), f"q* a = sqrt(1 + sqrt 2): (q* a)^2 = {b['qa_squared']}")


def _fastest(pbar, lsd, what):
    def f(ctx):
        key = ("fastest", pbar, lsd)
        if key not in ctx:
            from ..stability.tube_linear import fastest_growth
            ctx[key] = fastest_growth(pbar, lsd)
        r = ctx[key]
        note = ("supremum at q -> 0+ (E increasing in q for pbar >= 0)" if lsd == math.inf
                else "maximum of lambda mu a^2/kappa over q a (Lambda from the derived Stokes solution)")
        return Computed(r[what], note)
    return f


def _fastest_tp(pbar, lsd, what):
    def f(ctx):
        key = ("fastest_tp", pbar, lsd)
        if key not in ctx:
            from ..stability.tube_linear import fastest_growth_with_tension_perturbation
            ctx[key] = fastest_growth_with_tension_perturbation(pbar, lsd)
        return Computed(ctx[key][what], "eq. polygrowth plus the tension perturbation gamma_1 fixed by the tangential "
                                        "force balance (omitted in the review): for l_SD = inf the damping doubles, "
                                        "lambda = -E a^2/(4 mu), as the dissipation 4 mu hdot^2/a^2 requires")
    return f


def _tether(ctx):
    import sympy as sp

    from ..mechanics.membrane import tether
    k, g = sp.symbols("kappa gamma", positive=True)
    if "tether" not in ctx:
        ctx["tether"] = tether(k, g)
    return ctx["tether"], k, g


def _tether_radius(ctx):
    import sympy as sp
    r, k, g = _tether(ctx)
    return Computed(sp.simplify(r.radius * sp.sqrt(2 * g / k)), "root of n.f = 0 of E = gamma + (kappa/2)(2H)^2")


def _tether_force(ctx):
    import sympy as sp
    r, k, g = _tether(ctx)
    return Computed(sp.simplify(r.total_force / (2 * sp.pi * sp.sqrt(2 * k * g))),
                    "2 pi R F^z at equilibrium")


def _tau(which):
    def f(ctx):
        from ..mechanics.scales import sopc_timescales
        return Computed(sopc_timescales()[which], "SOPC, L = 10 um, eta = 1e-3 Pa s")
    return f


ROWS = (
    Row("twirling.omega_c", "omega_c zeta_r L^2/A (whirling onset)", 8.9, _twirl_omega, "symgeom.stability.twirling",
        decimals=1),
    Row("twirling.chi", "chi zeta_perp L^4/A (whirl rate at onset)", 22.9, _twirl_chi, "symgeom.stability.twirling",
        decimals=1, differs_note="the converged value (error < 1e-12, ultraspherical, cross-checked by shooting in "
                                 "`symgeom bench stability`) is 22.8456, which rounds to 22.8, not 22.9."),
    Row("twirling.hinged.omega_c", "omega_c zeta_r L^2/A, hinged base", None, _hinged("omega_c"),
        "symgeom.stability.twirling"),
    Row("twirling.hinged.chi", "chi zeta_perp L^4/A at onset, hinged base", None, _hinged("chi"),
        "symgeom.stability.twirling"),
    Row("ripple.rate", "hdot/h in units of kappa q^3/eta", -0.25, _ripple, "symgeom.stability.ripple"),
    Row("tube.p0", "p_0 a^3/kappa", -0.5, _p0, "symgeom.stability.tube_linear"),
    Row("tube.pearling_threshold_pbar", "pearling threshold pbar = p a^3/kappa", 1.0, _pearl_p,
        "symgeom.stability.tube_linear"),
    Row("tube.pearling_critical_tension", "critical tension gamma a^2/kappa", 1.5, _pearl_gamma,
        "symgeom.stability.tube_linear"),
    Row("tube.buckling_threshold_pbar", "buckling threshold pbar", -2 * (1 + math.sqrt(2)), _buck_p,
        "symgeom.stability.tube_linear"),
    Row("tube.buckling_qa", "q* a where buckling first appears", 1 + math.sqrt(2), _buck_qa,
        "symgeom.stability.tube_linear",
        differs_note="the review prints q* a = 1 + sqrt 2; the minimum of E is at (q a)^2 = -pbar/2 = 1 + sqrt 2."),
    Row("tube.fastest_qa.p3_lsd1000", "fastest-growing q a, pbar = 3, l_SD/a = 1000", None, _fastest(3, 1000.0, "qa"),
        "symgeom.stability.tube_linear"),
    Row("tube.fastest_qa.p3_lsdinf", "fastest-growing q a, pbar = 3, l_SD/a = inf", None,
        _fastest(3, math.inf, "qa"), "symgeom.stability.tube_linear"),
    Row("tube.max_rate.p3_lsd1000", "max lambda mu a^2/kappa, pbar = 3, l_SD/a = 1000", None,
        _fastest(3, 1000.0, "rate"), "symgeom.stability.tube_linear"),
    Row("tube.max_rate.p3_lsdinf", "max lambda mu a^2/kappa, pbar = 3, l_SD/a = inf", None,
        _fastest(3, math.inf, "rate"), "symgeom.stability.tube_linear"),
    Row("tube.tension_perturbation.fastest_qa.p3_lsd1000", "fastest q a with gamma_1, pbar = 3, l_SD/a = 1000", None,
        _fastest_tp(3, 1000.0, "qa"), "symgeom.stability.tube_linear"),
    Row("tube.tension_perturbation.max_rate.p3_lsd1000", "max lambda mu a^2/kappa with gamma_1, pbar = 3, l_SD/a = 1000",
        None, _fastest_tp(3, 1000.0, "rate"), "symgeom.stability.tube_linear"),
    Row("tube.tension_perturbation.max_rate.p3_lsdinf", "max lambda mu a^2/kappa with gamma_1, pbar = 3, l_SD/a = inf",
        None, _fastest_tp(3, math.inf, "rate"), "symgeom.stability.tube_linear"),
    Row("tether.radius", "R sqrt(2 gamma/kappa)", 1.0, _tether_radius, "symgeom.mechanics.membrane"),
    Row("tether.force", "f / (2 pi sqrt(2 kappa gamma))", "4*pi*gamma", _tether_force, "symgeom.mechanics.membrane",
        differs_note="the review prints the holding force as 4 pi gamma (a force per length); 2 pi R F^z with "
                     "F^z = 2 gamma and R = sqrt(kappa/(2 gamma)) is 2 pi sqrt(2 kappa gamma)."),
    Row("timescales.sopc.tau_s", "tau_s (s), SOPC vesicle", 1e-7, _tau("tau_s"), "symgeom.mechanics.scales",
        log_decade=True),
    Row("timescales.sopc.tau_b", "tau_b (s), SOPC vesicle", 100.0, _tau("tau_b"), "symgeom.mechanics.scales",
        log_decade=True),
)

#: modules contributing rows (each defines ROWS); missing ones are skipped
ROW_MODULES = ("symgeom.reproduce.rows", "symgeom.dynamics.rows", "symgeom.scenes.rows")


def all_rows() -> tuple:
    """Rows of every installed module in ROW_MODULES, in order, ids unique."""
    out, seen = [], set()
    for name in ROW_MODULES:
        try:
            mod = importlib.import_module(name)
        except ModuleNotFoundError as e:
            if e.name and (name == e.name or name.startswith(e.name + ".")):
                continue
            raise
        for r in getattr(mod, "ROWS", ()):
            if r.id in seen:
                raise ValueError(f"duplicate reproduce row id {r.id!r} (from {name})")
            seen.add(r.id)
            out.append(r)
    return tuple(out)

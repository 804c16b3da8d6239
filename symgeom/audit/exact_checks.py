"""Exact (and a few numerical) checks of ledger entries.

Each function takes the entry's parsed forms -- the printed equation as data -- and the entry's
parameters, and returns a list of residuals that must be exact zeros (proved by
:func:`symgeom.algebra.prove_zero`) or a :class:`~symgeom.verify.registry.Numeric`.  None of them
contains the printed equation: they derive the quantity independently (from symgeom's geometry,
a variational derivative, an integral, a Stokes solution...) and compare with the form.

Names in forms are bound to chart objects by :func:`bind`: ``h_xx`` -> the jet of the Monge height,
coordinates and parameters by name.
"""

from __future__ import annotations

import re

import sympy as sp

from ..jets import InverseSymbol, JetSymbol, RootSymbol, jet, total_diff, unknown
from .checks import parse_form, sym

# ------------------------------------------------------------------ helpers


def explicit(expr):
    """Replace RootSymbol w by sqrt(w.square) and InverseSymbol u by 1/u.of (recursively)."""
    for _ in range(4):
        reps = {}
        for a in (expr.atoms(RootSymbol) if hasattr(expr, "atoms") else ()):
            reps[a] = sp.sqrt(a.square)
        for a in (expr.atoms(InverseSymbol) if hasattr(expr, "atoms") else ()):
            reps[a] = 1 / a.of
        if not reps:
            break
        expr = expr.xreplace(reps)
    return expr


def bind(expr, functions=(), coords=(), params=()):
    """Rebind plain symbols of a parsed form to jets of ``functions`` (JetSymbols over ``coords``),
    coordinates and parameters, by name (``h_xx`` -> jet(h, x, x))."""
    coords = tuple(coords)
    cnames = {c.name: c for c in coords}
    fns = {f.function if isinstance(f, JetSymbol) else f.name: f for f in functions}
    pnames = {p.name: p for p in params}
    reps = {}
    for s in getattr(expr, "free_symbols", ()):
        n = s.name
        if n in cnames:
            reps[s] = cnames[n]
        elif n in pnames:
            reps[s] = pnames[n]
        elif n in fns:
            reps[s] = fns[n]
        else:
            m = re.fullmatch(r"(.+?)_([a-z_]+)", n)
            if m and m.group(1) in fns:
                base = fns[m.group(1)]
                letters = m.group(2)
                names = letters.split("_") if "_" in letters else list(letters)
                if all(x in cnames for x in names):
                    reps[s] = jet(base, *[cnames[x] for x in names])
    return expr.xreplace(reps)


def _rhs(forms, i=0):
    return forms[i][1]


# ------------------------------------------------------------------ generic


def consistent(forms, params):
    """A chain ``X = e1 = e2 = ...``: all right sides equal (and the left sides)."""
    out = [sp.simplify(f[1] - forms[0][1]) for f in forms[1:]]
    out += [f[0] - forms[0][0] for f in forms[1:]]
    return out


def substitute(forms, params):
    """``lhs = rhs`` after substituting ``params['subs']`` relations."""
    reps = [parse_form(s) for s in params.get("subs", ())]
    out = []
    for lhs, rhs in forms:
        e = lhs - rhs
        for a, b in reps:
            e = e.subs(a, b)
        out.append(sp.simplify(e))
    return out


def solve(forms, params):
    """The form's right side solves ``params['equation']`` for ``params['unknown']``."""
    eq = parse_form(params["equation"])
    x = sym(params["unknown"])
    sols = sp.solve(sp.Eq(*eq), x)
    res = [sp.simplify(forms[0][1] - s) for s in sols]
    zero = [r for r in res if r == 0]
    return zero[:1] or res[:1] or [forms[0][1]]


def euler_lagrange(forms, params):
    """``rhs = -delta E/delta u`` for E = int density, density in jets of one function."""
    coords = tuple(sp.Symbol(c, real=True) for c in params["coords"])
    u = unknown(params["function"], *coords, real=True)
    dens = bind(parse_form((params["density"], "0"))[0], [u], coords)
    el = sp.S(0)
    for j in sorted(dens.atoms(JetSymbol), key=lambda s: s.order):
        if j.function != u.function:
            continue
        term = sp.diff(dens, j)
        for c, k in zip(j.coords, j.orders):
            for _ in range(k):
                term = -total_diff(term, c)
        el += term
    return [sp.expand(-el - bind(forms[0][1], [u], coords))]


# ------------------------------------------------------------------ Sec. II


def small_monge_patch():
    from ..geometry.surface import Surface

    x, y = sp.symbols("x y", real=True)
    eps = sp.Symbol("epsilon", positive=True)
    h = unknown("h", x, y, real=True)
    return Surface([x, y, eps * h], (x, y), name="small-monge"), h, (x, y), eps


def monge_quadratic_energy(forms, params):
    """kappa/2 (2H)^2 sqrt(g) on the Monge chart with h -> eps h, to O(eps^2), against the form."""
    S, h, xy, eps = small_monge_patch()
    kappa = sym("kappa")
    dens = explicit(kappa / 2 * (2 * S.mean_curvature) ** 2 * S.sqrt_g)
    quad = sp.series(dens, eps, 0, 3).removeO().coeff(eps, 2)
    return [sp.expand(quad - bind(forms[0][1], [h], xy))]


def monge_normal_first_order(forms, params):
    """The Monge normal to first order in the slope, against the form (a 3-vector)."""
    S, h, xy, eps = small_monge_patch()
    n = explicit(S.normal).applyfunc(lambda c: sp.series(c, eps, 0, 2).removeO().subs(eps, 1))
    if params.get("zhat"):
        n = n - sp.Matrix([0, 0, 1])
    rhs = bind(forms[0][1], [h], xy)
    return [sp.Matrix(n) - sp.Matrix(rhs)]


def qint_sum_to_integral(forms, params):
    """sum_q q^2 <|h_q|^2>/L^4 with <|h_q|^2> = L^2 k_B T/(kappa q^4) and sum_q -> L^2/(2pi)^2 int d^2q."""
    L, q, kBT, kappa = sym("L"), sym("q"), sym("k_BT"), sym("kappa")
    integrand = L ** 2 / (2 * sp.pi) ** 2 * q ** 2 * (L ** 2 * kBT / (kappa * q ** 4)) / L ** 4
    return [sp.simplify(integrand - forms[0][1])]


def disc_integral(forms, params):
    """int d^2q/(2pi)^2 k_B T/(kappa q^2) over 2 pi/L < q < 2 pi/l_mol (a disc)."""
    L, lm, q, kBT, kappa = sym("L"), sym("l_mol"), sym("q"), sym("k_BT"), sym("kappa")
    val = sp.integrate(2 * sp.pi * q / (2 * sp.pi) ** 2 * kBT / (kappa * q ** 2), (q, 2 * sp.pi / L, 2 * sp.pi / lm))
    return [sp.simplify(sp.expand_log(val - forms[0][1], force=True))]

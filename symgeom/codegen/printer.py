"""The one expression printer of the code generator, and the CSE step.

:class:`NumPyCodePrinter` prints every expression of a generated module, for the vectorised NumPy
function and for the scalar numba loop alike (the same text works on arrays and on scalars):

* integer powers become products, ``x**2 -> x*x``, ``x**-1 -> 1/x``, ``x**-3 -> 1/(x*x*x)``;
* half-integer powers go through ``np.sqrt`` (``x**(3/2) -> x*np.sqrt(x)``); the generator
  itself only ever meets the single ``sqrtg = np.sqrt(g)`` (see :mod:`symgeom.codegen.spec`);
* rational coefficients are printed as the correctly rounded float literal (``1/3`` ->
  ``0.3333333333333333``), integers as integer literals;
* sums and products are printed in SymPy's canonical term order, so the text is independent of
  hash seeds.

:func:`cse` runs :func:`sympy.cse` over all outputs at once with a deterministic symbol generator
(``_c0, _c1, ...``) and canonical ordering; :func:`count_flops` counts the floating-point
operations of the printed code (used for the benchmark's floor estimate).

Examples
--------
>>> import sympy as sp
>>> x, y = sp.symbols('x y')
>>> p = NumPyCodePrinter()
>>> p.doprint(x**2 * y**-3 + sp.Rational(1, 2) * sp.sqrt(x))
'0.5*np.sqrt(x) + x*x/(y*y*y)'
>>> count_flops(x**2 * y**-3)
{'add': 0, 'mul': 3, 'div': 1, 'sqrt': 0, 'call': 0}
"""

from __future__ import annotations

from collections import Counter

import sympy as sp

from ..errors import SpecError
from ..parsing import to_sympy

__all__ = ["NumPyCodePrinter", "cse", "count_flops", "CSE_PREFIX"]

CSE_PREFIX = "_c"

_FUNCS = {
    sp.sin: "np.sin", sp.cos: "np.cos", sp.tan: "np.tan", sp.exp: "np.exp", sp.log: "np.log",
    sp.sinh: "np.sinh", sp.cosh: "np.cosh", sp.tanh: "np.tanh", sp.asin: "np.arcsin",
    sp.acos: "np.arccos", sp.atan: "np.arctan", sp.Abs: "np.abs", sp.atan2: "np.arctan2",
}

# precedence levels of the printed text
_ATOM, _POW, _MUL, _ADD = 4, 3, 2, 1


class NumPyCodePrinter:
    """Print SymPy expressions as NumPy code text (see the module docstring for the rules)."""

    def doprint(self, expr) -> str:
        return self._p(to_sympy(expr))[0]

    # each _p returns (text, precedence)
    def _p(self, e):
        if e.is_Symbol:
            return e.name, _ATOM
        if e.is_Integer:
            v = int(e)
            return (str(v), _ATOM) if v >= 0 else (str(v), _ADD)
        if e.is_Rational:
            v = e.p / e.q
            return (repr(v), _ATOM) if v >= 0 else (repr(v), _ADD)
        if e.is_Float:
            v = float(e)
            return (repr(v), _ATOM) if v >= 0 else (repr(v), _ADD)
        if e is sp.pi:
            return "np.pi", _ATOM
        if e is sp.E:
            return "np.e", _ATOM
        if e is sp.I:
            return "1j", _ATOM
        if e.is_Add:
            return self._add(e)
        if e.is_Mul:
            return self._mul(e)
        if e.is_Pow:
            return self._pow(e)
        if e.func in _FUNCS:
            return f"{_FUNCS[e.func]}({', '.join(self._p(a)[0] for a in e.args)})", _ATOM
        if e.is_number and e.is_complex and not e.has(sp.Symbol):
            c = complex(e)
            return f"({c!r})", _ATOM
        raise SpecError(f"the NumPy printer cannot print {type(e).__name__}: {e}")

    def _paren(self, e, level):
        s, prec = self._p(e)
        return f"({s})" if prec < level else s

    def _add(self, e):
        terms = e.as_ordered_terms()
        out = ""
        for k, t in enumerate(terms):
            c, rest = t.as_coeff_Mul()
            if c.is_negative:
                s = self._paren(-t, _MUL)
                out += ("-" if k == 0 else " - ") + s
            else:
                s = self._p(t)[0]
                out += ("" if k == 0 else " + ") + s
        return out, _ADD

    def _pow_factors(self, b, n):
        """Text of b**n for a positive integer n, as a product, with its precedence."""
        pb = self._paren(b, _POW)
        if n == 1:
            return self._p(b)
        return "*".join([pb] * n), _MUL

    def _pow(self, e):
        b, x = e.as_base_exp()
        if x.is_Integer:
            n = int(x)
            if n > 0:
                return self._pow_factors(b, n)
            s, prec = self._pow_factors(b, -n)
            return f"1/{s if prec >= _POW else '(' + s + ')'}", _MUL
        if x.is_Rational and x.q == 2:
            root = f"np.sqrt({self._p(b)[0]})"
            n = x.p // 2  # floor
            if n == 0:
                return root, _ATOM
            if n > 0:
                s, _ = self._pow_factors(b, n)
                return f"{s}*{root}", _MUL
            # x = n + 1/2 with n < 0: sqrt(b) / b**(-n)
            s, prec = self._pow_factors(b, -n)
            return f"{root}/{s if prec >= _POW else '(' + s + ')'}", _MUL
        return f"{self._paren(b, _ATOM)}**{self._paren(x, _ATOM)}", _POW

    def _mul(self, e):
        c, rest = e.as_coeff_Mul()
        sign = ""
        if c.is_negative:
            sign, c = "-", -c
        factors = sp.Mul.make_args(rest)
        num, den = [], []
        for f in (rest.as_ordered_factors() if rest.is_Mul else factors):
            b, x = f.as_base_exp()
            if x.is_Integer and x < 0:
                den.append(b ** (-x))
            else:
                num.append(f)
        parts = []
        if c != 1 or not num:
            parts.append(self._paren(c, _MUL))
        parts += [self._paren(f, _MUL) for f in num]
        text = "*".join(parts)
        if den:
            if len(den) == 1:
                ds, prec = self._p(den[0])
                ds = ds if prec >= _POW else f"({ds})"
            else:
                ds = "(" + "*".join(self._paren(d, _MUL) for d in den) + ")"
            text = f"{text}/{ds}"
        if sign:
            return f"-{text}", _ADD
        return text, _MUL


def cse(exprs):
    """Common subexpressions of all ``exprs`` at once: ``(replacements, reduced)``.

    Deterministic: symbols ``_c0, _c1, ...`` in order of appearance, canonical ordering; SymPy's
    ``basic`` pre-optimisations.  The renderer then re-applies the sqrt(g) power reduction of
    :meth:`symgeom.codegen.spec.Prepared.reduce_powers` to every line (for the Monge bending force
    this takes the count from 499 flops without optimisations to 298, with one division and one sqrt).
    """
    syms = sp.numbered_symbols(CSE_PREFIX)
    return sp.cse(list(exprs), symbols=syms, order="canonical", optimizations="basic")


def count_flops(expr) -> dict:
    """Floating-point operations of the printed text of ``expr``.

    Additions/subtractions (``add``), multiplications including a leading coefficient (``mul``),
    divisions (``div``), square roots (``sqrt``) and other function calls (``call``); a leading
    negation is not counted.  Matches the rules of :class:`NumPyCodePrinter`.
    """
    c = Counter(add=0, mul=0, div=0, sqrt=0, call=0)

    def walk(e):
        if e.is_Atom:
            return
        if e.is_Add:
            c["add"] += len(e.args) - 1
        elif e.is_Mul:
            coeff, rest = e.as_coeff_Mul()
            fs = sp.Mul.make_args(rest)
            nden = 0
            for f in fs:
                b, x = f.as_base_exp()
                if x.is_Integer and x < 0:
                    nden += 1
                    k = -int(x)
                    c["mul"] += k - 1
                    walk(b)
                    continue
                walk(f)
            nnum = len(fs) - nden + (1 if abs(coeff) != 1 else 0)
            c["mul"] += max(nnum - 1, 0) + max(nden - 1, 0)
            if nden:
                c["div"] += 1
            return
        elif e.is_Pow:
            b, x = e.as_base_exp()
            if x.is_Integer:
                n = abs(int(x))
                c["mul"] += n - 1
                if x < 0:
                    c["div"] += 1
            elif x.is_Rational and x.q == 2:
                c["sqrt"] += 1
                n = x.p // 2  # b**n * sqrt(b)
                if n > 0:
                    c["mul"] += n
                elif n < 0:
                    c["mul"] += -n - 1
                    c["div"] += 1
            else:
                c["call"] += 1
            walk(b)
            return
        else:
            c["call"] += 1
        for a in e.args:
            walk(a)

    walk(to_sympy(expr))
    return dict(c)

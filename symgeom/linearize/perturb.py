"""Perturbation of a base state by a small parameter epsilon.

A perturbed quantity is built by scaling the jets of chosen unknown functions by epsilon
(``h -> eps h``, ``h_zz -> eps h_zz``, ...): the base state is epsilon = 0.  The k-th order part is
the exact Taylor coefficient d^k F/d eps^k / k! at eps = 0, computed by differentiation (no
series expansion of the whole expression).  Root and inverse symbols of a chart (``sqrtg``,
``ginv``) are first replaced by what they stand for, so that they are expanded too.

Examples
--------
>>> import sympy as sp
>>> from symgeom.jets import unknown
>>> z = sp.Symbol('z'); a = sp.Symbol('a', positive=True)
>>> h = unknown('h', z)
>>> P = Perturbation(('h',))
>>> P.orders(1/(a + h), 1)
(1/a, -h/a**2)
"""

from __future__ import annotations

from dataclasses import dataclass, field

import sympy as sp

from ..errors import SymgeomError
from ..jets import InverseSymbol, JetSymbol, RootSymbol

__all__ = ["Perturbation", "PerturbationError", "expand_atoms", "taylor_coefficients"]


class PerturbationError(SymgeomError, ValueError):
    """A perturbation was requested inconsistently (negative order, non-analytic base state...)."""


def expand_atoms(expr):
    """Replace every RootSymbol ``w`` by ``sqrt(w.square)`` and InverseSymbol ``u`` by ``1/u.of``.

    Works on scalars and matrices; repeated until no such atom is left.
    """
    if isinstance(expr, sp.MatrixBase):
        return expr.applyfunc(expand_atoms)
    expr = sp.sympify(expr)
    for _ in range(8):
        reps = {}
        for s in expr.free_symbols:
            if isinstance(s, RootSymbol):
                reps[s] = sp.sqrt(s.square)
            elif isinstance(s, InverseSymbol):
                reps[s] = 1 / s.of
        if not reps:
            return expr
        expr = expr.xreplace(reps)
    raise PerturbationError("root/inverse symbols nest too deeply to expand")


def taylor_coefficients(expr, eps: sp.Symbol, order: int, *, normalise=sp.cancel):
    """The Taylor coefficients [F_0, ..., F_order] of ``expr`` in ``eps`` at eps = 0.

    F_k = (d^k F / d eps^k)(0) / k!, each normalised with ``normalise`` (default ``cancel``).
    """
    if order < 0:
        raise PerturbationError(f"order must be >= 0, got {order}")
    out = []
    d = sp.sympify(expr)
    for k in range(order + 1):
        c = d.subs(eps, 0) / sp.factorial(k)
        out.append(normalise(c) if normalise else c)
        if k < order:
            d = sp.diff(d, eps)
    return out


@dataclass(frozen=True)
class Perturbation:
    """Scale the jets of ``functions`` by a small parameter ``eps`` and expand.

    Parameters
    ----------
    functions : tuple of str
        Names of the unknown functions that are perturbations (their jets are O(eps)).
    eps : Symbol
        The small parameter.
    """

    functions: tuple
    eps: sp.Symbol = field(default=sp.Symbol("epsilon"))

    def __post_init__(self):
        object.__setattr__(self, "functions", tuple(self.functions))
        if not self.functions:
            raise PerturbationError("a perturbation needs at least one unknown function")

    def scale(self, expr):
        """``expr`` with root/inverse atoms expanded and each perturbation jet ``u_J -> eps u_J``."""
        if isinstance(expr, sp.MatrixBase):
            return expr.applyfunc(self.scale)
        e = expand_atoms(expr)
        reps = {s: self.eps * s for s in e.free_symbols
                if isinstance(s, JetSymbol) and s.function in self.functions}
        return e.xreplace(reps)

    def orders(self, expr, order: int = 1, *, normalise=sp.cancel) -> tuple:
        """(F_0, F_1, ..., F_order): the base value and the perturbation orders of ``expr``.

        ``expr`` may already contain ``eps`` explicitly (e.g. Omega = Omega_0 + eps Omega_1).
        """
        if isinstance(expr, sp.MatrixBase):
            parts = [self.orders(e, order, normalise=normalise) for e in expr]
            return tuple(sp.ImmutableMatrix(expr.rows, expr.cols, [p[k] for p in parts]) for k in range(order + 1))
        return tuple(taylor_coefficients(self.scale(expr), self.eps, order, normalise=normalise))

    def _atoms(self, expr):
        return [a for a in sp.sympify(expr).free_symbols if isinstance(a, (RootSymbol, InverseSymbol))]

    def base_values(self, expr) -> dict:
        """The base-state substitution: every perturbation jet -> 0, eps -> 0, and each root or
        inverse atom -> its value at the base state (sqrt(square_0), 1/of_0)."""
        e = sp.sympify(expr)
        syms = set(e.free_symbols)
        for a in self._atoms(e):
            syms |= (a.square if isinstance(a, RootSymbol) else a.of).free_symbols
        base = {s: sp.S.Zero for s in syms if isinstance(s, JetSymbol) and s.function in self.functions}
        base[self.eps] = sp.S.Zero
        for a in self._atoms(e):
            inner = (a.square if isinstance(a, RootSymbol) else a.of).xreplace(base)
            base[a] = sp.sqrt(inner) if isinstance(a, RootSymbol) else 1 / inner
        return base

    def first_order(self, expr, *, normalise=sp.cancel):
        """The O(eps) part of ``expr``: sum_J (dF/du_J)|_base u_J + (dF/d eps)|_base.

        The fast exact way for large expressions: one partial derivative per perturbation jet,
        with the chain rule through root/inverse atoms (d w = d square/(2 w),
        d u = -u^2 d of), then the base-state substitution -- no expansion of the atoms and no
        series in eps.
        """
        if isinstance(expr, sp.MatrixBase):
            return sp.ImmutableMatrix(expr.rows, expr.cols, [self.first_order(e, normalise=normalise) for e in expr])
        e = sp.sympify(expr)
        atoms = self._atoms(e)
        base = self.base_values(e)
        jets = set(s for s in e.free_symbols if isinstance(s, JetSymbol) and s.function in self.functions)
        for a in atoms:
            inner = a.square if isinstance(a, RootSymbol) else a.of
            jets |= {s for s in inner.free_symbols if isinstance(s, JetSymbol) and s.function in self.functions}
        datom = {a: sp.diff(e, a) for a in atoms}
        out = sp.diff(e, self.eps).xreplace(base) if e.has(self.eps) else sp.S.Zero
        for j in sorted(jets, key=sp.default_sort_key):
            d = sp.diff(e, j)
            for a in atoms:
                if isinstance(a, RootSymbol):
                    da = sp.diff(a.square, j) / (2 * a)
                else:
                    da = -a**2 * sp.diff(a.of, j)
                if da != 0:
                    d = d + datom[a] * da
            c = d.xreplace(base)
            c = normalise(c) if normalise else c
            out += c * j
        return normalise(out) if normalise else out

    def base(self, expr, *, normalise=sp.cancel):
        """The O(1) part (base-state value) of ``expr``."""
        if isinstance(expr, sp.MatrixBase):
            return sp.ImmutableMatrix(expr.rows, expr.cols, [self.base(e, normalise=normalise) for e in expr])
        c = sp.sympify(expr).xreplace(self.base_values(expr))
        return normalise(c) if normalise else c

    def is_linear(self, expr) -> bool:
        """True if ``expr`` is homogeneous of degree one in the perturbation jets."""
        e = self.scale(expr)
        return sp.cancel(sp.diff(e, self.eps, 2)) == 0 and sp.cancel(e.subs(self.eps, 0)) == 0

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
from ..parsing import to_sympy

__all__ = ["Perturbation", "PerturbationError", "expand_atoms", "taylor_coefficients"]


class PerturbationError(SymgeomError, ValueError):
    """A perturbation was requested inconsistently (negative order, non-analytic base state...)."""


def expand_atoms(expr):
    """Replace every RootSymbol ``w`` by ``sqrt(w.square)`` and InverseSymbol ``u`` by ``1/u.of``.

    Works on scalars and matrices; repeated until no such atom is left.

    Parameters
    ----------
    expr : sympy expression or Matrix

    Returns
    -------
    sympy expression or Matrix
        With no RootSymbol or InverseSymbol left.

    Raises
    ------
    PerturbationError
        The atoms nest more than eight deep.
    """
    if isinstance(expr, sp.MatrixBase):
        return expr.applyfunc(expand_atoms)
    expr = to_sympy(expr)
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

    Parameters
    ----------
    expr : sympy expression
    eps : sympy.Symbol
        The expansion parameter.
    order : int
        The highest order kept (>= 0).
    normalise : callable or None, optional
        Applied to each coefficient.

    Returns
    -------
    list
        [F_0, ..., F_order].

    Examples
    --------
    >>> import sympy as sp
    >>> e = sp.Symbol('e')
    >>> taylor_coefficients(1 / (1 - e), e, 3)
    [1, 1, 1, 1]
    """
    if order < 0:
        raise PerturbationError(f"order must be >= 0, got {order}")
    out = []
    d = to_sympy(expr)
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
        """``expr`` with root/inverse atoms expanded and each perturbation jet ``u_J -> eps u_J``.

        Parameters
        ----------
        expr : sympy expression or Matrix

        Returns
        -------
        sympy expression or Matrix

        Examples
        --------
        >>> import sympy as sp
        >>> from symgeom.jets import unknown
        >>> x = sp.Symbol('x'); h = unknown('h', x)
        >>> P = Perturbation(('h',))
        >>> P.scale(h.shift(x) ** 2 + x) == P.eps ** 2 * h.shift(x) ** 2 + x
        True
        """
        if isinstance(expr, sp.MatrixBase):
            return expr.applyfunc(self.scale)
        e = expand_atoms(expr)
        reps = {s: self.eps * s for s in e.free_symbols
                if isinstance(s, JetSymbol) and s.function in self.functions}
        return e.xreplace(reps)

    def orders(self, expr, order: int = 1, *, normalise=sp.cancel) -> tuple:
        """(F_0, F_1, ..., F_order): the base value and the perturbation orders of ``expr``.

        ``expr`` may already contain ``eps`` explicitly (e.g. Omega = Omega_0 + eps Omega_1).

        Parameters
        ----------
        expr : sympy expression or Matrix
        order : int, optional
            The highest order kept.
        normalise : callable or None, optional
            Applied to each order.

        Returns
        -------
        tuple
            (F_0, ..., F_order); matrices for a matrix ``expr``.

        Examples
        --------
        >>> import sympy as sp
        >>> from symgeom.jets import unknown
        >>> x = sp.Symbol('x'); h = unknown('h', x)
        >>> P = Perturbation(('h',))
        >>> P.orders((1 + h) ** 2, 2)
        (1, 2*h, h**2)
        """
        if isinstance(expr, sp.MatrixBase):
            parts = [self.orders(e, order, normalise=normalise) for e in expr]
            return tuple(sp.ImmutableMatrix(expr.rows, expr.cols, [p[k] for p in parts]) for k in range(order + 1))
        return tuple(taylor_coefficients(self.scale(expr), self.eps, order, normalise=normalise))

    def _atoms(self, expr):
        return [a for a in to_sympy(expr).free_symbols if isinstance(a, (RootSymbol, InverseSymbol))]

    def base_values(self, expr) -> dict:
        """The base-state substitution: every perturbation jet -> 0, eps -> 0, and each root or
        inverse atom -> its value at the base state (sqrt(square_0), 1/of_0).

        Parameters
        ----------
        expr : sympy expression

        Returns
        -------
        dict
            symbol -> base value, for ``xreplace``.
        """
        e = to_sympy(expr)
        syms = set(e.free_symbols)
        for a in self._atoms(e):
            syms |= (a.square if isinstance(a, RootSymbol) else a.of).free_symbols
        base = {s: sp.S.Zero for s in syms if isinstance(s, JetSymbol) and s.function in self.functions}
        base[self.eps] = sp.S.Zero
        for a in self._atoms(e):
            inner = (a.square if isinstance(a, RootSymbol) else a.of).xreplace(base)
            base[a] = sp.sqrt(inner) if isinstance(a, RootSymbol) else 1 / inner
        return base

    def first_order(self, expr, *, normalise=sp.cancel, method: str = "terms"):
        """The O(eps) part of ``expr``: sum_J (dF/du_J)|_base u_J + (dF/d eps)|_base.

        Two exact ways, giving the same result (the tests prove it):

        * ``method='terms'`` (default, fast): one pass over the terms of ``expr`` (an expanded
          polynomial in the jets, the root/inverse atoms and anything else, as the
          polynomial-mode charts produce), with the product rule per term: a perturbation jet
          factor u_J has base value 0 and first order u_J, a power u_J^k (k >= 2) contributes
          nothing, an atom power w^k has base value w_0^k and first order k w_0^(k-1) w_1 with
          w_1 = (square)_1 / (2 w_0) (root) or -w_0^2 (of)_1 (inverse), from the first order of
          what the atom stands for; a term with two factors vanishing at the base is dropped
          without being differentiated.  A factor that is none of these (e.g. 1/(a + h) or
          sin(h)) is linearized by ``method='derivatives'``.
        * ``method='derivatives'``: one partial derivative of the whole expression per
          perturbation jet, with the chain rule through root/inverse atoms (d w = d square/(2 w),
          d u = -u^2 d of), then the base-state substitution.

        Neither expands the atoms nor forms a series in eps.  The coefficient of each jet is
        normalised with ``normalise`` (default ``cancel``), then the sum.

        Parameters
        ----------
        expr : sympy expression or Matrix
        normalise : callable or None, optional
            Applied to each jet's coefficient and to the sum.
        method : {"terms", "derivatives"}, optional
            How the first order is taken (same result).

        Returns
        -------
        sympy expression or Matrix

        Examples
        --------
        >>> import sympy as sp
        >>> from symgeom.jets import unknown
        >>> x = sp.Symbol('x'); h = unknown('h', x)
        >>> P = Perturbation(('h',))
        >>> P.first_order((1 + h.shift(x)) ** 2 * h + h.shift(x) ** 3 + 1 / (1 + h.shift(x)))
        h - h_x
        """
        if isinstance(expr, sp.MatrixBase):
            return sp.ImmutableMatrix(expr.rows, expr.cols, [self.first_order(e, normalise=normalise, method=method)
                                                             for e in expr])
        e = to_sympy(expr)
        if method == "terms":
            parts = self._term_parts(e, {})
        elif method == "derivatives":
            parts = self._derivative_parts(e)
        else:
            raise PerturbationError(f"unknown first-order method {method!r}; use 'terms' or 'derivatives'")
        out = parts.pop(self.eps, sp.S.Zero)
        for j in sorted(parts, key=sp.default_sort_key):
            c = parts[j]
            c = normalise(c) if normalise else c
            out += c * j
        return normalise(out) if normalise else out

    def _is_pert(self, s) -> bool:
        return isinstance(s, JetSymbol) and s.function in self.functions

    def _derivative_parts(self, e) -> dict:
        """{u_J: (dF/du_J)|_base (chain rule through the atoms), eps: (dF/deps)|_base}, unnormalised."""
        atoms = self._atoms(e)
        base = self.base_values(e)
        jets = set(s for s in e.free_symbols if self._is_pert(s))
        for a in atoms:
            inner = a.square if isinstance(a, RootSymbol) else a.of
            jets |= {s for s in inner.free_symbols if self._is_pert(s)}
        datom = {a: sp.diff(e, a) for a in atoms}
        out = {}
        if e.has(self.eps):
            out[self.eps] = sp.diff(e, self.eps).xreplace(base)
        for j in jets:
            d = sp.diff(e, j)
            for a in atoms:
                if isinstance(a, RootSymbol):
                    da = sp.diff(a.square, j) / (2 * a)
                else:
                    da = -a**2 * sp.diff(a.of, j)
                if da != 0:
                    d = d + datom[a] * da
            out[j] = d.xreplace(base)
        return out

    def _atom_orders(self, a, cache) -> tuple:
        """(w_0, {key: coefficient of w_1}) of a root or inverse atom, from what it stands for."""
        if a not in cache:
            inner = a.square if isinstance(a, RootSymbol) else a.of
            i0 = self._term_base(inner, cache)
            i1 = self._term_parts(inner, cache)
            if isinstance(a, RootSymbol):
                a0 = sp.sqrt(i0)
                if a0 == 0:
                    raise PerturbationError(f"{a} = sqrt({a.square}) vanishes at the base state: not analytic")
                cache[a] = (a0, {k: c / (2 * a0) for k, c in i1.items()})
            else:
                if i0 == 0:
                    raise PerturbationError(f"{a} = 1/({a.of}) is singular at the base state")
                a0 = 1 / i0
                cache[a] = (a0, {k: -a0**2 * c for k, c in i1.items()})
        return cache[a]

    def _term_base(self, e, cache):
        """Base value of ``e`` (perturbation jets and eps -> 0, atoms -> their base values)."""
        reps = {s: sp.S.Zero for s in e.free_symbols if self._is_pert(s)}
        reps[self.eps] = sp.S.Zero
        for a in self._atoms(e):
            reps[a] = self._atom_orders(a, cache)[0]
        return e.xreplace(reps)

    def _factor_orders(self, f, cache) -> tuple:
        """(f_0, {key: coefficient}) of one factor of a term."""
        b, k = f.as_base_exp()
        if self._is_pert(b) or b == self.eps:
            if k == 1:
                return sp.S.Zero, {b: sp.S.One}
            if k.is_Integer and k > 1:
                return sp.S.Zero, {}
        elif isinstance(b, (RootSymbol, InverseSymbol)) and k.is_Integer:
            a0, a1 = self._atom_orders(b, cache)
            return a0**k, {key: k * a0 ** (k - 1) * c for key, c in a1.items()}
        free = f.free_symbols
        if self.eps not in free and not any(self._is_pert(s) or isinstance(s, (RootSymbol, InverseSymbol))
                                            for s in free):
            return f, {}
        return self._term_base(f, cache), self._derivative_parts(f)

    def _term_parts(self, e, cache) -> dict:
        """{key: coefficient} of the O(eps) part of ``e``, term by term (product rule)."""
        acc: dict = {}
        for term in sp.Add.make_args(e):
            orders = [self._factor_orders(f, cache) for f in sp.Mul.make_args(term)]
            zeros = [i for i, (f0, _) in enumerate(orders) if f0 == 0]
            if len(zeros) > 1:
                continue
            idx = zeros if zeros else range(len(orders))
            for i in idx:
                f1 = orders[i][1]
                if not f1:
                    continue
                rest = sp.Mul(*[f0 for k, (f0, _) in enumerate(orders) if k != i])
                for key, c in f1.items():
                    acc.setdefault(key, []).append(rest * c)
        return {key: sp.Add(*cs) for key, cs in acc.items()}

    def base(self, expr, *, normalise=sp.cancel):
        """The O(1) part (base-state value) of ``expr``.

        Parameters
        ----------
        expr : sympy expression or Matrix
        normalise : callable or None, optional
            Applied to the result.

        Returns
        -------
        sympy expression or Matrix

        Examples
        --------
        >>> import sympy as sp
        >>> from symgeom.jets import unknown
        >>> x = sp.Symbol('x'); h = unknown('h', x)
        >>> P = Perturbation(('h',))
        >>> P.base((1 + h) ** 2 + x)
        x + 1
        """
        if isinstance(expr, sp.MatrixBase):
            return sp.ImmutableMatrix(expr.rows, expr.cols, [self.base(e, normalise=normalise) for e in expr])
        c = to_sympy(expr).xreplace(self.base_values(expr))
        return normalise(c) if normalise else c

    def is_linear(self, expr) -> bool:
        """True if ``expr`` is homogeneous of degree one in the perturbation jets.

        Parameters
        ----------
        expr : sympy expression

        Returns
        -------
        bool

        Examples
        --------
        >>> import sympy as sp
        >>> from symgeom.jets import unknown
        >>> x = sp.Symbol('x'); h = unknown('h', x)
        >>> P = Perturbation(('h',))
        >>> P.is_linear(x * h.shift(x)), P.is_linear(h ** 2)
        (True, False)
        """
        e = self.scale(expr)
        return sp.cancel(sp.diff(e, self.eps, 2)) == 0 and sp.cancel(e.subs(self.eps, 0)) == 0

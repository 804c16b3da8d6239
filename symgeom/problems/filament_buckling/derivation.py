"""Euler buckling of a compressed filament in viscous fluid: the linear equation, derived.

A rod r(s, t) = (eps x, 0, s + eps^2 Z) under a compressive end load P (tension Lambda = -P) obeys
eq. reqn, zeta_perp (d_t r)_perp + zeta_par (d_t r)_par = -A r'''' + (Lambda r')'.  At O(1) the z
equation gives Lambda_0' = 0, so with the end load Lambda_0 = -P uniformly; at O(eps) the tension
perturbation drops out of the x equation (it multiplies r' = e_z), which becomes

.. math:: \\zeta_\\perp \\partial_t x = -A x'''' - P x''.

With x = f(u) e^{sigma t}, u = s/L, sigma~ = sigma zeta_perp L^4/A and pbar = P L^2/A:
f'''' + pbar f'' = -sigma~ f.  Nothing here is typed from a textbook: :class:`BucklingDerivation`
expands the rod equations with symgeom's perturbation engine and reads the operator off the
result (:class:`symgeom.linearize.LinearOperator`).

Examples
--------
>>> d = derivation()
>>> sorted(d.dimensionless_operator[0].coefficients)
[2, 4]
"""

from __future__ import annotations

from functools import cached_property, lru_cache

import sympy as sp

from ...errors import SymgeomError
from ...jets import JetSymbol, total_diff, unknown
from ...linearize import NormalMode, Perturbation, dimensionless_pencil

__all__ = ["BucklingDerivation", "derivation"]


def _dot(a, b):
    return sum(a[i] * b[i] for i in range(3))


class BucklingDerivation:
    """Linearization of eq. reqn about the straight rod under the compressive end load P.

    Examples
    --------
    >>> D = derivation()
    >>> D.tension_zeroth_order == -D.derivative(D.Lambda0)       # the O(1) z balance: Lambda_0' = 0
    True
    """

    def __init__(self):
        self.s, self.t, self.u = sp.symbols("s t u", real=True)
        self.L, self.A, self.P = sp.symbols("L A P", positive=True)
        self.zeta_perp, self.zeta_par = sp.symbols("zeta_perp zeta_par", positive=True)
        self.eps = sp.Symbol("epsilon")
        self.sigma = sp.Symbol("sigma")
        s, t = self.s, self.t
        self.x, self.Z = unknown("x", s, t, real=True), unknown("Z", s, t, real=True)
        self.Lambda0, self.Lambda1 = unknown("Lambda0", s, t, real=True), unknown("Lambda1", s, t, real=True)
        self.perturbation = Perturbation(("x", "Z"), self.eps)

    def derivative(self, expr, coord=None, n=1):
        """Total derivative along ``coord`` (default s).

        Parameters
        ----------
        expr : sympy expression or Matrix
        coord : sympy.Symbol, optional
            s (default) or t.
        n : int, optional
            The order.

        Returns
        -------
        sympy expression or Matrix
        """
        return total_diff(expr, coord if coord is not None else self.s, n)

    @cached_property
    def position(self) -> sp.Matrix:
        """r = (x, 0, s + Z), x = O(eps), Z = O(eps^2) (inextensibility)."""
        return sp.Matrix([self.x, 0, self.s + self.eps * self.Z])

    def elastic_force(self, tension) -> sp.Matrix:
        """f = -A r'''' + (Lambda r')' (eq. reqn, right-hand side; no twist).

        Parameters
        ----------
        tension : sympy expression
            Lambda (a jet of the tension, or -P + eps Lambda_1).

        Returns
        -------
        sympy.Matrix
        """
        r = self.position
        return -self.A * self.derivative(r, n=4) + self.derivative(tension * self.derivative(r))

    def drag(self) -> sp.Matrix:
        """zeta_perp (d_t r)_perp + zeta_par (d_t r)_par with d3 = r' (eq. reqn, left-hand side).

        Returns
        -------
        sympy.Matrix
        """
        r = self.position
        d3, v = self.derivative(r), self.derivative(r, self.t)
        v_par = _dot(d3, v)
        return self.zeta_perp * (v - v_par * d3) + self.zeta_par * v_par * d3

    @cached_property
    def tension_zeroth_order(self):
        """The O(1) z balance: Lambda_0' = 0 (so the end load fixes Lambda_0 = -P everywhere)."""
        residual = (self.drag() - self.elastic_force(self.Lambda0))[2]
        return sp.expand(self.perturbation.orders(residual, 0)[0])

    @cached_property
    def shape_first_order(self):
        """O(eps) of the x balance with Lambda = -P + eps Lambda_1 (the residual drag - force)."""
        tension = -self.P + self.eps * self.Lambda1
        residual = (self.drag() - self.elastic_force(tension))[0]
        first = sp.expand(self.perturbation.orders(residual, 1, normalise=sp.expand)[1])
        if any(isinstance(j, JetSymbol) and j.function == "Lambda1" for j in first.free_symbols):
            raise SymgeomError(f"the tension perturbation enters the first-order shape equation: {first}")
        return first

    @cached_property
    def dimensionless_operator(self) -> tuple:
        """(lhs, rhs, pbar): lhs f = sigma~ rhs f in u = s/L, with x = f(u) e^{sigma t},
        sigma = sigma~ A/(zeta_perp L^4) and P = pbar A/L^2."""
        sigma_t, pbar = sp.symbols("sigmatilde pbar")
        mode = NormalMode("x", {self.t: -sp.I * self.sigma}, amplitude="f")   # e^{i(-i sigma)t} = e^{sigma t}
        lhs, rhs = dimensionless_pencil(
            mode.apply(self.shape_first_order), "f", self.s, self.u, self.L,
            {self.sigma: sigma_t * self.A / (self.zeta_perp * self.L**4), self.P: pbar * self.A / self.L**2},
            sigma_t, self.L**4 / self.A)
        return lhs, rhs, pbar


@lru_cache(maxsize=1)
def derivation() -> BucklingDerivation:
    """The (cached) derivation; immutable once built.

    Returns
    -------
    BucklingDerivation
    """
    return BucklingDerivation()

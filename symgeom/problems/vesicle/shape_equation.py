"""The shape equation of an axisymmetric vesicle, derived from its energy in arc length.

The generating contour (r(s), z(s)) of a closed axisymmetric vesicle is parametrized by the arc
length s from the lower pole and the tangent angle psi(s): r' = cos psi, z' = sin psi.  With the
total curvature m = psi' + sin(psi)/r - c0 (the sum of the principal curvatures minus the
spontaneous curvature; m = 2/R - c0 on a sphere of radius R) the free energy per 2 pi is

.. math:: \\frac{F}{2\\pi} = \\int \\Big[\\frac{\\kappa}{2} r m^2 + \\sigma r - \\frac{p}{2} r^2 \\sin\\psi
          + \\gamma (r' - \\cos\\psi)\\Big] ds,

sigma and p the Lagrange multipliers of the area A = 2 pi int r ds and the volume
V = pi int r^2 sin(psi) ds, gamma(s) that of the geometric constraint r' = cos psi.  Its
Euler-Lagrange equations (computed here on jets of psi, r, gamma with
:func:`symgeom.jets.total_diff`) are solved for psi'', gamma' and r' and rewritten in m:

.. math:: \\kappa r m' = -\\tfrac{p}{2} r^2 \\cos\\psi + \\gamma \\sin\\psi, \\qquad
          \\gamma' = \\tfrac{\\kappa}{2} m^2 - \\kappa m \\frac{\\sin\\psi}{r} + \\sigma - p r \\sin\\psi,

(Seifert, Berndl & Lipowsky 1991, in their notation U = psi', the Hamiltonian of the free
contour length vanishing).  The sphere of radius R solves them when p = 2 sigma/R - kappa c0
(2 - c0 R)/R^2 (derived: :attr:`ShapeEquation.sphere_pressure`; Laplace's law at c0 = 0).

Examples
--------
>>> E = ShapeEquation()
>>> E.sphere_pressure
c_0**2*kappa/R + 2*sigma/R - 2*c_0*kappa/R**2
"""

from __future__ import annotations

from functools import cached_property, lru_cache

import sympy as sp

from ...errors import SymgeomError
from ...jets import JetSymbol, total_diff, unknown

__all__ = ["ShapeEquation", "shape_equation", "ShapeDerivationError"]


class ShapeDerivationError(SymgeomError, ArithmeticError):
    """The Euler-Lagrange equations did not take the structure the shape equation requires."""


class ShapeEquation:
    """Euler-Lagrange equations of the axisymmetric vesicle in arc length (cached properties)."""

    def __init__(self):
        self.s = sp.Symbol("s", real=True)
        self.kappa = sp.Symbol("kappa", positive=True)
        self.sigma, self.p, self.c0 = sp.symbols("sigma p c_0", real=True)
        self.psi = unknown("psi", self.s, real=True)
        self.r = unknown("r", self.s, real=True)
        self.gamma = unknown("gamma", self.s, real=True)
        self.m = sp.Symbol("m", real=True)
        self.R = sp.Symbol("R", positive=True)

    @cached_property
    def lagrangian(self):
        """kappa/2 r m^2 + sigma r - p/2 r^2 sin psi + gamma (r' - cos psi), m = psi' + sin psi/r - c0."""
        psi, r, g, s = self.psi, self.r, self.gamma, self.s
        m = psi.shift(s) + sp.sin(psi) / r - self.c0
        return (self.kappa / 2 * r * m**2 + self.sigma * r - self.p / 2 * r**2 * sp.sin(psi)
                + g * (r.shift(s) - sp.cos(psi)))

    def _euler_lagrange(self, name):
        L = self.lagrangian
        out = sp.S.Zero
        for j in (x for x in L.free_symbols if isinstance(x, JetSymbol) and x.function == name):
            term = sp.diff(L, j)
            out += (-1) ** j.orders[0] * total_diff(term, self.s, j.orders[0])
        return sp.expand(out)

    @cached_property
    def euler_lagrange(self) -> dict:
        """The Euler-Lagrange expressions of psi, r and gamma."""
        return {n: self._euler_lagrange(n) for n in ("psi", "r", "gamma")}

    @cached_property
    def first_order_system(self) -> dict:
        """{psi': ..., m': ..., r': ..., gamma': ...} in the variables psi, m, r, gamma (kappa, sigma, p, c0).

        Derived: the Euler-Lagrange equations are solved for psi'', r', gamma'; m' = D_s m is then
        evaluated on them and psi' = m + c0 - sin(psi)/r substituted.
        """
        s, psi, r, g = self.s, self.psi, self.r, self.gamma
        psi1, psi2, r1, g1 = psi.shift(s), psi.shift(s, 2), r.shift(s), g.shift(s)
        EL = self.euler_lagrange
        sol = sp.solve([EL["psi"], EL["r"], EL["gamma"]], [psi2, g1, r1], dict=True)
        if len(sol) != 1:
            raise ShapeDerivationError("the Euler-Lagrange equations do not determine psi'', gamma', r'")
        sol = sol[0]
        m_expr = psi1 + sp.sin(psi) / r - self.c0
        dm = total_diff(m_expr, s).xreplace({psi2: sol[psi2], r1: sol[r1]})
        back = {psi1: self.m + self.c0 - sp.sin(psi) / r}
        out = {"psi": self.m + self.c0 - sp.sin(psi) / r,
               "m": sp.simplify(sp.expand(dm.xreplace(back))),
               "r": sol[r1].xreplace(back),
               "gamma": sp.expand(sp.simplify(sol[g1].xreplace(back)))}
        names = {psi: sp.Symbol("psi"), r: sp.Symbol("r"), g: sp.Symbol("gamma")}
        return {k: v.xreplace(names) for k, v in out.items()}

    @cached_property
    def sphere_pressure(self):
        """p for which the sphere psi = s/R, r = R sin(s/R) solves the system (with its gamma(s))."""
        F = self.first_order_system
        psi_, r_, g_, s = sp.Symbol("psi"), sp.Symbol("r"), sp.Symbol("gamma"), self.s
        R = self.R
        m_sph = 2 / R - self.c0
        on = {psi_: s / R, r_: R * sp.sin(s / R), self.m: m_sph}
        # m' = 0 on the sphere fixes gamma(s); gamma' = its derivative then fixes p
        gsol = sp.solve(F["m"].xreplace(on), g_)
        if len(gsol) != 1:
            raise ShapeDerivationError("the sphere does not fix gamma")
        gam = sp.simplify(gsol[0])
        res = sp.simplify(sp.diff(gam, s) - F["gamma"].xreplace({**on, g_: gam}))
        psol = sp.solve(res, self.p)
        if len(psol) != 1:
            raise ShapeDerivationError(f"the sphere does not fix p: residual {res}")
        return sp.expand(psol[0]).collect(self.sigma)


@lru_cache(maxsize=1)
def shape_equation() -> ShapeEquation:
    """A shared :class:`ShapeEquation`."""
    return ShapeEquation()

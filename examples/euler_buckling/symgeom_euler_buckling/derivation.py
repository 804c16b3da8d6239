"""Euler buckling derived with symgeom: rod statics, linearization, end conditions, characteristic equations.

The filament is an inextensible Kirchhoff rod of bending modulus A and length L, straight along
x and compressed by an end load P along its axis.  Everything below is derived by symgeom's
public machinery, nothing is typed in:

1. **Configuration.**  The rod bends in the (x, y) plane; its transverse displacement h(s) is an
   unknown function of the arclength s (:func:`symgeom.jets.unknown`), so the tangent is
   d_3 = r' = (sqrt(1 - h'^2), h', 0) exactly (inextensible), with d_2 = e_z and d_1 = d_2 x d_3.
   :meth:`symgeom.mechanics.rod.DirectorFrame.from_matrix` checks the triad is orthonormal and
   right-handed.
2. **Statics.**  :class:`symgeom.mechanics.rod.RodStatics` with the Kirchhoff energy
   (:func:`symgeom.mechanics.rod.kirchhoff`) gives the moment M = M_a d_a (M_a = dE/dOmega_a) and
   the force F = d_3 x M' + Lambda_F d_3 that solves the moment balance; F(s) is the force the
   part beyond s exerts on the part before it, Lambda_F = F . d_3 the tension.  With no force
   per length on the rod, equilibrium is F' = 0.
3. **Linearization.**  About the straight rod under compression, Lambda_F = -P + lambda(s);
   :class:`symgeom.linearize.Perturbation` takes the first order in h and lambda.  The
   transverse component of F' = 0 is the buckling equation A h'''' + P h'' = 0 and the axial one
   lambda' = 0 (the compression stays P along the rod).
4. **End conditions** are the first orders of what an end support fixes (the boundary terms of
   the virtual work, :mod:`symgeom.mechanics.rod_variation`: F(L) = F_ext(L), M(L) = M_ext(L)):
   the position r . e_y = h, the tangent d_3 . e_y, the bending moment M . e_z and the transverse
   force F . e_y.  A clamped end fixes position and tangent; a hinged end fixes the position and
   carries no moment; a free end carries no moment and, its load -P e_x staying along the axis,
   no transverse force.
5. **Characteristic equations.**  In xi = s/L and p = P L^2/A the equation is
   h'''' + p h'' = 0.  Its characteristic polynomial (:class:`symgeom.linearize.NormalMode`,
   h = e^{i q xi}) gives the roots q = 0 (double) and q = +-sqrt(p), hence four solutions
   xi^j e^{i q xi}; they are recombined into the fundamental system y_k with y_k^(j)(0) = delta_jk
   (regular at p = 0, so the characteristic determinant has no spurious root there).  The four
   end conditions applied to sum_k c_k y_k give a 4 x 4 matrix; its determinant D(p) vanishes at
   the loads where a bent equilibrium exists, the lowest being the critical load.

Examples
--------
>>> equation = buckling_equation()
>>> sorted(equation.coefficients.items(), key=str)
[(2, P), (4, A)]
>>> end_conditions()["free"]
(h_xi_xi, h_xi*p + h_xi_xi_xi)
>>> characteristic_determinant("hinged", "hinged")
-sin(sqrt(p))/sqrt(p)
"""

from __future__ import annotations

from functools import lru_cache

import sympy as sp

from symgeom.jets import JetSymbol, unknown
from symgeom.linearize import LinearOperator, NormalMode, Perturbation
from symgeom.mechanics.rod import S, DirectorFrame, RodStatics, kirchhoff

__all__ = ["A", "P", "L", "XI", "LOAD", "END_TYPES", "END_PAIRS", "statics", "linearized", "buckling_equation",
           "axial_equation", "end_quantities", "dimensionless", "end_conditions", "fundamental_system",
           "characteristic_matrix", "characteristic_determinant"]

#: bending modulus, compressive end load and length of the rod
A = sp.Symbol("A", positive=True)
P = sp.Symbol("P", positive=True)
L = sp.Symbol("L", positive=True)
#: the dimensionless arclength s/L and load P L^2/A
XI = sp.Symbol("xi", real=True)
LOAD = sp.Symbol("p", positive=True)

_H = unknown("h", S)                 # transverse displacement h(s)
_LAM = unknown("lam", S)             # perturbation of the tension, Lambda_F = -P + lam

#: what each kind of end fixes: the two quantities that vanish there (see :func:`end_quantities`)
END_TYPES = {
    "clamped": ("position", "tangent"),
    "hinged": ("position", "moment"),
    "free": ("moment", "transverse_force"),
}
#: the end pairs (end at xi = 0, end at xi = 1) whose critical loads the problem computes
END_PAIRS = (("hinged", "hinged"), ("clamped", "free"), ("clamped", "clamped"), ("clamped", "hinged"))


@lru_cache(maxsize=1)
def statics() -> RodStatics:
    """Moment and force of the planar Kirchhoff rod whose transverse displacement is h(s).

    Returns
    -------
    symgeom.mechanics.rod.RodStatics
        On the frame d_1 = (-h', sqrt(1 - h'^2), 0), d_2 = e_z, d_3 = (sqrt(1 - h'^2), h', 0)
        (checked orthonormal and right-handed when built), with the energy
        A/2 (Omega_1^2 + Omega_2^2) + C/2 Omega_3^2; its tension is the unknown jet ``LambdaF``.
    """
    hs = _H.shift(S)
    c = sp.sqrt(1 - hs**2)
    frame = DirectorFrame.from_matrix(sp.Matrix([[-hs, 0, c], [c, 0, hs], [0, 1, 0]]), S, None,
                                      name="planar-graph")
    return RodStatics(kirchhoff(A=A), frame)


def _compressed(expr):
    """``expr`` with the tension Lambda_F = -P + lam (and its s-derivatives those of lam)."""
    tension = statics().tension
    reps = {tension: -P + _LAM}
    for k in range(1, 6):
        reps[tension.shift(S, k)] = _LAM.shift(S, k)
    return expr.xreplace(reps)


@lru_cache(maxsize=1)
def linearized() -> dict:
    """First-order fields about the straight rod under the compression P.

    Returns
    -------
    dict
        ``force``, ``moment``, ``tangent`` and ``force_density`` (3 x 1 matrices, first order in
        h and lam), ``base_force`` (the zeroth order of F, -P e_x) and ``twisting_moment``
        (m = d_3 . M', exact).
    """
    st = statics()
    pert = Perturbation(("h", "lam"))
    force = _compressed(st.force)
    return {"force": pert.first_order(force), "base_force": pert.base(force),
            "moment": pert.first_order(st.moment), "tangent": pert.first_order(sp.Matrix(st.frame.d3)),
            "force_density": pert.first_order(_compressed(st.force_density)),
            "twisting_moment": sp.simplify(st.twisting_moment)}


def buckling_equation() -> LinearOperator:
    """The transverse force balance -(F')_y = 0 at first order, as an operator on h(s).

    Returns
    -------
    symgeom.linearize.LinearOperator
        Coefficients {4: A, 2: P}: A h'''' + P h'' = 0.
    """
    return LinearOperator(-linearized()["force_density"][1], "h", S)


def axial_equation():
    """The axial force balance (F')_x = 0 at first order: lam' (so lam is constant)."""
    return linearized()["force_density"][0]


def end_quantities() -> dict:
    """The first-order quantities an end support can fix, in the jets of h(s).

    Returns
    -------
    dict
        ``position`` h (the displacement r . e_y), ``tangent`` d_3 . e_y, ``moment`` M . e_z and
        ``transverse_force`` F . e_y.
    """
    lin = linearized()
    return {"position": _H, "tangent": lin["tangent"][1], "moment": lin["moment"][2],
            "transverse_force": lin["force"][1]}


def dimensionless(expr):
    """``expr`` (linear in the jets of h(s)) in xi = s/L and p = P L^2/A, divided by its leading coefficient.

    h(s) = L h(xi) makes the k-th jet L^(1 - k) h_xi...; P = p A/L^2.  The result is monic in its
    highest derivative and free of A and L.

    Raises
    ------
    TypeError
        If ``expr`` is not a SymPy expression.
    ValueError
        If it contains no jet of h, or A or L survive (it is not a function of p alone).
    """
    if not isinstance(expr, sp.Expr):
        raise TypeError(f"dimensionless needs a sympy expression, got {type(expr).__name__}")
    hx = unknown("h", XI)
    jets = [j for j in expr.free_symbols if isinstance(j, JetSymbol) and j.function == "h"]
    if not jets:
        raise ValueError(f"{expr} contains no jet of h")
    reps = {j: L ** (1 - j.orders[0]) * hx.shift(XI, j.orders[0]) for j in jets}
    reps[P] = LOAD * A / L**2
    e = sp.expand(expr.xreplace(reps))
    lead = e.coeff(hx.shift(XI, max(j.orders[0] for j in jets)))
    out = sp.expand(sp.cancel(e / lead))
    if out.free_symbols & {A, L}:
        raise ValueError(f"{expr} is not a function of p = P L^2/A alone: {out}")
    return out


@lru_cache(maxsize=1)
def end_conditions() -> dict:
    """The two dimensionless conditions of each kind of end (:data:`END_TYPES`), in the jets of h(xi)."""
    q = end_quantities()
    return {kind: tuple(dimensionless(q[name]) for name in names) for kind, names in END_TYPES.items()}


def _apply(coefficients: dict, y):
    """sum_k p_k y^(k) for an operator's coefficients {k: p_k} and a function y(xi)."""
    return sum(c * sp.diff(y, XI, k) for k, c in coefficients.items())


@lru_cache(maxsize=1)
def fundamental_system() -> tuple:
    """The solutions y_0..y_3 of the dimensionless buckling equation with y_k^(j)(0) = delta_jk.

    Built from the roots of the characteristic polynomial of :func:`buckling_equation` (in xi,
    p); each is checked to solve the equation exactly.

    Returns
    -------
    tuple of sympy expressions in xi and p

    Raises
    ------
    ArithmeticError
        If a constructed solution does not satisfy the equation or the initial conditions.
    """
    eq = dimensionless(buckling_equation().expr)
    op = LinearOperator(eq, "h", XI).coefficients
    q = sp.Symbol("q")
    amplitude = sp.Symbol("hhat")
    chi = sp.Poly(sp.cancel(NormalMode("h", {XI: q}, "hhat").apply(eq) / amplitude), q)
    roots = sorted(sp.roots(chi).items(), key=lambda r: sp.default_sort_key(r[0]))
    basis = [XI**j * sp.exp(sp.I * r * XI) for r, mult in roots for j in range(mult)]
    n = len(basis)
    if n != chi.degree():
        raise ArithmeticError(f"found {n} solutions of an equation of order {chi.degree()}")
    w0 = sp.Matrix(n, n, lambda i, k: sp.diff(basis[k], XI, i).subs(XI, 0))
    ys = tuple(sp.simplify(sp.expand(y.rewrite(sp.cos))) for y in sp.Matrix([basis]) * w0.inv())
    for k, y in enumerate(ys):
        if sp.simplify(_apply(op, y)) != 0:
            raise ArithmeticError(f"y_{k} = {y} does not solve {eq} = 0")
        if [sp.simplify(sp.diff(y, XI, j).subs(XI, 0)) for j in range(n)] != [int(j == k) for j in range(n)]:
            raise ArithmeticError(f"y_{k} = {y} misses its initial conditions")
    return ys


def _evaluate(condition, y, at):
    """The end condition (linear in the jets of h(xi)) on the function y, at xi = at."""
    jets = [j for j in condition.free_symbols if isinstance(j, JetSymbol) and j.function == "h"]
    return condition.xreplace({j: sp.diff(y, XI, j.orders[0]) for j in jets}).subs(XI, at)


def characteristic_matrix(left: str, right: str) -> sp.Matrix:
    """The conditions of the ``left`` end (xi = 0) and the ``right`` end (xi = 1) on y_0..y_3.

    Parameters
    ----------
    left, right : {"clamped", "hinged", "free"}

    Returns
    -------
    sympy.Matrix
        4 x 4, row j = condition j, column k = its value on y_k; a bent equilibrium
        h = sum_k c_k y_k exists where the matrix is singular.
    """
    conds = end_conditions()
    for end in (left, right):
        if end not in conds:
            raise ValueError(f"unknown end {end!r}; known: {', '.join(conds)}")
    rows = [(c, 0) for c in conds[left]] + [(c, 1) for c in conds[right]]
    return sp.Matrix([[_evaluate(c, y, at) for y in fundamental_system()] for c, at in rows])


@lru_cache(maxsize=None)
def characteristic_determinant(left: str, right: str):
    """The determinant D(p) of :func:`characteristic_matrix`, simplified; its lowest positive root
    is the critical load P_c L^2/A of the end pair."""
    return sp.simplify(characteristic_matrix(left, right).det())

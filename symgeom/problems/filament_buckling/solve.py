"""Growth rates and critical loads of a compressed filament, on the derived operator.

The operator of :mod:`.derivation`, f'''' + pbar f'' = -sigma~ f on u in [0, 1], is discretised by
the ultraspherical method (:class:`symgeom.numerics.evp.PolyOdeEvp`) with the end conditions of
each pinned end: hinged f = f'' = 0, clamped f = f' = 0 (the load is applied through the supports;
one end slides axially, :mod:`symgeom.problems.rft_filament`).  Two problems on the same operator:

* :func:`growth_rates` -- sigma~ at a given load: the bending modes, unstable when sigma~ > 0;
* :func:`critical_loads` -- the loads pbar_n at which mode n is marginal (sigma~ = 0): the
  eigenvalues of f'''' = pbar (-f''), so the n-th buckling load of any end pair, not only the first.

Examples
--------
>>> round(float(critical_loads(("hinged", "hinged"))[0]) / 3.141592653589793**2, 10)
1.0
"""

from __future__ import annotations

from functools import lru_cache

import numpy as np
import sympy as sp

from ...errors import SymgeomError
from ...numerics.evp import BoundaryCondition, PolyOdeEvp
from .derivation import derivation

__all__ = ["PINNED_ENDS", "growth_rates", "critical_loads", "boundary_conditions", "COEFFICIENTS"]

PINNED_ENDS = ("clamped", "hinged")
"""End conditions a compressed filament is held by (the load acts through them)."""

COEFFICIENTS = 48
"""Chebyshev coefficients (the first ten loads converge to ~1e-12 from n = 40 on)."""

_ORDERS = {"clamped": (0, 1), "hinged": (0, 2)}


def boundary_conditions(ends) -> tuple:
    """The four boundary conditions of a (base, tip) pair of pinned ends.

    Parameters
    ----------
    ends : tuple of str
        (base, tip), each ``clamped`` or ``hinged``.

    Returns
    -------
    tuple of BoundaryCondition
    """
    base, tip = ends
    bad = [e for e in (base, tip) if e not in _ORDERS]
    if bad:
        raise SymgeomError(f"a compressed filament is held at both ends ({', '.join(PINNED_ENDS)}); got {bad[0]!r}")
    return tuple(BoundaryCondition(0, k) for k in _ORDERS[base]) + tuple(BoundaryCondition(1, k) for k in _ORDERS[tip])


@lru_cache(maxsize=1)
def _operator_parts():
    """Power coefficients (in u) of the derived operator: the pbar^0 and pbar^1 parts, and the rhs."""
    lhs, rhs, pbar = derivation().dimensionless_operator
    u = derivation().u
    order = max(lhs.coefficients)

    def powers(expr):
        poly = sp.Poly(sp.expand(expr), u)
        return tuple(float(c) for c in reversed(poly.all_coeffs()))
    coefficients = [sp.expand(lhs.coefficients.get(k, 0)) for k in range(order + 1)]
    if any(sp.Poly(c, pbar).degree() > 1 for c in coefficients if c != 0):
        raise SymgeomError("the buckling operator is not affine in the load")
    parts = tuple(tuple(powers(c.coeff(pbar, m)) if c != 0 else () for c in coefficients) for m in (0, 1))
    right = tuple(powers(rhs.coefficients.get(k, 0)) if rhs.coefficients.get(k, 0) != 0 else ()
                  for k in range(order + 1))
    return parts[0], parts[1], right


def _combine(a, b, w):
    n = max(len(a), len(b))
    return tuple(np.pad(np.asarray(a, float), (0, n - len(a))) + w * np.pad(np.asarray(b, float), (0, n - len(b))))


def growth_rates(pbar: float, ends=("hinged", "hinged"), n: int = COEFFICIENTS, modes: int = 6) -> np.ndarray:
    """The ``modes`` largest growth rates sigma~ = sigma zeta_perp L^4/A at the load pbar = P L^2/A.

    Parameters
    ----------
    pbar : float
        P L^2/A (compression positive).
    ends : tuple of str
    n : int
        Chebyshev coefficients.
    modes : int

    Returns
    -------
    numpy.ndarray
        Real, descending (sigma~ > 0: the mode grows).
    """
    zero, one, right = _operator_parts()
    lhs = tuple(_combine(a, b, float(pbar)) for a, b in zip(zero, one))
    ev = PolyOdeEvp(lhs, right, boundary_conditions(ends)).eigenvalues(int(n))
    ev = ev[np.abs(ev.imag) < 1e-8 * np.maximum(1.0, np.abs(ev.real))].real
    return np.sort(ev)[::-1][:modes]


def critical_loads(ends=("hinged", "hinged"), n: int = COEFFICIENTS, modes: int = 6) -> np.ndarray:
    """The loads pbar_1 < pbar_2 < ... at which mode 1, 2, ... is marginal (sigma~ = 0).

    Parameters
    ----------
    ends : tuple of str
    n : int
    modes : int

    Returns
    -------
    numpy.ndarray
        P_n L^2/A, ascending; the first is Euler's critical load.
    """
    zero, one, _ = _operator_parts()
    # at sigma~ = 0: (pbar^0 part) f = pbar * (-(pbar^1 part)) f
    minus_one = tuple(tuple(-c for c in coeffs) for coeffs in one)
    ev = PolyOdeEvp(zero, minus_one, boundary_conditions(ends)).eigenvalues(int(n))
    ev = ev[(np.abs(ev.imag) < 1e-8 * np.maximum(1.0, np.abs(ev.real))) & (ev.real > 0)].real
    return np.sort(ev)[:modes]

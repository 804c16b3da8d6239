"""Numerically robust tube functions (Sec. IV E): the dynamical factor Lambda/a and the growth rate.

:func:`dynamical_factor` evaluates ``generated/tube.py`` (emitted by ``symgeom generate`` from the
derived Stokes solution; this module supplies its exact series coefficients), and
:func:`growth_rate` combines it with :func:`elastic_factor`.  With x = q a and I_n, K_n modified
Bessel functions at x,

    Lambda/a = -(1/2) N_I N_K / D,
    N_I = x (I_0^2 - I_1^2) - 2 I_0 I_1,  N_K = x (K_0^2 - K_1^2) + 2 K_0 K_1,
    D   = I_1 K_1 + I_0 K_0 + x (I_1 K_0 - I_0 K_1)

(derived in :mod:`symgeom.problems.tube.stokes`), and the growth rate (eq. polygrowth)

    lambda mu a^2 / kappa = -(x^4 + pbar x^2 + 1 - pbar) / (2 + (a/Lambda)(a/l_SD)).

Evaluation (relative error <= 1e-12 on x in [1e-8, 1e4], tested against mpmath at 50 digits):

* 2 < x < 30: exponentially scaled Bessel functions (``scipy.special.ive``/``kve``); every
  product I_m K_n is a product ive*kve (the exponentials cancel), and N_I N_K = e^{2x} e^{-2x}
  (...) likewise, so nothing overflows; the cancellations cost at most a factor ~2x.
* x <= 2: N_I = x (-y/2 + ...) (y = x^2/4) cancels like 8/x^2 in floating point; it is summed
  from its exact power series in y (rational coefficients from the series of I_0, I_1); N_K and
  D are evaluated directly (condition <= 8).
* x >= 30: the Hankel asymptotic series of i_n = e^{-x} I_n, k_n = e^{x} K_n are combined exactly
  (rational arithmetic) into Lambda/a = R(1/x)/(4x) with R(0) = 1, summed to 30 terms
  (truncation error < 1e-17 at x = 30; exponentially small e^{-2x} terms of I_n are below 1e-26).

Examples
--------
>>> import numpy as np
>>> float(np.round(dynamical_factor(1.0), 12))
0.067999885468
>>> abs(float(growth_rate(1e4, 3.0, np.inf) / (-(1e16 + 3e8 - 2) / 2)) - 1) < 1e-15
True
"""

from __future__ import annotations

from fractions import Fraction
from functools import lru_cache
from math import factorial

import numpy as np

__all__ = ["dynamical_factor", "growth_rate", "elastic_factor", "SMALL_X", "LARGE_X"]

SMALL_X = 2.0
LARGE_X = 30.0
_NSERIES = 40
_NASYM = 30


@lru_cache(maxsize=1)
def _ni_series() -> np.ndarray:
    """Coefficients n_k with N_I = x sum_k n_k y^k, y = x^2/4 (exact, then rounded)."""
    M = _NSERIES + 1
    i0 = [Fraction(1, factorial(k) ** 2) for k in range(M)]                   # I0 = sum i0_k y^k
    i1 = [Fraction(1, factorial(k) * factorial(k + 1)) for k in range(M)]     # I1 = (x/2) sum i1_k y^k

    def mul(a, b):
        return [sum(a[j] * b[k - j] for j in range(k + 1)) for k in range(M)]
    i00, i11, i01 = mul(i0, i0), mul(i1, i1), mul(i0, i1)
    # x (I0^2 - I1^2) - 2 I0 I1 = x [I00 - y I11 - I01]
    n = [i00[k] - (i11[k - 1] if k else 0) - i01[k] for k in range(M)]
    if n[0] != 0:
        raise ArithmeticError("N_I series: constant term must vanish")
    return np.array([float(c) for c in n])


def _hankel(nu: int, M: int):
    """a_k(nu) of the Hankel expansions: a_k = prod_{j=1..k} (4 nu^2 - (2j-1)^2) / (k! 8^k)."""
    out, c = [Fraction(1)], Fraction(1)
    for k in range(1, M):
        c = c * (4 * nu * nu - (2 * k - 1) ** 2) / (k * 8)
        out.append(c)
    return out


@lru_cache(maxsize=1)
def _asym_series() -> np.ndarray:
    """Coefficients r_k of R(t) = sum r_k t^k, Lambda/a = R(1/x)/(4x) for large x (exact, then rounded)."""
    M = _NASYM + 3
    a0, a1 = _hankel(0, M), _hankel(1, M)
    A0 = [(-1) ** k * a0[k] for k in range(M)]      # sqrt(2 pi x) e^{-x} I_n
    A1 = [(-1) ** k * a1[k] for k in range(M)]
    B0, B1 = a0, a1                                  # sqrt(2x/pi) e^{x} K_n

    def mul(a, b):
        return [sum(a[j] * b[k - j] for j in range(k + 1)) for k in range(M)]

    def shift(a, s):          # multiply by t^s (s may be negative if the low terms vanish)
        if s >= 0:
            return [Fraction(0)] * s + a[: M - s]
        if any(a[:-s]):
            raise ArithmeticError("series shift: low-order terms do not vanish")
        return a[-s:] + [Fraction(0)] * (-s)

    def add(*ss):
        return [sum(v) for v in zip(*ss)]

    def neg(a):
        return [-v for v in a]
    two = lambda a: [2 * v for v in a]
    PI = add(mul(A0, A0), neg(mul(A1, A1)), neg(shift(two(mul(A0, A1)), 1)))
    PK = add(mul(B0, B0), neg(mul(B1, B1)), shift(two(mul(B0, B1)), 1))
    PD = add(mul(A1, B1), mul(A0, B0), shift(add(mul(A1, B0), neg(mul(A0, B1))), -1))
    num = neg(mul(shift(PI, -1), shift(PK, -1)))     # -PI PK / t^2
    # R = num / PD by series division
    R = []
    for k in range(M - 3):
        R.append((num[k] - sum(R[j] * PD[k - j] for j in range(k))) / PD[0])
    if R[0] != 1:
        raise ArithmeticError("asymptotic series: R(0) must be 1")
    return np.array([float(c) for c in R[:_NASYM]])


@lru_cache(maxsize=1)
def _generated():
    from ...codegen import load
    return load("tube")


def dynamical_factor(qa):
    """Lambda/a as a function of q a (vectorized; qa > 0), evaluated by ``generated/tube.py``.

    The generated module holds the derived scaled factors N_I, N_K, Den and the three branches
    described above, with the series coefficients of this module.

    Parameters
    ----------
    qa : float or array_like
        Dimensionless wavenumber q a > 0.

    Returns
    -------
    numpy.ndarray or float

    Examples
    --------
    >>> abs(float(dynamical_factor(1e-8) / 1.25e-17) - 1) < 1e-12
    True
    """
    return _generated().dynamical_factor(qa)


def elastic_factor(qa, pbar):
    """E(q) a^4/kappa = x^4 + pbar (x - 1)(x + 1) + 1, evaluated by ``generated/tube.py`` (the derived E of
    :class:`symgeom.problems.tube.linear.TubeLinearization`, its pbar coefficient factored: no
    cancellation near qa = 1).

    Parameters
    ----------
    qa : float or array_like
        Dimensionless wavenumber q a.
    pbar : float or array_like
        Dimensionless tension gamma a^2/kappa.

    Returns
    -------
    numpy.ndarray

    Examples
    --------
    >>> float(elastic_factor(0.5, 3.0))
    -1.1875
    """
    return _generated().elastic_factor(x=np.asarray(qa, dtype=float), pbar=np.asarray(pbar, dtype=float), c0a=0.0)


def growth_rate(qa, pbar, lsd_over_a):
    """lambda mu a^2/kappa (eq. polygrowth), vectorized; ``lsd_over_a = numpy.inf`` allowed.

    The generated branched function of ``generated/tube.py``: the derived growth rate with E(q) and the
    dynamical factor Lambda/a (:func:`dynamical_factor`); ValueError unless lsd_over_a > 0.

    Parameters
    ----------
    qa : float or array_like
        Dimensionless wavenumber q a > 0.
    pbar : float or array_like
        Dimensionless tension gamma a^2/kappa.
    lsd_over_a : float
        Saffman-Delbrueck length over radius, mu/(eta a) (``numpy.inf``: no solvent).

    Returns
    -------
    numpy.ndarray or float

    Examples
    --------
    >>> float(growth_rate(0.5, 3.0, np.inf))
    0.59375
    """
    return _generated().growth_rate(qa, pbar, lsd_over_a)

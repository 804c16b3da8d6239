# generated — regenerate with `symgeom generate`; do not edit by hand.
# provenance: symgeom 0.1.0, SymPy 1.14.0, template tube_module.j2
# spec signature: 14a45d1fd002a008a5c1936cf6d445806aa72f644afee10e8379eb8aee6715bd
# content signature: 2d688ad7928ba4d8d70551bbf28935b215330019e6ccc1c25ff4ff8d9707d1b7
"""Pearling and buckling of a tubular polymersome: dynamical factor and growth rate (generated from symgeom's Stokes solution and linearization).

dynamical_factor(qa) = Lambda/a and growth_rate(qa, pbar, lsd_over_a) = lambda mu a^2/kappa,
vectorized, with lsd_over_a = numpy.inf allowed. The naive Bessel formula overflows for qa >
~700 and cancels for small qa: the evaluation uses scaled Bessel functions, the exact power
series of N_I for qa <= 2 and the asymptotic series for qa >= 30.

Review: T. R. Powers, Rev. Mod. Phys. 82, 1607 (2010), Sec. IV E, eq. (polygrowth).

Functions
---------
dynamical_factor_parts
    Scaled factors of Lambda/a = N_I N_K / Den (derived axisymmetric Stokes flow inside and
    outside the tube, no slip at rho = a). Eq. ((unlabelled, after gispk)).
growth_rate_kernel
    Growth rate lambda mu a^2/kappa from E(q) and the dynamical factor, as derived by
    symgeom.stability.tube_linear. Eq. (polygrowth).

Conventions
-----------
Every function takes keyword-only arguments that broadcast against each other like NumPy
arrays (any shape), converts them to float64, or to complex128 if any is complex, and returns
arrays of the broadcast shape (several outputs: a named tuple of arrays).  Non-finite inputs are
not rejected by default: nan and inf propagate elementwise through IEEE arithmetic; pass
``check_finite=True`` to get a ValueError naming the offending arguments instead.  Complex inputs
use the principal branch of the square root.  This module imports numpy, scipy.special and the shared runtime
``symgeom.generated.runtime`` only (numba lazily, for the ``*_fast`` functions, if installed).
"""

import numpy as np
from scipy import special

from symgeom.generated import runtime as _rt

__all__ = ["dynamical_factor", "growth_rate", "dynamical_factor_parts", "DynamicalFactorParts", "growth_rate_kernel", ]

SIGNATURE = "14a45d1fd002a008a5c1936cf6d445806aa72f644afee10e8379eb8aee6715bd"

# ---------------------------------------------------------------------------------------------
# dynamical_factor_parts: pointwise, eq. (unlabelled, after gispk); signature 62a7ec4b8bdd8c006a94819b66f753bda8a9b8d62950c81341f6b21af7f764e2
# flops per point: add 9, mul 21, div 0, sqrt 0, call 0; total 30; 7 common subexpressions

class DynamicalFactorParts(tuple):
    """Outputs of :func:`dynamical_factor_parts`: ``N_I``, ``N_K``, ``Den``."""

    __slots__ = ()
    _fields = ("N_I", "N_K", "Den", )

    def __new__(cls, N_I, N_K, Den):
        return tuple.__new__(cls, (N_I, N_K, Den, ))

    def __repr__(self):
        return "DynamicalFactorParts(" + ", ".join(f"{n}={v!r}" for n, v in zip(self._fields, self)) + ")"

    def _asdict(self):
        return dict(zip(self._fields, self))

    @property
    def N_I(self):
        """exp(-2x) x (I_0^2 - I_1^2) - 2 I_0 I_1 (scaled numerator factor) [1]"""
        return self[0]

    @property
    def N_K(self):
        """exp(2x) [x (K_0^2 - K_1^2) + 2 K_0 K_1] (scaled numerator factor) [1]"""
        return self[1]

    @property
    def Den(self):
        """the denominator (no exponential) [1]"""
        return self[2]

_ARGS_dynamical_factor_parts = ("x", "i0", "i1", "k0", "k1", )


def dynamical_factor_parts(*, x, i0, i1, k0, k1, check_finite=False):
    """Scaled factors of Lambda/a = N_I N_K / Den (derived axisymmetric Stokes flow inside and
    outside the tube, no slip at rho = a).

    Review eq. ((unlabelled, after gispk)).

    Parameters
    ----------
    x : array_like
        x = q a [1] (field).
    i0 : array_like
        exp(-x) I_0(x) [1] (field).
    i1 : array_like
        exp(-x) I_1(x) [1] (field).
    k0 : array_like
        exp(x) K_0(x) [1] (field).
    k1 : array_like
        exp(x) K_1(x) [1] (field).
    check_finite : bool, default False
        Raise ValueError naming the arguments that contain nan or inf.  Otherwise non-finite
        values propagate elementwise (IEEE arithmetic) and give nan/inf at those points.

    Returns
    -------
    DynamicalFactorParts
        Named tuple of arrays of the broadcast shape (float64, or complex128 for complex input):
        ``N_I``: exp(-2x) x (I_0^2 - I_1^2) - 2 I_0 I_1 (scaled numerator factor) [1].
        ``N_K``: exp(2x) [x (K_0^2 - K_1^2) + 2 K_0 K_1] (scaled numerator factor) [1].
        ``Den``: the denominator (no exponential) [1].

    Raises
    ------
    TypeError
        A missing or unknown keyword, or a non-numeric argument.
    ValueError
        Arguments whose shapes do not broadcast (named in the message); non-finite values with
        ``check_finite=True``.

    Examples
    --------
    >>> round(float(dynamical_factor_parts(x=0.1, i0=-0.2, i1=0.3, k0=-0.4, k1=0.5).N_I), 10)
    0.115
    """
    (x, i0, i1, k0, k1, ), _shape, _dtype = _rt.prepare(
        "dynamical_factor_parts", _ARGS_dynamical_factor_parts, (x, i0, i1, k0, k1, ), check_finite)
    _c0 = i0*i1
    _c1 = i1*i1
    _c2 = _c1*x
    _c3 = i0*i0
    _c4 = k0*k1
    _c5 = k0*k0
    _c6 = k1*k1
    return DynamicalFactorParts(_rt.finish(-2*_c0 - _c2 + _c3*x, _shape, _dtype, False), _rt.finish(2*_c4 + _c5*x - _c6*x, _shape, _dtype, False), _rt.finish(2*x*(-_c0*_c5 - _c0*_c6 - _c1*_c4 - _c2*_c5 - _c3*_c4 + _c3*_c6*x), _shape, _dtype, False), )

# ---------------------------------------------------------------------------------------------
# growth_rate_kernel: pointwise, eq. polygrowth; signature 63a8eb09d2f716be481ea567d856f0e167885d6e1065570b0d98ef334fa8539e
# flops per point: add 4, mul 7, div 1, sqrt 0, call 0; total 12; 0 common subexpressions

_ARGS_growth_rate_kernel = ("x", "pbar", "Lambda_a", "inv_l", )


def growth_rate_kernel(*, x, pbar, Lambda_a, inv_l, check_finite=False):
    """Growth rate lambda mu a^2/kappa from E(q) and the dynamical factor, as derived by
    symgeom.stability.tube_linear.

    Review eq. (polygrowth).

    Parameters
    ----------
    x : array_like
        x = q a [1] (field).
    pbar : array_like
        p a^3/kappa [1] (parameter).
    Lambda_a : array_like
        dynamical factor Lambda/a [1] (field).
    inv_l : array_like
        a / l_SD (0 for l_SD = inf) [1] (parameter).
    check_finite : bool, default False
        Raise ValueError naming the arguments that contain nan or inf.  Otherwise non-finite
        values propagate elementwise (IEEE arithmetic) and give nan/inf at those points.

    Returns
    -------
    growth_rate : ndarray
        lambda mu a^2/kappa [1]; broadcast shape of the inputs,
        float64 (complex128 if any input is complex).

    Raises
    ------
    TypeError
        A missing or unknown keyword, or a non-numeric argument.
    ValueError
        Arguments whose shapes do not broadcast (named in the message); non-finite values with
        ``check_finite=True``.

    Examples
    --------
    >>> round(float(growth_rate_kernel(x=0.1, pbar=2.0, Lambda_a=0.3, inv_l=1.5)), 10)
    0.1399857143
    """
    (x, pbar, Lambda_a, inv_l, ), _shape, _dtype = _rt.prepare(
        "growth_rate_kernel", _ARGS_growth_rate_kernel, (x, pbar, Lambda_a, inv_l, ), check_finite)
    return _rt.finish(-Lambda_a*(pbar*x*x - pbar + x*x*x*x + 1)/(2*Lambda_a + inv_l), _shape, _dtype, False)


# ------------------------------------------------------------------------------------------------
# Layout of the numerically robust evaluation (the expressions above are generated; the series
# coefficients below were computed in exact rational arithmetic by symgeom.stability.tube).

SMALL_X = 2.0
LARGE_X = 30.0
#: N_I = x sum_k NI_SERIES[k] y^k, y = x^2/4 (small-x branch; removes the cancellation in N_I)
NI_SERIES = np.array([0.0, -0.5, -0.3333333333333333, -0.10416666666666667, -0.019444444444444445, -0.0024305555555555556, -0.00021825396825396825, -1.4777612433862434e-05, -7.818842557599171e-07, -3.323008086979648e-08, -1.1595436850801342e-09, -3.382002414817058e-11, -8.368591236233711e-13, -1.779037252600704e-14, -3.2843764663397607e-16, -5.315118165393586e-18, -7.601783765960838e-20, -9.678196924255697e-22, -1.1039168725727534e-23, -1.1345812301442187e-25, -1.0561801641156351e-27, -8.946980729078727e-30, -6.926279077331627e-32, -4.919232299241213e-34, -3.2167501643733844e-36, -1.9430566821288934e-38, -1.0874720525495041e-40, -5.655025391005074e-43, -2.7394759017508178e-45, -1.2392867174587032e-47, -5.247257980556424e-50, -2.0838719844657676e-52, -7.777714684756263e-55, -2.733301549033073e-57, -9.060294559565411e-60, -2.8375105510621524e-62, -8.409193326741639e-65, -2.361769440028238e-67, -6.29503022556703e-70, -1.5944648926600698e-72, -3.8427287335116617e-75, ])
#: Lambda/a = R(1/x)/(4x), R(t) = sum_k ASYM_SERIES[k] t^k (large-x branch; Hankel expansions)
ASYM_SERIES = np.array([1.0, 0.0, -0.875, 0.0, -2.1640625, 0.0, -12.5498046875, 0.0, -148.13711547851562, 0.0, -3017.262424468994, 0.0, -93794.8229982853, 0.0, -4105512.09192881, 0.0, -239749671.87646046, 0.0, -17976127863.212925, 0.0, -1681356148382.8457, 0.0, -191792039355875.56, 0.0, -2.6198133598830616e+16, 0.0, -4.220954306471575e+18, 0.0, -7.91986792289552e+20, 0.0, ])


def _horner(coeffs, t):
    out = np.zeros_like(t)
    for c in coeffs[::-1]:
        out = out * t + c
    return out


def dynamical_factor(qa):
    """Lambda/a of the tube as a function of x = q a > 0 (vectorized), accurate to ~1e-14.

    Three branches: x <= 2 (N_I from its exact power series, the rest from scaled Bessel
    functions), 2 < x < 30 (generated kernel ``dynamical_factor_scaled`` on scipy's ive/kve, in
    which every exponential cancels), x >= 30 (asymptotic series).  Raises ValueError unless qa > 0.
    """
    x = np.asarray(qa, dtype=float)
    if np.any(~(x > 0)):
        raise ValueError("dynamical_factor: qa must be positive")
    out = np.empty_like(x)
    lo, hi = x <= SMALL_X, x >= LARGE_X
    mid = ~(lo | hi)
    for sel, small in ((lo, True), (mid, False)):
        if sel.any():
            xs = x[sel]
            i0, i1 = special.ive(0, xs), special.ive(1, xs)
            k0, k1 = special.kve(0, xs), special.kve(1, xs)
            parts = dynamical_factor_parts(x=xs, i0=i0, i1=i1, k0=k0, k1=k1)
            NI = xs * _horner(NI_SERIES, xs * xs / 4) * np.exp(-2 * xs) if small else parts.N_I
            out[sel] = NI * parts.N_K / parts.Den
    if hi.any():
        xh = x[hi]
        out[hi] = _horner(ASYM_SERIES, 1.0 / xh) / (4 * xh)
    return out if out.ndim else float(out)


def growth_rate(qa, pbar, lsd_over_a):
    """lambda mu a^2/kappa of the tube (eq. polygrowth), vectorized; ``lsd_over_a = numpy.inf`` allowed."""
    lsd = np.asarray(lsd_over_a, dtype=float)
    if np.any(~(lsd > 0)):
        raise ValueError("growth_rate: lsd_over_a must be positive (numpy.inf allowed)")
    out = growth_rate_kernel(x=qa, pbar=pbar, Lambda_a=dynamical_factor(qa), inv_l=1.0 / lsd)
    return out if np.ndim(out) else float(out)

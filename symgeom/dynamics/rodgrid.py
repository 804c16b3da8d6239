"""Chebyshev grid, quadrature, spectral integration and standard initial states of the filament
solver (:mod:`symgeom.dynamics.filament`).

Examples
--------
>>> import numpy as np
>>> round(float(np.sum(clenshaw_curtis(9, 2.0))), 12)
2.0
"""

from __future__ import annotations

from typing import TYPE_CHECKING, Callable

import numpy as np

from ..errors import SymgeomError

if TYPE_CHECKING:  # pragma: no cover
    from .filament import FilamentParams

__all__ = ["clenshaw_curtis", "straight_state", "beam_mode", "planar_from_angle"]


def _cheb(n: int, L: float):
    from ..solvers.spectral import chebyshev_differentiation, chebyshev_points
    x = chebyshev_points(n)          # +1 .. -1
    s = (1 - x) * L / 2              # 0 .. L
    D = -(2.0 / L) * chebyshev_differentiation(n)
    return s, D


def _fact(k):
    return float(np.prod(np.arange(1, k + 1))) if k > 0 else 1.0


def _integration(n: int, L: float) -> np.ndarray:
    """Matrix Q with (Q f)(s_j) = int_0^{s_j} f ds on the Chebyshev points (exact for polynomials of
    degree < n; bounded norm, unlike powers of the differentiation matrix)."""
    from ..solvers.spectral import chebyshev_points
    x = chebyshev_points(n)
    V = np.cos(np.outer(np.arccos(np.clip(x, -1, 1)), np.arange(n)))   # V[j, k] = T_k(x_j)
    Vinv = np.linalg.inv(V)
    Cint = np.zeros((n + 1, n))                                         # antiderivative coefficients
    Cint[1, 0] = 1.0
    if n > 1:
        Cint[2, 1] = 0.25
    for k in range(2, n):
        Cint[k + 1, k] += 1.0 / (2 * (k + 1))
        Cint[k - 1, k] -= 1.0 / (2 * (k - 1))
    Vf = np.cos(np.outer(np.arccos(np.clip(x, -1, 1)), np.arange(n + 1)))
    one = np.ones(n + 1)                                                # T_k(1) = 1
    # s = (1 - x) L/2: int_0^s f ds' = (L/2) (F(1) - F(x))
    return (L / 2) * ((one[None, :] - Vf) @ Cint @ Vinv)


def clenshaw_curtis(n: int, L: float) -> np.ndarray:
    """Clenshaw-Curtis weights on the n Chebyshev points of [0, L]."""
    N = n - 1
    theta = np.pi * np.arange(n) / N
    w = np.zeros(n)
    v = np.ones(N - 1)
    if N % 2 == 0:
        w[0] = w[N] = 1.0 / (N**2 - 1)
        for k in range(1, N // 2):
            v -= 2 * np.cos(2 * k * theta[1:-1]) / (4 * k**2 - 1)
        v -= np.cos(N * theta[1:-1]) / (N**2 - 1)
    else:
        w[0] = w[N] = 1.0 / N**2
        for k in range(1, (N - 1) // 2 + 1):
            v -= 2 * np.cos(2 * k * theta[1:-1]) / (4 * k**2 - 1)
    w[1:-1] = 2 * v / N
    return w * L / 2


def straight_state(params: FilamentParams) -> np.ndarray:
    """The straight rod r = (0, 0, s) on the grid."""
    s, _ = _cheb(params.n, params.L)
    return np.array([np.zeros_like(s), np.zeros_like(s), s])


def beam_mode(kind: str, s: np.ndarray, L: float) -> tuple[np.ndarray, float]:
    """Lowest bending eigenmode (shape, beta) of a free-free or clamped-free beam.

    beta solves cos(beta) cosh(beta) = 1 (free-free) or -1 (clamped-free); the decay rate of the mode
    under RFT is beta^4 A/(zeta_perp L^4).
    """
    from scipy.optimize import brentq
    if kind == "free-free":
        b = brentq(lambda x: np.cos(x) * np.cosh(x) - 1, 4.0, 5.0, xtol=1e-15)
        sig = (np.cosh(b) - np.cos(b)) / (np.sinh(b) - np.sin(b))
        x = b * s / L
        return np.cosh(x) + np.cos(x) - sig * (np.sinh(x) + np.sin(x)), b
    if kind == "clamped-free":
        b = brentq(lambda x: np.cos(x) * np.cosh(x) + 1, 1.5, 2.5, xtol=1e-15)
        sig = (np.cosh(b) + np.cos(b)) / (np.sinh(b) + np.sin(b))
        x = b * s / L
        return np.cosh(x) - np.cos(x) - sig * (np.sinh(x) - np.sin(x)), b
    raise SymgeomError(f"beam_mode: kind must be 'free-free' or 'clamped-free', got {kind!r}")


def planar_from_angle(params: FilamentParams, theta: Callable) -> np.ndarray:
    """A unit-speed planar centerline r(s) = int_0^s (sin theta, 0, cos theta) ds on the grid.

    ``theta(s)`` is the tangent angle from the z axis; the integral is spectral (exact unit speed to
    rounding), which makes it the right initial state for tests of inextensibility.
    """
    s, _ = _cheb(params.n, params.L)
    Q = _integration(params.n, params.L)
    th = np.asarray(theta(s), dtype=float)
    return np.array([Q @ np.sin(th), np.zeros_like(s), Q @ np.cos(th)])

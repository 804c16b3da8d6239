"""Ultraspherical spectral operators (Olver & Townsend, SIAM Rev. 55, 462 (2013)) and Chebyshev
collocation matrices.

A function on x in [-1, 1] is a Chebyshev series f = sum_j c_j T_j(x).  The k-th derivative maps
the T coefficients to coefficients in the ultraspherical basis C^(k) by the sparse matrix
``differentiation(k, n)``; ``conversion(lam, n)`` maps C^(lam) -> C^(lam+1) and
``multiplication_x(lam, n)`` is multiplication by x in C^(lam).  All are banded with O(n)
entries, so the discretised ODE operator is well conditioned (unlike collocation, whose
differentiation matrices have norms ~ n^(2k)).

Examples
--------
>>> import numpy as np
>>> D1 = differentiation(1, 4)          # d/dx T_3 = 3 U_2
>>> float(D1[2, 3])
3.0
>>> S0 = conversion(0, 4)               # T_2 = (C_2 - C_0)/2
>>> float(S0[0, 2]), float(S0[2, 2])
(-0.5, 0.5)
"""

from __future__ import annotations

from math import factorial

import numpy as np

__all__ = ["differentiation", "conversion", "conversion_chain", "multiplication_x", "multiplication",
           "boundary_row", "chebyshev_points", "chebyshev_differentiation"]


def differentiation(k: int, n: int) -> np.ndarray:
    """D_k: Chebyshev-T coefficients -> C^(k) coefficients of the k-th derivative (n x n).

    d^k T_j / dx^k = 2^(k-1) (k-1)! j C^(k)_{j-k} for j >= k (k >= 1); D_0 is the identity.

    Parameters
    ----------
    k : int
        The derivative order.
    n : int
        Number of coefficients kept (the operator is n x n).

    Returns
    -------
    numpy.ndarray
        The (n, n) matrix.

    Examples
    --------
    >>> differentiation(1, 3) @ [0.0, 0.0, 1.0]          # T_2' = 4 x = 2 C^(1)_1
    array([0., 2., 0.])
    """
    D = np.zeros((n, n))
    if k == 0:
        np.fill_diagonal(D, 1.0)
        return D
    c = 2.0 ** (k - 1) * factorial(k - 1)
    j = np.arange(k, n)
    D[j - k, j] = c * j
    return D


def conversion(lam: int, n: int) -> np.ndarray:
    """S_lam: C^(lam) -> C^(lam+1) coefficients (lam = 0 means the Chebyshev T basis).

    Parameters
    ----------
    lam : int
        The ultraspherical index of the input basis.
    n : int
        Number of coefficients kept (the operator is n x n).

    Returns
    -------
    numpy.ndarray
        The (n, n) banded matrix.

    Examples
    --------
    >>> conversion(0, 3) @ [0.0, 0.0, 1.0]              # T_2 = (C^(1)_2 - C^(1)_0)/2
    array([-0.5,  0. ,  0.5])
    """
    S = np.zeros((n, n))
    S[0, 0] = 1.0
    j = np.arange(1, n)
    if lam == 0:
        S[j, j] = 0.5
        j2 = np.arange(2, n)
        S[j2 - 2, j2] = -0.5
    else:
        S[j, j] = lam / (lam + j)
        j2 = np.arange(2, n)
        S[j2 - 2, j2] = -lam / (lam + j2)
    return S


def conversion_chain(lam_from: int, lam_to: int, n: int) -> np.ndarray:
    """S_{lam_to-1} ... S_{lam_from}: C^(lam_from) -> C^(lam_to).

    Parameters
    ----------
    lam_from, lam_to : int
        The ultraspherical indices of the input and output bases (``lam_from <= lam_to``).
    n : int
        Number of coefficients kept (the operator is n x n).

    Returns
    -------
    numpy.ndarray
        The (n, n) matrix (the identity when ``lam_from == lam_to``).
    """
    M = np.eye(n)
    for lam in range(lam_from, lam_to):
        M = conversion(lam, n) @ M
    return M


def multiplication_x(lam: int, n: int) -> np.ndarray:
    """Multiplication by x in C^(lam) (T for lam = 0), truncated to n x n.

    Parameters
    ----------
    lam : int
        The ultraspherical index of the basis.
    n : int
        Number of coefficients kept (the operator is n x n).

    Returns
    -------
    numpy.ndarray

    Examples
    --------
    >>> multiplication_x(0, 3) @ [0.0, 1.0, 0.0]        # x T_1 = (T_0 + T_2)/2
    array([0.5, 0. , 0.5])
    """
    M = np.zeros((n, n))
    if lam == 0:
        if n > 1:
            M[1, 0] = 1.0
        for j in range(1, n):
            if j + 1 < n:
                M[j + 1, j] = 0.5
            M[j - 1, j] = 0.5
        return M
    for j in range(n):
        if j + 1 < n:
            M[j + 1, j] = (j + 1) / (2.0 * (j + lam))
        if j >= 1:
            M[j - 1, j] = (j + 2 * lam - 1) / (2.0 * (j + lam))
    return M


def multiplication(power_coeffs, lam: int, n: int) -> np.ndarray:
    """Multiplication by the polynomial sum_m a_m x^m in C^(lam) (Horner on a padded operator).

    Parameters
    ----------
    power_coeffs : array_like
        a_0, a_1, ... (monomial coefficients; complex allowed).
    lam : int
        The ultraspherical index of the basis.
    n : int
        Number of coefficients kept (the operator is n x n).

    Returns
    -------
    numpy.ndarray
        Real when every coefficient is real, else complex.
    """
    a = np.asarray(power_coeffs, dtype=complex)
    if a.size == 0:
        return np.zeros((n, n), dtype=complex)
    pad = n + a.size + 1
    X = multiplication_x(lam, pad)
    M = np.zeros((pad, pad), dtype=complex)
    for am in a[::-1]:
        M = X @ M
        M[np.diag_indices(pad)] += am
    M = M[:n, :n]
    if np.all(M.imag == 0):
        return M.real.copy()
    return M


def boundary_row(n: int, order: int, side: int) -> np.ndarray:
    """Row vector of T_j^(order)(side) for j < n, side = +1 or -1.

    T_j^(m)(1) = prod_{i<m} (j^2 - i^2)/(2i + 1); T_j^(m)(-1) = (-1)^(j+m) T_j^(m)(1).

    Parameters
    ----------
    n : int
        Number of coefficients.
    order : int
        The derivative order m.
    side : {1, -1}
        The end x = +1 or x = -1.

    Returns
    -------
    numpy.ndarray
        Shape (n,): a boundary condition's row acting on Chebyshev-T coefficients.

    Examples
    --------
    >>> boundary_row(3, 1, -1) + 0.0                     # T_j'(-1) = (-1)^(j+1) j^2
    array([ 0.,  1., -4.])
    """
    j = np.arange(n, dtype=float)
    v = np.ones(n)
    for i in range(order):
        v = v * (j**2 - i**2) / (2 * i + 1)
    if side < 0:
        v = v * (-1.0) ** (j + order)
    return v


def chebyshev_points(n: int) -> np.ndarray:
    """Chebyshev extreme points x_j = cos(pi j/(n-1)), j = 0..n-1 (from +1 down to -1).

    Parameters
    ----------
    n : int
        Number of points (at least 2).

    Returns
    -------
    numpy.ndarray

    Examples
    --------
    >>> chebyshev_points(3).round(12) + 0.0
    array([ 1.,  0., -1.])
    """
    return np.cos(np.pi * np.arange(n) / (n - 1))


def chebyshev_differentiation(n: int) -> np.ndarray:
    """Collocation differentiation matrix on ``chebyshev_points(n)`` (Trefethen, Spectral Methods in
    MATLAB, cheb.m), with the negative-sum trick for the diagonal.

    Parameters
    ----------
    n : int
        Number of points.

    Returns
    -------
    numpy.ndarray
        The (n, n) matrix D with (D f)(x_i) = f'(x_i) for polynomials of degree < n.

    Examples
    --------
    >>> x = chebyshev_points(5)
    >>> bool(np.allclose(chebyshev_differentiation(5) @ x**3, 3 * x**2))
    True
    """
    x = chebyshev_points(n)
    c = np.ones(n)
    c[0] = c[-1] = 2.0
    c = c * (-1.0) ** np.arange(n)
    X = np.tile(x, (n, 1)).T
    dX = X - X.T
    D = np.outer(c, 1.0 / c) / (dX + np.eye(n))
    D = D - np.diag(D.sum(axis=1))
    return D

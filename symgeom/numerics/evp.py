"""Polynomial-coefficient ODE eigenproblems on [0, 1] and three ways to solve them.

The problem is

    sum_k p_k(u) f^(k)(u) = sigma sum_k r_k(u) f^(k)(u),   u in [0, 1],

with homogeneous boundary conditions f^(m)(0) = 0 or f^(m)(1) = 0.

* :meth:`PolyOdeEvp.discretise` -- ultraspherical (Olver-Townsend) discretisation: operators
  map Chebyshev-T coefficients to C^(K) coefficients (K the highest order); the first n - K rows
  are kept and bordered by the K boundary rows (boundary bordering), giving square (A, B) with
  B's boundary rows zero.  The eigenvalues are sigma = 1/mu with mu the eigenvalues of
  A^-1 B (LU with partial pivoting): A, the differential part, is the well-conditioned factor
  (its large condition number is row scaling only), B (conversion to C^(K)) has singular values
  ~ j^-K, so inverting A rather than B keeps the error at round-off for all n (measured: 1e-15
  up to n = 256 for the clamped-free beam, where inverting B or eliminating the boundary rows
  by a null-space basis loses 1e-3).  mu = 0 (the boundary rows) and tau modes (|sigma| growing
  like n^8) are discarded by ``sigma_max``.
* :meth:`PolyOdeEvp.collocation_eigenvalues` -- plain Chebyshev collocation with boundary rows
  replacing equations (the baseline; ill conditioned for fourth order: ~n^8 growth).
* :meth:`PolyOdeEvp.shooting_determinant` -- integrate the ODE from u = 0 with the fundamental
  solutions satisfying the left conditions (scipy ``solve_ivp``, DOP853) and return the
  determinant of the right conditions.

Examples
--------
>>> import numpy as np
>>> # f'' = sigma f, f(0) = f(1) = 0: sigma = -(k pi)^2
>>> P = PolyOdeEvp(lhs=((), (), (1.0,)), rhs=((1.0,),),
...                bcs=(BoundaryCondition(0, 0), BoundaryCondition(1, 0)))
>>> ev = P.eigenvalues(24)
>>> float(abs(sorted(ev, key=abs)[0] + np.pi**2)) < 1e-12
True
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import scipy.linalg as sla
from numpy.polynomial import Polynomial
from numpy.polynomial import chebyshev as cheb

from ..errors import SymgeomError
from . import spectral as sp_

__all__ = ["BoundaryCondition", "PolyOdeEvp", "Discretisation", "EvpError", "sigma_from_mu"]


class EvpError(SymgeomError, ValueError):
    """An eigenproblem is malformed (wrong number of boundary conditions, bad order...)."""


@dataclass(frozen=True)
class BoundaryCondition:
    """f^(order)(point) = 0 with point 0 or 1.

    Parameters
    ----------
    point : {0, 1}
        The end u = 0 or u = 1.
    order : int
        The derivative order (0: f itself).

    Examples
    --------
    >>> BoundaryCondition(0, 2)            # f''(0) = 0
    BoundaryCondition(point=0, order=2)
    """

    point: int
    order: int

    def __post_init__(self):
        if self.point not in (0, 1):
            raise EvpError(f"boundary point must be 0 or 1, got {self.point!r}")
        if self.order < 0:
            raise EvpError(f"derivative order must be >= 0, got {self.order}")


def _u_to_x(coeffs_u) -> np.ndarray:
    """Power coefficients in u -> power coefficients in x for u = (x + 1)/2."""
    p = Polynomial(np.asarray(coeffs_u, dtype=complex) if len(coeffs_u) else [0.0])
    q = p(Polynomial([0.5, 0.5]))
    return q.coef


@dataclass(frozen=True)
class Discretisation:
    """The bordered ultraspherical pencil of a :class:`PolyOdeEvp` at n Chebyshev coefficients.

    Parameters
    ----------
    A, B : numpy.ndarray
        n x n; rows 0..K-1 are the boundary rows (B zero there), the rest are the first n - K rows
        of the operators in C^(K) coefficients.
    """

    A: np.ndarray
    B: np.ndarray

    def mu_matrix(self, A=None) -> np.ndarray:
        """A^-1 B (eigenvalues mu = 1/sigma).

        Parameters
        ----------
        A : numpy.ndarray, optional
            A replacement for ``self.A`` (a shifted operator).

        Returns
        -------
        numpy.ndarray
        """
        lu = sla.lu_factor(self.A if A is None else A, check_finite=False)
        return sla.lu_solve(lu, self.B, check_finite=False)


def sigma_from_mu(mu: np.ndarray, sigma_max: float) -> np.ndarray:
    """sigma = 1/mu for |mu| > 1/sigma_max, sorted by imaginary part.

    Parameters
    ----------
    mu : numpy.ndarray
        Eigenvalues of A^-1 B.
    sigma_max : float
        The largest |sigma| kept (the spurious infinite eigenvalues have mu ~ 0).

    Returns
    -------
    numpy.ndarray

    Examples
    --------
    >>> sigma_from_mu(np.array([0.5, 1e-12, 0.25j]), 1e8)
    array([0.-4.j, 2.+0.j])
    """
    keep = np.abs(mu) * sigma_max > 1.0
    ev = 1.0 / mu[keep]
    return ev[np.argsort(ev.imag)]


@dataclass(frozen=True)
class PolyOdeEvp:
    """sum_k p_k(u) f^(k) = sigma sum_k r_k(u) f^(k) on [0, 1] with boundary conditions.

    Parameters
    ----------
    lhs, rhs : tuple of tuples
        ``lhs[k]`` are the power coefficients (ascending in u) of p_k; likewise ``rhs``.
    bcs : tuple of BoundaryCondition
        As many as the order of the operator.
    """

    lhs: tuple
    rhs: tuple
    bcs: tuple

    def __post_init__(self):
        object.__setattr__(self, "lhs", tuple(tuple(c) for c in self.lhs))
        object.__setattr__(self, "rhs", tuple(tuple(c) for c in self.rhs))
        object.__setattr__(self, "bcs", tuple(self.bcs))
        if self.order < 1:
            raise EvpError("the operator has no derivative terms")
        if len(self.bcs) != self.order:
            raise EvpError(f"an order-{self.order} problem needs {self.order} boundary conditions, got {len(self.bcs)}")

    @property
    def order(self) -> int:
        """The order of the operator: the highest derivative with a non-zero left-hand coefficient."""
        ks = [k for k, c in enumerate(self.lhs) if any(np.asarray(c) != 0)]
        return max(ks) if ks else 0

    # ------------------------------------------------------------------ ultraspherical
    def _operator(self, coeffs, n: int, K: int) -> np.ndarray:
        out = np.zeros((n, n), dtype=complex)
        for k, cu in enumerate(coeffs):
            if not len(cu) or not np.any(np.asarray(cu) != 0):
                continue
            cx = _u_to_x(cu) * 2.0**k          # d/du = 2 d/dx
            term = sp_.multiplication(cx, k, n) @ sp_.differentiation(k, n)
            out += sp_.conversion_chain(k, K, n) @ term
        return out

    def boundary_matrix(self, n: int) -> np.ndarray:
        """Rows T_j^(m)(x_b) of the boundary conditions (x_b = -1 for u = 0, +1 for u = 1), normalised.

        Parameters
        ----------
        n : int
            Number of Chebyshev coefficients.

        Returns
        -------
        numpy.ndarray
            Shape (len(bcs), n).
        """
        rows = [sp_.boundary_row(n, bc.order, 1 if bc.point == 1 else -1) for bc in self.bcs]
        R = np.array(rows)
        return R / np.linalg.norm(R, axis=1, keepdims=True)

    def discretise(self, n: int) -> Discretisation:
        """The bordered ultraspherical pencil (see the module docstring).

        Parameters
        ----------
        n : int
            Number of Chebyshev coefficients (more than order + 1).

        Returns
        -------
        Discretisation

        Raises
        ------
        EvpError
            ``n`` too small for the order.
        """
        K = self.order
        if n <= K + 1:
            raise EvpError(f"need more than {K + 1} coefficients, got n = {n}")
        A = np.vstack([self.boundary_matrix(n), self._operator(self.lhs, n, K)[: n - K]])
        B = np.vstack([np.zeros((K, n)), self._operator(self.rhs, n, K)[: n - K]])
        return Discretisation(A, B)

    def eigenvalues(self, n: int, sigma_max: float = 1e8) -> np.ndarray:
        """Eigenvalues with |sigma| < sigma_max of the ultraspherical pencil, sorted by Im.

        Parameters
        ----------
        n : int
            Number of Chebyshev coefficients.
        sigma_max : float, optional
            The largest |sigma| kept.

        Returns
        -------
        numpy.ndarray
        """
        mu = sla.eigvals(self.discretise(n).mu_matrix(), check_finite=False, overwrite_a=True)
        return sigma_from_mu(mu, sigma_max)

    def eigenpairs(self, n: int, sigma_max: float = 1e8):
        """(eigenvalues, Chebyshev coefficient vectors as columns), sorted by Im.

        Parameters
        ----------
        n : int
            Number of Chebyshev coefficients.
        sigma_max : float, optional
            The largest |sigma| kept.

        Returns
        -------
        tuple of numpy.ndarray
            The eigenvalues and the (n, m) matrix of eigenvectors (evaluate with :meth:`evaluate`).
        """
        mu, V = sla.eig(self.discretise(n).mu_matrix(), check_finite=False)
        keep = np.abs(mu) * sigma_max > 1.0
        ev, V = 1.0 / mu[keep], V[:, keep]
        idx = np.argsort(ev.imag)
        return ev[idx], V[:, idx]

    @staticmethod
    def evaluate(coeffs, u, derivative: int = 0):
        """Evaluate the Chebyshev series (coefficients in x = 2u - 1) or its u-derivative at u.

        Parameters
        ----------
        coeffs : array_like
            Chebyshev-T coefficients in x = 2u - 1.
        u : float or array_like
            Points of [0, 1].
        derivative : int, optional
            The order of the u-derivative.

        Returns
        -------
        numpy.ndarray or scalar
        """
        c = np.asarray(coeffs)
        if derivative:
            c = cheb.chebder(c, derivative) * 2.0**derivative
        return cheb.chebval(2 * np.asarray(u) - 1, c)

    # ------------------------------------------------------------------ collocation baseline
    def collocation_eigenvalues(self, n: int) -> np.ndarray:
        """Finite eigenvalues by plain Chebyshev collocation (boundary rows replace equations): the
        baseline the ultraspherical method is compared with.

        Parameters
        ----------
        n : int
            Number of collocation points.

        Returns
        -------
        numpy.ndarray
            Sorted by imaginary part.
        """
        x = sp_.chebyshev_points(n)
        u = (x + 1) / 2
        D = sp_.chebyshev_differentiation(n) * 2.0       # d/du
        powers = [np.eye(n)]
        for _ in range(self.order):
            powers.append(D @ powers[-1])

        def op(coeffs):
            M = np.zeros((n, n), dtype=complex)
            for k, cu in enumerate(coeffs):
                if len(cu):
                    M += np.diag(Polynomial(np.asarray(cu, dtype=complex))(u)) @ powers[k]
            return M
        A, B = op(self.lhs), op(self.rhs)
        left = [bc for bc in self.bcs if bc.point == 0]
        right = [bc for bc in self.bcs if bc.point == 1]
        rows = list(range(len(right))) + list(range(n - len(left), n))   # x = +1 is u = 1 (row 0)
        bcs = right + left
        for r, bc in zip(rows, bcs):
            node = 0 if bc.point == 1 else n - 1
            A[r] = powers[bc.order][node]
            B[r] = 0.0
        ev = sla.eigvals(A, B, check_finite=False)
        ev = ev[np.isfinite(ev)]
        return ev[np.argsort(ev.imag)]

    # ------------------------------------------------------------------ shooting
    def shooting_determinant(self, sigma: complex, *, rtol: float = 1e-12, atol: float = 1e-14) -> complex:
        """det of the right boundary conditions applied to the solutions satisfying the left ones.

        Requires rhs of order 0 (sigma r_0(u) f) and p_K != 0 on [0, 1].

        Parameters
        ----------
        sigma : complex
            The trial eigenvalue.
        rtol, atol : float, optional
            Tolerances of the integration (scipy's ``solve_ivp``, DOP853).

        Returns
        -------
        complex
            Zero exactly at an eigenvalue.
        """
        from scipy.integrate import solve_ivp

        K = self.order
        if any(len(c) and np.any(np.asarray(c) != 0) for c in self.rhs[1:]):
            raise EvpError("shooting supports a right-hand side sigma r_0(u) f only")
        P = [Polynomial(np.asarray(c, dtype=complex)) if len(c) else Polynomial([0.0]) for c in self.lhs]
        P += [Polynomial([0.0])] * (K + 1 - len(P))
        R0 = Polynomial(np.asarray(self.rhs[0], dtype=complex)) if self.rhs and len(self.rhs[0]) else Polynomial([0.0])

        def rhs(u, y):
            top = (sigma * R0(u) * y[0] - sum(P[k](u) * y[k] for k in range(K))) / P[K](u)
            return np.concatenate([y[1:], [top]])
        left = [bc.order for bc in self.bcs if bc.point == 0]
        right = [bc.order for bc in self.bcs if bc.point == 1]
        free = [m for m in range(K) if m not in left]
        cols = []
        for m in free:
            y0 = np.zeros(K, dtype=complex)
            y0[m] = 1.0
            sol = solve_ivp(rhs, (0.0, 1.0), y0, method="DOP853", rtol=rtol, atol=atol)
            cols.append([sol.y[o, -1] for o in right])
        return complex(np.linalg.det(np.array(cols).T))

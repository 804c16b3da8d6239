"""Slender-body theory: the derived local operator, the generated kernel, the nonlocal quadrature
(spectral accuracy against mpmath), and rigid spheroids against Chwang & Wu's exact resistances."""

import math

import mpmath as mp
import numpy as np
import pytest
import sympy as sp

from symgeom.problems.sbt_filament import derivation
from symgeom.problems.sbt_filament.mobility import SBTParams, grid, kernel, self_mobility
from symgeom.problems.sbt_filament.quadrature import finite_part_matrix
from symgeom.problems.sbt_filament.spheroid import MOTIONS, exact_resistance, sbt_resistance


def test_local_operator_is_the_keller_rubinow_johnson_one():
    d = derivation.local_operator()
    c = derivation.LOG_TERM
    assert sp.expand(d.perpendicular - (c + 1)) == 0
    assert sp.expand(d.parallel - (2 * c - 2)) == 0
    assert d.doublet_coefficient == sp.Rational(-1, 2)
    assert sp.simplify(d.rotational_drag - 4 * sp.pi * derivation.MU * d.radius**2) == 0
    # the spheroidal profile makes the log term uniform: 2 ln(L/a)
    L, a = sp.symbols("L a", positive=True)
    assert sp.simplify(derivation.spheroidal_log_term() - 2 * sp.log(L / a)) == 0


def test_line_integrals_against_mpmath():
    """The asymptotic line integrals at small rho: a log term exact to o(1); a power rho^p (p < 0)
    exact to relative O(rho^-p) (the ends' O(1) contribution, which the local operator multiplies
    by a positive power of rho)."""
    a, b, rho = 0.7, 1.3, 1e-5
    for k, q in ((0, 1), (2, 3), (0, 3), (2, 5), (0, 5), (1, 3)):
        lc, c, power = derivation.line_integral(k, q)
        exact = float(mp.quad(lambda x, k=k, q=q: x**k * (x * x + rho * rho) ** (-q / 2),
                              [-a, -10 * rho, 0, 10 * rho, b]))
        if power == 0:
            assert abs(exact - (float(lc) * math.log(4 * a * b / rho**2) + float(c))) <= 1e-6, (k, q)
        else:
            assert abs(exact * rho ** (-power) - float(c)) <= 10 * rho, (k, q)


def test_generated_kernel_matches_the_derivation_at_random_points():
    rng = np.random.default_rng(3)
    k = kernel()
    d = derivation.local_operator()
    for _ in range(5):
        t = rng.normal(size=3)
        t /= np.linalg.norm(t)
        f = rng.normal(size=3)
        c, mu = float(rng.uniform(2, 12)), float(rng.uniform(0.1, 3))
        cp = float(d.perpendicular.subs(derivation.LOG_TERM, c))
        cl = float(d.parallel.subs(derivation.LOG_TERM, c))
        tf = t @ f
        expect = (cp * (f - tf * t) + cl * tf * t) / (8 * math.pi * mu)
        got = np.array(k.local_velocity(x_s=t[0], y_s=t[1], z_s=t[2], f_x=f[0], f_y=f[1], f_z=f[2], log_term=c, mu=mu),
                       dtype=float)
        assert np.allclose(got, expect, rtol=1e-13, atol=0)
        zp, zl = k.drag_coefficients(log_term=c, mu=mu)
        assert abs(zp - 8 * math.pi * mu / cp) < 1e-12 * zp and abs(zl - 8 * math.pi * mu / cl) < 1e-12 * zl


def test_mutation_a_wrong_doublet_strength_leaves_the_section_velocity_angle_dependent():
    """The uniformity condition fixes gamma: with gamma = -1/3 the velocity depends on theta."""
    theta, gamma, rho = sp.Symbol("theta", real=True), sp.Rational(-1, 3), derivation._RHO
    fx = sp.Symbol("f_x", real=True)
    r = sp.Symbol("r", positive=True)
    x = derivation._X
    n = sp.Matrix([sp.cos(theta), sp.sin(theta), 0])
    R = rho * n - x * sp.Matrix([0, 0, 1])
    f = sp.Matrix([fx, 0, 0])
    g = gamma * rho**2 * f
    u = derivation._integrate_local(f / r + R * R.dot(f) / r**3 - g / r**3 + 3 * R * R.dot(g) / r**5, r)
    assert sp.simplify(sp.diff(u[0], theta)) != 0


@pytest.mark.parametrize("k", [0, 1, 2, 5, 9])
def test_finite_part_matrix_on_legendre_polynomials(k):
    n = 16
    sigma = -np.cos(np.pi * np.arange(n) / (n - 1))
    P = np.polynomial.legendre.Legendre.basis(k)(sigma)
    H = sum(1.0 / j for j in range(1, k + 1))
    assert np.max(np.abs(finite_part_matrix(n) @ P + 2 * H * P)) < 1e-11
    # and against mpmath at one point
    y = sigma[3]
    ref = mp.quad(lambda x: (mp.legendre(k, x) - mp.legendre(k, y)) / abs(x - y), [-1, y, 1])
    assert abs(float(ref) - (finite_part_matrix(n) @ P)[3]) < 1e-11


def _helix(t):
    """A smooth non-planar unit-speed centerline (a helix arc), its tangent, and a smooth force density."""
    R, c = 0.4, 0.6
    w = 1.0 / math.sqrt(R * R + c * c)
    X = np.array([R * np.cos(w * t), R * np.sin(w * t), c * w * t])
    T = np.array([-R * w * np.sin(w * t), R * w * np.cos(w * t), c * w + 0 * t])
    F = np.array([np.cos(2 * t), t * t, 1 / (1 + t)])
    return X, T, F


def _nonlocal_reference(si):
    """K[f](si) by adaptive QUADPACK quadrature (scipy) of the subtracted integrand, split at si."""
    from scipy.integrate import quad
    Xi, ti, fi = _helix(si)
    local = (np.eye(3) + np.outer(ti, ti)) @ fi

    def integrand(t, comp):
        X, _, F = _helix(t)
        R = X - Xi
        r = np.sqrt(R @ R)
        return ((F + R * (R @ F) / r**2) / r - local / abs(t - si))[comp]
    pieces = [(0.0, si), (si, 1.0)] if 0 < si < 1 else [(0.0, 1.0)]
    return np.array([sum(quad(integrand, a, b, args=(c,), epsabs=1e-13, epsrel=1e-13, limit=200)[0]
                         for a, b in pieces) for c in range(3)])


def test_nonlocal_quadrature_converges_spectrally_on_a_curved_filament():
    """At the points s = 0, (1 - cos(pi/4))/2 and 1/2 (on each of the nested grids n = 9, 17, 33)."""
    targets = (0.0, (1 - math.cos(math.pi / 4)) / 2, 0.5)
    refs = [_nonlocal_reference(si) for si in targets]
    errs = []
    for n in (9, 17, 33):
        p = SBTParams(A=1.0, mu=1.0, radius=0.01, L=1.0, n=n)
        s = grid(p)
        X, T, F = _helix(s)
        local_only = SBTParams(A=1.0, mu=1.0, radius=0.01, L=1.0, n=n, nonlocal_part=False)
        Kf = (8 * math.pi * (self_mobility(X, T, s, p) - self_mobility(X, T, s, local_only)) @ F.ravel()).reshape(3, n)
        err = 0.0
        for si, ref in zip(targets, refs):
            i = int(np.argmin(np.abs(s - si)))
            assert abs(s[i] - si) < 1e-14
            err = max(err, float(np.max(np.abs(Kf[:, i] - ref))))
        errs.append(err)
    assert errs[-1] < 1e-10, errs
    assert errs[1] < 1e-4 * errs[0], errs           # spectral: doubling n gains orders of magnitude


@pytest.mark.parametrize("motion", MOTIONS)
def test_spheroid_against_chwang_wu_and_the_asymptotic_order(motion):
    errs = []
    for ar in (10, 100, 1000):
        exact = exact_resistance(motion, ar)
        value = sbt_resistance(motion, ar, n=16)
        assert abs(sbt_resistance(motion, ar, n=24) - value) < 1e-12 * value       # converged in n
        errs.append(abs(value - exact) / exact)
    eps = np.array([0.1, 0.01, 0.001])
    scaled = np.array(errs) / (eps**2 * np.log(2 / eps))
    # O(eps^2) up to logarithms: each decade of slenderness gains a factor 100 (times a log)
    assert np.all(scaled < 1.0) and np.all(scaled > 1e-3), scaled
    assert 30 < errs[0] / errs[1] < 250 and 30 < errs[1] / errs[2] < 250


def test_sphere_limits_of_the_exact_formulas():
    assert abs(exact_resistance("axial", 1 + 1e-7) - 6 * math.pi) < 1e-5
    assert abs(exact_resistance("transverse", 1 + 1e-7) - 6 * math.pi) < 1e-5
    assert abs(exact_resistance("rotation", 1 + 1e-7) - 8 * math.pi) < 1e-5


def test_local_theory_is_rft_with_the_generated_coefficients():
    """Without K a transverse spheroid has F = zeta_perp L (the RFT drag of the same filament)."""
    value = sbt_resistance("transverse", 100, n=16, nonlocal_part=False)
    p = SBTParams(A=1.0, mu=1.0, radius=0.01, L=2.0, n=16)
    zp, _, _ = p.drag_coefficients()
    assert abs(value - zp * 2.0) < 1e-12 * value

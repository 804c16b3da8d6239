"""The sphere as a base state (issue 19): the closed vesicle's energy to second order, derived by
symgeom's perturbation engine, against the closed-form spectrum and a direct integration."""

import mpmath as mp
import pytest
import sympy as sp

from symgeom.algebra import prove_zero
from symgeom.problems.vesicle.sphere_modes import SphereModeError, SphereModes, sphere_modes


def test_base_state_curvature_and_laplace_pressure():
    M = sphere_modes()
    assert M.mean_curvature_orders[0] == -2 / M.R
    assert sp.simplify(M.pressure_base - 2 * M.sigma / M.R) == 0


def test_mode_stiffness_is_the_closed_form():
    M = sphere_modes()
    l, sb = M.ell, M.sigma_bar
    closed = (l + 2) * (l - 1) * (l * (l + 1) + sb)
    assert prove_zero(M.mode_stiffness - closed).proved
    kT = sp.Symbol("k_BT", positive=True)
    assert prove_zero(M.equipartition - kT / (M.kappa * closed)).proved
    # translations (l = 1) cost nothing; l = 2 at zero tension: 4 * 6 = 24
    assert M.mode_stiffness.subs(l, 1) == 0
    assert M.mode_stiffness.subs({l: 2, sb: 0}) == 24


@pytest.mark.parametrize("l", [2, 3])
def test_second_order_energy_of_a_legendre_mode_by_direct_integration(l):
    """F_2 = int f_2 dtheta dphi for u = P_l(cos theta), integrated numerically (mpmath) from the
    second-order density itself (no Laplacian identification): = (kappa/2) k_l int P_l^2 dOmega."""
    M = sphere_modes()
    th = M.theta
    P = sp.legendre(l, sp.cos(th))
    u = M.u
    jets = {u: P, u.shift(th): sp.diff(P, th), u.shift(th, 2): sp.diff(P, th, 2)}
    dens = M.free_energy_orders[2].subs(M.p, M.pressure_base)
    extra = [j for j in dens.free_symbols if getattr(j, "function", None) == "u" and j not in jets]
    dens = dens.xreplace({**jets, **{j: 0 for j in extra}})
    vals = {M.R: sp.Rational(3, 2), M.kappa: sp.Rational(7, 5), M.sigma: sp.Rational(2, 3)}
    f = sp.lambdify(th, dens.subs(vals), "mpmath")
    with mp.workdps(30):
        F2 = 2 * mp.pi * mp.quad(f, [0, mp.pi / 3, 2 * mp.pi / 3, mp.pi])
        norm = 2 * mp.pi * mp.mpf(2) / (2 * l + 1)               # int P_l^2 dOmega
        sb = vals[M.sigma] * vals[M.R] ** 2 / vals[M.kappa]
        expected = vals[M.kappa] / 2 * (l + 2) * (l - 1) * (l * (l + 1) + sb) * norm
        assert abs(F2 - mp.mpf(sp.Rational(expected).p) / sp.Rational(expected).q) < mp.mpf(10) ** -20


def test_identification_fails_for_an_operator_that_is_not_a_function_of_the_laplacian():
    """Mutation: an anisotropic term added to the second variation must be refused."""
    class Mutated(SphereModes):
        @property
        def second_variation_operator(self):
            return sphere_modes().second_variation_operator + sp.sin(self.theta) * self.u.shift(self.theta)
    with pytest.raises(SphereModeError):
        Mutated().operator_polynomial


def test_a_wrong_tension_term_changes_the_spectrum():
    """Mutation: the area multiplier acting on twice the area shifts sigma_bar -> 2 sigma_bar."""
    M = sphere_modes()
    l, sb = M.ell, M.sigma_bar

    class Doubled(SphereModes):
        @property
        def free_energy_orders(self):
            B, A, V = self.bending_density_orders, self.area_density_orders, self.volume_density_orders
            return tuple(sp.expand(self.kappa / 2 * b + 2 * self.sigma * a - self.p * v) for b, a, v in zip(B, A, V))
    D = Doubled()
    D.__dict__.update({k: M.__dict__[k] for k in ("_pieces", "bending_density_orders", "area_density_orders",
                                                  "volume_density_orders", "base_area_density") if k in M.__dict__})
    k = D.mode_stiffness.subs({D.ell: l, D.sigma_bar: sb})
    assert not prove_zero(k - (l + 2) * (l - 1) * (l * (l + 1) + sb)).proved
    assert prove_zero(k - (l + 2) * (l - 1) * (l * (l + 1) + 2 * sb)).proved

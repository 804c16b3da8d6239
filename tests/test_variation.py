"""Direct variation (Euler--Lagrange) against Guven's force."""

import pytest
import sympy as sp

from symgeom.algebra import prove_zero
from symgeom.errors import ChartError
from symgeom.geometry import charts
from symgeom.jets import jet, unknown
from symgeom.mechanics import energies as en
from symgeom.mechanics.membrane import MembraneMechanics
from symgeom.mechanics.variation import DirectVariation, direct_variation, euler_lagrange, partial
from symgeom.verify import membrane_identities as mi

kappa, kappabar, gamma, c0 = sp.symbols("kappa kappabar gamma c_0")


@pytest.mark.parametrize("E", [en.helfrich(kappa, kappabar), en.spontaneous_curvature(kappa, c0),
                               en.soap_film(gamma), en.soap_film(gamma, field=True)])
@pytest.mark.parametrize("name", ["monge", "revolution"])
def test_direct_variation_equals_guven(E, name):
    fields = None
    if E.fields and name == "revolution":
        fields = {gamma: unknown("gamma", charts.get(name).coords[1], real=True)}
    assert all(r == 0 for r in direct_variation(name, E, fields))


def test_stretching_at_fixed_number():
    assert direct_variation("monge", en.stretching(), conserved_as="N") == [0]
    # holding phi itself fixed (no particle conservation) is a different variation: the check fails
    r = direct_variation("monge", en.stretching())
    assert prove_zero(r[0]).status == "failed"


def test_monge_normal_force_is_minus_el():
    """Monge: n . z_hat = 1/sqrt g, so f_n = -delta E/delta h for a purely normal force."""
    dv = DirectVariation("monge", en.helfrich(kappa, kappabar=0))
    Fr = dv.mechanics.frame
    el = dv.euler_lagrange("h")
    fn = dv.mechanics.force_frame[2]
    assert Fr.residual(fn + el) == 0
    assert prove_zero(Fr.residual(fn - el)).status == "failed"  # the sign matters


def test_revolution_normal_force_is_minus_el_over_rho():
    dv = DirectVariation("revolution", en.helfrich(kappa, kappabar=0))
    Fr = dv.mechanics.frame
    rho = unknown("rho", dv.surface.coords[1], real=True)
    el = dv.euler_lagrange("rho")
    fn = dv.mechanics.force_frame[2]
    assert Fr.residual(fn * Fr.lift(rho) + el) == 0


def test_minimal_surface_el():
    """Soap film on Monge: delta A/delta h = -d_a(h_a/sqrt g), i.e. -2H sqrt g... checked against the formula."""
    S = charts.monge()
    M = MembraneMechanics(S, en.soap_film(gamma))
    Fr = M.frame
    x, y = S.coords
    h = unknown("h", x, y, real=True)
    L = Fr.lift(gamma * S.sqrt_g)
    # dL/dh_x through sqrtg: gamma h_x / sqrtg
    hx = jet(h, x)
    assert Fr.residual(partial(Fr, L, hx) - Fr.lift(gamma * hx * S.inv_sqrt_g)) == 0
    el = euler_lagrange(Fr, L, "h")
    expected = -(Fr.d(Fr.lift(gamma * hx * S.inv_sqrt_g), 0) + Fr.d(Fr.lift(gamma * jet(h, y) * S.inv_sqrt_g), 1))
    assert Fr.residual(el - expected) == 0


def test_direct_variation_identity_registered():
    from symgeom.verify.registry import collect
    names = {i.name for i in collect()}
    assert {"direct-variation", "f-bend", "viscous-force", "tab-forms"} <= names
    assert all(r == 0 for r in mi.direct_variation("monge"))


def test_errors():
    with pytest.raises(ChartError, match="unknown functions"):
        DirectVariation("sphere", en.helfrich())


@pytest.mark.slow
def test_direct_variation_perturbed_tube():
    """Two unknown functions (h, w): one residual each."""
    r = direct_variation("perturbed_tube", en.helfrich(kappa, kappabar=0))
    assert r == [0, 0]

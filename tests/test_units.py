"""Tests of symgeom.units: the dimension registry and the homogeneity check."""

import pytest
import sympy as sp

from symgeom.errors import SymgeomError
from symgeom.jets import RootSymbol, jet, unknown
from symgeom.units import Dim, DimensionError, DimensionRegistry, check_homogeneous, default_registry, dim

S = sp.Symbol


def test_declared_dimensions():
    r = default_registry("membrane")
    assert r["kappa"].name == "energy"
    assert r["gamma"].name == "force/length"
    assert r["mu"].name == "surface viscosity"
    assert r["eta"].name == "viscosity"
    assert r["zeta_r"] == r["eta"] * Dim.of(length=2)
    assert r["A"].name == "energy*length"
    assert r["f"].name == "pressure"
    assert default_registry("rod")["f"].name == "force/length"
    assert default_registry("rod")["kappa"].name == "1/length"


def test_lp_filament_discrepancy_named():
    reg = default_registry("rod")
    h = check_homogeneous(sp.Eq(S("l_p"), S("k_BT") / S("A")), reg)
    assert not h.ok
    assert "term 'k_BT/A' has dimension 1/length but the left side has length" in h.message
    assert check_homogeneous((S("l_p"), S("A") / S("k_BT")), reg).ok


def test_inhomogeneous_sum_inside_expression():
    reg = default_registry("membrane")
    e = S("kappa") * (S("q") ** 4 * S("a") ** 2 + 1) / S("a") ** 4
    h = check_homogeneous(e, reg)
    assert not h.ok and "1/length^2" in h.message
    assert check_homogeneous(S("kappa") * (S("q") ** 4 * S("a") ** 4 + 1) / S("a") ** 4, reg).ok


def test_jets_roots_and_functions():
    reg = default_registry("scales")
    z = S("z")
    h = unknown("h", z)
    assert dim(jet(h, z, z), reg).name == "1/length"
    w = RootSymbol("w", S("a") ** 2 + S("L") ** 2)
    assert dim(w, reg).name == "length"
    with pytest.raises(DimensionError):
        dim(sp.exp(S("a")), reg)
    assert dim(sp.log(S("L") / S("a")), reg).dimensionless
    assert dim(sp.Integral(S("kappa") / S("R") ** 2, S("dS")), reg).name == "energy"
    assert dim(sp.Derivative(sp.Function("h")(z), z), reg.with_(h="length")).dimensionless


def test_registry_is_a_frozen_value():
    reg = default_registry("scales")
    reg2 = reg.with_(foo="length")
    assert "foo" in reg2 and "foo" not in reg
    with pytest.raises(Exception):
        reg.entries = ()
    assert default_registry("scales") is reg  # built once, immutable
    with pytest.raises(DimensionError):
        reg["no_such_symbol"]
    with pytest.raises(SymgeomError):
        default_registry("nonsense")
    assert DimensionRegistry.from_mapping({"x": "length"})["x"].name == "length"


def test_sympy_quantities():
    import sympy.physics.units as u
    reg = default_registry()
    assert dim(4e-2 * u.pascal, reg).name == "pressure"
    assert Dim.from_sympy(u.energy).name == "energy"

"""Time scales and persistence lengths of Sec. II."""

import math

import pytest
import sympy as sp

from symgeom.errors import SymgeomError
from symgeom.mechanics import scales


def test_sopc_numbers_match_review():
    t = scales.sopc_timescales()
    assert t["tau_s"] == pytest.approx(5e-8)
    assert abs(math.log10(t["tau_s"] / 1e-7)) < 0.5  # review: "~1e-7 s" (same order of magnitude)
    assert t["tau_b"] == pytest.approx(100.0)
    # a 1 um ripple relaxes 1000 times faster than a 10 um one
    q1 = scales.tau_bend_membrane(1e-3, 1e-6, 1e-20).value
    assert t["tau_b"] / q1 == pytest.approx(1000.0)


def test_saffman_delbruck_lengths():
    ex = scales.saffman_delbruck_examples()
    assert ex["liposome"] == pytest.approx(1e-6)
    assert ex["polymersome"] == pytest.approx(5e-4)   # review: "~1 mm" (order of magnitude)
    assert scales.saffman_delbruck_length(1e-9, 1e-3).unit == "m"


def test_filament_time_scales_and_ratios():
    eta, Y, a, L = 1e-3, 1e9, 1e-8, 1e-5
    ts = scales.tau_stretch_filament(eta, Y, L, a).value
    tb = scales.tau_bend_filament_young(eta, Y, L, a).value
    A = scales.bend_modulus_from_young(Y, a).value
    assert scales.tau_bend_filament(eta, L, A).value == pytest.approx(tb)
    assert ts / tb == pytest.approx((a / L) ** 2)
    tt = scales.tau_twist_filament(eta, a, L, A).value    # C ~ A
    assert tt == pytest.approx(ts)
    assert scales.tau_bend_membrane_surface(1e-9, 1e-5, 1e-20).unit == "s"


def test_persistence_lengths():
    kT = scales.K_B * 300
    # DNA: l_p = 50 nm means A = 50 nm * kT
    assert scales.persistence_length_filament(50e-9 * kT).value == pytest.approx(50e-9)
    lp = scales.persistence_length_membrane(10 * kT, 1e-9).value
    assert lp == pytest.approx(1e-9 * math.exp(20 * math.pi))
    assert scales.persistence_length_membrane(200 * kT).value == math.inf


def test_dimensions_expose_the_printed_filament_formula():
    from sympy.physics import units as u

    rep = scales.dimension_report()
    assert rep["l_p printed (kT/A)"] == 1 / u.meter
    assert rep["l_p corrected (A/kT)"] == u.meter
    for k in ("tau_s filament", "tau_b filament", "tau_t filament", "tau_s membrane", "tau_b membrane",
              "tau_b membrane (surface)"):
        assert rep[k] == u.second, k
    assert rep["l_SD"] == u.meter


def test_membrane_persistence_derivation():
    d = scales.membrane_persistence_derivation()
    kT, kappa, L, lm, q = sp.symbols("kT kappa L l_mol q", positive=True)
    assert sp.simplify(d["amplitude"] - L**2 * kT / (kappa * q**4)) == 0
    assert sp.simplify(d["dn2"] - kT / (2 * sp.pi * kappa) * sp.log(L / lm)) == 0
    # with the limits as the review labels them the result has the wrong sign
    assert sp.simplify(d["dn2_review_limits"] + d["dn2"]) == 0
    assert sp.simplify(d["l_p"] - lm * sp.exp(2 * sp.pi * kappa / kT)) == 0


def test_bad_inputs():
    with pytest.raises(SymgeomError):
        scales.tau_bend_membrane(-1e-3, 1e-5, 1e-20)
    with pytest.raises(SymgeomError):
        scales.saffman_delbruck_length(0.0, 1e-3)
    with pytest.raises(SymgeomError):
        scales.persistence_length_filament(float("nan"))


def test_rft_time_scales_agree_with_section_two():
    eta, a, L, C = 1e-3, 1e-8, 1e-5, 4e-28
    from symgeom.mechanics.rod_motion import zeta_rot

    t_rft = scales.tau_twist_rft(zeta_rot(eta, a), L, C).value
    t_sec2 = scales.tau_twist_filament(eta, a, L, C).value
    assert t_rft / t_sec2 == pytest.approx(4 * math.pi)
    assert scales.tau_bend_rft(eta, L, C).value == pytest.approx(scales.tau_bend_filament(eta, L, C).value)

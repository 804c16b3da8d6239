"""The fluctuating periodic membrane (issue 18): exact Ornstein-Uhlenbeck modes against equipartition
k_BT/(L^2 (kappa q^4 + gamma q^2)) and the decay exp(-omega_q t), omega_q = (kappa q^3 + gamma q)/(4 eta),
both written out here independently of the simulator; a mutation (the Euler noise amplitude) is caught."""

from __future__ import annotations

import numpy as np
import pytest

from symgeom.errors import SymgeomError
from symgeom.problems.thermal.measure import membrane_relaxation_check, spectrum_shells
from symgeom.problems.thermal.membrane import (K_B, FluctuatingMembrane, MembraneThermalParams,
                                              OrnsteinUhlenbeckIntegrator)
from symgeom.problems.thermal.statistics import blocking_error, decay_rate

KT = K_B * 298.0
PARAMS = dict(kappa=20 * KT, eta=1e-3, T=298.0, L=10e-6)


def test_theory_arrays_are_the_closed_forms():
    m = FluctuatingMembrane(MembraneThermalParams(**PARAMS, n=8, gamma=1e-7))
    q = 2 * np.pi / PARAMS["L"] * np.hypot(2, 1)
    iy, ix = 1, 2
    assert np.isclose(m.q[iy, ix], q, rtol=1e-14)
    assert np.isclose(m.variance[iy, ix], KT / (PARAMS["L"] ** 2 * (PARAMS["kappa"] * q**4 + 1e-7 * q**2)), rtol=1e-12)
    assert np.isclose(m.rate[iy, ix], (PARAMS["kappa"] * q**3 + 1e-7 * q) / (4e-3), rtol=1e-12)
    assert m.variance[0, 0] == 0 and m.rate[0, 0] == 0


def test_equipartition_from_a_flat_start_at_large_steps():
    """Exact discretisation: from h = 0, frames 3/omega_min apart are at equilibrium in every mode."""
    p = MembraneThermalParams(**PARAMS, n=16)
    m = FluctuatingMembrane(p)
    dt = 3.0 / m.rate[m.rate > 0].min()
    movie = m.movie(120, dt, seed=4, start="flat")
    hq = movie.modes()[1:]
    shells = spectrum_shells(hq, m.variance, m.q, 2 * np.pi / p.L)
    assert shells["converged"].all()
    assert np.max(np.abs(shells["z"])) < 4.0
    assert np.max(np.abs(shells["ratio"] - 1)) < 0.3


def test_one_step_variance_is_exact_for_any_substeps():
    p = MembraneThermalParams(**PARAMS, n=32)
    m = FluctuatingMembrane(p)
    w = m.rate[m.rate > 0].min()
    for every in (1, 5):
        movie = m.movie(2, 0.3 / w, seed=11, start="flat", every=every)
        hq = movie.modes()[1]
        expected = m.variance * -np.expm1(-2 * m.rate * 0.3 / w)
        ok = expected > 0
        ratio = np.abs(hq[ok]) ** 2 / expected[ok]
        assert abs(ratio.mean() - 1) < 0.1          # ~1000 modes, each |xi|^2 exponential


def test_autocorrelation_decays_at_omega_q():
    out = membrane_relaxation_check(n=16, frames=1500)
    z = (out["measured"] - out["theory"]) / out["error"]
    assert len(z) >= 3 and np.max(np.abs(z)) < 4.0
    assert abs(out["ratio_mean"] - 1) < 4 * out["ratio_error"] + 1e-12


def test_euler_noise_amplitude_is_detected():
    """Mutation: the Euler-Maruyama amplitude sqrt(2 D dt) at a large step breaks equipartition."""
    p = MembraneThermalParams(**PARAMS, n=16)
    m = FluctuatingMembrane(p)
    rng = np.random.default_rng(2)
    dt = 1.0 / m.rate[m.rate > 0].min()
    frames = []
    run = OrnsteinUhlenbeckIntegrator(m.equilibrium_sample(rng), decay=np.exp(-m.rate * dt),
                                      amplitude=np.sqrt(2 * m.rate * m.variance * dt), noise=lambda: m.white_modes(rng),
                                      dt=dt)
    for _ in range(60):
        frames.append(run.step())
    shells = spectrum_shells(np.array(frames), m.variance, m.q, 2 * np.pi / p.L)
    assert np.max(np.abs(shells["z"])) > 10


def test_seeded_movies_are_reproducible_and_bad_parameters_refused():
    m = FluctuatingMembrane(MembraneThermalParams(**PARAMS, n=8))
    a, b = m.movie(5, 1e-3, seed=3), m.movie(5, 1e-3, seed=3)
    assert np.array_equal(a.h, b.h) and not np.array_equal(a.h, m.movie(5, 1e-3, seed=4).h)
    assert np.allclose(a.h.mean(axis=(1, 2)), 0, atol=1e-20)
    with pytest.raises(SymgeomError, match="n must be an even"):
        MembraneThermalParams(**PARAMS, n=7)
    with pytest.raises(SymgeomError, match="kappa"):
        MembraneThermalParams(**{**PARAMS, "kappa": -1.0})
    with pytest.raises(SymgeomError, match="start"):
        m.movie(3, 1e-3, seed=1, start="hot")


def test_blocking_error_of_a_correlated_series():
    """AR(1) with phi = 0.9: the standard error of the mean is sqrt(var (1 + phi)/(1 - phi)/n)."""
    rng = np.random.default_rng(5)
    n, phi = 2**15, 0.9
    x = np.empty(n)
    x[0] = rng.standard_normal() / np.sqrt(1 - phi**2)
    noise = rng.standard_normal(n)
    for k in range(1, n):
        x[k] = phi * x[k - 1] + noise[k]
    est = blocking_error(x)
    exact = np.sqrt(1 / (1 - phi**2) * (1 + phi) / (1 - phi) / n)
    assert est.converged and 0.8 < est.error / exact < 1.2
    omega, err = decay_rate(x, 1.0)
    assert abs(omega + np.log(phi)) < 4 * err
    assert not blocking_error(x[:6]).converged          # fewer than MIN_BLOCKS samples

"""The periodic Monge membrane solver against the linear theory (Sec. IV E)."""

import numpy as np
import pytest

from symgeom.problems.flat_membrane.solver import DynamicsError, MongeMembrane, MongeParams
from symgeom.errors import SymgeomError


@pytest.fixture(scope="module")
def membrane():
    return MongeMembrane(MongeParams(kappa=1.3, eta=0.7, gamma=0.4, lx=2 * np.pi, ly=3.0, nx=32, ny=24))


@pytest.mark.parametrize("mode", [(1, 0), (0, 1), (2, 1), (3, 2)])
def test_small_modes_relax_at_linear_rate(membrane, mode):
    measured, linear = membrane.mode_rate(*mode, amplitude=1e-7)
    assert abs(measured / linear - 1) < 1e-6


def test_linear_rate_formula():
    m = MongeMembrane(MongeParams(kappa=2.0, eta=0.5, gamma=0.0, nx=8, ny=8))
    q = np.array([0.5, 1.0, 2.0])
    assert np.allclose(m.linear_rate(q), -2.0 * q**3 / (4 * 0.5))


def test_energy_decreases_monotonically_at_large_amplitude(membrane):
    X, Y = np.meshgrid(membrane.x, membrane.y)
    h0 = 0.6 * np.cos(X) + 0.4 * np.sin(2 * np.pi * Y / 3.0 + X) + 0.2 * np.cos(3 * X)
    res = membrane.solve(h0, 1.0, 0.01, save_every=5)
    assert np.all(np.diff(res.energy) < 0)
    assert res.energy[-1] < 0.9 * res.energy[0]
    # mean height is conserved (the q = 0 mode does not move)
    assert abs(res.h[-1].mean() - h0.mean()) < 1e-12


def test_mutated_mobility_is_detected(membrane):
    """The rate check is not vacuous: a wrong mobility (1/(2 eta q)) misses the linear rate."""
    m = MongeMembrane(membrane.params)
    m._mobility = m._mobility * 2
    measured, linear = m.mode_rate(1, 0, amplitude=1e-7)
    assert abs(measured / linear - 1) > 0.5


def test_bad_input():
    with pytest.raises(SymgeomError, match="kappa"):
        MongeParams(kappa=-1.0, eta=1.0)
    with pytest.raises(SymgeomError, match="even"):
        MongeParams(kappa=1.0, eta=1.0, nx=7)
    m = MongeMembrane(MongeParams(kappa=1.0, eta=1.0, nx=8, ny=8))
    with pytest.raises(DynamicsError, match="shape"):
        m.solve(np.zeros((4, 4)), 1.0, 0.1)
    bad = np.zeros((8, 8))
    bad[0, 0] = np.nan
    with pytest.raises(DynamicsError, match="non-finite"):
        m.solve(bad, 1.0, 0.1)


def test_blow_up_names_time_and_step_and_keeps_the_last_good_state(membrane):
    """An anti-diffusive (sign-flipped) mobility makes the explicit remainder grow: the run stops with
    a DynamicsError naming the Monge run, the time and the step, the last good heights in err.state."""
    m = MongeMembrane(membrane.params)
    m._mobility = -m._mobility
    X, Y = np.meshgrid(m.x, m.y)
    h0 = 1e-3 * np.cos(X)
    reports = []
    with pytest.raises(DynamicsError, match=r"the Monge run: blew up \(max \|h\| grew by .* > max_growth = 10\) "
                                            r"at t = \S+ \(step \d+\); last good state") as info:
        m.solve(h0, 50.0, 0.1, max_growth=10.0, progress=reports.append)
    err = info.value
    assert err.state.shape == h0.shape and np.all(np.isfinite(err.state))
    assert 1 < np.abs(err.state).max() / 1e-3 <= 10 and err.step == len(reports) and err.t == reports[-1].t

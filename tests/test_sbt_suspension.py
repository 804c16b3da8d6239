"""Several filaments in slender-body theory: the far field of a neighbour, the pair sedimenting
faster than one, the fast multipole method against the direct sum, touching filaments."""

import math

import numpy as np
import pytest

from symgeom.errors import DynamicsError, SymgeomError
from symgeom.problems.rft_filament.flows import LinearFlow
from symgeom.problems.rft_filament.rodgrid import straight_state
from symgeom.problems.sbt_filament.mobility import SBTParams
from symgeom.problems.sbt_filament.suspension import SBTSuspension, have_fmm, induced_velocity


def _speed(res, t):
    return float((res.r[-1, 0] - res.r[0, 0]).mean() / t)


def test_a_far_neighbour_is_a_stokeslet_and_a_near_one_speeds_the_pair_up():
    p = SBTParams(A=1.0, mu=1.0, radius=0.01, n=12)
    r = straight_state(p.rft_params())
    alone = _speed(SBTSuspension(p, 1, gravity=(1.0, 0.0, 0.0)).solve([r], 0.05, 0.01)[0], 0.05)
    gains = []
    for d in (0.3, 10.0):
        pair = SBTSuspension(p, 2, gravity=(1.0, 0.0, 0.0)).solve([r, r + np.array([[0.0], [d], [0.0]])], 0.05, 0.01)
        gains.append(_speed(pair[0], 0.05) - alone)
        assert abs(_speed(pair[1], 0.05) - _speed(pair[0], 0.05)) < 1e-12
    # at d = 10 L the neighbour's flow is that of its total weight W = 1 as a Stokeslet: W/(8 pi mu d)
    assert abs(gains[1] / (1.0 / (8 * math.pi * 10.0)) - 1) < 2e-3
    assert gains[0] > 10 * gains[1] > 0


@pytest.mark.skipif(not have_fmm(), reason="the optional fmm3dpy is not installed")
def test_fmm_agrees_with_the_direct_sum():
    p = SBTParams(A=1.0, mu=0.7, radius=0.01, n=12)
    rng = np.random.default_rng(1)
    pos = [rng.normal(size=(3, 12)) * 0.1 + rng.normal(size=(3, 1)) * 3 for _ in range(30)]
    forces = [rng.normal(size=(3, 12)) for _ in range(30)]
    direct = induced_velocity(pos, forces, p)
    fast = induced_velocity(pos, forces, p, fmm=True, fmm_eps=1e-10)
    scale = max(np.abs(u).max() for u in direct)
    assert max(np.abs(a - b).max() for a, b in zip(direct, fast)) < 1e-8 * scale
    default = induced_velocity(pos, forces, p, fmm=True)                     # eps = 1e-8
    assert max(np.abs(a - b).max() for a, b in zip(direct, default)) < 1e-6 * scale


def test_fmm_refused_cleanly_without_the_package(monkeypatch):
    import builtins
    real = builtins.__import__

    def no_fmm(name, *args, **kw):
        if name == "fmm3dpy":
            raise ImportError("no fmm3dpy")
        return real(name, *args, **kw)
    monkeypatch.setattr(builtins, "__import__", no_fmm)
    with pytest.raises(SymgeomError, match="fmm3dpy"):
        SBTSuspension(SBTParams(A=1.0, mu=1.0, radius=0.01, n=10), 2, fmm=True)


def test_touching_filaments_stop_the_run_naming_the_pair_and_the_distance(tmp_path):
    p = SBTParams(A=1.0, mu=1.0, radius=0.01, n=10)
    r = straight_state(p.rft_params())
    with pytest.raises(DynamicsError, match=r"filament 0 and filament 1 touch or cross \(distance 0.015"):
        SBTSuspension(p, 2).solve([r, r + np.array([[0.0], [0.015], [0.0]])], 0.1, 0.05)
    # a straining flow brings two parallel fibers together: y -> y e^{-t} would touch at t = ln 5; the
    # fluid squeezed out between them slows the approach
    flow = LinearFlow(np.diag([0.0, -1.0, 1.0]))
    pair = SBTSuspension(p, 2, flow=flow)
    start = [r + np.array([[0.0], [-0.05], [-0.5]]), r + np.array([[0.0], [0.05], [-0.5]])]
    with pytest.raises(DynamicsError, match="filament 0 and filament 1 touch") as err:
        pair.solve(start, 3.0, 0.1, checkpoint=str(tmp_path / "last"))
    assert 1.5 < err.value.t < 2.6
    saved = np.load(tmp_path / "last.npz")
    gap = saved["r"][1, 1] - saved["r"][0, 1]
    assert abs(float(saved["t"]) - err.value.t) < 1e-12 and gap.min() > 0.02     # the last good state

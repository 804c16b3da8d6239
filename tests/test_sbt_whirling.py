"""The twirling filament with slender-body hydrodynamics: the linear onset (against the RFT
ultraspherical solver without the nonlocal part, and against the nonlinear SBT run with it)."""

import numpy as np

from symgeom.problems.rft_filament.rodgrid import beam_mode, straight_state
from symgeom.problems.sbt_filament.solver import End, SBTFilament
from symgeom.problems.sbt_filament.whirling import growth_rate, onset, whirling_params
from symgeom.problems.twirling import linear as twirling


def test_without_the_nonlocal_part_the_onset_is_rfts():
    rft = twirling.onset(n=48)
    local = onset(n=32, nonlocal_part=False)
    assert abs(local.omega_c / rft.omega_c - 1) < 1e-6
    assert abs(local.chi / rft.chi - 1) < 1e-6


def test_nonlocal_hydrodynamics_lowers_the_onset_and_tends_to_rft_as_the_filament_thins():
    onsets = [onset(n=32, radius=a).omega_c for a in (1e-2, 1e-4, 1e-8)]
    rft = onset(n=32, nonlocal_part=False).omega_c
    assert onsets[0] < onsets[1] < onsets[2] < rft
    assert abs(onset(n=24).omega_c / onsets[0] - 1) < 1e-7          # converged in n


def test_the_nonlinear_sbt_run_grows_at_the_linear_rate():
    params = whirling_params(n=20)
    W = 1.05 * onset(n=32).omega_c
    lam = growth_rate(W, whirling_params(n=32))
    rod = SBTFilament(params, base=End("clamped", omega=W), tip=End("free"))
    phi, _ = beam_mode("clamped-free", rod.s, 1.0)
    r0 = straight_state(params.rft_params())
    r0[0] = 1e-6 * phi
    res = rod.solve(r0, W * (rod.s - 1.0), 0.6, 2e-3, save_every=5, order=3)
    xi = res.r[:, 0, -1] + 1j * res.r[:, 1, -1]
    k = len(res.t) // 2
    growth = np.polyfit(res.t[k:], np.log(np.abs(xi[k:])), 1)[0]
    precession = np.polyfit(res.t[k:], np.unwrap(np.angle(xi))[k:], 1)[0]
    assert lam.real > 0 and abs(growth / lam.real - 1) < 5e-3
    assert abs(abs(precession) / abs(lam.imag) - 1) < 1e-3

"""Scene model ``filament.relaxation``: a filament released from a bending mode of any end pair.
"""

from __future__ import annotations

import numpy as np

from ...errors import SceneError
from ...scenemodel import (Model, ModelOutput, TIME_OPTIONS, boundary_value, json_values, number_option,
                           relative_difference, twist_kept)
from ..rft_filament.scene import (AXIS, FILAMENT_PARAMETERS, MIN_FILAMENT_POINTS, POINTS_PER_MODE, amplitude_figure,
                                  build_filament, filament_modules, filament_units, grid_points, initial_amplitude,
                                  initial_deflection, solve_filament, solve_times, tip_slides)

__all__ = ["MAX_RATE_STEP", "MODELS", "RELAXATION_ENDS", "run_relaxation"]


RELAXATION_ENDS = tuple((b, t) for b in ("free", "clamped", "hinged") for t in ("free", "clamped", "hinged"))


MAX_RATE_STEP = 0.5
"""A relaxation needs (decay rate) x dt <= 0.5: beyond it the second-order step's amplification factor of
the mode is complex (BDF2: 1 + 2 rate dt < 0 in z = -rate dt), the amplitude oscillates and can change sign."""


def _relaxation_setup(plan):
    """Ends, mode, grid and initial shape of a relaxation, checked (plan time and run time)."""
    u = filament_units(plan)
    ends = (boundary_value(plan, "base", "clamped"), boundary_value(plan, "tip", "free"))
    mode = number_option(plan, "mode", 1, int)
    n = grid_points(plan, 24)
    need = max(MIN_FILAMENT_POINTS, POINTS_PER_MODE * mode)
    if n < need:
        raise SceneError(f"question.n: bending mode {mode} needs n >= {need} Chebyshev points ({POINTS_PER_MODE} per "
                         f"mode) to resolve its shape and decay rate, got {n}")
    amp = initial_amplitude(plan, u)
    s, h, beta, r0 = initial_deflection(plan, ends, mode, n, amp)
    T, dt = solve_times(plan, u, u.tau / beta**4, 200)
    if beta**4 * dt > MAX_RATE_STEP:
        raise SceneError(f"question.{'dt' if 'dt' in plan.scene.options else 'steps'}: the mode decays at rate "
                         f"{beta**4 / u.tau:.3g} 1/s, and rate x dt = {beta**4 * dt:.3g} > {MAX_RATE_STEP:g}: the "
                         f"time stepping would not follow the decay (its amplitude factor per step turns "
                         f"oscillatory); use dt <= {MAX_RATE_STEP / beta**4 * u.tau:.3g} s")
    return u, ends, mode, n, amp, h, beta, r0, T, dt


def _check_relaxation(plan):
    _relaxation_setup(plan)
    return ()


def run_relaxation(plan, ctx) -> ModelOutput:
    """Relaxation of a bending mode of a filament (Sec. III E; eq. reqn, nonlinear RFT).

    The rod starts displaced across its axis by ``amplitude`` times the n-th linear beam mode of its
    (base, tip) ends (``question.mode``, default 1; max |displacement| = amplitude, SI metres) and
    relaxes; the decay rate of its projection on the mode is compared with (beta_n L)^4 A/(zeta_perp L^4).
    Both ends pinned (clamped or hinged): the tip slides along the axis (:func:`tip_slides`).

    Scaling: L = A = zeta_perp = 1, time tau_b = zeta_perp L^4/A; twist (C/A, zeta_r/(zeta_perp L^2))
    only when the plan keeps it -- otherwise the kernel is the bend-only one and Omega_3 is not
    evolved.  Returns the measured decay rate (SI) vs the linear one, and E(t).
    """
    from ...dynamics.filament import End
    u, ends, mode, n, amp, phi, beta, r0, T, dt = _relaxation_setup(plan)
    twist = twist_kept(plan)
    slides = tip_slides(*ends)
    rod, p, kern = build_filament(plan, ctx, twist=twist, base=End(ends[0]),
                             tip=End(ends[1], slide=AXIS if slides else None), n=n)
    res = solve_filament(rod, r0, None, T, dt, ctx, save_every=max(1, int(round(T / dt / 20))))
    w = rod.weights                  # Clenshaw-Curtis weights of the solver's grid
    norm = float(w @ (phi * phi))
    proj = np.array([w @ (r[0] * phi) for r in res.r]) / norm       # = amp at t = 0 (r0[0] = amp phi)
    measured = -np.log(proj[-1] / proj[0]) / res.t[-1]
    energy = np.array([rod.energy(r, Om) for r, Om in zip(res.r, res.Omega3)])
    lin = beta**4
    summary = json_values(decay_rate=measured / u.tau, linear_decay_rate=lin / u.tau, rel_diff=relative_difference(measured, lin),
                  decay_rate_dimensionless=measured, beta=beta, mode=mode, ends="-".join(ends), tip_slides=slides,
                  twist=twist, steps=res.nsteps, dt=dt * u.tau, t_end=T * u.tau, n=n, amplitude=amp * u.L,
                  max_length_drift=float(res.length_drift.max()), tau_b=u.tau,
                  energy_ratio=float(energy[-1] / energy[0]) if energy[0] else "nan",
                  kernel=kern.name,
                  note="amplitude: max transverse displacement of the initial shape amplitude x mode (m); "
                       "mode_amplitude: projection int x h ds / int h^2 ds on the mode h (max |h| = 1)")
    arrays = {"t": res.t * u.tau, "mode_amplitude": proj * u.L, "energy": energy * u.A / u.L,
              "r": res.r * u.L, "s": rod.s * u.L}
    return ModelOutput(summary, arrays, (amplitude_figure(arrays, "mode amplitude (m)", "mode_amplitude"),
                                         amplitude_figure(arrays, "bending energy (J)", "energy")))


MODELS = (
    Model("filament.relaxation", FILAMENT_PARAMETERS, ("zeta_par", "C", "zeta_r", "amplitude"), run_relaxation,
          "relaxation of a bending mode: decay rate vs (beta_n L)^4 A/(zeta_perp L^4)", filament_modules,
          options=("n", "mode") + TIME_OPTIONS, diagram_metric=(("decay_rate", "1/s"),), 
          plan_requires=("L", "A", "zeta_perp", "zeta_par"), boundaries=RELAXATION_ENDS, check=_check_relaxation,
          boundary_note="a relaxation has neither a motor (base = \"motor\" needs omega0 > 0: the twirling "
                        "models) nor a driven base (base = \"driven\" needs omega: filament.driven)"),
)

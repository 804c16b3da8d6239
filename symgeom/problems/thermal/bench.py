"""``symgeom bench thermal``: statistical error against wall time for the fluctuating membrane and filament.

* **membrane** (64 x 64 box, kappa = 20 k_BT): movies of increasing length, frames 1/omega_min
  apart, each fitted by :func:`~symgeom.problems.thermal.flicker.fit_flicker`; the stated error of
  kappa and the actual deviation against the wall time (simulation + fit).  The target is 1% on kappa
  in <= 10 s.  Baseline of the same run: Euler-Maruyama on the same modes at its stability limit
  dt = 1/omega_max, timed per step and scaled to the same movie (the exact OU step needs one step per
  frame at any dt).
* **filament** (L/l_p = 10 and 0.1, 8 segments, 24 filaments): l_p and its error against the wall
  time, and the step-size dependence of the bond correlation <t_i . t_{i+1}> against the exact L(K)
  from an exact equilibrium start -- how small dt must be for each; baseline: the cost of a step
  without the drift (which is biased: tests/test_thermal_filament.py).
"""

from __future__ import annotations

import time

import numpy as np

__all__ = ["run"]


def _membrane_rows(quick):
    from .flicker import fit_flicker
    from .measure import ROW_MEMBRANE
    from .membrane import FluctuatingMembrane, MembraneThermalParams
    p = MembraneThermalParams(**ROW_MEMBRANE, n=64)
    m = FluctuatingMembrane(p)
    slow = float(m.rate[m.rate > 0].min())
    rows = []
    for frames in ((16, 32) if quick else (16, 32, 64, 128)):
        t0 = time.perf_counter()
        movie = m.movie(frames, 1.0 / slow, seed=1)
        fit = fit_flicker({"h": movie.h, "dx": movie.dx, "dt": movie.dt, "T": p.T}, qmax_fraction=0.5)
        wall = time.perf_counter() - t0
        rows.append({"case": "membrane 64x64", "frames": frames, "seconds": wall, "kappa_error": fit.kappa_error / p.kappa,
                     "kappa_deviation": abs(fit.kappa / p.kappa - 1)})
    # Euler-Maruyama baseline: one explicit step of every mode at dt = 1/omega_max
    rng = np.random.default_rng(0)
    dt = 1.0 / float(m.rate.max())
    state = m.equilibrium_sample(rng)
    amp = np.sqrt(2 * m.rate * m.variance * dt)
    steps = 50 if quick else 200
    t0 = time.perf_counter()
    for _ in range(steps):
        state = state - m.rate * dt * state + amp * m.white_modes(rng)
    per_step = (time.perf_counter() - t0) / steps
    steps_per_frame = (1.0 / slow) / dt
    return rows, per_step, steps_per_frame


def _filament_rows(quick):
    from .measure import filament_persistence_check
    rows = []
    for ratio in (10.0, 0.1):
        for steps in ((100,) if quick else (100, 200, 400)):
            t0 = time.perf_counter()
            out = filament_persistence_check(L_over_lp=ratio, steps=steps, burn=0, dt_fast=0.1 if ratio > 1 else 0.5)
            rows.append({"case": f"filament L/l_p = {ratio:g}", "steps": steps, "seconds": time.perf_counter() - t0,
                         "lp_ratio": out["lp_ratio"], "lp_error": out["lp_ratio_error"]})
    scan = []
    for ratio, steps_list in ((10.0, (0.05, 0.2, 1.0)), (0.1, (0.5, 2.0, 8.0))):
        for dt_fast in (steps_list[:2] if quick else steps_list):
            out = filament_persistence_check(L_over_lp=ratio, steps=200, burn=0, dt_fast=dt_fast, seed=7)
            mean, err, exact = out["bond"]
            scan.append({"case": f"filament L/l_p = {ratio:g}", "dt_over_fastest": dt_fast,
                         "one_minus_bond": 1 - mean, "error": err, "exact": 1 - exact,
                         "bias_in_errors": (mean - exact) / err if err > 0 else float("inf")})
    return rows, scan


def _cost_ratio():
    from .filament import BrownianFilament, BrownianParams
    from .measure import ROW_FILAMENT
    from ...mechanics.scales import K_B
    base = ROW_FILAMENT
    p = BrownianParams(A=base["L"] / 10 * K_B * base["T"], zeta_perp=base["zeta_perp"], zeta_par=base["zeta_par"],
                       L=base["L"], T=base["T"], n=8)
    f = BrownianFilament(p)
    times = {}
    for drift in ("none", "rfd"):
        t0 = time.perf_counter()
        f.run(batch=24, steps=40, dt=0.1 * f.fastest_time(), seed=0, drift=drift)
        times[drift] = time.perf_counter() - t0
    return times["rfd"] / times["none"]


def run(quick: bool = False) -> dict:
    """The benchmark (module docstring).

    Returns
    -------
    dict
        ``title``, ``rows`` and ``text`` (a Markdown section).
    """
    mrows, per_step, steps_per_frame = _membrane_rows(quick)
    frows, scan = _filament_rows(quick)
    ratio = _cost_ratio()
    lines = ["## thermal", "",
             "Statistical error against wall time (`symgeom bench thermal`); fixed seeds; errors by blocking.", "",
             "| case | frames / steps | wall time (s) | stated error | actual deviation |", "|---|---|---|---|---|"]
    for r in mrows:
        lines.append(f"| {r['case']} | {r['frames']} frames | {r['seconds']:.2f} | kappa {100 * r['kappa_error']:.2f}% | "
                     f"{100 * r['kappa_deviation']:.2f}% |")
    for r in frows:
        lines.append(f"| {r['case']} | {r['steps']} steps | {r['seconds']:.2f} | l_p {100 * r['lp_error']:.1f}% | "
                     f"{100 * abs(r['lp_ratio'] - 1):.1f}% |")
    reach = [r for r in mrows if r["kappa_error"] <= 0.01]
    lines += ["", ("membrane: 1% on kappa (64 x 64) after " f"{reach[0]['seconds']:.2f} s ({reach[0]['frames']} frames)"
                   if reach else "membrane: 1% on kappa not reached by the movies of this run"),
              f"Euler-Maruyama baseline at its stability limit dt = 1/omega_max: {per_step * 1e3:.2f} ms a step, "
              f"{steps_per_frame:.3g} steps a frame: {per_step * steps_per_frame:.3g} s a frame, "
              f"{per_step * steps_per_frame * mrows[0]['frames'] / mrows[0]['seconds']:.3g} x the exact OU movie of "
              f"{mrows[0]['frames']} frames.", "",
              "Step-size dependence of the filament (from an exact equilibrium start, 200 steps, 24 filaments): "
              "1 - <t_i . t_i+1> against the exact 1 - L(K).", "",
              "| case | dt / fastest time | 1 - bond | error | exact | bias (errors) |", "|---|---|---|---|---|---|"]
    for r in scan:
        lines.append(f"| {r['case']} | {r['dt_over_fastest']:g} | {r['one_minus_bond']:.5f} | {r['error']:.5f} | "
                     f"{r['exact']:.5f} | {r['bias_in_errors']:+.1f} |")
    lines += ["", f"cost of a filament step with the drift (random finite differences) / without: {ratio:.2f}", ""]
    return {"title": "thermal", "rows": mrows + frows + scan + [{"case": "rfd cost ratio", "ratio": ratio}],
            "text": "\n".join(lines)}

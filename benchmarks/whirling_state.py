"""Follow the twirling filament above onset with the nonlinear solver: convergence study (issue 7).

    python benchmarks/whirling_state.py                      # the study: 1.02, 1.05 omega_c x 2 n x 2 dt
    python benchmarks/whirling_state.py --quick              # one short run (smoke test)
    python benchmarks/whirling_state.py --one 1.05 2e-3 14 20   # one run: omega_0/omega_c, dt, t_end, n
    python benchmarks/whirling_state.py --json out.json      # also write the rows as JSON

Units: L = A = zeta_perp = 1, zeta_r = C = 1, zeta_par/zeta_perp = 1/2; onset omega_c = 8.8651.
Each run starts from the straight rod with the steady motor twist (eq. ExTwistProfile) and a
clamped-free mode of amplitude 1e-2, and integrates with the drift-free solver (implicit tension,
shape and twist solved together, SBDF3).  The
saturated amplitude is the mean of the tip's distance |x + i y|(L) from the axis over the last
quarter of the run; its relative change over that window measures how saturated the run is.  The
whirling frequency is the tip's mean angular velocity over the same window.
"""

import argparse
import json
import time

import numpy as np

from symgeom.problems.rft_filament.solver import End, Filament, FilamentParams, beam_mode, straight_state
from symgeom.problems.twirling import linear as twirling


def run(frac=1.05, dt=2e-3, t_end=14.0, n=20, order=3, progress=False, eps=1e-2):
    """One run; returns a dict with the saturated amplitude, frequency, drift and wall time."""
    W = frac * twirling.onset(n=48).omega_c
    p = FilamentParams(A=1.0, C=1.0, zeta_perp=1.0, zeta_par=0.5, zeta_r=1.0, L=1.0, n=n)
    rod = Filament(p, base=End("clamped", omega=W), tip=End("free"))
    phi, _ = beam_mode("clamped-free", rod.s, 1.0)
    r0 = straight_state(p)
    r0[0] = eps * phi
    Om0 = p.zeta_r * W * (rod.s - p.L) / p.C
    t0 = time.perf_counter()
    res = rod.solve(r0, Om0, t_end, dt, save_every=max(1, int(round(0.02 / dt))), progress=progress, order=order)
    wall = time.perf_counter() - t0
    xi = res.r[:, 0, -1] + 1j * res.r[:, 1, -1]
    amp = np.abs(xi)
    k = int(0.75 * len(res.t))
    window = amp[k:]
    freq = np.polyfit(res.t[k:], np.unwrap(np.angle(xi))[k:], 1)[0]
    return {"omega_over_omega_c": frac, "n": n, "dt": dt, "t_end": t_end, "order": order,
            "amplitude": float(window.mean()), "amplitude_change_last_quarter": float(window[-1] / window[0] - 1),
            "frequency": float(freq), "max_drift": float(res.length_drift.max()),
            "max_length_change": float(np.abs(res.length_change).max()), "seconds": wall,
            "t": res.t.tolist(), "tip_amplitude": amp.tolist()}


def study(t_end=14.0, fracs=(1.02, 1.05)):
    rows = []
    for frac in fracs:
        for n in (20, 28):
            for dt in (2e-3, 1e-3):
                r = run(frac, dt, t_end, n)
                print(f"{frac:5.2f} n={n:2d} dt={dt:.0e}: amplitude {r['amplitude']:.5f} L "
                      f"(last-quarter change {r['amplitude_change_last_quarter']:+.1e}), frequency {r['frequency']:.4f}, "
                      f"drift {r['max_drift']:.1e}, {r['seconds']:.1f} s", flush=True)
                rows.append(r)
    for frac in fracs:
        a = np.array([r["amplitude"] for r in rows if r["omega_over_omega_c"] == frac])
        print(f"{frac}: amplitude {a.mean():.5f} L, relative spread over n and dt {(a.max() - a.min()) / a.mean():.1e}")
    if len(fracs) < 2:
        return rows
    a2 = np.mean([r["amplitude"] for r in rows if r["omega_over_omega_c"] == 1.02])
    a5 = np.mean([r["amplitude"] for r in rows if r["omega_over_omega_c"] == 1.05])
    print(f"amplitude ratio A(1.05)/A(1.02) = {a5 / a2:.4f}; sqrt(0.05/0.02) = {np.sqrt(2.5):.4f} (supercritical scaling)")
    return rows


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--quick", action="store_true")
    ap.add_argument("--one", nargs=4, metavar=("FRAC", "DT", "T_END", "N"))
    ap.add_argument("--t-end", type=float, default=14.0)
    ap.add_argument("--frac", type=float, nargs="+", default=[1.02, 1.05])
    ap.add_argument("--json")
    a = ap.parse_args(argv)
    if a.quick:
        rows = [run(1.05, 1e-3, 1.0, 16)]
        print({k: v for k, v in rows[0].items() if k not in ("t", "tip_amplitude")})
    elif a.one:
        r = run(float(a.one[0]), float(a.one[1]), float(a.one[2]), int(a.one[3]), progress=True)
        for t, amp in zip(r["t"][::25], r["tip_amplitude"][::25]):
            print(f"{t:6.2f}  {amp:.5e}")
        rows = [r]
        print({k: v for k, v in r.items() if k not in ("t", "tip_amplitude")})
    else:
        rows = study(a.t_end, tuple(a.frac))
    if a.json:
        with open(a.json, "w") as f:
            json.dump(rows, f, indent=1)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())

"""Follow the twirling filament above onset with the nonlinear solver (issue 7, preliminary).

    python benchmarks/whirling_state.py 1.05 2e-4 10 20     # omega_0/omega_c, dt, t_end, n

Prints the tip amplitude |x + i y|(L)/L and the max | |r'| - 1 | every 0.5 time units
(units: L = A = zeta_perp = 1, zeta_r = C = 1, zeta_par/zeta_perp = 1/2; onset omega_c = 8.8651).
Measured in the first session: the amplitude saturates at 0.0953 (1.02 omega_c) and 0.1488
(1.05 omega_c; 0.1484 with n = 24, dt = 1e-4), i.e. ~ sqrt(omega_0 - omega_c): a supercritical
small-amplitude whirling branch in this RFT model.  |r'| drifts by 4e-4 to 6e-4 in these runs.
"""

import sys
import time

import numpy as np

from symgeom.dynamics.filament import End, Filament, FilamentParams, beam_mode, straight_state
from symgeom.stability import twirling


def main(frac=1.05, dt=2e-4, t_end=10.0, n=20):
    W = frac * twirling.onset(n=48).omega_c
    p = FilamentParams(A=1.0, C=1.0, zeta_perp=1.0, zeta_par=0.5, zeta_r=1.0, L=1.0, n=n)
    rod = Filament(p, base=End("clamped", omega=W), tip=End("free"))
    phi, _ = beam_mode("clamped-free", rod.s, 1.0)
    r0 = straight_state(p)
    r0[0] = 1e-3 * phi
    Om0 = p.zeta_r * W * (rod.s - p.L) / p.C
    t0 = time.time()
    res = rod.solve(r0, Om0, t_end, dt, save_every=max(1, int(round(0.5 / dt))), progress=True)
    amp = np.hypot(res.r[:, 0, -1], res.r[:, 1, -1])
    for t, a, d in zip(res.t, amp, res.length_drift):
        print(f"{t:6.2f}  {a:.4e}  {d:.2e}")
    print(f"wall {time.time() - t0:.1f} s")


if __name__ == "__main__":
    args = sys.argv[1:]
    main(*(float(a) for a in args[:3]), *(int(a) for a in args[3:4]))

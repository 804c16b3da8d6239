"""``symgeom bench vesicle``: shape branches against wall time and energy error; omega_l against N.

* Branches: continuation of the prolate and oblate branches over 100 values of v each (200 in
  all; ``quick``: 20 each) and of the stomatocyte branch over 20 values, Chebyshev collocation at
  the default resolution (tol 1e-10; the stomatocyte's neck: 1e-8, 257 points, 12 values of v); the
  energy error is measured against the same shapes solved again on twice the points at tol 1e-13.
* Baseline (same run): scipy's ``solve_bvp`` (4th-order collocation, tol 1e-8) on the same derived
  equations for a few prolate shapes from the converged Chebyshev solution: time per shape and its
  energy error against the reference.
* omega_l against N: the radial Stokes equations collocated on N Chebyshev points inside and outside
  (:mod:`symgeom.problems.vesicle.stokes_numeric`) against the generated kernel.

Timings run in a child process with single-threaded BLAS (the Newton systems are small and dense).
"""

from __future__ import annotations

_WORKER = r"""
import json, sys, time
import numpy as np
from symgeom.problems.vesicle import shapes as S
quick = sys.argv[1] == "1"
S._system(0.0)                                   # the derivation (once per process) outside the timings
nv = 20 if quick else 100
out = {"branches": [], "baseline": [], "omega": []}
for br, lo in (("prolate", 0.55), ("oblate", 0.52)):
    vs = np.linspace(0.99, lo, nv)
    t, c = time.perf_counter(), time.process_time()
    res = S.continue_branch(vs, br)
    dt, dc = time.perf_counter() - t, time.process_time() - c
    errs = []
    for s in res.shapes[::max(1, nv // 10)]:
        ref = S.solve_shape(s.v, br, s, S.ShapeOptions(tol=1e-13, nodes=2 * s.nodes - 1, max_nodes=1025))
        errs.append(abs(ref.energy - s.energy))
    out["branches"].append({"branch": br, "points": len(res.shapes), "requested": nv, "seconds": dt, "cpu_seconds": dc,
                            "max_energy_error": max(errs), "max_nodes": max(x.nodes for x in res.shapes),
                            "stopped": res.stopped})
    if br == "prolate":
        from scipy.integrate import solve_bvp
        rates = S._rates(0.0)
        for s in res.shapes[:: max(1, nv // 4)][:4]:
            v = s.v
            def fun(t, y, prm):
                L, sigma, p = prm
                return np.vstack([L * rates(y[:4], sigma, p), L * y[2], L * y[2]**2 * np.sin(y[0]), L * y[2] * y[1]**2 / 8])
            def bc(ya, yb, prm):
                return np.array([ya[0], ya[2], ya[3], ya[4], ya[5], ya[6], yb[0] - np.pi, yb[2], yb[4] - 2, yb[5] - 4 * v / 3])
            tt = np.linspace(0, 1, 201)
            y0 = np.vstack([np.array([np.interp(tt, s.t, y) for y in s.y[:4]]), np.zeros((3, tt.size))])
            t = time.perf_counter()
            sol = solve_bvp(fun, bc, tt, y0, p=[s.length, s.sigma, s.pressure], tol=1e-8, max_nodes=50000)
            dtb = time.perf_counter() - t
            t = time.perf_counter(); again = S.solve_shape(v, br, s); dtc = time.perf_counter() - t
            ref = S.solve_shape(v, br, s, S.ShapeOptions(tol=1e-13, nodes=2 * s.nodes - 1, max_nodes=1025))
            out["baseline"].append({"v": v, "solve_bvp_seconds": dtb, "solve_bvp_nodes": len(sol.x),
                                    "solve_bvp_error": abs(sol.y[6, -1] - ref.energy) if sol.success else None,
                                    "chebyshev_seconds": dtc, "chebyshev_error": abs(again.energy - ref.energy)})
vs = np.linspace(0.6, 0.5 if quick else 0.45, 4 if quick else 12)
so = S.ShapeOptions(tol=1e-8)                    # the neck: 257 points at 1e-8 (513 at 1e-10)
t, c = time.perf_counter(), time.process_time()
first = S.solve_shape(vs[0], "stomatocyte", options=so)
res = S.continue_branch(vs[1:], "stomatocyte", so, start=first)
dt, dc = time.perf_counter() - t, time.process_time() - c
out["branches"].append({"branch": "stomatocyte", "points": 1 + len(res.shapes), "requested": len(vs), "seconds": dt,
                        "cpu_seconds": dc,
                        "max_energy_error": None, "max_nodes": max(x.nodes for x in res.shapes), "stopped": res.stopped})
from symgeom.problems.vesicle import stokes_numeric as SN
from symgeom.codegen import load
K = load("vesicle")
SN.relaxation_rate(2, 0.0, 1.0, 8)                # the derivation outside the timings
for l in (2, 5, 10):
    exact = float(K.relaxation_rate(l=float(l), sigma_bar=10.0, eta_ratio=3.0).omega)
    for n in (4, 6, 8, 10, 12, 16, 24):
        t = time.perf_counter(); w = SN.relaxation_rate(l, 10.0, 3.0, n); dtn = time.perf_counter() - t
        out["omega"].append({"l": l, "N": n, "omega": w, "exact": exact, "rel_error": abs(w - exact) / exact, "seconds": dtn})
print(json.dumps(out))
"""


def run(quick: bool = False) -> dict:
    """Run the vesicle benchmark (see the module docstring).

    Returns
    -------
    dict
        ``title``, ``rows`` and the Markdown ``text``.
    """
    from ...benchmarking import run_worker

    out = run_worker(_WORKER, "1" if quick else "0", name="bench vesicle")
    rows = []
    lines = ["## Vesicle shapes and relaxation (`symgeom bench vesicle`)", "",
             "Continuation along v (Chebyshev collocation of the derived shape equation, Newton, tol 1e-10); energy "
             "error against the same shapes on twice the points at tol 1e-13; single-threaded BLAS.", "",
             "| branch | shapes (requested) | wall time (s) | CPU time (s) | CPU ms per shape | max |E error| | points | stopped |",
             "|---|---|---|---|---|---|---|---|"]
    total = 0
    for b in out["branches"]:
        rows.append({"kind": "branch", **b})
        total += b["points"] if b["branch"] != "stomatocyte" else 0
        err = "-" if b["max_energy_error"] is None else "%.1e" % b["max_energy_error"]
        lines.append("| %s | %d (%d) | %.2f | %.2f | %.0f | %s | %d | %s |" % (
            b["branch"], b["points"], b["requested"], b["seconds"], b["cpu_seconds"],
            1e3 * b["cpu_seconds"] / max(b["points"], 1), err,
            b["max_nodes"], (b["stopped"][:60] + "...") if b["stopped"] else "-"))
    pro_obl = sum(b["seconds"] for b in out["branches"] if b["branch"] != "stomatocyte")
    pro_cpu = sum(b["cpu_seconds"] for b in out["branches"] if b["branch"] != "stomatocyte")
    lines += ["", "Prolate + oblate: %d shapes in %.2f s wall, %.2f s CPU." % (total, pro_obl, pro_cpu), "",
              "Baseline: scipy solve_bvp (tol 1e-8) on the same equations, started from the converged shape:", "",
              "| v | solve_bvp ms | nodes | solve_bvp |E error| | Chebyshev ms | Chebyshev |E error| | speed ratio |",
              "|---|---|---|---|---|---|---|"]
    for b in out["baseline"]:
        rows.append({"kind": "baseline", **b})
        e = "-" if b["solve_bvp_error"] is None else "%.1e" % b["solve_bvp_error"]
        lines.append("| %.4f | %.0f | %d | %s | %.1f | %.1e | %.0fx |" % (
            b["v"], 1e3 * b["solve_bvp_seconds"], b["solve_bvp_nodes"], e, 1e3 * b["chebyshev_seconds"],
            b["chebyshev_error"], b["solve_bvp_seconds"] / b["chebyshev_seconds"]))
    lines += ["", "omega_l eta_out R^3/kappa (sigma_bar = 10, eta_in/eta_out = 3): radial Stokes equations on N "
              "Chebyshev points inside and outside against the generated kernel:", "",
              "| l | N | omega | rel. error | ms |", "|---|---|---|---|---|"]
    for w in out["omega"]:
        rows.append({"kind": "omega", **w})
        lines.append("| %d | %d | %.12g | %.1e | %.2f |" % (w["l"], w["N"], w["omega"], w["rel_error"], 1e3 * w["seconds"]))
    return {"title": "vesicle", "rows": rows, "text": "\n".join(lines)}

"""``symgeom bench scenes``: a plan that drops a physics runs faster, with the same answer.

The built-in scene ``filament-relaxation`` (a bent microtubule relaxing, no twist imposed) is run
twice in the same process: as planned (the plan drops twist -- it decouples from the shape at
linear order -- so the run uses the bend-only generated kernel ``filament_rft_bend`` and does not
evolve Omega_3), and planned with ``keep_all=True`` (the full Kirchhoff kernel ``filament_rft``,
twist evolved).  Both modules come from a fresh generated-module cache (the first, untimed run of
each renders it; the timed runs are cache hits).  Times are the best of interleaved repeats of the
whole model run, in a child process with single-threaded BLAS; the answer (the decay rate of the
lowest mode) must agree to ``TOLERANCE`` (relative), and each is compared with the linear theory
beta^4 A/(zeta_perp L^4).
"""

from __future__ import annotations

import json
import os
import subprocess
import sys

#: relative agreement required between the reduced and the keep-all decay rates
TOLERANCE = 1e-4

_WORKER = r"""
import json, sys, tempfile, time
from symgeom.scenes.scene import load
from symgeom.scenes.plan import plan
from symgeom.scenes.run import execute
quick = sys.argv[1] == "1"
reps = 2 if quick else 5
cache = tempfile.mkdtemp(prefix="symgeom-bench-scenes-")
sc = load("filament-relaxation")
plans = {"planned": plan(sc), "keep-all": plan(sc, keep_all=True)}
first = {k: execute(p, cache_dir=cache, progress=False) for k, p in plans.items()}   # renders the modules
best = {k: float("inf") for k in plans}
outs = {}
for _ in range(reps):
    for k, p in plans.items():
        t = time.perf_counter()
        out, info, _ = execute(p, cache_dir=cache, progress=False)
        best[k] = min(best[k], time.perf_counter() - t)
        outs[k] = (out, info)
rows = []
for k, p in plans.items():
    out, info = outs[k]
    s = out.summary
    tw = [t for t in p.terms if t.name == "twist"]
    rows.append({"run": k, "twist": bool(s["twist"]), "kernel": s["kernel"], "seconds": best[k],
                 "decay_rate": s["decay_rate"], "linear_decay_rate": s["linear_decay_rate"],
                 "rel_diff_linear": s["rel_diff"], "steps": s["steps"], "n": s["n"],
                 "cache_first": first[k][1][0]["status"], "cache_timed": info[0]["status"],
                 "twist_term": (tw[0].status + ": " + tw[0].reason) if tw else "-"})
print(json.dumps(rows))
"""


def run(quick: bool = False) -> dict:
    env = dict(os.environ, OPENBLAS_NUM_THREADS="1", OMP_NUM_THREADS="1", MKL_NUM_THREADS="1")
    root = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
    env["PYTHONPATH"] = root + os.pathsep + env.get("PYTHONPATH", "")
    res = subprocess.run([sys.executable, "-c", _WORKER, "1" if quick else "0"], env=env,
                         capture_output=True, text=True)
    if res.returncode != 0:
        raise RuntimeError(f"bench scenes worker failed:\n{res.stderr[-3000:]}")
    rows = json.loads(res.stdout.strip().splitlines()[-1])
    red = next(r for r in rows if r["run"] == "planned")
    full = next(r for r in rows if r["run"] == "keep-all")
    ratio = full["seconds"] / red["seconds"]
    agree = abs(red["decay_rate"] / full["decay_rate"] - 1)
    for r in rows:
        r["speedup_vs_keep_all"] = full["seconds"] / r["seconds"]
    ok = agree <= TOLERANCE
    lines = ["## Scenes: a plan that drops twist vs keep-all (`symgeom bench scenes`)", "",
             "Built-in scene `filament-relaxation` (clamped-free microtubule, lowest mode), run as planned and "
             "with `keep_all=True` in the same process; best of %d interleaved repeats of the whole model run "
             "(single-threaded BLAS), generated modules from the cache (first untimed run: %s / %s; timed: %s / %s)."
             % (2 if quick else 5, red["cache_first"], full["cache_first"], red["cache_timed"], full["cache_timed"]),
             "", "Plan's twist decision: " + red["twist_term"], "",
             "| run | twist | kernel | s per run | decay rate (1/s) | rel. diff vs linear | speed-up |",
             "|---|---|---|---|---|---|---|"]
    for r in rows:
        lines.append("| %s | %s | %s | %.3f | %.10g | %.1e | %.2fx |" % (
            r["run"], r["twist"], r["kernel"], r["seconds"], r["decay_rate"], r["rel_diff_linear"],
            r["speedup_vs_keep_all"]))
    lines += ["", "Planned run %.2fx faster than keep-all; decay rates agree to %.1e relative (tolerance %.0e: %s)."
              % (ratio, agree, TOLERANCE, "met" if ok else "NOT met")]
    return {"title": "scenes", "rows": rows, "text": "\n".join(lines), "ratio": ratio, "agreement": agree,
            "tolerance": TOLERANCE, "ok": ok}

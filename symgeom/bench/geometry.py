"""``symgeom bench geometry``: symgeom against a plain-SymPy baseline, in one run.

Baseline: the textbook route -- ``sympy.Function`` for the unknown functions, ``Matrix`` algebra
for tangents, metric, inverse, Christoffel symbols and curvature, then ``simplify``.
symgeom: jets + cached Surface properties + the exact ring zero test / ``cancel``-based compact form.
"""

from __future__ import annotations

import time

import sympy as sp


def _timed(f, repeat=1):
    best, out = float("inf"), None
    for _ in range(repeat):
        t0 = time.perf_counter()
        out = f()
        best = min(best, time.perf_counter() - t0)
    return best, out


# ------------------------------------------------------------------ plain SymPy baseline
def _baseline_surface(r, coords):
    u, v = coords
    t = [r.diff(u), r.diff(v)]
    g = sp.Matrix(2, 2, lambda a, b: t[a].dot(t[b]))
    gi = g.inv()
    N = t[0].cross(t[1])
    n = N / sp.sqrt(N.dot(N))
    K = sp.Matrix(2, 2, lambda a, b: n.dot(t[b].diff(coords[a])))
    return t, g, gi, n, K


def _baseline_christoffel(g, gi, coords):
    return [[[sum(gi[c, d] * (g[d, b].diff(coords[a]) + g[d, a].diff(coords[b]) - g[a, b].diff(coords[d]))
                  for d in range(2)) / 2 for b in range(2)] for a in range(2)] for c in range(2)]


def _baseline_ricci_scalar(g, gi, coords):
    G = _baseline_christoffel(g, gi, coords)

    def Riem(r, s, m, n):
        e = G[r][n][s].diff(coords[m]) - G[r][m][s].diff(coords[n])
        return e + sum(G[r][m][l] * G[l][n][s] - G[r][n][l] * G[l][m][s] for l in range(2))
    Ric = sp.Matrix(2, 2, lambda s, n: sum(Riem(r, s, r, n) for r in range(2)))
    return sp.simplify(sum(gi[a, b] * Ric[a, b] for a in range(2) for b in range(2)))


def baseline_monge_HK():
    x, y = sp.symbols("x y", real=True)
    h = sp.Function("h")(x, y)
    _, g, gi, _, K = _baseline_surface(sp.Matrix([x, y, h]), (x, y))
    S = gi * K
    return sp.simplify(S.trace() / 2), sp.simplify(S.det())


def baseline_monge_ricci():
    x, y = sp.symbols("x y", real=True)
    h = sp.Function("h")(x, y)
    _, g, gi, _, _ = _baseline_surface(sp.Matrix([x, y, h]), (x, y))
    return _baseline_ricci_scalar(g, gi, (x, y))


def baseline_generic_egregium():
    u, v = sp.symbols("u v", real=True)
    X, Y, Z = (sp.Function(n)(u, v) for n in "XYZ")
    _, g, gi, _, K = _baseline_surface(sp.Matrix([X, Y, Z]), (u, v))
    Kdet = (gi * K).det()
    Rs = _baseline_ricci_scalar(g, gi, (u, v))
    return sp.simplify(Rs / 2 - Kdet)


# ------------------------------------------------------------------ symgeom
def symgeom_monge_HK():
    from ..algebra import compact
    from ..geometry import charts
    S = charts.monge()
    return compact(S.mean_curvature), compact(S.gaussian_curvature)


def symgeom_monge_ricci():
    from ..algebra import compact
    from ..geometry import charts
    return compact(charts.monge().ricci_scalar)


def symgeom_generic_egregium():
    from ..algebra import prove_zero
    from ..geometry import charts
    S = charts.generic()
    return prove_zero(S.intrinsic_gaussian_curvature - S.gaussian_curvature)


def run(quick: bool = False) -> dict:
    import subprocess
    import sys
    rows = []
    cases = [
        ("Monge patch: H and K", "baseline_monge_HK", "symgeom_monge_HK"),
        ("Monge patch: Ricci scalar", "baseline_monge_ricci", "symgeom_monge_ricci"),
        ("generic r(u,v): Theorema Egregium", "baseline_generic_egregium", "symgeom_generic_egregium"),
    ]
    for title, base, ours in cases:
        # each side in a fresh process, so that neither profits from the other's SymPy caches
        def measure(fn):
            # imports happen before the clock starts (sympy for both; symgeom's modules for symgeom)
            code = ("import time, sympy as sp; from symgeom.bench import geometry as G; "
                    "import symgeom.geometry, symgeom.algebra; t=time.perf_counter(); "
                    f"out=G.{fn}(); dt=time.perf_counter()-t; "
                    "print(dt); print(sp.count_ops(out) if not hasattr(out,'status') else out.status)")
            p = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=900)
            if p.returncode:
                raise RuntimeError(p.stderr[-2000:])
            dt, info = p.stdout.strip().splitlines()[-2:]
            return float(dt), info
        tb, ib = measure(base)
        ts, is_ = measure(ours)
        rows.append({"case": title, "baseline_s": round(tb, 3), "symgeom_s": round(ts, 3),
                     "speedup": round(tb / ts, 1), "baseline_out": ib, "symgeom_out": is_})
    rsc = symgeom_monge_ricci()  # noqa
    lines = ["## Geometry: symgeom vs plain SymPy (Matrix on sp.Function + simplify)", "",
             "| case | baseline (s) | symgeom (s) | speed-up | baseline output | symgeom output |",
             "|---|---|---|---|---|---|"]
    for r in rows:
        lines.append(f"| {r['case']} | {r['baseline_s']} | {r['symgeom_s']} | {r['speedup']}x | "
                     f"{r['baseline_out']} | {r['symgeom_out']} |")
    lines += ["", f"Monge Ricci scalar (symgeom, compact form, {sp.count_ops(rsc)} operations): `{rsc}`",
              "", "Output columns: operation count (`sympy.count_ops`) of the result, or the proof status. "
              "Each side runs in a fresh interpreter; imports are not timed."]
    return {"title": "geometry", "rows": rows, "text": "\n".join(lines)}

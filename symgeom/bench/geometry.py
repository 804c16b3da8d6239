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


# ------------------------------------------------------------------ explicit charts (issue 16)
def _explicit(name):
    """(position, coords, symbols) of the explicit charts of the issue-16 rows, in plain SymPy."""
    th, ph, z = sp.symbols("theta phi z", real=True)
    if name == "torus":
        R, r = sp.symbols("R r", positive=True)
        rho = R + r * sp.cos(th)
        return sp.Matrix([rho * sp.cos(ph), rho * sp.sin(ph), r * sp.sin(th)]), (th, ph)
    if name == "revolution_cos":
        a, b = sp.symbols("a b", positive=True)
        rho = a + b * sp.cos(z)
        return sp.Matrix([rho * sp.cos(ph), rho * sp.sin(ph), z]), (ph, z)
    if name == "ellipsoid":
        a, b, c = sp.symbols("a b c", positive=True)
        return sp.Matrix([a * sp.sin(th) * sp.cos(ph), b * sp.sin(th) * sp.sin(ph), c * sp.cos(th)]), (th, ph)
    raise KeyError(name)


def baseline_fbend_unsimplified(name):
    """The review's n . f_bend = -2 kappa (nabla^2 H + 2H^3 - 2HK) in plain SymPy, not simplified."""
    r, coords = _explicit(name)
    kappa = sp.Symbol("kappa")
    _, g, gi, _, K = _baseline_surface(r, coords)
    Sh = gi * K
    H, KG = Sh.trace() / 2, Sh.det()
    sg = sp.sqrt(g.det())
    lap = sum(sp.diff(sg * sum(gi[a, b] * sp.diff(H, coords[b]) for b in range(2)), coords[a]) for a in range(2)) / sg
    return -2 * kappa * (lap + 2 * H**3 - 2 * H * KG)


def baseline_fbend(name):
    return sp.simplify(baseline_fbend_unsimplified(name))


def baseline_torus_fbend():
    return baseline_fbend("torus")


def baseline_revolution_cos_fbend():
    return baseline_fbend("revolution_cos")


def baseline_ellipsoid_fbend():
    return baseline_fbend("ellipsoid")


def _symgeom_fbend(name):
    from ..geometry import charts
    from ..geometry.surface import Surface
    from ..mechanics.energies import helfrich
    from ..mechanics.membrane import MembraneMechanics
    if name == "revolution_cos":
        S = Surface(["(a + b*cos(z))*cos(phi)", "(a + b*cos(z))*sin(phi)", "z"], ("phi", "z"), name=name)
    else:
        S = charts.get(name)
    M = MembraneMechanics(S, helfrich(kappabar=0))
    return M.frame.readable(M.force_frame[2])


def symgeom_torus_fbend():
    return _symgeom_fbend("torus")


def symgeom_revolution_cos_fbend():
    return _symgeom_fbend("revolution_cos")


def symgeom_ellipsoid_fbend():
    return _symgeom_fbend("ellipsoid")


def fbend_error(name, result, points=3, seed=7) -> float:
    """Largest relative difference between ``result`` and the plain-SymPy review form at random points."""
    import random
    import mpmath
    ref = baseline_fbend_unsimplified(name)
    rng = random.Random(seed)
    syms = sorted(ref.free_symbols | result.free_symbols, key=lambda s: s.name)
    byname = {}
    for s in syms:
        byname.setdefault(s.name, []).append(s)
    worst = 0.0
    with mpmath.workdps(30):
        for _ in range(points):
            vals = {}
            for nm in byname:
                vals[nm] = sp.Rational(rng.randint(1, 40), 41) + (3 if nm in ("R", "a") else 1)
            sub = {s: vals[s.name] for s in syms}
            x, y = sp.N(result.xreplace(sub), 25), sp.N(ref.xreplace(sub), 25)
            worst = max(worst, float(abs(x - y) / (1 + abs(y))))
    return worst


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


def _measure(fn, timeout=900, check=None):
    """Run ``G.fn()`` in a fresh interpreter: (CPU s, wall s, op count or status, error) or None on timeout.

    ``check`` names the chart whose plain-SymPy review form the result is compared with
    (:func:`fbend_error`, after the clock stops).
    """
    import subprocess
    import sys
    code = ("import time, sympy as sp; from symgeom.bench import geometry as G; "
            "import symgeom.geometry, symgeom.algebra; t=time.perf_counter(); c=time.process_time(); "
            f"out=G.{fn}(); dt=time.perf_counter()-t; dc=time.process_time()-c; "
            "print(dc); print(dt); print(sp.count_ops(out) if not hasattr(out,'status') else out.status); "
            + (f"print(G.fbend_error({check!r}, out))" if check else "print('-')"))
    try:
        p = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=timeout)
    except subprocess.TimeoutExpired:
        return None
    if p.returncode:
        raise RuntimeError(p.stderr[-2000:])
    lines = p.stdout.strip().splitlines()
    return float(lines[-4]), float(lines[-3]), lines[-2], lines[-1]


def explicit_rows(quick: bool = False) -> list:
    """Issue-16 rows: n . f_bend on explicit charts (symgeom vs sympy.simplify), the CLI, verify."""
    import subprocess
    import sys
    import time
    rows = []
    cases = [("torus: n.f_bend", "torus", 2.0, 30), ("rho = a + b cos z: n.f_bend", "revolution_cos", 5.0, None),
             ("ellipsoid: n.f_bend", "ellipsoid", None, None)]
    for title, name, target, ops_target in cases:
        if quick and name == "ellipsoid":
            continue
        ours = _measure(f"symgeom_{name}_fbend", timeout=1800, check=name)
        base = _measure(f"baseline_{name}_fbend", timeout=60 if quick else 300)
        row = {"case": title, "target": (f"<= {target} s" if target else "computed, checked")
               + (f", <= {ops_target} ops" if ops_target else "")}
        if ours is None:
            row.update({"symgeom_cpu_s": "timeout", "symgeom_ops": "-"})
        else:
            row.update({"symgeom_cpu_s": round(ours[0], 2), "symgeom_wall_s": round(ours[1], 2),
                        "symgeom_ops": ours[2],
                        "error_vs_plain_sympy": f"{float(ours[3]):.1e}"})
        if base is None:
            row.update({"simplify_cpu_s": "> timeout", "simplify_ops": "-"})
        else:
            row.update({"simplify_cpu_s": round(base[0], 2), "simplify_ops": base[2]})
            if ours is not None:
                row["speedup"] = round(base[0] / max(ours[0], 1e-9), 1)
        rows.append(row)
    # the CLI on Monge with a custom quartic energy
    cmd = [sys.executable, "-m", "symgeom", "derive", "membrane", "--chart", "monge", "--energy", "kappa*H**4",
           "--param", "kappa"]
    t0 = time.perf_counter()
    p = subprocess.run(cmd, capture_output=True, text=True, timeout=1800)
    wall = time.perf_counter() - t0
    longest = max((len(x) for x in p.stdout.splitlines()), default=0)
    rows.append({"case": "CLI: derive membrane --chart monge --energy 'kappa*H**4'", "target": "<= 5 s",
                 "symgeom_wall_s": round(wall, 2), "symgeom_ops": f"longest line {longest} chars",
                 "status": "ok" if p.returncode == 0 else f"exit {p.returncode}"})
    if not quick:
        for args, target in ((["verify"], 30), (["verify", "--all"], 60)):
            t0 = time.perf_counter()
            p = subprocess.run([sys.executable, "-m", "symgeom", *args], capture_output=True, text=True, timeout=3600)
            rows.append({"case": "symgeom " + " ".join(args), "target": f"<= {target} s",
                         "symgeom_wall_s": round(time.perf_counter() - t0, 1),
                         "status": "ok" if p.returncode == 0 else f"exit {p.returncode}"})
    return rows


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
    explicit = explicit_rows(quick)
    rows += explicit
    lines += ["", "### Explicit charts, the CLI and the catalogue (issue 16)", "",
              "| case | target | symgeom CPU (s) | symgeom ops | simplify CPU (s) | simplify ops | speed-up | "
              "error vs plain SymPy | wall (s) | status |", "|---|---|---|---|---|---|---|---|---|---|"]
    for r in explicit:
        lines.append(f"| {r['case']} | {r['target']} | {r.get('symgeom_cpu_s', '-')} | {r.get('symgeom_ops', '-')} | "
                     f"{r.get('simplify_cpu_s', '-')} | {r.get('simplify_ops', '-')} | {r.get('speedup', '-')} | "
                     f"{r.get('error_vs_plain_sympy', '-')} | {r.get('symgeom_wall_s', '-')} | {r.get('status', '-')} |")
    lines += ["", "CPU seconds of the computing process (the machine is shared: wall time is noisier); "
              "simplify: `sympy.simplify` of the review's n.f_bend built with Matrix algebra, in a fresh "
              "interpreter, stopped after 60 s (quick) or 300 s; error: largest relative difference between "
              "symgeom's readable form and the unsimplified plain-SymPy form at 3 random points."]
    lines += ["", f"Monge Ricci scalar (symgeom, compact form, {sp.count_ops(rsc)} operations): `{rsc}`",
              "", "Output columns: operation count (`sympy.count_ops`) of the result, or the proof status. "
              "Each side runs in a fresh interpreter; imports are not timed."]
    return {"title": "geometry", "rows": rows, "text": "\n".join(lines)}

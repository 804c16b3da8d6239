"""Exact checks of Sec. IV (membranes): metric variations, stretching, the tubule, the ripple and
the tube.  Each takes the printed form(s) and compares with an independent derivation.
"""

from __future__ import annotations

import itertools
from functools import lru_cache

import sympy as sp

from ..jets import JetSymbol, unknown
from .checks import sym
from .exact_checks import bind, explicit
from .rod_checks import vec_eval


def _lin(e, eps, functions=("h", "w")):
    """f(0) + eps f'(0) of e with the jets of ``functions`` scaled by eps, eps -> 1."""
    e = explicit(e)
    e = e.xreplace({j: eps * j for j in e.free_symbols if isinstance(j, JetSymbol) and j.function in functions})
    return sp.cancel(sp.trigsimp(e.subs(eps, 0) + sp.diff(e, eps).subs(eps, 0)))


def _cmp(forms, env, funcs=None):
    return [sp.simplify(sp.together(vec_eval(l, env, funcs=funcs) - vec_eval(r, env, funcs=funcs)))
            if not isinstance(vec_eval(l, env), sp.MatrixBase) else
            (vec_eval(l, env, funcs=funcs) - vec_eval(r, env, funcs=funcs)).applyfunc(sp.simplify)
            for l, r in forms]


# ------------------------------------------------------------------ metric algebra (Sec. IV B)
@lru_cache(maxsize=1)
def _metric_env():
    g11, g12, g22, d11, d12, d22, e = sp.symbols("g11 g12 g22 d11 d12 d22 e_", real=True)
    K11, K12, K22 = sp.symbols("K11 K12 K22", real=True)
    G = sp.Matrix([[g11, g12], [g12, g22]])
    dG = sp.Matrix([[d11, d12], [d12, d22]])
    Kd = sp.Matrix([[K11, K12], [K12, K22]])
    Gi = G.inv()
    det = G.det()
    env = {"detg": det, "sqrtg": sp.sqrt(det)}
    Ge = G + e * dG
    env["delta_g"] = sp.diff(Ge.det(), e).subs(e, 0)
    env["delta_sqrtg"] = sp.diff(sp.sqrt(Ge.det()), e).subs(e, 0)
    dGi = sp.diff(Ge.inv(), e).subs(e, 0)
    for a, b in itertools.product(range(2), repeat=2):
        ab = f"{a + 1}{b + 1}"
        env["g" + ab], env["gu" + ab], env["dg" + ab], env["K" + ab] = G[a, b], Gi[a, b], dG[a, b], Kd[a, b]
        env["dgu" + ab] = dGi[a, b]

    def dsym(expr, c, d):
        """Symmetric derivative d expr/d g_cd (off-diagonal: half the derivative by g12)."""
        sy = {(0, 0): g11, (1, 1): g22}.get((c, d), g12)
        return sp.diff(expr, sy) / (1 if c == d else 2)

    for a, b, c, d in itertools.product(range(2), repeat=4):
        env[f"dgu_dg{a + 1}{b + 1}{c + 1}{d + 1}"] = dsym(Gi[a, b], c, d)
    # a membrane energy density: Helfrich + tension, E = kappa/2 (g^ab K_ab)^2 + gamma
    kappa, gamma = sym("kappa"), sym("gamma")
    trK = sum(Gi[a, b] * Kd[a, b] for a in range(2) for b in range(2))
    E = kappa / 2 * trK ** 2 + gamma
    env["Edens"] = E
    for a, b in itertools.product(range(2), repeat=2):
        env[f"T{a + 1}{b + 1}"] = Gi[a, b] * E + 2 * dsym(E, a, b)  # eq. Tab
        env[f"dE_dg{a + 1}{b + 1}"] = dsym(E, a, b)
        env[f"dsqrtgE_dg{a + 1}{b + 1}"] = dsym(sp.sqrt(det) * E, a, b)
    # stretching: E_s(phi) = k/2 (phi/phi_0 - 1)^2 with phi = N/sqrt(g) (particle number fixed)
    k, phi0, Nn, phi, A = sym("k"), sym("phi_0"), sp.Symbol("N_", positive=True), sym("phi"), sp.Symbol("A_", positive=True)
    Es = lambda f: k / 2 * (f / phi0 - 1) ** 2  # noqa: E731
    env["Es"], env["dEs_dphi"], env["phi"] = Es(phi), sp.diff(Es(phi), phi), phi
    env["p_2d_from_area"] = (-sp.diff(A * Es(Nn / A), A)).subs(Nn, phi * A)
    p2d = -(Es(phi) - phi * sp.diff(Es(phi), phi))
    env["p_2d"] = p2d
    sq = sp.sqrt(Ge.det())
    phie = Nn / sq
    env["delta_phi"] = sp.diff(phie, e).subs(e, 0).subs(Nn, phi * sp.sqrt(det))
    dEs = sp.diff(Es(phie) * sq, e).subs(e, 0).subs(Nn, phi * sp.sqrt(det))
    env["delta_Es_density"] = dEs  # integrand of delta E_s per d^2 xi
    phi1, eps = sym("phi_1"), sp.Symbol("eps_", positive=True)
    pe = p2d.subs(phi, phi0 + eps * phi1)
    env["p_2d_linear"] = pe.subs(eps, 0) + sp.diff(pe, eps).subs(eps, 0)
    return env


def metric_identity(forms, params):
    """Identities of 2x2 metric algebra with a symbolic metric g_ab, variation dg_ab and curvature
    K_ab (no chart): delta g, delta sqrt g, delta g^ab, dg^ab/dg_cd (symmetric convention), the two
    forms of T^ab for E = kappa/2 (g^ab K_ab)^2 + gamma, the stretching pressure and variations."""
    env = _metric_env()
    return _cmp(forms, env)


def logdet(forms, params):
    """log det g = tr log g for random symmetric positive 2x2 matrices (numerical, scipy logm)."""
    import numpy as np
    from scipy.linalg import logm

    from ..verify.registry import Numeric

    rng = np.random.default_rng(1)
    err = 0.0
    x = sp.Symbol("X_")
    lhs = sp.lambdify(x, forms[0][0].xreplace({s: x for s in forms[0][0].free_symbols}), "numpy")
    rhs = sp.lambdify(x, forms[0][1].xreplace({s: x for s in forms[0][1].free_symbols}), "numpy")
    for _ in range(20):
        M = rng.normal(size=(2, 2))
        g = M @ M.T + 0.1 * np.eye(2)
        err = max(err, abs(lhs(np.linalg.det(g)) - rhs(np.exp(np.trace(logm(g)).real))))
    return Numeric(float(err), 1e-9, "random SPD matrices, scipy.linalg.logm")


# ------------------------------------------------------------------ small-slope Monge (Sec. IV D)
@lru_cache(maxsize=1)
def _small_monge_lin():
    from .exact_checks import small_monge_patch

    S, h, xy, eps = small_monge_patch()
    H = S.mean_curvature
    kappa = sym("kappa")
    fbend_n = -2 * kappa * (S.laplace_beltrami(H) + 2 * H ** 3 - 2 * H * S.gaussian_curvature)  # eq. fmembrane
    return {"H": _lin(H, eps, ()), "fbend_n": _lin(fbend_n, eps, ())}, h, xy  # h already scaled by eps


def monge_linear(forms, params):
    """First order in the height on the Monge chart: ``H`` or the normal bending force ``fbend_n``
    (eq. fmembrane) against the form (jets h_xx, ...; the form may write z for h)."""
    vals, h, xy = _small_monge_lin()
    out = []
    for lhs, rhs in forms:
        key = params["quantity"]
        rhs = rhs.xreplace({s: sp.Symbol(s.name.replace("z_", "h_", 1)) for s in rhs.free_symbols
                            if s.name.startswith("z_")})
        out.append(sp.expand(vals[key] - bind(rhs, [h], xy)))
    return out


# ------------------------------------------------------------------ cylinder / tubule (Sec. IV B 2, E)
@lru_cache(maxsize=1)
def _cylinder():
    from ..geometry import charts

    S = charts.get("cylinder")
    a = [p for p in S.parameters if p.name == "a"][0]
    return S, a


def cylinder_balance(forms, params):
    """Normal force balance on a cylinder of radius a (outward normal, H = -1/(2a)):
    p + 2 gamma H - 2 kappa (lap H + 2 H^3 - 2 H K) = 0 (eqs. fsoap, fmembrane, pressure p inside).
    ``params['solve']``: 'p' (with gamma = 0), 'gamma', or 'normal' (the form is the normal force
    per area with p = 0; radius named R)."""
    S, a = _cylinder()
    H, K = S.mean_curvature, S.gaussian_curvature
    kappa, gamma, p, R = sym("kappa"), sym("gamma"), sym("p"), sym("R")
    normal = 2 * gamma * H - 2 * kappa * (S.laplace_beltrami(H) + 2 * H ** 3 - 2 * H * K)
    mode = params["solve"]
    lhs, rhs = forms[0]
    if mode == "normal":
        return [sp.simplify(normal.subs(a, R) - (lhs - rhs))]
    if mode == "p":
        sol = sp.solve(sp.Eq(p + normal.subs(gamma, 0), 0), p)[0]
    else:
        sol = sp.solve(sp.Eq(p + normal, 0), gamma)[0]
    return [sp.simplify(rhs.subs(sym("a"), a) - sol)]


def tubule_stress(forms, params):
    """Force per length F^alpha p_alpha across a line of constant z (p = z_hat, p_z = 1: ``Fz``) or
    constant phi (p = phi_hat, p_phi = a: ``Fphi_p``) for F^alpha = F_film + F_bend of eqs.
    soapstress and Fabend on the cylinder (nabla H = 0); ``params['equilibrium']`` imposes
    kappa = 2 gamma a^2 (R = sqrt(kappa/(2 gamma)))."""
    S, a = _cylinder()
    ph = S.coords[0]
    g, gi = S.metric, S.inverse_metric
    H, K = S.mean_curvature, S.second_form
    Kuu = gi * K * gi
    t = [sp.Matrix(S.tangents[k]) for k in range(2)]
    kappa, gamma = sym("kappa"), sym("gamma")
    F = []
    for al in range(2):
        v = sp.zeros(3, 1)
        for be in range(2):
            v += (gamma * gi[al, be] + 2 * kappa * (gi[al, be] * H ** 2 - H * Kuu[al, be])) * t[be]
        F.append(v)
    env = {"Fz": F[1] * 1, "Fphi_p": F[0] * a, "zhat": sp.Matrix([0, 0, 1]),
           "phihat": sp.Matrix([-sp.sin(ph), sp.cos(ph), 0]), "gamma": gamma, "kappa": kappa, "a": a}
    out = []
    for lhs, rhs in forms:
        r = vec_eval(lhs, env) - vec_eval(rhs.xreplace({sym("a"): a}), env)
        if params.get("equilibrium"):
            r = r.subs(kappa, 2 * gamma * a ** 2)
        out.append(r.applyfunc(sp.simplify))
    return out


# ------------------------------------------------------------------ ripple (Sec. IV D)
def _ripple_reference():
    x, z, q, eta, hd = sym("x"), sym("z"), sym("q"), sym("eta"), sym("hdot")
    ref = {}
    for sgn, tag in ((1, "+"), (-1, "-")):
        e = sp.exp(sp.I * q * x - sgn * q * z)
        ref[tag] = {"u_x": -sp.I * q * z * hd * e, "u_z": hd * (1 + sgn * q * z) * e, "p": sgn * 2 * eta * q * hd * e}
    return ref, (x, z, q, eta, hd)


def ripple_stokes(forms, params):
    """Stokes flow above (+, forms[0]) and below (-, forms[1]) the ripple z = h e^{iqx}: the form
    gives the field ``params['role']`` (u_x, u_z or p); the other two fields are the solution
    u_x = -i q z hdot e^{iqx -+ qz}, u_z = hdot (1 +- qz) e^{iqx -+ qz}, p = +-2 eta q hdot e^{iqx -+ qz}.
    Residuals: incompressibility, both Stokes components, no-slip u_x = 0 and u_z = hdot e^{iqx} at z = 0,
    decay."""
    ref, (x, z, q, eta, hd) = _ripple_reference()
    out = []
    for (lhs, rhs), tag in zip(forms, ("+", "-")):
        f = dict(ref[tag])
        f[params["role"]] = rhs
        ux, uz, p = f["u_x"], f["u_z"], f["p"]
        out.append(sp.simplify(sp.diff(ux, x) + sp.diff(uz, z)))
        out.append(sp.simplify(eta * (sp.diff(ux, x, 2) + sp.diff(ux, z, 2)) - sp.diff(p, x)))
        out.append(sp.simplify(eta * (sp.diff(uz, x, 2) + sp.diff(uz, z, 2)) - sp.diff(p, z)))
        out.append(sp.simplify(ux.subs(z, 0)))
        out.append(sp.simplify(uz.subs(z, 0) - hd * sp.exp(sp.I * q * x)))
    return out


def ripple_stress_jump(forms, params):
    """[sigma_zz^+ - sigma_zz^-]_{z=0} with sigma_zz = -p + 2 eta d_z u_z of the ripple's Stokes flow."""
    ref, (x, z, q, eta, hd) = _ripple_reference()
    szz = {t: -ref[t]["p"] + 2 * eta * sp.diff(ref[t]["u_z"], z) for t in "+-"}
    jump = (szz["+"] - szz["-"]).subs(z, 0)
    return [sp.simplify(jump - forms[0][1])]


# ------------------------------------------------------------------ tube (Sec. IV E)
@lru_cache(maxsize=1)
def _tube_lin():
    from ..geometry import charts

    S = charts.get("perturbed_tube")
    eps = sp.Symbol("eps_", positive=True)
    return {"H": _lin(S.mean_curvature, eps), "K": _lin(S.gaussian_curvature, eps)}, S


def tube_linear(forms, params):
    """H and K of the perturbed tube r = rho_hat (a + h(z)) + (z + w(z)) z_hat to first order in h, w
    (symgeom.geometry.charts.perturbed_tube, outward normal), against the form (jets h, h_zz)."""
    vals, S = _tube_lin()
    z = S.coords[1]
    h, w = unknown("h", z, real=True), unknown("w", z, real=True)
    a = [p for p in S.parameters if p.name == "a"][0]
    return [sp.cancel(vals[params["quantity"]] - bind(rhs, [h, w], (z,), (a,))) for lhs, rhs in forms]


def tube_continuity(forms, params):
    """Linearised eq. VVn on the cylinder: V^alpha = (0, V_z e^{iqz}), V_n = hdot e^{iqz}; solve for V_z."""
    S, a = _cylinder()
    z = S.coords[1]
    q, hd, Vz = sym("q"), sym("hdot"), sp.Symbol("Vz_")  # complex amplitude
    e = sp.exp(sp.I * q * z)
    V = (0, Vz * e)
    div = sum(S.d(S.sqrt_g * V[k], k) for k in range(2)) / S.sqrt_g  # (1/sqrt g) d_a (sqrt g V^a)
    eq = sp.Eq(sp.simplify(div / e), sp.simplify(2 * S.mean_curvature * hd))
    sol = sp.solve(eq, Vz)[0]
    lhs, rhs = forms[0]
    return [sp.simplify((lhs - rhs).subs(sym("V_z"), sol).subs(sym("a"), a))]


def _E_of_q():
    kappa, q, a, pbar = sym("kappa"), sym("q"), sym("a"), sym("pbar")
    return kappa * (q ** 4 * a ** 4 + pbar * q ** 2 * a ** 2 + 1 - pbar) / a ** 4


def tube_growth(forms, params):
    """dot h = lambda h from the normal balance -2 mu hdot/a^2 - E(q) h - eta hdot/Lambda = 0
    (eq. after VVn with E(q) = kappa (q^4 a^4 + pbar q^2 a^2 + 1 - pbar)/a^4, and the solvent stress
    -eta Lambda^{-1} hdot), l_SD = mu/eta."""
    mu, a, eta, Lam, lam = sym("mu"), sym("a"), sym("eta"), sym("Lambda_dyn"), sym("lambda_g")
    sol = sp.solve(sp.Eq(-2 * mu * lam / a ** 2 - _E_of_q() - eta * lam / Lam, 0), lam)[0]
    rhs = forms[0][1].subs(sym("l_SD"), mu / eta)
    return [sp.simplify(rhs - sol)]


def pearling_threshold(forms, params):
    """Smallest pbar at which P(x) = x^2 + pbar x + 1 - pbar < 0 for some x = (qa)^2 > 0 with the
    minimum of P at x <= 0 (so P(0) = 0): pbar = 1; the form gives the pressure p = pbar kappa/a^3."""
    pbar, x = sym("pbar"), sp.Symbol("x_", nonnegative=True)
    P = x ** 2 + pbar * x + 1 - pbar
    pc = sp.solve(P.subs(x, 0), pbar)[0]
    xmin = sp.solve(sp.diff(P, x), sp.Symbol("x_"))[0] if False else -pc / 2  # minimum of P at x = -pbar/2
    kappa, a = sym("kappa"), sym("a")
    out = [sp.simplify(forms[0][1] - pc * kappa / a ** 3)]
    if not xmin <= 0:  # the instability would then start at q > 0 (a buckling-type threshold)
        out.append(sp.S(1))
    return out


def buckling_threshold(forms, params):
    """The negative pbar at which P(x) = x^2 + pbar x + 1 - pbar first touches zero at x = (qa)^2 > 0
    (double root: discriminant zero, minimum x* = -pbar/2 > 0).  ``params['quantity']``: 'p'
    (form: p_c = ...), 'pbar' (a number), or 'qa' (q* a = sqrt(x*))."""
    pbar = sym("pbar")
    disc = sp.discriminant(sp.Symbol("x_") ** 2 + pbar * sp.Symbol("x_") + 1 - pbar, sp.Symbol("x_"))
    roots = [r for r in sp.solve(disc, pbar) if (-r / 2).is_positive]
    pc = roots[0]
    xstar = -pc / 2
    kappa, a = sym("kappa"), sym("a")
    target = {"p": pc * kappa / a ** 3, "pbar": pc, "qa": sp.sqrt(xstar)}[params["quantity"]]
    out = []
    for lhs, rhs in forms:
        if rhs.is_Float or (rhs.is_number and rhs.atoms(sp.Float)):
            out.append(sp.Float(round(float(target.subs({kappa: 1, a: 1})), 3)) - rhs)
        else:
            out.append(sp.simplify(rhs - target))
    return out


# ------------------------------------------------------------------ charts (Sec. IV A)
def geodesic_circle(forms, params):
    """Circumference of a geodesic circle of radius R on a sphere of radius rho (K = 1/rho^2),
    C = 2 pi rho sin(R/rho), against the form to O(R^3)."""
    R, rho, K = sym("R"), sp.Symbol("rho_", positive=True), sym("K")
    exact = 2 * sp.pi * rho * sp.sin(R / rho)
    form = forms[0][1].subs(K, 1 / rho ** 2)
    return [sp.expand(sp.series(exact - form, R, 0, 4).removeO())]


def chart_mean_curvatures(forms, params):
    """|H| of the cylinder (radius a) and the sphere (radius R) of symgeom's catalogue, with the
    inward normal (H -> -H of the outward-normal charts)."""
    from ..geometry import charts

    cyl, sph = charts.get("cylinder"), charts.get("sphere")
    a = [p for p in cyl.parameters if p.name == "a"][0]
    R = [p for p in sph.parameters if p.name == "R"][0]
    vals = {"H_cyl": -cyl.mean_curvature, "H_sph": -sph.mean_curvature}
    return [sp.simplify(vals[lhs.name] - rhs.xreplace({sym("a"): a, sym("R"): R})) for lhs, rhs in forms]


def height_over_tangent_plane(forms, params):
    """z(x, y) = (A x^2 + 2 B x y + C y^2)/2 + c3 x^3 over its tangent plane at the origin: the
    quadratic part of the height against the form in K_ab(0) and dxi = (x, y)."""
    from ..geometry.surface import Surface

    x, y = sp.symbols("x y", real=True)
    A, B, Cc, c3 = sp.symbols("A_ B_ C_ c3_", real=True)
    zf = (A * x ** 2 + 2 * B * x * y + Cc * y ** 2) / 2 + c3 * x ** 3
    S = Surface([x, y, zf], (x, y))
    K0 = explicit(S.second_form).subs({x: 0, y: 0})
    env = {f"K{a + 1}{b + 1}": sp.simplify(K0[a, b]) for a in range(2) for b in range(2)}
    env.update(dxi1=x, dxi2=y)
    quad = (A * x ** 2 + 2 * B * x * y + Cc * y ** 2) / 2
    return [sp.expand(quad - vec_eval(forms[0][1], env))]


def viscous_stress_tensor(forms, params):
    """T_vis^ab = B^abcd S_cd with B = mu (g^ac g^bd + g^ad g^bc) + zeta g^ab g^cd and a traceless
    symmetric S_cd (g^cd S_cd = 0), symbolic metric; ``Su{a}{b}`` = S^ab."""
    g11, g12, g22, s11, s12 = sp.symbols("g11 g12 g22 s11 s12", real=True)
    G = sp.Matrix([[g11, g12], [g12, g22]])
    Gi = G.inv()
    s22 = sp.solve(sp.Symbol("s22_") * Gi[1, 1] + s11 * Gi[0, 0] + 2 * s12 * Gi[0, 1], sp.Symbol("s22_"))[0]
    Sd = sp.Matrix([[s11, s12], [s12, s22]])
    Su = Gi * Sd * Gi
    mu, zeta = sym("mu"), sym("zeta")
    env = {"mu": mu}
    for a, b in itertools.product(range(2), repeat=2):
        T = sum((mu * (Gi[a, c] * Gi[b, d] + Gi[a, d] * Gi[b, c]) + zeta * Gi[a, b] * Gi[c, d]) * Sd[c, d]
                for c in range(2) for d in range(2))
        env[f"Tvis{a + 1}{b + 1}"] = T
        env[f"Su{a + 1}{b + 1}"] = Su[a, b]
    return [sp.simplify(sp.together(vec_eval(l, env) - vec_eval(r, env))) for l, r in forms]


@lru_cache(maxsize=1)
def _tube_stokes_factor():
    from ..stability.stokes_tube import TubeStokes, bessel_symbols

    D = TubeStokes()
    derived, syms = bessel_symbols(D.dynamical_factor, D.x)
    return derived, syms, D.x


def tube_dynamical_factor(forms, params):
    """The printed dynamical factor Lambda (Bessel functions at qa as symbols I0, I1, K0, K1) against
    Lambda/a derived from the axisymmetric Stokes flow of symgeom.stability.stokes_tube; the Wronskian
    I0 K1 + I1 K0 = 1/(qa) eliminates K1."""
    derived, (I0, I1, K0, K1), x = _tube_stokes_factor()
    rhs = forms[0][1]
    byname = {s.name: s for s in rhs.free_symbols}
    a, q = byname.get("a", sym("a")), byname.get("q", sym("q"))
    reps = {byname[n]: v for n, v in (("I0", I0), ("I1", I1), ("K0", K0), ("K1", K1)) if n in byname}
    printed = sp.cancel((rhs.xreplace(reps) / a).subs(q, x / a))
    diff = sp.together(printed - derived).subs(K1, (1 / x - I1 * K0) / I0)
    return [sp.together(diff)]


def tube_E(forms, params):
    """E(q) derived by symgeom.stability.tube_linear (n.(f_bend + f_s) to first order = -E(q) h, with
    the base tension from the normal balance, p = pbar kappa/a^3) against the form."""
    from ..stability.tube_linear import shared_linearization

    T = shared_linearization()
    derived = T.E
    byname = {s.name: s for s in derived.free_symbols}
    rhs = forms[0][1]
    rhs = rhs.xreplace({s: byname[s.name] for s in rhs.free_symbols if s.name in byname})
    return [sp.expand(derived - rhs)]

# ---
# jupyter:
#   jupytext:
#     formats: py:percent
#     text_representation:
#       extension: .py
#       format_name: percent
#       format_version: '1.3'
#   kernelspec:
#     display_name: Python 3
#     language: python
#     name: python3
# ---

# %% [markdown]
# # 04 — Resistive force theory and the equations of motion of a filament (Sec. III D, E)
#
# What this notebook derives, proves and runs, with `symgeom.mechanics.rod_motion`, the generated
# module `generated/filament_rft.py` and the nonlinear solver `symgeom.problems.rft_filament.solver`:
#
# * the local drag of resistive force theory, f_v = −ζ⊥ v⊥ − ζ∥ v∥ (eq. sbhf) and
#   m_v = −ζ_r (d_3·ω) d_3 (eq. sbhm), with the slender-body coefficients (eqs. zperpasymp,
#   zparasymp);
# * the equation of motion ζ⊥(∂_t r)⊥ + ζ∥(∂_t r)∥ = −A r'''' + C(Ω_3 r'×r'')' + (Λr')' (eq. reqn)
#   solved for ∂_t r, the tension equation (eq. LambdaEqn) made explicit as an ODE for Λ, the
#   torque balance (eqs. momentbalance, tanmbal) and the twist equation (eq. twisteqn) — all
#   derived, and proved equal to their direct forms on every unit-speed centerline;
# * the generated NumPy module evaluated against the symbolic expressions at a random point, and
#   against the unreduced formulas on a helix;
# * small-amplitude relaxation with the nonlinear solver: bending modes decay at β⁴A/(ζ⊥L⁴) with
#   cos β cosh β = ±1, twist at π²C/(ζ_r L²) — the time scales of Sec. II B made exact.
#
# Expected runtime: about 8 s (CPU time; the wall time is longer on a busy machine).
#
# Run it as a script, `python derivations/04_rft_equations_of_motion.py` (from the repository
# root, with symgeom installed or `PYTHONPATH=.`), or as a notebook:
# `jupytext --to notebook derivations/04_rft_equations_of_motion.py && jupyter lab`
# (Jupyter with the jupytext extension opens the `.py` file directly).

# %%
import inspect
import math

import numpy as np
import sympy as sp

from symgeom.algebra import prove_zero
from symgeom.codegen import load
from symgeom.problems.rft_filament.solver import End, Filament, FilamentParams, beam_mode, straight_state
from symgeom.geometry.surface import cross, dot
from symgeom.jets import unknown
from symgeom.mechanics.rod import euler_frame, kirchhoff, kirchhoff_force, kirchhoff_moment, reduce_trig
from symgeom.mechanics.rod_motion import (ResistiveForceTheory, lambda_equation_residual, rft_equations,
                                          rft_residuals, unit_speed_relations, zeta_par_slender,
                                          zeta_perp_slender, zeta_rot)
from symgeom.notebook import pyplot, show

plt = pyplot()

# %% [markdown]
# ## 1. Resistive force theory (eqs. sbhf, sbhm, zperpasymp, zparasymp)
#
# The drag per length is local and anisotropic. For a slender filament of radius a and length
# scale λ, ζ⊥ ≈ 4πη/ln(λ/a) and ζ∥ ≈ 2πη/ln(λ/a), so ζ∥/ζ⊥ = 1/2 at leading order; the rotational
# drag is ζ_r = 4πηa². (The review writes μ for the viscosity here and calls a the diameter; symgeom
# uses η and the radius — the difference, ln 2, is subdominant.)

# %%
rft = ResistiveForceTheory()
v = sp.Matrix(sp.symbols("v_x v_y v_z"))
show(rft.drag(v, sp.Matrix([0, 0, 1])).T, "f_v for d_3 = z")
eta, a, lam = 1e-3, 1e-8, 1e-5
zp, zl, zr = zeta_perp_slender(eta, a, lam), zeta_par_slender(eta, a, lam), zeta_rot(eta, a)
print(f"water, a = 10 nm, lambda = 10 um: zeta_perp = {zp:.3e}, zeta_par = {zl:.3e} Pa s, zeta_r = {zr:.3e} Pa s m^2")
assert math.isclose(zl / zp, 0.5) and math.isclose(zr, 4 * math.pi * eta * a**2)

# %% [markdown]
# Overdamped force balance F' + f_v = 0 (no imposed flow) is solved by
# ∂_t r = f∥/ζ∥ + f⊥/ζ⊥ with f = F' — eq. reqn read backwards; proved for any force f and any unit
# tangent below (`rft_residuals(...)["reqn"]`).
#
# ## 2. The equations of motion, derived
#
# `rft_equations()` works in an exact algebra of the vectors r^(k) = d^k r/ds^k, with Gram symbols
# G_ij = r^(i)·r^(j) and triple products P_ijk = [r^(i), r^(j), r^(k)]. Inextensibility |r'| = 1 is
# used through its consequences, *derived* by differentiating r'·r' = 1:

# %%
rel = unit_speed_relations(5)
for g, val in rel.items():
    show(val, str(g))
eq = rft_equations(kirchhoff())
inv = eq.invariant
G = eq.algebra.G
assert rel[G(1, 3)] == -G(2, 2) and rel[G(1, 4)] == -3 * G(2, 3)

# %% [markdown]
# The tension equation (eq. LambdaEqn), ∂_s f·r' + (1 − ζ∥/ζ⊥) f·∂_s r' = 0 with f = F' from eq. F,
# becomes a linear second-order ODE for Λ, Λ'' + a_1 Λ' + a_0 Λ = rhs, with
# (G_22 = |r''|² = κ², P_123 = r'×r''·r''' = κ²τ):

# %%
show(inv["a1"], "a_1")
show(inv["a0"], "a_0")
show(inv["rhs"], "rhs")
zpar, zperp = rft.zeta_par, rft.zeta_perp
A, C = eq.energy.moduli
O3 = eq.Omega3
assert inv["a1"] == 0 and sp.expand(inv["a0"] + zpar / zperp * G(2, 2)) == 0
P = eq.algebra.P
expected_rhs = -C * O3 * P(1, 2, 3) * zpar / zperp - A * G(2, 4) * zpar / zperp - 3 * A * G(2, 4) - 3 * A * G(3, 3)
assert sp.expand(inv["rhs"] - expected_rhs) == 0

# %% [markdown]
# (For a straight rod κ = 0 the tension equation is Λ'' = rhs: the tension is then set by the
# boundary conditions alone, as in the twirling problem of notebook 05.) The twist equation
# (eq. twisteqn), ∂_t Ω_3 = ω_3' + r'×r''·(∂_t r)' with the spin rate ω_3 = CΩ_3'/ζ_r (eq. tanmbal):

# %%
show(eq.spin_rate, "omega_3")
show(inv["twist_rate"], "d_t Omega_3")

# %% [markdown]
# **Proofs.** Each reduced form equals the direct one (computed from eq. F with no use of |r'| = 1)
# on every unit-speed curve: the Gram-algebra forms are identities in the component jets, each
# relation G_1k = ... is certified as a combination of derivatives of r'·r' − 1, and the reduction
# is exact. eq. LambdaEqn itself is r'·v' = 0 (the rod does not stretch), for any force f:

# %%
res = rft_residuals(eq)
for label, rs in res.items():
    assert all(prove_zero(r).proved for r in rs), label
    print(f"  {label:10s} {len(rs):2d} residuals proved")
assert prove_zero(lambda_equation_residual()).proved
print("  eq. LambdaEqn = zeta_par r'.(d_t r)' for v = f_par/zeta_par + f_perp/zeta_perp: proved")

# %% [markdown]
# ## 3. Torque balance and the twist equation (eqs. momentbalance, tanmbal, twisteqn)
#
# With the viscous moment m_v = −ζ_r(d_3·ω)d_3, the moment balance M' + d_3 × F + m_v = 0 for the
# Kirchhoff moment and force (eqs. Melas, F) has vanishing transverse parts for every Λ, and its
# tangential part is C Ω_3' = ζ_r ω_3 (eq. tanmbal). Differentiating and combining with the
# compatibility relation (eq. compatibility, notebook 03) gives eq. twisteqn. On the generic frame
# of (s, t):

# %%
fr = euler_frame()
Lam = unknown("Lambda", fr.s, fr.t)
M = kirchhoff_moment(fr, A, C)
F = kirchhoff_force(fr, A, C, Lam)
mv = rft.torque(fr.angular_velocity, fr.d3)
balance = fr.ds(M) + sp.Matrix(cross(fr.d3, F)) + mv
Om3, om3 = fr.strains[2], fr.angular_velocity_components[2]
tanmbal = C * fr.ds(Om3) - rft.zeta_r * om3
twisteqn = (rft.zeta_r * fr.dt(Om3) - C * fr.ds(fr.ds(Om3))
            - rft.zeta_r * dot(cross(fr.d3, fr.ds(fr.d3)), fr.dt(fr.d3)))
residuals = [dot(balance, fr.d1), dot(balance, fr.d2), dot(balance, fr.d3) - tanmbal,
             twisteqn + fr.ds(tanmbal)]   # eq. twisteqn = -(eq. tanmbal)' + compatibility
assert all(prove_zero(reduce_trig(r)).proved for r in residuals)
print("transverse moment balance, eq. tanmbal and eq. twisteqn: proved")

# %% [markdown]
# ## 4. The generated module
#
# `symgeom generate` prints these expressions into `generated/filament_rft.py` (NumPy only, with
# common subexpressions eliminated). It is loaded by name and compared here with the symbolic
# expressions at a random point — every input random, so every term is exercised:

# %%
mod = load("filament_rft")
rng = np.random.default_rng(7)
point = {str(x): float(rng.uniform(-1, 1)) for x in eq.inputs}
point.update({str(p): float(rng.uniform(0.5, 2.0)) for p in eq.parameters})


def call(fn):
    names = [n for n in inspect.signature(fn).parameters if n != "check_finite"]
    return fn(**{n: point[n] for n in names})


def symbolic(expr):
    return complex(sp.sympify(expr).xreplace({x: point[str(x)] for x in sp.sympify(expr).free_symbols}))


pairs = list(zip(call(mod.velocity), eq.velocity))
pairs += list(zip(call(mod.tension_coefficients), (eq.tension_ode.a2, eq.tension_ode.a1, eq.tension_ode.a0,
                                                   eq.tension_ode.rhs)))
pairs += [(call(mod.twist_rate), eq.twist_rate), (call(mod.spin_rate), eq.spin_rate)]
err = max(abs(float(gen) - symbolic(ex)) / max(1.0, abs(symbolic(ex))) for gen, ex in pairs)
print(f"generated vs symbolic at a random point: max rel. error {err:.1e} over {len(pairs)} outputs")
assert err < 1e-12

# %% [markdown]
# The reduced expressions are valid on unit-speed data only. On a helix
# r = (ρ cos(s/c), ρ sin(s/c), h s/c), c = √(ρ² + h²), with some twist and tension profiles, the
# generated velocity, tension residual and twist rate agree with the direct formulas
# v = f∥/ζ∥ + f⊥/ζ⊥, f'·r' + (1 − ζ∥/ζ⊥) f·r'' and ω_3' + r'×r''·v' evaluated with SymPy:

# %%
s = sp.Symbol("s", real=True)
rho, h = sp.Rational(3, 5), sp.Rational(2, 5)
c = sp.sqrt(rho**2 + h**2)
r = sp.Matrix([rho * sp.cos(s / c), rho * sp.sin(s / c), h * s / c])
Om_s = sp.Rational(3, 10) + s**2 / 10
Lam_s = sp.cos(s) / 2
par = {"A": 1.3, "C": 0.7, "zeta_perp": 1.0, "zeta_par": 0.5, "zeta_r": 0.2}
Ap, Cp, zpp, zlp, zrp = (sp.Float(par[k]) for k in ("A", "C", "zeta_perp", "zeta_par", "zeta_r"))
d = [r.diff(s, k) for k in range(6)]
F_dir = -Ap * d[3] + Cp * Om_s * d[1].cross(d[2]) + Lam_s * d[1]
f_dir = F_dir.diff(s)
t1 = d[1]
v_dir = (f_dir.dot(t1)) * t1 / zlp + (f_dir - f_dir.dot(t1) * t1) / zpp
T_dir = f_dir.diff(s).dot(t1) + (1 - zlp / zpp) * f_dir.dot(d[2])
tw_dir = (Cp * Om_s.diff(s) / zrp).diff(s) + d[1].cross(d[2]).dot(v_dir.diff(s))
s0 = 0.37
point = {f"{comp}_{'s' * k}": float(d[k][i].subs(s, s0)) for i, comp in enumerate("xyz") for k in range(1, 6)}
point.update({"Omega3": float(Om_s.subs(s, s0)), "Omega3_s": float(Om_s.diff(s).subs(s, s0)),
              "Omega3_ss": float(Om_s.diff(s, 2).subs(s, s0)), "Lambda": float(Lam_s.subs(s, s0)),
              "Lambda_s": float(Lam_s.diff(s).subs(s, s0)), **par})
a2, a1, a0, rhs = call(mod.tension_coefficients)
lam_jets = [float(Lam_s.diff(s, k).subs(s, s0)) for k in range(3)]
checks = {
    "velocity": np.abs(np.array(call(mod.velocity), dtype=float)
                       - np.array(v_dir.subs(s, s0), dtype=float).ravel()).max(),
    "tension": abs(a2 * lam_jets[2] + a1 * lam_jets[1] + a0 * lam_jets[0] - rhs - float(T_dir.subs(s, s0))),
    "twist rate": abs(float(call(mod.twist_rate)) - float(tw_dir.subs(s, s0))),
}
for k, e in checks.items():
    print(f"  helix, {k:10s}: |generated - direct| = {e:.1e}")
assert max(checks.values()) < 1e-12

# %% [markdown]
# ## 5. Relaxation with the nonlinear solver
#
# `Filament` discretises the generated right-hand sides on Chebyshev points and steps them with a
# semi-implicit BDF2 scheme (the stiff −A r'''' implicit), solving the tension ODE at every step.
# Linearising eq. reqn about a straight rod gives ζ⊥ ∂_t x = −A x'''', whose lowest mode decays
# at the rate β⁴A/(ζ⊥L⁴), with cos β cosh β = −1 (clamped–free) or +1 (free–free). A small
# deflection 10⁻⁶ of the mode shape, followed over one decay time:

# %%
P = FilamentParams(A=1.0, C=1.0, zeta_perp=1.0, zeta_par=0.5, zeta_r=1.0, L=1.0, n=24)
runs = {}
for kind, base in (("clamped-free", "clamped"), ("free-free", "free")):
    rod = Filament(P, base=End(base), tip=End("free"))
    shape, beta = beam_mode(kind, rod.s, P.L)
    assert abs(np.cos(beta) * np.cosh(beta) - (-1 if kind == "clamped-free" else 1)) < 1e-10
    r0 = straight_state(P)
    r0[0] = 1e-6 * shape
    T = 1.0 / beta**4
    out = rod.solve(r0, None, T, T / 100, save_every=5)
    amp = out.r[:, 0, -1] / out.r[0, 0, -1]                     # tip deflection
    rate = -np.polyfit(out.t, np.log(amp), 1)[0]
    runs[kind] = (out.t * beta**4, amp)
    print(f"  {kind:12s} beta = {beta:.10f}: measured rate {rate:.8f}, beta^4 = {beta**4:.8f} "
          f"(rel. diff {abs(rate / beta**4 - 1):.1e}); max | |r'| - 1 | = {out.length_drift.max():.1e}")
    assert abs(rate / beta**4 - 1) < 1e-4 and out.length_drift.max() < 1e-8

# %% [markdown]
# Twist: eq. twisteqn on a straight rod is the diffusion equation ζ_r ∂_t Ω_3 = C Ω_3''. With both
# ends free (Ω_3 = 0 there) the mode sin(πs/L) decays at π²C/(ζ_r L²), i.e. on the time
# τ_t = ζ_r L²/C of Sec. III E, while the centerline stays straight:

# %%
Pt = FilamentParams(A=1.0, C=2.0, zeta_perp=1.0, zeta_par=0.5, zeta_r=0.5, L=1.0, n=24)
rod = Filament(Pt, base=End("free"), tip=End("free"))
rate_t = np.pi**2 * Pt.C / (Pt.zeta_r * Pt.L**2)
out = rod.solve(straight_state(Pt), 1e-3 * np.sin(np.pi * rod.s / Pt.L), 1 / rate_t, 1 / rate_t / 200, save_every=20)
mid = Pt.n // 2
meas_t = -np.polyfit(out.t, np.log(out.Omega3[:, mid]), 1)[0]
print(f"twist mode: measured rate {meas_t:.8f}, pi^2 C/(zeta_r L^2) = {rate_t:.8f} "
      f"(rel. diff {abs(meas_t / rate_t - 1):.1e})")
assert abs(meas_t / rate_t - 1) < 1e-5 and np.abs(out.r[-1] - out.r[0]).max() < 1e-10

# %%
if plt is not None:
    fig, ax = plt.subplots(figsize=(6, 3.5))
    for (kind, (x, amp)), mk in zip(runs.items(), ("o", "x")):
        ax.semilogy(x, amp, mk, ms=7, mfc="none", label=f"nonlinear solver, {kind}")
    xx = np.linspace(0, 1, 50)
    ax.semilogy(xx, np.exp(-xx), "k-", lw=1, label=r"linear theory $e^{-\beta^4 A t/(\zeta_\perp L^4)}$")
    ax.set_xlabel(r"$\beta^4 A t / (\zeta_\perp L^4)$")
    ax.set_ylabel("tip deflection / initial")
    ax.set_title("Relaxation of the lowest bending mode")
    ax.legend(fontsize=8)
    fig.tight_layout()
    plt.show()

# %% [markdown]
# **Summary.** The equations of motion of Sec. III E — velocity (eq. reqn), tension ODE
# (eq. LambdaEqn), spin rate (eq. tanmbal) and twist rate (eq. twisteqn) — are derived, not typed
# in, and proved; the generated solver module agrees with them to rounding; and the nonlinear
# solver reproduces the linear relaxation rates to 10⁻⁴ or better. Notebook 05 linearises the same
# equations about a twirled rod.

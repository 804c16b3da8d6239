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
# # 05 — Twirling and whirling of an elastic filament (Sec. III F)
#
# A motor at s = 0 spins a straight elastic rod about its axis at rate ω₀ in a viscous fluid. Twist
# builds up, and above a critical rate the straight state is unstable: the rod whirls. What this
# notebook derives and computes, with `symgeom.problems.twirling.linear` and the nonlinear solver:
#
# * the base state: the twist profile Ω = ζ_r ω₀ (s − L)/C (eq. ExTwistProfile) from the torque
#   balance, and the estimate ω_crit ~ A/(ζ_r L²) (eq. ExOmegaCritEst);
# * the linearisation of the full equations of motion (eqs. reqn, LambdaEqn, twisteqn): the
#   tension is second order, twist perturbations decouple, and the shape obeys eq. ExLinrEqn, which
#   in ξ = x + iy is eq. ExComplexEqn — each step derived, not typed in;
# * the eigenproblem (clamped base, free end), its onset ω_c = 8.865 A/(ζ_r L²) and the whirl rate
#   χ = 22.85 A/(ζ⊥ L⁴) at onset (the review: 8.9 and 22.9; eq. ExOmegaCritExact), the critical
#   eigenfunction, the marginal curve and the growth rates near onset;
# * a short nonlinear run of the full equations above and below onset, against the linear rates.
#
# Expected runtime: about 8 s (CPU time; the wall time is longer on a busy machine).
#
# Run it as a script, `python derivations/05_twirling.py` (from the repository root, with
# symgeom installed or `PYTHONPATH=.`), or as a notebook:
# `jupytext --to notebook derivations/05_twirling.py && jupyter lab`
# (Jupyter with the jupytext extension opens the `.py` file directly).

# %%
import numpy as np
import sympy as sp

from symgeom.algebra import prove_zero
from symgeom.problems.rft_filament.solver import End, Filament, FilamentParams, beam_mode, straight_state
from symgeom.notebook import pyplot, show
from symgeom.problems.twirling import linear as twirling

plt = pyplot()

# %% [markdown]
# ## 1. The base state
#
# In the straight rotating state r = s ẑ, the rod spins rigidly at ω = ω₀. The tangential torque
# balance C Ω' = ζ_r ω (eq. tanmbal) with no torque at the free end, C Ω(L) = 0, is solved by
# SymPy's ODE solver:

# %%
D = twirling.derivation()
s, L, A, C = D.s, D.L, D.A, D.C
zeta_perp, zeta_par, zeta_r, omega0 = D.zeta_perp, D.zeta_par, D.zeta_r, D.omega0
show(D.base_twist, "Omega_0(s)")
assert sp.expand(D.base_twist - zeta_r * omega0 * (s - L) / C) == 0          # eq. ExTwistProfile

# %% [markdown]
# The twist torque at the base, C|Ω(0)| = ζ_r ω₀ L, competes with the bending torque A/L of a rod of
# length L: instability when ζ_r ω_crit L ~ A/L, i.e. ω_crit ~ A/(ζ_r L²) (eq. ExOmegaCritEst). The
# natural dimensionless rotation rate is therefore W_r = ζ_r ω₀ L²/A, and the bending time
# ζ⊥L⁴/A (notebook 04) sets the unit of the growth and rotation rates.
#
# ## 2. Linearisation of the full equations
#
# Perturb: r = (εx, εy, s + ε²Z), twist Ω₀(s) + εΩ₁, tension Λ expanded in ε. Inextensibility
# |r'|² = 1 holds to first order (so the axial displacement is O(ε²)):

# %%
show(D.position.T, "r")
assert D.inextensibility_orders == (0, 0)

# %% [markdown]
# **Tension.** At O(1) the z-component of eq. reqn and eq. LambdaEqn give Λ₀' = 0 and Λ₀'' = 0,
# so Λ₀ = Λ₀(L) = 0 (free end); at O(ε), −Λ₁' = 0 and Λ₁'' = 0: the tension is second order, as
# the review says "may be confirmed by expanding Eq. (LambdaEqn)":

# %%
t0, t1 = D.tension_zeroth_order, D.tension_first_order
show(sp.Matrix([t0["z_equation"], t0["lambda_equation"]]).T, "O(1): (z eq., LambdaEqn)")
show(sp.Matrix([t1["z_equation"], t1["lambda_equation"]]).T, "O(eps): (z eq., LambdaEqn)")
assert t1 == {"z_equation": -D.Lambda1.shift(s), "lambda_equation": D.Lambda1.shift(s, 2)}

# %% [markdown]
# **Twist.** The O(ε) part of eq. twisteqn is a diffusion equation for Ω₁ alone, with diffusion
# constant C/ζ_r: twist perturbations do not feed back on the shape at this order.

# %%
tw0, tw1 = D.twist_equation_orders
show(tw1, "O(eps) of eq. twisteqn")
assert tw0 == 0 and sp.expand(tw1 - (zeta_r * D.Omega1.shift(D.t) - C * D.Omega1.shift(s, 2))) == 0

# %% [markdown]
# **Shape.** The O(ε) part of eq. reqn (drag minus elastic force, Λ = 0) is eq. ExLinrEqn,
# ζ⊥ ∂_t r⊥ = −A r⊥'''' + C ẑ × (Ω₀ r⊥'')'. It does not involve ζ∥, and it agrees with the velocity
# of the general RFT equations of notebook 04 (`rft_equations`) linearised on the same state:

# %%
shape = D.shape_first_order
show(shape[0], "O(eps), x component")
assert D.zeta_par_free and shape[2] == 0
v1 = D.rod_module_velocity_first_order()
xt, yt = D.x.shift(D.t), D.y.shift(D.t)
assert prove_zero(sp.Matrix([shape[0] - zeta_perp * (xt - v1[0]), shape[1] - zeta_perp * (yt - v1[1])])).proved

# %% [markdown]
# In ξ = x + iy the x and y equations combine (symgeom checks that every y-coefficient is i times
# the x-coefficient) into eq. ExComplexEqn,
# ζ⊥ ∂_t ξ = −A ξ'''' + i ζ_r ω₀ [(s − L) ξ'']':

# %%
show(D.complex_equation, "residual (= 0)")
xi = D.xi
printed = zeta_perp * xi.shift(D.t) + A * xi.shift(s, 4) - sp.I * zeta_r * omega0 * (
    (s - L) * xi.shift(s, 3) + xi.shift(s, 2))
assert prove_zero(D.complex_equation - printed).proved

# %% [markdown]
# ## 3. The eigenproblem
#
# Normal modes ξ = f(s) e^{iσt}, s = L u, σ = σ̃ A/(ζ⊥L⁴), ω₀ = W_r A/(ζ_r L²) turn eq. ExComplexEqn
# into f'''' − iW_r[(u − 1)f'']' = −iσ̃ f, with f = f' = 0 at the clamped base and f'' = f''' = 0 at
# the free end. Im σ < 0 is growth; Re σ is the rate of rigid rotation of the centerline.

# %%
lhs, rhs, Wr = D.dimensionless_operator
show(lhs.expr, "lhs operator on f(u)")
show(rhs.expr, "rhs (times sigma tilde)")
print("boundary conditions (point, derivative order):",
      [(bc.point, bc.order) for bc in twirling.boundary_conditions("clamped")])

# %% [markdown]
# `twirling.onset` solves it with the ultraspherical spectral method and finds the rotation rate at
# which the least-stable eigenvalue becomes real; `twirling.shooting_onset` is an independent check
# (a shooting determinant of the same derived ODE). The converged values:

# %%
o = twirling.onset(n=48)
sh = twirling.shooting_onset()
print(f"onset:    omega_c = {o.omega_c:.10f} A/(zeta_r L^2),  chi = {o.chi:.10f} A/(zeta_perp L^4)")
print(f"shooting: omega_c = {sh.omega_c:.10f},                chi = {sh.chi:.10f}")
for n in (24, 32):
    on = twirling.onset(n=n)
    print(f"  n = {n}: |delta omega_c| = {abs(on.omega_c - o.omega_c):.1e}, |delta chi| = {abs(on.chi - o.chi):.1e}")
assert abs(o.omega_c - sh.omega_c) < 1e-8 and abs(o.chi - sh.chi) < 1e-8
assert round(o.omega_c, 1) == 8.9                  # eq. ExOmegaCritExact: omega_crit ~ 8.9 A/(zeta_r L^2)
assert abs(o.chi - 22.8456) < 1e-4                 # the review's 22.9 (a private communication)

# %% [markdown]
# ω_c = 8.865 agrees with the review's 8.9. The whirl rate at onset, χ = 22.846, rounds to 22.8,
# not to the review's 22.9 — the converged value is stable to 10⁻⁸ between the two methods.
# The centerline turns at χ A/(ζ⊥L⁴) while each element spins at ω_c = 8.865 A/(ζ_r L²): the
# ratio is of order ζ⊥/ζ_r ~ L²/a², as the review notes.
#
# The critical eigenfunction (normalised to f(1) = 1). Its real and imaginary parts are the x and
# y deflections at one instant: the whirling mode is a non-planar curve, which rotates rigidly
# about the z axis at the rate χ.

# %%
u, f = twirling.eigenfunction(o)
_, f_base = twirling.eigenfunction(o, np.array([0.0, 1e-4]))
assert abs(f_base[0]) < 1e-10 and abs(f_base[1]) < 1e-6       # f(0) = f'(0) = 0: clamped
assert abs(f[-1] - 1) < 1e-12
if plt is not None:
    fig = plt.figure(figsize=(10, 3.8))
    ax = fig.add_subplot(1, 2, 1)
    ax.plot(u, f.real, label="Re f  (x)")
    ax.plot(u, f.imag, label="Im f  (y)")
    ax.plot(u, abs(f), "k--", lw=1, label="|f|")
    ax.set_xlabel("s / L")
    ax.set_title(f"critical eigenfunction, $W_r$ = {o.omega_c:.4f}")
    ax.legend()
    ax3 = fig.add_subplot(1, 2, 2, projection="3d")
    ax3.plot(0.3 * f.real, 0.3 * f.imag, u, "k")
    ax3.plot(0 * u, 0 * u, u, color="0.7", lw=0.5)
    ax3.set_xlim(-0.3, 0.3)
    ax3.set_ylim(-0.3, 0.3)
    ax3.set_xlabel("x")
    ax3.set_ylabel("y")
    ax3.set_zlabel("z = s")
    ax3.set_title("the mode shape (amplitude 0.3)")
    fig.tight_layout()
    plt.show()

# %% [markdown]
# ## 4. The marginal curve and growth rates near onset
#
# The least-stable eigenvalue against the rotation rate: its imaginary part crosses zero at ω_c
# (growth −Im σ > 0 above), while its real part, the whirl rate, stays close to χ.

# %%
W, im, re = twirling.marginal_curve(n=32, W_values=np.linspace(1.0, 14.0, 27))
cross = np.flatnonzero((im[:-1] > 0) & (im[1:] <= 0))
assert len(cross) == 1 and W[cross[0]] < o.omega_c <= W[cross[0] + 1]
near = {frac: twirling.spectrum(frac * o.omega_c, n=48)[0] for frac in (0.95, 1.0, 1.05)}
for frac, sig in near.items():
    print(f"  omega_0 = {frac:.2f} omega_c: growth -Im sigma = {-sig.imag:+.6f}, whirl Re sigma = {sig.real:.6f}")
assert -near[0.95].imag < 0 < -near[1.05].imag and abs(near[1.0].imag) < 1e-8
slope = (near[1.05].imag - near[0.95].imag) / (-0.1 * o.omega_c)
print(f"d(growth)/d(W_r) at onset ~ {slope:.4f}  (growth in A/(zeta_perp L^4) per unit W_r)")
assert slope > 1.0            # a transversal crossing: the growth rate rises linearly through onset
if plt is not None:
    fig, (a1, a2) = plt.subplots(1, 2, figsize=(10, 3.5))
    a1.plot(W, -im, "o-", ms=3)
    a1.axhline(0, color="k", lw=0.5)
    a1.axvline(o.omega_c, color="r", lw=0.8, ls="--", label=f"$\\omega_c$ = {o.omega_c:.3f}")
    a1.set_xlabel(r"$W_r = \zeta_r \omega_0 L^2 / A$")
    a1.set_ylabel(r"growth rate $-\mathrm{Im}\,\sigma$  [$A/(\zeta_\perp L^4)$]")
    a1.legend()
    a2.plot(W, re, "o-", ms=3)
    a2.axvline(o.omega_c, color="r", lw=0.8, ls="--")
    a2.axhline(o.chi, color="0.5", lw=0.8, label=f"$\\chi$ = {o.chi:.3f}")
    a2.set_xlabel(r"$W_r$")
    a2.set_ylabel(r"whirl rate $\mathrm{Re}\,\sigma$")
    a2.legend()
    fig.suptitle("least-stable mode of the twirled rod (clamped base, free end)")
    fig.tight_layout()
    plt.show()

# %% [markdown]
# Beyond the review: with a hinged base (ξ = ξ'' = 0 at s = 0, the motor holds the position but
# not the direction) the same derivation gives a different onset; the exact neutral mode f = u
# (a rigid pivot, σ = 0) is excluded.

# %%
oh = twirling.onset(n=48, base="hinged")
print(f"hinged base: omega_c = {oh.omega_c:.6f} A/(zeta_r L^2), chi = {oh.chi:.6f} A/(zeta_perp L^4)")
assert oh.base == "hinged" and abs(oh.omega_c - o.omega_c) > 0.1

# %% [markdown]
# ## 5. The full nonlinear equations near onset
#
# The nonlinear solver of notebook 04 with a motor at the clamped base (`End("clamped", omega=...)`),
# starting from the steady twist profile and a 10⁻⁶ deflection, in units A = ζ⊥ = L = 1,
# ζ_r = C = 1, ζ∥/ζ⊥ = 1/2 (so W_r = ω₀). The tip deflection ξ(L, t) grows (or decays) and turns
# at the rates of the least-stable eigenvalue:

# %%
P = FilamentParams(A=1.0, C=1.0, zeta_perp=1.0, zeta_par=0.5, zeta_r=1.0, L=1.0, n=20)
runs = {}
for frac in (0.95, 1.05):
    Wf = frac * o.omega_c
    rod = Filament(P, base=End("clamped", omega=Wf), tip=End("free"))
    mode, _ = beam_mode("clamped-free", rod.s, P.L)
    r0 = straight_state(P)
    r0[0] = 1e-6 * mode
    twist0 = P.zeta_r * Wf * (rod.s - P.L) / P.C                  # eq. ExTwistProfile
    out = rod.solve(r0, twist0, 0.6, 5e-4, save_every=20)
    tip = out.r[:, 0, -1] + 1j * out.r[:, 1, -1]
    late = out.t >= 0.3                                           # after the initial transient
    growth = np.polyfit(out.t[late], np.log(np.abs(tip[late])), 1)[0]
    whirl = np.polyfit(out.t[late], np.unwrap(np.angle(tip))[late], 1)[0]
    sig = near[frac]
    runs[frac] = (out.t, np.abs(tip))
    print(f"  {frac:.2f} omega_c: nonlinear growth {growth:+.4f} (linear {-sig.imag:+.4f}), "
          f"whirl {whirl:.4f} (linear {sig.real:.4f}), max | |r'| - 1 | = {out.length_drift.max():.1e}")
    assert abs(growth + sig.imag) < 0.02 * abs(sig.imag) and abs(whirl / sig.real - 1) < 1e-3
if plt is not None:
    fig, ax = plt.subplots(figsize=(6, 3.5))
    for frac, (t, amp) in runs.items():
        ax.semilogy(t, amp, label=f"$\\omega_0$ = {frac} $\\omega_c$")
    ax.set_xlabel(r"$t$  [$\zeta_\perp L^4/A$]")
    ax.set_ylabel(r"tip deflection $|\xi(L, t)|$")
    ax.set_title("nonlinear RFT filament below and above onset")
    ax.legend()
    fig.tight_layout()
    plt.show()

# %% [markdown]
# **Summary.** From the torque balance and the full RFT equations, symgeom derives the twist
# profile, the second-order tension, the decoupled twist diffusion and eq. ExComplexEqn; the
# eigenproblem gives ω_c = 8.8651 A/(ζ_r L²) (review: 8.9) and χ = 22.8456 A/(ζ⊥L⁴) (review: 22.9,
# which the converged value does not round to); the nonlinear solver grows and whirls at the linear
# rates. The same numbers are rows of `python -m symgeom reproduce`.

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
# # 10 — Pearling and buckling of a tubular membrane (Sec. IV E)
#
# What this notebook derives, for a tube of radius a, bending rigidity kappa, membrane viscosity mu,
# solvent viscosity eta (l_SD = mu/eta) and inner pressure p (pbar = p a^3/kappa):
#
# * the linearization of the perturbed tube r = rho_hat (a + h(z)) + (z + w(z)) z_hat: H and K to
#   first order, the membrane continuity i q V^z = -hdot/a (from eq. VVn), the normal bending,
#   tension and viscous forces;
# * the base-state balance (eq. gispk) and E(q), the elastic restoring force per area;
# * the axisymmetric Stokes flow inside and outside (Stokes stream function), **checked** to solve
#   the Stokes equations exactly, and the dynamical factor Lambda — equal to the review's closed form;
# * the growth rate (eq. polygrowth), the pearling threshold pbar = 1, the buckling threshold
#   pbar = -2(1 + sqrt 2) and the fastest buckling mode; the growth-rate curves of Figs.
#   fig:pearling and fig:buckling;
# * a remark the review leaves out: the tangential force balance makes the tension vary at first
#   order, which changes the growth rate.
#
# **Errata found by symgeom** (see `docs/audit.md`): the first-order H has both signs wrong
# (H ~ -(1/a - h/a^2 - h'')/2); eq. gispk should read gamma = p a + kappa/(2a^2) (as printed it
# equates a tension and a pressure), so the critical tension is 3 kappa/(2a^2); E(q) is printed once
# with q^4 a^2 instead of q^4 a^4; the tube is unstable where E < 0, not E > 0; and the fastest
# buckling mode at threshold is q* a = sqrt(1 + sqrt 2) ~ 1.554: 1 + sqrt 2 is (q* a)^2.
#
# Expected runtime: about 8 s (CPU time; the wall time is longer on a busy machine).
#
# Run: `python derivations/10_tube_pearling_buckling.py` (repository root, symgeom installed or
# `PYTHONPATH=.`), or `jupytext --to notebook derivations/10_tube_pearling_buckling.py && jupyter lab`.

# %%
import mpmath as mp
import numpy as np
import sympy as sp

from symgeom.notebook import pyplot, show
from symgeom.problems.tube.figures import curves
from symgeom.problems.tube.stokes import TubeStokes, review_dynamical_factor
from symgeom.problems.tube.evaluation import dynamical_factor, growth_rate
from symgeom.problems.tube.linear import TubeLinearization, fastest_growth

plt = pyplot()

T = TubeLinearization()
a, q, kappa, mu, p, gamma = T.a, T.q, T.kappa, T.mu, T.p, T.gamma
x, pbar = T.x, T.pbar                      # x = q a
z = T.z
h = T.h

# %% [markdown]
# ## 1. Geometry of the perturbed tube
#
# `charts.perturbed_tube()` with coordinates (phi, z); the normal is outward, so the unperturbed
# tube has H = -1/(2a). To first order in (h, w):

# %%
H0, H1 = T.mean_curvature_orders
K0, K1 = T.gaussian_curvature_orders
show(H0, "H_0")
show(H1, "H_1")
show(K1, "K_1")
hzz = h.shift(z, 2)
assert H0 == -1 / (2 * a) and sp.expand(H1 - (h / (2 * a**2) + hzz / 2)) == 0 and sp.expand(K1 + hzz / a) == 0
# the review prints H ~ -(1/a + h/a^2 + h'')/2: both first-order signs differ
rep = T.curvature_report
assert rep["H_base_agrees"] and rep["H_first_order_opposite_sign"] and rep["K_agrees"]

# %% [markdown]
# A bulge (h > 0) flattens the azimuthal curvature (+h/a^2 in H, which is negative), consistent
# with -1/(2(a + h)) ~ -1/(2a) + h/(2a^2).
#
# **Membrane continuity.** With V^z = wdot and V_n = hdot, eq. VVn to first order and the mode
# e^{iqz} give V^z in terms of hdot:

# %%
show(T.continuity_mode, "V^z (per hdot amplitude)")
assert sp.simplify(sp.I * q * T.continuity_mode + sp.Symbol("hdot__hat") / a) == 0   # i q V^z = -hdot/a

# %% [markdown]
# ## 2. Forces, base state and E(q)
#
# n . f_bend, n . f_s = 2 gamma H (+ the tension perturbation gamma_1) and n . f_vis, each as
# (base, first order):

# %%
show(T.bending_normal_force_orders[0], "n . f_bend, base")
show(T.bending_normal_force_orders[1], "n . f_bend, first order")
show(T.tension_normal_force_orders[1], "n . f_s, first order")
show(T.viscous_normal_force_orders[1], "n . f_vis, first order")
hdot = T.hdot
assert sp.expand(T.viscous_normal_force_orders[1] + 2 * mu * hdot / a**2) == 0      # -2 mu hdot / a^2

# %% [markdown]
# The base balance p + n . (f_bend + f_s) = 0 fixes the tension. symgeom derives
# gamma = p a + kappa/(2 a^2); the review's eq. gispk, gamma = p + kappa/(2a^3), is this divided by
# a (its two sides scale differently with length). With gamma = 0, p_0 = -kappa/(2a^3) as in the review.

# %%
show(T.tension_base, "gamma (base balance)")
gr = T.gispk_report
assert gr["review_equals_derived_over_a"] and gr["derived_degree"] == -2 and gr["review_degree"] == -3
assert T.p0 == sp.Rational(-1, 2)

show(T.E, "E(q)")
Er = T.E_report
assert Er["agrees_q4a4"] and not Er["agrees_q4a2"]        # the q^4 a^2 misprint is not homogeneous
assert sp.expand(T.E_dimensionless - (x**4 + pbar * x**2 + 1 - pbar)) == 0

# %% [markdown]
# ## 3. The solvent: axisymmetric Stokes flow and the dynamical factor
#
# `TubeStokes` writes the flow with the Stokes stream function, psi = e^{iqz}(A rho I_1 + B rho^2 I_0)
# inside and the K_n analogue outside; the pressure follows from the z momentum equation. Both
# momentum equations and continuity are then proved to vanish (Bessel recurrences reduce everything
# to I_0, I_1, K_0, K_1). No slip at rho = a with the membrane velocity gives the normal stress jump
# -eta hdot / Lambda + p and the dynamical factor Lambda/a as a function of x = q a.

# %%
St = TubeStokes()
assert St.stokes_residuals_zero
show(St.dynamical_factor, "Lambda / a")
assert St.agrees_with_review                      # exact, using the Wronskian I0 K1 + I1 K0 = 1/x
print("Lambda/a = the review's closed form:")
show(review_dynamical_factor(St.x), "Lambda / a (review)")
# the fast NumPy implementation agrees with the derived expression at 30 digits
Lam = sp.lambdify(St.x, St.dynamical_factor, "mpmath")
with mp.workdps(30):
    for xv in (0.05, 0.7, 3.0, 12.0):
        assert abs(dynamical_factor(xv) / float(Lam(mp.mpf(xv))) - 1) < 1e-12

# %% [markdown]
# ## 4. The growth rate (eq. polygrowth)
#
# Normal force balance n . (f_vis + f_bend + f_s) + (sigma_nn^+ - sigma_nn^-) = 0 with hdot = lambda h:
# lambda mu a^2/kappa in terms of x = q a, Lambda_a = Lambda/a and l = l_SD/a.

# %%
show(T.growth_rate, "lambda mu a^2 / kappa")
assert T.growth_rate_agrees_with_review
La, l = sp.symbols("Lambda_a l", positive=True)
rate_exact = sp.lambdify(x, T.growth_rate.subs({La: St.dynamical_factor, l: 1000, pbar: 3}), "mpmath")
with mp.workdps(30):
    for xv in (0.1, 0.7, 1.3):
        assert abs(growth_rate(xv, 3.0, 1000.0) - float(rate_exact(mp.mpf(xv)))) < 1e-12

# %% [markdown]
# ## 5. Thresholds
#
# The sign of lambda is minus the sign of E. **Pearling**: for pbar > 1, E(q -> 0) = kappa(1 - pbar)/a^4
# < 0 and a band of long waves grows (the review says E > 0 there: the sign is the other way round).
# The critical tension from the corrected eq. gispk is 3 kappa/(2 a^2).
# **Buckling**: for pbar < 0, E has a double root at x^2 = -pbar/2 when its discriminant vanishes,
# pbar^2 + 4 pbar - 4 = 0, i.e. pbar = -2(1 + sqrt 2) ~ -4.828, at q* a = sqrt(1 + sqrt 2) ~ 1.554.

# %%
assert T.pearling_threshold == 1 and T.pearling_critical_tension == sp.Rational(3, 2)
b = T.buckling
show(b["pbar"], "pbar_c (buckling)")
show(b["qa"], "q* a at threshold")
assert sp.simplify(b["pbar"] + 2 * (1 + sp.sqrt(2))) == 0
assert sp.simplify(b["qa"] - sp.sqrt(1 + sp.sqrt(2))) == 0 and sp.simplify(b["qa_squared"] - (1 + sp.sqrt(2))) == 0
print(f"q* a = {float(b['qa']):.4f}; the review's 1 + sqrt 2 = {float(1 + sp.sqrt(2)):.4f} is (q* a)^2")

# %% [markdown]
# Just beyond the threshold the fastest-growing mode approaches q* a (exactly, for l_SD = infinity):

# %%
for pb in (-5.0, -4.9, -4.83):
    fg = fastest_growth(pb, float("inf"))
    print(f"pbar = {pb}: fastest q a = {fg['qa_exact']} = {fg['qa']:.5f}, lambda mu a^2/kappa = {fg['rate_exact']}")
    assert sp.simplify(fg["qa_exact"] - sp.sqrt(-sp.nsimplify(pb) / 2)) == 0
assert abs(fg["qa"] - float(b["qa"])) < 1e-3

# %% [markdown]
# ## 6. Figs. fig:pearling and fig:buckling
#
# The dimensionless growth rate against q a for several pbar at l_SD/a = 1000 (solid) and
# l_SD/a = infinity (dashed): `symgeom.problems.tube.figures.curves` evaluates the fast implementation
# `symgeom.problems.tube.evaluation.growth_rate` checked above (the same curves as `docs/figures/`). The solvent
# makes the pearling rate vanish at q = 0 even for l_SD/a >> 1; just past the buckling threshold only
# a band around q* a grows.

# %%
xs_p = np.linspace(1e-3, 1.6, 400)
assert growth_rate(1e-3, 3.0, 1000.0) < 1e-2 < growth_rate(1e-3, 3.0, np.inf)   # Lambda -> 0 as q -> 0
band = np.linspace(1e-3, 2.6, 400)[growth_rate(np.linspace(1e-3, 2.6, 400), -5.0, 1000.0) > 0]
assert np.all(growth_rate(band, -4.8, 1000.0) < 0) and band.min() < float(b["qa"]) < band.max()
figure_curves = {kind: curves(kind) for kind in ("pearling", "buckling")}
for kind, cs in figure_curves.items():
    for label, _qa, lam, _dashed in cs:
        assert np.all(np.isfinite(lam)), label
    print(kind + ":", "; ".join(f"{label}: max {lam.max():.3f} at qa = {qa[lam.argmax()]:.3f}"
                                for label, qa, lam, _ in cs))
# the fastest pearling mode at pbar = 3, l_SD/a = 1000 (optimum of the fast implementation, its rate
# checked against the derived expression at 30 digits inside fastest_growth)
fp = fastest_growth(3.0, 1000.0)
print(f"pearling, pbar = 3, l_SD/a = 1000: fastest q a = {fp['qa']:.4f}, rate {fp['rate']:.4f}")
lam3 = growth_rate(xs_p, 3.0, 1000.0)
assert abs(fp["rate"] - lam3.max()) < 1e-4 and fp["rate"] >= lam3.max() and abs(fp["qa"] - xs_p[lam3.argmax()]) < 0.01
if plt is not None:
    fig, axs = plt.subplots(1, 2, figsize=(10, 3.8))
    for ax, (_kind, cs) in zip(axs, figure_curves.items()):
        for label, qa, lam, dashed in cs:
            ax.plot(qa, lam, "k--" if dashed else "-", label=label)
        ax.axhline(0, color="k", lw=0.5)
        ax.set_xlabel(r"$qa$")
        ax.legend(fontsize=7)
    axs[0].set_ylim(-1, 2.5)
    axs[1].set_ylim(-1, 0.6)
    axs[1].axvline(float(b["qa"]), color="gray", ls=":")
    axs[0].set_ylabel(r"$\lambda\mu a^2/\kappa$")
    axs[0].set_title("pearling (fig:pearling)")
    axs[1].set_title(r"buckling (fig:buckling); dotted: $q^*a=\sqrt{1+\sqrt{2}}$")
    fig.tight_layout()
    plt.show()

# %% [markdown]
# ## 7. Remark: the tension perturbation
#
# The review balances only the normal forces. For an incompressible membrane the tension is the
# Lagrange multiplier of eq. VVn, so it varies along the tube at first order, gamma = gamma_0 +
# gamma_1 e^{iqz}; the tangential (z) balance d_z gamma_1 + f_vis^z + (shear stress jump) = 0 fixes
# gamma_1, which then enters the normal balance through 2 gamma_1 H_0 = -gamma_1/a. Without solvent
# the damping doubles: lambda mu a^2/kappa = -E a^4/(4 kappa) instead of -E a^4/(2 kappa), as the
# dissipation 2 mu S_ab S^ab = 4 mu hdot^2/a^2 of the constrained mode requires.

# %%
il = sp.Symbol("il", nonnegative=True)          # il = a / l_SD
gt = T.growth_rate_with_tension_perturbation
assert sp.expand(sp.cancel(gt.subs(il, 0)) + T.E_dimensionless / 4) == 0
rate_t = sp.lambdify((x, il, pbar), gt.subs({a: 1, mu: 1}), modules=["scipy", "numpy"])
ratio = rate_t(0.3, 1e-3, 3.0) / growth_rate(0.3, 3.0, 1000.0)
print(f"pbar = 3, l_SD/a = 1000, qa = 0.3: (with tension perturbation) / (eq. polygrowth) = {ratio:.4f}")
assert 0.4 < ratio < 0.6

# %%
if plt is not None:
    fig, ax = plt.subplots(figsize=(5.5, 3.5))
    ax.plot(xs_p, growth_rate(xs_p, 3.0, 1000.0), label="eq. polygrowth, $\\ell_{SD}/a=1000$")
    ax.plot(xs_p, rate_t(xs_p, 1e-3, 3.0), label="with tension perturbation, $\\ell_{SD}/a=1000$")
    ax.plot(xs_p, growth_rate(xs_p, 3.0, np.inf), "k--", lw=1, label="eq. polygrowth, $\\ell_{SD}/a=\\infty$")
    ax.plot(xs_p, rate_t(xs_p, 0.0, 3.0), "k:", label="with tension perturbation, $\\ell_{SD}/a=\\infty$")
    ax.axhline(0, color="k", lw=0.5)
    ax.set_ylim(-1, 1.2)
    ax.set_xlabel(r"$qa$")
    ax.set_ylabel(r"$\lambda\mu a^2/\kappa$")
    ax.set_title(r"Pearling at $\bar p=3$: effect of the tension perturbation", fontsize=9)
    ax.legend(fontsize=7)
    fig.tight_layout()
    plt.show()

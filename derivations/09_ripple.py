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
# # 09 — Relaxation of a ripple on a flat membrane (end of Sec. IV D)
#
# What this notebook derives:
#
# * the Stokes flow above (+) and below (-) a membrane z = h(t) e^{iqx} with no slip,
#   u_x = 0, u_z = hdot e^{iqx} at z = 0 — **checked** to solve the Stokes equations and
#   incompressibility (eqs. stokes1–2 of Sec. III D) exactly, and the printed flow shown not to;
# * the normal stress jump [sigma_zz^+ - sigma_zz^-]_{z=0} = -4 eta q hdot e^{iqx};
# * the linearized membrane force n . (f_bend + f_film) = -kappa nabla^4 h + gamma nabla^2 h from
#   H ~ (h_xx + h_yy)/2 on the Monge chart, and normal force balance (eq. ftot):
#   hdot = -(kappa q^3 + gamma q) h / (4 eta) (the review's result for gamma = 0);
# * a comparison with symgeom's nonlinear periodic Monge solver (`symgeom.problems.flat_membrane.solver`, driven by
#   the generated exact membrane force): small modes relax at the derived rate; large amplitudes
#   relax more slowly.
#
# **Erratum found by symgeom.** The review prints u_x = -q z hdot e^{iqx -/+ qz}: its divergence is
# -(1 + i) q^2 z hdot e^{iqx -/+ qz} != 0. The factor i is missing: u_x = -i q z hdot e^{iqx -/+ qz}.
# The printed pressure p = +/- 2 eta q hdot also lacks the mode factor e^{iqx -/+ qz}.
#
# Expected runtime: about 3 s (CPU time; the wall time is longer on a busy machine).
#
# Run: `python derivations/09_ripple.py` (repository root, symgeom installed or `PYTHONPATH=.`),
# or `jupytext --to notebook derivations/09_ripple.py && jupyter lab`.

# %%
import numpy as np
import sympy as sp

from symgeom.problems.flat_membrane.solver import MongeMembrane, MongeParams
from symgeom.notebook import pyplot, show
from symgeom.problems.ripple.linear import RippleDerivation, flow

plt = pyplot()

D = RippleDerivation()
x, z, q, eta, kappa, gamma, hdot = D.x, D.z, D.q, D.eta, D.kappa, D.gamma, D.hdot

# %% [markdown]
# ## 1. The solvent: Stokes flow above and below
#
# `flow(side)` gives (u_x, u_z, p) on the side z > 0 (side = +1) or z < 0 (side = -1).
# The residuals are [x momentum, z momentum, continuity] of eta nabla^2 u = grad p, div u = 0.

# %%
for side in (1, -1):
    ux, uz, p = flow(side)
    show(sp.Matrix([ux, uz, p]).T, f"(u_x, u_z, p), side {side:+d}")
    assert D.stokes_residuals(side) == [0, 0, 0]
    assert D.boundary_residuals(side) == [0, 0, 0]          # no slip at z = 0 and decay at |z| -> oo
print("the corrected flow solves the Stokes equations with no slip, on both sides")

# %% [markdown]
# The flow as printed in the review (u_x without the factor i, a constant pressure) does not:

# %%
res_review = D.stokes_residuals(1, review=True)
show(sp.factor(res_review[2]), "div u (printed flow, z > 0)")
assert sp.simplify(res_review[2] + (1 + sp.I) * q**2 * z * hdot * sp.exp(sp.I * q * x - q * z)) == 0
assert res_review[0] != 0 and res_review[1] != 0                  # momentum fails too

# %% [markdown]
# The normal stress sigma_zz = -p + 2 eta d_z u_z, its jump across the membrane:

# %%
show(D.stress_jump, "sigma_zz^+ - sigma_zz^- at z = 0")
assert sp.simplify(D.stress_jump + 4 * eta * q * hdot * sp.exp(sp.I * q * x)) == 0

# %% [markdown]
# ## 2. The membrane force, linearized
#
# On the Monge chart the mean curvature to first order in h is (h_xx + h_yy)/2 and the Gaussian
# curvature is of second order. Then n . f_bend = -2 kappa (nabla^2 H + 2H^3 - 2HK) and
# n . f_film = 2 gamma H are, to first order, -kappa nabla^4 h + gamma nabla^2 h.

# %%
show(D.mean_curvature_first_order, "H_1")
show(D.gaussian_curvature_first_order, "K_1")
show(D.normal_force_first_order, "n . f, first order")
show(D.normal_force_mode, "n . f for h = hhat e^{iqx}")
hhat = D.hhat
assert D.gaussian_curvature_first_order == 0
assert sp.expand(D.normal_force_mode + (kappa * q**4 + gamma * q**2) * hhat) == 0

# %% [markdown]
# ## 3. The dispersion relation
#
# Normal force balance, jump + n . f = 0 (eq. ftot), gives hdot = rate * h:

# %%
show(D.rate, "hdot / h")
assert sp.simplify(D.rate + (kappa * q**3 + gamma * q) / (4 * eta)) == 0
assert sp.simplify(D.rate.subs(gamma, 0) + kappa * q**3 / (4 * eta)) == 0     # the review's result
rate = sp.lambdify((q, kappa, gamma, eta), D.rate, "numpy")

# %% [markdown]
# ## 4. Against the nonlinear Monge solver
#
# `MongeMembrane` evolves a doubly periodic height field with the *exact nonlinear* normal force
# (evaluated by the generated module `generated/membrane_monge.py` from spectral derivatives) and
# the flat-membrane Stokes mobility 1/(4 eta |q|). `mode_rate(mx, my)` starts from a small cosine
# mode, integrates, and measures log(hhat(t)/hhat(0))/t. We compare with the derived rate for a
# few wavevectors (including an oblique one) at kappa = 1, gamma = 0.5, eta = 1. (The solver
# integrates its own linear rate exactly and the remainder, exact force minus linear part,
# explicitly: if the generated force's linear part differed from the derivation here, the remainder
# would be of first order in the amplitude and would shift the measured rate.)

# %%
params = MongeParams(kappa=1.0, eta=1.0, gamma=0.5, lx=2 * np.pi, ly=2 * np.pi, nx=32, ny=32)
mem = MongeMembrane(params)
modes = [(1, 0), (2, 0), (3, 1), (4, 0), (5, 0)]
rows = []
for mx, my in modes:
    measured, _ = mem.mode_rate(mx, my, amplitude=1e-6)
    qq = np.hypot(mx, my)                       # box 2 pi: wavenumber = mode index
    derived = float(rate(qq, params.kappa, params.gamma, params.eta))
    rows.append((mx, my, qq, measured, derived))
    print(f"mode ({mx},{my}): q = {qq:.4f}  solver {measured:+.10f}  derived {derived:+.10f}  "
          f"rel. diff {abs(measured / derived - 1):.1e}")
    assert abs(measured / derived - 1) < 1e-8

# %% [markdown]
# At finite amplitude the nonlinear terms (the slope corrections in H and the 2H^3 - 2HK terms)
# slow the relaxation down: the rate of the q = 1 mode measured at growing amplitude A.

# %%
amps = [1e-6, 0.05, 0.1, 0.2, 0.3, 0.4]
ratios = [mem.mode_rate(1, 0, amplitude=A)[0] / float(rate(1.0, 1.0, 0.5, 1.0)) for A in amps]
for A, r in zip(amps, ratios):
    print(f"A = {A:<6g} measured / linear rate = {r:.6f}")
assert abs(ratios[0] - 1) < 1e-9 and all(b < a for a, b in zip(ratios[1:], ratios[2:])) and ratios[-1] < 0.95

# %%
if plt is not None:
    qs = np.linspace(0.05, 5.5, 200)
    fig, axs = plt.subplots(1, 2, figsize=(9, 3.6))
    for g_, style in ((0.0, "--"), (0.5, "-")):
        axs[0].plot(qs, -rate(qs, 1.0, g_, 1.0), style, label=fr"$(\kappa q^3+\gamma q)/4\eta$, $\gamma={g_}$")
    axs[0].plot([r[2] for r in rows], [-r[3] for r in rows], "o", label=r"nonlinear solver, $\gamma=0.5$")
    axs[0].set_xlabel(r"$q$ ($\kappa=\eta=1$)")
    axs[0].set_ylabel(r"relaxation rate $-\dot h/h$")
    axs[0].set_yscale("log")
    axs[0].legend(fontsize=8)
    axs[1].plot(amps, ratios, "o-")
    axs[1].set_xlabel(r"amplitude $A$ of the $q=1$ mode")
    axs[1].set_ylabel("measured / linear rate")
    fig.suptitle("Ripple relaxation: dispersion relation and finite-amplitude slowdown")
    fig.tight_layout()
    plt.show()

# %% [markdown]
# The same comparison is a row of `python -m symgeom reproduce` (the membrane mode rate), and the
# erratum is entry eq-140.1 of the audit (`docs/audit.md`).

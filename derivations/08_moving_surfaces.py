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
# # 08 — Moving surfaces: kinematics and the viscous membrane force (Secs. IV C, IV D)
#
# What this notebook derives, for a velocity field V = V^a t_a + V_n n on a surface:
#
# * the strain rate in its extrinsic form S_ab = (d_a V . t_b + d_b V . t_a)/2 (eq. extrinsicSab)
#   and its intrinsic form S_ab = (nabla_a V_b + nabla_b V_a - 2 K_ab V_n)/2 (eq. strainrate) —
#   **proved** equal for a generic V on a Monge patch and a sphere; rigid motions do not strain;
# * the rate of change of the area element, g^ab(d_a V . t_b + d_b V . t_a) = 2(nabla_a V^a - 2 H V_n)
#   (eqs. GdG, ContEqn), and incompressibility nabla_a V^a = 2 H V_n (eq. VVn) as S^a_a = 0;
# * the viscous stress F^a_vis = mu(nabla^a V^b + nabla^b V^a - 2 K^ab V_n) t_b (eq. totmemvisstr)
#   and its divergence f_vis, compared with the review's closed form (eq. fvisint). symgeom finds
#   that eq. fvisint holds **only for incompressible flow**: for any V,
#   f_vis = (eq. fvisint) + mu nabla^b(nabla_a V^a - 2 H V_n) t_b, the extra term vanishing by
#   eq. VVn. (The normal part of eq. fvisint is exact.) A compressible plane flow shows the gap;
# * the fixed-sphere limit f_vis = mu (nabla^2 V + K V) for a divergence-free tangential flow.
#
# Expected runtime: about 3 s (CPU time; the wall time is longer on a busy machine).
#
# Run: `python derivations/08_moving_surfaces.py` (repository root, symgeom installed or
# `PYTHONPATH=.`), or `jupytext --to notebook derivations/08_moving_surfaces.py && jupyter lab`.

# %%
import sympy as sp

from symgeom.algebra import prove_zero
from symgeom.geometry import charts
from symgeom.geometry.moving import SurfaceVelocity, generic_velocity, rigid_velocity
from symgeom.jets import unknown
from symgeom.mechanics.viscous import ViscousMechanics, review_fvisint
from symgeom.notebook import pyplot, show

plt = pyplot()

mu = sp.Symbol("mu", positive=True)
R = sp.Symbol("R", positive=True)

# %% [markdown]
# ## 1. Strain rate: extrinsic = intrinsic
#
# The pointwise identities of Sec. IV C need V only as a field on the surface at one instant.
# `generic_velocity(S)` has three unknown component functions V1, V2, Vn of the coordinates.

# %%
S, M = charts.sphere(), charts.monge()
for chart in (S, M):
    V = generic_velocity(chart)
    D = V.strain_rate_extrinsic - V.strain_rate
    assert prove_zero(D).proved, chart.name
    print(f"{chart.name}: (d_a V.t_b + d_b V.t_a)/2 = (nabla_a V_b + nabla_b V_a - 2 K_ab V_n)/2  proved")

# %% [markdown]
# A uniformly inflating sphere, V = U n: the strain rate is S_ab = -K_ab U = U g_ab / R (isotropic
# stretching; outward normal, K_ab = -g_ab/R), and the area grows at the rate
# nabla_a V^a - 2 H V_n = 2U/R, i.e. dA/dt = 8 pi R U = d(4 pi R^2)/dt.

# %%
U = sp.Symbol("U")
infl = SurfaceVelocity(S, (0, 0), U)
show(infl.strain_rate, "S_ab (inflating sphere)")
assert prove_zero(infl.strain_rate - U * S.metric / R).proved
assert sp.simplify(infl.area_rate - 2 * U / R) == 0

# %% [markdown]
# Rigid motions V = omega x r + V_0 (six constants) leave the strain rate unchanged:

# %%
for chart in (S, M):
    assert prove_zero(rigid_velocity(chart).strain_rate_extrinsic).proved
print("S_ab = 0 for every rigid motion: proved on the sphere and the Monge patch")

# %% [markdown]
# ## 2. Continuity and incompressibility
#
# For material coordinates, d ln sqrt(g)/dt = g^ab(d_a V . t_b + d_b V . t_a)/2 (eq. GdG), which
# equals nabla_a V^a - 2 H V_n; particle conservation gives eq. ContEqn, and an incompressible
# membrane has nabla_a V^a = 2 H V_n (eq. VVn), i.e. S^a_a = 0.

# %%
for chart in (S, M):
    V = generic_velocity(chart)
    assert prove_zero(V.gdg - 2 * (V.divergence - 2 * chart.mean_curvature * V.normal)).proved
    assert prove_zero(V.strain_rate_trace - V.area_rate).proved
print("eq. GdG = 2 (nabla_a V^a - 2 H V_n) and S^a_a = nabla_a V^a - 2 H V_n: proved")

# %% [markdown]
# ## 3. The viscous force: the VVn caveat
#
# `ViscousMechanics(S, V, Vn, mu)` builds M^ab = mu(nabla^a V^b + nabla^b V^a - 2 K^ab V_n) and
# f_vis = nabla_a F^a = (nabla_a M^ab) t_b + M^ab K_ab n exactly (Gauss formula), in the exact jet
# ring of the chart. `review_fvisint` is eq. fvisint in the same arithmetic. On the Monge patch with
# a generic velocity, the normal parts agree but the tangential parts do not:

# %%
vm = ViscousMechanics(M, mu=mu)
Fr = vm.frame
exact = vm.force_frame                                   # (f^1, f^2, f_n)
printed = review_fvisint(vm)
status = [prove_zero(Fr.residual(e - p)).status for e, p in zip(exact, printed)]
print("exact - eq. fvisint, components (f^x, f^y, f_n):", status)
assert status == ["failed", "failed", "proved"]

# %% [markdown]
# The missing term is the gradient of the continuity defect D = nabla_a V^a - 2 H V_n:
# f_vis = (eq. fvisint) + mu g^bc (d_c D) t_b, exactly, for every velocity field. By eq. VVn,
# D = 0 for an incompressible membrane, where the review's form is right.

# %%
with_defect = review_fvisint(vm, with_defect=True)
assert all(prove_zero(Fr.residual(e - p)).proved for e, p in zip(exact, with_defect))
print("f_vis = eq. fvisint + mu nabla^b (nabla_a V^a - 2 H V_n) t_b: proved on the Monge patch")

# %% [markdown]
# A concrete compressible example on the plane: V = (sin x cos y, 0), V_n = 0. The exact force is
# mu(nabla^2 V + nabla(div V)); eq. fvisint gives mu nabla^2 V only.

# %%
P = charts.plane()
x, y = P.coords
flow = ViscousMechanics(P, V=(sp.sin(x) * sp.cos(y), 0), Vn=0, mu=mu)
f_exact = flow.force.tangential
f_printed = review_fvisint(flow)[:2]
show(sp.Matrix(f_exact).T, "f_vis (exact)")
show(sp.Matrix(f_printed).T, "eq. fvisint")
show(flow.divergence_defect, "D = div V")
gradD = [sp.diff(flow.divergence_defect, c) for c in (x, y)]
assert all(sp.simplify(fe - fp - mu * gd) == 0 for fe, fp, gd in zip(f_exact, f_printed, gradD))

# %%
if plt is not None:
    import numpy as np
    X, Y = np.meshgrid(np.linspace(0, 2 * np.pi, 13), np.linspace(0, 2 * np.pi, 13))
    num = lambda e: sp.lambdify((x, y), e.subs(mu, 1), "numpy")
    fig, axs = plt.subplots(1, 2, figsize=(8, 3.8), sharey=True)
    for ax, (fx, fy), title in zip(axs, (f_exact, f_printed), ("exact divergence of eq. totmemvisstr",
                                                               "eq. fvisint (drops mu grad div V)")):
        u, v = num(fx)(X, Y) + 0 * X, num(fy)(X, Y) + 0 * X
        ax.quiver(X, Y, u, v)
        ax.set_title(title, fontsize=9)
        ax.set_xlabel("x")
    axs[0].set_ylabel("y")
    fig.suptitle("Viscous force of the compressible flow V = (sin x cos y, 0) on a plane (mu = 1)")
    fig.tight_layout()
    plt.show()

# %% [markdown]
# ## 4. Two checks on the sphere
#
# * An inflating sphere V = U n dissipates: n . f_vis = -4 mu U / R^2.
# * A rigid motion exerts no viscous force at all.
# * The fixed-sphere limit quoted after eq. fvisint: for V_n = 0 and a divergence-free flow
#   V^a = eps^ab d_b psi (stream function psi, eps^12 = 1/sqrt g), f_vis = mu(nabla^2 V^b + K V^b) t_b
#   with zero normal part (K = 1/R^2).

# %%
assert sp.factor(ViscousMechanics(S, V=(0, 0), Vn=U, mu=mu).force.normal) == -4 * U * mu / R**2
W = rigid_velocity(S)
assert all(sp.simplify(c) == 0 for c in ViscousMechanics(S, V=W.tangential, Vn=W.normal, mu=mu).force.vector)

th, ph = S.coords
psi = unknown("psi", th, ph, real=True)
e12 = S.inv_sqrt_g
fixed = ViscousMechanics(S, V=(e12 * S.d(psi, 1), -e12 * S.d(psi, 0)), Vn=0, mu=mu)
Fs = fixed.frame
assert prove_zero(Fs.residual(fixed.divergence_defect)).proved          # divergence-free: D = 0
assert all(prove_zero(Fs.residual(a - b)).proved for a, b in zip(fixed.force_frame, review_fvisint(fixed)))
assert prove_zero(Fs.residual(fixed.force_frame[2])).proved             # no normal force
print("fixed sphere, divergence-free flow: f_vis = mu (nabla^2 V + K V), normal part 0 — proved")

# %% [markdown]
# The catalogue runs these on the surface of revolution and the generic chart too:
# `python -m symgeom verify --identity viscous-force` (and `strain-rate`, `rigid-motion-strain`,
# `continuity`, `incompressibility`).

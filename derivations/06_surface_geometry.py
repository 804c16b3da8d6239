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
# # 06 — Geometry of surfaces (Sec. IV A and Appendix A)
#
# What this notebook derives, on four charts (sphere, cylinder, torus, Monge patch z = h(x, y)):
#
# * the metric g_ab = t_a . t_b (eq. fff), the unit normal n, the second fundamental form
#   K_ab = n . d_a d_b r = -d_a n . t_b (eqs. Kab, ndotdt), the mean and Gaussian curvatures H, K;
# * the Christoffel symbols (eq. Christoffel), the Gauss formula d_a t_b = K_ab n + Gamma^c_ab t_c
#   (eq. dadtb) and the Weingarten equation (eq. Weingarten);
# * the Riemann tensor, the Gauss equation (eq. gauss) with its reduced forms (eqs. simpleGC,
#   simpleGC2), the Codazzi equation (eq. codazzi) and the Theorema Egregium — each **proved** as an
#   exact symbolic zero (`symgeom.algebra.prove_zero`), on an unknown height function h(x, y);
# * symgeom's conventions: the orientation of n, the sign of H (a sphere of radius R has H = -1/R
#   with the outward normal), and the tensor transformation law of Appendix A (eq. gcovariant).
#
# Expected runtime: about 3 s (CPU time; the wall time is longer on a busy machine).
#
# Run it as a script, `python derivations/06_surface_geometry.py` (from the repository root, with
# symgeom installed or `PYTHONPATH=.`), or as a notebook:
# `jupytext --to notebook derivations/06_surface_geometry.py && jupyter lab`
# (Jupyter with the jupytext extension opens the `.py` file directly).

# %%
import numpy as np
import sympy as sp

from symgeom.algebra import normal, prove_zero
from symgeom.geometry import Surface, charts
from symgeom.jets import jet, unknown
from symgeom.notebook import pyplot, show
from symgeom.tensor import Tensor

plt = pyplot()

# %% [markdown]
# ## 1. The sphere
#
# `charts.sphere()` is r = R(sin th cos ph, sin th sin ph, cos th) with coordinates (theta, phi).
# Every quantity is a cached property of the immutable `Surface`, named as in the review.

# %%
S = charts.sphere()
th, ph = S.coords
R = sp.Symbol("R", positive=True)
show(S.metric, "g_ab")
show(S.normal.T, "n")
show(S.second_form, "K_ab")
show(S.mean_curvature, "H")
show(S.gaussian_curvature, "K")

# %% [markdown]
# **Conventions.** n = t_1 x t_2 / |t_1 x t_2|, so its orientation follows the order of the
# coordinates; for (theta, phi) it is the *outward* normal r/R. Since K_ab = n . d_a d_b r, the
# outward normal gives K_ab = -g_ab / R and H = K^a_a/2 = -1/R, K = 1/R^2 (docs/conventions.md).

# %%
assert prove_zero(S.normal - S.position / R).proved            # n is outward
assert prove_zero(S.second_form + S.metric / R).proved          # K_ab = -g_ab / R
assert S.mean_curvature == -1 / R and S.gaussian_curvature == R**-2

# %% [markdown]
# Swapping the coordinates to (phi, theta) reverses n, hence the signs of K_ab and H — but not of
# the Gaussian curvature K, which is intrinsic (it will turn out to depend on the metric only).

# %%
S_in = Surface(list(S.position), (ph, th), name="sphere, inward normal", sqrt_g=R**2 * sp.sin(th))
show(S_in.mean_curvature, "H (coordinates (phi, theta))")
assert prove_zero(S_in.normal + S.position / R).proved
assert S_in.mean_curvature == 1 / R and S_in.gaussian_curvature == R**-2

# %% [markdown]
# ## 2. The cylinder and the torus
#
# The cylinder r = (a cos phi, a sin phi, z) with coordinates (phi, z) has the outward normal,
# H = -1/(2a) and K = 0: this is the sign used in the review's tether and tube sections.

# %%
C = charts.cylinder()
a = sp.Symbol("a", positive=True)
show(C.second_form, "K_ab (cylinder)")
assert C.mean_curvature == -1 / (2 * a) and C.gaussian_curvature == 0
assert [sp.simplify(k) for k in C.principal_curvatures] == [-1 / a, 0]

# %% [markdown]
# The torus (tube radius r around a centre circle of radius R > r) has Gaussian curvature
# K = cos(theta) / (r (R + r cos theta)): positive on the outer equator, negative on the inner one.

# %%
T = charts.torus()
tht = T.coords[0]
R0, r0 = sp.symbols("R r", positive=True)
K_torus = sp.cos(tht) / (r0 * (R0 + r0 * sp.cos(tht)))
show(sp.simplify(T.gaussian_curvature), "K (torus)")
show(sp.simplify(T.mean_curvature), "H (torus)")
assert prove_zero(T.gaussian_curvature - K_torus).proved

# %%
if plt is not None:
    Kf = sp.lambdify(tht, T.gaussian_curvature.subs({R0: 3, r0: 1}), "numpy")
    Hf = sp.lambdify(tht, T.mean_curvature.subs({R0: 3, r0: 1}), "numpy")
    tt = np.linspace(0, 2 * np.pi, 201)
    fig, ax = plt.subplots(figsize=(6, 3))
    ax.plot(tt, Kf(tt), label="K")
    ax.plot(tt, Hf(tt), label="H")
    ax.axhline(0, color="k", lw=0.5)
    ax.set_xlabel(r"$\theta$ (0: outer equator, $\pi$: inner equator)")
    ax.set_title("Torus R = 3, r = 1: curvatures along a meridian")
    ax.legend()
    fig.tight_layout()
    plt.show()

# %% [markdown]
# ## 3. The Monge patch z = h(x, y)
#
# Here h is an unknown function, represented by its jets h_x, h_xy, ... . The metric determinant
# g = 1 + h_x^2 + h_y^2 has no polynomial square root, so sqrt(g) is the root symbol `sqrtg`
# (with sqrtg^2 = g) and 1/g the inverse symbol `ginv`; every quantity is then an exact polynomial
# in them, and `algebra.normal` gives a display form.

# %%
M = charts.monge()
x, y = M.coords
h = unknown("h", x, y, real=True)          # the chart's unknown function; jet(h, x, y) is h_xy
show(M.metric, "g_ab")
show(normal(M.mean_curvature), "H")
show(normal(M.gaussian_curvature), "K")

# %% [markdown]
# The closed forms: K = (h_xx h_yy - h_xy^2)/g^2 and
# H = [(1 + h_y^2) h_xx - 2 h_x h_y h_xy + (1 + h_x^2) h_yy] / (2 g^{3/2}); for small slopes
# H ~ (h_xx + h_yy)/2 (the linearization used for the ripple in notebook 09).

# %%
J = {"h_x": jet(h, x), "h_y": jet(h, y), "h_xx": jet(h, x, x), "h_xy": jet(h, x, y), "h_yy": jet(h, y, y)}
g = 1 + J["h_x"]**2 + J["h_y"]**2
assert prove_zero(M.det_metric - g).proved
assert prove_zero(M.gaussian_curvature - (J["h_xx"] * J["h_yy"] - J["h_xy"]**2) / g**2).proved
w = M.sqrt_g                                                       # the root symbol, w^2 = g
H_closed = ((1 + J["h_y"]**2) * J["h_xx"] - 2 * J["h_x"] * J["h_y"] * J["h_xy"]
            + (1 + J["h_x"]**2) * J["h_yy"]) / (2 * g * w)
assert prove_zero(M.mean_curvature - H_closed).proved

# %% [markdown]
# ## 4. Christoffel symbols, Gauss and Weingarten
#
# Gamma^c_ab = g^{cd}(d_a g_db + d_b g_da - d_d g_ab)/2 (eq. Christoffel) is stored as
# `christoffel[c][a][b]`. On the sphere: Gamma^theta_phiphi = -sin th cos th,
# Gamma^phi_thetaphi = cot th.

# %%
G = S.christoffel
show(sp.Matrix(2, 2, lambda a_, b_: G[0][a_][b_]), "Gamma^theta_ab (sphere)")
show(sp.Matrix(2, 2, lambda a_, b_: G[1][a_][b_]), "Gamma^phi_ab (sphere)")
assert prove_zero(G[0][1][1] + sp.sin(th) * sp.cos(th)).proved
assert prove_zero(G[1][0][1] - sp.cos(th) / sp.sin(th)).proved


# %% [markdown]
# The Gauss formula d_a t_b = K_ab n + Gamma^c_ab t_c (eq. dadtb) and the Weingarten equation
# d_a n = -K_a^b t_b (eq. Weingarten) — proved on the Monge patch, i.e. for every height function.

# %%
def gauss_weingarten_residuals(Sf):
    t, n, K, Gm, gi = Sf.tangents, Sf.normal, Sf.second_form, Sf.christoffel, Sf.inverse_metric
    res = []
    for a_ in range(2):
        for b_ in range(2):
            res.append(Sf.d(t[b_], a_) - K[a_, b_] * n - Gm[0][a_][b_] * t[0] - Gm[1][a_][b_] * t[1])
        res.append(Sf.d(n, a_) + sum((K[a_, c] * gi[c, b_] * t[b_] for b_ in range(2) for c in range(2)),
                                     sp.zeros(3, 1)))
    return res


for chart in (S, M):
    assert all(prove_zero(r).proved for r in gauss_weingarten_residuals(chart)), chart.name
print("Gauss formula and Weingarten equation: proved on the sphere and the Monge patch")

# %% [markdown]
# ## 5. Riemann tensor, Gauss–Codazzi and the Theorema Egregium
#
# R^r_smn = d_m Gamma^r_ns - d_n Gamma^r_ms + Gamma^r_ml Gamma^l_ns - Gamma^r_nl Gamma^l_ms
# (index order `uddd`, so that [nabla_m, nabla_n] V^r = R^r_smn V^s). On the sphere the only
# independent component is R^theta_phithetaphi = sin^2 theta, and the Ricci scalar is 2/R^2 = 2K.

# %%
Rs = S.riemann
show(Rs[0, 1, 0, 1], "R^theta_{phi theta phi} (sphere)")
assert prove_zero(Rs[0, 1, 0, 1] - sp.sin(th)**2).proved and S.ricci_scalar == 2 / R**2


# %% [markdown]
# **Gauss equation** (eq. gauss): R^r_smn = K^r_m K_sn - K^r_n K_sm — the intrinsic curvature of
# the metric is a quadratic expression in the extrinsic K_ab. **Codazzi** (eq. codazzi):
# nabla_a K_bc = nabla_b K_ac. Both proved on the torus and on the Monge patch (any h).

# %%
def gauss_codazzi_residuals(Sf):
    Rm, Ku, Kd = Sf.riemann, Sf.shape_operator, Sf.second_form
    res = [Rm[r_, s_, m_, n_] - (Ku[r_, m_] * Kd[s_, n_] - Ku[r_, n_] * Kd[s_, m_])
           for r_ in range(2) for s_ in range(2) for m_, n_ in [(0, 1)]]
    res.append(Sf.ricci_scalar - 2 * Sf.gaussian_curvature)
    dK = Sf.second_form_tensor.covariant_derivative()        # indices (a, b, c) = nabla_a K_bc
    res += [dK[0, 1, c] - dK[1, 0, c] for c in range(2)]
    return res


for chart in (T, M):
    tests = [prove_zero(r) for r in gauss_codazzi_residuals(chart)]
    assert all(z.proved for z in tests), chart.name
    print(f"{chart.name}: Gauss equation, R = 2K and Codazzi proved ({tests[-1].method})")

# %% [markdown]
# **Theorema Egregium.** K computed from the metric alone, R_1212 / g, equals det K^a_b computed
# from the embedding. On the Monge patch the left side contains only g_ab and its derivatives,
# the right side the second derivatives of h through n.

# %%
for chart in (S, C, T, M):
    z = prove_zero(chart.intrinsic_gaussian_curvature - chart.gaussian_curvature)
    assert z.proved, chart.name
    print(f"Theorema Egregium on the {chart.name}: {z.status} ({z.method})")

# %% [markdown]
# The reduced Gauss–Codazzi forms (eqs. simpleGC, simpleGC2):
# (nabla_1 nabla_2 - nabla_2 nabla_1) W^1 = K W_2 and ... W^2 = -K W_1, for a generic tangent field
# W^a (two unknown functions) on the Monge patch.

# %%
W = Tensor(M, [unknown("W1", x, y), unknown("W2", x, y)], "u")
DDW = W.covariant_derivative().covariant_derivative()          # (a, b, c): nabla_a nabla_b W^c
Wl, Kg = W.lower(0), M.gaussian_curvature
assert prove_zero(DDW[0, 1, 0] - DDW[1, 0, 0] - Kg * Wl[1]).proved
assert prove_zero(DDW[0, 1, 1] - DDW[1, 0, 1] + Kg * Wl[0]).proved
print("eqs. simpleGC, simpleGC2 proved on the Monge patch for a generic tangent field")

# %% [markdown]
# ## 6. Appendix A: coordinate transformations
#
# Reparametrize the sphere by (thetabar, phibar) with theta = thetabar, phi = phibar + thetabar.
# The new metric is the transformed one, gbar_ab = (d xi^c / d xibar^a)(d xi^d / d xibar^b) g_cd
# (eq. gcovariant), and H and K are scalars.

# %%
tb, pb = sp.symbols("thetabar phibar", real=True)
Sb, Jac = S.reparametrize((tb, pb), {th: tb, ph: pb + tb}, sqrt_g=R**2 * sp.sin(tb))
g_transformed = (Jac.T * S.metric * Jac).subs({th: tb, ph: pb + tb})
show(Sb.metric, "gbar_ab")
assert prove_zero(Sb.metric - g_transformed).proved
assert prove_zero(Sb.mean_curvature - S.mean_curvature).proved
assert prove_zero(Sb.gaussian_curvature - S.gaussian_curvature).proved
print("eq. gcovariant and the invariance of H, K: proved")

# %% [markdown]
# The same identities, on every chart of the catalogue (explicit charts, Monge, revolution,
# perturbed tube, generic r(u, v)), are in the machine-checked catalogue:
# `python -m symgeom verify --identity theorema-egregium` (and `codazzi`, `riemann-gauss`,
# `gauss-formula`, `weingarten`, `gauss-commutator`, `transformation-law`, `gauss-bonnet`).

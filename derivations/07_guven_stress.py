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
# # 07 — Membrane stress and force: Guven's method (Sec. IV B)
#
# What this notebook derives:
#
# * the Helfrich energy E = int [(kappa/2)(2H)^2 + kappabar K] dS (eq. helf-can) and the tensors
#   T^ab = g^ab E + 2 dE/dg_ab (eq. Tab) and E^ab = dE/dK_ab of Guven's auxiliary-variable method;
# * Guven's stress F^a = (T^ab + E^ag K_g^b) t_b - (nabla_b E^ab) n, which for the bending energy
#   is eq. Fabend, and the force per area f = nabla_a F^a = -delta E / delta r: **proved** equal to
#   f_bend = -2 kappa (nabla^2 H + 2H^3 - 2HK) n (eq. fmembrane), with zero tangential part, on a
#   Monge patch with an unknown height h(x, y);
# * the Gaussian-curvature term kappabar K, whose stress vanishes identically;
# * the soap film (eqs. soapstress, fsoap), with a non-uniform tension gamma(x, y) (Marangoni force);
# * the shape equation p + n . f = 0 on a sphere and a cylinder (Laplace's law and the tube's
#   base pressure p_0 = -kappa/(2a^3)), and its spontaneous-curvature generalization;
# * the tether (Figs. tubule, half-cyl): R = sqrt(kappa/(2 gamma)), F^z = 2 gamma, F^phi = 0 and the
#   holding force 2 pi R F^z = 2 pi sqrt(2 kappa gamma) — where the review prints 4 pi gamma, which
#   is not a force (an erratum found by symgeom's audit).
#
# Expected runtime: about 8 s (CPU time; the wall time is longer on a busy machine).
#
# Run: `python derivations/07_guven_stress.py` (repository root, symgeom installed or `PYTHONPATH=.`),
# or `jupytext --to notebook derivations/07_guven_stress.py && jupyter lab`.

# %%
import numpy as np
import sympy as sp

from symgeom.algebra import normal, prove_zero
from symgeom.geometry import charts
from symgeom.jets import InverseSymbol, RootSymbol, jet, jets_of, unknown
from symgeom.linearize import Perturbation
from symgeom.mechanics import energies as en
from symgeom.mechanics.membrane import (MembraneMechanics, ou_yang_helfrich_force, review_bending_force,
                                        review_bending_stress, review_soap_force, tether)
from symgeom.notebook import pyplot, show

plt = pyplot()

kappa, kappabar, gamma, c0 = sp.symbols("kappa kappabar gamma c_0")

# %% [markdown]
# ## 1. The energy density and Guven's tensors
#
# An `Energy` is written in chart-free *placeholders* g_11, g_12, g_22, K_11, K_12, K_22
# (`en.MEAN_CURVATURE` is g^ab K_ab/2). Its derivatives use the symmetric convention
# delta E = sum over all (a, b) of (dE/dg_ab) delta g_ab (docs/conventions.md).
# For readability we display them in orthogonal coordinates (g_12 = K_12 = 0).

# %%
E = en.helfrich(kappa, kappabar)
diag = {en.g12: 0, en.K12: 0}
show(sp.factor(E.density.subs(diag)), "E (g_12 = K_12 = 0)")
show(E.T.subs(diag).applyfunc(sp.factor), "T^ab")
show(E.E_K.subs(diag).applyfunc(sp.factor), "E^ab")
# eq. Tab: both printed forms of T^ab agree, g^ab E + 2 dE/dg_ab = (2/sqrt g) d(sqrt g E)/dg_ab
assert all(r == 0 for r in E.check_tab_forms())
# E^ab = 2 kappa H g^ab + kappabar (2H g^ab - K^ab), K^ab = g^ac K_cd g^db (any metric)
gi, H_ = en.INVERSE_METRIC, en.MEAN_CURVATURE
E_closed = 2 * kappa * H_ * gi + kappabar * (2 * H_ * gi - gi * en.CURVATURE * gi)
assert (E.E_K - E_closed).applyfunc(sp.cancel) == sp.zeros(2, 2)

# %% [markdown]
# ## 2. The bending stress and force on a Monge patch
#
# `MembraneMechanics(surface, energy)` puts the placeholders on a chart and computes F^a and
# f = nabla_a F^a exactly (on charts without a closed-form sqrt(g), in an exact polynomial ring of
# the jets, `sqrtg` and `ginv`). We compare with the review's closed forms (eqs. Fabend, fmembrane).

# %%
S = charts.monge()
bend = MembraneMechanics(S, en.helfrich(kappa, kappabar=0))
F_review = review_bending_stress(S, kappa)
assert all(prove_zero(bend.stress[a] - F_review[a]).proved for a in range(2))
print("Guven's stress of (kappa/2)(2H)^2 = eq. Fabend: proved on the Monge patch")

f = bend.force
assert prove_zero(f.vector - review_bending_force(S, kappa)).proved
assert all(prove_zero(ft).proved for ft in f.tangential)          # no tangential bending force
print("f_bend = -2 kappa (nabla^2 H + 2H^3 - 2HK) n (eq. fmembrane): proved; tangential part = 0")
print("number of operations in n . f_bend on the Monge patch:", sp.count_ops(f.normal))

# %% [markdown]
# The exact normal force is long (it is the full nonlinear fourth-order operator on h). To lowest
# order in h it is -kappa nabla^4 h (used for the ripple, notebook 09). `Perturbation` scales the jets
# of h by eps and takes the exact O(eps) Taylor coefficient — here of H, which is (h_xx + h_yy)/2.
# For the long force we use the same idea directly on its polynomial form: since
# g = 1 + h_x^2 + h_y^2, sqrtg and ginv are 1 + O(h^2), so the O(h) part is the eps^1 coefficient
# with sqrtg = ginv = 1.

# %%
x, y = S.coords
h = unknown("h", x, y, real=True)
H_lin = Perturbation(("h",)).first_order(S.mean_curvature)
show(H_lin, "H to first order in h")
assert sp.expand(H_lin - (jet(h, x, x) + jet(h, y, y)) / 2) == 0
eps = sp.Symbol("epsilon")
fn_lin = sp.expand(f.normal.xreplace({j: eps * j for j in jets_of(f.normal)})).coeff(eps, 1)
fn_lin = fn_lin.xreplace({s: 1 for s in fn_lin.free_symbols if isinstance(s, (RootSymbol, InverseSymbol))})
show(fn_lin, "n . f_bend to first order in h")
assert sp.expand(fn_lin + kappa * (jet(h, x, x, x, x) + 2 * jet(h, x, x, y, y) + jet(h, y, y, y, y))) == 0

# %% [markdown]
# ## 3. The Gaussian-curvature term
#
# kappabar int K dS is a topological invariant (Gauss–Bonnet), so it exerts no force — in fact
# Guven's stress of kappabar K vanishes identically, not just its divergence.

# %%
gauss = MembraneMechanics(S, en.Energy(kappabar * en.GAUSSIAN_CURVATURE, parameters=(kappabar,), name="gaussian"))
assert all(prove_zero(gauss.stress[a]).proved for a in range(2))
assert prove_zero(gauss.force.vector).proved
print("kappabar K: F^a = 0 identically (proved on the Monge patch)")

# %% [markdown]
# ## 4. The soap film: uniform and non-uniform tension
#
# E = gamma: F^a = gamma g^ab t_b (eq. soapstress) and f = 2 gamma H n + (d_a gamma) g^ab t_b
# (eq. fsoap). With `field=True`, gamma(x, y) is an unknown function: the tangential (Marangoni)
# force pulls towards higher tension.

# %%
for field in (False, True):
    film = MembraneMechanics(S, en.soap_film(gamma, field=field))
    gval = film.field_values.get(gamma, gamma)
    assert prove_zero(film.force.vector - review_soap_force(S, gval)).proved
    assert prove_zero(film.force.normal - 2 * gval * S.mean_curvature).proved
print("eq. fsoap proved with uniform gamma and with a tension field gamma(x, y)")
show(normal(film.force.tangential[0]), "f^x (tension field)")

# %% [markdown]
# ## 5. The shape equation
#
# With a pressure difference p = p_in - p_out across the membrane (n outward), force balance on a
# patch is p + n . f = 0. On a sphere the bending force vanishes (2H^3 - 2HK = 0, H constant), and
# the shape equation is Laplace's law p = 2 gamma / R. On a cylinder without tension it gives the
# base pressure of the tube of Sec. IV E: p_0 = -kappa/(2a^3).

# %%
p = sp.Symbol("p")
R = sp.Symbol("R", positive=True)
a = sp.Symbol("a", positive=True)
sphere_force = MembraneMechanics(charts.sphere(), en.helfrich(kappa, 0) + en.soap_film(gamma)).normal_force
p_sphere = sp.solve(p + sphere_force, p)[0]
show(p_sphere, "p (sphere)")
assert sp.simplify(p_sphere - 2 * gamma / R) == 0

cyl_force = MembraneMechanics(charts.cylinder(), en.helfrich(kappa, 0) + en.soap_film(gamma)).normal_force
show(sp.factor(cyl_force), "n . f (cylinder)")
p0 = sp.solve((p + cyl_force).subs(gamma, 0), p)[0]
show(p0, "p_0 (cylinder, gamma = 0)")
assert sp.simplify(p0 + kappa / (2 * a**3)) == 0

# %% [markdown]
# **Spontaneous curvature** (beyond the review): E = (kappa/2)(2H - c_0)^2. Its Guven force
# reproduces the Ou-Yang–Helfrich shape equation
# f = -kappa [2 nabla^2 H + (2H - c_0)(2H^2 + c_0 H - 2K)] n (PRL 59, 2486 (1987), in symgeom's
# sign conventions) — proved on the Monge patch in notebook 11, which generates a solver for it;
# here on the sphere, where both are constants. On a sphere, c_0 adds an effective tension
# kappa c_0^2/2 and a pressure 2 kappa c_0 / R^2 to Laplace's law.

# %%
Sph = charts.sphere()
spont = MembraneMechanics(Sph, en.spontaneous_curvature(kappa, c0))
assert prove_zero(spont.force.vector - ou_yang_helfrich_force(Sph, kappa, c0)).proved
fs = MembraneMechanics(charts.sphere(), en.spontaneous_curvature(kappa, c0) + en.soap_film(gamma)).normal_force
p_spont = sp.solve(p + fs, p)[0]
show(sp.expand(p_spont), "p (sphere, spontaneous curvature)")
assert sp.expand(p_spont - (2 * (gamma + kappa * c0**2 / 2) / R + 2 * kappa * c0 / R**2)) == 0

# %% [markdown]
# ## 6. The tether
#
# A tube of radius R pulled from a vesicle with E = gamma + (kappa/2)(2H)^2 (no pressure jump).
# `tether()` solves n . f = -gamma/R + kappa/(2R^3) = 0 and evaluates the force per length F^a p_a
# across a circle of constant z (F^z) and a line of constant phi (F^phi).

# %%
kp, gp = sp.symbols("kappa gamma", positive=True)
tt = tether(kp, gp)
show(tt.normal_force, "n . f")
show(tt.radius, "R_eq")
show(tt.F_z, "F^z . z_hat")
show(tt.F_phi, "F^phi . phi_hat")
show(tt.total_force, "2 pi R F^z (at R_eq)")
assert sp.simplify(tt.radius - sp.sqrt(kp / (2 * gp))) == 0
assert tt.F_z_eq == 2 * gp and tt.F_phi_eq == 0
assert all(sp.simplify(r) == 0 for r in tt.residual)          # F^z is along z_hat, F^phi along phi_hat
assert sp.simplify(tt.total_force - 2 * sp.pi * sp.sqrt(2 * kp * gp)) == 0

# %% [markdown]
# **Erratum.** The review says the force required to hold the tether is 4 pi gamma z_hat. But
# F^z = 2 gamma is a force per *length*; integrated around the circumference 2 pi R it gives
# 4 pi gamma R = 2 pi sqrt(2 kappa gamma) (twice the value 2 pi R gamma of a tube without bending
# stiffness). 4 pi gamma has the dimensions of a tension, not of a force: the ratio of the correct
# force to it is R, a length.

# %%
assert sp.simplify(tt.total_force / (4 * sp.pi * gp) - tt.radius) == 0
print("holding force / (4 pi gamma) = R_eq: the printed 4 pi gamma lacks a factor R")

# %%
if plt is not None:
    Rs = np.linspace(0.3, 3.0, 200)
    Fz = sp.lambdify(tt.R, tt.F_z.subs({kp: 1, gp: 1}), "numpy")
    Fp = sp.lambdify(tt.R, tt.F_phi.subs({kp: 1, gp: 1}), "numpy")
    fig, ax = plt.subplots(figsize=(6, 3.2))
    ax.plot(Rs, Fz(Rs), label=r"$F^z\cdot\hat z$")
    ax.plot(Rs, Fp(Rs), label=r"$F^\varphi\cdot\hat\varphi$")
    ax.axvline(float(tt.radius.subs({kp: 1, gp: 1})), color="k", ls=":", label=r"$R=\sqrt{\kappa/2\gamma}$")
    ax.axhline(0, color="k", lw=0.5)
    ax.set_ylim(-3, 6)
    ax.set_xlabel(r"tube radius $R$ ($\kappa=\gamma=1$)")
    ax.set_ylabel("force per length")
    ax.legend()
    ax.set_title("Tether: F^phi vanishes and F^z = 2 gamma at equilibrium")
    fig.tight_layout()
    plt.show()

# %% [markdown]
# The same identities on the surface of revolution, the generic chart r(u, v) and the explicit
# charts are in the catalogue: `python -m symgeom verify --identity f-bend` (also `f-bend-stress`,
# `kbar-divergence-free`, `soap-film`, `stretching-force`, `spontaneous-shape-eq`,
# `direct-variation`, which checks f against the Euler–Lagrange derivative of the energy).

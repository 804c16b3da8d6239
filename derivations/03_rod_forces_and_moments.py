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
# # 03 — Energies, forces and moments of rods (Sec. III B, C)
#
# What this notebook derives and proves by the principle of virtual work, with
# `symgeom.mechanics.planar`, `symgeom.mechanics.rod` and `symgeom.mechanics.rod_variation`:
#
# * the warm-up: a closed planar curve with line tension γ enclosing a fixed area (a 2-D droplet,
#   eqs. dE2d, deltads): its force per length f = (γκ + p) N and the circle as its equilibrium;
# * the rod energy E = ∫ 𝓔(Ω_1, Ω_2, Ω_3) ds (eqs. genE, st_rodE) and the chain of eqs. dchi1,
#   deltachi1–2, MdOm1–MdOm3, fdr3 and dEtotrod, ending in the moment balance m d_3 = M' + d_3 × F
#   (eq. mombal) with its boundary conditions — for any energy, e.g. Kirchhoff's;
# * the Kirchhoff moment M = A d_3 × d_3' + C Ω_3 d_3 (eq. Melas) and force
#   F = −A r''' + C Ω_3 r' × r'' + Λ r' (eq. F), and a worked example: the helix in equilibrium;
# * the compatibility relations of Sec. III C: ∂_t d_a = ω × d_a (eq. ddt),
#   ∂_t Ω = ω' + ω × Ω (eq. dOmisomprime), the twist equation (eq. fortwist) and its centerline
#   form (eq. compatibility).
#
# Every identity is proved as an exact symbolic zero (`symgeom.algebra.prove_zero`) on a generic
# director frame: the columns of R_z(φ) R_y(θ) R_z(ψ) with three unknown Euler angles of s (and t).
#
# Expected runtime: about 7 s (CPU time; the wall time is longer on a busy machine).
#
# Run it as a script, `python derivations/03_rod_forces_and_moments.py` (from the repository root,
# with symgeom installed or `PYTHONPATH=.`), or as a notebook:
# `jupytext --to notebook derivations/03_rod_forces_and_moments.py && jupyter lab`
# (Jupyter with the jupytext extension opens the `.py` file directly).

# %%
import sympy as sp

from symgeom.algebra import prove_zero
from symgeom.mechanics.planar import circle_equilibrium_residuals, line_tension_virtual_work
from symgeom.geometry.surface import cross, dot
from symgeom.jets import unknown
from symgeom.mechanics.rod import (OMEGA, RodStatics, curved_rod, euler_frame, kirchhoff, kirchhoff_force,
                                   kirchhoff_moment, reduce_trig)
from symgeom.mechanics.rod_motion import compatibility_residuals, rft_body_equations, rft_equations
from symgeom.mechanics.rod_variation import DirectorVariation, virtual_work
from symgeom.notebook import show


def proved(residuals):
    """All residuals exact zeros (frame identities are first reduced modulo sin^2 + cos^2 = 1)."""
    return all(prove_zero(reduce_trig(r)).proved for r in residuals)


# %% [markdown]
# ## 1. Warm-up: the two-dimensional droplet (eqs. dE2d, deltads)
#
# A closed curve r(u) = (X(u), Y(u)) in a general parameter u (a variation stretches it, so u
# cannot stay arclength), energy E = γ ∫ ds, enclosed area fixed by a multiplier p. symgeom varies
# r → r + e δr, differentiates in e, and splits the integrand of δE_tot = δE + ∫ f·δr ds − p δA
# exactly into a total u-derivative plus δr·(bulk). Proved for an arbitrary curve: δ ds = r'·(δr)' ds
# (eq. deltads) and f = (γκ + p) N, with N the outward normal and T' = κN (a circle of radius R has
# κ = −1/R in this convention).

# %%
lt = line_tension_virtual_work()
assert prove_zero(lt.residual).proved                    # integrand = boundary_u + dr . bulk
assert prove_zero(lt.deltads_residual).proved            # eq. deltads
assert prove_zero(lt.force_residual).proved              # f = (gamma kappa + p) N
assert all(prove_zero(r).proved for r in circle_equilibrium_residuals())
print("droplet: f = (gamma kappa + p) N proved; f = 0 <=> constant curvature <=> a circle, p = gamma/R")

# %% [markdown]
# A convention note checked along the way (see the `planar` module docstring): with the review's own
# −p δA and N pointing to the centre of curvature the force is (γκ − p)N, so the printed (γκ + p)N
# needs the outward N. Either way p = p_inside − p_outside = γ/R (Young–Laplace).
#
# ## 2. The rod energy and its moments (eqs. genE, st_rodE)
#
# The energy density depends on the strains only; the constitutive law M_a = ∂𝓔/∂Ω_a comes out of
# the variation below. The Kirchhoff rod (eq. st_rodE), and, beyond the review, an anisotropic rod
# with intrinsic curvature and twist:

# %%
kir, cur = kirchhoff(), curved_rod()
show(kir.density, "E (Kirchhoff)")
show(sp.Matrix(kir.moments).T, "(M_1, M_2, M_3)")
show(cur.density, "E (curved, anisotropic)")
A, C = kir.moduli
assert kir.moments == (A * OMEGA[0], A * OMEGA[1], C * OMEGA[2])

# %% [markdown]
# ## 3. Virtual work, step by step
#
# A variation that does not stretch the rod rotates the directors, δd_a = ε × d_a with
# ε = δχ_a d_a (notebook 02 proved δΩ = ε' + ε × Ω, eq. vecdOm, and its components). The pieces:
#
# * δχ_1 = δd_2·d_3 (eq. dchi1, and cyclic); the centerline moves with (δr)' = δd_3, so
#   δχ_1 = −d_2·(δr)', δχ_2 = d_1·(δr)' (eqs. deltachi1–2) and d_3·(δr)' = 0 (no stretching);
# * M_a δΩ_a = M_a δχ_a' + M·Ω×ε = (M_a δχ_a)' − M_a'δχ_a − ε·Ω×M = (M_a δχ_a)' − M'·ε
#   (eqs. MdOm1–MdOm3) for arbitrary moments M_a(s);
# * F'·δr = (F·δr)' − F·δr' = (F·δr)' − ε·d_3×F (eq. fdr3) for an arbitrary force F(s).

# %%
var = DirectorVariation(euler_frame(t=None))
assert proved(var.deltachi_residuals)
assert proved(var.MdOm_residuals)
assert proved(var.fdr3_residuals)
print("eqs. dchi1, deltachi1-2, MdOm1-MdOm3, fdr3: proved on the generic frame")

# %% [markdown]
# Putting them together (eq. dEtotrod): δE is computed directly as d/de of E(Ω(R_e)) — so the
# moments M_a = ∂𝓔/∂Ω_a appear by the chain rule, they are not assumed — and symgeom proves
#
# δE + F'·δr + m δχ_3 = (M·ε + F·δr)' + ε·(m d_3 − M' − d_3 × F),
#
# for the Kirchhoff energy and for the curved anisotropic one. Arbitrary ε in the bulk gives the
# moment balance m d_3 = M' + d_3 × F (eq. mombal); the boundary terms give F(L) = F_ext(L),
# F(0) = −F_ext(0), M(L) = M_ext(L), M(0) = −M_ext(0).

# %%
for energy in (kir, cur):
    vw = virtual_work(energy, var.frame)
    assert proved([vw.residual]), energy.name
    # the moment appearing in the boundary term is M = (dE/dOmega_a) d_a
    comps = var.frame.components(vw.moment)
    assert proved([c - m for c, m in zip(comps, energy.moments_at(var.frame.strains))])
    print(f"{energy.name}: delta E_tot = boundary' + eps . (m d_3 - M' - d_3 x F) proved")
bc = vw.boundary_conditions
show(bc["L"]["delta r"].T, "coefficient of delta r(L): F(L) - F_ext(L)")

# %% [markdown]
# ## 4. The Kirchhoff moment and force (eqs. Melas, F)
#
# For eq. st_rodE the moment is M = A(Ω_1 d_1 + Ω_2 d_2) + C Ω_3 d_3 = A d_3 × d_3' + C Ω_3 d_3
# (eq. Melas). The transverse part of eq. mombal then fixes the transverse force, and
# F = −A r''' + C Ω_3 r' × r'' + Λ r' (eq. F) solves it for every Λ; the tangential part gives the
# twisting moment m = C Ω_3'. Since −A r''' has the tangential part A κ² r', the review's Λ is
# F·d_3 − A κ². All proved on the generic frame:

# %%
st = RodStatics(kir, euler_frame(t=None))     # M = M_a d_a, F = d_3 x M' + Lambda_F d_3, m = d_3 . M'
frame = st.frame
d1, d2, d3 = frame.directors
M_melas = kirchhoff_moment(frame, A, C)                       # eq. Melas
Lam = unknown("Lambda", frame.s)
F_eqF = kirchhoff_force(frame, A, C, Lam)                     # eq. F
balance = frame.ds(M_melas) + sp.Matrix(cross(d3, F_eqF))    # M' + d_3 x F
assert proved(list(st.moment_balance_residual))               # eq. mombal, general solution
assert proved(list(st.moment - M_melas))                      # M_a d_a = A d_3 x d_3' + C Omega_3 d_3
assert proved([dot(balance, d1), dot(balance, d2)])           # eq. F solves the transverse balance
assert proved([dot(balance, d3) - C * frame.ds(frame.strains[2])])            # m = C Omega_3'
assert proved(list(F_eqF - st.force.xreplace({st.tension: Lam + A * frame.curvature_squared})))
print("eqs. Melas, F and mombal (m = C Omega_3', Lambda_F = Lambda + A kappa^2): proved")

# %% [markdown]
# In the components of the centerline r = (x, y, z)(s) (as derived for the equations of motion of
# notebook 04), eq. F reads:

# %%
eqs = rft_equations(kir)
show(eqs.force[0], "F_x")
r1, r2, r3 = eqs.r[1], eqs.r[2], eqs.r[3]
assert sp.expand(eqs.force - (-A * r3 + eqs.Omega3 * C * r1.cross(r2) + eqs.Lambda * r1)) == sp.zeros(3, 1)

# %% [markdown]
# **Worked example: Kirchhoff's helix.** Every vector X = X_a d_a can be handled by its body
# components, with (X_a d_a)' = (X_a' + (Ω × X)_a) d_a. For constant strains Ω = (0, κ₀, τ₀) — a
# helix of curvature κ₀ and torsion τ₀ (notebook 02) — the force F = d_3 × M' + Λ_F d_3 is
# constant in the body frame, and the force per length f = F' vanishes exactly when
# Λ_F = (C − A) τ₀²: the helix is an equilibrium, held by the end force
# F = (C − A) κ₀ τ₀ d_2 + (C − A) τ₀² d_3 (a force along the helix axis, since the axis is
# along κ₀ d_2 + τ₀ d_3). In the review's tension of eq. F this is Λ = Λ_F − Aκ₀² = (C − A)τ₀² − Aκ₀².

# %%
body = rft_body_equations(kir)
s = body.s
k0, t0 = sp.symbols("kappa_0 tau_0", real=True)
LamF = sp.Symbol("Lambda_F", real=True)
const = {}
for w, val in zip(body.strains, (0, k0, t0)):
    const[w] = val
    const.update({w.shift(s, k): 0 for k in range(1, 5)})
const.update({body.tension: LamF, body.tension.shift(s): 0, body.tension.shift(s, 2): 0})
F_helix = sp.Matrix([sp.factor(c.xreplace(const)) for c in body.force])
f_helix = sp.Matrix([sp.factor(c.xreplace(const)) for c in body.elastic_force])
show(F_helix.T, "F (body components)")
show(f_helix.T, "f = F' (body components)")
Lam_eq = sp.solve(f_helix[0], LamF)
assert Lam_eq == [(C - A) * t0**2] and f_helix[1] == 0 and f_helix[2] == 0
F_eq = F_helix.subs(LamF, Lam_eq[0])
assert sp.simplify(F_eq[0]) == 0 and sp.Matrix([0, k0, t0]).cross(F_eq).applyfunc(sp.expand) == sp.zeros(3, 1)

# %% [markdown]
# ## 5. Compatibility relations (Sec. III C)
#
# Interpreting the variation as the motion over a time δt, with ω = ε/δt: ∂_t d_a = ω × d_a
# (eq. ddt) and ∂_t Ω = ω' + ω × Ω (eq. dOmisomprime); in components (the same basis effect as in
# eqs. dO1–dO3) ∂_t Ω_a = ω_a' + (Ω × ω)_a, whose third component is eq. fortwist,
# ∂_t Ω_3 = ω_3' + Ω_1 ω_2 − Ω_2 ω_1. With d_3 = r' and s, t independent (an inextensible rod)
# the source term becomes r' × r''·(∂_t r)' (eq. compatibility). Proved on the generic frame of
# (s, t), with ω = (1/2) Σ_a d_a × ∂_t d_a:

# %%
compat = compatibility_residuals(euler_frame())
for label in ("ddt", "dOmisomprime", "dOmisomprime-components", "fortwist", "compatibility"):
    assert proved(compat[label]), label
    print(f"  eq. {label}: proved")

# %% [markdown]
# **Summary.** The principle of virtual work, carried out exactly on a generic frame, yields the
# constitutive law M_a = ∂𝓔/∂Ω_a, the moment balance (eq. mombal) with its boundary conditions,
# eqs. Melas and F, and — with the compatibility relations — the twist equation used in
# notebook 04. The same identities are in the catalogue:
# `python -m symgeom verify --identity rod-virtual-work --identity rod-compatibility`.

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
# # 02 — Rod kinematics: curves, director frames and strains (Sec. III A)
#
# What this notebook derives and proves, with `symgeom.geometry.curve` and
# `symgeom.geometry.frames` (and the variation of `symgeom.mechanics.rod_variation`):
#
# * the arclength element (eq. ds1d), the Frenet–Serret frame and eqs. dN, dB, dT — proved on a
#   generic curve r = (X(ξ), Y(ξ), Z(ξ)) with three unknown functions;
# * director frames d_a, the strain vector Ω with d_a' = Ω × d_a (eq. Omstrain) and its
#   components Ω_1 = d_2'·d_3 (and cyclic), on a generic frame of three Euler angles;
# * the comparison with the Frenet frame: κ² = Ω_1² + Ω_2² and Ω_3 = ψ' + τ; the twist-free
#   Bishop frame;
# * the variation of the strains under a rotation of the frame, δΩ = ε' + ε × Ω (eq. vecdOm) and
#   its components (eqs. dO1–dO3), from Sec. III B, with the one ordering that is *not* true;
# * the review's circle-and-helix example (Fig. circlehelix, paths of the tip of d_1) and
#   symgeom's finding that the printed Ω_circle is a helix, not a circle; a 3-D plot.
#
# Every "proved" is an exact symbolic zero (`symgeom.algebra.prove_zero`).
#
# Expected runtime: about 6 s (CPU time; the wall time is longer on a busy machine).
#
# Run it as a script, `python derivations/02_rod_kinematics.py` (from the repository root, with
# symgeom installed or `PYTHONPATH=.`), or as a notebook:
# `jupytext --to notebook derivations/02_rod_kinematics.py && jupyter lab`
# (Jupyter with the jupytext extension opens the `.py` file directly).

# %%
import numpy as np
import sympy as sp

from symgeom.algebra import prove_zero
from symgeom.geometry import curve as cv
from symgeom.geometry import frames as fr
from symgeom.geometry.surface import dot
from symgeom.jets import unknown
from symgeom.mechanics.rod import euler_frame as rod_euler_frame
from symgeom.mechanics.rod import reduce_trig
from symgeom.mechanics.rod_variation import DirectorVariation
from symgeom.notebook import pyplot, show

plt = pyplot()


def proved(residuals):
    """All residuals exact zeros (frame identities are first reduced modulo sin^2 + cos^2 = 1)."""
    return all(prove_zero(reduce_trig(r)).proved for r in residuals)


# %% [markdown]
# ## 1. Space curves and the Frenet–Serret frame
#
# A `Curve` is an immutable value built from r(ξ) in any parameter ξ; every quantity is a cached
# property and ' = d/ds = |r_ξ|⁻¹ d/dξ (eq. ds1d). The helix r = (a cos t, a sin t, b t):

# %%
H = cv.helix()
a, b = sp.symbols("a b", positive=True)
show(H.speed.square, "|r_t|^2 = (ds/dt)^2")
show(H.curvature.subs(H.speed, sp.sqrt(H.speed.square)), "kappa")
show(H.torsion.subs(H.speed, sp.sqrt(H.speed.square)), "tau")
assert prove_zero(H.curvature - a / (a**2 + b**2)).proved
assert prove_zero(H.torsion - b / (a**2 + b**2)).proved

# %% [markdown]
# The Frenet frame turns with the Darboux vector τT + κB (T' = Ω × T, N' = Ω × N, B' = Ω × B, the
# Frenet analogue of eq. Omstrain). For the helix it is constant, ẑ/√(a² + b²): along the axis.

# %%
show(H.darboux.T.subs(H.speed, sp.sqrt(H.speed.square)).applyfunc(sp.simplify), "tau T + kappa B (helix)")
assert prove_zero(H.darboux - sp.Matrix([0, 0, 1 / H.speed])).proved

# %% [markdown]
# On the *generic* curve the square roots |r_ξ| and |r_ξ × r_ξξ| stay symbols (`speed`, `wcross`)
# whose squares are polynomials in the jets X_s, Y_ss, ...; the Frenet–Serret equations
# N' = τB − κT, B' = −τN, T' = κN (eqs. dN, dB, dT) and the orthonormality of (T, N, B) are then
# polynomial identities, proved exactly:

# %%
G = cv.generic_curve()
show(G.curvature, "kappa (generic curve)")
show(G.torsion, "tau (generic curve)")
for label, res in G.frenet_serret_residuals.items():
    assert prove_zero(res).proved, label
assert all(prove_zero(r).proved for r in G.frame_residuals)
print("eqs. dT, dN, dB and the orthonormality of (T, N, B): proved for every curve")

# %% [markdown]
# ## 2. Director frames and the strain vector Ω
#
# The rod's cross-section carries an orthonormal frame d_1, d_2, d_3 = d_1 × d_2 with d_3 = r'
# (unshearable). Any such frame is a rotation: its directors are the columns of
# R_z(φ) R_y(θ) R_z(ψ) with three unknown Euler angles of arclength. The strains
# Ω_1 = d_2'·d_3, Ω_2 = d_3'·d_1, Ω_3 = d_1'·d_2 then come out as the body angular velocity:

# %%
E = fr.euler_frame("ZYZ")
phi, theta, psi = E.angles
for i, O in enumerate(fr.euler_strains(phi, theta, psi, convention="ZYZ"), 1):
    show(O, f"Omega_{i}")
assert proved(E.orthonormality_residuals)
assert proved(E.strain_residuals)                                # d_a' = Omega x d_a  (eq. Omstrain)
assert proved([o - e for o, e in zip(E.strains, fr.euler_strains(phi, theta, psi, convention="ZYZ"))])
print("eq. Omstrain with Omega = Omega_a d_a: proved for every frame")

# %% [markdown]
# ## 3. Material frame against the Frenet frame
#
# Write the material frame of a curve as the Frenet pair (N, B) turned by an angle ψ(s) about T,
# with d_2·N = cos ψ (Fig. FSandMaterial): d_2 = cos ψ N + sin ψ B, d_1 = sin ψ N − cos ψ B. On the
# generic curve with an unknown ψ the review's statements κ² = Ω_1² + Ω_2² and Ω_3 = ψ' + τ hold
# exactly, with Ω_1 = −κ cos ψ, Ω_2 = κ sin ψ:

# %%
M = fr.frenet_frame(G)
O1, O2, O3 = M.strains
k_, t_ = G.curvature, G.torsion
assert prove_zero(O1 + k_ * sp.cos(M.psi)).proved and prove_zero(O2 - k_ * sp.sin(M.psi)).proved
assert prove_zero(k_**2 - (O1**2 + O2**2)).proved
assert prove_zero(O3 - M.prime(M.psi) - t_).proved
assert prove_zero(dot(M.d2, G.normal) - sp.cos(M.psi)).proved
show(M.prime(M.psi), "psi' (psi_s / |r_s|)")
print("kappa^2 = Omega_1^2 + Omega_2^2 and Omega_3 = psi' + tau: proved")

# %% [markdown]
# Choosing ψ' = −τ makes Ω_3 = 0: the twist-free Bishop ("natural") frame, which, unlike N and B,
# stays defined where κ = 0.

# %%
Bf = fr.bishop_frame(G)
assert prove_zero(Bf.strains[2]).proved
assert prove_zero(dot(Bf.derivatives[1], Bf.d1)).proved     # d_2' has no d_1 component
print("Bishop frame: Omega_3 = 0 proved")

# %% [markdown]
# ## 4. Varying the frame: eqs. vecdOm and dO1–dO3
#
# Rotate every director by a small angle, δd_a = ε × d_a with ε = δχ_a d_a (δχ_a three unknown
# functions). symgeom realises this as the family R + e[ε]_× R and differentiates in e, with
# arclength fixed (δ ds = 0, eq. dsiszero, so δ commutes with d/ds). Then, on the generic frame,
# δΩ = ε' + ε × Ω (eq. vecdOm), where both sides vary/differentiate the basis vectors too:

# %%
var = DirectorVariation(rod_euler_frame(t=None))
assert proved(var.vecdOm_residual)
print("eq. vecdOm: proved")

# %% [markdown]
# In components the basis effects cancel and δΩ_a = δχ_a' + (Ω × ε)_a (eqs. dO1–dO3, as printed):
# the component form carries Ω × ε, i.e. *minus* the components of the ε × Ω of eq. vecdOm. The
# naive reading δΩ_a = δχ_a' + (ε × Ω)_a is false, and symgeom says so:

# %%
assert proved(var.components_residuals)
naive = var.component_formula("eps x Omega")
status = [prove_zero(reduce_trig(var.delta_strains[i] - naive[i])).status for i in range(3)]
print("dO1-dO3 (Omega x eps): proved;  with eps x Omega instead:", status)
assert status == ["failed"] * 3

# %% [markdown]
# ## 5. The circle and the helix (Fig. circlehelix)
#
# The review gives two rods with curvature 1/R and twist Ω_3 = 1/R:
#
# Ω_circle = (1/R)[cos(s/R) d_1 + sin(s/R) d_2 + d_3] ("a rod bent into a circle"),
# Ω_helix = (1/R)(d_2 + d_3) (a helix).
#
# Turning d_1, d_2 by χ(s) about d_3 maps the strains to R_z(−χ)Ω + χ' e_3 (proved for a generic
# frame and a generic χ). With χ = −s/R the printed Ω_circle becomes the *constant* strain
# (1/R, 0, 2/R): a rod of constant strains is a helix, here of curvature 1/R and torsion 2/R.

# %%
chi = unknown("chi", E.parameter, real=True)
turned = fr.rotated_about_d3(E, chi)
expect = fr.rotation_z(-chi) * sp.Matrix(E.strains) + sp.Matrix([0, 0, chi.shift(E.parameter)])
assert proved(list(sp.Matrix(turned.strains) - expect))

s = sp.Symbol("s", real=True)
R = sp.Symbol("R", positive=True)
omega_printed = sp.Matrix([sp.cos(s / R), sp.sin(s / R), 1]) / R
omega_fixed = sp.Matrix([sp.cos(s / R), -sp.sin(s / R), 1]) / R
for om, chi_, const in ((omega_printed, -s / R, (1 / R, 0, 2 / R)), (omega_fixed, s / R, (1 / R, 0, 0))):
    back = fr.rotation_z(-chi_) * sp.Matrix(const) + sp.Matrix([0, 0, sp.diff(chi_, s)])
    assert prove_zero(om - back).proved
show(omega_printed.T, "Omega_circle (printed)")
show(sp.Matrix([1 / R, 0, 2 / R]).T, "... = constant strains after chi = -s/R")
helix_of_circle = cv.helix(R / 5, 2 * R / 5)
assert prove_zero(helix_of_circle.curvature - 1 / R).proved and prove_zero(helix_of_circle.torsion - 2 / R).proved
print("printed Omega_circle: a helix of radius R/5, rise 2R/5 per radian (kappa = 1/R, tau = 2/R)")

# %% [markdown]
# So the printed Ω_circle is a helix of radius R/5 and pitch 4πR/5. Flipping the sign of the d_2
# component, Ω = (1/R)[cos(s/R) d_1 − sin(s/R) d_2 + d_3], gives the constant strain (1/R, 0, 0)
# after χ = s/R: the closed circle of radius R, with twist 1/R as the caption intends.
#
# Numerically: `frames.reconstruct` integrates d_a' = Ω × d_a, r' = d_3 (a fourth-order Magnus
# integrator on SE(3)). A helix of curvature κ and torsion τ repeats itself, shifted along its axis
# by one pitch, after the arclength 2π/√(κ² + τ²). We check this, and measure radius and pitch,
# directly on the reconstructed centerlines (R = 1).

# %%
Rn = 1.0


def helix_check(strains, kappa, tau, turns=2):
    """Reconstruct; return (measured radius, pitch, max deviation from a helix) over ``turns`` turns."""
    per_turn = 2 * np.pi / np.hypot(kappa, tau)
    m = 400                                                   # grid points per turn
    rec = fr.reconstruct(strains, turns * per_turn, parameter=s,
                         options=fr.ReconstructionOptions(step=per_turn / m))
    shift = rec.r[m:] - rec.r[:-m]                            # r(s + one turn) - r(s)
    pitch_vec = shift.mean(axis=0)
    axis = pitch_vec / np.linalg.norm(pitch_vec)
    one_turn = rec.r[:m] - np.outer(rec.r[:m] @ axis, axis)   # projection on the plane normal to the axis
    radii = np.linalg.norm(one_turn - one_turn.mean(axis=0), axis=1)
    dev = max(np.abs(shift - pitch_vec).max(), radii.max() - radii.min(), rec.orthonormality_error)
    return radii.mean(), np.linalg.norm(pitch_vec), dev


k_num = {"printed Omega_circle": ([sp.cos(s / Rn) / Rn, sp.sin(s / Rn) / Rn, 1 / Rn], 1 / Rn, 2 / Rn),
         "Omega_helix": ([0, 1 / Rn, 1 / Rn], 1 / Rn, 1 / Rn)}
for name, (om, kap, tor) in k_num.items():
    rad, pitch, dev = helix_check(om, kap, tor)
    expect_h = fr.helix_parameters(kap, tor)
    print(f"  {name:22s} radius {rad:.10f} (R/5 = 0.2, R/2 = 0.5), pitch {pitch:.10f}, "
          f"deviation from a helix {dev:.1e}")
    assert abs(rad - expect_h["radius"]) < 1e-8 and abs(pitch - expect_h["pitch"]) < 1e-8 and dev < 1e-8
assert abs(fr.helix_parameters(1 / Rn, 2 / Rn)["radius"] - Rn / 5) < 1e-15
assert abs(fr.helix_parameters(1 / Rn, 2 / Rn)["pitch"] - 4 * np.pi * Rn / 5) < 1e-15

# %% [markdown]
# The corrected Ω_circle closes after one circumference 2πR, and every point is at distance R from
# the centre, in a plane:

# %%
paths_fixed = fr.circlehelix_paths(Rn, corrected=True)
paths_printed = fr.circlehelix_paths(Rn, corrected=False)
rc = paths_fixed["circle"]["r"]
centre = rc[:-1].mean(axis=0)
plane = np.linalg.svd(rc - centre, compute_uv=False)
closure = np.abs(rc[-1] - rc[0]).max()
radius_c = np.linalg.norm(rc - centre, axis=1)
print(f"corrected circle: |r(2 pi R) - r(0)| = {closure:.1e}, radius {radius_c.mean():.12f}, "
      f"out-of-plane singular value {plane[-1]:.1e}")
assert closure < 1e-10 and np.allclose(radius_c, Rn, atol=1e-10) and plane[-1] < 1e-9
gap = np.linalg.norm(paths_printed["circle"]["r"][-1] - paths_printed["circle"]["r"][0])
print(f"printed Omega_circle: |r(2 pi R) - r(0)| = {gap:.3f} (not closed)")
assert gap > 0.1

# %% [markdown]
# The figure: centerline (grey) and the path of the tip of d_1 (black), as in Fig. circlehelix,
# for the printed Ω_circle, the corrected one, and Ω_helix. Both corrected rods have the same
# curvature and the same twist Ω_3 = 1/R: relative to a twist-free (Bishop) frame, d_1 turns once
# about the centerline per 2πR of length.

# %%
if plt is not None:
    fig = plt.figure(figsize=(11, 4))
    panels = (("printed $\\Omega_\\mathrm{circle}$: a helix", paths_printed["circle"]),
              ("corrected $\\Omega_\\mathrm{circle}$: a circle", paths_fixed["circle"]),
              ("$\\Omega_\\mathrm{helix}$", paths_fixed["helix"]))
    for i, (title, p) in enumerate(panels, 1):
        ax = fig.add_subplot(1, 3, i, projection="3d")
        ax.plot(*p["r"].T, color="0.6", lw=3)
        ax.plot(*p["tip"].T, color="k", lw=1)
        ax.set_title(title, fontsize=10)
        lo, hi = np.min(p["tip"], axis=0), np.max(p["tip"], axis=0)
        mid, half = (lo + hi) / 2, (hi - lo).max() / 2
        ax.set_xlim(mid[0] - half, mid[0] + half)
        ax.set_ylim(mid[1] - half, mid[1] + half)
        ax.set_zlim(mid[2] - half, mid[2] + half)
    fig.tight_layout()
    plt.show()

# %% [markdown]
# **Summary.** The Frenet–Serret equations, eq. Omstrain, κ² = Ω_1² + Ω_2², Ω_3 = ψ' + τ and
# eqs. vecdOm, dO1–dO3 are identities proved for every curve and frame. The printed Ω_circle is a
# helix (radius R/5, pitch 4πR/5); with the sign of its d_2 component flipped it is the closed
# circle of the figure. The same facts are catalogued as identities:
# `python -m symgeom verify --identity frame-rotation --identity rod-reconstruction`.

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
# # 01 — Characteristic length and time scales (Sec. II)
#
# What this notebook works through, with `symgeom.mechanics.scales` (the estimates, in SI units)
# and `symgeom.units` (dimensional homogeneity of equations):
#
# * the persistence length of a filament and of a membrane (Sec. II A: eqs. membenden, Equadratic,
#   hamp, qint), with three slips of the printed text found by dimensional analysis and by redoing
#   the integral: l_p ~ A/(k_B T), not k_B T/A; the bending modulus missing from eq. hamp; the
#   labels q_min and q_max swapped;
# * the relaxation times of stretching, bending and twisting of a filament (Sec. II B), each
#   re-derived from its scaling balance, and their later resistive-force-theory forms (Sec. III E);
# * the membrane times (Sec. II C: eqs. gpresvstress, lipconsscaling, bendrelaxtime), the review's
#   SOPC numbers and the Saffman–Delbrück length;
# * a plot of all the time scales against the size L.
#
# Expected runtime: about 2 s (CPU time; the wall time is longer on a busy machine).
#
# Run it as a script, `python derivations/01_timescales.py` (from the repository root, with
# symgeom installed or `PYTHONPATH=.`), or as a notebook:
# `jupytext --to notebook derivations/01_timescales.py && jupyter lab`
# (Jupyter with the jupytext extension opens the `.py` file directly).

# %%
import math

import numpy as np
import sympy as sp

from symgeom.mechanics import scales
from symgeom.mechanics.rod_motion import zeta_perp_slender, zeta_rot
from symgeom.notebook import pyplot, show
from symgeom.units import check_homogeneous, default_registry

plt = pyplot()

kT = scales.K_B * 300.0   # k_B T at room temperature, J

# %% [markdown]
# ## 1. Persistence length of a filament (Sec. II A)
#
# A filament of bending modulus A (energy x length) has the energy E = (A/2) ∫ ds/R². The review
# estimates the length l_p at which thermal fluctuations matter by equating k_B T with the energy
# of a filament of length l_p bent into an arc of one radian (R = l_p):

# %%
A, kBT, l_p, s = sp.symbols("A k_BT l_p s", positive=True)
E_arc = sp.integrate(A / 2 / l_p**2, (s, 0, l_p))      # (A/2) int_0^{l_p} ds / R^2 with R = l_p
lp_solved = sp.solve(sp.Eq(kBT, E_arc), l_p)[0]
show(E_arc, "E_arc")
show(lp_solved, "l_p")
assert sp.simplify(lp_solved - A / (2 * kBT)) == 0     # l_p ~ A/(k_B T), dropping the factor 2

# %% [markdown]
# The review prints "k_B T ~ A/l_p, or l_p ~ k_B T/A". The first relation is right, the second is
# not even a length: `check_homogeneous` names the offending term (Sec. III symbols: context "rod").

# %%
rod_units = default_registry("rod")
printed = check_homogeneous(sp.Eq(l_p, kBT / A), rod_units)
corrected = check_homogeneous(sp.Eq(l_p, A / kBT), rod_units)
print("printed   l_p ~ k_BT/A :", printed.message)
print("corrected l_p ~ A/k_BT :", corrected.message)
assert not printed.ok and corrected.ok and corrected.dimension.name == "length"

# %% [markdown]
# The same slip recurs in Sec. III F, where the *twist* persistence length is written k_B T/C; the
# twist modulus C has the dimension of A, so the length is C/(k_B T):

# %%
Ctw, l_t = sp.symbols("C l_t", positive=True)
twist_units = rod_units.with_(l_t="length")
assert not check_homogeneous(sp.Eq(l_t, kBT / Ctw), twist_units).ok
assert check_homogeneous(sp.Eq(l_t, Ctw / kBT), twist_units).ok

# %% [markdown]
# `scales.dimension_report()` reduces every estimate of Sec. II to SI base units (kg, m, s):

# %%
report = scales.dimension_report()
for name, unit in report.items():
    print(f"  {name:36s} {unit}")
assert str(report["l_p printed (kT/A)"]) == "1/meter" and str(report["l_p corrected (A/kT)"]) == "meter"
assert all(str(report[k]) == "second" for k in report if k.startswith("tau"))

# %% [markdown]
# Numbers: the persistence lengths the review quotes (DNA 50 nm, actin microns, microtubules and
# flagellar filaments millimetres) correspond to bending moduli A = l_p k_B T:

# %%
quoted = {"DNA": 50e-9, "actin": 10e-6, "microtubule": 5e-3}
for name, lp in quoted.items():
    A_val = lp * kT
    back = scales.persistence_length_filament(A_val, T=300.0)
    print(f"  {name:12s} l_p = {lp:8.1e} m   A = l_p k_B T = {A_val:.2e} J m")
    assert back.unit == "m" and math.isclose(back.value, lp, rel_tol=1e-12)

# %% [markdown]
# ## 2. Persistence length of a membrane (Sec. II A)
#
# Equipartition on the quadratic energy E = (κ/2) ∫ (∇²h)² (eq. Equadratic) in Fourier modes
# h = Σ_q e^{iq·x} h_q/L² gives the mean-square amplitude, then ⟨δn·δn⟩ as an integral over the
# annulus 2π/L < q < 2π/l_mol (eq. qint), and l_p where ⟨δn·δn⟩ = 1.
# `scales.membrane_persistence_derivation()` does this symbolically:

# %%
d = scales.membrane_persistence_derivation()
show(d["amplitude"], "<|h_q|^2>")
show(d["integrand"], "integrand of <dn.dn> in q")
show(d["dn2"], "<dn.dn>")
show(d["l_p"], "l_p")
kTs, kap, Ls, lm, q = sp.symbols("kT kappa L l_mol q", positive=True)
assert sp.simplify(d["amplitude"] - Ls**2 * kTs / (kap * q**4)) == 0
assert sp.simplify(d["l_p"] - lm * sp.exp(2 * sp.pi * kap / kTs)) == 0

# %% [markdown]
# Two slips of the printed text:
#
# * eq. hamp reads ⟨h_q h_q'⟩ = L² δ k_B T/q⁴ — the bending modulus is missing (h_q has the
#   dimension length³ with the review's Fourier convention; the κ reappears in eq. qint);
# * the text calls 2π/l_mol the *minimum* and 2π/L the *maximum* wavevector. The molecular cutoff
#   is the largest wavevector; integrated between the limits as labelled, ⟨δn·δn⟩ comes out negative.

# %%
sc_units = default_registry("scales")
h_q, Lq, qq = sp.symbols("h_q L q", positive=True)
kappa_m = sp.Symbol("kappa", positive=True)
hamp_printed = check_homogeneous(sp.Eq(h_q**2, Lq**2 * kBT / qq**4), sc_units)
hamp_fixed = check_homogeneous(sp.Eq(h_q**2, Lq**2 * kBT / (kappa_m * qq**4)), sc_units)
print("eq. hamp as printed :", hamp_printed.message)
print("eq. hamp with kappa :", hamp_fixed.message)
assert not hamp_printed.ok and hamp_fixed.ok
show(d["dn2_review_limits"], "<dn.dn> with q_min = 2 pi/l_mol, q_max = 2 pi/L as labelled")
assert sp.simplify(d["dn2_review_limits"] + d["dn2"]) == 0

# %% [markdown]
# For κ ≈ 10 k_B T and l_mol ≈ 1 nm, "the persistence length is extremely large": about
# 2·10¹⁸ m, some 200 light years.

# %%
lp_mem = scales.persistence_length_membrane(10 * kT, l_mol=1e-9, T=300.0).value
print(f"membrane l_p = {lp_mem:.2e} m = {lp_mem / 9.4607e15:.0f} light years")
assert math.isclose(lp_mem, 1e-9 * math.exp(20 * math.pi), rel_tol=1e-12)

# %% [markdown]
# ## 3. Filament time scales (Sec. II B)
#
# Viscous forces dominate inertia at these scales: F_v ≈ η v ℓ against F_i ≈ ρ v² ℓ², both forces,
# in a ratio ρ v ℓ/η ≈ 10⁻⁶ for a micron-sized object at a micron per second in water:

# %%
eta, v, ell, rho = sp.symbols("eta v ell rho", positive=True)
F_v, F_i = sp.symbols("F_v F_i")
assert check_homogeneous(sp.Eq(F_v, eta * v * ell), sc_units).ok
assert check_homogeneous(sp.Eq(F_i, rho * v**2 * ell**2), sc_units).ok
ratio = float((rho * v * ell / eta).subs({rho: 1e3, v: 1e-6, ell: 1e-6, eta: scales.ETA_WATER}))
print(f"F_i/F_v = {ratio:.1e}")
assert math.isclose(ratio, 1e-6)

# %% [markdown]
# Each relaxation time follows from a balance of viscous drag with an elastic force, derivatives
# replaced by 1/τ in time and 1/L along the rod (numerical factors dropped, as in the review):
#
# * stretching: η ∂_t u ~ a² Y ∂_z² u;
# * bending: η ∂_t h ~ A ∂_z⁴ h, with A ~ Y a⁴;
# * twisting: η a² ∂_t θ ~ C ∂_z² θ, with C ~ A.

# %%
Y, a, L, C, tau = sp.symbols("Y a L C tau", positive=True)
tau_s = sp.solve(sp.Eq(eta / tau, a**2 * Y / L**2), tau)[0]
tau_b = sp.solve(sp.Eq(eta / tau, A / L**4), tau)[0]
tau_t = sp.solve(sp.Eq(eta * a**2 / tau, C / L**2), tau)[0]
show(tau_s, "tau_s")
show(tau_b, "tau_b")
show(tau_t, "tau_t")
for name, expr in (("tau_s", tau_s), ("tau_b", tau_b), ("tau_t", tau_t)):
    assert check_homogeneous(sp.Eq(sp.Symbol(name), expr), sc_units).ok, name
ratio_sb = sp.simplify((tau_s / tau_b).subs(A, Y * a**4))
show(ratio_sb, "tau_s/tau_b (with A = Y a^4)")
assert ratio_sb == (a / L) ** 2
assert sp.simplify(tau_t.subs(C, A).subs(A, Y * a**4) - tau_s) == 0   # twist ~ stretch when C ~ A

# %% [markdown]
# The library's estimates are these formulas: evaluate both for a filament of radius 10 nm and
# length 10 µm (aspect ratio 10⁻³, like a bacterial flagellum) with Y = 1 GPa in water. Stretch and
# twist relax in a microsecond, bending in a second.

# %%
fil = {"eta": scales.ETA_WATER, "Y": 1e9, "a": 1e-8, "L": 1e-5}
A_fil = scales.bend_modulus_from_young(fil["Y"], fil["a"]).value
ts = scales.tau_stretch_filament(fil["eta"], fil["Y"], fil["L"], fil["a"]).value
tb = scales.tau_bend_filament(fil["eta"], fil["L"], A_fil).value
tt = scales.tau_twist_filament(fil["eta"], fil["a"], fil["L"], A_fil).value   # C ~ A
num = {eta: fil["eta"], Y: fil["Y"], a: fil["a"], L: fil["L"], A: A_fil, C: A_fil}
for name, lib, expr in (("tau_s", ts, tau_s), ("tau_b", tb, tau_b), ("tau_t", tt, tau_t)):
    print(f"  {name} = {lib:.3g} s")
    assert math.isclose(lib, float(expr.subs(num)), rel_tol=1e-12)
assert math.isclose(ts / tb, (fil["a"] / fil["L"]) ** 2, rel_tol=1e-12)
assert math.isclose(scales.tau_bend_filament_young(fil["eta"], fil["Y"], fil["L"], fil["a"]).value, tb, rel_tol=1e-12)

# %% [markdown]
# Sec. III E returns to these times with the equations of motion: bending relaxes in
# τ_b ~ ζ⊥ L⁴/A and twist in τ_t = ζ_r L²/C, with the slender-body drag ζ⊥ ≈ 4πη/ln(L/a)
# (eq. zperpasymp) and the rotational drag ζ_r = 4πη a² (after eq. sbhm). The scaling estimates
# differ from them by the dropped numerical factors: 4π/ln(10³) ≈ 1.8 and 4π.

# %%
zp = zeta_perp_slender(fil["eta"], fil["a"], fil["L"])
zr = zeta_rot(fil["eta"], fil["a"])
tb_rft = scales.tau_bend_rft(zp, fil["L"], A_fil).value
tt_rft = scales.tau_twist_rft(zr, fil["L"], A_fil).value
print(f"tau_b(RFT)/tau_b = {tb_rft / tb:.3f},  tau_t(RFT)/tau_t = {tt_rft / tt:.3f}")
assert math.isclose(tb_rft / tb, 4 * math.pi / math.log(1e3), rel_tol=1e-12)
assert math.isclose(tt_rft / tt, 4 * math.pi, rel_tol=1e-12)

# %% [markdown]
# ## 4. Membrane time scales (Sec. II C)
#
# The stretching energy E_s = (k/2) ∫ (φ/φ₀ − 1)² dS defines the compression modulus k, which the
# review says has "units of energy". It must be an energy per area (the review's own SOPC value is
# k ≈ 0.2 N/m), otherwise E_s is not an energy:

# %%
k, phi, phi0, dS, E_s = sp.symbols("k phi phi_0 dS E_s", positive=True)
E_s_def = sp.Eq(E_s, k / 2 * sp.Integral((phi / phi0 - 1) ** 2, dS))
assert check_homogeneous(E_s_def, sc_units).ok                              # k in N/m
as_printed = check_homogeneous(E_s_def, sc_units.with_(k="energy"))
print("k an energy:", as_printed.message)
assert not as_printed.ok

# %% [markdown]
# Eqs. gpresvstress (qkδφ/φ₀ ~ ηqv) and lipconsscaling (δφ/τ_s ~ qφ₀v) combine into τ_s ~ η/(kq);
# the bending balance κq⁴h ~ ηqh/τ_b gives eq. bendrelaxtime, τ_b ~ η/(κq³). With q ~ 1/L:

# %%
dphi, kq, kappa_b = sp.symbols("delta_phi q kappa", positive=True)
vsol = sp.solve(sp.Eq(kq * k * dphi / phi0, eta * kq * v), v)[0]
tau_s_mem = sp.solve(sp.Eq(dphi / tau, kq * phi0 * vsol), tau)[0]
tau_b_mem = sp.solve(sp.Eq(kappa_b * kq**4, eta * kq / tau), tau)[0]
show(tau_s_mem, "tau_s (membrane)")
show(tau_b_mem, "tau_b (membrane)")
assert sp.simplify(tau_s_mem - eta / (k * kq)) == 0 and sp.simplify(tau_b_mem - eta / (kappa_b * kq**3)) == 0

# %% [markdown]
# The SOPC numbers (k = 0.2 N/m, κ = 10⁻²⁰ J, L = 10 µm, water): τ_s = ηL/k = 5·10⁻⁸ s (the
# review rounds this to ~10⁻⁷ s: the same decade) and τ_b = ηL³/κ = 100 s. A 1 µm ripple relaxes
# 1000 times faster than a 10 µm one.

# %%
sopc = scales.sopc_timescales()
print(f"SOPC: tau_s = {sopc['tau_s']:.1e} s, tau_b = {sopc['tau_b']:.3g} s")
assert math.isclose(sopc["tau_s"], 5e-8, rel_tol=1e-12) and round(math.log10(sopc["tau_s"])) == -7
assert math.isclose(sopc["tau_b"], 100.0, rel_tol=1e-12)
p = scales.SOPC
assert math.isclose(sopc["tau_s"], float(tau_s_mem.subs({eta: p["eta"], k: p["k"], kq: 1 / p["L"]})))
assert math.isclose(sopc["tau_b"], float(tau_b_mem.subs({eta: p["eta"], kappa_b: p["kappa"], kq: 1 / p["L"]})))
faster = sopc["tau_b"] / scales.tau_bend_membrane(p["eta"], 1e-6, p["kappa"]).value
assert math.isclose(faster, 1000.0, rel_tol=1e-12)

# %% [markdown]
# Surface viscosity μ (N s/m) against bulk viscosity η defines the Saffman–Delbrück length
# l_SD = μ/η. With μ ≈ 10⁻⁹ N s/m for lipids and 500 times more for polymersomes: l_SD = 1 µm
# for liposomes and 0.5 mm for polymersomes (the review: ~1 mm, same order). Below l_SD the
# surface viscosity dominates and τ_b ~ μL²/κ; the two bending times cross exactly at L = l_SD.

# %%
sd = scales.saffman_delbruck_examples()
print(f"l_SD: liposome {sd['liposome']:.1e} m, polymersome {sd['polymersome']:.1e} m")
assert math.isclose(sd["liposome"], 1e-6) and math.isclose(sd["polymersome"], 5e-4)
mu_poly = 500e-9
lsd = scales.saffman_delbruck_length(mu_poly, p["eta"]).value
assert math.isclose(scales.tau_bend_membrane(p["eta"], lsd, p["kappa"]).value,
                    scales.tau_bend_membrane_surface(mu_poly, lsd, p["kappa"]).value, rel_tol=1e-12)
assert check_homogeneous(sp.Eq(sp.Symbol("l_SD"), sp.Symbol("mu") / eta), sc_units).ok

# %% [markdown]
# ## 5. The time scales against size
#
# Stretching (and twisting) always relaxes far faster than bending: for filaments the ratio is
# (a/L)², for membranes (l_mol/L)². The plot shows every estimate of this notebook for the filament
# above (a = 10 nm, Y = 1 GPa) and for SOPC / polymersome membranes.

# %%
Lgrid = np.logspace(-7, -3, 60)
curves = {
    "filament stretch": [scales.tau_stretch_filament(fil["eta"], fil["Y"], x, fil["a"]).value for x in Lgrid],
    "filament bend": [scales.tau_bend_filament(fil["eta"], x, A_fil).value for x in Lgrid],
    "filament twist (C ~ A): equals stretch":
        [scales.tau_twist_filament(fil["eta"], fil["a"], x, A_fil).value for x in Lgrid],
    "membrane stretch (SOPC)": [scales.tau_stretch_membrane(p["eta"], x, p["k"]).value for x in Lgrid],
    "membrane bend, solvent (SOPC)": [scales.tau_bend_membrane(p["eta"], x, p["kappa"]).value for x in Lgrid],
    "membrane bend, surface viscosity (polymersome)":
        [scales.tau_bend_membrane_surface(mu_poly, x, p["kappa"]).value for x in Lgrid],
}
slopes = {n: np.polyfit(np.log(Lgrid), np.log(c), 1)[0] for n, c in curves.items()}
assert np.allclose(list(slopes.values()), [2, 4, 2, 1, 3, 2])      # the power laws in L
if plt is not None:
    fig, ax = plt.subplots(figsize=(7, 4.5))
    for (name, c), ls in zip(curves.items(), ["-", "-", "--", ":", ":", "-."]):
        ax.loglog(Lgrid * 1e6, c, ls, label=name)
    ax.axvline(lsd * 1e6, color="grey", lw=0.5)
    ax.text(lsd * 1e6, 1e-9, r" $\ell_\mathrm{SD}$ (polymersome)", color="grey")
    ax.set_xlabel(r"size $L$ ($\mu$m)")
    ax.set_ylabel(r"relaxation time (s)")
    ax.set_title("Sec. II: relaxation times (scaling estimates)")
    ax.legend(fontsize=7)
    fig.tight_layout()
    plt.show()

# %% [markdown]
# **Summary.** Every estimate of Sec. II is dimensionally consistent except l_p ~ k_B T/A (and the
# twist persistence length k_B T/C of Sec. III F), eq. hamp (missing κ) and "k has units of
# energy"; the q-limits of eq. qint are swapped. The review's numbers agree in order of magnitude
# (τ_s = 5·10⁻⁸ s for "~10⁻⁷ s", l_SD = 0.5 mm for "~1 mm"). These findings are also entries of the
# audit ledger (`python -m symgeom audit`).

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
# # 11 — From an energy of your choice to a generated solver
#
# The whole symgeom pipeline on a membrane energy the review does not treat:
#
# 1. **Energy.** E = int [(kappa/2)(2H - c_0)^2 + gamma] dS: bending with a spontaneous curvature
#    c_0, plus a tension (to try your own energy, change the density in section 1 and the
#    closed-form checks of section 2).
# 2. **Mechanics.** Guven's stress and force on a Monge patch z = h(x, y) (Sec. IV B, as in
#    notebook 07), exact and nonlinear; **proved** to be the Ou-Yang–Helfrich shape equation and, on
#    a flat base, to be Helfrich with the effective tension gamma + kappa c_0^2/2 plus a Gaussian-
#    curvature force -2 kappa c_0 K n.
# 3. **Code generation.** A `FunctionSpec`/`ModuleSpec` (validated: every free symbol declared),
#    rendered to a NumPy module with common-subexpression elimination, written into a temporary
#    directory (never into the repository) and imported with `symgeom.codegen.load`.
# 4. **Checks.** The generated function against the symbolic expression at random points (30-digit
#    reference), and at c_0 = 0 against the library's generated Helfrich kernel.
# 5. **Linearization.** The ripple dispersion relation with the new force (as in notebook 09).
# 6. **Simulation.** A periodic Monge patch relaxing in a viscous solvent under the new force
#    (spectral derivatives, exponential time differencing): a small mode decays at the derived rate,
#    the energy decreases monotonically, and the Gaussian-curvature force shows up at second order
#    in the amplitude.
#
# Expected runtime: about 9 s (CPU time; the wall time is longer on a busy machine).
#
# Run: `python derivations/11_generating_a_solver.py` (repository root, symgeom installed or
# `PYTHONPATH=.`), or `jupytext --to notebook derivations/11_generating_a_solver.py && jupyter lab`.

# %%
import tempfile

import numpy as np
import sympy as sp

from symgeom.algebra import clear_inverses, prove_zero
from symgeom.codegen import load
from symgeom.codegen.render import render_module, write_atomic
from symgeom.codegen.spec import FunctionSpec, Input, ModuleSpec, Output, jet_inputs
from symgeom.problems.flat_membrane.solver import MongeMembrane, MongeParams
from symgeom.geometry import charts, dot
from symgeom.jets import RootSymbol
from symgeom.linearize import NormalMode, Perturbation
from symgeom.mechanics import energies as en
from symgeom.mechanics.membrane import (MembraneMechanics, ou_yang_helfrich_force, review_bending_force,
                                        review_soap_force)
from symgeom.notebook import pyplot, show
from symgeom.problems.ripple.linear import RippleDerivation

plt = pyplot()

# %% [markdown]
# ## 1. The energy
#
# Densities are written in the chart-free placeholders of `symgeom.mechanics.energies`
# (g_ab, K_ab; `MEAN_CURVATURE` = g^ab K_ab / 2, `GAUSSIAN_CURVATURE` = det K / det g), with every
# parameter declared — an undeclared symbol raises `EnergyError`.

# %%
kappa = sp.Symbol("kappa", positive=True)
c0 = sp.Symbol("c_0", real=True)
gamma = sp.Symbol("gamma", real=True)
energy = en.Energy(kappa / 2 * (2 * en.MEAN_CURVATURE - c0) ** 2 + gamma, parameters=(kappa, c0, gamma),
                   name="spontaneous+tension")
show(sp.factor(energy.density.subs({en.g12: 0, en.K12: 0})), "E (orthogonal coordinates)")
same = en.spontaneous_curvature(kappa, c0) + en.soap_film(gamma)
assert sp.expand(energy.density - same.density) == 0

# %% [markdown]
# ## 2. The force on a Monge patch
#
# `MembraneMechanics` gives f = nabla_a F^a (= -delta E/delta r per area). The exact normal force
# is a polynomial in the jets of h, `sqrtg` (sqrt g) and `ginv` (1/g), g = 1 + h_x^2 + h_y^2.

# %%
S = charts.monge()
x, y = S.coords
mech = MembraneMechanics(S, energy)
force = mech.force
fn = force.normal
print("operations in n . f:", sp.count_ops(fn))
assert all(prove_zero(ft).proved for ft in force.tangential)        # purely normal
assert prove_zero(force.vector - ou_yang_helfrich_force(S, kappa, c0) - review_soap_force(S, gamma)).proved
print("Guven force = Ou-Yang-Helfrich shape equation + 2 gamma H n: proved")

# %% [markdown]
# Expanding (2H - c_0)(2H^2 + c_0 H - 2K) shows what c_0 does: it adds a tension kappa c_0^2/2
# and a force -2 kappa c_0 K n proportional to the Gaussian curvature.

# %%
gamma_eff = gamma + kappa * c0**2 / 2
helfrich_part = dot(review_bending_force(S, kappa), S.normal) + 2 * gamma_eff * S.mean_curvature
assert prove_zero(fn - helfrich_part + 2 * kappa * c0 * S.gaussian_curvature).proved
print("n . f = n . f_bend + 2 (gamma + kappa c0^2/2) H - 2 kappa c0 K: proved")

# %% [markdown]
# ## 3. A module spec and the generated code
#
# Inputs are keyword-only arguments: the jets of h that appear (also inside sqrtg and ginv), then
# the parameters. Outputs: the normal force, the mean curvature and the energy per *projected*
# area, [(kappa/2)(2H - c_0)^2 + gamma] sqrt(g), in one function with a common CSE.

# %%
H = S.mean_curvature
density = (kappa / 2 * (2 * H - c0) ** 2 + gamma) * S.sqrt_g
# every jet of h that appears, also inside sqrtg and ginv (symgeom.codegen.spec.jet_inputs); units:
# h is a length
jet_ins = jet_inputs([fn, H, density], units=1, description="jet {name} of the height h")
jets = [i.symbol for i in jet_ins]
inputs = jet_ins + (
    Input("kappa", kappa, "parameter", "energy", "bending rigidity"),
    Input("c_0", c0, "parameter", "1/length", "spontaneous curvature"),
    Input("gamma", gamma, "parameter", "energy/length^2", "tension"))
spec = ModuleSpec(
    "spontaneous_monge", "Membrane with spontaneous curvature on a Monge patch (generated in notebook 11).",
    (FunctionSpec("forces_and_energy", inputs,
                  (Output("normal_force", fn, "energy/length^3", "n . f, exact and nonlinear"),
                   Output("mean_curvature", H, "1/length", "H = K^a_a / 2"),
                   Output("energy_density", density, "energy/length^2", "energy per projected area")),
                  summary="Normal force, H and energy density of (kappa/2)(2H - c_0)^2 + gamma.",
                  equation="Ou-Yang-Helfrich shape equation; fmembrane, fsoap", tuple_name="MembraneState"),),
    section="Sec. IV B (Guven stress) with a spontaneous curvature", fast=False)
print("inputs:", ", ".join(i.name for i in inputs))

# %% [markdown]
# Rendering is a pure function of the spec; the text is a plain NumPy module. We write it into a
# temporary directory and import it from there.

# %%
text = render_module(spec)
print("\n".join(text.splitlines()[:4]), "\n...", len(text.splitlines()), "lines")
tmp = tempfile.TemporaryDirectory(prefix="symgeom-nb11-")
path = write_atomic(tmp.name, "spontaneous_monge.py", text)
gen = load("spontaneous_monge", tmp.name)
print("loaded", gen.__name__, "from", path)

# %% [markdown]
# ## 4. Generated vs symbolic
#
# At random points (jets and parameters drawn from a seeded generator) the generated function must
# agree with the symbolic expression evaluated at 30 digits (sqrtg -> sqrt(g), ginv -> 1/g).

# %%
rng = np.random.default_rng(2010)
exact = clear_inverses(fn)
exact = exact.xreplace({w: sp.sqrt(w.square) for w in exact.free_symbols if isinstance(w, RootSymbol)})
worst = 0.0
for _ in range(4):
    vals = {j: float(v) for j, v in zip(jets, rng.uniform(-0.8, 0.8, len(jets)))}
    pars = {kappa: 1.3, c0: float(rng.uniform(-1, 1)), gamma: 0.4}
    ref = float(sp.N(exact.xreplace({**{j: sp.Float(v, 30) for j, v in vals.items()}, **pars}), 30))
    got = gen.forces_and_energy(**{j.name: v for j, v in vals.items()}, kappa=1.3, c_0=pars[c0], gamma=0.4)
    worst = max(worst, abs(got.normal_force - ref) / abs(ref))
print(f"max relative difference, generated vs 30-digit symbolic: {worst:.1e}")
assert worst < 1e-12

# %% [markdown]
# At c_0 = 0 the new module must reproduce the library's generated Helfrich kernel
# (`generated/membrane_monge.py`), vectorized over an array of random points:

# %%
helf = load("membrane_monge")
args = {j.name: rng.uniform(-0.8, 0.8, 50) for j in jets}
ours = gen.forces_and_energy(**args, kappa=1.3, c_0=0.0, gamma=0.4)
ref = helf.membrane_forces(**args, kappa=1.3, gamma=0.4)
err = np.max(np.abs(ours.normal_force - (ref.bending_force_normal + ref.tension_force_normal))
             / np.abs(ref.bending_force_normal + ref.tension_force_normal))
print(f"c_0 = 0 against membrane_monge: max relative difference {err:.1e}")
assert err < 1e-11 and np.allclose(ours.mean_curvature, ref.mean_curvature, rtol=1e-13, atol=0)

# %% [markdown]
# ## 5. The linearized problem
#
# To first order in h, n . f = -kappa nabla^4 h + (gamma + kappa c_0^2/2) nabla^2 h: the
# K-term is quadratic. With the Stokes stress jump of the ripple (notebook 09),
# -4 eta q hdot, the normal mode e^{i(q_x x + q_y y)} relaxes at
# -(kappa q^3 + (gamma + kappa c_0^2/2) q)/(4 eta).

# %%
# n . f is a polynomial in the jets, sqrtg and ginv; since g = 1 + h_x^2 + h_y^2, sqrtg and ginv are
# 1 + O(h^2); Perturbation.first_order takes the O(h) part term by term (a fraction of a second)
lin = Perturbation(("h",)).first_order(fn)
show(lin, "n . f to first order")
qx, qy = sp.symbols("q_x q_y", real=True)
mode = sp.expand(NormalMode("h", {x: qx, y: qy}).apply(lin) / sp.Symbol("hhat"))
rip = RippleDerivation()
q, eta = rip.q, rip.eta
jump = sp.simplify(rip.stress_jump / sp.exp(sp.I * q * rip.x) / rip.hdot)       # -4 eta q
rate = sp.factor(-mode.subs(qx**2, q**2 - qy**2).subs(qy, 0) / jump)
show(rate, "hdot / h")
assert sp.simplify(rate + (kappa * q**3 + gamma_eff * q) / (4 * eta)) == 0
rate_f = sp.lambdify((q, kappa, c0, gamma, eta), rate, "numpy")

# %% [markdown]
# ## 6. A simulation with the generated force
#
# A doubly periodic patch (box 2 pi, 32^2 points). Spectral derivatives of h come from
# `MongeMembrane.jets`; the solvent is the flat-membrane Stokes mobility 1/(4 eta |q|) of the
# ripple (as in `symgeom.problems.flat_membrane.solver`), and the stiff linear part of the *derived* rate is
# integrated exactly (ETDRK2, Cox & Matthews 2002), the nonlinear rest explicitly.

# %%
K_, C_, G_, ETA_, N_ = 1.0, 1.0, 0.2, 1.0, 32
grid = MongeMembrane(MongeParams(kappa=K_, eta=ETA_, gamma=G_, nx=N_, ny=N_))
qgrid = grid.q
X, Y = np.meshgrid(grid.x, grid.y)
L = rate_f(qgrid, K_, C_, G_, ETA_)                        # derived linear rate of every Fourier mode
mob = np.where(qgrid > 0, 1 / (4 * ETA_ * np.where(qgrid > 0, qgrid, 1)), 0.0)


def state(h):
    j = grid.jets(h)
    return gen.forces_and_energy(**{n: j[n] for n in (i.name for i in inputs[:len(jets)])},
                                 kappa=K_, c_0=C_, gamma=G_)


def relax(h0, t_end, steps):
    """ETDRK2 from h0 to t_end; returns the final height and the energy after every step."""
    dt = t_end / steps
    zz = L * dt
    small = np.abs(zz) < 1e-8
    zs = np.where(small, 1.0, zz)
    E1 = np.exp(zz)
    phi1 = np.where(small, 1.0, np.expm1(zs) / zs)
    phi2 = np.where(small, 0.5, (np.expm1(zs) - zs) / zs**2)

    def nonlinear(hh):
        return np.fft.fft2(state(np.real(np.fft.ifft2(hh))).normal_force) * mob - L * hh

    hh = np.fft.fft2(h0)
    energies = [state(h0).energy_density.mean() * (2 * np.pi) ** 2]
    for _ in range(steps):
        n0 = nonlinear(hh)
        a_ = E1 * hh + dt * phi1 * n0
        hh = a_ + dt * phi2 * (nonlinear(a_) - n0)
        energies.append(state(np.real(np.fft.ifft2(hh))).energy_density.mean() * (2 * np.pi) ** 2)
    return np.real(np.fft.ifft2(hh)), np.array(energies)


# %% [markdown]
# **A small mode** (2, 1) relaxes at the derived rate (the effective tension included). The linear
# part is integrated exactly with the *derived* rate, the remainder (generated force minus linear
# part) explicitly: a generated force whose linearization disagreed would shift the measured rate.

# %%
h0 = 1e-6 * np.cos(2 * X + Y)
lam = float(rate_f(np.sqrt(5.0), K_, C_, G_, ETA_))
hT, _ = relax(h0, 1 / abs(lam), 20)
measured = np.log(np.sum(hT * h0) / np.sum(h0 * h0)) * abs(lam)
print(f"mode (2,1): measured rate {measured:.12f}, derived {lam:.12f}")
assert abs(measured / lam - 1) < 1e-8

# %% [markdown]
# **A finite-amplitude patch** flattens, and its energy decreases monotonically to the flat value
# (2 pi)^2 (gamma + kappa c_0^2/2): the generated force is the (negative) variational derivative of
# the generated energy, and the mobility is positive.

# %%
h0 = 0.3 * np.cos(X) * np.cos(Y) + 0.2 * np.sin(2 * X + 0.3)
hT, energies = relax(h0, 2.0, 60)
flat = (2 * np.pi) ** 2 * (G_ + K_ * C_**2 / 2)
print(f"energy {energies[0]:.4f} -> {energies[-1]:.4f} (flat: {flat:.4f}); max |h| {abs(h0).max():.3f} -> "
      f"{abs(hT).max():.4f}")
assert np.all(np.diff(energies) < 0) and abs(energies[-1] - flat) < 0.01 * (energies[0] - flat)

# %% [markdown]
# **The Gaussian-curvature force.** Compare with the library's Helfrich solver at the effective
# tension gamma + kappa c_0^2/2 (no K-term): the two runs agree to first order in the amplitude A,
# and their difference, the effect of -2 kappa c_0 K n, grows like A^2.

# %%
diffs = []
amps = (0.05, 0.1)
for A in amps:
    h0 = A * (np.cos(X) * np.cos(Y) + np.sin(2 * X))
    ours_T, _ = relax(h0, 1.0, 25)
    lib = MongeMembrane(MongeParams(kappa=K_, eta=ETA_, gamma=G_ + K_ * C_**2 / 2, nx=N_, ny=N_))
    lib_T = lib.solve(h0, 1.0, 1.0 / 25).h[-1]
    diffs.append(np.abs(ours_T - lib_T).max())
    print(f"A = {A}: max |h_c0 - h_helfrich(gamma_eff)| at t = 1: {diffs[-1]:.3e}")
order = np.log(diffs[1] / diffs[0]) / np.log(amps[1] / amps[0])
print(f"scaling exponent of the difference: {order:.2f}")
assert 1.8 < order < 2.3

# %%
if plt is not None:
    fig, axs = plt.subplots(1, 3, figsize=(11, 3.6), constrained_layout=True)
    h0 = 0.3 * np.cos(X) * np.cos(Y) + 0.2 * np.sin(2 * X + 0.3)
    for ax, hh, title in ((axs[0], h0, "h at t = 0"), (axs[1], hT, "h at t = 2")):
        im = ax.imshow(hh, origin="lower", extent=(0, 2 * np.pi, 0, 2 * np.pi), cmap="RdBu_r",
                       vmin=-abs(h0).max(), vmax=abs(h0).max())
        ax.set_title(title)
        ax.set_xlabel("x")
    fig.colorbar(im, ax=axs[:2], shrink=0.8)
    axs[2].plot(np.linspace(0, 2.0, len(energies)), energies - flat)
    axs[2].set_yscale("log")
    axs[2].set_xlabel("t")
    axs[2].set_title("E - E_flat")
    fig.suptitle("Relaxation under the generated spontaneous-curvature force (kappa = c_0 = eta = 1, gamma = 0.2)",
                 fontsize=10)
    plt.show()

# %%
tmp.cleanup()          # the generated module lived only in the temporary directory

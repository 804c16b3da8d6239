"""The flat periodic membrane with spontaneous curvature, E = (kappa/2)(2H - c0)^2 + gamma: the generated
kernel of Guven's force (exact, nonlinear) against the review's kernel at c0 = 0, against the variation of
the energy (a finite difference of E, computed with no force at all), the linear rate with the effective
tension gamma + kappa c0^2/2, and the scene that carries it."""

import numpy as np
import pytest

from symgeom.codegen import load
from symgeom.codegen.cache import KernelCache
from symgeom.errors import SymgeomError
from symgeom.problems.flat_membrane.kernels import monge_recipe
from symgeom.problems.flat_membrane.solver import MongeMembrane, MongeParams


@pytest.fixture(scope="module")
def cache_dir(tmp_path_factory):
    return str(tmp_path_factory.mktemp("kernels"))


@pytest.fixture(scope="module")
def spontaneous_kernel(cache_dir):
    return KernelCache(cache_dir).get(monge_recipe(tension=True, spontaneous=True))


def _jets(rng, names, n=50):
    return {k: rng.normal(scale=0.7, size=n) for k in names if k.startswith("h_")}


def test_kernel_reduces_to_the_reviews_force_at_c0_zero_and_depends_on_c0(spontaneous_kernel):
    rng = np.random.default_rng(7)
    jets = _jets(rng, spontaneous_kernel.inputs("membrane_forces"))
    review = load("membrane_monge").membrane_forces(**jets, kappa=1.3, gamma=0.4)
    mine = spontaneous_kernel.module.membrane_forces(**jets, kappa=1.3, gamma=0.4, c_0=0.0)
    assert np.max(np.abs(mine.bending_force_normal - review.bending_force_normal)) < 1e-12 * (
        1 + np.max(np.abs(review.bending_force_normal)))
    assert np.allclose(mine.mean_curvature, review.mean_curvature, rtol=0, atol=1e-14)
    shifted = spontaneous_kernel.module.membrane_forces(**jets, kappa=1.3, gamma=0.4, c_0=0.9)
    assert np.max(np.abs(shifted.bending_force_normal - review.bending_force_normal)) > 1e-2


@pytest.mark.parametrize("c0", [0.0, 1.7, -2.3])
def test_force_is_minus_the_variation_of_the_energy(spontaneous_kernel, c0):
    """dE/de of E(h + e phi) at e = 0 equals -int f_n phi dx dy (projected area: f_n n_z sqrt g = f_n), on a
    strongly nonlinear shape (slopes of order one): the force was derived by Guven's method, the energy is
    only (kappa/2)(2H - c0)^2 + gamma integrated."""
    m = MongeMembrane(MongeParams(kappa=1.1, eta=1.0, gamma=0.3, nx=32, ny=32, c0=c0),
                      kernel=spontaneous_kernel.adapter())
    X, Y = np.meshgrid(m.x, m.y)
    h = 0.5 * np.cos(X) + 0.35 * np.sin(2 * Y + X) + 0.2 * np.cos(X - Y)
    phi = np.sin(X + 2 * Y) + 0.5 * np.cos(3 * X) + np.cos(2 * X + Y) + 0.7 * np.sin(2 * Y)
    eps = 1e-4
    dE = (m.energy(h + eps * phi) - m.energy(h - eps * phi)) / (2 * eps)
    dA = (2 * np.pi / 32) ** 2
    work = -np.sum(m.normal_force(h) * phi) * dA
    assert dE == pytest.approx(work, rel=1e-6)
    wrong_sign = MongeMembrane(MongeParams(kappa=1.1, eta=1.0, gamma=0.3, nx=32, ny=32, c0=-c0),
                               kernel=spontaneous_kernel.adapter())
    if c0:   # mutation: the energy with the opposite c0 is not the one this force varies
        dE_other = (wrong_sign.energy(h + eps * phi) - wrong_sign.energy(h - eps * phi)) / (2 * eps)
        assert abs(dE_other - work) > 1e-3 * abs(work)


def test_small_modes_relax_with_the_effective_tension(spontaneous_kernel):
    m = MongeMembrane(MongeParams(kappa=1.0, eta=1.0, gamma=0.3, nx=16, ny=16, c0=1.5),
                      kernel=spontaneous_kernel.adapter())
    assert m.effective_tension == pytest.approx(0.3 + 1.5**2 / 2)
    for mx, my in ((1, 0), (2, 1)):
        measured, linear = m.mode_rate(mx, my, amplitude=1e-7)
        q = np.hypot(mx, my)
        assert linear == pytest.approx(-(q**3 + (0.3 + 1.5**2 / 2) * q) / 4, rel=1e-14)
        assert measured == pytest.approx(linear, rel=1e-8)


def test_nonlinear_relaxation_lowers_the_energy_to_the_flat_value(spontaneous_kernel):
    m = MongeMembrane(MongeParams(kappa=1.0, eta=1.0, nx=32, ny=32, c0=2.0), kernel=spontaneous_kernel.adapter())
    X, Y = np.meshgrid(m.x, m.y)
    res = m.solve(0.4 * np.cos(X) + 0.3 * np.sin(2 * Y + X), 6.0, 0.02, save_every=25)
    assert np.all(np.diff(res.energy) < 0)
    flat = 2.0**2 / 2 * (2 * np.pi) ** 2
    assert res.energy[0] - flat > 10 and 0 < res.energy[-1] - flat < 1e-2


def test_c0_needs_the_spontaneous_kernel():
    with pytest.raises(SymgeomError, match="spontaneous-curvature force"):
        MongeMembrane(MongeParams(kappa=1.0, eta=1.0, nx=8, ny=8, c0=1.0), kernel=load("membrane_monge"))
    with pytest.raises(SymgeomError, match="c0 must be finite"):
        MongeParams(kappa=1.0, eta=1.0, c0=float("nan"))


def test_scene_carries_spontaneous_curvature_on_the_flat_membrane(tmp_path, cache_dir):
    from symgeom.scenes.run import run_scene

    f = tmp_path / "flat.toml"
    f.write_text('[scene]\nname = "flat-c0"\nobject = "flat-membrane"\nquestion = "dynamics"\n[geometry]\nL = "10 um"\n'
                 '[energy]\nterms = ["bend", "spontaneous"]\n[dissipation]\neta = "1e-3 Pa*s"\n[parameters]\n'
                 'kappa = "1e-20 J"\nc0 = "1 1/um"\n[question]\nn = 16\n')
    res = run_scene(str(f), cache_dir=cache_dir, progress=False)
    assert res.plan.model == "membrane.flat.dynamics" and res.plan.term("spontaneous").status == "kept"
    assert res.summary["spontaneous"] is True and res.summary["kernel"].startswith("membrane_monge_spontaneous")
    assert res.summary["max_rel_diff"] < 1e-6
    q, kappa, eta, c0 = 2 * np.pi / 1e-5, 1e-20, 1e-3, 1e6
    assert res.summary["linear_rates"][0] == pytest.approx(-(kappa * q**3 + kappa * c0**2 / 2 * q) / (4 * eta), rel=1e-10)

"""Scene execution: the generated-module cache, the model runners, result writing (issue 10)."""

from __future__ import annotations

import json
import math
import os

import numpy as np
import pytest

from symgeom.errors import DynamicsError
from symgeom.codegen import cache as C
from symgeom.problems.rft_filament.kernels import filament_recipe
from symgeom.problems.tube.kernels import tube_recipe
from symgeom.scenes.plan import Plan, Term, plan
from symgeom.scenes.run import run_scene
from symgeom.scenes.scene import Scene, SceneError, load


@pytest.fixture(scope="module")
def cache_dir(tmp_path_factory):
    return str(tmp_path_factory.mktemp("scene-cache"))


@pytest.fixture(scope="module")
def relaxation(cache_dir):
    """The built-in filament-relaxation as planned (twist dropped) and keep-all, each run once."""
    sc = load("filament-relaxation")
    return {k: run_scene(plan(sc, keep_all=k == "full"), cache_dir=cache_dir, progress=False)
            for k in ("planned", "full")}


# ------------------------------------------------------------------------------ cache
def _demo_spec(text="a**2"):
    import sympy as sp

    from symgeom.codegen.spec import FunctionSpec, Input, ModuleSpec, Output
    a = sp.Symbol("a")
    return ModuleSpec("demo_kernel", "Demo.", (FunctionSpec("sq", (Input("a", a),), (Output("b", sp.sympify(text)),),
                                                            summary="Square.", equation="none"),))


class _Spy:
    def __init__(self, fn):
        self.fn, self.calls = fn, 0

    def __call__(self, *a, **k):
        self.calls += 1
        return self.fn(*a, **k)


def test_cache_second_run_is_a_hit_without_rendering_or_deriving(tmp_path, monkeypatch):
    import symgeom.codegen.render as R
    builds = _Spy(lambda *a: _demo_spec())
    monkeypatch.setattr(C.Recipe, "build", builds)
    render = _Spy(R.render_module)
    monkeypatch.setattr(R, "render_module", render)
    rec = tube_recipe()
    k1 = C.KernelCache(tmp_path).get(rec)
    assert (k1.status, k1.derived, render.calls, builds.calls) == ("miss", True, 1, 1)
    assert float(k1.module.sq(a=3.0)) == 9.0
    k2 = C.KernelCache(tmp_path).get(rec)            # a new process would do the same
    assert (k2.status, k2.derived, render.calls, builds.calls) == ("hit", False, 1, 1)
    assert k2.signature == k1.signature and k2.path == k1.path
    # the derivation changed (new source digest) and so did the spec: a new file next to the old one
    monkeypatch.setattr(C, "source_digest", lambda: "changed")
    monkeypatch.setattr(C.Recipe, "build", lambda self: _demo_spec("a**3"))
    k3 = C.KernelCache(tmp_path).get(rec)
    assert k3.status == "miss" and k3.signature != k1.signature and render.calls == 2
    assert float(k3.module.sq(a=2.0)) == 8.0
    files = sorted(p.name for p in tmp_path.glob("demo_kernel_*.py"))
    assert files == sorted([os.path.basename(k1.path), os.path.basename(k3.path)])
    assert k1.signature in os.path.basename(k1.path)


def test_cache_rerenders_a_corrupt_file(tmp_path, monkeypatch):
    monkeypatch.setattr(C.Recipe, "build", lambda self: _demo_spec())
    k1 = C.KernelCache(tmp_path).get(tube_recipe())
    with open(k1.path, "w") as fh:
        fh.write("# truncated\n")
    k2 = C.KernelCache(tmp_path).get(tube_recipe())
    assert k2.status == "miss" and float(k2.module.sq(a=2.0)) == 4.0


def test_cache_refuses_the_repository_generated_dir():
    from symgeom.codegen import generated_dir
    with pytest.raises(C.KernelCacheError, match="generated"):
        C.KernelCache(generated_dir())


def test_recipe_needs_an_identifier_and_a_builder_returning_a_spec(tmp_path):
    with pytest.raises(C.KernelCacheError, match="build function"):
        C.Recipe("nope")
    with pytest.raises(C.KernelCacheError, match="identifier"):
        C.Recipe("not a name", (), _demo_spec)
    bad = C.Recipe("demo_kernel", (), lambda: "not a spec")
    with pytest.raises(C.KernelCacheError, match="not a ModuleSpec"):
        C.KernelCache(tmp_path).get(bad)
    # options are part of the key, and are passed to the builder
    assert C.Recipe("demo_kernel", {"b": 1, "a": 2}, _demo_spec).key == "demo_kernel[a=2,b=1]"


def test_bend_only_kernel_drops_twist_and_agrees_without_twist(cache_dir):
    cache = C.KernelCache(cache_dir)
    full, bend = cache.get(filament_recipe(True)), cache.get(filament_recipe(False))
    assert full.name == "filament_rft" and bend.name == "filament_rft_bend" and full.path != bend.path
    assert "C" in full.inputs("velocity") and "Omega3" in full.inputs("velocity")
    assert "C" not in bend.inputs("velocity") and "Omega3" not in bend.inputs("velocity")
    rng = np.random.default_rng(1)
    kw = {f"{c}_{'s' * k}": rng.normal(size=7) for c in "xyz" for k in range(1, 6)}
    kw.update(Omega3=np.zeros(7), Omega3_s=np.zeros(7), Lambda=rng.normal(size=7), Lambda_s=rng.normal(size=7),
              A=1.3, C=0.7, zeta_perp=1.0, zeta_par=0.4)
    vf = np.array(full.adapter().velocity(**kw))
    vb = np.array(bend.adapter().velocity(**kw))        # the adapter drops C, Omega3
    assert np.max(np.abs(vf - vb)) < 1e-12 * np.max(np.abs(vf))
    kw["Omega3"] = np.ones(7)                            # with twist the kernels differ
    assert np.max(np.abs(np.array(full.adapter().velocity(**kw)) - vb)) > 1e-3


# ------------------------------------------------------------------------------ runs
def test_relaxation_planned_drops_twist_and_matches_linear_theory(relaxation):
    red, full = relaxation["planned"], relaxation["full"]
    assert red.plan.options["twist"] is False and full.plan.options["twist"] is True
    assert red.summary["kernel"] == "filament_rft_bend" and full.summary["kernel"] == "filament_rft"
    p = red.plan.scene.parameters
    beta = 1.8751040687119611
    assert red.summary["linear_decay_rate"] == pytest.approx(beta**4 * p["A"] / (p["zeta_perp"] * p["L"] ** 4), rel=1e-12)
    assert red.summary["rel_diff"] < 1e-4
    assert abs(red.summary["decay_rate"] / full.summary["decay_rate"] - 1) < 1e-6
    assert red.arrays["energy"][-1] < red.arrays["energy"][0]
    from symgeom.scenes.models import get_model       # the recipes a model declares are the ones it uses
    for r in (red, full):
        assert [m.key for m in get_model(r.plan.model).modules(r.plan)] == [c["recipe"] for c in r.cache]


def test_second_run_hits_the_cache_and_renders_nothing(relaxation, cache_dir, monkeypatch):
    import symgeom.codegen.render as R
    calls = []
    monkeypatch.setattr(R, "render_module", lambda m: calls.append(m) or pytest.fail("rendered again"))
    again = run_scene(relaxation["planned"].plan, cache_dir=cache_dir, progress=False)
    assert [c["status"] for c in again.cache] == ["hit"] and not again.cache[0]["derived"] and not calls
    assert again.summary["decay_rate"] == relaxation["planned"].summary["decay_rate"]


def test_run_writes_result_files(tmp_path, cache_dir):
    out = tmp_path / "tether"
    res = run_scene("tether", out_dir=str(out), cache_dir=cache_dir, progress=False)
    names = {os.path.basename(f) for f in res.files}
    assert {"result.json", "arrays.npz", "scene.toml", "plan.txt"} <= names
    rec = json.loads((out / "result.json").read_text())
    assert rec["model"] == "tube.tether" and rec["scene"]["name"] == "tether"
    assert set(rec["versions"]) >= {"symgeom", "sympy", "numpy", "scipy"}
    assert rec["plan"]["model"] == "tube.tether" and "cache" in rec
    assert "figures" in rec and ("figures_note" in rec or rec["figures"])
    assert (out / "scene.toml").read_text() == load("tether").source
    k, g = res.plan.scene.parameters["kappa"], res.plan.scene.parameters["gamma"]
    assert res.summary["radius"] == pytest.approx(math.sqrt(k / (2 * g)), rel=1e-14)
    assert res.summary["force"] == pytest.approx(4 * math.pi * g * res.summary["radius"], rel=1e-12)
    assert not [p for p in tmp_path.iterdir() if p.name.startswith(".")]


def test_figures_written_with_matplotlib(tmp_path, cache_dir):
    pytest.importorskip("matplotlib")
    out = tmp_path / "pearl"
    run_scene("tube-pearling", out_dir=str(out), cache_dir=cache_dir, progress=False)
    rec = json.loads((out / "result.json").read_text())
    assert rec["figures"] == ["growth_rate.png"] and (out / "growth_rate.png").stat().st_size > 1000


def test_failed_write_leaves_no_half_output(tmp_path, cache_dir, monkeypatch):
    import symgeom.scenes.run as runmod

    def boom(figures, d):
        raise OSError(28, "No space left on device")
    monkeypatch.setattr(runmod, "_draw_figures", boom)
    out = tmp_path / "o"
    with pytest.raises(SceneError, match="cannot write results"):
        run_scene("tether", out_dir=str(out), cache_dir=cache_dir, progress=False)
    assert not out.exists() and list(tmp_path.iterdir()) == []


def test_solver_failure_is_a_dynamics_error(cache_dir, monkeypatch):
    import symgeom.scenes.models as M

    def bad(plan, ctx):
        raise np.linalg.LinAlgError("Singular matrix")
    monkeypatch.setattr(M, "MODELS", {**M.MODELS, "tube.tether": M.Model("tube.tether", ("kappa", "gamma"), (), bad)})
    with pytest.raises(DynamicsError, match="tube.tether.*Singular"):
        run_scene("tether", cache_dir=cache_dir, progress=False)


def test_missing_parameter_and_unknown_model_are_scene_errors(cache_dir):
    sc = Scene("t", "tube", "equilibrium", {"kappa": 1e-19})
    with pytest.raises(SceneError, match="gamma"):
        run_scene(Plan(sc, "tube.tether", (Term("bend", "kept", "-"),)), cache_dir=cache_dir)
    with pytest.raises(SceneError, match="unknown model"):
        run_scene(Plan(sc, "tube.nothing"), cache_dir=cache_dir)


def test_tube_pearling_and_buckling_match_the_growth_rate(cache_dir):
    from symgeom.problems.tube.evaluation import growth_rate
    for name, pbar in (("tube-pearling", 3.0), ("tube-buckling", -6.0)):
        res = run_scene(name, cache_dir=cache_dir, progress=False)
        s, a = res.summary, res.arrays
        p = res.plan.scene.parameters
        ref = growth_rate(a["qa"], pbar, p["eta_s"] / (p["eta"] * p["a"])) * p["kappa"] / (p["eta_s"] * p["a"] ** 2)
        assert np.max(np.abs(a["rate"] - ref)) <= 1e-12 * np.max(np.abs(ref))
        assert s["unstable"] and s["pbar"] == pbar
    # pbar = -6: E = x^4 - 6 x^2 + 7 < 0 for x^2 in 3 -/+ sqrt 2 (grid spacing 1e-2); at the threshold
    # pbar = -2(1 + sqrt 2) the first unstable mode is x^2 = 1 + sqrt 2 (the review prints q* a = 1 + sqrt 2)
    lo, hi = s["unstable_band"]
    assert abs(lo - math.sqrt(3 - math.sqrt(2))) < 1e-2 and abs(hi - math.sqrt(3 + math.sqrt(2))) < 1e-2
    assert lo < math.sqrt(1 + math.sqrt(2)) < hi
    stable = run_scene(plan(load("tube-buckling").with_parameters(pbar=-4.0)), cache_dir=cache_dir)
    assert not stable.summary["unstable"] and stable.summary["unstable_band"] == []


def test_twirling_onset_in_si(cache_dir):
    res = run_scene("twirling", cache_dir=cache_dir, progress=False)
    p, s = res.plan.scene.parameters, res.summary
    assert s["omega_c"] == pytest.approx(8.8651357625 * p["A"] / (p["zeta_r"] * p["L"] ** 2), rel=1e-9)
    assert s["omega0_over_omega_c"] > 1 and s["growth_rate"] > 0 and not s["stable"]
    g = res.arrays["growth_rate"]
    w = res.arrays["omega"]
    assert np.all(g[w < 0.95 * s["omega_c"]] < 0) and np.all(g[w > 1.05 * s["omega_c"]] > 0)


def test_ripple_rates(cache_dir):
    res = run_scene("ripple", cache_dir=cache_dir, progress=False)
    p = res.plan.scene.parameters
    q = res.arrays["q"]
    assert np.allclose(res.arrays["rate"], -(p["kappa"] * q**3 + p["gamma"] * q) / (4 * p["eta"]), rtol=1e-13, atol=0)
    assert np.allclose(q, 2 * np.pi * np.arange(1, 9) / p["L"])


def test_flat_membrane_dynamics_without_tension_kernel(tmp_path, cache_dir):
    f = tmp_path / "flat.toml"
    f.write_text('[scene]\nname = "flat"\nobject = "flat-membrane"\nquestion = "dynamics"\n[geometry]\nL = "10 um"\n'
                 '[energy]\nterms = ["bend"]\n[dissipation]\neta = "1e-3 Pa*s"\n[parameters]\nkappa = "1e-20 J"\n'
                 '[question]\nn = 16\n')
    res = run_scene(str(f), cache_dir=cache_dir, progress=False)
    assert res.plan.model == "membrane.flat.dynamics" and res.summary["kernel"] == "membrane_monge_bend"
    assert res.summary["max_rel_diff"] < 1e-6
    q = 2 * np.pi / 1e-5
    assert res.summary["linear_rates"][0] == pytest.approx(-1e-20 * q**3 / 4e-3, rel=1e-12)


def test_driven_filament_force_vs_linear_theory(cache_dir):
    res = run_scene("driven-filament", cache_dir=cache_dir, progress=False)
    s = res.summary
    assert s["rel_diff"] < 1e-3 and s["mean_force"] > 0
    p = res.plan.scene.parameters
    from symgeom.problems.driven_filament.linear import nonlinear_force       # the same run in the solver's own units
    g = nonlinear_force(s["sperm_number"], eps=p["amplitude"] / p["L"], zeta_ratio=p["zeta_par"] / p["zeta_perp"],
                        n=s["n"], steps_per_period=s["steps_per_period"], periods=s["periods"])
    assert abs(s["g"] / g - 1) < 1e-6
    assert s["mean_force"] == pytest.approx(s["g"] * p["A"] * p["amplitude"] ** 2 / p["L"] ** 4, rel=1e-12)
    assert s["sperm_number"] == pytest.approx(p["L"] * (p["zeta_perp"] * p["omega"] / p["A"]) ** 0.25, rel=1e-14)


def test_progress_bar():
    import io

    from symgeom.scenes.progress import NullProgress, Progress, progress_factory
    buf = io.StringIO()
    with Progress(3, "x", stream=buf, interval=0.0) as b:
        b.advance()
        b.advance(2)
    assert "100%  3/3" in buf.getvalue() and buf.getvalue().endswith("\n")
    assert isinstance(progress_factory(None, io.StringIO())(5, "y"), NullProgress)   # not a tty
    assert isinstance(progress_factory(True, io.StringIO())(5, "y"), Progress)


def test_twirling_dynamics_growth_rate_vs_eigenproblem(cache_dir):
    import dataclasses
    sc = load("twirling")
    tau = sc.parameters["zeta_perp"] * sc.parameters["L"] ** 4 / sc.parameters["A"]
    sc = dataclasses.replace(sc, question="dynamics", options={"n": 16, "dt": 1e-3 * tau, "t_end": 0.3 * tau})
    res = run_scene(sc, cache_dir=cache_dir, progress=False)
    s = res.summary
    assert res.plan.model == "filament.twirling.dynamics" and res.cache[0]["module"] == "filament_rft"
    assert s["linear_growth_rate"] > 0 and s["growth_rel_diff"] < 2e-3
    assert abs(s["precession"] / s["linear_precession"] - 1) < 2e-3


def test_bad_question_options_name_the_key(cache_dir):
    import dataclasses
    sc = load("tube-pearling")
    for opts, key in (({"q_range": [3.0, 1.0]}, "q_range"), ({"points": -5}, "points"), ({"points": "many"}, "points")):
        with pytest.raises(SceneError, match=key):
            run_scene(dataclasses.replace(sc, options=opts), cache_dir=cache_dir, progress=False)


def test_tube_without_solvent_is_the_lsd_infinite_limit(tmp_path):
    import dataclasses

    from symgeom.problems.tube.evaluation import growth_rate
    p = plan(load("tube-pearling"))
    terms = tuple(dataclasses.replace(t, status="dropped") if t.name == "solvent-viscosity" else t for t in p.terms)
    res = run_scene(dataclasses.replace(p, terms=terms), cache_dir=str(tmp_path), progress=False)
    # E(q) and the SI rate come from the derived kernel even without the solvent (no formula typed twice)
    assert [c["module"] for c in res.cache] == ["tube"]
    s = p.scene.parameters
    ref = growth_rate(res.arrays["qa"], s["pbar"], np.inf) * s["kappa"] / (s["eta_s"] * s["a"] ** 2)
    assert np.allclose(res.arrays["rate"], ref, rtol=1e-13, atol=0)


def test_tube_with_membrane_viscosity_dropped_reports_the_scenes_lsd(cache_dir):
    from symgeom.scenes.spec import set_values
    res = run_scene(plan(set_values(load("tube-pearling"), {"l_SD": "0.01*a"})), cache_dir=cache_dir, progress=False)
    s = res.summary
    assert s["membrane_viscosity"] is False and s["eta_s"] == 0
    assert s["lsd_over_a"] == pytest.approx(0.01, rel=1e-12)        # not 0: the scene's value


def test_flat_membrane_with_tension_relaxes_its_excess_energy_as_the_linear_theory(tmp_path, cache_dir):
    # E = int (kappa/2 (2H)^2 + gamma) dS contains gamma x box area: the relaxation is in the excess
    f = tmp_path / "flat.toml"
    f.write_text('[scene]\nobject = "flat-membrane"\nquestion = "dynamics"\n[geometry]\nL = "10 um"\n'
                 '[energy]\nterms = ["bend", "tension"]\n[dissipation]\neta = "1e-3 Pa*s"\n[parameters]\n'
                 'kappa = "1e-20 J"\ngamma = "1e-9 N/m"\n[question]\nn = 16\namplitude = "0.01 um"\n')
    res = run_scene(str(f), cache_dir=cache_dir, progress=False)
    s = res.summary
    assert s["tension"] is True and s["kernel"] == "membrane_monge"
    assert s["flat_energy"] == pytest.approx(1e-9 * 1e-10, rel=1e-12)
    assert s["excess_energy_ratio"] < 0.01                       # relaxed by ~e^-4 over the default t_end
    assert s["excess_energy_ratio"] == pytest.approx(s["linear_excess_energy_ratio"], rel=1e-2)
    assert np.all(np.diff(res.arrays["excess_energy"]) < 0)


def test_default_cache_falls_back_when_it_cannot_be_created(tmp_path, monkeypatch):
    # the default ~/.cache/symgeom/generated cannot be created (here: ~ is a file) -> <tmp>/symgeom-<uid>
    home = tmp_path / "home-is-a-file"
    home.write_text("")
    monkeypatch.delenv("SYMGEOM_CACHE", raising=False)
    monkeypatch.setenv("HOME", str(home))
    import tempfile
    monkeypatch.setattr(tempfile, "tempdir", str(tmp_path / "tmp"))
    monkeypatch.setattr(C.Recipe, "build", lambda self: _demo_spec())
    cache = C.KernelCache()
    k = cache.get(tube_recipe())
    assert k.status == "miss" and float(k.module.sq(a=2.0)) == 4.0
    assert cache.directory == (tmp_path / "tmp").resolve() / f"symgeom-{os.getuid()}" / "generated"
    # an explicit directory is never replaced: the error names it
    monkeypatch.setenv("SYMGEOM_CACHE", str(home / "sub"))
    with pytest.raises(C.KernelCacheError, match="cannot write the generated-module cache"):
        C.KernelCache().get(tube_recipe())


def test_cache_in_a_nested_new_directory(tmp_path, monkeypatch):
    monkeypatch.setattr(C.Recipe, "build", lambda self: _demo_spec())
    k = C.KernelCache(tmp_path / "a" / "b" / "c").get(tube_recipe())
    assert k.status == "miss" and (tmp_path / "a" / "b" / "c" / "recipes").is_dir()


_FLOW = ('[scene]\nobject = "filament"\nquestion = "dynamics"\n[geometry]\nL = "20 um"\na = "12.5 nm"\n'
         '[energy]\nterms = ["bend"]\n[dissipation]\neta = "1e-3 Pa*s"\n[parameters]\nA = "2.2e-23 J*m"\n'
         '{flow}\n[boundary]\nbase = "free"\ntip = "free"\n[question]\nn = 16\nsteps = {steps}\n')


def test_filament_in_shear_turns_as_jefferys_orbit(cache_dir):
    from symgeom.scenes.spec import parse
    err = {}
    for steps in (50, 100):
        res = run_scene(parse(_FLOW.format(flow='shear_rate = "10 1/s"', steps=steps)), cache_dir=cache_dir,
                        progress=False)
        s = res.summary
        assert s["kernel"] == "filament_rft_bend" and s["max_length_drift"] < 1e-10
        assert s["jeffery_final_angle"] == pytest.approx(math.atan(5.0), rel=1e-12)     # shear_rate t_end = 5
        err[steps] = s["max_angle_error"]
    assert err[100] < 1e-2 and err[100] < err[50] / 1.8      # converges with the step (second order or better)


def test_filament_in_extension_carries_the_rft_tension(cache_dir):
    from symgeom.scenes.spec import parse
    res = run_scene(parse(_FLOW.format(flow='strain_rate = "10 1/s"', steps=20)), cache_dir=cache_dir,
                    progress=False)
    s, p = res.summary, res.plan.scene.parameters
    assert s["max_tension"] == pytest.approx(p["zeta_par"] * 10 * p["L"] ** 2 / 8, rel=1e-12)
    assert s["tension_rel_error"] < 1e-10 and s["max_drift"] < 1e-12 * p["L"]

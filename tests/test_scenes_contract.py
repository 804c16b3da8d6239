"""The contract between a scene, its plan and the runner (issue 14, "never silently wrong").

* an initial amplitude is a length: the initial state's displacement is exactly the requested
  length in SI metres (measured from the state arrays), and the summary reports the same number;
* every (base, tip) pair of free/clamped/hinged runs and decays at the linear beam rate of its
  mode, checked against eigenvalues computed here from the characteristic equations;
* a plan only names a model that runs: every combination of the filament scene format either
  is refused (with a reason) or runs to finite results;
* a given value no model reads is a plan warning, printed and recorded, never silently ignored;
* sweep and run exit non-zero when a point failed.
"""

from __future__ import annotations

import itertools
import json
import math
import time

import numpy as np
import pytest
from scipy.optimize import brentq, minimize_scalar

from symgeom.errors import SymgeomError
from symgeom.scenes.plan import plan
from symgeom.scenes.run import run_scene
from symgeom.scenes.scene import SceneError, load
from symgeom.scenes.spec import parse, set_values


@pytest.fixture(scope="module")
def cache_dir(tmp_path_factory):
    return str(tmp_path_factory.mktemp("contract-cache"))


def _relax(base="clamped", tip="free", **question):
    q = {"n": 24, "steps": 200, **question}
    src = load("filament-relaxation").source
    src = src.replace('base = "clamped"\ntip = "free"', f'base = "{base}"\ntip = "{tip}"')
    head, _ = src.split("[question]")
    def toml(v):
        return str(v).lower() if isinstance(v, bool) else f'"{v}"' if isinstance(v, str) else str(v)
    lines = [f"{k} = {toml(v)}" for k, v in q.items()]
    return parse(head + "[question]\n" + "\n".join(lines) + "\n", default_name=f"relax-{base}-{tip}")


def _continuous_max(s, values):
    """max |f| over [s0, s1] of the polynomial interpolant of the values at the Chebyshev points s."""
    L = s.max()
    x = 2 * s / L - 1
    cheb = np.polynomial.chebyshev.Chebyshev.fit(x, values, len(s) - 1)
    xs = np.linspace(-1, 1, 4001)
    k = int(np.argmax(np.abs(cheb(xs))))
    best = abs(cheb(xs[k]))
    if 0 < k < len(xs) - 1:
        r = minimize_scalar(lambda t: -abs(cheb(t)), bounds=(xs[k - 1], xs[k + 1]), method="bounded",
                            options={"xatol": 1e-14})
        best = max(best, abs(cheb(r.x)))
    return best


# ------------------------------------------------------------------------------ amplitude in SI, once
@pytest.mark.parametrize("ends,mode,n", [(("clamped", "free"), 1, 24), (("hinged", "hinged"), 1, 24),
                                         (("free", "free"), 2, 32), (("clamped", "clamped"), 2, 32)])
def test_relaxation_starts_at_the_requested_amplitude(cache_dir, ends, mode, n):
    """question.amplitude = "1e-4*L" is 2e-9 m: the initial rod's largest transverse displacement is
    2e-9 m (it was 4e-14 m: the runner multiplied the SI length by L once more).  For an interior
    maximum the continuous maximum is taken on the Chebyshev interpolant of the saved values (its
    error at n = 24 for mode 1, n = 32 for mode 2 is below 1e-14 relative)."""
    sc = _relax(*ends, amplitude="1e-4*L", mode=mode, n=n, steps=4, t_end="1e-4*zeta_perp*L**4/A")
    res = run_scene(sc, cache_dir=cache_dir, progress=False)
    L = sc.parameters["L"]
    want = 1e-4 * L
    assert want == pytest.approx(2e-9, rel=1e-15) and sc.parameters["amplitude"] == pytest.approx(want, rel=1e-15)
    assert "amplitude" not in sc.options                        # one value: the parameter (a length)
    x0 = res.arrays["r"][0][0]
    assert np.max(np.abs(res.arrays["r"][0][1])) == 0.0            # a planar deflection along x
    assert _continuous_max(res.arrays["s"], x0) == pytest.approx(want, rel=1e-12)
    assert np.max(np.abs(x0)) <= want * (1 + 1e-12)
    assert res.summary["amplitude"] == pytest.approx(want, rel=1e-12)
    assert res.arrays["mode_amplitude"][0] == pytest.approx(want, rel=1e-12)
    assert res.summary["mode"] == mode and res.summary["ends"] == "-".join(ends)


def test_default_relaxation_amplitude_is_1e6_L(cache_dir):
    sc = _relax(steps=2, t_end="1e-3*zeta_perp*L**4/A")
    sc = sc.__class__(**{**{f: getattr(sc, f) for f in sc.__dataclass_fields__},
                         "parameters": {k: v for k, v in sc.parameters.items() if k != "amplitude"},
                         "given": {k: v for k, v in sc.given.items() if k != "amplitude"}})
    res = run_scene(sc, cache_dir=cache_dir, progress=False)
    L = sc.parameters["L"]
    assert np.max(np.abs(res.arrays["r"][0][0])) == pytest.approx(1e-6 * L, rel=1e-12)
    assert res.summary["amplitude"] == pytest.approx(1e-6 * L, rel=1e-12)


def test_builtin_relaxation_reports_its_requested_amplitude(cache_dir):
    sc = set_values(load("filament-relaxation"), {"steps": "4", "t_end": '"1e-2*zeta_perp*L**4/A"'})
    res = run_scene(sc, cache_dir=cache_dir, progress=False)
    assert res.summary["amplitude"] == pytest.approx(2e-9, rel=1e-12)           # was 4e-14
    assert np.max(np.abs(res.arrays["r"][0][0])) == pytest.approx(2e-9, rel=1e-12)


def test_twirling_dynamics_tip_starts_at_the_amplitude(cache_dir):
    sc = load("twirling")
    src = sc.source.replace('question = "stability"', 'question = "dynamics"')
    src = src.split("[question]")[0] + '[question]\nn = 16\namplitude = "3e-3*L"\nt_end = "1e-3*zeta_perp*L**4/A"\nsteps = 4\n'
    sc = parse(src, default_name="twirl-dyn")
    res = run_scene(sc, cache_dir=cache_dir, progress=False)
    want = 3e-3 * sc.parameters["L"]
    assert res.plan.model == "filament.twirling.dynamics"
    assert res.arrays["r"][0][0, -1] == pytest.approx(want, rel=1e-12)            # the clamped-free mode: tip
    assert np.max(np.abs(res.arrays["r"][0][0])) == pytest.approx(want, rel=1e-12)
    assert res.arrays["tip_amplitude"][0] == pytest.approx(want, rel=1e-12)
    assert res.summary["amplitude"] == pytest.approx(want, rel=1e-12)


def test_driven_base_moves_by_the_amplitude(cache_dir):
    sc = set_values(load("driven-filament"), {"steps_per_period": "16", "n": "16"})
    res = run_scene(sc, cache_dir=cache_dir, progress=False)
    want = 1e-3 * sc.parameters["L"]
    r = res.arrays["r"]
    assert r[0][0, 0] == pytest.approx(want, rel=1e-12)                     # base at x = amplitude at t = 0
    assert np.max(np.abs(r[:, 0, 0])) == pytest.approx(want, rel=1e-12)     # and never further
    assert res.summary["amplitude"] == pytest.approx(want, rel=1e-12)


def test_flat_membrane_modes_start_at_the_amplitude(cache_dir):
    src = ('[scene]\nobject = "flat-membrane"\nquestion = "dynamics"\n[geometry]\nL = "10 um"\n[energy]\n'
           'terms = ["bend"]\n[dissipation]\neta = "1e-3 Pa*s"\n[parameters]\nkappa = "1e-20 J"\n[question]\n'
           'n = 16\nsteps = 4\namplitude = "0.02 um"\nmodes = [[1, 0], [2, 1]]\n')
    res = run_scene(parse(src), cache_dir=cache_dir, progress=False)
    h = res.arrays["h_initial"]
    F = np.fft.fft2(h) / h.size                     # h[y, x]; cos(mx x + my y) has F[my, mx] = amplitude/2
    for mx, my in ((1, 0), (2, 1)):
        assert 2 * abs(F[my, mx]) == pytest.approx(2e-8, rel=1e-12)
    assert res.summary["amplitude"] == pytest.approx(2e-8, rel=1e-12)


# ------------------------------------------------------------------------------ beam modes in scenes
_CHAR = {
    "cf": lambda b: np.cos(b) * np.cosh(b) + 1,              # clamped-free
    "ff": lambda b: np.cos(b) * np.cosh(b) - 1,              # free-free, clamped-clamped
    "hh": lambda b: np.sin(b),                               # hinged-hinged
    "ch": lambda b: np.sin(b) * np.cosh(b) - np.cos(b) * np.sinh(b),   # clamped-hinged, hinged-free
}
_PAIR = {("clamped", "free"): "cf", ("free", "clamped"): "cf", ("free", "free"): "ff", ("clamped", "clamped"): "ff",
         ("hinged", "hinged"): "hh", ("clamped", "hinged"): "ch", ("hinged", "clamped"): "ch", ("hinged", "free"): "ch",
         ("free", "hinged"): "ch"}


def _beta(ends, mode):
    f = _CHAR[_PAIR[ends]]
    g = np.linspace(0.5, (mode + 1.5) * np.pi, 4000)
    k = np.nonzero(np.sign(f(g[:-1])) != np.sign(f(g[1:])))[0][mode - 1]
    return brentq(f, g[k], g[k + 1], xtol=1e-14)


@pytest.mark.slow
@pytest.mark.parametrize("ends,mode", [(e, 1) for e in sorted(_PAIR)] + [(("hinged", "hinged"), 2),
                                                                         (("clamped", "free"), 2),
                                                                         (("clamped", "hinged"), 2)])
def test_every_end_pair_relaxes_at_the_beam_rate(cache_dir, ends, mode):
    """The scene run (SBDF2, 200 steps over 1/rate, n = 24) against (beta_n L)^4 A/(zeta_perp L^4) with
    beta_n from the characteristic equation: the measured error is the SBDF2 time error, 6.6e-6 for
    every pair and mode, so 1e-5 bounds it; both pinned ends make the tip slide."""
    res = run_scene(_relax(*ends, mode=mode, amplitude="1e-6*L"), cache_dir=cache_dir, progress=False)
    s, p = res.summary, res.plan.scene.parameters
    lin = _beta(ends, mode) ** 4 * p["A"] / (p["zeta_perp"] * p["L"] ** 4)
    assert s["linear_decay_rate"] == pytest.approx(lin, rel=1e-12)
    assert abs(s["decay_rate"] / lin - 1) < 1e-5
    pinned = all(e in ("clamped", "hinged") for e in ends)
    assert s["tip_slides"] is pinned and (res.plan.term("ends").status == "constraint") is pinned if pinned else True
    if pinned:
        assert "cannot straighten" in res.plan.term("ends").reason


def test_mode_needs_resolution_and_the_plan_says_so():
    with pytest.raises(SceneError, match=r"question.n: bending mode 3 needs n >= 24"):
        plan(_relax(mode=3, n=16))
    assert plan(_relax(mode=3, n=24)).model == "filament.relaxation"
    with pytest.raises(SceneError, match="question.amplitude: .* too large for mode 1 of a hinged-hinged rod"):
        plan(_relax("hinged", "hinged", amplitude="0.5*L"))
    with pytest.raises(SceneError, match="question.n: the filament solver needs n >= 8"):
        plan(_relax(n=6))
    with pytest.raises(SceneError, match=r"question.steps: .* rate x dt = 1 > 0.5"):      # 1 step over 1/rate
        plan(_relax("hinged", "hinged", mode=2, steps=1))
    assert plan(_relax("hinged", "hinged", mode=2, steps=2)).model == "filament.relaxation"   # rate x dt = 0.5


def test_refusals_name_the_key_and_what_runs():
    with pytest.raises(SceneError, match=r"boundary: model filament.relaxation runs base/tip = free/free.*got motor/free"):
        plan(_relax("motor", "free"))
    tw = load("twirling")
    with pytest.raises(SceneError, match=r"boundary: model filament.twirling runs .*got clamped/hinged"):
        plan(parse(tw.source.replace('base = "motor"\ntip = "free"', 'base = "clamped"\ntip = "hinged"')))
    dyn = tw.source.replace('question = "stability"', 'question = "dynamics"').split("[question]")[0]
    with pytest.raises(SceneError, match=r"filament.twirling.dynamics runs .*got hinged/free.*stability"):
        plan(parse(dyn.replace('base = "motor"', 'base = "hinged"')))
    with pytest.raises(SceneError, match="question.twist: false is not possible"):
        plan(parse(dyn + "[question]\ntwist = false\n"))
    with pytest.raises(SceneError, match="question.n: the twirling eigenproblem needs n >= 16"):
        plan(set_values(tw, {"n": "6"}))
    with pytest.raises(SceneError, match="question.periods"):
        plan(set_values(load("driven-filament"), {"periods": "1"}))
    with pytest.raises(SceneError, match="give question.dt or question.steps, not both"):
        set_values(_relax(), {"dt": '"1 s"', "steps": "3"})
    with pytest.raises(SceneError, match="periodic"):
        plan(parse(load("tube-pearling").source + '\n[boundary]\nends = "periodic"\n'))


def test_question_twist_is_honoured():
    assert plan(_relax(twist=True)).options["twist"] is True
    assert plan(_relax(twist=True)).term("twist").status == "kept"
    off = plan(_relax(twist=False), keep_all=True)
    assert off.options["twist"] is False and off.term("twist").status == "dropped"


# ------------------------------------------------------------------------------ no ignored option
_SHEAR = ('[scene]\nobject = "filament"\nquestion = "dynamics"\n[geometry]\nL = "20 um"\na = "12.5 nm"\n'
          '[energy]\nterms = ["bend"]\n[dissipation]\neta = "1e-3 Pa*s"\n[parameters]\nA = "2.2e-23 J*m"\n'
          'shear_rate = "10 1/s"\n[boundary]\nbase = "free"\ntip = "free"\n[question]\nn = 16\nsteps = 10\n{extra}')


def test_amplitude_in_shear_flow_is_a_flagged_warning(cache_dir, tmp_path, capsys):
    from symgeom.cli import main
    p = plan(parse(_SHEAR.format(extra='amplitude = "0.01*L"\n')))
    assert p.model == "filament.flow"
    assert len(p.warnings) == 1 and p.warnings[0].startswith("amplitude: given but not used")
    assert "starts straight" in p.warnings[0]
    assert "[WARNING] amplitude: given but not used" in p.text() and p.to_dict()["warnings"] == list(p.warnings)
    assert plan(parse(_SHEAR.format(extra=""))).warnings == ()
    f = tmp_path / "shear.toml"
    f.write_text(_SHEAR.format(extra='amplitude = "0.01*L"\nmode = 2\n'))
    rc = main(["scene", "run", str(f), "--out", str(tmp_path / "out"), "--no-progress", "--cache-dir", cache_dir])
    out, err = capsys.readouterr()
    assert rc == 0 and "warning: amplitude: given but not used" in err and "warning: question.mode" in err
    rec = json.loads((tmp_path / "out" / "result.json").read_text())
    assert any(w.startswith("amplitude") for w in rec["plan"]["warnings"])
    assert any(w.startswith("question.mode") for w in rec["plan"]["warnings"])
    rc = main(["scene", "plan", str(f)])
    assert rc == 0 and "[WARNING] question.mode: given but not used by model filament.flow" in capsys.readouterr().out


@pytest.mark.parametrize("scene,values,needle", [
    ("twirling", {"amplitude": "1e-3*L"}, "amplitude: given but not used -- model filament.twirling"),
    ("twirling", {"shear_rate": "1 1/s"}, "shear_rate: given but not used"),
    ("filament-relaxation", {"periods": "3"}, "question.periods: given but not used by model filament.relaxation"),
    ("driven-filament", {"steps": "10"}, "question.steps: given but not used by model filament.driven"),
    ("tube-pearling", {"L": "10 um"}, "L: given but not used -- model tube.pearling"),
    ("ripple", {"q": '["1e6 1/m", "2e6 1/m"]', "modes": "4"}, "question.modes: not used -- question.q lists"),
])
def test_unused_values_are_reported(scene, values, needle):
    p = plan(set_values(load(scene), values))
    assert any(needle in w for w in p.warnings), p.warnings


@pytest.mark.parametrize("name", ["twirling", "filament-relaxation", "driven-filament", "ripple", "tube-pearling",
                                  "tube-buckling", "tether"])
def test_builtin_scenes_use_every_value_they_give(name):
    assert plan(load(name)).warnings == ()


def test_values_used_through_expressions_are_used():
    # zeta_par = "zeta_perp/2" uses the given zeta_perp; C = "A/1.3" is read by the plan (tau_t)
    p = plan(load("filament-relaxation"))
    assert not [w for w in p.warnings if w.startswith(("eta", "zeta", "C", "T"))]


def test_a_runner_reading_an_undeclared_value_is_a_bug(cache_dir, monkeypatch):
    import symgeom.scenes.models as M
    from symgeom.scenemodel import option

    def sneaky(plan_, ctx):
        return M.ModelOutput({"x": option(plan_, "steps", 3)})
    m = M.MODELS["tube.tether"]
    monkeypatch.setattr(M, "MODELS", {**M.MODELS, "tube.tether": M.Model(m.id, m.required, m.optional, sneaky,
                                                                             boundaries=m.boundaries)})
    with pytest.raises(SymgeomError, match="reads option 'steps', which it does not declare"):
        run_scene("tether", cache_dir=cache_dir, progress=False)


# ------------------------------------------------------------------------------ exit codes
def test_sweep_with_a_failed_point_exits_1_and_run_failure_exits_2(cache_dir, tmp_path, capsys):
    from symgeom.cli import main
    src = _relax(n=16, steps=3, t_end="1e-3*zeta_perp*L**4/A", amplitude="1e-4*L").source
    f = tmp_path / "amp.toml"
    f.write_text(src.replace('base = "clamped"\ntip = "free"', 'base = "hinged"\ntip = "hinged"')
                 + '\n[sweep]\namplitude = ["1e-4*L", "1e-3*L", "0.9*L"]\n')
    rc = main(["scene", "sweep", str(f), "--out", str(tmp_path / "sw"), "--processes", "1", "--no-progress",
               "--cache-dir", cache_dir])
    out, err = capsys.readouterr()
    assert rc == 1 and "1 failed" in out and "failed: amplitude=1.8e-05" in out
    rec = json.loads((tmp_path / "sw" / "sweep.json").read_text())
    assert len(rec["failed"]) == 1 and "too large" in rec["failed"][0]["error"]
    # the swept amplitude is the one each point runs with (a [question] copy once kept the file's value)
    ok = [p for p in rec["points"] if p["status"] == "ok"]
    assert [p["summary"]["amplitude"] for p in ok] == pytest.approx([2e-9, 2e-8], rel=1e-12)
    g = tmp_path / "big.toml"
    g.write_text(src.replace('amplitude = "1e-4*L"', 'amplitude = "0.9*L"')
                 .replace('base = "clamped"\ntip = "free"', 'base = "hinged"\ntip = "hinged"'))
    rc = main(["scene", "run", str(g), "--no-progress", "--cache-dir", cache_dir])
    assert rc == 2 and "question.amplitude" in capsys.readouterr().err


# ------------------------------------------------------------------------------ the property walk
_BASES = ("clamped", "free", "hinged", "motor", "driven")
_TIPS = ("free", "clamped", "hinged")
_QUESTIONS = ("dynamics", "stability", "equilibrium")
_DRIVES = {"none": "", "motor": 'omega0 = "2*8.9*A/(zeta_r*L**2)"\n', "driven": 'omega = "2*pi*10 rad/s"\n',
           "shear": 'shear_rate = "10 1/s"\n', "extension": 'strain_rate = "10 1/s"\n'}
_MODES = (None, 1, 3)
_AMPLITUDES = (None, "1e-3*L", "0.3*L")
_TWISTS = (None, True, False)


def _walk_scene(base, tip, question, drive, mode, amp, twist):
    params = 'A = "4e-21 J*m"\nC = "A"\n' + _DRIVES[drive] + (f'amplitude = "{amp}"\n' if amp else "")
    q = {"stability": "n = 16\npoints = 2\n",
         "dynamics": 'n = 16\nt_end = "1e-3*zeta_perp*L**4/A"\nsteps = 3\nperiods = 2\nsteps_per_period = 8\n',
         "equilibrium": ""}[question]
    if mode is not None:
        q += f"mode = {mode}\n"
    if twist is not None:
        q += f"twist = {str(twist).lower()}\n"
    return ('[scene]\nobject = "filament"\nquestion = "%s"\n[geometry]\nL = "50 um"\na = "0.1 um"\n'
            '[energy]\nterms = ["bend", "twist"]\n[dissipation]\neta = "1e-3 Pa*s"\n[parameters]\n%s'
            '[boundary]\nbase = "%s"\ntip = "%s"\n[question]\n%s' % (question, params, base, tip, q))


def _finite(v):
    if isinstance(v, bool) or isinstance(v, str) and v not in ("nan", "inf", "-inf"):
        return True
    if isinstance(v, (int, float)):
        return math.isfinite(v)
    if isinstance(v, (list, tuple)):
        return all(_finite(x) for x in v)
    return not isinstance(v, str)


@pytest.mark.slow
def test_every_filament_scene_either_is_refused_or_runs(cache_dir):
    """Walk every combination of end pair x question x drive x mode x amplitude x question.twist (6075
    scenes): the format refuses it, the plan refuses it with a reason naming a key, or it runs a
    short run (3 steps, n = 16) to finite results.  No combination plans and then fails."""
    t0 = time.perf_counter()
    counts = {"format": 0, "plan": 0, "ran": 0}
    models, bad = set(), []
    for combo in itertools.product(_BASES, _TIPS, _QUESTIONS, _DRIVES, _MODES, _AMPLITUDES, _TWISTS):
        text = _walk_scene(*combo)
        try:
            sc = parse(text, default_name="walk")
        except SceneError:
            counts["format"] += 1
            continue
        try:
            p = plan(sc)
        except SceneError as e:
            head = str(e).split(":")[0]              # the reason names the key (section.key) or the section
            assert "." in head or head in ("boundary", "parameters", "energy", "geometry", "question"), str(e)
            counts["plan"] += 1
            continue
        try:
            res = run_scene(p, cache_dir=cache_dir, progress=False)
        except SymgeomError as e:
            bad.append((combo, p.model, str(e)[:200]))
            continue
        counts["ran"] += 1
        models.add(p.model)
        nonfinite = {k: v for k, v in res.summary.items() if not _finite(v)}
        if nonfinite or not all(np.all(np.isfinite(np.asarray(a, dtype=float))) for a in res.arrays.values()):
            bad.append((combo, p.model, f"non-finite results {nonfinite}"))
    assert not bad, bad[:5]
    assert sum(counts.values()) == 5 * 3 * 3 * 5 * 3 * 3 * 3
    assert models == {"filament.relaxation", "filament.twirling", "filament.twirling.dynamics", "filament.driven",
                      "filament.flow"}
    assert counts["ran"] > 200 and counts["plan"] > 500, counts
    print(f"\nwalk: {counts} in {time.perf_counter() - t0:.1f} s")

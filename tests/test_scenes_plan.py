"""The plan: scale analysis of Sec. II and the keep/drop/constraint decisions (issue 10).

Mutation-style: each decision is flipped by moving the parameter that justifies it across its
threshold.
"""

import json
import math

import functools

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from symgeom.mechanics import scales as sc
from symgeom.scenes.plan import Plan, Scale, Term, plan
from symgeom.scenes.rules import DROP, FLAG
from symgeom.scenes.scene import SceneError, load
from symgeom.scenes.spec import set_values

MODELS = {"twirling": "filament.twirling", "ripple": "membrane.ripple", "tube-pearling": "tube.pearling",
          "tube-buckling": "tube.buckling", "tether": "tube.tether", "filament-relaxation": "filament.relaxation",
          "driven-filament": "filament.driven"}


_TUBE = functools.lru_cache(maxsize=None)(lambda: load("tube-pearling"))
_RELAX = functools.lru_cache(maxsize=None)(lambda: load("filament-relaxation"))


@pytest.fixture(scope="module")
def scenes():
    return {n: load(n) for n in MODELS}


def _set(scene, **texts):
    return set_values(scene, texts)


@pytest.mark.parametrize("name", sorted(MODELS))
def test_every_builtin_plans(scenes, name):
    p = plan(scenes[name])
    assert isinstance(p, Plan) and p.model == MODELS[name]
    assert "bend" in p.kept()
    txt = p.text()
    for t in p.terms:
        assert t.name in txt and t.status in txt
    for s in p.scales:
        assert isinstance(s, Scale) and math.isfinite(s.value) and s.formula is not None
    d = json.loads(json.dumps(p.to_dict()))
    assert d["model"] == MODELS[name] and len(d["terms"]) == len(p.terms)


def test_scales_match_sec2_formulas(scenes):
    s = scenes["filament-relaxation"]
    p, q = plan(s), s.parameters
    assert p.scale("tau_b").value == pytest.approx(sc.tau_bend_rft(q["zeta_perp"], q["L"], q["A"]).value, rel=1e-14)
    assert p.scale("tau_t").value == pytest.approx(q["zeta_r"] * q["L"] ** 2 / q["C"], rel=1e-14)
    assert p.scale("tau_s/tau_b").value == pytest.approx((q["a"] / q["L"]) ** 2, rel=1e-14)
    assert p.scale("l_p").value == pytest.approx(q["A"] / (sc.K_B * 300.0), rel=1e-14)
    t = plan(scenes["tether"])
    k, g = scenes["tether"].parameters["kappa"], scenes["tether"].parameters["gamma"]
    assert t.scale("R").value == pytest.approx(math.sqrt(k / (2 * g)), rel=1e-14)
    assert t.scale("F").value == pytest.approx(2 * math.pi * math.sqrt(2 * k * g), rel=1e-14)
    r = plan(scenes["ripple"]).scale("tau_s/tau_b").value
    assert r == pytest.approx(1e-20 / (0.2 * 1e-10), rel=1e-12)     # kappa/(k L^2), SOPC of Sec. II C


def test_stretching_is_a_constraint_with_its_number(scenes):
    t = plan(scenes["filament-relaxation"]).term("stretching")
    assert t.status == "constraint" and "tau_s/tau_b" in t.reason and "inextensible" in t.reason
    assert t.ratio == pytest.approx((12.5e-9 / 20e-6) ** 2) and not t.flagged
    # a thicker filament: (a/L)^2 within a factor 10 of the threshold -> flagged constraint
    thick = plan(_set(scenes["filament-relaxation"], a="0.25*L")).term("stretching")
    assert thick.status == "constraint" and thick.flagged and DROP / FLAG <= thick.ratio < DROP
    with pytest.raises(SceneError, match="not slender"):
        plan(_set(scenes["filament-relaxation"], a="0.4*L"))


def test_twist_dropped_for_relaxation_kept_for_twirling(scenes):
    rel = plan(scenes["filament-relaxation"])
    tw = rel.term("twist")
    assert tw.status == "dropped" and "decouples from shape at linear order" in tw.reason and not tw.flagged
    assert rel.options["twist"] is False and "twist" not in rel.kept()
    forced = plan(scenes["filament-relaxation"], keep_all=True)
    assert forced.term("twist").status == "kept" and forced.options["twist"] is True and forced.keep_all
    twirl = plan(scenes["twirling"])
    assert twirl.term("twist").status == "kept" and "motor" in twirl.term("twist").reason
    assert twirl.options == {"twist": True, "base": "clamped"}
    # a motor in a dynamics scene: twirling dynamics, twist kept
    dyn = set_values(load("filament-relaxation"), {"omega0": "10*A/(zeta_r*L**2)"})
    p = plan(dyn)
    assert p.model == "filament.twirling.dynamics" and p.term("twist").status == "kept"
    # large initial deflection: the (second-order) twist-shape coupling is near the threshold -> flagged
    big = plan(_set(scenes["filament-relaxation"], amplitude="0.2*L")).term("twist")
    assert big.status == "dropped" and big.flagged and big.ratio == pytest.approx(0.04)


def test_twirling_needs_a_motor(scenes):
    with pytest.raises(SceneError, match="omega0"):
        plan(_set(scenes["twirling"], omega0="0 rad/s"))


def test_membrane_viscosity_flips_with_lsd_over_a(scenes):
    p = plan(scenes["tube-pearling"])
    assert p.term("membrane-viscosity").status == "kept" and p.term("membrane-viscosity").ratio == pytest.approx(1000)
    assert p.term("solvent-viscosity").status == "kept"
    near = plan(_set(scenes["tube-pearling"], l_SD="0.05*a")).term("membrane-viscosity")
    assert near.status == "dropped" and near.flagged and "l_SD/a = 0.05" in near.reason
    far = plan(_set(scenes["tube-pearling"], l_SD="0.001*a"))
    assert far.term("membrane-viscosity").status == "dropped" and not far.term("membrane-viscosity").flagged
    assert far.options["membrane_viscosity"] is False
    assert plan(_set(scenes["tube-pearling"], l_SD="0.001*a"), keep_all=True).term("membrane-viscosity").status == "kept"
    # at the threshold itself: kept
    assert plan(_set(scenes["tube-pearling"], l_SD=f"{DROP}*a")).term("membrane-viscosity").status == "kept"


def test_tube_model_follows_the_pressure_sign(scenes):
    assert plan(_set(scenes["tube-pearling"], pbar="-6")).model == "tube.buckling"
    assert plan(_set(scenes["tube-buckling"], pbar="3")).model == "tube.pearling"
    assert plan(scenes["tube-pearling"]).options["regime"] == "pearling"
    assert plan(_set(scenes["tube-pearling"], pbar="0.5")).options["regime"] == "stable"
    assert plan(_set(scenes["tube-buckling"], pbar="-4")).options["regime"] == "stable"
    assert plan(scenes["tube-buckling"]).options["regime"] == "buckling"
    # pressure given in Pa instead of pbar: the same plan
    s = scenes["tube-pearling"]
    p = _set(s, p="3*kappa/a**3")
    assert plan(p).options["pbar"] == pytest.approx(3.0, rel=1e-12)


def test_tube_tension_from_pressure_is_homogeneous(scenes):
    s = scenes["tube-pearling"]
    k, a = s.parameters["kappa"], s.parameters["a"]
    # eq. gispk with dimensions restored: gamma = p a + kappa/(2 a^2)
    assert s.parameters["gamma"] == pytest.approx(3 * k / a**2 + k / (2 * a**2), rel=1e-12)
    g = _set(s, gamma="3.5*kappa/a**2")
    assert g.parameters["pbar"] == pytest.approx(3.0, rel=1e-12)


def test_tension_on_a_ripple_flips(scenes):
    s = scenes["ripple"]
    assert plan(s).term("tension").status == "kept"
    k, L = s.parameters["kappa"], s.parameters["L"]
    q2 = (2 * math.pi / L) ** 2
    near = plan(_set(s, gamma=f"{0.05 * k * q2!r} N/m")).term("tension")
    assert near.status == "dropped" and near.flagged and near.ratio == pytest.approx(0.05)
    tiny = plan(_set(s, gamma=f"{1e-4 * k * q2!r} N/m"))
    assert tiny.term("tension").status == "dropped" and not tiny.term("tension").flagged
    assert tiny.options["tension"] is False
    assert plan(_set(s, gamma=f"{1e-4 * k * q2!r} N/m"), keep_all=True).options["tension"] is True
    zero = plan(_set(s, gamma="0 N/m"))
    assert zero.term("tension").status == "dropped" and zero.options["tension"] is False
    mv = plan(s).term("membrane-viscosity")
    assert mv.status == "dropped" and mv.ratio > 1 and not mv.flagged    # V = 0 argument, whatever l_SD q


def test_inertia_and_reynolds_number(scenes):
    t = plan(scenes["filament-relaxation"]).term("inertia")
    assert t.status == "dropped" and t.ratio < DROP / FLAG and not t.flagged
    s = scenes["filament-relaxation"]
    rho_near = plan(_set(s, rho="1e6 kg/m^3")).term("inertia")          # Re x 1000
    assert rho_near.flagged and rho_near.ratio == pytest.approx(1000 * t.ratio, rel=1e-12)
    with pytest.raises(SceneError, match="Reynolds number"):
        plan(_set(s, rho="1e9 kg/m^3"))


def test_thermal_fluctuations_flagged_for_a_floppy_filament(scenes):
    s = scenes["filament-relaxation"]
    assert not plan(s).term("thermal-fluctuations").flagged
    floppy = plan(_set(s, A="4e-26 J*m")).term("thermal-fluctuations")   # actin-like: l_p ~ 10 um ~ L
    assert floppy.status == "dropped" and floppy.flagged and floppy.ratio > DROP


def test_tether_requires_positive_tension(scenes):
    with pytest.raises(SceneError, match="positive tension"):
        plan(_set(scenes["tether"], gamma="-1e-5 N/m"))


def test_unsupported_and_missing():
    from symgeom.scenes.scene import Scene

    with pytest.raises(SceneError, match="not supported"):
        plan(Scene("x", "flat-membrane", "equilibrium", parameters={"kappa": 1e-20, "eta": 1e-3}))
    with pytest.raises(SceneError, match="needs"):
        plan(Scene("x", "tube", "equilibrium", parameters={"kappa": 1e-20}))
    with pytest.raises(SceneError, match="needs L, A, zeta_perp"):
        plan(Scene("x", "filament", "dynamics", parameters={"eta": 1e-3}))


def test_term_and_plan_objects():
    with pytest.raises(SceneError, match="status"):
        Term("x", "maybe", "")
    p = plan(load("tether"))
    with pytest.raises(SceneError, match="no term"):
        p.term("twist")
    with pytest.raises(SceneError, match="no scale"):
        p.scale("tau_b")
    assert p.flagged == ()
    with pytest.raises(TypeError):
        p.options["x"] = 1


def test_spontaneous_curvature(scenes):
    from symgeom.scenes.spec import parse

    src = scenes["tube-pearling"].source.replace('terms = ["bend", "tension", "pressure", "stretching"]',
                                                 'terms = ["bend", "tension", "pressure", "stretching", "spontaneous"]')
    small = parse(src.replace("pbar = 3.0", 'pbar = 3.0\nc0 = "0.05/a"'))
    t = plan(small).term("spontaneous")
    assert t.status == "dropped" and t.flagged and t.ratio == pytest.approx(0.05)
    large = plan(parse(src.replace("pbar = 3.0", 'pbar = 3.0\nc0 = "0.5/a"')))   # carried by the tube model
    assert large.term("spontaneous").status == "kept" and large.options["spontaneous"] is True
    with pytest.raises(SceneError, match="spontaneous curvature matters"):          # a tether does not carry it
        plan(parse(scenes["tether"].source.replace('terms = ["bend", "tension"]',
                                                   'terms = ["bend", "tension", "spontaneous"]')
                   .replace('gamma = ', 'c0 = "10 1/um"\ngamma = ')))
    with pytest.raises(SceneError, match="'spontaneous' needs parameter 'c0'"):
        parse(src)


@settings(max_examples=40, deadline=None)
@given(log_ratio=st.floats(-4, 4))
def test_membrane_viscosity_decision_property(log_ratio):
    s = _TUBE().with_parameters(l_SD=10.0 ** log_ratio * 1e-6)
    t = plan(s).term("membrane-viscosity")
    r = 10.0 ** log_ratio
    assert t.ratio == pytest.approx(r, rel=1e-9)
    assert (t.status == "kept") == (r >= DROP)
    assert t.flagged == (DROP / FLAG <= r < DROP)


@settings(max_examples=40, deadline=None)
@given(frac=st.floats(1e-4, 0.31))
def test_stretching_constraint_property(frac):
    s = _RELAX().with_parameters(a=frac * 20e-6)
    t = plan(s).term("stretching")
    assert t.status == "constraint" and t.ratio == pytest.approx(frac**2, rel=1e-9)
    assert t.flagged == (frac**2 >= DROP / FLAG)


@pytest.mark.parametrize("name", sorted(MODELS))
def test_plans_satisfy_the_runners_contract(scenes, name):
    """Every built-in plan names a registered model whose required parameters are present."""
    from symgeom.scenes.models import MODELS as RUNNERS, check_parameters

    p = plan(scenes[name])
    assert p.model in RUNNERS
    assert set(RUNNERS[p.model].plan_requires) <= set(p.scene.parameters)
    check_parameters(p)


def test_flat_membrane_dynamics_and_tether_pressure():
    from symgeom.scenes.spec import parse

    flat = parse('[scene]\nobject = "flat-membrane"\nquestion = "dynamics"\n[geometry]\nL = "10 um"\n'
                 '[energy]\nterms = ["bend"]\n[dissipation]\neta = "1e-3 Pa*s"\n[parameters]\nkappa = "1e-20 J"\n'
                 '[question]\nn = 16\nmodes = [[1, 0], [2, 1]]\nt_end = "1 s"\n')
    p = plan(flat)
    assert p.model == "membrane.flat.dynamics" and p.options["tension"] is False
    assert flat.options["modes"] == ((1, 0), (2, 1)) and flat.options["t_end"] == 1.0
    assert p.term("stretching").reason.endswith("(k not given)")
    with pytest.raises(SceneError, match=r"\[i, j\]"):
        parse(flat.source.replace("modes = [[1, 0], [2, 1]]", "modes = [1, 2]"))
    teth = set_values(load("tether"), {"p": "1 Pa"})
    t = plan(teth).term("pressure")
    R = plan(teth).scale("R").value
    assert t.status == "dropped" and t.ratio == pytest.approx(1.0 * R / 1e-5)


def test_filament_equilibrium_unsupported():
    from symgeom.scenes.spec import parse

    src = load("filament-relaxation").source.replace('question = "dynamics"', 'question = "equilibrium"')
    src = src.replace("amplitude = \"1e-4*L\"\nn = 24\nsteps = 200\n", "")
    with pytest.raises(SceneError, match="not supported for a filament"):
        plan(parse(src))


def test_tube_between_the_thresholds_is_reported_stable(scenes):
    t = plan(_set(scenes["tube-pearling"], pbar="-3")).term("tension")
    assert "linearly stable" in t.reason and "drives" not in t.reason
    assert "drives the buckling instability" in plan(scenes["tube-buckling"]).term("tension").reason
    assert "drives the pearling instability" in plan(scenes["tube-pearling"]).term("tension").reason


def test_tube_rate_scale_follows_the_dominant_viscosity(scenes):
    sc = scenes["tube-pearling"]
    a, kappa, eta = sc.parameters["a"], sc.parameters["kappa"], sc.parameters["eta"]
    solvent = plan(_set(sc, l_SD="0.001*a")).term("bend").reason           # membrane viscosity dropped
    assert "kappa/(eta a^3)" in solvent and f"{kappa / (eta * a**3):.3g}" in solvent
    assert "kappa/(eta_s a^2)" in plan(sc).term("bend").reason


_FLOW = ('[scene]\nobject = "filament"\nquestion = "dynamics"\n[geometry]\nL = "20 um"\na = "12.5 nm"\n'
         '[energy]\nterms = ["bend"]\n[dissipation]\neta = "1e-3 Pa*s"\n[parameters]\nA = "2.2e-23 J*m"\n'
         '{flow}\n[boundary]\nbase = "{base}"\ntip = "free"\n')


def test_filament_in_a_background_flow_plans_the_elasto_viscous_number():
    from symgeom.scenes.spec import parse
    s = parse(_FLOW.format(flow='shear_rate = "10 1/s"', base="free"))
    p = plan(s)
    assert p.model == "filament.flow" and p.options["flow"] == "shear"
    mu = s.parameters["zeta_perp"] * 10 * s.parameters["L"] ** 4 / s.parameters["A"]
    assert p.scale("mu_bar").value == pytest.approx(mu, rel=1e-12)
    assert p.term("background-flow").status == "kept" and f"{mu:.3g}" in p.term("background-flow").reason
    assert p.term("twist").status == "dropped"
    assert plan(parse(_FLOW.format(flow='strain_rate = "1 Hz"', base="free"))).options["flow"] == "extension"
    with pytest.raises(SceneError, match="free at both ends"):
        plan(parse(_FLOW.format(flow='shear_rate = "10 1/s"', base="clamped")))
    with pytest.raises(SceneError, match="not both"):
        plan(parse(_FLOW.format(flow='shear_rate = "10 1/s"\nstrain_rate = "1 1/s"', base="free")))
    with pytest.raises(SceneError, match="shear_rate: missing unit"):
        parse(_FLOW.format(flow='shear_rate = 10', base="free"))

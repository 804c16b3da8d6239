"""Scene files: parsing, units, restricted expressions, validation (issue 10, description side)."""

import json
import math

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from symgeom.errors import SymgeomError
from symgeom.scenes.expr import ExprError, parse_value
from symgeom.scenes.quantities import PREFIXES, UnitError, parse_unit
from symgeom.scenes.scene import Scene, SceneError, Sweep, builtin_names, load
from symgeom.scenes.spec import PARAMETERS, parse, set_values
from symgeom.units import ENERGY, VISCOSITY, Dim

BUILTINS = ("twirling", "ripple", "tube-pearling", "tube-buckling", "tether", "filament-relaxation",
            "driven-filament")

FILAMENT = """
[scene]
name = "demo"
object = "filament"
question = "dynamics"
[geometry]
L = "10 um"
a = "10 nm"
[energy]
terms = ["bend", "twist"]
[dissipation]
eta = "1e-3 Pa*s"
[parameters]
A = "4e-26 J*m"
C = "A"
"""

TUBE = """
[scene]
object = "tube"
question = "stability"
[geometry]
a = "1 um"
[dissipation]
eta = "1e-3 Pa*s"
eta_s = "1e-6 Pa*s*m"
[parameters]
kappa = "1e-19 J"
pbar = 3.0
"""


def _with(base, section, line):
    """``base`` with ``line`` added at the end of ``[section]`` (or a new section)."""
    head = f"[{section}]"
    if head not in base:
        return base + f"\n{head}\n{line}\n"
    i = base.index(head) + len(head)
    j = base.find("\n[", i)
    j = len(base) if j < 0 else j
    return base[:j] + f"\n{line}" + base[j:]


def _replace(base, old, new):
    assert old in base
    return base.replace(old, new)


def _rejects(text, *needles):
    with pytest.raises(SceneError) as e:
        parse(text)
    msg = str(e.value)
    for n in needles:
        assert n in msg, msg
    return msg


# ------------------------------------------------------------------ built-ins
def test_builtin_names():
    assert set(BUILTINS) <= set(builtin_names())


@pytest.mark.parametrize("name", BUILTINS)
def test_every_builtin_loads(name):
    s = load(name)
    assert isinstance(s, Scene) and s.name == name and s.description
    assert all(isinstance(v, float) and math.isfinite(v) for v in s.parameters.values())
    assert set(s.parameters) <= set(PARAMETERS[s.object])
    json.dumps(s.to_dict())
    assert s.source.startswith("#")  # the file's comment citing the review is recorded


def test_builtin_values_are_si():
    s = load("ripple")
    assert s.parameters["kappa"] == 1e-20 and s.parameters["L"] == 1e-05 and s.parameters["eta_s"] == 1e-9
    t = load("tube-pearling")
    assert t.parameters["l_SD"] == pytest.approx(1e-3, rel=1e-12)
    assert t.parameters["eta_s"] == pytest.approx(1e-6, rel=1e-12)      # derived eta_s = l_SD eta
    assert t.derived["eta_s"] == "l_SD*eta"
    assert t.parameters["p"] == pytest.approx(3 * 1e-19 / 1e-18, rel=1e-12)


def test_load_path_and_errors(tmp_path):
    f = tmp_path / "mine.toml"
    f.write_text(FILAMENT)
    s = load(f)
    assert s.name == "demo" and s.origin == str(f)
    f2 = tmp_path / "noname.toml"
    f2.write_text(FILAMENT.replace('name = "demo"\n', ""))
    assert load(str(f2)).name == "noname"
    with pytest.raises(SceneError, match="does not exist"):
        load(tmp_path / "missing.toml")
    with pytest.raises(SceneError, match="did you mean 'tether'"):
        load("tehter")


# ------------------------------------------------------------------ units
@pytest.mark.parametrize("text, factor, dim", [
    ("m", 1.0, Dim.of(length=1)), ("um", 1e-6, Dim.of(length=1)), ("J", 1.0, ENERGY), ("pN*nm", 1e-21, ENERGY),
    ("Pa*s", 1.0, VISCOSITY), ("N s/m^2", 1.0, VISCOSITY), ("kg/m^3", 1.0, Dim.of(mass=1, length=-3)),
    ("rad/s", 1.0, Dim.of(time=-1)), ("Hz", 1.0, Dim.of(time=-1)), ("1/s", 1.0, Dim.of(time=-1)),
    ("J/(m**2)", 1.0, ENERGY / Dim.of(length=2)), ("eV", 1.602176634e-19, ENERGY), ("m^-1", 1.0, Dim.of(length=-1)),
])
def test_units(text, factor, dim):
    u = parse_unit(text)
    assert float(u.factor) == pytest.approx(factor, rel=1e-15) and u.dim == dim


@pytest.mark.parametrize("text, token", [("furlong", "furlong"), ("m2", "2"), ("J^x", "x"), ("m^(1/2)", "integer"),
                                         ("", "empty"), ("kg$", "$")])
def test_bad_units(text, token):
    with pytest.raises(UnitError) as e:
        parse_unit(text)
    assert token in str(e.value)


def test_prefix_exact():
    assert parse_value("L", "10 um").evaluate({})[0] == 1e-05
    assert parse_value("a", "3.5 nm").evaluate({})[0] == 3.5e-09


@settings(max_examples=60, deadline=None)
@given(x=st.floats(1e-3, 1e3), prefix=st.sampled_from(sorted(set(PREFIXES) - {"µ", "μ"})))
def test_prefix_scaling(x, prefix):
    v, d = parse_value("L", f"{x!r} {prefix}m").evaluate({})
    assert d == Dim.of(length=1)
    assert v == pytest.approx(x * 10.0 ** PREFIXES[prefix], rel=1e-14)


# ------------------------------------------------------------------ expressions
def test_expressions_evaluate_with_dimensions():
    env = {"eta": (1e-3, VISCOSITY), "L": (1e-5, Dim.of(length=1)), "a": (1e-8, Dim.of(length=1))}
    v, d = parse_value("zeta_perp", "4*pi*eta/log(L/a)").evaluate(env)
    assert v == pytest.approx(4 * math.pi * 1e-3 / math.log(1000)) and d == VISCOSITY
    v, d = parse_value("x", "sqrt(L*a)").evaluate(env)
    assert d == Dim.of(length=1) and v == pytest.approx(math.sqrt(1e-13))
    v, d = parse_value("w", "2*pi*10 rad/s").evaluate({})
    assert v == pytest.approx(20 * math.pi) and d == Dim.of(time=-1)
    v, _ = parse_value("x", "-(2**-1) + 1").evaluate({})
    assert v == 0.5
    A = (4e-26, ENERGY * Dim.of(length=1))
    v, d = parse_value("C", "0.8*A").evaluate({"A": A})       # A is the bending modulus, not the ampere
    assert v == pytest.approx(3.2e-26) and d == A[1]


@pytest.mark.parametrize("text, token", [
    ("__import__('os').system('ls')", ".system"), ("__import__('os')", "__import__"),
    ("eta.real", ".real"), ("().__class__", "__class__"), ("eval('1')", "eval"), ("open('x')", "open"),
    ("lambda: 1", "Lambda"), ("'abc'", "abc"), ("[1, 2]", "List"), ("x[0]", "Subscript"), ("2^3", "^"),
    ("sqrt(x=1)", "one positional"), ("1 if 1 else 2", "IfExp"), ("True", "True"), ("1j", "1j"),
    ("_secret", "_secret"), ("sqrt", "without a call"), ("1 < 2", "Compare"), ("(1,", "cannot parse"),
    ("0.8 A", "write products with '*'"),
])
def test_forbidden_expressions(text, token):
    with pytest.raises(ExprError) as e:
        parse_value("kappa", text).evaluate({"x": (1.0, Dim())})
    msg = str(e.value)
    assert msg.startswith("kappa:") and token in msg, msg


@pytest.mark.parametrize("text, token", [
    ("L + eta", "inconsistent dimensions"), ("exp(L)", "dimensionless"), ("log(-1)", "non-positive"),
    ("L**eta", "exponent"), ("1/0", "ZeroDivisionError"), ("sqrt(-1)", "negative"), ("10.0**400", "Overflow"),
    ("L**a", "exponent"),
])
def test_expression_dimension_errors(text, token):
    env = {"eta": (1e-3, VISCOSITY), "L": (1e-5, Dim.of(length=1)), "a": (0.5, Dim())}
    with pytest.raises(ExprError) as e:
        parse_value("key", text).evaluate(env)
    assert token in str(e.value) and "key" in str(e.value)


def test_forbidden_expression_in_file():
    _rejects(_replace(FILAMENT, 'C = "A"', "C = \"__import__('os').system('echo hi')\""), "parameters.C", ".system")
    _rejects(_replace(FILAMENT, 'C = "A"', 'C = "A.__class__"'), "parameters.C", "__class__")


# ------------------------------------------------------------------ validation
def test_minimal_file_parses_and_derives_drag():
    s = parse(FILAMENT)
    p = s.parameters
    assert p["zeta_perp"] == pytest.approx(4 * math.pi * 1e-3 / math.log(1000), rel=1e-14)
    assert p["zeta_par"] == pytest.approx(p["zeta_perp"] / 2, rel=1e-14)
    assert p["zeta_r"] == pytest.approx(4 * math.pi * 1e-3 * 1e-16, rel=1e-14)
    assert p["C"] == p["A"] and s.given["C"] == "A"
    assert set(s.dissipation) == {"eta", "zeta_perp", "zeta_par", "zeta_r"}
    assert s.boundary == {"base": "clamped", "tip": "free"}


def test_unknown_keys_suggest():
    _rejects(_with(FILAMENT, "parameters", 'omega00 = "1 Hz"'), "parameters.omega00", "unknown key",
             "did you mean 'omega0'")
    _rejects(_with(TUBE, "parameters", 'kapa = "1e-19 J"'), "parameters.kapa", "did you mean 'kappa'")
    _rejects(_with(FILAMENT, "scene", 'questoin = "x"'), "scene.questoin", "did you mean 'question'")
    _rejects(FILAMENT + '\n[paramters]\nx = 1\n', "[paramters]", "did you mean 'parameters'")
    _rejects(_with(FILAMENT, "dissipation", 'zeta_prep = "1 Pa*s"'), "dissipation.zeta_prep", "zeta_perp")
    _rejects(_with(FILAMENT, "question", "nn = 3"), "question.nn", "did you mean 'n'")
    _rejects(_with(FILAMENT, "boundary", 'bsae = "free"'), "boundary.bsae", "did you mean 'base'")
    _rejects(_with(TUBE, "sweep", "pbra = [1.0]"), "sweep.pbra", "did you mean 'pbar'")


def test_missing_unit():
    _rejects(_replace(FILAMENT, 'A = "4e-26 J*m"', "A = 4e-26"), "parameters.A", "missing unit", "J*m")
    _rejects(_replace(FILAMENT, 'L = "10 um"', 'L = "10"'), "geometry.L", "missing unit")


def test_wrong_dimension():
    _rejects(_replace(FILAMENT, 'A = "4e-26 J*m"', 'A = "4e-26 J"'), "parameters.A", "inconsistent dimension",
             "energy*length")
    _rejects(_replace(TUBE, 'eta = "1e-3 Pa*s"', 'eta = "1e-3 Pa"'), "dissipation.eta", "viscosity")
    _rejects(_replace(FILAMENT, 'C = "A"', 'C = "A/L"'), "parameters.C", "inconsistent dimension")


@pytest.mark.parametrize("old, new, key", [
    ('A = "4e-26 J*m"', 'A = "-4e-26 J*m"', "parameters.A"),
    ('a = "10 nm"', 'a = "-10 nm"', "geometry.a"),
    ('eta = "1e-3 Pa*s"', 'eta = "0 Pa*s"', "dissipation.eta"),
    ('C = "A"', 'C = "-A"', "parameters.C"),
])
def test_unphysical_values(old, new, key):
    msg = _rejects(_replace(FILAMENT, old, new), key, "unphysical")
    assert ("negative" in msg) or ("zero" in msg)


def test_unphysical_tube_and_membrane():
    _rejects(_replace(TUBE, 'a = "1 um"', 'a = "-1 um"'), "geometry.a", "unphysical")
    _rejects(_replace(TUBE, 'kappa = "1e-19 J"', 'kappa = "-1e-19 J"'), "parameters.kappa", "negative")
    _rejects(_replace(TUBE, 'eta_s = "1e-6 Pa*s*m"', 'eta_s = "0 Pa*s*m"'), "dissipation.eta_s", "zero")
    # a radius not smaller than the length: no slender filament
    _rejects(_replace(FILAMENT, 'a = "10 nm"', 'a = "20 um"'), "geometry.a", "slender")


def test_other_rejections():
    _rejects(_replace(FILAMENT, 'object = "filament"', 'object = "sheet"'), "scene.object", "sheet")
    _rejects(FILAMENT.replace('question = "dynamics"\n', ""), "scene.question", "missing")
    _rejects(_with(TUBE, "parameters", 'p = "1 Pa"'), "over-determined", "pbar")
    _rejects(_replace(FILAMENT, 'C = "A"', 'C = "D"'), "parameters.C", "unknown name 'D'")
    _rejects(_replace(FILAMENT, 'C = "A"', 'C = "C*1"'), "circular")
    _rejects(_replace(FILAMENT, 'terms = ["bend", "twist"]', 'terms = ["bend", "twsit"]'), "energy.terms",
             "did you mean 'twist'")
    _rejects(_replace(FILAMENT, 'terms = ["bend", "twist"]', 'terms = ["twist"]'), "needs 'bend'")
    _rejects(_replace(FILAMENT, 'C = "A"\n', "") .replace('[energy]', '[energy]'), "'twist' needs parameter 'C'")
    _rejects(_with(FILAMENT, "question", 't_end = "1 s"\ndt = "2 s"'), "question.dt", "exceeds")
    _rejects(_with(FILAMENT, "question", 'dt = "2 m"'), "question.dt", "inconsistent dimension")
    _rejects(_with(FILAMENT, "question", "n = 0"), "question.n", "positive integer")
    _rejects(_with(FILAMENT, "boundary", 'tip = "glued"'), "boundary.tip", "glued")
    _rejects("x = [", "invalid TOML")
    _rejects(_with(TUBE, "sweep", "kappa = []"), "sweep.kappa", "empty")
    _rejects(_with(TUBE, "sweep", 'k = ["0.1 N/m"]'), "sweep.k", "not set")
    _rejects(_with(TUBE, "question", "q_range = [2.0, 1.0]"), "question.q_range", "min < max")


# ------------------------------------------------------------------ values, sweeps, overrides
def test_sweep_values_and_points():
    s = load("tube-pearling")
    assert s.sweep.names == ("pbar", "l_SD")
    a = s.parameters["a"]
    assert s.sweep.axes[1][1] == pytest.approx((10 * a, 100 * a, 1000 * a), rel=1e-12)
    pts = s.sweep.points()
    # p-bar from the stable side (0.5 < 1) through pearling: the diagram shows the threshold
    assert len(pts) == 12 and pts[0] == {"pbar": 0.5, "l_SD": s.sweep.axes[1][1][0]}
    assert [p["pbar"] for p in pts[:4]] == [0.5, 0.5, 0.5, 1.5]
    assert Sweep().points() == []
    with pytest.raises(SceneError, match="duplicate"):
        Sweep((("x", (1.0,)), ("x", (2.0,))))


def test_range_table():
    s = parse(_with(TUBE, "sweep", 'pbar = {start = 1.0, stop = 100.0, num = 3, spacing = "log"}'))
    assert s.sweep.axes[0][1] == pytest.approx((1.0, 10.0, 100.0))
    _rejects(_with(TUBE, "sweep", "pbar = {start = 1.0, stop = 2.0}"), "sweep.pbar", "num")
    _rejects(_with(TUBE, "sweep", "pbar = {start = 1.0, stop = 2.0, num = 2, step = 1}"), "sweep.pbar.step")


def test_with_parameters_reevaluates_expressions():
    s = load("filament-relaxation")
    t = s.with_parameters(eta=2e-3)
    assert t.parameters["zeta_perp"] == pytest.approx(2 * s.parameters["zeta_perp"], rel=1e-14)
    assert t.parameters["zeta_par"] == pytest.approx(2 * s.parameters["zeta_par"], rel=1e-14)
    assert t.dissipation["eta"] == 2e-3 and s.parameters["eta"] == 1e-3   # immutable original
    u = t.with_parameters(A=1e-23)                                         # twice: the SI strings re-parse
    assert u.parameters["eta"] == 2e-3 and u.parameters["C"] == pytest.approx(1e-23 / 1.3)
    with pytest.raises(SceneError, match="did you mean 'kappa'"):
        load("tether").with_parameters(kapa=1.0)
    with pytest.raises(SceneError, match="unphysical"):
        s.with_parameters(A=-1.0)
    tube = load("tube-pearling").with_parameters(pbar=-6.0)
    assert tube.parameters["p"] == pytest.approx(-6 * tube.parameters["kappa"] / tube.parameters["a"] ** 3)
    with pytest.raises(TypeError):
        s.parameters["A"] = 1.0


def test_set_values():
    s = set_values(load("tether"), {"gamma": "2*1e-5 N/m"})
    assert s.parameters["gamma"] == pytest.approx(2e-5)
    f = set_values(load("filament-relaxation"), {"L": "40 um", "n": "16"})
    assert f.parameters["L"] == 4e-5 and f.options["n"] == 16
    assert f.parameters["zeta_perp"] == pytest.approx(4 * math.pi * 1e-3 / math.log(4e-5 / 12.5e-9), rel=1e-12)
    with pytest.raises(SceneError, match="missing unit"):
        set_values(load("tether"), {"gamma": "3"})
    with pytest.raises(SceneError, match="did you mean 'gamma'"):
        set_values(load("tether"), {"gama": "3 N/m"})


def test_scene_constructor_checks():
    with pytest.raises(SceneError, match="object"):
        Scene("x", "blob", "stability")
    with pytest.raises(SceneError, match="question"):
        Scene("x", "tube", "why")
    s = Scene("x", "tube", "equilibrium", parameters={"kappa": 1e-20, "gamma": 1e-5}, energy=("bend", "tension"))
    assert dict(s.parameters) == {"kappa": 1e-20, "gamma": 1e-5}
    assert issubclass(SceneError, SymgeomError) and issubclass(SceneError, ValueError)


def test_user_guide_names_every_key():
    from pathlib import Path

    from symgeom.scenes.spec import OPTIONS, SECTIONS

    text = (Path(__file__).resolve().parents[1] / "docs" / "scenes.md").read_text(encoding="utf-8")
    keys = {k for obj in PARAMETERS.values() for k in obj} | {k for o in OPTIONS.values() for k in o}
    keys |= {f"[{s}]" for s in SECTIONS}
    missing = sorted(k for k in keys if f"`{k}`" not in text and f"`{k} " not in text and k not in text)
    assert missing == []
    for name in BUILTINS:
        assert f"`{name}`" in text


def test_with_parameters_on_a_scene_built_in_python():
    s = Scene("x", "tube", "equilibrium", parameters={"kappa": 1e-20, "gamma": 1e-5}, energy=("bend", "tension"))
    t = s.with_parameters(gamma=4e-5)
    assert dict(t.parameters) == {"kappa": 1e-20, "gamma": 4e-5}
    u = t.with_parameters(kappa=2e-20)                       # the recorded SI strings parse back
    assert dict(u.parameters) == {"kappa": 2e-20, "gamma": 4e-5}


@pytest.mark.parametrize("text, unit", [("2.2e-23 J*furlong", "furlong"), ("3 parsec", "parsec")])
def test_unknown_unit_is_named(text, unit):
    # an expression followed by an unknown unit names the unit (it used to say "invalid syntax")
    with pytest.raises(ExprError, match=f"kappa: unknown unit '{unit}'"):
        parse_value("kappa", text)

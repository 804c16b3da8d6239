"""Input is data, never code: symgeom.parsing and every place a user's string enters symgeom.

The hostile strings below are fed to every entry point (the safe parser, ``Energy``, ``Surface``,
``RodEnergy``, ``Curve``, ``Surface.evaluate``, scene values, ``symgeom derive membrane``).  Each
must be refused with symgeom's own error naming the construct, and none may run: a canary file
is never created, and ``eval``/``exec``/SymPy's ``parse_expr``/``sympify`` of a string are
never called while parsing (they are patched to fail).
"""

from __future__ import annotations

import ast
import builtins
import subprocess
import sys
from pathlib import Path

import pytest
import sympy as sp
from hypothesis import given, settings
from hypothesis import strategies as st

from symgeom.errors import ChartError, EnergyError, ParseError, SymgeomError
from symgeom.parsing import MAX_DEPTH, MAX_LENGTH, as_expression, parse_expression, parse_text, symbol_name, to_sympy

ROOT = Path(__file__).resolve().parents[1]
CANARY = "symgeom_canary_file"

# (hostile string, a token the refusal must name)
HOSTILE = [
    (f"__import__('os').system('touch {CANARY}')", ".system"),
    ("__import__('os')", "__import__"),
    (f"exec(\"open('{CANARY}', 'w')\")", "exec"),
    (f"eval(\"open('{CANARY}', 'w')\")", "eval"),
    (f"open('{CANARY}', 'w')", "open"),
    ("().__class__.__bases__[0].__subclasses__()", "attribute access"),
    ("H.__class__", ".__class__"),
    ("(lambda: 1)()", "lambda"),
    ("lambda x: x", "lambda"),
    ("[c for c in ().__class__.__mro__]", "attribute"),
    ("[x for x in (1, 2)]", "comprehension"),
    ("{'a': 1}", "dict"),
    ("H[0]", "subscript"),
    ("H if H else H", "conditional"),
    ("H == H", "comparison"),
    ("H and H", "boolean"),
    ("not H", "not"),
    ("H ^ 2", "^"),
    ("H // 2", "//"),
    ("H @ H", "@"),
    ("'string'", "literal"),
    ("b'bytes'", "literal"),
    ("1j*H", "literal"),
    ("True", "literal"),
    ("None", "literal"),
    ("f'{H}'", "f-string"),
    ("(H := 1)", "assignment"),
    ("H; import os", "';'"),
    ("H\nimport os", "';'"),
    ("_secret", "_secret"),
    ("sqrt", "without a call"),
    ("sqrt(H, H)", "one positional"),
    ("sqrt(x=H)", "no keywords"),
    ("sqrt(*H)", "no keywords"),
    ("getattr(H, 'real')", "getattr"),
    ("globals()", "globals"),
    ("breakpoint()", "breakpoint"),
    ("sympify('1')", "sympify"),
    ("S('1')", "S"),
    ("Symbol('x')", "Symbol"),
    ("9**9**9**9", "larger than"),
    ("(9**999)**999", "digits"),
    ("H**100000", "larger than"),
    ("1e999*H", "out of range"),
    ("1/0", "division by zero"),
    ("-" * 2000 + "H", "nested"),
    ("(" * 300 + "H" + ")" * 300, "nested"),
    ("sin(" * 100 + "H" + ")" * 100, "nested"),
    ("H+" * 3000 + "H", "longer than"),
    ("", "empty"),
    ("H +", "cannot parse"),
]


@pytest.fixture
def no_code_execution(monkeypatch, tmp_path):
    """Run in tmp_path with eval, exec, parse_expr and string-sympify patched to fail; yields the
    entry points (built first, so that imports, which use exec, are done)."""
    monkeypatch.chdir(tmp_path)
    points = _entry_points()
    points["Surface.evaluate expr"]("sin(theta)")          # warm caches (chart quantities) before patching

    def forbidden(name):
        def f(*a, **k):
            raise AssertionError(f"{name} was called while parsing user input")
        return f
    real_sympify = sp.sympify

    def guarded_sympify(a, *args, **kw):
        if isinstance(a, str):
            raise AssertionError("sympify of a string was called while parsing user input")
        return real_sympify(a, *args, **kw)
    import sympy.parsing.sympy_parser as sympy_parser
    monkeypatch.setattr(builtins, "eval", forbidden("eval"))
    monkeypatch.setattr(builtins, "exec", forbidden("exec"))
    monkeypatch.setattr(sympy_parser, "parse_expr", forbidden("parse_expr"))
    monkeypatch.setattr(sp, "sympify", guarded_sympify)
    yield points
    assert not (tmp_path / CANARY).exists(), "a hostile string was executed"


def _entry_points():
    """name -> callable(text) feeding ``text`` to one public entry point."""
    from symgeom.geometry import charts
    from symgeom.geometry.curve import Curve
    from symgeom.geometry.surface import Surface
    from symgeom.mechanics.energies import Energy
    from symgeom.mechanics.rod import RodEnergy
    from symgeom.scenes.expr import parse_value

    H = sp.Symbol("H")
    sphere = charts.sphere()
    s = sp.Symbol("s", real=True)
    return {
        "parse_expression": lambda t: parse_expression(t, [H]),
        "Energy": lambda t: Energy(t, parameters=("kappa",)),
        "Surface": lambda t: Surface([t, "v", "u*v"], ("u", "v")),
        "Surface sqrt_g": lambda t: Surface(["u", "v", "0"], ("u", "v"), sqrt_g=t).sqrt_g,
        "RodEnergy": lambda t: RodEnergy(t, ("A",)),
        "Curve": lambda t: Curve([t, "s", "0"], s),
        "Surface.evaluate expr": lambda t: sphere.evaluate(t, {"theta": 0.5, "phi": 0.1}, R=1),
        "Surface.evaluate value": lambda t: sphere.evaluate(sphere.mean_curvature, {"theta": 0.5, "phi": 0.1}, R=t),
        "scene value": lambda t: parse_value("kappa", t).evaluate({"H": (1.0, __import__("symgeom.units").units.ONE)}),
    }


@pytest.mark.parametrize("text, token", HOSTILE, ids=[f"h{i}" for i in range(len(HOSTILE))])
def test_hostile_strings_are_refused_with_a_named_reason_and_never_run(text, token, no_code_execution):
    points = no_code_execution
    for name, feed in points.items():
        if name == "scene value" and len(text) > 400:
            token_here = "longer than"
        else:
            token_here = token
        with pytest.raises(SymgeomError) as err:
            feed(text)
        msg = str(err.value)
        if name in ("parse_expression", "Energy", "Surface", "Curve"):
            assert token_here in msg, f"{name}: {msg}"
        assert len(msg) < 2000, f"{name}: message too long"
        assert type(err.value).__module__.startswith("symgeom"), f"{name}: {type(err.value)}"


def test_refusals_name_the_construct_in_the_shared_parser():
    for text, token in HOSTILE:
        with pytest.raises(ParseError) as err:
            parse_expression(text, [sp.Symbol("H")])
        assert token in str(err.value), (text, str(err.value))


def test_cli_refuses_a_hostile_energy_with_exit_status_2(tmp_path):
    """The issue's reproduction: the command must not run and must exit 2 naming the construct."""
    cmd = [sys.executable, "-m", "symgeom", "derive", "membrane", "--energy",
           f"__import__('os').system('touch {CANARY}')", "--chart", "sphere"]
    out = subprocess.run(cmd, capture_output=True, text=True, cwd=tmp_path, timeout=300)
    assert out.returncode == 2, out
    assert "forbidden attribute access '.system'" in out.stderr
    assert not (tmp_path / CANARY).exists()
    assert "Traceback" not in out.stderr


def test_cli_undeclared_name_says_how_to_declare_it(capsys):
    from symgeom.cli import main

    assert main(["derive", "membrane", "--energy", "kappa*H**2 + sigma", "--param", "kappa", "--chart", "plane"]) == 2
    err = capsys.readouterr().err
    assert "undeclared name 'sigma'" in err and "--param sigma" in err
    assert main(["derive", "membrane", "--energy", "kappa*H**2", "--param", "os.system", "--chart", "plane"]) == 2
    assert "not a plain name" in capsys.readouterr().err


@pytest.mark.parametrize("name", ["lambda", "gamma", "beta", "zeta", "E", "I", "N", "S", "Q", "O", "pi", "lam"])
def test_names_that_collide_with_sympy_or_python_work_as_parameters(name, capsys):
    """``gamma``/``beta`` are SymPy functions, ``lambda`` a keyword, ``E``/``I``/``pi`` SymPy constants:
    declared, each is a plain parameter.  A soap film of tension ``name`` on the sphere has
    f_n = -2*name/R (Laplace)."""
    from symgeom.cli import main

    assert main(["derive", "membrane", "--energy", f"{name} + 0*H", "--param", name, "--chart", "sphere"]) == 0
    out = capsys.readouterr().out
    assert f"f_n = -2*{name}/R" in out, out
    expr = parse_expression(f"2*{name}**2 + {name}", {name: sp.Symbol(name)})
    x = sp.Symbol(name)
    assert sp.expand(expr - (2 * x**2 + x)) == 0


def test_decimal_literals_are_exact_and_long_inputs_bounded():
    assert parse_expression("0.1", []) == sp.Rational(1, 10)
    assert parse_expression("1e-400", []) == sp.Rational(1, 10**400)
    assert parse_expression("2.5e3", []) == 2500
    assert parse_expression("4.828", [], decimals="float").is_Float
    ok = "+".join(["H"] * 900)
    assert parse_expression(ok, [sp.Symbol("H")]) == 900 * sp.Symbol("H")
    assert len(ok) < MAX_LENGTH
    deep = "(" * (MAX_DEPTH // 2) + "H" + ")" * (MAX_DEPTH // 2)
    assert parse_expression(deep, [sp.Symbol("H")]) == sp.Symbol("H")


_LEAVES = st.sampled_from(["a", "b", "lambda", "gamma", "2", "3", "1/7"])
_FUNCS = ["sin", "cos", "exp", "sqrt", "log", "tanh", "atan"]


@st.composite
def _expressions(draw, depth=0):
    if depth > 3 or draw(st.booleans()):
        return draw(_LEAVES)
    kind = draw(st.sampled_from(["+", "-", "*", "/", "**", "neg", "call"]))
    if kind == "neg":
        return f"-({draw(_expressions(depth + 1))})"
    if kind == "call":
        return f"{draw(st.sampled_from(_FUNCS))}({draw(_expressions(depth + 1))})"
    if kind == "**":
        return f"({draw(_expressions(depth + 1))})**{draw(st.sampled_from(['2', '3', '-1', '(1/2)']))}"
    return f"({draw(_expressions(depth + 1))}){kind}({draw(_expressions(depth + 1))})"


@settings(max_examples=60, deadline=None)
@given(_expressions())
def test_parser_agrees_with_sympy_on_the_language(text):
    """On the whitelisted language the result is what SymPy itself builds from the same tree
    (reference built here with SymPy's own parser on a trusted, generated string)."""
    from sympy.parsing.sympy_parser import parse_expr

    names = {n: sp.Symbol(n) for n in ("a", "b", "lambda", "gamma")}
    ref = parse_expr(text.replace("lambda", "lambda_"), local_dict={**names, "lambda_": names["lambda"]})
    if ref.has(sp.zoo, sp.nan, sp.oo):
        with pytest.raises(ParseError, match="division by zero|undefined"):
            parse_expression(text, names)
        return
    try:
        ours = parse_expression(text, names)
    except ParseError as err:     # a literal division by an expression that SymPy folds to 0
        assert "division by zero" in str(err) and sp.simplify(ref).has(sp.zoo, sp.nan) or ref == sp.nan, err
        return
    assert ours == ref or sp.simplify(ours - ref) == 0, (text, ours, ref)
    # and printing it back parses to the same expression
    again = parse_expression(sp.sstr(ours), names, constants={"pi": "pi", "I": "I"})
    assert again == ours or sp.simplify(again - ours) == 0


def test_to_sympy_refuses_strings_even_inside_tuples(no_code_execution):
    """SymPy's sympify(strict=True) still evaluates strings inside a tuple; to_sympy does not."""
    with pytest.raises(ParseError, match="got the string"):
        to_sympy((f"__import__('os').system('touch {CANARY}')",))
    with pytest.raises(ParseError, match="got the string"):
        to_sympy({"k": "x"})
    assert to_sympy((1, sp.Symbol("x"))) == sp.Tuple(1, sp.Symbol("x"))
    with pytest.raises(ParseError, match="cannot use"):
        to_sympy(object())
    with pytest.raises(ParseError, match="bool"):
        as_expression(True)
    from symgeom.jets import total_diff

    with pytest.raises(ParseError, match="got the string"):
        total_diff("x**2", sp.Symbol("x"))


def test_symbol_names():
    assert symbol_name(" lambda ") == "lambda"
    for bad in ("a.b", "_x", "1a", "a b", "", "é", "x" * 65):
        with pytest.raises(ParseError):
            symbol_name(bad)
    with pytest.raises(ParseError):
        symbol_name(3)


def test_parse_text_reports_names_not_calls():
    p = parse_text("kappa*sin(lambda) + f(x)", new_functions=True)
    assert p.names == {"kappa", "lambda", "x"} and p.new_functions == {"f"}
    with pytest.raises(ParseError, match="forbidden call 'f'"):
        parse_text("f(x)")
    with pytest.raises(ParseError, match="declared symbol, not a function"):
        parse_expression("kappa(H)", [sp.Symbol("kappa"), sp.Symbol("H")])


# ------------------------------------------------------------------ strings at the public API
def test_energy_and_surface_from_strings_match_the_sympy_route():
    from symgeom.geometry import charts
    from symgeom.geometry.surface import Surface
    from symgeom.mechanics.energies import MEAN_CURVATURE, Energy, helfrich

    E = Energy("kappa/2*(2*H)**2 + kappabar*K", parameters=("kappa", "kappabar"))
    assert sp.simplify(E.density - helfrich().density) == 0
    with pytest.raises(ParseError, match="undeclared name 'sigma'"):
        Energy("sigma*H", parameters=("kappa",))
    with pytest.raises(EnergyError, match="tuple of names"):
        Energy("kappa*H", parameters="kappa")
    assert Energy("lambda*H**2", parameters=("lambda",)).density == sp.Symbol("lambda") * MEAN_CURVATURE**2
    R = sp.Symbol("R", positive=True)
    S = Surface(["R*sin(theta)*cos(phi)", "R*sin(theta)*sin(phi)", "R*cos(theta)"], ("theta", "phi"), symbols=[R])
    ref = charts.sphere()
    assert sp.simplify(S.mean_curvature - ref.mean_curvature) == 0
    assert S.gaussian_curvature == ref.gaussian_curvature


def test_negative_sqrt_g_hint_is_refused():
    """A hint that squares to det g but is the negative root would flip n = t_1 x t_2 / sqrt(g)."""
    from symgeom.geometry.surface import Surface

    pos = ["R*sin(u)*cos(v)", "R*sin(u)*sin(v)", "R*cos(u)"]
    assert Surface(pos, ("u", "v"), sqrt_g="R**2*sin(u)").mean_curvature == -1 / sp.Symbol("R")
    with pytest.raises(ChartError, match="negative"):
        Surface(pos, ("u", "v"), sqrt_g="-R**2*sin(u)").normal
    with pytest.raises(ChartError, match="does not square"):
        Surface(pos, ("u", "v"), sqrt_g="R*sin(u)").normal


def test_surface_evaluate_errors():
    """Missing, misspelled and non-finite values, a user's own Symbol('theta')."""
    from symgeom.geometry import charts

    S = charts.sphere()
    pt = {"theta": 0.5, "phi": 0.3}
    ref = S.evaluate(S.mean_curvature, pt, R=2)
    assert abs(float(ref) + 0.5) < 1e-15
    theta = sp.Symbol("theta")                               # no assumptions: not the chart's theta
    assert theta != S.coords[0]
    val = S.evaluate(sp.sin(theta), {theta: 0.5, "phi": 0.3}, R=2)
    assert abs(float(val) - 0.479425538604203) < 1e-15
    assert S.evaluate("sin(theta)/R", {"theta": "1/2", "phi": 0}, R="2") == sp.N(sp.sin(sp.Rational(1, 2)) / 2, 20)
    with pytest.raises(ChartError, match="no value for R"):
        S.evaluate(S.mean_curvature, pt)
    with pytest.raises(ChartError, match="unknown parameter 'Rr'.*did you mean 'R'"):
        S.evaluate(S.mean_curvature, pt, R=2, Rr=3)
    with pytest.raises(ChartError, match="not a coordinate"):
        S.evaluate(S.mean_curvature, {"th": 0.5, "phi": 0.3}, R=2)
    with pytest.raises(ChartError, match="lacks coordinate phi"):
        S.evaluate(S.mean_curvature, {"theta": 0.5}, R=2)
    for bad in (float("nan"), float("inf"), [1], None, True):
        with pytest.raises(ChartError):
            S.evaluate(S.mean_curvature, pt, R=bad)
        with pytest.raises(ChartError):
            S.evaluate(S.mean_curvature, {"theta": bad, "phi": 0.3}, R=2)
    with pytest.raises(ChartError, match="coordinate"):
        S.evaluate(S.mean_curvature, pt, R=2, theta=1)


# ------------------------------------------------------------------ nothing else reads strings as code
_ALLOWED_DYNAMIC = {
    # path -> reason; each is our own generated text, never a user's string
    "symgeom/bench/codegen.py": "exec of the benchmark's own generated kernel source",
}


def _offending_calls(source: str, rel: str) -> list:
    """Calls in ``source`` that could evaluate a string as code."""
    out = []
    for node in ast.walk(ast.parse(source)):
        if not isinstance(node, ast.Call):
            continue
        f = node.func
        name = f.attr if isinstance(f, ast.Attribute) else f.id if isinstance(f, ast.Name) else None
        if name in ("eval", "exec") and rel not in _ALLOWED_DYNAMIC:
            out.append(f"{rel}:{node.lineno} {name}()")
        if name in ("parse_expr", "sympify", "parse_latex") and rel != "symgeom/parsing.py":
            out.append(f"{rel}:{node.lineno} {name}()")
        if name == "S" and isinstance(f, ast.Attribute) and node.args and not (
                isinstance(node.args[0], ast.Constant) and isinstance(node.args[0].value, int)):
            out.append(f"{rel}:{node.lineno} sp.S() of a non-integer")
    return out


def test_no_module_evaluates_strings():
    """Static check over symgeom/: no eval/exec/parse_expr/sympify/S() calls outside symgeom.parsing
    (which calls sympify with strict=True on non-strings only)."""
    offenders = []
    for path in sorted((ROOT / "symgeom").rglob("*.py")):
        rel = path.relative_to(ROOT).as_posix()
        offenders += _offending_calls(path.read_text(encoding="utf-8"), rel)
    assert not offenders, "code that may evaluate strings:\n" + "\n".join(offenders)


def test_static_check_catches_planted_calls():
    """Mutation check of the static test: planted calls are found."""
    for call in ("sp.sympify(x)", "sympify(x)", "eval(x)", "exec(x)", "parse_expr(x)", "sp.S(x)"):
        src = f"import sympy as sp\ndef f(x):\n    return {call}\n"
        assert _offending_calls(src, "symgeom/x.py"), call
    assert not _offending_calls("import sympy as sp\ny = sp.S(1)\n", "symgeom/x.py")

"""Tests of the code generator: specs, printer, CSE, rendering, atomic writing, the CLI and
determinism across PYTHONHASHSEED values (the emitted modules are tested in tests/generated/)."""

import hashlib
import os
import subprocess
import sys

import numpy as np
import pytest
import sympy as sp

from symgeom.codegen import load
from symgeom.codegen.catalog import entries
from symgeom.problems.flat_membrane.kernels import azimuth_free, membrane_monge
from symgeom.codegen.printer import NumPyCodePrinter, count_flops, cse
from symgeom.codegen.render import WriteError, render_module, write_atomic
from symgeom.codegen.spec import FunctionSpec, Input, ModuleSpec, Output, jet_inputs, jet_symbols, jet_units
from symgeom.errors import SpecError, SymgeomError
from symgeom.jets import InverseSymbol, RootSymbol, jet, unknown

x, y, z = sp.symbols("x y z")


def _spec(outputs, inputs=None, name="f"):
    inputs = inputs if inputs is not None else (Input("x", x), Input("y", y))
    return FunctionSpec(name, tuple(inputs), tuple(outputs), summary="Test.", equation="none")


# ------------------------------------------------------------------ spec validation
def test_undeclared_symbol_named():
    with pytest.raises(SpecError, match=r"undeclared free symbol\(s\) z in output\(s\) out"):
        _spec([Output("out", x + z)])


def test_undeclared_symbol_inside_derived_quantity():
    w = RootSymbol("sqrtg", 1 + z**2)
    with pytest.raises(SpecError, match="z"):
        _spec([Output("out", x * w)])


def test_duplicates_and_bad_names():
    with pytest.raises(SpecError, match="duplicate name"):
        _spec([Output("x", x)])
    with pytest.raises(SpecError, match="duplicate name"):
        _spec([Output("a", x), Output("a", y)])
    with pytest.raises(SpecError, match="more than one input"):
        _spec([Output("a", x)], inputs=(Input("x", x), Input("x2", x)))
    with pytest.raises(SpecError, match="identifier"):
        Input("not valid", x)
    with pytest.raises(SpecError, match="reserved"):
        Input("_x", x)
    with pytest.raises(SpecError, match="reserved"):
        Input("np", x)
    with pytest.raises(SpecError, match="kind"):
        FunctionSpec("f", (Input("x", x),), (Output("a", x),), kind="magic")
    with pytest.raises(SpecError, match="role"):
        Input("x", x, role="weird")
    with pytest.raises(SpecError, match="clash with derived"):
        _spec([Output("g", x * RootSymbol("sqrtg", 1 + x**2))])
    f = _spec([Output("a", x)])
    with pytest.raises(SpecError, match="duplicate function"):
        ModuleSpec("m", "M.", (f, f))


def test_unevaluated_functions_rejected():
    F = sp.Function("F")
    with pytest.raises(SpecError, match="unevaluated"):
        _spec([Output("a", F(x).diff(x))])


def test_spec_is_frozen_and_signature_deterministic():
    f = _spec([Output("a", x**2 + y)])
    with pytest.raises(Exception):
        f.name = "g"
    assert f.signature() == _spec([Output("a", y + x**2)]).signature()
    assert f.signature() != _spec([Output("a", x**2 - y)]).signature()
    assert f.signature() != f.signature(template="other.j2")
    assert len(f.signature()) == 64


def test_derived_lines_single_sqrt():
    h = unknown("h", x, y)
    hx, hy = jet(h, x), jet(h, y)
    G = 1 + hx**2 + hy**2
    w, u = RootSymbol("sqrtg", G), InverseSymbol("ginv", G)
    f = FunctionSpec("f", (Input("h_x", hx), Input("h_y", hy)),
                     (Output("a", w**3 * u**2 + w**4 * u + w**2), Output("b", w**5)), summary="t", equation="t")
    P = f.prepared
    assert [n for n, _ in P.derived] == ["g", "sqrtg", "ginv"]
    g, sq, gi = sp.symbols("g sqrtg ginv")
    assert P.derived[1][1] == sp.sqrt(g) and P.derived[2][1] == 1 / g
    for e in P.outputs:  # no power of sqrtg above one survives
        assert all(not (p.base == sq and abs(p.exp) > 1) for p in e.atoms(sp.Pow))
    # numerically the rewrite is exact
    Gv = 1 + 0.3**2 + 0.7**2
    num = {sp.Symbol("h_x"): 0.3, sp.Symbol("h_y"): -0.7, g: Gv, sq: Gv**0.5, gi: 1 / Gv}
    ref = [Gv**1.5 / Gv**2 + Gv**2 / Gv + Gv, Gv**2.5]
    for e, r in zip(P.outputs, ref):
        assert abs(float(e.xreplace(num)) - r) < 1e-13 * abs(r)
    text = render_module(ModuleSpec("m", "M.", (f,)))
    assert text.count("sqrtg = np.sqrt(g)") == 2  # once in the NumPy function, once in its loop
    assert text.count("np.sqrt(") == 2


# ------------------------------------------------------------------ printer and CSE
def test_printer_values_and_power_rewrite():
    p = NumPyCodePrinter()
    rng = np.random.default_rng(1)
    exprs = [x**2, 1 / x, x**-3 * y, (x + y)**2 / (z * (x - y)), -(x + y) * z, x**sp.Rational(3, 2),
             x**sp.Rational(-3, 2) * y, sp.Rational(2, 3) / x, -x + y - 2 * z, x * y**-1 * z**-2,
             sp.I * x - 1, (x**2 + 1)**-2, sp.sin(x) * sp.exp(y) - sp.Abs(z), -sp.Rational(1, 3) * x**4 * y**-2]
    for e in exprs:
        s = p.doprint(e)
        assert "**" not in s
        f = sp.lambdify((x, y, z), e, "mpmath")
        for _ in range(5):
            v = rng.uniform(0.2, 2.0, 3)
            got = eval(s, {"np": np}, dict(zip("xyz", v)))
            ref = complex(f(*v))
            assert abs(got - ref) <= 1e-14 * (1 + abs(ref)), (e, s)


def test_printer_rejects_unknown():
    F = sp.Function("F")
    with pytest.raises(SpecError, match="cannot print"):
        NumPyCodePrinter().doprint(F(x))


def test_printer_functions_constants_and_declared_calls():
    """What SymPy's NumPy printer supplies (functions, constants, relationals, general powers) and
    declared calls evaluate to the mpmath value; names are written np.<name>."""
    from scipy import special
    p = NumPyCodePrinter(calls={"ive": lambda n, t: f"special.ive({n}, {t})"})
    ive = sp.Function("ive")
    rng = np.random.default_rng(2)
    exprs = [sp.tanh(x) + sp.asin(y / 3) - sp.log(z), sp.atan2(x, y) * sp.pi + sp.E, sp.Abs(x - 2 * y),
             x**sp.Rational(1, 3) * (y + z)**sp.Rational(-2, 5), x**y, sp.cosh(x)**z, sp.exp(-x) * sp.sinh(y)]
    for e in exprs:
        s = p.doprint(e)
        assert "numpy." not in s
        f = sp.lambdify((x, y, z), e, "mpmath")
        for _ in range(5):
            v = rng.uniform(0.2, 2.0, 3)
            got = eval(s, {"np": np}, dict(zip("xyz", v)))
            ref = float(f(*v))
            assert abs(got - ref) <= 1e-14 * (1 + abs(ref)), (e, s)
    s = p.doprint(x**2 * ive(1, x) + ive(0, x))
    got = eval(s, {"np": np, "special": special}, {"x": 1.7})
    assert abs(got - (1.7**2 * special.ive(1, 1.7) + special.ive(0, 1.7))) <= 1e-15
    cond = p.doprint(x <= 2)
    assert list(eval(cond, {"np": np}, {"x": np.array([1.0, 2.0, 3.0])})) == [True, True, False]


def test_count_flops():
    assert count_flops(x * y + z) == {"add": 1, "mul": 1, "div": 0, "sqrt": 0, "call": 0}
    assert count_flops(x**3 / y) == {"add": 0, "mul": 2, "div": 1, "sqrt": 0, "call": 0}
    assert count_flops(sp.sqrt(x) + 2 * x) == {"add": 1, "mul": 1, "div": 0, "sqrt": 1, "call": 0}


def test_cse_over_all_outputs():
    e1, e2 = (x + y)**2 * z, (x + y)**2 + z
    reps, red = cse([e1, e2])
    assert [s.name for s, _ in reps][:1] == ["_c0"]
    back = [r.xreplace(dict(reversed(reps))) for r in red]
    for _ in range(len(reps)):
        back = [b.xreplace(dict(reps)) for b in back]
    assert [sp.expand(b - e) for b, e in zip(back, (e1, e2))] == [0, 0]


def test_trivial_cse_aliases_are_substituted():
    """A CSE line that only names a symbol or a number (after the sqrt(g) power reduction) is
    substituted into the later lines and the outputs; the values are unchanged."""
    from symgeom.codegen.printer import drop_aliases
    from symgeom.codegen.spec import Prepared
    g, sq, gi = sp.symbols("g sqrtg ginv")
    c0, c1, c2, c3 = sp.symbols("_c0:4")
    P = Prepared((), (), (), ((sq, g, gi, 1),))
    reps = [(c0, sq**2), (c1, c0 * x + 1), (c2, 2 * c0 * gi), (c3, c1 * c2 + c0)]
    kept, red = drop_aliases(reps, [c3 * c0 + c2, c1], P.reduce_powers)
    assert [s for s, _ in kept] == [c1, c3]
    assert all(not (e.is_Symbol or e.is_Number) for _, e in kept)
    assert kept[0][1] == g * x + 1 and red[1] == c1
    # numerically: the kept lines and outputs equal the original chain at a point
    G = 2.25
    point = {x: 0.7, sq: G**0.5, g: G, gi: 1 / G}

    def run(lines, outs):
        env = dict(point)
        for s, e in lines:
            env[s] = float(e.xreplace(env))
        return [float(o.xreplace(env)) for o in outs]
    ref = run(reps, [c3 * c0 + c2, c1])
    assert np.allclose(run(kept, red), ref, rtol=1e-15)


def test_catalogue_has_no_alias_lines():
    from symgeom.codegen.branched import BranchedFunction
    from symgeom.codegen.render import branched_context, function_context
    for e in entries():
        for f in e.build().functions:
            if isinstance(f, BranchedFunction):
                lines = [ln for p in branched_context(f)["pieces"] for ln in p["lines"]]
            else:
                lines = function_context(f)["lines"]
            for name, text in lines:
                if name.startswith("_c"):
                    assert not text.isidentifier() and not text.replace(".", "").isdigit(), (f.name, name, text)


def test_azimuth_free():
    phi, a = sp.symbols("phi a")
    assert sp.expand(azimuth_free(a * sp.sin(phi)**2 + a * sp.cos(phi)**2 + 1, phi) - (a + 1)) == 0
    with pytest.raises(SpecError, match="axisymmetric"):
        azimuth_free(sp.cos(phi) * a, phi)


# ------------------------------------------------------------------ rendering, writing, CLI
def test_rendered_module_imports_numpy_only_and_runs(tmp_path):
    f = _spec([Output("a", x**2 * y), Output("b", sp.sqrt(x) + 1)], name="pair")
    m = ModuleSpec("demo", "Demo.", (f,))
    write_atomic(tmp_path, "demo.py", render_module(m))
    text = (tmp_path / "demo.py").read_text()
    assert "import sympy" not in text and "regenerate with `symgeom generate`" in text
    assert m.signature() in text and f"SymPy {sp.__version__}" in text and "numpy_module.j2" in text
    mod = load("demo", tmp_path)
    r = mod.pair(x=np.array([1.0, 4.0]), y=2.0)
    assert type(r).__name__ == "Pair" and r._fields == ("a", "b")
    np.testing.assert_allclose(r.a, [2.0, 32.0])
    np.testing.assert_allclose(r.b, [2.0, 3.0])


def test_write_refuses_outside(tmp_path):
    with pytest.raises(WriteError, match="outside the target directory"):
        write_atomic(tmp_path / "gen", "../evil.py", "x = 1\n")
    with pytest.raises(WriteError, match="outside"):
        write_atomic(tmp_path, "/etc/evil.py", "x = 1\n")
    assert not (tmp_path / "evil.py").exists()
    (tmp_path / "file").write_text("")
    with pytest.raises(WriteError, match="not a directory"):
        write_atomic(tmp_path / "file", "a.py", "x = 1\n")


def test_write_refuses_unwritable(tmp_path, monkeypatch):
    import symgeom.codegen.render as R
    monkeypatch.setattr(R.os, "access", lambda p, mode: False)
    with pytest.raises(WriteError, match="not writable"):
        write_atomic(tmp_path, "a.py", "x = 1\n")
    assert isinstance(WriteError("x"), SymgeomError)


@pytest.mark.skipif(hasattr(os, "geteuid") and os.geteuid() == 0, reason="root can write anywhere")
def test_write_refuses_readonly_directory(tmp_path):
    d = tmp_path / "ro"
    d.mkdir()
    d.chmod(0o555)
    try:
        with pytest.raises(WriteError, match="not writable"):
            write_atomic(d, "a.py", "x = 1\n")
    finally:
        d.chmod(0o755)


def test_write_is_atomic_and_leaves_no_temp(tmp_path):
    write_atomic(tmp_path, "a.py", "x = 1\n")
    write_atomic(tmp_path, "a.py", "x = 2\n")
    assert (tmp_path / "a.py").read_text() == "x = 2\n"
    assert sorted(p.name for p in tmp_path.iterdir()) == ["a.py"]


def test_generate_and_check_cli(tmp_path, capsys):
    from symgeom.cli import main
    out = tmp_path / "gen"
    assert main(["generate", "--out", str(out)]) == 0
    names = sorted(p.name for p in out.iterdir())
    assert names == sorted([f"{e.name}.py" for e in entries()] + ["__init__.py", "runtime.py"])
    assert main(["generate", "--out", str(out), "--check"]) == 0
    p = out / "membrane_monge.py"
    p.write_text(p.read_text() + "# edited\n")
    (out / "membrane_axisymmetric.py").unlink()
    capsys.readouterr()
    assert main(["generate", "--out", str(out), "--check"]) == 1
    err = capsys.readouterr().err
    assert "membrane_monge.py" in err and "membrane_axisymmetric.py" in err and "__init__.py" not in err
    assert main(["generate", "--out", str(out)]) == 0
    assert main(["generate", "--out", str(out), "--check"]) == 0
    assert main(["generate", "--list"]) == 0
    assert main(["generate", "--out", str(out), "--only", "nope"]) == 2


def test_generate_refuses_unwritable_target(tmp_path, monkeypatch, capsys):
    import symgeom.codegen.render as R
    from symgeom.cli import main
    monkeypatch.setattr(R.os, "access", lambda p, mode: False)
    assert main(["generate", "--out", str(tmp_path / "x")]) == 2
    assert "not writable" in capsys.readouterr().err


_HASH_SCRIPT = """
import hashlib
from symgeom.codegen.catalog import entries
from symgeom.codegen.render import render_module
for e in entries():
    print(e.name, hashlib.sha256(render_module(e.build()).encode()).hexdigest())
"""


@pytest.mark.slow
def test_byte_identical_across_hash_seeds():
    here = {e.name: hashlib.sha256(render_module(e.build()).encode()).hexdigest() for e in entries()}
    root = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
    outs = []
    for seed in ("0", "1", "4242"):
        env = dict(os.environ, PYTHONHASHSEED=seed, PYTHONPATH=root + os.pathsep + os.environ.get("PYTHONPATH", ""))
        r = subprocess.run([sys.executable, "-c", _HASH_SCRIPT], capture_output=True, text=True, env=env,
                           check=True, cwd=root)
        outs.append(dict(line.split() for line in r.stdout.strip().splitlines()))
    assert all(o == here for o in outs)


def test_monge_module_has_no_powers():
    text = render_module(membrane_monge())
    body = text.split('SIGNATURE = "')[1]
    assert "**" not in body.replace("**kwargs", "")


def test_write_os_error_becomes_write_error(tmp_path, monkeypatch):
    import symgeom.atomic as A

    def boom(*a, **k):
        raise PermissionError(13, "Permission denied")
    monkeypatch.setattr(A.tempfile, "mkstemp", boom)
    with pytest.raises(WriteError, match="Permission denied"):
        write_atomic(tmp_path, "a.py", "x = 1\n")


def test_single_sqrt_and_no_division_by_sqrtg():
    """Every square root in the generated membrane modules is the single sqrtg = np.sqrt(g) line,
    and no line divides by sqrtg or multiplies sqrtg by itself (half-integer powers of g)."""
    from symgeom.problems.tether.kernels import membrane_axisymmetric
    for m in (membrane_monge(), membrane_axisymmetric()):
        lines = render_module(m).splitlines()
        roots = [ln.strip() for ln in lines if "np.sqrt(" in ln]
        assert roots and set(roots) == {"sqrtg = np.sqrt(g)"}
        assert not any("/sqrtg" in ln or "sqrtg*sqrtg" in ln for ln in lines)


def test_reduce_powers_rules():
    g, sq, gi, rho = sp.symbols("g sqrtg ginv rho")
    from symgeom.codegen.spec import Prepared
    P = Prepared((), (), (), ((sq, g, gi, 1),))
    assert P.reduce_powers(sq**3 * gi**2) == sq * gi
    assert P.reduce_powers(1 / sq) == sq * gi
    assert P.reduce_powers(sq**4 * gi) == g
    Q = Prepared((), (), (), ((sq, g, gi, rho**2),))
    assert Q.reduce_powers(1 / sq) == sq * rho**2 * gi


# ------------------------------------------------------------------ jet inputs
def test_jet_inputs_sees_inside_roots_and_inverses_and_sorts():
    h = unknown("h", x, y)
    hx, hy, hxx = jet(h, x), jet(h, y), jet(h, x, x)
    w = RootSymbol("sqrtg", 1 + hx**2 + hy**2)
    g = InverseSymbol("ginv", 1 + hx**2 + hy**2)
    ins = jet_inputs([hxx * w, g * z])
    assert [i.name for i in ins] == ["h_x", "h_y", "h_xx"] and all(i.role == "jet" for i in ins)
    assert [i.units for i in ins] == ["1", "1", "length^-1"]
    assert ins[2].description == "d^2 h / dx dx" and jet_units(h) == "length"
    assert [i.units for i in jet_inputs([hxx], units=0)] == ["length^-2"]
    assert jet_inputs([hxx], units="m")[0].units == "m" and jet_inputs([hxx], units=None)[0].units == ""
    assert jet_inputs([hxx], description="jet {name} of {function}")[0].description == "jet h_xx of h"
    assert jet_inputs([hxx], description=lambda j: j.order)[0].description == "2"
    assert jet_symbols([hxx + w]) == (hx, hy, hxx) and jet_inputs([x + 1]) == ()
    with pytest.raises(SpecError, match="units"):
        jet_inputs([hxx], units=1.5)
    with pytest.raises(SpecError, match="description"):
        jet_inputs([hxx], description=3)


def test_catalog_jet_inputs_are_the_public_helper():
    """The Monge module's jet inputs are exactly jet_inputs of its outputs (h in length units)."""
    f = next(fn for fn in membrane_monge().functions if fn.name == "bending_force_normal")
    jets = tuple(i for i in f.inputs if i.role == "jet")
    assert jets and jets == jet_inputs([o.expr for o in f.outputs], units=1)



def test_write_atomic_creates_nested_target_directories(tmp_path):
    """A target whose parents do not exist yet is created (the nearest existing ancestor is checked)."""
    out = write_atomic(tmp_path / "a" / "b" / "c", "m.py", "x = 1\n")
    assert out.read_text() == "x = 1\n"
    assert sorted(p.name for p in out.parent.iterdir()) == ["m.py"]

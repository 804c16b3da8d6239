"""`symgeom generate --check` under the recorded SymPy version (full text) and under another one
(content signature only), and the content signature itself: printing-independent, content-sensitive."""

import re
import shutil

import pytest
import sympy as sp

import symgeom.codegen.render as R
from symgeom.cli import main
from symgeom.codegen import generated_dir
from symgeom.codegen.spec import FunctionSpec, Input, ModuleSpec, Output

PACKAGE_FILES = ("__init__.py", "runtime.py")     # no SymPy output in them
#: the shipped kernels (the registry's, one file each); the tests below edit some of them
MODULES = tuple(sorted(p.name for p in generated_dir().glob("*.py") if p.name not in PACKAGE_FILES))


@pytest.fixture
def copy(tmp_path):
    """A copy of the shipped generated modules."""
    out = tmp_path / "gen"
    shutil.copytree(generated_dir(), out, ignore=shutil.ignore_patterns("__pycache__"))
    return out


def _record_sympy(directory, version):
    """Rewrite the recorded SymPy version of every file (as if generated with ``version``)."""
    for p in directory.glob("*.py"):
        text = p.read_text(encoding="utf-8")
        new = re.sub(r"^(# provenance: symgeom \S+, SymPy )\S+(,)", rf"\g<1>{version}\g<2>", text, count=1, flags=re.M)
        assert new != text or version == sp.__version__, p
        p.write_text(new, encoding="utf-8")


def _edit_code(path):
    """Change the code text below the header (as another SymPy's printer might)."""
    text = path.read_text(encoding="utf-8")
    assert "import numpy as np\n" in text
    path.write_text(text.replace("import numpy as np\n", "import numpy as np  # printed differently\n", 1),
                    encoding="utf-8")


def test_shipped_modules_record_both_signatures():
    for name in MODULES:
        head = R.provenance((generated_dir() / name).read_text(encoding="utf-8"))
        assert head["sympy"] == sp.__version__ and head["symgeom"]
        assert len(head["spec signature"]) == 64 and len(head["content signature"]) == 64


def test_same_sympy_compares_full_text(copy, capsys):
    res = R.generate(copy, check=True)
    assert res.stale == () and res.by_signature == () and sorted(res.unchanged) == sorted(MODULES + PACKAGE_FILES)
    _edit_code(copy / "membrane_monge.py")
    res = R.generate(copy, check=True)
    assert res.stale == ("membrane_monge.py",) and res.by_signature == ()
    assert main(["generate", "--out", str(copy), "--check"]) == 1
    err = capsys.readouterr().err
    assert "stale in" in err and "membrane_monge.py" in err and "not compared" not in err


def test_other_sympy_compares_content_signature(copy, capsys):
    _record_sympy(copy, "0.0.1")
    _edit_code(copy / "tube.py")                     # code text differs, content does not
    res = R.generate(copy, check=True)
    assert res.stale == () and sorted(res.by_signature) == sorted(MODULES)
    assert res.recorded_sympy == ("0.0.1",) and set(PACKAGE_FILES) <= set(res.unchanged)
    capsys.readouterr()
    assert main(["generate", "--out", str(copy), "--check"]) == 0
    out = capsys.readouterr().out
    assert "code text was not compared" in out and "SymPy 0.0.1" in out and f"this is SymPy {sp.__version__}" in out
    assert "tube.py" in out

    # a wrong content signature is stale, and the message says why and that text was not compared
    p = copy / "filament_rft.py"
    text = p.read_text(encoding="utf-8")
    sig = R.provenance(text)["content signature"]
    p.write_text(text.replace(f"# content signature: {sig}", f"# content signature: {sig[::-1]}"), encoding="utf-8")
    res = R.generate(copy, check=True)
    assert res.stale == ("filament_rft.py",)
    assert main(["generate", "--out", str(copy), "--check"]) == 1
    err = capsys.readouterr().err
    assert "filament_rft.py" in err and "content signature differs" in err and "not compared" in err
    assert "tube.py" not in err.split("stale in")[1].split(";")[0]

    # a file without a content signature cannot be vouched for under another SymPy
    p.write_text("\n".join(line for line in text.splitlines() if not line.startswith("# content signature"))
                 + "\n", encoding="utf-8")
    assert R.generate(copy, check=True).stale == ("filament_rft.py",)

    # __init__.py is compared without its provenance line
    init = copy / "__init__.py"
    init.write_text(init.read_text(encoding="utf-8").replace("membrane_monge\n", "membrane_mange\n", 1), encoding="utf-8")
    assert "__init__.py" in R.generate(copy, check=True).stale

    # and so is runtime.py: an edited runtime is stale under any SymPy
    rt = copy / "runtime.py"
    rt.write_text(rt.read_text(encoding="utf-8").replace("def horner(", "def horner_(", 1), encoding="utf-8")
    assert "runtime.py" in R.generate(copy, check=True).stale


def test_other_sympy_detects_a_changed_spec(copy, monkeypatch):
    """Under another SymPy a real change of a module's content (here its summary) is still stale."""
    import dataclasses

    import symgeom.codegen.catalog as C

    real = C.entries()

    class Changed:
        def __init__(self, e):
            self.name, self._e = e.name, e

        def build(self):
            m = self._e.build()
            return dataclasses.replace(m, summary=m.summary + " (changed)") if m.name == "tube" else m

    _record_sympy(copy, "0.0.1")
    monkeypatch.setattr(C, "entries", lambda: [Changed(e) for e in real])
    res = R.generate(copy, check=True)
    assert res.stale == ("tube.py", "__init__.py") and "tube.py" in res.by_signature  # the summary is in both


def test_check_without_out_checks_the_shipped_modules(capsys):
    assert main(["generate", "--check"]) == 0
    assert f"fresh in {generated_dir()}" in capsys.readouterr().out


# ------------------------------------------------------------------ the content signature
x, y, z = sp.symbols("x y z")


def _module(expr, units="", template="numpy_module.j2", description=""):
    f = FunctionSpec("f", (Input("x", x), Input("y", y, description=description), Input("z", z)),
                     (Output("w", expr, units=units),), summary="Demo.")
    return ModuleSpec("demo", "Demo.", (f,), template=template)


def test_content_signature_ignores_printing_order(monkeypatch):
    """srepr (and so ModuleSpec.signature) follows the printer's term order; the content
    signature does not: reversing the printer's order changes the one and not the other."""
    from sympy.printing.repr import ReprPrinter

    e = x**2 * y + 3 * z - x / y
    before = (_module(e).signature(), R.content_signature.__wrapped__(_module(e)))
    real = ReprPrinter._as_ordered_terms
    monkeypatch.setattr(ReprPrinter, "_as_ordered_terms", lambda self, expr, order=None: real(self, expr, order)[::-1])
    after = (_module(e).signature(), R.content_signature.__wrapped__(_module(e)))
    assert before[0] != after[0], "the printer's order no longer enters srepr: update this test"
    assert before[1] == after[1]


def test_structural_digest_is_order_free_and_content_sensitive():
    memo = {}
    d = lambda e: R._digest(e, memo)
    assert d(sp.Add(x, y, evaluate=False)) == d(sp.Add(y, x, evaluate=False))
    assert d(sp.Mul(x, y, evaluate=False)) == d(sp.Mul(y, x, evaluate=False))
    distinct = [x + y, x - y, x * y, x**y, y**x, x**2, x**3, x / 2, x / 3, x * sp.Float(0.5), sp.sqrt(x),
                sp.besseli(0, x), sp.besseli(1, x), sp.besselk(0, x), sp.Symbol("x", positive=True), sp.pi * x]
    assert len({d(e) for e in distinct}) == len(distinct)


def test_content_signature_covers_metadata_and_templates(monkeypatch):
    cs = R.content_signature.__wrapped__
    base = cs(_module(x + y))
    assert cs(_module(x + y)) == base
    assert cs(_module(x + 2 * y)) != base
    assert cs(_module(x + y, units="length")) != base
    assert cs(_module(x + y, description="the y")) != base
    assert cs(_module(x + y, template="keyword_function.j2")) != base
    assert R._template_names("numpy_module.j2") == ["branched_function.j2", "keyword_function.j2", "numpy_module.j2"]
    # editing a template (here one that numpy_module.j2 includes) changes the signature of its modules
    import jinja2
    env = R._environment()
    sources = {n: env.loader.get_source(env, n)[0] for n in env.list_templates()}
    sources["branched_function.j2"] += "\n# edited\n"
    edited = jinja2.Environment(loader=jinja2.DictLoader(sources))
    monkeypatch.setattr(R, "_environment", lambda: edited)
    monkeypatch.setattr(R, "_templates_digest", R._templates_digest.__wrapped__)
    assert cs(_module(x + y)) != base

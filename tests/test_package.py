import subprocess
import sys
import pytest


def test_import_is_cheap():
    code = "import sys, symgeom; print('sympy' in sys.modules)"
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True)
    assert out.stdout.strip() == "False"


def test_cli_help():
    out = subprocess.run([sys.executable, "-m", "symgeom", "--help"], capture_output=True, text=True, check=True)
    assert "verify" in out.stdout


def test_atomic_write_leaves_target_untouched_on_error(tmp_path, monkeypatch):
    """A failed write removes its temporary file and keeps the old content (symgeom.atomic)."""
    import symgeom.atomic as A

    target = A.write_text(tmp_path / "a.txt", "old\n")
    assert oct(target.stat().st_mode & 0o777) == oct(0o644)

    def boom(src, dst):
        raise OSError(28, "No space left on device")
    monkeypatch.setattr(A.os, "replace", boom)
    with pytest.raises(OSError, match="No space"):
        A.write_json(tmp_path / "a.txt", {"b": 1, "a": 2})
    assert target.read_text() == "old\n"
    assert sorted(p.name for p in tmp_path.iterdir()) == ["a.txt"]


# ------------------------------------------------------------------ packaging: pyproject, LICENSE
import ast
import json
import os
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent


def _pyproject() -> dict:
    if sys.version_info >= (3, 11):
        import tomllib
    else:  # pragma: no cover
        import tomli as tomllib
    return tomllib.loads((ROOT / "pyproject.toml").read_text(encoding="utf-8"))


def test_packages_list_names_every_package_under_symgeom():
    """The explicit packages list (needed for the symgeom.generated mapping) misses no subpackage."""
    st = _pyproject()["tool"]["setuptools"]
    on_disk = {".".join(p.parent.relative_to(ROOT).parts) for p in (ROOT / "symgeom").rglob("__init__.py")
               if "__pycache__" not in p.parts}
    assert set(st["packages"]) == on_disk | {"symgeom.generated"}, set(st["packages"]) ^ (on_disk | {"symgeom.generated"})
    assert len(st["packages"]) == len(set(st["packages"]))
    assert st["package-dir"] == {"symgeom.generated": "generated"}
    assert (ROOT / "generated" / "__init__.py").is_file() and not (ROOT / "symgeom" / "generated").exists()


def test_license_file_is_mit_and_referenced():
    proj = _pyproject()["project"]
    assert proj["license"] == "MIT" and proj["license-files"] == ["LICENSE"]
    text = (ROOT / "LICENSE").read_text(encoding="utf-8")
    assert text.startswith("MIT License") and "Copyright (c) 2026 The symgeom developers" in text
    assert "WITHOUT WARRANTY OF ANY KIND" in text
    # PEP 639 metadata needs setuptools >= 77 (build requirement and the test extra agree)
    assert _pyproject()["build-system"]["requires"] == ["setuptools>=77"]
    assert "setuptools>=77" in proj["optional-dependencies"]["test"]
    assert any(d.startswith("platformdirs") for d in proj["dependencies"])


# ------------------------------------------------------------------ symgeom.generated
def test_generated_modules_import_as_symgeom_generated():
    import symgeom.codegen as cg
    import symgeom.generated as g

    assert cg.generated_dir() == Path(g.__file__).resolve().parent
    for name in g.__all__:
        m = cg.load(name)
        assert m.__name__ == f"symgeom.generated.{name}" and sys.modules[m.__name__] is m
        assert Path(m.__file__).resolve() == cg.generated_dir() / f"{name}.py"
    assert sorted(g.__all__) == sorted(p.stem for p in cg.generated_dir().glob("*.py") if p.stem != "__init__")
    assert "symgeom.generated" in g.__doc__ and "from generated import" not in g.__doc__


def test_load_refuses_bad_and_unknown_names(tmp_path):
    from symgeom.codegen import load
    from symgeom.errors import SymgeomError

    for bad in ("../tube", "tube.py", "", 3):
        with pytest.raises(SymgeomError, match="not a Python identifier"):
            load(bad)
    with pytest.raises(SymgeomError, match="no generated module 'nosuch' in .*generated"):
        load("nosuch")
    with pytest.raises(SymgeomError, match="no generated module 'tube' in"):
        load("tube", tmp_path)


@pytest.mark.parametrize("path", sorted(p.name for p in (ROOT / "generated").glob("*.py")))
def test_generated_files_import_numpy_and_scipy_only(path):
    """Module-level imports of every generated file: numpy, scipy, the standard library and, of
    symgeom, only the shared runtime symgeom.generated.runtime (numba only lazily, inside the fast path)."""
    tree = ast.parse((ROOT / "generated" / path).read_text(encoding="utf-8"))
    top = set()
    for node in tree.body:
        if isinstance(node, ast.Import):
            top |= {a.name.split(".")[0] for a in node.names}
            assert not any(a.name.startswith("symgeom") for a in node.names)
        elif isinstance(node, ast.ImportFrom):
            top.add((node.module or "").split(".")[0])
            if (node.module or "").startswith("symgeom"):
                assert node.module == "symgeom.generated" and [a.name for a in node.names] == ["runtime"]
    assert top <= {"functools", "math", "numpy", "scipy", "symgeom"}, top
    lazy = {a.name for n in ast.walk(tree) if isinstance(n, ast.Import) for a in n.names} - top
    assert lazy <= {"numba"}, lazy


@pytest.mark.parametrize("name", sorted(p.stem for p in (ROOT / "generated").glob("*.py") if p.stem != "__init__"))
def test_importing_a_generated_module_loads_no_sympy(name):
    code = (f"import json, sys, symgeom.generated.{name}; "
            "print(json.dumps([sorted(k for k in ('sympy', 'mpmath', 'jinja2', 'numba') if k in sys.modules), "
            "sorted(k for k in sys.modules if k.startswith('symgeom'))]))")
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True)
    heavy, ours = json.loads(out.stdout)
    assert heavy == []
    assert ours == sorted({"symgeom", "symgeom._version", "symgeom.generated", "symgeom.generated.runtime",
                           f"symgeom.generated.{name}"})


def test_source_tree_without_install_still_imports_symgeom_generated():
    """symgeom found on sys.path from a checkout (no install, no site: python -S) registers the
    checkout's generated/ as symgeom.generated."""
    code = ("import sys; sys.path.insert(0, sys.argv[1]); import symgeom.codegen as cg; "
            "d = cg.generated_dir(); import symgeom.generated as g; "
            "print(d, g.__name__, 'membrane_monge' in g.__all__, cg.checkout_root())")
    out = subprocess.run([sys.executable, "-S", "-c", code, str(ROOT)], capture_output=True, text=True, check=True)
    assert out.stdout.split() == [str(ROOT / "generated"), "symgeom.generated", "True", str(ROOT)]


# ------------------------------------------------------------------ where `symgeom generate` writes
def test_default_target_is_the_checkout_here():
    import symgeom.codegen as cg
    from symgeom.codegen.render import default_out_dir

    assert cg.checkout_root() == ROOT
    assert default_out_dir() == ROOT / "generated"
    assert cg.installed_location(ROOT / "generated") is None


def test_default_target_outside_a_checkout_is_the_user_cache(tmp_path, monkeypatch):
    import symgeom.codegen as cg
    from symgeom.codegen.render import default_out_dir

    monkeypatch.setattr(cg, "checkout_root", lambda: None)
    monkeypatch.setenv("SYMGEOM_CACHE", str(tmp_path / "cache"))
    assert default_out_dir() == cg.user_generated_dir() == tmp_path / "cache"
    monkeypatch.delenv("SYMGEOM_CACHE")
    if sys.platform.startswith("linux"):
        monkeypatch.setenv("XDG_CACHE_HOME", str(tmp_path / "xdg"))
        assert default_out_dir() == tmp_path / "xdg" / "symgeom" / "generated"


def test_read_only_checkout_falls_back_to_the_user_cache(tmp_path, monkeypatch):
    import symgeom.codegen.render as R

    real = os.access
    monkeypatch.setattr(R.os, "access", lambda p, mode: False if Path(p) == ROOT / "generated" else real(p, mode))
    monkeypatch.setenv("SYMGEOM_CACHE", str(tmp_path / "cache"))
    assert R.default_out_dir() == tmp_path / "cache"


def test_generate_refuses_site_packages(tmp_path, monkeypatch, capsys):
    import symgeom.codegen as cg
    from symgeom.cli import main
    from symgeom.codegen.render import WriteError, generate

    site = tmp_path / "site-packages"
    monkeypatch.setattr(cg, "_site_dirs", lambda: [site.resolve()])
    with pytest.raises(WriteError, match="refusing to write generated modules into .*site-packages/symgeom/generated"):
        generate(site / "symgeom" / "generated")
    assert main(["generate", "--out", str(site / "x")]) == 2
    err = capsys.readouterr().err
    assert "refusing to write" in err and "site-packages" in err and "choose another --out" in err
    assert not site.exists()
    # outside a checkout the installed package itself is refused too, wherever it lives
    monkeypatch.setattr(cg, "checkout_root", lambda: None)
    assert cg.installed_location(ROOT / "symgeom" / "x.py") == ROOT / "symgeom"
    assert cg.installed_location(ROOT / "generated") == ROOT / "generated"
    assert cg.installed_location(tmp_path / "elsewhere") is None


def test_ci_runs_the_readmes_test_command_verbatim():
    """.ci/run runs the README's test command exactly as the README prints it (the quickstart's second block)."""
    import re
    from pathlib import Path

    root = Path(__file__).resolve().parent.parent
    readme = (root / "README.md").read_text(encoding="utf-8")
    quick = readme[readme.index("## Quickstart"):readme.index("## What is here")]
    blocks = re.findall(r"```\n(.*?)\n```", quick, flags=re.S)
    assert len(blocks) == 2 and "symgeom reproduce" in blocks[0] and "pytest" in blocks[1]
    ci_lines = (root / ".ci" / "run").read_text(encoding="utf-8").splitlines()
    assert blocks[1].strip() in [line.strip() for line in ci_lines]

"""The layering is enforced, not described: import-linter's contract in pyproject.toml (core < engines <
problems < tools, imports inside functions counted) and no private name imported across modules."""

import ast
import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
PACKAGE = ROOT / "symgeom"


def _lint_imports():
    exe = Path(sys.executable).with_name("lint-imports")
    if not exe.exists():
        pytest.skip("import-linter is not installed (it comes with the test extra: pip install -e '.[test]')")
    return exe


def test_layers_contract_is_kept():
    proc = subprocess.run([str(_lint_imports()), "--config", str(ROOT / "pyproject.toml")], cwd=ROOT,
                          capture_output=True, text=True, timeout=300)
    assert proc.returncode == 0, proc.stdout[-4000:] + proc.stderr[-2000:]
    assert "1 kept, 0 broken" in proc.stdout


def test_the_contract_fails_on_an_engine_importing_a_problem(tmp_path):
    """Mutation check: a function-level import of a problem package from the code generator breaks it."""
    import shutil
    copy = tmp_path / "symgeom"
    shutil.copytree(PACKAGE, copy, ignore=shutil.ignore_patterns("__pycache__"))
    with open(copy / "codegen" / "printer.py", "a") as f:
        f.write("\n\ndef _leak():\n    from ..problems.tube import rows  # noqa: F401\n")
    proc = subprocess.run([str(_lint_imports()), "--config", str(ROOT / "pyproject.toml")], cwd=tmp_path,
                          capture_output=True, text=True, timeout=300, env={"PYTHONPATH": str(tmp_path),
                                                                              "PATH": "/usr/bin:/bin"})
    assert proc.returncode != 0 and "symgeom.codegen.printer -> symgeom.problems.tube.rows" in proc.stdout


def _private_imports(path: Path):
    """``from <symgeom module> import _name`` anywhere in the file (functions included)."""
    tree = ast.parse(path.read_text(), filename=str(path))
    out = []
    for node in ast.walk(tree):
        if isinstance(node, ast.ImportFrom) and (node.level > 0 or (node.module or "").startswith("symgeom")):
            for alias in node.names:
                if alias.name.startswith("_") and not alias.name.startswith("__"):
                    out.append(f"{path.relative_to(ROOT)}:{node.lineno}: {alias.name}")
    return out


def test_no_private_name_is_imported_across_modules():
    found = [hit for f in sorted(PACKAGE.rglob("*.py")) for hit in _private_imports(f)]
    assert found == []


def test_the_private_import_scan_finds_one(tmp_path):
    """Mutation check: the scan sees a private import inside a function, relative or absolute."""
    f = tmp_path / "m.py"
    f.write_text("def g():\n    from .other import _hidden\n    from symgeom.x import public, _also\n")
    global ROOT
    saved, ROOT = ROOT, tmp_path
    try:
        assert _private_imports(f) == ["m.py:2: _hidden", "m.py:3: _also"]
    finally:
        ROOT = saved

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
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent


def _pyproject() -> dict:
    if sys.version_info >= (3, 11):
        import tomllib
    else:  # pragma: no cover
        import tomli as tomllib
    return tomllib.loads((ROOT / "pyproject.toml").read_text(encoding="utf-8"))


def test_license_file_is_mit_and_referenced():
    proj = _pyproject()["project"]
    assert proj["license"] == "MIT" and proj["license-files"] == ["LICENSE"]
    text = (ROOT / "LICENSE").read_text(encoding="utf-8")
    assert text.startswith("MIT License") and "Copyright (c) 2026 The symgeom developers" in text
    assert "WITHOUT WARRANTY OF ANY KIND" in text
    # PEP 639 metadata needs setuptools >= 77 (build requirement and the test extra agree)
    assert _pyproject()["build-system"]["requires"] == ["setuptools>=77"]
    assert "setuptools>=77" in proj["optional-dependencies"]["test"]


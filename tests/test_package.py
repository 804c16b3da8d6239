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

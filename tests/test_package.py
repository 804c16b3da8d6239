import subprocess
import sys


def test_import_is_cheap():
    code = "import sys, symgeom; print('sympy' in sys.modules)"
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True)
    assert out.stdout.strip() == "False"


def test_cli_help():
    out = subprocess.run([sys.executable, "-m", "symgeom", "--help"], capture_output=True, text=True, check=True)
    assert "verify" in out.stdout

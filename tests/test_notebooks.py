"""Every teaching notebook derivations/NN_*.py (jupytext py:percent) runs as a plain script.

Each notebook is executed in a fresh interpreter (sys.executable) with cwd = tmp_path (so nothing
is written into the repository), MPLBACKEND=Agg and the repository root on PYTHONPATH; the test
asserts exit status 0 (the notebooks assert their own results).  A notebook whose header states
an expected runtime above 20 s (or none) is marked slow.
"""

from __future__ import annotations

import os
import re
import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
NOTEBOOKS = sorted((ROOT / "derivations").glob("[0-9][0-9]_*.py"))
TIMEOUT = 600


def _expected_seconds(path: Path):
    """Seconds from the header line 'Expected runtime: about N s' (or 'N min'); None if absent."""
    head = path.read_text(encoding="utf-8")[:4000]
    m = re.search(r"[Ee]xpected run\s*-?time[^0-9]{0,30}([0-9]+(?:\.[0-9]+)?)\s*(ms|s\b|sec|seconds|min|minutes)", head)
    if not m:
        return None
    v = float(m.group(1))
    unit = m.group(2)
    return v / 1000 if unit == "ms" else v * 60 if unit.startswith("min") else v


def _params():
    out = []
    for nb in NOTEBOOKS:
        t = _expected_seconds(nb)
        marks = [pytest.mark.slow] if t is None or t > 20 else []
        out.append(pytest.param(nb, id=nb.stem, marks=marks))
    return out


def test_expected_runtime_parser(tmp_path):
    p = tmp_path / "01_x.py"
    p.write_text("# Expected runtime: about 5 s on a laptop.\n")
    assert _expected_seconds(p) == 5.0
    p.write_text("# Expected runtime: 2 min\n")
    assert _expected_seconds(p) == 120.0
    p.write_text("# nothing here\n")
    assert _expected_seconds(p) is None


if NOTEBOOKS:
    @pytest.mark.parametrize("notebook", _params())
    def test_notebook_runs(notebook, tmp_path):
        env = dict(os.environ)
        env["MPLBACKEND"] = "Agg"
        env["PYTHONPATH"] = os.pathsep.join([str(ROOT), *filter(None, [env.get("PYTHONPATH")])])
        proc = subprocess.run([sys.executable, str(notebook)], cwd=tmp_path, env=env,
                              capture_output=True, text=True, timeout=TIMEOUT)
        assert proc.returncode == 0, (
            f"{notebook.name} exited with {proc.returncode}\n--- stdout (tail) ---\n{proc.stdout[-3000:]}"
            f"\n--- stderr (tail) ---\n{proc.stderr[-5000:]}")
else:
    def test_notebook_runs():
        pytest.skip("no notebooks derivations/NN_*.py yet")

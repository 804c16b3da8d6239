"""A problem a user adds: the out-of-tree package examples/euler_buckling (Euler buckling of a filament).

The fast tests load its ``PROBLEM`` through :func:`symgeom.registry.load` from the source tree (a real
:class:`importlib.metadata.EntryPoint` with the value its pyproject.toml declares, the package found on
``sys.path``), check its derivation against the textbook equations, its generated kernel against the
symbolic determinants and its rows against the closed forms (and the clamped-hinged load against
mpmath's root of tan k = k).  The slow test does what a user does: a fresh venv, symgeom installed
from the checkout, then ``pip install ./examples/euler_buckling``, and runs ``symgeom problems list
--json`` and ``symgeom reproduce --only euler_buckling`` there (offline: no build isolation, no index,
dependencies from this environment as in tests/test_wheel.py).
"""

import ast
import doctest
import importlib
import json
import math
import os
import shutil
import subprocess
import sys
import sysconfig
from importlib.metadata import EntryPoint
from pathlib import Path

import numpy as np
import pytest
import sympy as sp

from symgeom import registry

ROOT = Path(__file__).resolve().parent.parent
EXAMPLE = ROOT / "examples" / "euler_buckling"
PACKAGE = "symgeom_euler_buckling"
ROW_IDS = ["euler_buckling.hinged_hinged", "euler_buckling.clamped_free", "euler_buckling.clamped_clamped",
           "euler_buckling.clamped_hinged"]


def _declared_entry_point() -> EntryPoint:
    """The entry point exactly as the example's pyproject.toml declares it."""
    if sys.version_info >= (3, 11):
        import tomllib
    else:  # pragma: no cover
        import tomli as tomllib
    meta = tomllib.loads((EXAMPLE / "pyproject.toml").read_text(encoding="utf-8"))
    (name, value), = meta["project"]["entry-points"][registry.ENTRY_POINT_GROUP].items()
    return EntryPoint(name, value, registry.ENTRY_POINT_GROUP)


@pytest.fixture
def example(monkeypatch, tmp_path):
    """The example package importable from the source tree; the user cache in a temporary directory."""
    monkeypatch.syspath_prepend(str(EXAMPLE))
    monkeypatch.setenv("SYMGEOM_CACHE", str(tmp_path / "cache"))
    return importlib.import_module(PACKAGE)


def test_problem_loads_through_its_entry_point(example):
    from symgeom.cli_problems import describe

    ep = _declared_entry_point()
    assert (ep.name, ep.value) == ("euler_buckling", f"{PACKAGE}:PROBLEM")
    report = registry.load([ep])
    assert report.ok, report.failures
    (problem,) = report.problems
    assert problem.package == PACKAGE and problem.id == "euler_buckling"
    entry = describe(problem)
    assert entry["rows"] == ROW_IDS
    assert entry["kernels"] == [{"name": "euler_buckling", "shipped": False}]
    assert all(r.startswith(problem.id + ".") for r in entry["rows"])


def test_rows_agree_with_the_closed_forms(example, tmp_path):
    import mpmath

    (problem,) = registry.load([_declared_entry_point()]).problems
    ctx = {}
    results = {r.id: registry.evaluate(r, ctx) for r in problem.row_list()}
    assert [r["status"] for r in results.values()] == ["agrees"] * 4, results
    exact = {"hinged_hinged": math.pi**2, "clamped_free": math.pi**2 / 4, "clamped_clamped": 4 * math.pi**2}
    for pair, value in exact.items():
        assert abs(results[f"euler_buckling.{pair}"]["computed"] / value - 1) < 1e-12
    # clamped-hinged: P_c L^2/A = k^2 with tan k = k (stated to four figures only): mpmath's root
    k = mpmath.findroot(lambda k: mpmath.tan(k) - k, 4.49)
    assert abs(results["euler_buckling.clamped_hinged"]["computed"] / float(k**2) - 1) < 1e-12
    files = sorted(p.name for p in (tmp_path / "cache").iterdir())
    assert len(files) == 1 and files[0].startswith("euler_buckling_") and files[0].endswith(".py")
    assert ctx["euler_buckling.kernel"].status == "miss"


def test_derivation_gives_the_textbook_equations(example):
    from symgeom.jets import unknown
    from symgeom.mechanics.rod import S

    d = importlib.import_module(f"{PACKAGE}.derivation")
    h, lam = unknown("h", S), unknown("lam", S)
    A, P = d.A, d.P
    assert sp.expand(d.buckling_equation().expr - (A * h.shift(S, 4) + P * h.shift(S, 2))) == 0
    assert d.axial_equation() == lam.shift(S)
    lin = d.linearized()
    assert list(lin["base_force"]) == [-P, 0, 0] and lin["twisting_moment"] == 0
    assert list(lin["force"]) == [lam, -A * h.shift(S, 3) - P * h.shift(S), 0]
    hx = unknown("h", d.XI)
    j = [hx] + [hx.shift(d.XI, k) for k in range(1, 4)]
    assert d.end_conditions() == {"clamped": (j[0], j[1]), "hinged": (j[0], j[2]),
                                  "free": (j[2], j[3] + d.LOAD * j[1])}
    with pytest.raises(ValueError, match="unknown end"):
        d.characteristic_matrix("clamped", "glued")
    with pytest.raises(ValueError, match="not a function of p"):
        d.dimensionless(A * h.shift(S) + h)               # two scales: no dimensionless form in p alone
    with pytest.raises(ValueError, match="no jet"):
        d.dimensionless(A * P)


@pytest.mark.parametrize("left,right,closed", [("hinged", "hinged", sp.pi**2), ("clamped", "free", sp.pi**2 / 4),
                                               ("clamped", "clamped", 4 * sp.pi**2)])
def test_determinants_vanish_exactly_at_the_closed_forms(example, left, right, closed):
    d = importlib.import_module(f"{PACKAGE}.derivation")
    det = d.characteristic_determinant(left, right)
    assert sp.simplify(det.subs(d.LOAD, closed)) == 0
    below, above = (float(det.subs(d.LOAD, closed * f)) for f in (sp.Rational(999, 1000), sp.Rational(1001, 1000)))
    assert below * above < 0                                 # a simple root, where the scan finds it
    grid = np.linspace(0.01, 0.999 * float(closed), 400)     # and the lowest one: no sign change below
    values = np.array([float(det.subs(d.LOAD, x)) for x in grid])
    assert np.all(np.sign(values) == np.sign(values[0]))


def test_generated_kernel_matches_the_symbolic_determinants(example, tmp_path):
    d = importlib.import_module(f"{PACKAGE}.derivation")
    kern = importlib.import_module(f"{PACKAGE}.kernel")
    module = kern.generated_kernel(tmp_path / "k").module
    rng = np.random.default_rng(15)
    ps = rng.uniform(0.5, 100.0, 40)
    for left, right in d.END_PAIRS:
        det = d.characteristic_determinant(left, right)
        got = getattr(module, kern.function_name(left, right))(p=ps)
        want = np.array([float(det.subs(d.LOAD, sp.Float(x, 30)).evalf(30)) for x in ps])
        assert got.shape == ps.shape
        np.testing.assert_allclose(got, want, rtol=1e-12, atol=1e-14)


def test_kernel_goes_to_the_cache_once_and_never_into_site_packages(example, tmp_path):
    from symgeom.codegen.render import WriteError

    kern = importlib.import_module(f"{PACKAGE}.kernel")
    first = kern.generated_kernel()                            # $SYMGEOM_CACHE
    assert first.status == "miss" and first.path.parent == (tmp_path / "cache").resolve()
    stamp = first.path.stat().st_mtime_ns
    again = kern.generated_kernel()
    assert again.status == "hit" and again.path == first.path and first.path.stat().st_mtime_ns == stamp
    first.path.write_text("# not a generated module\n", encoding="utf-8")     # a corrupt file is replaced
    assert kern.generated_kernel().status == "miss"
    assert first.path.read_text(encoding="utf-8").startswith("# generated")
    site = Path(sysconfig.get_paths()["purelib"])
    before = set(site.iterdir())
    with pytest.raises(WriteError, match="installed location"):
        kern.generated_kernel(site)
    assert set(site.iterdir()) == before


def test_example_docstrings_run(example, tmp_path):
    for name in ("derivation", "kernel", "rows"):
        mod = importlib.import_module(f"{PACKAGE}.{name}")
        res = doctest.testmod(mod, optionflags=doctest.ELLIPSIS | doctest.NORMALIZE_WHITESPACE)
        assert res.attempted >= 1 and res.failed == 0, name


def _symgeom_imports(path: Path):
    for node in ast.walk(ast.parse(path.read_text(encoding="utf-8"))):
        if isinstance(node, ast.ImportFrom) and node.module and node.module.split(".")[0] == "symgeom":
            yield node.module, [a.name for a in node.names]
        elif isinstance(node, ast.Import):
            for a in node.names:
                if a.name.split(".")[0] == "symgeom":
                    yield a.name, []
        elif isinstance(node, ast.Attribute) and node.attr.startswith("_") and not node.attr.startswith("__"):
            yield f"<attribute>.{node.attr}", []


def test_example_uses_only_public_symgeom_api():
    """No private module or name of symgeom, only names a module exports (its __all__)."""
    sources = sorted((EXAMPLE / PACKAGE).glob("*.py"))
    assert len(sources) == 4
    seen = 0
    for path in sources:
        for module, names in _symgeom_imports(path):
            assert not module.startswith("<attribute>"), f"{path.name}: private attribute {module}"
            assert not any(part.startswith("_") for part in module.split(".")), f"{path.name}: private module {module}"
            exported = getattr(importlib.import_module(module), "__all__", None)
            for n in names:
                assert not n.startswith("_"), f"{path.name}: private name {module}.{n}"
                assert exported is None or n in exported, f"{path.name}: {module}.{n} is not in its __all__"
                seen += 1
    assert seen >= 15


# ------------------------------------------------------------------------------------------ slow
_IGNORE = shutil.ignore_patterns(".git", ".venv", "build", "dist", "*.egg-info", "__pycache__", ".pytest_cache",
                                 ".hypothesis", "out", ".ipynb_checkpoints")


def _run(cmd, *, cwd, env=None, timeout=900, check=True):
    res = subprocess.run([str(c) for c in cmd], cwd=cwd, env=env, capture_output=True, text=True, timeout=timeout)
    if check and res.returncode != 0:
        raise AssertionError(f"{' '.join(map(str, cmd))} exited {res.returncode}\nstdout:\n{res.stdout[-3000:]}\n"
                             f"stderr:\n{res.stderr[-3000:]}")
    return res


@pytest.mark.slow
def test_installed_plugin_is_listed_reproduced_and_generates_into_the_cache(tmp_path):
    src = tmp_path / "src"                       # a copy of the checkout: builds leave nothing in the tree
    shutil.copytree(ROOT, src, ignore=_IGNORE)
    venv = tmp_path / "venv"
    _run([sys.executable, "-m", "venv", venv], cwd=tmp_path)
    py = venv / ("Scripts/python.exe" if os.name == "nt" else "bin/python")
    site = Path(_run([py, "-c", "import sysconfig; print(sysconfig.get_paths()['purelib'])"],
                     cwd=tmp_path).stdout.strip()).resolve()
    ours = {sysconfig.get_paths()["purelib"], sysconfig.get_paths()["platlib"]}
    (site / "_symgeom_test_deps.pth").write_text("".join(f"{p}\n" for p in sorted(ours)), encoding="utf-8")
    # the wheels are built by this environment's setuptools (>= 77, PEP 639 metadata; the venv's own
    # setuptools, if any, may be older), then installed into the venv as a user installs them
    dist = tmp_path / "dist"
    for project in (src, src / "examples" / "euler_buckling"):
        _run([sys.executable, "-m", "pip", "wheel", "--no-deps", "--no-build-isolation", "--no-index", "-q", "-w", dist,
              project], cwd=tmp_path)
    (core,), (plugin,) = dist.glob("symgeom-*.whl"), dist.glob("symgeom_euler_buckling-*.whl")
    pip = [py, "-m", "pip", "install", "--no-index", "-q"]
    _run(pip + ["--no-deps", core], cwd=tmp_path)
    _run(pip + [plugin], cwd=tmp_path)           # its dependencies (symgeom, sympy, numpy, scipy) are installed
    work, cache = tmp_path / "elsewhere", tmp_path / "cache"
    work.mkdir()
    env = {k: v for k, v in os.environ.items() if k not in ("PYTHONPATH", "PYTHONHOME")}
    env.update(SYMGEOM_CACHE=str(cache), XDG_CACHE_HOME=str(tmp_path / "xdg"), HOME=str(tmp_path / "home"),
               MPLBACKEND="Agg")
    symgeom = venv / "bin" / "symgeom"

    where = json.loads(_run([py, "-c", f"import json, symgeom, {PACKAGE}; print(json.dumps([symgeom.__file__, "
                                       f"{PACKAGE}.__file__]))"], cwd=work, env=env).stdout)
    assert all(Path(f).resolve().is_relative_to(site) for f in where), where     # installed, not the checkout

    listing = json.loads(_run([symgeom, "problems", "list", "--json"], cwd=work, env=env).stdout)
    assert listing["failures"] == []
    (entry,) = [p for p in listing["problems"] if p["id"] == "euler_buckling"]
    assert entry["package"] == PACKAGE and entry["rows"] == ROW_IDS
    assert entry["kernels"] == [{"name": "euler_buckling", "shipped": False}]
    assert {"tube", "twirling"} <= {p["id"] for p in listing["problems"]}     # symgeom's own still there

    def tree():
        return {p: p.stat().st_mtime_ns for p in site.rglob("*") if "__pycache__" not in p.parts}

    before = tree()
    res = _run([symgeom, "reproduce", "--only", "euler_buckling"], cwd=work, env=env)
    rows = {line.split()[0]: line.split() for line in res.stdout.splitlines() if line.startswith("euler_buckling.")}
    assert sorted(rows) == sorted(ROW_IDS), res.stdout
    assert all("agrees" in cells for cells in rows.values()), res.stdout
    assert "4 results" in res.stdout and "agrees 4" in res.stdout
    assert tree() == before                                                  # nothing written into site-packages
    assert not list(site.rglob("euler_buckling_*.py")) and not list(work.iterdir())
    (kernel,) = cache.glob("euler_buckling_*.py")
    stamp = kernel.stat().st_mtime_ns

    res = _run([symgeom, "reproduce", "--only", "euler_buckling", "--json"], cwd=work, env=env)
    results = json.loads(res.stdout)["results"]
    assert [r["id"] for r in results] == ROW_IDS and {r["status"] for r in results} == {"agrees"}
    assert all(r["rel_diff"] < 1e-12 for r in results[:3])
    assert all(r["note"].endswith(f"({kernel.name}, hit)") for r in results)   # the cached kernel, not re-rendered
    assert kernel.stat().st_mtime_ns == stamp

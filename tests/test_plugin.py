"""A problem a user adds: the out-of-tree package examples/euler_buckling (Euler buckling of a filament).

The fast tests load its ``PROBLEM`` through :func:`symgeom.registry.load` from the source tree (a real
:class:`importlib.metadata.EntryPoint` with the value its pyproject.toml declares, the package found on
``sys.path``), check its derivation against the textbook equations, its generated kernel against the
symbolic determinants and its rows against the closed forms (and the clamped-hinged load against
mpmath's root of tan k = k).  Its scene object ``compressed-rod`` and model ``euler_buckling.critical_load``
are planned and run in this process through symgeom's scene API and CLI (``symgeom scene plan/run``),
with the example's problem added to the scene tables for the test (:func:`scene_tables`).  The slow test
does what a user does: a fresh venv, symgeom installed from the checkout, then ``pip install
./examples/euler_buckling``, and runs ``symgeom problems list --json``, ``symgeom reproduce --only
euler_buckling`` and ``symgeom scene run examples/euler_buckling/scenes/column.toml`` there (offline: no
build isolation, no index, dependencies from this environment as in tests/test_wheel.py).
"""

import ast
import doctest
import importlib
import json
import math
import os
import shutil
import sys
import sysconfig
from dataclasses import replace
from importlib.metadata import EntryPoint
from pathlib import Path
from types import MappingProxyType

import numpy as np
import pytest
from installtools import IGNORE, run
import sympy as sp

from symgeom import registry

ROOT = Path(__file__).resolve().parent.parent
EXAMPLE = ROOT / "examples" / "euler_buckling"
PACKAGE = "symgeom_euler_buckling"
COLUMN = EXAMPLE / "scenes" / "column.toml"
MODEL = "euler_buckling.critical_load"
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
    assert entry["models"] == [MODEL]
    assert [o.name for o in problem.scene_object_list()] == ["compressed-rod"]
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
    assert len(files) == 2 and files[0].startswith("euler_buckling_") and files[0].endswith(".py"), files
    assert files[1] == "recipes"                       # the kernel cache's record of the recipe's signature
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
    assert set(d.END_PAIRS) < set(kern.KERNEL_PAIRS)
    for left, right in kern.KERNEL_PAIRS:
        det = d.characteristic_determinant(left, right)
        got = getattr(module, kern.function_name(left, right))(p=ps)
        want = np.array([float(det.subs(d.LOAD, sp.Float(x, 30)).evalf(30)) for x in ps])
        assert got.shape == ps.shape
        np.testing.assert_allclose(got, want, rtol=1e-12, atol=1e-14)


def test_kernel_goes_to_the_cache_once_and_never_into_site_packages(example, tmp_path, monkeypatch):
    from symgeom.codegen.cache import KernelCache, KernelCacheError

    kern = importlib.import_module(f"{PACKAGE}.kernel")
    first = kern.generated_kernel()                            # $SYMGEOM_CACHE
    path = Path(first.path)
    assert (first.status, first.derived) == ("miss", True) and path.parent == (tmp_path / "cache").resolve()
    assert first.recipe == kern.recipe() and first.recipe.key.startswith("euler_buckling[derivation=")
    stamp = path.stat().st_mtime_ns
    # a new cache on the same directory: the recipe's record names the file, nothing is derived
    with monkeypatch.context() as m:
        m.setattr(kern, "module_spec", lambda: pytest.fail("derived although the kernel is cached"))
        again = kern.generated_kernel()
        assert (again.status, again.derived) == ("hit", False) and again.path == first.path
        assert kern.kernel_from(KernelCache(tmp_path / "cache")).status == "hit"
    assert path.stat().st_mtime_ns == stamp
    path.write_text("# not a generated module\n", encoding="utf-8")     # a corrupt file is replaced
    fixed = kern.generated_kernel()
    assert (fixed.status, fixed.derived) == ("miss", True)
    assert path.read_text(encoding="utf-8").startswith("# generated")
    site = Path(sysconfig.get_paths()["purelib"])
    before = set(site.iterdir())
    with pytest.raises(KernelCacheError, match="installed location"):
        kern.generated_kernel(site)
    with pytest.raises(KernelCacheError, match="installed location"):
        kern.kernel_from(KernelCache(site / "symgeom-kernels"))
    assert set(site.iterdir()) == before


def test_a_changed_derivation_changes_the_recipe(example, tmp_path, monkeypatch):
    """The cache's fingerprint covers symgeom's sources and the build function's, not the modules the
    build function calls: the digest of the derivation in the recipe's options stands for them."""
    kern = importlib.import_module(f"{PACKAGE}.kernel")
    digest = kern.derivation_digest()
    assert kern.recipe().option("derivation") == digest and len(digest) == 16
    copy = tmp_path / "pkg" / PACKAGE
    shutil.copytree(EXAMPLE / PACKAGE, copy, ignore=shutil.ignore_patterns("__pycache__"))
    src = (copy / "derivation.py").read_text(encoding="utf-8")
    (copy / "derivation.py").write_text(src + "\n# edited\n", encoding="utf-8")
    monkeypatch.setattr(kern, "__file__", str(copy / "kernel.py"))
    edited = kern.recipe()
    assert edited.option("derivation") == kern.derivation_digest() != digest
    assert edited.key != f"euler_buckling[derivation={digest}]"


def test_example_docstrings_run(example, tmp_path):
    for name in ("derivation", "kernel", "rows", "scene_object", "scene"):
        mod = importlib.import_module(f"{PACKAGE}.{name}")
        res = doctest.testmod(mod, optionflags=doctest.ELLIPSIS | doctest.NORMALIZE_WHITESPACE)
        assert res.attempted >= 1 and res.failed == 0, name


# ------------------------------------------------------------------------------------------ the scene
def scene_tables(monkeypatch, problem):
    """Add ``problem``'s scene objects and models to symgeom's scene tables for one test.

    The scene format, planner and runner read :func:`symgeom.sceneobject.object_table` and
    :func:`symgeom.scenemodel.model_table`, which are built once per process from
    :func:`symgeom.registry.problems` and cached (in private module dicts); symgeom offers no public
    way to rebuild them, so patching the entry points -- as tests/test_registry.py does for
    ``symgeom problems list``, which calls :func:`symgeom.registry.load` anew, through the private
    ``registry._entry_points`` -- does not reach a table built earlier in the session.  Instead
    every binding of the two public functions in symgeom's loaded modules is replaced, for this
    test only (pytest's monkeypatch), by one returning the installed table plus the example's entries.
    """
    import symgeom.scenes.models  # the modules that bind the tables are loaded first
    import symgeom.scenes.rules
    import symgeom.scenes.spec  # noqa: F401
    from symgeom import scenemodel, sceneobject

    base_objects, base_models = sceneobject.object_table, scenemodel.model_table

    def objects():
        return MappingProxyType({**base_objects(), **{o.name: o for o in problem.scene_object_list()}})

    def models():
        return MappingProxyType({**base_models(), **{m.id: m for m in problem.model_list()}})

    patched = []
    for name, module in sorted(sys.modules.items()):
        if name != "symgeom" and not name.startswith("symgeom."):
            continue
        for attr, original, replacement in (("object_table", base_objects, objects), ("model_table", base_models, models)):
            if getattr(module, attr, None) is original:
                monkeypatch.setattr(module, attr, replacement)
                patched.append(f"{name}.{attr}")
    assert {"symgeom.sceneobject.object_table", "symgeom.scenemodel.model_table", "symgeom.scenes.spec.object_table",
            "symgeom.scenes.scene.object_table", "symgeom.scenes.rules.object_table",
            "symgeom.scenes.models.model_table"} <= set(patched), patched
    return patched


@pytest.fixture
def scenes(example, monkeypatch):
    """The example's problem loaded through its entry point, its scene object and model registered."""
    (problem,) = registry.load([_declared_entry_point()]).problems
    scene_tables(monkeypatch, problem)
    return problem


def _closed_forms():
    import mpmath
    k = float(mpmath.findroot(lambda k: mpmath.tan(k) - k, 4.49))
    # P_c L^2/A of each end pair the model runs (base, tip), mirror images included
    return {("hinged", "hinged"): math.pi**2, ("clamped", "free"): math.pi**2 / 4, ("free", "clamped"): math.pi**2 / 4,
            ("clamped", "clamped"): 4 * math.pi**2, ("clamped", "hinged"): k * k, ("hinged", "clamped"): k * k}


def test_column_scene_plans(scenes):
    from symgeom.sceneobject import object_table
    from symgeom.scenes import load
    from symgeom.scenes.plan import plan

    assert object_table()["compressed-rod"].questions == ("stability",)
    scene = load(COLUMN)
    assert (scene.object, scene.question, dict(scene.boundary)) == ("compressed-rod", "stability",
                                                                     {"base": "hinged", "tip": "hinged"})
    A, L, P = (scene.parameters[k] for k in ("A", "L", "P"))
    assert (A, L, P) == (2.2e-23, 1e-05, 1e-12)
    p = plan(scene)
    assert p.model == MODEL and p.warnings == ()
    assert p.scale("P_E").value == pytest.approx(math.pi**2 * A / L**2, rel=1e-15) and p.scale("P_E").unit == "N"
    assert p.scale("P/P_E").value == pytest.approx(P * L**2 / (math.pi**2 * A), rel=1e-15)
    assert {t.name: t.status for t in p.terms} == {"bend": "kept", "end-load": "kept", "stretching": "constraint",
                                                   "thermal-fluctuations": "dropped"}
    assert dict(p.options) == {"base": "hinged", "tip": "hinged"}


def test_column_scene_runs_against_the_closed_forms(scenes, tmp_path):
    from symgeom.scenes import load
    from symgeom.scenes.plan import plan
    from symgeom.scenes.run import run_scene

    scene = load(COLUMN)
    A, L, P = (scene.parameters[k] for k in ("A", "L", "P"))
    cache = tmp_path / "cache"
    res = run_scene(plan(scene), out_dir=tmp_path / "out", cache_dir=cache)
    record = json.loads((tmp_path / "out" / "result.json").read_text(encoding="utf-8"))
    summary = record["summary"]
    assert record["model"] == MODEL and summary == json.loads(json.dumps(dict(res.summary)))
    assert summary["critical_load"] == pytest.approx(math.pi**2 * A / L**2, rel=1e-13)        # pi^2 A/L^2, in N
    assert summary["ends"] == "hinged-hinged" and summary["rel_diff"] < 1e-13
    assert summary["stable"] is True and summary["load_over_critical"] == pytest.approx(P / summary["critical_load"])
    ((rec),) = record["cache"]
    assert (rec["module"], rec["status"], rec["derived"]) == ("euler_buckling", "miss", True)
    with np.load(tmp_path / "out" / "arrays.npz") as arrays:
        load_, det, stable = arrays["load"], arrays["determinant"], arrays["stable"]
    assert load_.shape == det.shape == stable.shape == (500,)
    assert load_[0] == pytest.approx(0.05 * summary["euler_load"]) and load_[-1] == pytest.approx(5 * summary["euler_load"])
    change = np.flatnonzero(np.sign(det[:-1]) != np.sign(det[1:]))
    assert load_[change[0]] < summary["critical_load"] < load_[change[0] + 1]               # D changes sign at P_c
    np.testing.assert_array_equal(stable, load_ < summary["critical_load"])
    assert {"arrays.npz", "plan.txt", "result.json", "scene.toml"} <= {p.name for p in (tmp_path / "out").iterdir()}

    factor = {}
    for (base, tip), p_c in _closed_forms().items():         # every end pair the model runs, one cache
        out = run_scene(plan(replace(scene, boundary={"base": base, "tip": tip})), cache_dir=cache)
        s = out.summary
        assert s["critical_load"] == pytest.approx(p_c * A / L**2, rel=1e-12), (base, tip)
        assert s["stable"] == bool(P < p_c * A / L**2) and s["rel_diff"] < 1e-12
        assert out.cache[0]["status"] == "hit" and out.cache[0]["derived"] is False
        factor[s["ends"]] = s["effective_length_factor"]
    assert factor["hinged-hinged"] == pytest.approx(1.0) and factor["clamped-free"] == pytest.approx(2.0)
    assert factor["clamped-clamped"] == pytest.approx(0.5) and factor["clamped-hinged"] == pytest.approx(0.6992, abs=1e-4)


@pytest.mark.parametrize("base,tip", [("hinged", "free"), ("free", "hinged"), ("free", "free")])
def test_ends_without_an_euler_load_are_refused_at_plan_time(scenes, base, tip):
    from symgeom.errors import SceneError
    from symgeom.scenes import load
    from symgeom.scenes.plan import plan

    d = importlib.import_module(f"{PACKAGE}.derivation")
    det = d.characteristic_determinant(base, tip)           # the rigid motion: D vanishes at p = 0 (or everywhere)
    assert sp.limit(det, d.LOAD, 0, "+") == 0
    with pytest.raises(SceneError, match=f"got {base}/{tip} .*no Euler load"):
        plan(replace(load(COLUMN), boundary={"base": base, "tip": tip}))


def test_scene_format_checks_the_plugins_keys(scenes, tmp_path):
    from symgeom.errors import SceneError
    from symgeom.scenes import load
    from symgeom.scenes.plan import plan

    text = COLUMN.read_text(encoding="utf-8")
    bad = {'P = "1 pN"': ('P = "-1 pN"', "parameters.P: unphysical value"),
           'A = "2.2e-23 J*m"': ('A = "2.2e-23 J"', "parameters.A: inconsistent dimension"),
           "load_range = [0.05, 5.0]": ("load_range = [5.0]", "question.load_range: \\[min, max\\]"),
           "points = 500": ("points = 1", "question.points: the load scan needs at least 2"),
           'tip = "hinged"': ('tip = "glued"', "boundary.tip: 'glued' is not one of"),
           'a = "12.5 nm"': ('a = "4 um"', "geometry.a: \\(a/L\\)\\^2 = 0.16 is not small")}
    for i, (old, (new, message)) in enumerate(bad.items()):
        assert old in text
        path = tmp_path / f"bad{i}.toml"
        path.write_text(text.replace(old, new), encoding="utf-8")
        with pytest.raises(SceneError, match=message):
            plan(load(path))
    # without a load: the critical load alone, no stability verdict
    path = tmp_path / "unloaded.toml"
    path.write_text(text.replace('P = "1 pN"\n', ""), encoding="utf-8")
    p = plan(load(path))
    assert p.term("end-load").status == "kept" and "P" not in p.scene.parameters
    assert p.warnings == ()


def test_scene_cli_plans_and_runs_the_column(scenes, tmp_path, capsys):
    from symgeom.cli import main

    assert main(["scene", "plan", str(COLUMN), "--json"]) == 0
    planned = json.loads(capsys.readouterr().out)
    assert planned["model"] == MODEL and planned["warnings"] == []
    out = tmp_path / "column"
    assert main(["scene", "run", str(COLUMN), "--out", str(out), "--cache-dir", str(tmp_path / "cache"),
                 "--set", "P=3 pN", "--no-progress"]) == 0
    printed = capsys.readouterr().out
    assert f"scene column: model {MODEL}" in printed and "stable = False" in printed
    summary = json.loads((out / "result.json").read_text(encoding="utf-8"))["summary"]
    assert summary["load"] == 3e-12 and summary["stable"] is False
    assert summary["critical_load"] == pytest.approx(math.pi**2 * 2.2e-23 / 1e-10, rel=1e-13)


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
    assert len(sources) == 6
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


@pytest.mark.slow
def test_installed_plugin_is_listed_reproduced_runs_its_scene_and_generates_into_the_cache(tmp_path):
    src = tmp_path / "src"                       # a copy of the checkout: builds leave nothing in the tree
    shutil.copytree(ROOT, src, ignore=IGNORE)
    venv = tmp_path / "venv"
    run([sys.executable, "-m", "venv", venv], cwd=tmp_path)
    py = venv / ("Scripts/python.exe" if os.name == "nt" else "bin/python")
    site = Path(run([py, "-c", "import sysconfig; print(sysconfig.get_paths()['purelib'])"],
                     cwd=tmp_path).stdout.strip()).resolve()
    ours = {sysconfig.get_paths()["purelib"], sysconfig.get_paths()["platlib"]}
    (site / "_symgeom_test_deps.pth").write_text("".join(f"{p}\n" for p in sorted(ours)), encoding="utf-8")
    # the wheels are built by this environment's setuptools (>= 77, PEP 639 metadata; the venv's own
    # setuptools, if any, may be older), then installed into the venv as a user installs them
    dist = tmp_path / "dist"
    for project in (src, src / "examples" / "euler_buckling"):
        run([sys.executable, "-m", "pip", "wheel", "--no-deps", "--no-build-isolation", "--no-index", "-q", "-w", dist,
              project], cwd=tmp_path)
    (core,), (plugin,) = dist.glob("symgeom-*.whl"), dist.glob("symgeom_euler_buckling-*.whl")
    pip = [py, "-m", "pip", "install", "--no-index", "-q"]
    run(pip + ["--no-deps", core], cwd=tmp_path)
    run(pip + [plugin], cwd=tmp_path)           # its dependencies (symgeom, sympy, numpy, scipy) are installed
    work, cache = tmp_path / "elsewhere", tmp_path / "cache"
    work.mkdir()
    env = {k: v for k, v in os.environ.items() if k not in ("PYTHONPATH", "PYTHONHOME")}
    env.update(SYMGEOM_CACHE=str(cache), XDG_CACHE_HOME=str(tmp_path / "xdg"), HOME=str(tmp_path / "home"),
               MPLBACKEND="Agg")
    symgeom = venv / "bin" / "symgeom"

    where = json.loads(run([py, "-c", f"import json, symgeom, {PACKAGE}; print(json.dumps([symgeom.__file__, "
                                       f"{PACKAGE}.__file__]))"], cwd=work, env=env).stdout)
    assert all(Path(f).resolve().is_relative_to(site) for f in where), where     # installed, not the checkout

    listing = json.loads(run([symgeom, "problems", "list", "--json"], cwd=work, env=env).stdout)
    assert listing["failures"] == []
    (entry,) = [p for p in listing["problems"] if p["id"] == "euler_buckling"]
    assert entry["package"] == PACKAGE and entry["rows"] == ROW_IDS
    assert entry["kernels"] == [{"name": "euler_buckling", "shipped": False}]
    assert entry["models"] == [MODEL]
    assert {"tube", "twirling"} <= {p["id"] for p in listing["problems"]}     # symgeom's own still there

    def tree():
        return {p: p.stat().st_mtime_ns for p in site.rglob("*") if "__pycache__" not in p.parts}

    before = tree()
    res = run([symgeom, "reproduce", "--only", "euler_buckling"], cwd=work, env=env)
    rows = {line.split()[0]: line.split() for line in res.stdout.splitlines() if line.startswith("euler_buckling.")}
    assert sorted(rows) == sorted(ROW_IDS), res.stdout
    assert all("agrees" in cells for cells in rows.values()), res.stdout
    assert "4 results" in res.stdout and "agrees 4" in res.stdout
    assert tree() == before                                                  # nothing written into site-packages
    assert not list(site.rglob("euler_buckling_*.py")) and not list(work.iterdir())
    (kernel,) = cache.glob("euler_buckling_*.py")
    stamp = kernel.stat().st_mtime_ns

    res = run([symgeom, "reproduce", "--only", "euler_buckling", "--json"], cwd=work, env=env)
    results = json.loads(res.stdout)["results"]
    assert [r["id"] for r in results] == ROW_IDS and {r["status"] for r in results} == {"agrees"}
    assert all(r["rel_diff"] < 1e-12 for r in results[:3])
    assert all(r["note"].endswith(f"({kernel.name}, hit)") for r in results)   # the cached kernel, not re-rendered
    assert kernel.stat().st_mtime_ns == stamp

    # the example's scene: planned and run by the installed symgeom, the kernel from the same cache
    column = src / "examples" / "euler_buckling" / "scenes" / "column.toml"
    res = run([symgeom, "scene", "plan", column], cwd=work, env=env)
    assert f"model: {MODEL}" in res.stdout and "P_E" in res.stdout and "WARNING" not in res.stdout, res.stdout
    text = column.read_text(encoding="utf-8")
    A, L, P = 2.2e-23, 1e-5, 1e-12                                             # the column's values, SI
    assert 'A = "2.2e-23 J*m"' in text and 'L = "10 um"' in text and 'P = "1 pN"' in text
    variants = {"hinged-hinged": (column, math.pi**2)}
    for ends, p_c in (("clamped-free", math.pi**2 / 4), ("clamped-clamped", 4 * math.pi**2)):
        base, tip = ends.split("-")
        path = tmp_path / f"column-{ends}.toml"
        path.write_text(text.replace('base = "hinged"', f'base = "{base}"').replace('tip = "hinged"', f'tip = "{tip}"'),
                        encoding="utf-8")
        variants[ends] = (path, p_c)
    for ends, (path, p_c) in variants.items():
        out = tmp_path / "results" / ends
        res = run([symgeom, "scene", "run", path, "--out", out], cwd=work, env=env)
        assert f"model {MODEL}" in res.stdout and res.stderr == "", res.stderr
        record = json.loads((out / "result.json").read_text(encoding="utf-8"))
        summary = record["summary"]
        assert summary["ends"] == ends and record["model"] == MODEL
        assert abs(summary["critical_load"] / (p_c * A / L**2) - 1) < 1e-12, (ends, summary)
        assert summary["stable"] is (P < p_c * A / L**2)
        assert [(c["module"], c["status"], c["derived"]) for c in record["cache"]] == [("euler_buckling", "hit", False)]
        assert {"arrays.npz", "result.json", "scene.toml", "plan.txt"} <= {f.name for f in out.iterdir()}
    assert tree() == before and not list(work.iterdir()) and kernel.stat().st_mtime_ns == stamp
    assert sorted(cache.glob("euler_buckling_*.py")) == [kernel]

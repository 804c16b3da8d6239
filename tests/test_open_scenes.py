"""Scenes are open: a problem registered at run time brings its scene object, model and scene file,
and the scene format, planner, runner, sweep diagram and `symgeom problems list` use them; the kernel
cache refuses installed locations and re-derives a user's kernel when its package's source changes."""

import json
import sys
import textwrap
from importlib.metadata import EntryPoint

import pytest

from symgeom import registry
from symgeom.errors import SceneError
from symgeom.registry import Problem
from symgeom.sceneobject import PlanContext, SceneObject, Term
from symgeom.scenemodel import Model, ModelOutput, json_values, parameter
from symgeom.units import FORCE, Dim

LENGTH = Dim.of(length=1)


def _analyse(c: PlanContext) -> str:
    c.require("spring.stretch")
    k, F = c.p["k_spring"], c.p["load"]
    c.scale("extension", "x", F / k, "m", "F/k (Hooke)")
    c.terms.append(Term("elasticity", "kept", "linear spring", None, False))
    return "spring.stretch"


def _run(plan, ctx):
    k, F = parameter(plan, "k_spring"), parameter(plan, "load")
    return ModelOutput(json_values(extension=F / k, energy=F**2 / (2 * k)))


SPRING = SceneObject("spring", parameters={"k_spring": (FORCE / LENGTH, "+", "stiffness"),
                                           "load": (FORCE, "+", "applied force"),
                                           "rest": (LENGTH, "+", "rest length")},
                     analyse=_analyse, options={"equilibrium": {}}, energy_terms=("elastic",),
                     energy_requires={"elastic": "k_spring"})
MODEL = Model("spring.stretch", ("k_spring", "load"), (), _run, "a Hookean spring under a load",
              plan_requires=("k_spring", "load"), diagram_metric=(("extension", "m"),))


@pytest.fixture
def spring_problem(tmp_path, monkeypatch):
    scene = tmp_path / "hooke.toml"
    scene.write_text(textwrap.dedent('''
        [scene]
        object = "spring"
        question = "equilibrium"
        [energy]
        terms = ["elastic"]
        [parameters]
        k_spring = "2 N/m"
        load = "0.5 N"
    '''))
    module = type(sys)("spring_problem_for_tests")
    module.PROBLEM = Problem(id="spring", title="a Hookean spring", reference="Hooke (1678)",
                             scene_objects=(SPRING,), models=(MODEL,), scenes=(str(scene),))
    monkeypatch.setitem(sys.modules, "spring_problem_for_tests", module)
    extra = EntryPoint("spring", "spring_problem_for_tests:PROBLEM", registry.ENTRY_POINT_GROUP)
    report = registry.reload()                     # the installed ones, fresh
    assert report.ok
    installed = [EntryPoint(p.id, f"{p.package}:PROBLEM", registry.ENTRY_POINT_GROUP) for p in report.problems]
    assert registry.reload(installed + [extra]).ok
    yield scene
    registry.reload()


def test_a_registered_object_is_planned_and_run_by_name(spring_problem, tmp_path):
    from symgeom.scenes.plan import plan
    from symgeom.scenes.run import run_scene
    from symgeom.scenes.scene import builtin_names, load
    assert "hooke" in builtin_names()
    p = plan(load("hooke"))
    assert p.model == "spring.stretch" and p.scale("x").value == pytest.approx(0.25)
    res = run_scene(p, progress=False, cache_dir=str(tmp_path / "cache"))
    assert res.summary["extension"] == pytest.approx(0.25) and res.summary["energy"] == pytest.approx(0.0625)


def test_registered_object_validation(spring_problem):
    from symgeom.scenes.spec import parse
    base = spring_problem.read_text()
    with pytest.raises(SceneError, match="answers equilibrium"):
        parse(base.replace('question = "equilibrium"', 'question = "stability"'))
    with pytest.raises(SceneError, match="parameters.kappa: unknown key .*k_spring, load"):
        parse(base.replace('load = "0.5 N"', 'load = "0.5 N"\nkappa = "1 J"'))
    with pytest.raises(SceneError, match="dimension|unit"):
        parse(base.replace('load = "0.5 N"', 'load = "0.5 m"'))
    with pytest.raises(SceneError, match="'elastic' needs parameter 'k_spring'"):
        parse(base.replace('k_spring = "2 N/m"\n', ''))


def test_problems_list_shows_the_scene_parts(spring_problem, capsys):
    from symgeom.cli import main
    assert main(["problems", "list", "--json"]) == 0
    entry = {p["id"]: p for p in json.loads(capsys.readouterr().out)["problems"]}["spring"]
    assert entry["scene_objects"] == ["spring"] and entry["models"] == ["spring.stretch"]
    assert entry["scenes"] == ["hooke"]


def test_the_tables_follow_a_reload(spring_problem):
    from symgeom.sceneobject import object_table
    from symgeom.scenemodel import model_table
    assert "spring" in object_table() and "spring.stretch" in model_table()
    registry.reload()
    assert "spring" not in object_table() and "spring.stretch" not in model_table()


def test_two_problems_shipping_one_object_name_is_an_error(spring_problem):
    from symgeom.sceneobject import object_table
    twin = type(sys)("spring_twin_for_tests")
    twin.PROBLEM = Problem(id="spring_twin", title="t", reference="r", scene_objects=(SPRING,))
    sys.modules["spring_twin_for_tests"] = twin
    try:
        current = [EntryPoint(p.id, f"{p.package}:PROBLEM", registry.ENTRY_POINT_GROUP) for p in registry.problems()]
        registry.reload(current + [EntryPoint("twin", "spring_twin_for_tests:PROBLEM", registry.ENTRY_POINT_GROUP)])
        with pytest.raises(registry.RegistryError, match="provided by spring and spring_twin"):
            object_table()
    finally:
        del sys.modules["spring_twin_for_tests"]


def test_kernel_cache_refuses_an_installed_location():
    import sysconfig
    from pathlib import Path

    from symgeom.codegen.cache import KernelCache, KernelCacheError
    with pytest.raises(KernelCacheError, match="installed location"):
        KernelCache(Path(sysconfig.get_paths()["purelib"]) / "symgeom_cache_here")


def test_a_users_kernel_is_derived_again_when_its_package_changes(tmp_path, monkeypatch):
    """The fingerprint covers the source of the build function's whole package, not just the function."""
    from symgeom.codegen import cache as C
    pkg = tmp_path / "userpkg_for_tests"
    pkg.mkdir()
    (pkg / "__init__.py").write_text("")
    (pkg / "physics.py").write_text("POWER = 2\n")
    (pkg / "kernel.py").write_text(textwrap.dedent('''
        import sympy as sp
        from symgeom.codegen.spec import FunctionSpec, Input, ModuleSpec, Output
        from . import physics

        def build():
            x = sp.Symbol("x")
            f = FunctionSpec("power", (Input("x", x, "field", "1", "x"),), (Output("y", x**physics.POWER, "1", "y"),),
                             summary="x^p")
            return ModuleSpec("user_power", "x to a power", (f,))
    '''))
    monkeypatch.syspath_prepend(str(tmp_path))
    import importlib
    kernel = importlib.import_module("userpkg_for_tests.kernel")
    first = C._fingerprint(C.Recipe("user_power", (), kernel.build))
    (pkg / "physics.py").write_text("POWER = 3\n")
    assert C._fingerprint(C.Recipe("user_power", (), kernel.build)) != first
    for name in [m for m in sys.modules if m.startswith("userpkg_for_tests")]:
        del sys.modules[name]

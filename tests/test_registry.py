"""The problem registry: symgeom's problems are registered through entry points like anyone's, failures
are reported (never skipped), and the tools read it."""

import json
import types

import pytest

from symgeom import registry
from symgeom.registry import Computed, Problem, RegistryError, Row


class FakeEntryPoint:
    def __init__(self, name, value, obj=None, error=None):
        self.name, self.value, self._obj, self._error = name, value, obj, error

    def load(self):
        if self._error:
            raise self._error
        return self._obj


def _problem(pid, **kw):
    return Problem(id=pid, title=f"{pid} title", reference="test", **kw)


def test_load_reports_every_failure_and_keeps_the_rest():
    good = _problem("good", rows=(Row("good.one", "one", 1.0, lambda ctx: 1.0),))
    report = registry.load([
        FakeEntryPoint("good", "pkg.good:PROBLEM", good),
        FakeEntryPoint("broken", "pkg.broken:PROBLEM", error=ImportError("no module named pkg.broken")),
        FakeEntryPoint("wrong", "pkg.wrong:PROBLEM", obj={"id": "wrong"}),
        FakeEntryPoint("again", "pkg.again:PROBLEM", _problem("good")),
    ])
    assert [p.id for p in report.problems] == ["good"] and report.problems[0].package == "pkg.good"
    assert not report.ok and len(report.failures) == 3
    text = " | ".join(report.failures)
    assert "pkg.broken" in text and "ImportError" in text
    assert "is a dict, not a symgeom.registry.Problem" in text
    assert "already registered by pkg.good:PROBLEM" in text


def test_problem_validation():
    with pytest.raises(RegistryError, match="lower case"):
        _problem("Tube")
    with pytest.raises(RegistryError, match="title"):
        Problem(id="x", title="", reference="r")
    with pytest.raises(RegistryError, match="expected Row"):
        _problem("x", rows=("not a row",)).row_list()
    with pytest.raises(RegistryError, match="expected Kernel"):
        _problem("x", kernels=(lambda: None,)).kernel_list()


def test_builtin_problems_are_registered_in_the_reviews_order():
    ids = [p.id for p in registry.problems()]
    for pid in ("scales", "rft_filament", "filament_relaxation", "twirling", "driven_filament", "filament_flow",
                "tether", "ripple", "flat_membrane", "tube"):
        assert pid in ids
    assert ids.index("scales") < ids.index("twirling") < ids.index("tether") < ids.index("tube")
    assert all(p.package == f"symgeom.problems.{p.id}" for p in registry.problems() if p.package.startswith("symgeom"))


def test_every_scene_model_belongs_to_exactly_one_problem():
    from symgeom.scenes.models import MODELS
    owners = {}
    for p in registry.problems():
        for m in p.model_ids():
            assert m in MODELS, f"problem {p.id} names the unknown scene model {m!r}"
            assert m not in owners, f"scene model {m!r} registered by {owners[m]} and {p.id}"
            owners[m] = p.id
    assert set(owners) == set(MODELS)


def test_every_shipped_kernel_belongs_to_exactly_one_problem():
    from symgeom.codegen.catalog import entries
    shipped = {k.name for _, k in registry.all_kernels(shipped=True)}
    assert shipped == {e.name for e in entries()}


def test_rows_are_unique_and_selected_by_problem_or_prefix():
    from symgeom.reproduce.rows import all_rows, select
    ids = [r.id for r in all_rows()]
    assert len(ids) == len(set(ids))
    assert {r.id for r in select("twirling")} >= {"twirling.omega_c", "dynamics.twirl_growth.w0.95"}
    assert {r.id for r in select("tube.buckling")} == {"tube.buckling_threshold_pbar", "tube.buckling_qa"}
    assert select("no_such_problem") == ()


def test_evaluate_reports_an_error_row_instead_of_raising():
    def fails(ctx):
        raise ZeroDivisionError("boom")
    out = registry.evaluate(Row("x.fails", "q", 1.0, fails, "pkg.x"), {})
    assert out["status"] == "error" and "pkg.x: ZeroDivisionError: boom" in out["note"]
    assert registry.evaluate(Row("x.ok", "q", 2.0, lambda ctx: Computed(2.0 + 1e-12)), {})["status"] == "agrees"


def test_problems_list_cli(capsys):
    from symgeom.cli import main
    assert main(["problems", "list", "--json"]) == 0
    out = json.loads(capsys.readouterr().out)
    by_id = {p["id"]: p for p in out["problems"]}
    assert out["failures"] == []
    assert by_id["tube"]["kernels"] == [{"name": "tube", "shipped": True}]
    assert "tube.pearling" in by_id["tube"]["models"] and "tube.p0" in by_id["tube"]["rows"]
    assert main(["problems", "list"]) == 0
    table = capsys.readouterr().out
    assert table.splitlines()[0].split()[:3] == ["id", "title", "reference"] and "twirling" in table


def test_problems_list_exits_1_naming_a_broken_problem(monkeypatch, capsys):
    from symgeom.cli import main
    broken = FakeEntryPoint("broken", "somewhere.broken:PROBLEM", error=ImportError("nope"))
    from importlib.metadata import EntryPoint
    installed = [EntryPoint(p.id, f"{p.package}:PROBLEM", registry.ENTRY_POINT_GROUP) for p in registry.reload().problems]
    try:
        registry.reload(installed + [broken])
        assert main(["problems", "list"]) == 1
        err = capsys.readouterr().err
        assert "somewhere.broken" in err and "ImportError: nope" in err
    finally:
        registry.reload()


def test_reproduce_only_a_problem_id(capsys):
    from symgeom.reproduce import cli
    assert cli.main(types.SimpleNamespace(json=True, figures=None, only="scales")) == 0
    res = json.loads(capsys.readouterr().out)["results"]
    assert {r["id"] for r in res} == {"timescales.sopc.tau_s", "timescales.sopc.tau_b"}
    assert all(r["status"] == "agrees" for r in res)


def test_bench_runs_a_registered_problems_benchmark(capsys):
    """`symgeom bench` reads the registry: a problem's Benchmark is listed and run like a generic one."""
    from importlib.metadata import EntryPoint

    from symgeom.bench import cli
    from symgeom.registry import Benchmark

    calls = []

    def run(quick):
        calls.append(quick)
        return {"title": "demo", "rows": [{"n": 1, "error": 0.5}], "text": "## demo bench\n\n| n | error |"}

    demo = _problem("demo_bench", benchmarks=(Benchmark("demo_bench", run, "a demo"),))
    installed = [EntryPoint(p.id, f"{p.package}:PROBLEM", registry.ENTRY_POINT_GROUP) for p in registry.reload().problems]
    try:
        registry.reload(installed + [FakeEntryPoint("demo_bench", "tests.demo:PROBLEM", demo)])
        ns = types.SimpleNamespace(names=[], list=True, quick=True, json=False, write=None)
        assert cli.main(ns) == 0
        listing = capsys.readouterr().out
        assert "demo_bench" in listing and "stability" in listing and "geometry" in listing
        ns = types.SimpleNamespace(names=["demo_bench"], list=False, quick=True, json=True, write=None)
        assert cli.main(ns) == 0
        assert json.loads(capsys.readouterr().out)["demo_bench"]["rows"] == [{"n": 1, "error": 0.5}]
        assert calls == [True]
        clash = _problem("clash", benchmarks=(Benchmark("demo_bench", run),))
        registry.reload(installed + [FakeEntryPoint("demo_bench", "tests.demo:PROBLEM", demo),
                                     FakeEntryPoint("clash", "tests.clash:PROBLEM", clash)])
        with pytest.raises(RegistryError, match="owned by two problems"):
            registry.all_benchmarks()
    finally:
        registry.reload()
    with pytest.raises(RegistryError, match="lower case"):
        Benchmark("Bad Name", run)

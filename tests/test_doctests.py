"""The docstring examples of every symgeom module run as doctests (one test per module).

Option flags ELLIPSIS | NORMALIZE_WHITESPACE.  A module that cannot be imported because an
optional dependency (an extra: numba, matplotlib, dask, jupytext) is absent is skipped by the name
of that dependency; any other import error fails.
"""

from __future__ import annotations

import doctest
import importlib
import io
import pkgutil

import pytest

import symgeom

OPTIONAL = {"numba", "matplotlib", "mpl_toolkits", "dask", "distributed", "jupytext", "jupyter", "IPython"}
FLAGS = doctest.ELLIPSIS | doctest.NORMALIZE_WHITESPACE


def _module_names():
    names = ["symgeom"]
    for info in pkgutil.walk_packages(symgeom.__path__, "symgeom."):
        if info.name.endswith("__main__"):
            continue                       # running it would run the CLI
        names.append(info.name)
    return sorted(names)


def _import(name):
    try:
        return importlib.import_module(name), None
    except ModuleNotFoundError as e:
        root = (e.name or "").split(".")[0]
        if root in OPTIONAL:
            return None, f"{name} needs the optional dependency {root}"
        raise


def _tests(mod):
    finder = doctest.DocTestFinder(exclude_empty=True)
    return sorted((t for t in finder.find(mod, mod.__name__) if t.examples), key=lambda t: t.name)


def _collect():
    params = []
    for name in _module_names():
        mod, why = _import(name)
        if mod is None:
            params.append(pytest.param(name, id=name, marks=pytest.mark.skip(reason=why)))
        elif _tests(mod):
            params.append(pytest.param(name, id=name))
    return params


PARAMS = _collect()


def test_doctests_found():
    """The walker sees the whole package: dozens of modules carry examples."""
    assert len(PARAMS) >= 30
    assert "symgeom.geometry.surface" in [p.values[0] for p in PARAMS]


@pytest.mark.parametrize("modname", PARAMS)
def test_module_doctests(modname):
    mod = importlib.import_module(modname)
    runner = doctest.DocTestRunner(optionflags=FLAGS)
    out = io.StringIO()
    for t in _tests(mod):
        runner.run(t, out=out.write)
    res = runner.summarize(verbose=False)
    assert res.attempted > 0
    assert res.failed == 0, f"{res.failed} of {res.attempted} examples failed in {modname}:\n{out.getvalue()}"


def test_runner_reports_a_wrong_example():
    """The harness itself can fail: a deliberately wrong example is counted as a failure."""
    t = doctest.DocTestParser().get_doctest(">>> 1 + 1\n3\n", {}, "wrong", "wrong.py", 0)
    runner = doctest.DocTestRunner(optionflags=FLAGS)
    runner.run(t, out=io.StringIO().write)
    assert runner.summarize(verbose=False).failed == 1

"""Scene sweeps: local processes, resume after an interruption, the dask path (issue 10)."""

from __future__ import annotations

import csv
import json

import pytest

from symgeom.scenes.scene import SceneError, load
from symgeom.scenes.sweep import point_key, run_sweep


@pytest.fixture(scope="module")
def cache_dir(tmp_path_factory):
    return str(tmp_path_factory.mktemp("sweep-cache"))


def _by_params(points):
    return {tuple(sorted(p["parameters"].items())): p for p in points}


def test_point_key_is_stable_and_distinct():
    assert point_key({"a": 1.0, "b": 2.0}) == point_key({"b": 2.0, "a": 1.0})
    assert point_key({"a": 1.0}) != point_key({"a": 1.0 + 1e-15})
    assert "/" not in point_key({"l_SD": 1e-3, "x/y": 2.0})


def test_interrupted_sweep_resumes_without_recomputing(tmp_path, cache_dir):
    sc = load("tube-pearling")                       # 3 x 3 grid: pbar x l_SD
    out = tmp_path / "sweep"
    first = run_sweep(sc, out_dir=str(out), processes=1, max_points=4, cache_dir=cache_dir, progress=False)
    assert (first.computed, first.reused, first.pending) == (4, 0, 5)
    assert len(list((out / "points").glob("*.json"))) == 4
    second = run_sweep(sc, out_dir=str(out), processes=2, cache_dir=cache_dir, progress=False)
    assert (second.computed, second.reused, second.pending, second.failed) == (5, 4, 0, ())
    third = run_sweep(sc, out_dir=str(out), processes=2, cache_dir=cache_dir, progress=False)
    assert (third.computed, third.reused) == (0, 9)
    # finished points were read back, not recomputed: same records
    assert [p["summary"] for p in third.points] == [p["summary"] for p in second.points]
    data = json.loads((out / "sweep.json").read_text())
    assert data["computed"] == 0 and data["reused"] == 9 and len(data["points"]) == 9
    rows = list(csv.DictReader((out / "sweep.csv").open()))
    assert len(rows) == 9 and {"pbar", "l_SD", "status", "fastest_rate"} <= set(rows[0])
    # grid order (first axis slowest) and the physics: pearling rate grows with pbar at fixed l_SD
    assert [float(r["pbar"]) for r in rows] == [1.5] * 3 + [3.0] * 3 + [6.0] * 3
    for j in range(3):
        rates = [float(rows[3 * i + j]["fastest_rate"]) for i in range(3)]
        assert rates[0] < rates[1] < rates[2]
    assert all(p["model"] == "tube.pearling" for p in third.points)


def test_sweep_killed_midway_resumes(tmp_path, cache_dir):
    from symgeom.scenes.plan import plan
    sc = load("tube-pearling")
    fifth = sc.sweep.points()[4]

    def interrupt_at_fifth(scene, keep_all=False):
        if all(scene.parameters[k] == v for k, v in fifth.items()):
            raise KeyboardInterrupt          # Ctrl-C while the fifth point runs
        return plan(scene, keep_all=keep_all)
    with pytest.raises(KeyboardInterrupt):
        run_sweep(sc, out_dir=str(tmp_path), processes=1, cache_dir=cache_dir, progress=False,
                  plan_function=interrupt_at_fifth)
    assert len(list((tmp_path / "points").glob("*.json"))) == 4
    assert not [p for p in (tmp_path / "points").iterdir() if p.name.startswith(".")]   # no partial file
    again = run_sweep(sc, out_dir=str(tmp_path), processes=1, cache_dir=cache_dir, progress=False)
    assert (again.computed, again.reused) == (5, 4)


def test_stability_diagram_written(tmp_path, cache_dir):
    pytest.importorskip("matplotlib")
    out = tmp_path / "s"
    r = run_sweep(load("tube-pearling"), out_dir=str(out), processes=1, cache_dir=cache_dir, progress=False)
    assert str(out / "stability.png") in r.files and (out / "stability.png").stat().st_size > 1000


def test_failed_points_are_reported_and_retried(tmp_path, cache_dir):
    from symgeom.scenes.plan import plan

    def flaky(scene, keep_all=False):
        if scene.parameters["pbar"] == 3.0:
            raise SceneError("parameters.pbar: refused for the test")
        return plan(scene, keep_all=keep_all)
    sc = load("tube-pearling")
    r = run_sweep(sc, out_dir=str(tmp_path), processes=1, cache_dir=cache_dir, progress=False, plan_function=flaky)
    assert r.computed == 6 and len(r.failed) == 3
    assert all("refused for the test" in p["error"] for p in r.points if p["status"] == "failed")
    assert len(list((tmp_path / "points").glob("*.json"))) == 6
    again = run_sweep(sc, out_dir=str(tmp_path), processes=1, cache_dir=cache_dir, progress=False)
    assert (again.computed, again.reused, again.failed) == (3, 6, ())


def test_sweep_errors(tmp_path):
    sc = load("tether")
    with pytest.raises(SceneError, match="no \\[sweep\\]"):
        run_sweep(sc, out_dir=str(tmp_path))
    with pytest.raises(SceneError, match="processes"):
        run_sweep(load("tube-pearling"), out_dir=str(tmp_path), processes=0)


def test_missing_distributed_is_a_clear_error(tmp_path, monkeypatch):
    import sys
    monkeypatch.setitem(sys.modules, "distributed", None)
    with pytest.raises(SceneError, match="distributed"):
        run_sweep(load("tube-pearling"), out_dir=str(tmp_path), scheduler="tcp://127.0.0.1:1", progress=False,
                  cache_dir=str(tmp_path / "cache"))


def test_dask_local_cluster_matches_local_processes(tmp_path, cache_dir):
    distributed = pytest.importorskip("distributed")
    local = run_sweep(load("tube-pearling"), out_dir=str(tmp_path / "local"), processes=1, cache_dir=cache_dir,
                      progress=False)
    with distributed.LocalCluster(n_workers=1, threads_per_worker=2, processes=False, dashboard_address=None) as cl:
        remote = run_sweep(load("tube-pearling"), out_dir=str(tmp_path / "dask"), scheduler=cl.scheduler_address,
                           cache_dir=cache_dir, progress=False)
    assert (remote.computed, remote.reused, remote.failed) == (9, 0, ())
    a, b = _by_params(local.points), _by_params(remote.points)
    assert a.keys() == b.keys()
    for k in a:
        assert a[k]["summary"] == b[k]["summary"]

"""Scene sweeps: local processes, resume after an interruption, the dask path (issue 10)."""

from __future__ import annotations

import csv
import json
import math
import os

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
    sc = load("tube-pearling")                       # 4 x 3 grid: pbar x l_SD
    out = tmp_path / "sweep"
    first = run_sweep(sc, out_dir=str(out), processes=1, max_points=4, cache_dir=cache_dir, progress=False)
    assert (first.computed, first.reused, first.pending) == (4, 0, 8)
    assert len(list((out / "points").glob("*.json"))) == 4
    second = run_sweep(sc, out_dir=str(out), processes=2, cache_dir=cache_dir, progress=False)
    assert (second.computed, second.reused, second.pending, second.failed) == (8, 4, 0, ())
    third = run_sweep(sc, out_dir=str(out), processes=2, cache_dir=cache_dir, progress=False)
    assert (third.computed, third.reused) == (0, 12)
    # finished points were read back, not recomputed: same records
    assert [p["summary"] for p in third.points] == [p["summary"] for p in second.points]
    data = json.loads((out / "sweep.json").read_text())
    assert data["computed"] == 0 and data["reused"] == 12 and len(data["points"]) == 12
    rows = list(csv.DictReader((out / "sweep.csv").open()))
    assert len(rows) == 12 and {"pbar", "l_SD", "status", "fastest_rate"} <= set(rows[0])
    # grid order (first axis slowest) and the physics: stable below pbar = 1, then the pearling rate
    # grows with pbar at fixed l_SD
    assert [float(r["pbar"]) for r in rows] == [0.5] * 3 + [1.5] * 3 + [3.0] * 3 + [6.0] * 3
    for j in range(3):
        rates = [float(rows[3 * i + j]["fastest_rate"]) for i in range(4)]
        assert rates[0] <= 0 < rates[1] < rates[2] < rates[3]
        assert [rows[3 * i + j]["unstable"] for i in range(4)] == ["False", "True", "True", "True"]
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
    assert (again.computed, again.reused) == (8, 4)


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
    assert r.computed == 9 and len(r.failed) == 3
    assert all("refused for the test" in p["error"] for p in r.points if p["status"] == "failed")
    assert len(list((tmp_path / "points").glob("*.json"))) == 9
    again = run_sweep(sc, out_dir=str(tmp_path), processes=1, cache_dir=cache_dir, progress=False)
    assert (again.computed, again.reused, again.failed) == (3, 9, ())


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
    assert (remote.computed, remote.reused, remote.failed) == (12, 0, ())
    a, b = _by_params(local.points), _by_params(remote.points)
    assert a.keys() == b.keys()
    for k in a:
        assert a[k]["summary"] == b[k]["summary"]


def _tether_sweep(**params):
    from symgeom.scenes.scene import Scene, Sweep
    p = {"kappa": 1e-19, "gamma": 1e-5, **params}
    return Scene("demo", "tube", "equilibrium", p, energy=("bend", "tension"),
                 given={"kappa": f"{p['kappa']!r} J", "gamma": f"{p['gamma']!r} N/m"}, sweep=Sweep((("gamma", (1e-5, 4e-5)),)))


def test_resume_recomputes_points_whose_scene_changed(tmp_path):
    first = run_sweep(_tether_sweep(), out_dir=str(tmp_path), processes=1, progress=False)
    assert (first.computed, first.reused) == (2, 0)
    assert (run_sweep(_tether_sweep(), out_dir=str(tmp_path), processes=1, progress=False).reused) == 2
    # another bending modulus: the stored points are stale (same swept values, other physics)
    changed = run_sweep(_tether_sweep(kappa=4e-19), out_dir=str(tmp_path), processes=1, progress=False)
    assert (changed.computed, changed.reused) == (2, 0)
    r = [p["summary"]["radius"] for p in changed.points]
    assert r[0] == pytest.approx(math.sqrt(4e-19 / 2e-5), rel=1e-12)
    # and keep-all is part of the point's identity
    assert run_sweep(_tether_sweep(kappa=4e-19), out_dir=str(tmp_path), processes=1, progress=False,
                     keep_all=True).computed == 2


def _raise_on_second(scene, keep_all=False):
    from symgeom.scenes.plan import plan
    if scene.parameters["gamma"] > 2e-5:
        raise ZeroDivisionError("a bug in one point")
    return plan(scene, keep_all=keep_all)


def test_a_point_raising_any_exception_fails_alone(tmp_path):
    r = run_sweep(_tether_sweep(), out_dir=str(tmp_path), processes=1, progress=False, plan_function=_raise_on_second)
    assert r.computed == 1 and len(r.failed) == 1
    bad = [p for p in r.points if p["status"] == "failed"][0]
    assert bad["error"].startswith("ZeroDivisionError: a bug in one point")


_KILL_SCRIPT = r"""
import os, sys, time
from symgeom.scenes.plan import plan
from symgeom.scenes.scene import Scene, Sweep
from symgeom.scenes.sweep import run_sweep
pids = sys.argv[2]

def slow_plan(scene, keep_all=False):
    open(os.path.join(pids, str(os.getpid())), "w").close()
    if scene.parameters["gamma"] > 1.5e-5:
        time.sleep(60)                    # a long point: still running when the sweep is killed
    return plan(scene, keep_all=keep_all)

p = {"kappa": 1e-19, "gamma": 1e-5}
sc = Scene("demo", "tube", "equilibrium", p, energy=("bend", "tension"),
           given={"kappa": f"{p['kappa']!r} J", "gamma": f"{p['gamma']!r} N/m"}, sweep=Sweep((("gamma", (1e-5, 2e-5, 3e-5, 4e-5)),)))
run_sweep(sc, out_dir=sys.argv[1], processes=2, progress=False, plan_function=slow_plan)
"""


def _alive(pid):
    try:
        os.kill(pid, 0)
    except ProcessLookupError:
        return False
    try:                                  # a zombie is dead
        with open(f"/proc/{pid}/stat") as fh:
            return fh.read().split(")")[-1].split()[0] != "Z"
    except OSError:
        return False


def test_sigterm_stops_the_workers_and_the_sweep_resumes(tmp_path):
    import signal
    import subprocess
    import sys
    import time
    out, pids = tmp_path / "out", tmp_path / "pids"
    pids.mkdir()
    root = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
    env = dict(os.environ, PYTHONPATH=root + os.pathsep + os.environ.get("PYTHONPATH", ""))
    proc = subprocess.Popen([sys.executable, "-c", _KILL_SCRIPT, str(out), str(pids)], env=env,
                            stdout=subprocess.PIPE, stderr=subprocess.PIPE)
    try:
        deadline = time.time() + 60
        while time.time() < deadline and len(list((out / "points").glob("*.json"))) < 1 and proc.poll() is None:
            time.sleep(0.1)
        assert proc.poll() is None, proc.communicate()[1][-2000:]
        assert list((out / "points").glob("*.json")), "no point finished"
        time.sleep(0.3)
        proc.send_signal(signal.SIGTERM)
        proc.wait(timeout=30)
    finally:
        if proc.poll() is None:
            proc.kill()
    workers = [int(p.name) for p in pids.iterdir() if int(p.name) != proc.pid]
    assert workers
    deadline = time.time() + 10
    while time.time() < deadline and any(_alive(w) for w in workers):
        time.sleep(0.1)
    assert not [w for w in workers if _alive(w)], "worker processes survived the SIGTERM of the sweep"
    done = len(list((out / "points").glob("*.json")))
    assert 1 <= done < 4
    # resume with a fast plan: the finished points are reused
    p = {"kappa": 1e-19, "gamma": 1e-5}
    from symgeom.scenes.scene import Scene, Sweep
    sc = Scene("demo", "tube", "equilibrium", p, energy=("bend", "tension"),
               given={"kappa": f"{p['kappa']!r} J", "gamma": f"{p['gamma']!r} N/m"}, sweep=Sweep((("gamma", (1e-5, 2e-5, 3e-5, 4e-5)),)))
    again = run_sweep(sc, out_dir=str(out), processes=1, progress=False)
    assert (again.reused, again.computed) == (done, 4 - done)


def test_diagram_axis_in_lsd_over_a():
    from symgeom.scenes.sweep import _axis_ticks
    pts = [{"summary": {"lsd_over_a": 10.0}}, {"summary": {"lsd_over_a": 1000.0}}]
    label, ticks = _axis_ticks("tube", "l_SD", [1e-5, 1e-3], pts, "tube.pearling")
    assert label.startswith("l_SD/a") and "l_SD (m)" in label and ticks == ["10\n(1e-05)", "1e+03\n(0.001)"]
    assert _axis_ticks("tube", "pbar", [0.5, 3.0], pts, "tube.pearling") == ("pbar", ["0.5", "3"])
    assert _axis_ticks("tube", "kappa", [1e-19], pts[:1]) == ("kappa (J)", ["1e-19"])


_CLUSTER = r"""
import sys, time
from distributed import LocalCluster
c = LocalCluster(n_workers=1, threads_per_worker=1, processes=False, protocol="tcp", dashboard_address=None,
                 scheduler_port=0)
print(c.scheduler_address, flush=True)
sys.stdin.read()                           # until the test closes stdin
c.close()
"""


def test_dask_cluster_started_elsewhere(tmp_path):
    # a cluster started in another process, from a directory where symgeom is not importable:
    # the sweep makes the workers (and the scheduler) import this symgeom, and gets the same answer
    pytest.importorskip("distributed")
    import subprocess
    import sys
    env = {k: v for k, v in os.environ.items() if k != "PYTHONPATH"}
    proc = subprocess.Popen([sys.executable, "-c", _CLUSTER], cwd=str(tmp_path), env=env, stdin=subprocess.PIPE,
                            stdout=subprocess.PIPE, stderr=subprocess.DEVNULL, text=True)
    try:
        address = proc.stdout.readline().strip()
        assert address.startswith("tcp://"), address
        local = run_sweep(_tether_sweep(), out_dir=str(tmp_path / "local"), processes=1, progress=False)
        remote = run_sweep(_tether_sweep(), out_dir=str(tmp_path / "dask"), scheduler=address, progress=False)
        assert (remote.computed, remote.failed) == (2, ())
        assert [p["summary"] for p in remote.points] == [p["summary"] for p in local.points]
    finally:
        proc.stdin.close()
        try:
            proc.wait(timeout=30)
        except subprocess.TimeoutExpired:
            proc.kill()

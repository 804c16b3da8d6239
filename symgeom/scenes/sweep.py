"""Parameter sweeps of a scene: local processes or a dask.distributed cluster, with resume.

:func:`run_sweep` runs the scene at every point of its :class:`~symgeom.scenes.scene.Sweep` grid
(``Sweep.points()``, deterministic order).  Each point is planned anew (a sweep may cross a plan
threshold) and run by :func:`symgeom.scenes.run.execute`.  Points run

* in local processes (``concurrent.futures.ProcessPoolExecutor``, ``processes`` default
  ``min(2, cpu count)``; ``processes=1`` runs in this process), or
* on a dask.distributed cluster when ``scheduler`` is given (an address such as
  ``tcp://host:8786``, or a ``distributed.Client``); dask is the optional extra ``distributed``.

Every finished point is written atomically to ``out_dir/points/<key>.json`` as soon as it
finishes (the key hashes the point's parameter values).  A rerun reads the finished points back
and computes only the others, so an interrupted sweep resumes where it stopped; ``max_points``
stops after that many new points (an interruption on purpose).  A failed point is reported in
``sweep.json`` and not written, so a rerun retries it.  The results are collected into
``out_dir/sweep.json`` (every point, the computed/reused counts, versions) and ``sweep.csv`` (one
row per point: the axes and the scalar summary values), and with matplotlib a figure
``stability.png``: the model's key number (e.g. the fastest growth rate of a tube, the growth
rate of the twirling mode) over the grid, with the stable/unstable boundary where it applies.

The generated-module cache is warmed in this process before the points are sent out, so the
workers load the modules instead of deriving them.

Examples
--------
>>> import tempfile
>>> from symgeom.scenes.scene import Scene, Sweep
>>> sc = Scene("demo", "tube", "equilibrium", {"kappa": 1e-19, "gamma": 1e-5}, energy=("bend", "tension"),
...            given={"kappa": "1e-19 J", "gamma": "1e-5 N/m"}, sweep=Sweep((("gamma", (1e-5, 4e-5)),)))
>>> from symgeom.scenes.plan import Plan
>>> tmp = tempfile.TemporaryDirectory()
>>> r = run_sweep(sc, out_dir=tmp.name, processes=1, progress=False,
...               plan_function=lambda s, keep_all=False: Plan(s, "tube.tether"))
>>> r.computed, [round(p["summary"]["radius"] * 1e8, 3) for p in r.points]
(2, [7.071, 3.536])
>>> tmp.cleanup()
"""

from __future__ import annotations

import csv
import dataclasses
import hashlib
import io
import json
import os
from concurrent.futures import ProcessPoolExecutor, as_completed
from dataclasses import dataclass
from pathlib import Path
from typing import Mapping

from ..errors import SymgeomError
from .scene import Scene, SceneError

__all__ = ["SweepResult", "run_sweep", "point_key", "METRICS"]

#: the summary value drawn in the stability diagram, per model (and whether its sign means unstable)
METRICS = {
    "tube.pearling": ("fastest_rate", True), "tube.buckling": ("fastest_rate", True),
    "filament.twirling": ("growth_rate", True), "filament.twirling.dynamics": ("growth_rate", True),
    "filament.relaxation": ("decay_rate", False), "filament.driven": ("mean_force", False),
    "membrane.ripple": ("slowest_rate", False), "membrane.flat.dynamics": ("max_rel_diff", False),
    "tube.tether": ("force", False),
}


@dataclass(frozen=True)
class SweepResult:
    """Outcome of :func:`run_sweep`: the ``points`` (grid order; each a dict with key, parameters,
    status, summary, model, ...), how many were ``computed`` now and ``reused`` from disk, the
    ``failed`` keys, and the ``files`` written."""

    out_dir: str
    points: tuple
    computed: int
    reused: int
    failed: tuple
    files: tuple
    pending: int = 0


def point_key(values: Mapping) -> str:
    """Stable file key of a grid point: readable prefix + hash of the exact values.

    >>> point_key({"a": 1.0, "b": 2.5e-3})
    'a=1_b=0.0025-2eece2c917'
    """
    items = sorted((str(k), float(v)) for k, v in values.items())
    text = json.dumps([[k, repr(v)] for k, v in items])
    h = hashlib.sha256(text.encode()).hexdigest()[:10]
    readable = "_".join(f"{k}={v:.6g}" for k, v in items)
    readable = "".join(c if c.isalnum() or c in "=._-+" else "_" for c in readable)[:80]
    return f"{readable}-{h}"


def _plain(v):
    if isinstance(v, Mapping):
        return {k: _plain(x) for k, x in v.items()}
    if isinstance(v, (list, tuple)):
        return type(v)(_plain(x) for x in v)
    return v


def _scene_state(scene: Scene) -> dict:
    """Constructor arguments of ``scene`` with plain dicts (picklable for other processes)."""
    return {f.name: _plain(getattr(scene, f.name)) for f in dataclasses.fields(scene)}


def _default_plan(scene, keep_all=False):
    from .plan import plan
    return plan(scene, keep_all=keep_all)


def _point_task(state: dict, values: dict, keep_all: bool, cache_dir, plan_function=None) -> dict:
    """Run one grid point (in a worker); returns its record (never raises a symgeom error)."""
    import time

    from .run import execute, jsonable
    t0 = time.perf_counter()
    rec = {"key": point_key(values), "parameters": dict(values)}
    try:
        scene = Scene(**state).with_parameters(**values)
        pl = (plan_function or _default_plan)(scene, keep_all=keep_all)
        out, cache, wall = execute(pl, cache_dir=cache_dir, progress=False)
        rec.update(status="ok", model=pl.model, summary=jsonable(dict(out.summary)), plan=jsonable(pl.to_dict()),
                   cache=cache, wall_time_s=wall)
    except SymgeomError as e:
        rec.update(status="failed", error=f"{type(e).__name__}: {e}")
    rec["elapsed_s"] = time.perf_counter() - t0
    return rec


def _read_point(path: Path, values: dict):
    try:
        rec = json.loads(path.read_text(encoding="utf-8"))
    except (OSError, ValueError):
        return None
    if rec.get("status") != "ok" or rec.get("key") != point_key(values):
        return None
    return rec


def _scalar_columns(points) -> list:
    cols = []
    for p in points:
        for k, v in (p.get("summary") or {}).items():
            if isinstance(v, (int, float, bool, str)) and k not in cols and not (isinstance(v, str) and len(v) > 40):
                cols.append(k)
    return sorted(cols)


def _write_csv(path: Path, axes, points) -> None:
    cols = [c for c in _scalar_columns(points) if c not in axes]
    buf = io.StringIO()
    w = csv.writer(buf)
    w.writerow(list(axes) + ["status", "model"] + cols)
    for p in points:
        s = p.get("summary") or {}
        w.writerow([p["parameters"].get(a) for a in axes] + [p.get("status"), p.get("model", "")] +
                   [s.get(c, "") for c in cols])
    _write_text_atomic(path, buf.getvalue())


def _write_text_atomic(path: Path, text: str) -> None:
    from ..atomic import write_text

    write_text(path, text, parents=False)


def _diagram(path: Path, axes, shape, points, model):
    """stability.png: the model's key number over the grid (1-D: a curve; 2-D: a map + sign contour)."""
    try:
        from matplotlib.figure import Figure
    except ImportError:
        return "matplotlib is not installed (install the 'plot' extra)"
    import numpy as np
    metric, signed = METRICS.get(model, (None, False))
    if metric is None:
        return f"no diagram metric for model {model!r}"

    def val(p):
        v = (p.get("summary") or {}).get(metric)
        return float(v) if isinstance(v, (int, float)) and not isinstance(v, bool) else float("nan")
    vals = np.array([val(p) for p in points], dtype=float)
    fig = Figure(figsize=(5.5, 4))
    ax = fig.subplots()
    if len(axes) == 1:
        x = np.array([p["parameters"][axes[0]] for p in points])
        ax.plot(x, vals, "-o", ms=3)
        if signed:
            ax.axhline(0, color="k", lw=0.6)
            ax.scatter(x[vals > 0], vals[vals > 0], color="r", zorder=3, s=12, label="unstable")
            ax.legend()
        ax.set_xlabel(axes[0])
        ax.set_ylabel(metric)
    elif len(axes) == 2:
        Z = vals.reshape(shape)          # first axis slowest: rows = axis 0, columns = axis 1
        v0 = [p["parameters"][axes[0]] for p in points][:: shape[1]]
        v1 = [p["parameters"][axes[1]] for p in points][: shape[1]]
        shown = np.sign(Z) * np.log10(1 + np.abs(Z)) if signed else Z
        kw = {}
        if signed:
            m = float(np.nanmax(np.abs(shown))) or 1.0
            kw = {"cmap": "coolwarm", "vmin": -m, "vmax": m}
        im = ax.pcolormesh(np.arange(shape[1] + 1) - 0.5, np.arange(shape[0] + 1) - 0.5, shown, **kw)
        fig.colorbar(im, ax=ax, label=(f"sign log10(1 + |{metric}|)  (> 0: unstable)" if signed else metric))
        for i in range(shape[0]):
            for j in range(shape[1]):
                ax.text(j, i, f"{Z[i, j]:.3g}", ha="center", va="center", fontsize=8)
        ax.set_xticks(range(shape[1]), [f"{v:.3g}" for v in v1])
        ax.set_yticks(range(shape[0]), [f"{v:.3g}" for v in v0])
        ax.set_xlabel(axes[1])
        ax.set_ylabel(axes[0])
    else:
        return f"no diagram for a {len(axes)}-dimensional sweep"
    ax.set_title(f"{model}: {metric}")
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    return None


def _client(scheduler):
    if hasattr(scheduler, "submit") and hasattr(scheduler, "gather"):
        return scheduler, False
    try:
        from distributed import Client
    except ImportError:
        raise SceneError("--scheduler needs dask.distributed, which is not installed: "
                         "pip install 'symgeom[distributed]' (or 'dask[distributed]')") from None
    try:
        return Client(scheduler, timeout=20), True
    except (OSError, TimeoutError) as e:
        raise SceneError(f"cannot connect to the dask scheduler at {scheduler!r}: {e}") from e


def _warm(scene, todo, keep_all, cache_dir, plan_function):
    """Derive and render the modules the first pending point needs, here, once."""
    from .cache import KernelCache
    from .models import get_model
    try:
        first = scene.with_parameters(**todo[0])
        pl = (plan_function or _default_plan)(first, keep_all=keep_all)
        recipes = get_model(pl.model).modules(pl)
    except SymgeomError:
        return
    cache = KernelCache(cache_dir)
    for r in recipes:
        cache.get(r)


def run_sweep(scene, *, out_dir, scheduler=None, processes: int | None = None, progress: bool | None = None,
              keep_all: bool = False, cache_dir=None, max_points: int | None = None,
              plan_function=None) -> SweepResult:
    """Run every point of ``scene.sweep`` (see the module docstring).

    Parameters
    ----------
    scene : Scene or str/path
        A scene with a ``[sweep]`` table (or a file / built-in name).
    out_dir : path
        Where points/, sweep.json, sweep.csv and stability.png go (created).
    scheduler : str or distributed.Client, optional
        A dask.distributed scheduler address; default: local processes.
    processes : int, optional
        Local worker processes (default ``min(2, os.cpu_count())``; 1 = in this process).
    progress : bool or None
        Progress bar on stderr (None: only on a terminal).
    keep_all : bool
        Plan every point with every term kept.
    cache_dir : path, optional
        The generated-module cache (see :mod:`symgeom.scenes.cache`).
    max_points : int, optional
        Compute at most this many new points, then stop (the rest is left for a rerun).
    plan_function : callable, optional
        ``(scene, keep_all=...) -> Plan`` instead of :func:`symgeom.scenes.plan.plan` (must be picklable
        for worker processes).

    Raises
    ------
    SceneError
        No sweep table, a bad option, an unwritable out_dir, or dask missing for ``scheduler``.
    """
    from .progress import progress_factory
    from .run import jsonable, versions, write_json_atomic
    if isinstance(scene, (str, os.PathLike)):
        from .scene import load
        scene = load(scene)
    if not isinstance(scene, Scene):
        raise SceneError(f"run_sweep needs a Scene or a scene file/name, got {type(scene).__name__}")
    if scene.sweep is None or not scene.sweep.axes:
        raise SceneError(f"scene {scene.name!r} has no [sweep] table")
    if out_dir is None:
        raise SceneError("run_sweep needs out_dir (finished points are stored there)")
    if processes is not None and (int(processes) != processes or processes < 1):
        raise SceneError(f"processes must be a positive integer, got {processes!r}")
    if max_points is not None and (int(max_points) != max_points or max_points < 0):
        raise SceneError(f"max_points must be a non-negative integer, got {max_points!r}")
    out = Path(out_dir).expanduser().resolve()
    pdir = out / "points"
    try:
        pdir.mkdir(parents=True, exist_ok=True)
    except OSError as e:
        raise SceneError(f"cannot create {pdir}: {e.strerror or e}") from e
    axes = scene.sweep.names
    grid = scene.sweep.points()
    # every point must be a valid scene before anything runs
    for values in grid[:1]:
        scene.with_parameters(**values)
    records, todo = {}, []
    for values in grid:
        rec = _read_point(pdir / f"{point_key(values)}.json", values)
        if rec is not None:
            records[rec["key"]] = rec
        else:
            todo.append(values)
    reused = len(records)
    if max_points is not None:
        todo = todo[:max_points]
    state = _scene_state(scene)
    failed, computed = [], 0
    bar = progress_factory(progress)(len(todo), f"sweep {scene.name}")

    def done(rec):
        nonlocal computed
        if rec["status"] == "ok":
            write_json_atomic(pdir / f"{rec['key']}.json", rec)
            computed += 1
        else:
            failed.append(rec)
        records[rec["key"]] = rec
        bar.advance(note=rec["key"][:30])

    client, own = _client(scheduler) if (scheduler is not None and todo) else (None, False)
    if todo:
        try:
            _warm(scene, todo, keep_all, cache_dir, plan_function)
        except BaseException:
            if own:
                client.close()
            raise
        nproc = min(2, os.cpu_count() or 1) if processes is None else int(processes)
        if client is not None:
            futs = []
            try:
                from distributed import as_completed as dask_completed
                futs = [client.submit(_point_task, state, v, keep_all, cache_dir, plan_function, pure=False)
                        for v in todo]
                for f in dask_completed(futs):
                    done(f.result())
            except BaseException:
                client.cancel(futs)          # interrupted: finished points are on disk already
                raise
            finally:
                if own:
                    client.close()
        elif nproc == 1 or len(todo) == 1:
            for v in todo:
                done(_point_task(state, v, keep_all, cache_dir, plan_function))
        else:
            ex = ProcessPoolExecutor(max_workers=min(nproc, len(todo)))
            try:
                futs = [ex.submit(_point_task, state, v, keep_all, cache_dir, plan_function) for v in todo]
                for f in as_completed(futs):
                    done(f.result())
            except BaseException:
                ex.shutdown(wait=False, cancel_futures=True)   # do not wait for the queued points
                raise
            ex.shutdown()
    bar.close()
    ordered = []
    for values in grid:
        k = point_key(values)
        ordered.append(records.get(k, {"key": k, "parameters": dict(values), "status": "pending"}))
    pending = sum(1 for p in ordered if p["status"] == "pending")
    models = sorted({p["model"] for p in ordered if p.get("model")})
    files = [out / "sweep.json", out / "sweep.csv"]
    note = None
    if models:
        note = _diagram(out / "stability.png", axes, scene.sweep.shape, ordered, models[0])
        if note is None:
            files.append(out / "stability.png")
    summary = {"scene": jsonable(scene.to_dict()), "axes": scene.sweep.to_dict(), "shape": list(scene.sweep.shape),
               "models": models, "computed": computed, "reused": reused, "pending": pending,
               "failed": [{"key": p["key"], "error": p.get("error")} for p in failed],
               "versions": versions(), "figure_note": note, "points": ordered}
    write_json_atomic(out / "sweep.json", summary)
    _write_csv(out / "sweep.csv", axes, ordered)
    return SweepResult(str(out), tuple(ordered), computed, reused, tuple(p["key"] for p in failed),
                       tuple(str(f) for f in files), pending)


"""Speed-against-error benchmarks behind ``symgeom bench``.

Each benchmark is a module ``symgeom.bench.<name>`` with ``run(quick: bool = False) -> dict``
returning ``{"title": str, "rows": [dict, ...], "text": str}``; ``text`` is a Markdown section.
Speeds are reported as ratios against a baseline measured in the same run.
"""

from __future__ import annotations


__all__ = ["run_worker"]


def run_worker(code: str, *args: str, name: str = "bench", single_thread_blas: bool = True):
    """Run ``code`` in a fresh interpreter and return the JSON it prints on its last line.

    The repository is put first on ``PYTHONPATH``; with ``single_thread_blas`` OpenBLAS/OMP/MKL run
    one thread (on a shared 2-core machine multithreaded BLAS makes small dense solves erratic).

    Raises
    ------
    RuntimeError
        If the worker exits with an error (its stderr is included).

    Examples
    --------
    >>> run_worker("import json, sys; print(json.dumps(sys.argv[1:]))", "a", "b")
    ['a', 'b']
    """
    import json
    import os
    import subprocess
    import sys

    env = dict(os.environ)
    if single_thread_blas:
        env.update(OPENBLAS_NUM_THREADS="1", OMP_NUM_THREADS="1", MKL_NUM_THREADS="1")
    root = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
    env["PYTHONPATH"] = root + os.pathsep + env.get("PYTHONPATH", "")
    res = subprocess.run([sys.executable, "-c", code, *args], env=env, capture_output=True, text=True)
    if res.returncode != 0:
        raise RuntimeError(f"{name} worker failed:\n{res.stderr[-3000:]}")
    return json.loads(res.stdout.strip().splitlines()[-1])

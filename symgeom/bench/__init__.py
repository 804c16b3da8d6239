"""Speed-against-error benchmarks behind ``symgeom bench``.

The generic benchmarks (geometry, membrane proofs, code generation, scene planning) are the
modules ``symgeom.bench.<name>``, each with ``run(quick: bool = False) -> dict`` returning
``{"title": str, "rows": [dict, ...], "text": str}`` (``text`` is a Markdown section); a problem's
own benchmarks (the whirling onset, the filament dynamics, ...) are registered with the problem
(:class:`symgeom.registry.Benchmark`).  Speeds are reported as ratios against a baseline measured
in the same run; :func:`symgeom.benchmarking.run_worker` runs timings in a fresh interpreter.
"""

from __future__ import annotations

__all__: list = []

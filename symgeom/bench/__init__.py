"""Speed-against-error benchmarks behind ``symgeom bench``.

Each benchmark is a module ``symgeom.bench.<name>`` with ``run(quick: bool = False) -> dict``
returning ``{"title": str, "rows": [dict, ...], "text": str}``; ``text`` is a Markdown section.
Speeds are reported as ratios against a baseline measured in the same run.
"""

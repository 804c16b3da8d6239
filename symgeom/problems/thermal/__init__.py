"""Thermal fluctuations (Sec. II A): Brownian filaments and membranes, and kappa from a flicker movie.

* :mod:`~symgeom.problems.thermal.membrane`: the periodic Monge membrane with thermal noise, each
  Fourier mode an exact Ornstein-Uhlenbeck process with the Oseen mobility 1/(4 eta q);
* :mod:`~symgeom.problems.thermal.filament`: the Brownian inextensible RFT filament (rigid
  segments, fluctuation-dissipation with the discretised mobility, the drift of the
  configuration-dependent mobility by random finite differences);
* :mod:`~symgeom.problems.thermal.flicker`: kappa and gamma from a movie of heights
  (``symgeom flicker fit``), with errors from the correlated frames
  (:mod:`~symgeom.problems.thermal.statistics`);
* :mod:`~symgeom.problems.thermal.measure`: the checks against the closed forms, used by the rows
  ``thermal.*``, the scene question ``fluctuations`` (:mod:`~symgeom.problems.thermal.scene`) and
  ``symgeom bench thermal`` (:mod:`~symgeom.problems.thermal.bench`).
"""

from ...registry import Benchmark, Problem


def _rows():
    from .rows import ROWS
    return ROWS


def _models():
    from .scene import MODELS
    return MODELS


def _run_benchmark(quick):
    from .bench import run
    return run(quick=quick)


PROBLEM = Problem(id="thermal", title="thermal fluctuations of filaments and membranes; flicker spectroscopy",
                  reference="Sec. II A (eq. hamp, persistence lengths)", order=15, rows=_rows, models=_models,
                  benchmarks=(Benchmark("thermal", _run_benchmark, "statistical error of kappa (membrane) and l_p "
                                        "(filament) against wall time"),))

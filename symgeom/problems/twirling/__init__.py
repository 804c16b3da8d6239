"""Twirling and whirling of an elastic filament (Sec. III F of the review).

A filament spun at its base by a motor at rate omega_0 twists and, above omega_c, whirls.  The
linear theory (eqs. reqn, LambdaEqn, twisteqn) is derived and solved in
:mod:`symgeom.problems.twirling.linear`; the nonlinear runs use the RFT filament solver
(:mod:`symgeom.problems.rft_filament.solver`, kernel of :mod:`symgeom.problems.rft_filament`).
"""

from ...registry import Benchmark, Problem
from .rows import ROWS


def _scene_models():
    from .scene import MODELS
    return MODELS


def _figures():
    from .figures import FIGURES
    return FIGURES


def _run_onset_benchmark(quick):
    from .bench import run
    return run(quick=quick)


def _audit_checks():
    from .audit import CHECKS
    return CHECKS


PROBLEM = Problem(id="twirling", figures=_figures, title="twirling and whirling of a motor-driven elastic filament",
                  order=40, reference="Sec. III F", rows=ROWS, models=_scene_models,
                  checks=_audit_checks,
                  benchmarks=(Benchmark("stability", _run_onset_benchmark,
                                        "error of the whirling onset against time: ultraspherical, collocation, "
                                        "shooting"),))

"""Closed vesicles: the sphere as a base state, its modes and relaxation, axisymmetric shapes.

The sphere r = R(1 + u) n_hat is linearized in :mod:`symgeom.problems.vesicle.sphere_modes` (energy to
second order with the area and volume multipliers: mode energies and the equipartition spectrum),
the Stokes flow inside and outside in :mod:`symgeom.problems.vesicle.stokes` (Lamb's solution:
relaxation rates), both generated into the kernel ``vesicle``.
"""

from ...registry import Benchmark, Kernel, Problem


def _kernel_spec():
    from .kernels import vesicle_spec
    return vesicle_spec()


def _rows():
    from .rows import ROWS
    return ROWS


def _scene_models():
    from .scene import MODELS
    return MODELS


def _scene_objects():
    from .scene_object import VESICLE
    return (VESICLE,)


def _scenes():
    from pathlib import Path
    return tuple(sorted(str(p) for p in (Path(__file__).parent / "scenes").glob("*.toml")))


def _figures():
    from .figures import FIGURES
    return FIGURES


def _bench(quick):
    from .bench import run
    return run(quick)


PROBLEM = Problem(id="vesicle", title="closed vesicles: sphere modes, relaxation spectrum, axisymmetric shapes",
                  reference="beyond the review (Sec. IV E cites vesicles); Milner & Safran, PRA 36, 4371 (1987); "
                            "Seifert, Berndl & Lipowsky, PRA 44, 1182 (1991)",
                  order=110, rows=_rows, figures=_figures, models=_scene_models,
                  scene_objects=_scene_objects, scenes=_scenes,
                  kernels=(Kernel("vesicle", _kernel_spec, shipped=True),),
                  benchmarks=(Benchmark("vesicle", _bench, "shape branches (200 values of v) against wall time and "
                                        "energy error, solve_bvp baseline; omega_l against N"),))

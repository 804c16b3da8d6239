"""The Kirchhoff rod in resistive force theory: the filament equations of motion (Sec. III A-E).

:func:`symgeom.mechanics.rod_motion.rft_equations` derives the elastic force density, the
velocity, the tension equation and the twist rate of an inextensible rod with the energy
A/2 (Omega_1^2 + Omega_2^2) + C/2 Omega_3^2 (eq. st_rodE); they are generated into the kernel
``filament_rft`` that the RFT filament solver (:mod:`symgeom.problems.rft_filament.solver`) and every
filament problem (twirling, relaxation, driven, in a flow) run on.
"""

from ...registry import Benchmark, Kernel, Problem
from .kernels import filament_spec


def _scene_objects():
    from .scene_object import FILAMENT
    return (FILAMENT,)


def _figures():
    from .figures import FIGURES
    return FIGURES


def _run_dynamics_benchmark(quick):
    from .bench import run
    return run(quick=quick)


PROBLEM = Problem(id="rft_filament", figures=_figures, title="equations of motion of an inextensible Kirchhoff rod in RFT",
                  order=20, reference="Sec. III A-E", scene_objects=_scene_objects,
                  kernels=(Kernel("filament_rft", filament_spec, shipped=True),),
                  benchmarks=(Benchmark("dynamics", _run_dynamics_benchmark,
                                        "error of a filament relaxation against time: SBDF2/3 on the generated "
                                        "kernel vs explicit finite differences"),))

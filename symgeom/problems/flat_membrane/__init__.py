"""A nearly flat, periodic fluid membrane (Monge patch) relaxing in a viscous fluid (Sec. IV D).

The Helfrich force on the Monge patch z = h(x, y) (eqs. fmembrane, fsoap) is generated into the
kernel ``membrane_monge``; the pseudo-spectral solver :mod:`symgeom.problems.flat_membrane.solver` moves the
membrane with the Oseen mobility 1/(4 eta q) per Fourier mode.
"""

from ...registry import Kernel, Problem
from .kernels import monge_spec
from .rows import ROWS


def _scene_models():
    from .scene import MODELS
    return MODELS


def _scene_objects():
    from .scene_object import FLAT_MEMBRANE
    return (FLAT_MEMBRANE,)


PROBLEM = Problem(id="flat_membrane", title="nonlinear relaxation of a periodic, nearly flat membrane",
                  order=90, reference="Sec. IV D", rows=ROWS, models=_scene_models, scene_objects=_scene_objects,
                  kernels=(Kernel("membrane_monge", monge_spec, shipped=True),))

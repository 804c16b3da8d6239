"""Pearling and buckling of a tubular membrane (Sec. IV E of the review).

The perturbed tube, its energy to second order and the thresholds are derived in
:mod:`symgeom.problems.tube.linear`, the axisymmetric Stokes flow inside and outside in
:mod:`symgeom.problems.tube.stokes`; the growth rate (eq. polygrowth) is generated into the kernel
``tube`` whose numerically robust evaluation :mod:`symgeom.problems.tube.evaluation` prepares.
"""

from ...registry import Kernel, Problem
from .kernels import tube_spec
from .rows import ROWS


def _scene_models():
    from .scene import MODELS
    return MODELS


def _scene_objects():
    from .scene_object import TUBE
    return (TUBE,)


def _figures():
    from .figures import FIGURES
    return FIGURES


def _audit_checks():
    from .audit import CHECKS
    return CHECKS


def _identities():
    from .identities import IDENTITIES
    return IDENTITIES


PROBLEM = Problem(identities=_identities, id="tube", figures=_figures, title="pearling and buckling instabilities of a tubular membrane",
                  order=100, reference="Sec. IV E", rows=ROWS, models=_scene_models, scene_objects=_scene_objects,
                  kernels=(Kernel("tube", tube_spec, shipped=True),),
                  checks=_audit_checks)

"""Euler buckling of a compressed elastic filament: a symgeom problem from outside symgeom.

An inextensible elastic rod of bending modulus A and length L, loaded along its axis by a
compressive end force P, stays straight below a critical load and bends above it.  This package
derives the linearized equilibrium A h'''' + P h'' = 0 and the end conditions from symgeom's rod
statics (:mod:`symgeom_euler_buckling.derivation`), generates the characteristic determinants of
six end pairs into a NumPy kernel (:mod:`symgeom_euler_buckling.kernel`) and reproduces the
critical loads P_c L^2/A from it (:mod:`symgeom_euler_buckling.rows`).  It also adds a scene object,
``compressed-rod`` (:mod:`symgeom_euler_buckling.scene_object`), and its scene model
``euler_buckling.critical_load`` (:mod:`symgeom_euler_buckling.scene`): ``symgeom scene run`` on a
scene file of that object computes the critical load of the scene's ends in newtons.

It registers :data:`PROBLEM` under the entry-point group ``symgeom.problems`` (see its
``pyproject.toml``), so that after ``pip install`` it appears in ``symgeom problems list`` and
``symgeom reproduce --only euler_buckling`` prints its rows.  Importing the package only declares
the problem: the derivation runs when a row or the kernel is used.
"""

from symgeom.registry import Kernel, Problem

__all__ = ["PROBLEM"]


def _kernel_spec():
    from .kernel import module_spec
    return module_spec()


def _rows():
    from .rows import ROWS
    return ROWS


def _models():
    from .scene import MODELS
    return MODELS


def _scene_objects():
    from .scene_object import COMPRESSED_ROD
    return (COMPRESSED_ROD,)


PROBLEM = Problem(
    id="euler_buckling",
    title="Euler buckling of a compressed elastic filament (critical end loads)",
    reference="L. Euler (1744); Timoshenko & Gere, Theory of Elastic Stability (1961), ch. 2",
    kernels=(Kernel("euler_buckling", _kernel_spec, shipped=False),),
    rows=_rows,
    models=_models,
    scene_objects=_scene_objects,
)

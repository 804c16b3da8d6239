"""The tube kernel: the dynamical factor Lambda/a and the growth rate (eq. polygrowth), shipped as
``symgeom.generated.tube``."""

from __future__ import annotations

from ...codegen.cache import Recipe

__all__ = ["tube_spec", "tube_recipe"]


def tube_spec():
    """ModuleSpec of the tube's dynamical factor and growth rate.

    Returns
    -------
    symgeom.codegen.spec.ModuleSpec
    """
    from ...codegen.catalog import tube
    return tube()


def tube_recipe() -> Recipe:
    """The tube kernel for the kernel cache.

    Returns
    -------
    symgeom.codegen.cache.Recipe
    """
    return Recipe("tube", (), tube_spec)

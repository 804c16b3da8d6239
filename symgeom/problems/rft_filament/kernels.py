"""The RFT filament kernels: the Kirchhoff rod (shipped, ``filament_rft``) and the bend-only rod.

``filament_spec(twist=True)`` is the code-generation catalogue's spec of
:func:`symgeom.mechanics.rod_motion.rft_equations` for the energy A/2 (Omega_1^2 + Omega_2^2) +
C/2 Omega_3^2 (eq. st_rodE); ``twist=False`` derives the same equations for the bend-only energy
A/2 (Omega_1^2 + Omega_2^2): no C Omega_3 r' x r'' term in the force (eq. F), so the kernel has
neither the twist modulus nor Omega_3 among its inputs (module ``filament_rft_bend``, generated
into the user cache when a scene drops twist).
"""

from __future__ import annotations

from functools import lru_cache

from ...codegen.cache import Recipe

__all__ = ["filament_spec", "filament_recipe"]


@lru_cache(maxsize=None)
def filament_spec(twist: bool = True):
    """ModuleSpec of the RFT filament equations, with (Kirchhoff) or without the twist terms.

    Parameters
    ----------
    twist : bool

    Returns
    -------
    symgeom.codegen.spec.ModuleSpec
    """
    from ...codegen.catalog import filament_rft
    if twist:
        return filament_rft()
    import sympy as sp

    from ...mechanics.rod import OMEGA, RodEnergy
    A = sp.Symbol("A", positive=True)
    energy = RodEnergy(A / 2 * (OMEGA[0] ** 2 + OMEGA[1] ** 2), (A,), "bend-only")
    return filament_rft(energy, "filament_rft_bend", "Resistive-force-theory equations of a bend-only filament "
                        "(twist dropped by the scene plan).")


def filament_recipe(twist: bool = True) -> Recipe:
    """The RFT filament kernel for the kernel cache, with (Kirchhoff) or without the twist terms.

    Parameters
    ----------
    twist : bool

    Returns
    -------
    symgeom.codegen.cache.Recipe
    """
    return Recipe("filament_rft", (("twist", bool(twist)),), filament_spec)

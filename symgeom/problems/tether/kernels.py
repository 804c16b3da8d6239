"""The tether's kernel: the Helfrich force on a surface of revolution rho(z), shipped as
``symgeom.generated.membrane_axisymmetric`` (the azimuth eliminated exactly, sin^2 phi = 1 - cos^2 phi;
the builder raises if phi survives)."""

from __future__ import annotations

from functools import lru_cache

import sympy as sp

from ...codegen.spec import ModuleSpec
from ..flat_membrane.kernels import azimuth_free, membrane_module

__all__ = ["membrane_axisymmetric"]


@lru_cache(maxsize=None)
def membrane_axisymmetric() -> ModuleSpec:
    """``generated/membrane_axisymmetric.py``: the surface of revolution r = (rho(z) cos phi, rho(z) sin phi, z)."""
    from ...geometry import charts
    S = charts.revolution()
    phi = S.coords[0]

    def reduce(e):
        if isinstance(e, sp.MatrixBase):
            return e.applyfunc(reduce)
        return azimuth_free(e, phi)
    return membrane_module("membrane_axisymmetric", S, reduce,
                            chart_text="a surface of revolution r = (rho(z) cos phi, rho(z) sin phi, z)",
                            sqrt_g_units="length", jet_units=1)

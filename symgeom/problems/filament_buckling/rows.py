"""Reproduce rows of the compressed filament: Euler's critical loads and a growth rate, from the derived
operator, against the closed forms (Euler 1744; the clamped-hinged load k^2 with tan k = k)."""

from __future__ import annotations

import math

from ...registry import Computed, Row

__all__ = ["ROWS"]


def _load(ends, mode=1):
    def compute(ctx):
        from .solve import COEFFICIENTS, critical_loads
        return Computed(float(critical_loads(ends, COEFFICIENTS, mode)[mode - 1]),
                        f"eigenvalue {mode} of f'''' = -pbar f'' (the marginal load of the derived operator), "
                        f"ultraspherical n = {COEFFICIENTS}")
    return compute


def _growth(ctx):
    from .solve import growth_rates
    return Computed(float(growth_rates(30.0, ("hinged", "hinged"))[0]),
                    "largest sigma zeta_perp L^4/A at P L^2/A = 30, hinged-hinged: pbar pi^2 - pi^4 for mode 1")


_PROVIDER = "symgeom.problems.filament_buckling"
ROWS = (
    Row("filament_buckling.critical_load.hinged_hinged", "P_c L^2/A, hinged-hinged (Euler: pi^2)", math.pi**2,
        _load(("hinged", "hinged")), _PROVIDER, rtol=1e-10),
    Row("filament_buckling.critical_load.clamped_clamped", "P_c L^2/A, clamped-clamped (4 pi^2)", 4 * math.pi**2,
        _load(("clamped", "clamped")), _PROVIDER, rtol=1e-10),
    Row("filament_buckling.critical_load.clamped_hinged", "P_c L^2/A, clamped-hinged (k^2, tan k = k: 20.19)", 20.19,
        _load(("clamped", "hinged")), _PROVIDER, decimals=2),
    Row("filament_buckling.second_load.clamped_clamped", "P_2 L^2/A, clamped-clamped (k^2, tan(k/2) = k/2: 80.76)",
        80.76, _load(("clamped", "clamped"), 2), _PROVIDER, decimals=2),
    Row("filament_buckling.growth.hinged_hinged.p30", "sigma zeta_perp L^4/A at P L^2/A = 30, hinged-hinged",
        30 * math.pi**2 - math.pi**4, _growth, _PROVIDER, rtol=1e-9),
)

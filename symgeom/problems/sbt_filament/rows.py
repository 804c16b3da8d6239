"""Reproduce rows of slender-body theory: rigid prolate spheroids against Chwang & Wu (1975).

``sbt.spheroid.{axial,transverse}.ar{10,100,1000}`` = F/(mu U a) and
``sbt.spheroid.rotation.ar{10,100,1000}`` = T/(mu Omega a b^2) by slender-body theory
(:func:`symgeom.problems.sbt_filament.spheroid.sbt_resistance`, n = 16), status ``new``; the note
gives the exact value and the relative difference.
"""

from __future__ import annotations

from ...registry import Computed, Row

__all__ = ["ROWS"]

_ORDER = {"axial": "eps^2", "transverse": "eps^2/ln(1/eps)", "rotation": "eps^2 ln(1/eps)"}


def _spheroid(motion, aspect_ratio):
    def compute(ctx):
        from .spheroid import exact_resistance, sbt_resistance
        value = sbt_resistance(motion, aspect_ratio, n=16)
        spread = max(abs(sbt_resistance(motion, aspect_ratio, n=m) / value - 1) for m in (8, 32))
        exact = exact_resistance(motion, aspect_ratio)
        return Computed(value, f"SBT (spheroidal profile, n = 16; n = 8 and 32 differ by {spread:.0e}: the uniform "
                               f"force density is exact on any grid); Chwang & Wu "
                               f"exact {exact:.10g}: relative difference {abs(value - exact) / exact:.2e} "
                               f"(SBT's asymptotic error ~ {_ORDER[motion]}, eps = b/a = {1 / aspect_ratio:g})")
    return compute


def _whirling_onset(ctx):
    from .whirling import RFT_OMEGA_C, onset
    o = onset(n=32)
    o24 = onset(n=24)
    rft = onset(n=32, nonlocal_part=False)
    return Computed(o.omega_c, f"clamped base, free tip, a/L = 0.01 (spheroidal profile), zeta_r = 1, SBT's local "
                               f"zeta_perp = 1 (units A/(zeta_r L^2)); collocation n = 32 (n = 24: {o24.omega_c:.9f}); "
                               f"whirl rate chi = {o.chi:.4f} A/(zeta_perp L^4); without the nonlocal part "
                               f"{rft.omega_c:.6f} (RFT's {RFT_OMEGA_C}; chi {rft.chi:.4f}): nonlocal hydrodynamics "
                               f"lowers the onset by {100 * (1 - o.omega_c / rft.omega_c):.2f} %. The whirling amplitude "
                               f"rows sbt.whirling.amplitude.* are not computed here (one converged run takes minutes: "
                               f"`symgeom bench sbt_whirling`)")


ROWS = tuple(
    Row(f"sbt.spheroid.{motion}.ar{ar}", ("T/(mu Omega a b^2)" if motion == "rotation" else "F/(mu U a)")
        + f", prolate spheroid a/b = {ar}, {'rotating about' if motion == 'rotation' else 'moving ' + ('along' if motion == 'axial' else 'across')} its axis",
        None, _spheroid(motion, ar), "symgeom.problems.sbt_filament.spheroid")
    for motion in ("axial", "transverse", "rotation") for ar in (10, 100, 1000)) + (
    Row("sbt.whirling.omega_c", "omega_c zeta_r L^2/A, whirling onset with slender-body hydrodynamics (a/L = 0.01)",
        None, _whirling_onset, "symgeom.problems.sbt_filament.whirling"),)

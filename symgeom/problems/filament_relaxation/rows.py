"""Reproduce rows of the relaxing filament: the nonlinear solver's decay rate of the lowest bending
mode against the linear beam rate beta^4 A/(zeta_perp L^4)."""

from __future__ import annotations

import numpy as np

from ...registry import Computed, Row

__all__ = ["ROWS", "filament_decay"]


def filament_decay(kind: str, steps: int = 100, order: int = 3) -> tuple[float, float]:
    """(measured, linear) decay rate of the lowest bending mode, units A/(zeta_perp L^4).

    Parameters
    ----------
    kind : {"free-free", "clamped-free"}
        The end pair.
    steps : int
        Time steps over one linear decay time.
    order : int
        SBDF order.

    Returns
    -------
    tuple of float
    """
    from ...problems.rft_filament.solver import End, Filament, FilamentParams, beam_mode, straight_state
    p = FilamentParams(A=1.0, C=1.0, zeta_perp=1.0, zeta_par=0.5, zeta_r=1.0, L=1.0, n=24)
    rod = Filament(p, base=End("clamped" if kind == "clamped-free" else "free"), tip=End("free"))
    phi, beta = beam_mode(kind, rod.s, p.L)
    r0 = straight_state(p)
    r0[0] = 1e-6 * phi
    T = 1.0 / beta**4
    res = rod.solve(r0, None, T, T / steps, save_every=steps, order=order)
    w = rod.weights
    measured = -np.log((w @ (res.r[-1, 0] * phi)) / (w @ (res.r[0, 0] * phi))) / T
    return float(measured), float(beta**4)


def _decay(kind):
    def compute(ctx):
        m, lin = filament_decay(kind)
        return Computed(m, f"nonlinear SBDF3 run, n = 24, 100 steps; linear theory beta^4 = {lin:.10g} "
                           f"(rel. diff {abs(m / lin - 1):.1e})")
    return compute


ROWS = (
    Row("dynamics.free_free_decay", "free-free lowest-mode decay rate, units A/(zeta_perp L^4)", None,
        _decay("free-free"), "symgeom.problems.rft_filament.solver"),
    Row("dynamics.clamped_free_decay", "clamped-free lowest-mode decay rate, units A/(zeta_perp L^4)", None,
        _decay("clamped-free"), "symgeom.problems.rft_filament.solver"),
)

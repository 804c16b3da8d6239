"""Reproduce rows of the time scales: tau_s and tau_b of an SOPC vesicle (Sec. II C)."""

from __future__ import annotations

from ...registry import Computed, Row

__all__ = ["ROWS"]


def _timescale(which):
    def compute(ctx):
        from ...mechanics.scales import sopc_timescales
        return Computed(sopc_timescales()[which], "SOPC, L = 10 um, eta = 1e-3 Pa s")
    return compute


ROWS = (
    Row("timescales.sopc.tau_s", "tau_s (s), SOPC vesicle", 1e-7, _timescale("tau_s"), "symgeom.mechanics.scales",
        log_decade=True),
    Row("timescales.sopc.tau_b", "tau_b (s), SOPC vesicle", 100.0, _timescale("tau_b"), "symgeom.mechanics.scales",
        log_decade=True),
)

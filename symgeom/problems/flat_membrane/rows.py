"""Reproduce rows of the flat membrane: the nonlinear solver's ripple relaxation rate."""

from __future__ import annotations

import numpy as np

from ...registry import Computed, Row

__all__ = ["ROWS", "membrane_mode_rate"]


def membrane_mode_rate() -> float:
    """Measured relaxation rate of a small Fourier mode (2, 1) in units kappa q^3/eta, gamma = 0.

    Returns
    -------
    float
        -1/4 in the linear theory (eq. ripple rate).
    """
    from ...problems.flat_membrane.solver import MongeMembrane, MongeParams
    m = MongeMembrane(MongeParams(kappa=1.0, eta=1.0, gamma=0.0, nx=16, ny=16))
    measured, _ = m.mode_rate(2, 1, amplitude=1e-7)
    q = np.hypot(2.0, 1.0)
    return float(measured / q**3)


def _membrane(ctx):
    return Computed(membrane_mode_rate(), "periodic Monge solver, generated kernel, mode (2, 1), amplitude 1e-7")


ROWS = (
    Row("dynamics.membrane_mode_rate", "measured hdot/h in units of kappa q^3/eta (nonlinear solver)", -0.25,
        _membrane, "symgeom.problems.flat_membrane.solver", rtol=1e-6),
)

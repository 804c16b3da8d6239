"""The reproduce rows: critical loads found as roots of the generated determinants, against closed forms.

Each row evaluates the generated kernel (:func:`~symgeom_euler_buckling.kernel.generated_kernel`, from
symgeom's kernel cache: derived and rendered on first use, found by its recipe later; shared by the
rows of one run through ``ctx``),
scans D(p) for its first sign change above p = 0 and refines it with Brent's method.  The values
it is compared with are the classical ones (Euler 1744; Timoshenko & Gere, *Theory of Elastic
Stability*, 2nd ed. 1961, ch. 2), written down here, not computed by symgeom: P_c L^2/A = pi^2
(hinged-hinged), pi^2/4 (clamped-free), 4 pi^2 (clamped-clamped) and 20.19 (clamped-hinged, the
root of tan k = k squared, as tabulated to four figures).

Examples
--------
>>> import math, tempfile
>>> from symgeom_euler_buckling.kernel import generated_kernel
>>> with tempfile.TemporaryDirectory() as tmp:
...     module = generated_kernel(tmp).module
...     p_c = critical_load(module.determinant_hinged_hinged)
>>> abs(p_c / math.pi**2 - 1) < 1e-13
True
"""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np

from symgeom.registry import Computed, Row

from .derivation import END_PAIRS
from .kernel import function_name, generated_kernel

__all__ = ["STATED", "critical_load", "ROWS"]

#: (left, right) -> (stated P_c L^2/A, how it is compared: rtol or decimals, where it is stated)
STATED = {
    ("hinged", "hinged"): (math.pi**2, {"rtol": 1e-12}, "pi^2 (Euler)"),
    ("clamped", "free"): (math.pi**2 / 4, {"rtol": 1e-12}, "pi^2/4 (Euler)"),
    ("clamped", "clamped"): (4 * math.pi**2, {"rtol": 1e-12}, "4 pi^2"),
    ("clamped", "hinged"): (20.19, {"decimals": 2}, "20.19 (Timoshenko & Gere, ch. 2)"),
}


def critical_load(determinant, p_max: float = 100.0, step: float = 0.01) -> float:
    """The lowest root of a characteristic determinant D(p) in (0, p_max].

    Parameters
    ----------
    determinant : callable
        A generated function ``determinant(p=...)`` (broadcasts over arrays).
    p_max : float
        Upper end of the scan.
    step : float
        Spacing of the scan for the first sign change (two roots closer than ``step`` would be
        missed; the roots of these determinants are several units apart).

    Returns
    -------
    float
        The root, refined by :func:`scipy.optimize.brentq` to the floating-point resolution.

    Raises
    ------
    ValueError
        If D(p) changes sign nowhere in [step, p_max].
    """
    from scipy.optimize import brentq

    grid = np.arange(1, int(round(p_max / step)) + 1) * step
    values = np.asarray(determinant(p=grid), dtype=float)
    change = np.flatnonzero(np.sign(values[:-1]) * np.sign(values[1:]) <= 0)
    if change.size == 0:
        raise ValueError(f"the determinant has no sign change in [{step}, {p_max}]")
    i = int(change[0])
    return brentq(lambda x: float(determinant(p=x)), grid[i], grid[i + 1], xtol=1e-15, rtol=4 * np.finfo(float).eps,
                  maxiter=200)


def _compute(left: str, right: str):
    def compute(ctx):
        kernel = ctx.get("euler_buckling.kernel")
        if kernel is None:
            kernel = ctx["euler_buckling.kernel"] = generated_kernel()
        name = function_name(left, right)
        value = critical_load(getattr(kernel.module, name))
        return Computed(value, f"lowest root of the generated {name}(p) ({Path(kernel.path).name}, {kernel.status})")
    return compute


ROWS = tuple(
    Row(f"euler_buckling.{left}_{right}", f"critical load P_c L^2/A, {left}-{right} ends, stated {STATED[left, right][2]}",
        STATED[left, right][0], _compute(left, right), "symgeom_euler_buckling.rows", **STATED[left, right][1])
    for left, right in END_PAIRS)

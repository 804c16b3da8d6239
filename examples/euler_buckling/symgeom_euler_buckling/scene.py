"""The scene model ``euler_buckling.critical_load``: the critical end load of a compressed rod.

The model runs a ``compressed-rod`` stability scene (:mod:`symgeom_euler_buckling.scene_object`).
Its runner (:func:`run_critical_load`) takes the generated kernel from the scene run's kernel cache
(:func:`symgeom_euler_buckling.kernel.kernel_from`), finds the lowest root p_c of the characteristic
determinant of the scene's (base, tip) pair (:func:`symgeom_euler_buckling.rows.critical_load`: a scan
for the first sign change, then Brent's method) and returns, in SI:

* ``critical_load`` P_c = p_c A/L^2 (N), with ``critical_load_dimensionless`` p_c, the Euler load
  ``euler_load`` pi^2 A/L^2 (N), ``critical_over_euler`` and the ``effective_length_factor``
  K = sqrt(P_E/P_c) (P_c = pi^2 A/(K L)^2);
* the textbook value of the pair (``reference_dimensionless``: pi^2, pi^2/4, 4 pi^2, or k^2 with
  tan k = k for clamped-hinged, :func:`reference_load`) and ``rel_diff``;
* with a load P: ``load`` (N), ``load_over_critical`` and ``stable`` (P < P_c);
* arrays: the scan ``load`` (N), ``load_over_euler``, ``determinant`` D(P L^2/A) and ``stable``.

The pairs it runs are the kernel's (:data:`symgeom_euler_buckling.kernel.KERNEL_PAIRS`); a free end
opposite a free or hinged end is refused (the rod moves or turns rigidly and is unstable under any
compressive dead load: no Euler load).

Examples
--------
>>> round(reference_load("clamped", "hinged")[0], 6), reference_load("free", "clamped")
(20.190729, (2.4674011002723395, 'pi^2/4'))
"""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np

from symgeom.errors import SceneError
from symgeom.scenemodel import Model, ModelOutput, boundary_value, json_values, number_option, option, parameter

from .kernel import KERNEL_PAIRS, function_name
from .scene_object import MODEL, euler_load

__all__ = ["MODELS", "run_critical_load", "reference_load", "load_scan", "BOUNDARY_NOTE"]

BOUNDARY_NOTE = ("with a free end opposite a free or hinged end the rod moves or turns rigidly, and under a "
                 "compressive dead load it is unstable at every P > 0 (the characteristic determinant vanishes at "
                 "P = 0): there is no Euler load")


def reference_load(base: str, tip: str) -> tuple:
    """The textbook critical load P_c L^2/A of an end pair and how it is written.

    pi^2 (hinged-hinged), pi^2/4 (clamped-free), 4 pi^2 (clamped-clamped), k^2 with tan k = k
    (clamped-hinged; k found by Brent's method in (pi, 3 pi/2)); a pair and its mirror image have
    the same load.
    """
    pair = tuple(sorted((base, tip)))
    if pair == ("hinged", "hinged"):
        return math.pi**2, "pi^2"
    if pair == ("clamped", "free"):
        return math.pi**2 / 4, "pi^2/4"
    if pair == ("clamped", "clamped"):
        return 4 * math.pi**2, "4 pi^2"
    if pair == ("clamped", "hinged"):
        from scipy.optimize import brentq
        k = brentq(lambda k: math.sin(k) - k * math.cos(k), math.pi, 1.5 * math.pi, xtol=1e-15)
        return k * k, "k^2, tan k = k"
    raise SceneError(f"boundary: no Euler load for {base}-{tip} ends ({BOUNDARY_NOTE})")


def load_scan(plan) -> np.ndarray:
    """The scanned loads over the Euler load: ``question.load_range`` = [min, max] of P/P_E (default
    [0.01, max(5, 1.25 P/P_E)]) at ``question.points`` values (default 400)."""
    n = number_option(plan, "points", 400, int)
    if n < 2:
        raise SceneError(f"question.points: the load scan needs at least 2 points, got {n}")
    given = option(plan, "load_range")
    if given is None:
        hi = 5.0
        if "P" in plan.scene.parameters:
            hi = max(hi, 1.25 * parameter(plan, "P") / euler_load(parameter(plan, "A"), parameter(plan, "L")))
        return np.linspace(0.01, hi, n)
    try:
        lo, hi = (float(v) for v in given)
    except (TypeError, ValueError):
        raise SceneError(f"question.load_range: [min, max] of P/P_E expected, got {given!r}") from None
    if not 0 < lo < hi:
        raise SceneError(f"question.load_range: need 0 < min < max, got {given!r}")
    return np.linspace(lo, hi, n)


def _check(plan):
    load_scan(plan)
    reference_load(boundary_value(plan, "base", "clamped"), boundary_value(plan, "tip", "free"))
    return ()


def run_critical_load(plan, ctx) -> ModelOutput:
    """The critical load of the scene's end pair from the generated kernel (see the module docstring)."""
    from .kernel import kernel_from
    from .rows import critical_load

    L, A = parameter(plan, "L"), parameter(plan, "A")
    base, tip = boundary_value(plan, "base", "clamped"), boundary_value(plan, "tip", "free")
    ref, ref_text = reference_load(base, tip)
    scan = load_scan(plan)
    kernel = kernel_from(ctx.cache)
    name = function_name(base, tip)
    determinant = getattr(kernel.module, name)
    P_E = euler_load(A, L)
    p_c = critical_load(determinant, p_max=max(100.0, 1.01 * math.pi**2 * float(scan[-1])))
    P_c = p_c * A / L**2
    loads = scan * P_E
    det = np.asarray(determinant(p=loads * L**2 / A), dtype=float)
    summary = dict(ends=f"{base}-{tip}", base=base, tip=tip, critical_load=P_c, critical_load_dimensionless=p_c,
                   euler_load=P_E, critical_over_euler=P_c / P_E, effective_length_factor=math.sqrt(P_E / P_c),
                   reference_dimensionless=ref, reference=ref_text, rel_diff=abs(p_c / ref - 1))
    if "P" in plan.scene.parameters:
        P = parameter(plan, "P")
        summary.update(load=P, load_over_critical=P / P_c, stable=bool(P < P_c))
    summary.update(determinant=name, kernel=Path(kernel.path).name, points=int(scan.size))
    arrays = {"load": loads, "load_over_euler": scan, "determinant": det, "stable": loads < P_c}

    def figure(plt):
        fig, ax = plt.subplots(figsize=(5, 3.5))
        ax.plot(scan, det)
        ax.axhline(0, color="k", lw=0.5)
        ax.axvline(P_c / P_E, color="C3", lw=0.8, ls="--", label=f"P_c = {P_c / P_E:.4g} P_E")
        if "load" in summary:
            ax.axvline(summary["load"] / P_E, color="C2", lw=0.8, label="P")
        ax.set_xlabel("P / P_E  (P_E = pi^2 A/L^2)")
        ax.set_ylabel(f"D(P L^2/A), {base}-{tip}")
        ax.legend()
        fig.tight_layout()
        return "determinant", fig

    return ModelOutput(json_values(**summary), arrays, (figure,))


def _recipes(plan):
    from .kernel import recipe
    return (recipe(),)


MODELS = (
    Model(MODEL, ("L", "A"), ("P",), run_critical_load,
          "critical end load of a compressed rod from the generated characteristic determinants (Euler buckling)",
          _recipes, options=("points", "load_range"), boundaries=KERNEL_PAIRS, boundary_note=BOUNDARY_NOTE,
          check=_check, plan_requires=("L", "A")),
)

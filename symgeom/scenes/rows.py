"""Reproduced results computed end to end through scenes (load -> plan -> run), for ``symgeom reproduce``.

Each row loads a built-in scene, plans it with :func:`symgeom.scenes.plan.plan` and runs it with
:func:`symgeom.scenes.run.run_scene` (no output directory; these models need no generated module,
so nothing is written), then compares a dimensionless number with the review's statement:

* ``scenes.tether.force_ratio``: the tether force over 2 pi gamma R, "twice what it would be for a
  cylinder with no bending stiffness" (Sec. IV B);
* ``scenes.ripple.rate``: the ripple rate of the SOPC scene with the tension set to zero, in units of
  kappa q^3/eta: hdot = -kappa q^3 h/(4 eta) (Sec. IV D).

>>> [r.id for r in ROWS]
['scenes.tether.force_ratio', 'scenes.ripple.rate']
"""

from __future__ import annotations

import math

from ..registry import Computed, Row

__all__ = ["ROWS"]


def _run(name, **texts):
    from .plan import plan
    from .run import run_scene
    from .scene import load
    from .spec import set_values

    scene = load(name)
    if texts:
        scene = set_values(scene, texts)
    p = plan(scene)
    return p, run_scene(p, progress=False)


def _tether(ctx):
    p, res = _run("tether")
    s = p.scene.parameters
    R = res.summary["radius"]
    ratio = res.summary["force"] / (2 * math.pi * s["gamma"] * R)
    return Computed(ratio, f"built-in tether scene, model {p.model}: R = {R:.4g} m = sqrt(kappa/(2 gamma)), "
                           f"F = {res.summary['force']:.4g} N; the review's eq. Ftether prints 4 pi gamma (no R)")


def _ripple(ctx):
    p, res = _run("ripple", gamma="0 N/m")
    s = p.scene.parameters
    q = res.summary["q"][0]
    rate = res.summary["rates"][0]
    return Computed(rate / (s["kappa"] * q**3 / s["eta"]),
                    f"built-in ripple scene with --set gamma=0 (plan drops the tension), model {p.model}, "
                    f"q = {q:.4g} 1/m")


ROWS = (
    Row("scenes.tether.force_ratio", "tether force / (2 pi gamma R) through the tether scene (plan + run)", 2.0,
        _tether, "symgeom.scenes", rtol=1e-12),
    Row("scenes.ripple.rate", "ripple hdot/h in units of kappa q^3/eta through the ripple scene (gamma = 0)", -0.25,
        _ripple, "symgeom.scenes", rtol=1e-12),
)

"""The scale analysis of Sec. II and the keep/drop rules behind :func:`symgeom.scenes.plan.plan`.

Each scene object does its own analysis (:attr:`symgeom.sceneobject.SceneObject.analyse`, in
``symgeom/problems/<id>/scene_object.py``: the filament, the tube, the flat membrane, and any object
a user's problem registers) on a :class:`symgeom.sceneobject.PlanContext` with the thresholds of
:mod:`symgeom.sceneobject`; :func:`analyse` dispatches to it.  The rules of symgeom's own objects:

Every decision compares a dimensionless ratio with a threshold, and says so in the term's reason:

* **drop** a term whose ratio to the dominant physics is below ``DROP`` (0.1); a dropped term (or a
  constraint) is *flagged* when its ratio is within a factor ``FLAG`` (10) of the threshold, i.e.
  in [0.01, 0.1): the decision is fragile and the user should check it;
* **stretching** becomes the inextensibility (filament) or incompressibility (membrane) constraint when
  tau_s/tau_b < DROP: filament tau_s/tau_b ~ (a/L)^2 (Sec. II B), membrane tau_s/tau_b = kappa/(k L^2)
  (Sec. II C: eta L/k over eta L^3/kappa);
* **twist** is kept when a motor imposes it (omega0 > 0, Sec. III F); otherwise it is dropped for the
  relaxation or driving of an untwisted rod: twist decouples from the shape at linear order
  (Sec. III F, "perturbations in shape and twist may be studied independently"), the coupling being
  second order, ratio (amplitude/L)^2;
* **membrane viscosity** of a tube is kept when l_SD/a >= DROP (Sec. II C: surface viscosity
  dominates when l_SD q > 1, with q ~ 1/a); for a flat ripple it is dropped whatever l_SD q: with no
  tangential flow at linear order it does not enter (Sec. IV D);
* **solvent viscosity** is kept for tubes at every l_SD/a: the dynamical factor Lambda -> 0 as q -> 0
  forces the rate to vanish at long wavelength (Sec. IV E);
* **tension** on a flat membrane is dropped when gamma/(kappa q^2) < DROP at the smallest q;
* **background flow** (a filament with ``shear_rate`` or ``strain_rate``, both ends free) is kept, with
  the elasto-viscous number mu_bar = zeta_perp rate L^4/A (flow stress over bending) reported;
* **inertia** is dropped when the (unsteady) Reynolds number rho l^2/(eta tau) < DROP (Sec. II B); no
  model carries inertia, so Re >= 1 is an error;
* **spontaneous curvature** (when listed) is dropped when |c0| a (tube) or |c0|/q_min (flat) < DROP;
  no model carries it, so a larger value is an error;
* **thermal fluctuations** are dropped when L/l_p < DROP (Sec. II A; l_p = A/(k_B T) for a filament,
  l_mol exp(2 pi kappa/(k_B T)) for a membrane); above, the term is flagged (the review's models are
  deterministic);
* **hydrodynamic interactions** (slender-body vs resistive force theory) are dropped with the error
  estimate 1/ln(L/a) (Sec. III D), flagged when 1/ln(L/a) >= 0.2.

``keep_all=True`` keeps every term a model can carry (twist, tension, membrane viscosity) -- the
benchmark's reference; constraints and inertia are not affected.
"""

from __future__ import annotations

from ..sceneobject import DROP, FLAG, RFT_FLAG, ROOM_TEMPERATURE, WATER_DENSITY, PlanContext, object_table
from .scene import SceneError

__all__ = ["analyse", "DROP", "FLAG", "RFT_FLAG", "WATER_DENSITY", "ROOM_TEMPERATURE"]


def analyse(scene, *, keep_all: bool = False):
    """(model id, terms, scales, options, used) of ``scene``.

    Parameters
    ----------
    scene : symgeom.scenes.scene.Scene
    keep_all : bool
        Keep every term a model can carry.

    Returns
    -------
    tuple
        ``used`` names the parameters and [question] options the analysis read.
    """
    table = object_table()
    if scene.object not in table:
        raise SceneError(f"scene.object: {scene.object!r} is not a registered scene object ({', '.join(table)})")
    context = PlanContext(scene, keep_all)
    model = table[scene.object].analyse(context)
    return model, tuple(context.terms), tuple(context.scales), context.options, context.used

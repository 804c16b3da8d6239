"""Euler buckling of a compressed elastic filament in viscous fluid (RFT of Sec. III D-E).

A filament held at both ends and compressed by the end load P: the straight rod is unstable above
the Euler load, and in RFT each bending mode grows at sigma = (P k^2 - A k^4)/zeta_perp (hinged
ends; any pair of held ends through the derived eigenproblem).  The linear equation is derived from
eq. reqn (:mod:`.derivation`), the loads and rates computed on it (:mod:`.solve`); the scene model
``filament.buckling`` answers a filament stability scene with a ``compression``.
"""

from ...registry import Problem
from .rows import ROWS


def _scene_models():
    from .scene import MODELS
    return MODELS


PROBLEM = Problem(id="filament_buckling", title="Euler buckling of a compressed filament: loads and growth rates",
                  order=35, reference="Sec. III D-E (RFT); Euler (1744)", rows=ROWS, models=_scene_models)

"""A free filament in a linear background flow (RFT of Sec. III D with u = U + G x).

In simple shear the straight rod rotates as theta(t) = arctan(gamma_dot t) (Jeffery's orbit of an
infinitely slender rod); in uniaxial extension along it, it carries the tension
zeta_par eps_dot (L^2/4 - (s - L/2)^2)/2.
"""

from ...registry import Problem


def _scene_models():
    from .scene import MODELS
    return MODELS


PROBLEM = Problem(id="filament_flow", title="a free filament in shear or extensional flow",
                  order=60, reference="Sec. III D (RFT); Jeffery, Proc. R. Soc. A 102, 161 (1922)", models=_scene_models)

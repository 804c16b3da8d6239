"""Characteristic length and time scales (Sec. II of the review).

The stretch, bend and twist relaxation times of filaments and membranes are derived in
:mod:`symgeom.mechanics.scales`; this problem registers the review's SOPC-vesicle estimates.
"""

from ...registry import Problem
from .rows import ROWS

PROBLEM = Problem(id="scales", title="characteristic length and time scales (SOPC vesicle estimates)",
                  order=10, reference="Sec. II", rows=ROWS)

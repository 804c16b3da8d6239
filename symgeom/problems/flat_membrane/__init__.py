"""A nearly flat, periodic fluid membrane (Monge patch) relaxing in a viscous fluid (Sec. IV D).

The Helfrich force on the Monge patch z = h(x, y) (eqs. fmembrane, fsoap) is generated into the
kernel ``membrane_monge``; the pseudo-spectral solver :mod:`symgeom.dynamics.monge` moves the
membrane with the Oseen mobility 1/(4 eta q) per Fourier mode.
"""

from ...registry import Kernel, Problem
from .rows import ROWS


def _monge_spec():
    from ...codegen.catalog import membrane_monge
    return membrane_monge()


PROBLEM = Problem(id="flat_membrane", title="nonlinear relaxation of a periodic, nearly flat membrane",
                  order=90, reference="Sec. IV D", rows=ROWS, models=("membrane.flat.dynamics",),
                  kernels=(Kernel("membrane_monge", _monge_spec, shipped=True),))

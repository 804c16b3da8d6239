"""The Monge-membrane kernels: n . f with film tension (shipped, ``membrane_monge``) and without.

``monge_spec(tension=True)`` is the catalogue's Monge spec (eqs. fmembrane, fsoap);
``tension=False`` is one function ``membrane_forces`` without the film force 2 gamma H (module
``membrane_monge_bend``, generated into the user cache when a scene drops the tension).
"""

from __future__ import annotations

from functools import lru_cache

from ...codegen.cache import Recipe

__all__ = ["monge_spec", "monge_recipe"]


@lru_cache(maxsize=None)
def monge_spec(tension: bool = True):
    """ModuleSpec of the Helfrich force on the Monge patch z = h(x, y), with or without film tension.

    Parameters
    ----------
    tension : bool

    Returns
    -------
    symgeom.codegen.spec.ModuleSpec
    """
    from ...codegen.catalog import MEMBRANE_SIGN_NOTE, membrane_expressions, membrane_monge
    if tension:
        return membrane_monge()
    from ...codegen.spec import FunctionSpec, Input, ModuleSpec, Output, jet_inputs
    from ...geometry import charts

    ex = membrane_expressions(charts.monge())
    outs = (Output("bending_force_normal", ex["bending"], "energy/length^3", "n . f_bend"),
            Output("mean_curvature", ex["H"], "length^-1", "H = K^a_a/2"),
            Output("gaussian_curvature", ex["K"], "length^-2", "K = det K^a_b"),
            Output("sqrt_g", ex["sqrt_g"], "1", "sqrt(g)"))
    ins = list(jet_inputs([o.expr for o in outs], units=None, description="{name}"))
    ins.append(Input("kappa", ex["kappa"], "parameter", "energy", "bending rigidity kappa"))
    f = FunctionSpec("membrane_forces", tuple(ins), outs, summary="n . f_bend, H, K and sqrt(g) on a Monge patch "
                     "z = h(x, y) (no film tension), exact and nonlinear.", equation="fmembrane",
                     notes=MEMBRANE_SIGN_NOTE, tuple_name="MembraneForces")
    return ModuleSpec("membrane_monge_bend", "Membrane bending force and curvatures on a Monge patch (tension "
                      "dropped by the scene plan).", (f,), section="Sec. IV A-B, eq. (fmembrane)",
                      description="Exact nonlinear expressions derived from symgeom.geometry. " + MEMBRANE_SIGN_NOTE)


def monge_recipe(tension: bool = True) -> Recipe:
    """The Monge membrane kernel for the kernel cache, with or without the film tension force.

    Parameters
    ----------
    tension : bool

    Returns
    -------
    symgeom.codegen.cache.Recipe
    """
    return Recipe("membrane_monge", (("tension", bool(tension)),), monge_spec)

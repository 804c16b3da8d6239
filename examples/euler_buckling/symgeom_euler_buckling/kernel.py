"""The generated kernel of the problem: the characteristic determinants D(p) as a NumPy module.

:func:`module_spec` turns the derived determinants (:func:`~symgeom_euler_buckling.derivation.characteristic_determinant`)
into a :class:`symgeom.codegen.ModuleSpec`, one function ``determinant_<left>_<right>(p=...)`` per end
pair of :data:`KERNEL_PAIRS`.  The kernel is fetched through symgeom's generic kernel cache
(:mod:`symgeom.codegen.cache`): :func:`recipe` is the :class:`~symgeom.codegen.cache.Recipe` naming the
module and its build function, :func:`generated_kernel` asks a
:class:`~symgeom.codegen.cache.KernelCache` for it.  The cache renders the module into its directory
(``$SYMGEOM_CACHE``, else the platform's user cache directory) as ``euler_buckling_<spec signature>.py``
and records which signature the recipe produced, so that a second request neither derives nor renders
(status ``hit``, ``derived`` false).  The scene model (:mod:`symgeom_euler_buckling.scene`) gets the same
module from the cache a scene run passes it.

Examples
--------
>>> import tempfile
>>> with tempfile.TemporaryDirectory() as tmp:
...     first, again = generated_kernel(tmp), generated_kernel(tmp)
...     print(first.status, first.derived, again.status, again.derived,
...           round(float(again.module.determinant_clamped_free(p=1.0)), 12))
miss True hit False 0.540302305868
"""

from __future__ import annotations

import hashlib
from pathlib import Path

from symgeom.codegen import FunctionSpec, Input, ModuleSpec, Output, installed_location
from symgeom.codegen.cache import KernelCache, KernelCacheError, Recipe

from .derivation import END_PAIRS, LOAD, characteristic_determinant

__all__ = ["MODULE", "KERNEL_PAIRS", "module_spec", "build_spec", "derivation_digest", "recipe", "function_name",
           "kernel_from", "generated_kernel"]

#: the name of the generated module
MODULE = "euler_buckling"

#: the end pairs (end at xi = 0, end at xi = 1) the kernel carries: the rows' pairs and their mirror
#: images, each with its own determinant (the scene's base may be the free or hinged end of a pair)
KERNEL_PAIRS = END_PAIRS + (("free", "clamped"), ("hinged", "clamped"))

# the files whose content the generated module depends on (beyond symgeom itself)
_SOURCES = ("derivation.py", "kernel.py")


def function_name(left: str, right: str) -> str:
    """The generated function of an end pair, e.g. ``determinant_clamped_free``."""
    return f"determinant_{left}_{right}"


def module_spec() -> ModuleSpec:
    """The ModuleSpec of the kernel: D(p) of every end pair, derived (the expensive, symbolic step).

    Returns
    -------
    symgeom.codegen.ModuleSpec
    """
    load_input = Input("p", LOAD, "parameter", "1", "dimensionless end load p = P L^2/A (p > 0)")
    functions = tuple(
        FunctionSpec(function_name(left, right), (load_input,),
                     (Output("det", characteristic_determinant(left, right), "1",
                             f"determinant of the {left} (xi = 0) / {right} (xi = 1) end conditions on the "
                             "fundamental solutions y_k (y_k^(j)(0) = delta_jk)"),),
                     summary=f"Characteristic determinant of Euler buckling, {left}-{right} ends.",
                     equation="not in the review; A h'''' + P h'' = 0",
                     notes="Its lowest positive root is the critical load P_c L^2/A.")
        for left, right in KERNEL_PAIRS)
    return ModuleSpec(MODULE, "Characteristic determinants of Euler buckling of an elastic filament.", functions,
                      section="beyond the review (problem euler_buckling of the package symgeom-euler-buckling)",
                      description="Generated from the linearized statics of an inextensible Kirchhoff rod under an "
                                  "axial end load P (symgeom_euler_buckling.derivation); p = P L^2/A.")


def build_spec(derivation: str = "") -> ModuleSpec:
    """The recipe's build function, ``build(**options) -> ModuleSpec``.

    ``derivation`` (:func:`derivation_digest`) is not used to build: it is in the recipe's options
    only so that the cache's key changes when this package's derivation changes.
    """
    return module_spec()


def derivation_digest() -> str:
    """First 16 hex digits of the SHA-256 of the package's derivation and kernel sources.

    The cache's fingerprint covers symgeom's own sources and the source of the build function, not
    the modules the build function calls; the digest in the recipe's options stands for those.
    """
    h = hashlib.sha256()
    here = Path(__file__).resolve().parent
    for name in _SOURCES:
        h.update(name.encode() + b"\0" + (here / name).read_bytes())
    return h.hexdigest()[:16]


def recipe() -> Recipe:
    """The kernel as a :class:`symgeom.codegen.cache.Recipe` (module, options, build function)."""
    return Recipe(MODULE, (("derivation", derivation_digest()),), build_spec)


def kernel_from(cache: KernelCache):
    """The kernel from ``cache`` (a :class:`symgeom.codegen.cache.KernelCache`).

    Returns
    -------
    symgeom.codegen.cache.CachedModule
        ``module`` (the imported module), ``path``, ``status`` (``hit``/``miss``), ``derived``.

    Raises
    ------
    symgeom.codegen.cache.KernelCacheError
        If the cache directory is inside site-packages or the installed symgeom (the cache itself
        refuses only the repository's ``generated/``), or cannot be written.
    """
    where = installed_location(cache.directory)
    if where is not None:
        raise KernelCacheError(f"refusing to write the {MODULE} kernel into {cache.directory}: it is inside {where}, "
                               "an installed location; set SYMGEOM_CACHE to another directory")
    return cache.get(recipe())


def generated_kernel(directory=None):
    """The kernel from a :class:`~symgeom.codegen.cache.KernelCache` on ``directory``.

    Parameters
    ----------
    directory : path, optional
        Default: the cache's default (``$SYMGEOM_CACHE`` or the user cache directory).

    Returns
    -------
    symgeom.codegen.cache.CachedModule

    Raises
    ------
    symgeom.codegen.cache.KernelCacheError
        If ``directory`` is inside site-packages or the installed symgeom, is the repository's
        ``generated/``, or cannot be written.
    """
    return kernel_from(KernelCache(directory))

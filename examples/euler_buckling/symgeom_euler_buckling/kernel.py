"""The generated kernel of the problem: the characteristic determinants D(p) as a NumPy module.

:func:`module_spec` turns the derived determinants (:func:`~symgeom_euler_buckling.derivation.characteristic_determinant`)
into a :class:`symgeom.codegen.ModuleSpec`, one function ``determinant_<left>_<right>(p=...)`` per end
pair of :data:`~symgeom_euler_buckling.derivation.END_PAIRS`.  :func:`generated_kernel` renders it with
:func:`symgeom.codegen.render_module` into the user cache (``$SYMGEOM_CACHE``, else the platform's
user cache directory: :func:`symgeom.codegen.user_generated_dir`), never into site-packages, under
the file name ``euler_buckling_<spec signature>.py``, and imports it with :func:`symgeom.codegen.load`.
A second call finds the file by its signature and renders nothing.

Examples
--------
>>> import tempfile
>>> with tempfile.TemporaryDirectory() as tmp:
...     first, again = generated_kernel(tmp), generated_kernel(tmp)
...     print(first.status, again.status, round(float(first.module.determinant_clamped_free(p=1.0)), 12))
miss hit 0.540302305868
"""

from __future__ import annotations

from dataclasses import dataclass, field
from functools import lru_cache
from pathlib import Path

from symgeom.codegen import (FunctionSpec, Input, ModuleSpec, Output, installed_location, load, render_module,
                             user_generated_dir)
from symgeom.codegen.render import WriteError, provenance, write_atomic

from .derivation import END_PAIRS, LOAD, characteristic_determinant

__all__ = ["MODULE", "module_spec", "function_name", "GeneratedKernel", "generated_kernel"]

#: the name of the generated module
MODULE = "euler_buckling"


def function_name(left: str, right: str) -> str:
    """The generated function of an end pair, e.g. ``determinant_clamped_free``."""
    return f"determinant_{left}_{right}"


@lru_cache(maxsize=1)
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
        for left, right in END_PAIRS)
    return ModuleSpec(MODULE, "Characteristic determinants of Euler buckling of an elastic filament.", functions,
                      section="beyond the review (problem euler_buckling of the package symgeom-euler-buckling)",
                      description="Generated from the linearized statics of an inextensible Kirchhoff rod under an "
                                  "axial end load P (symgeom_euler_buckling.derivation); p = P L^2/A.")


@dataclass(frozen=True)
class GeneratedKernel:
    """A rendered and imported kernel: its file, whether it was rendered now (``miss``) or found
    (``hit``), and the module."""

    path: Path
    signature: str
    status: str
    module: object = field(compare=False, repr=False)


def generated_kernel(directory=None) -> GeneratedKernel:
    """Render the kernel into ``directory`` unless it is there already, and import it.

    Parameters
    ----------
    directory : path, optional
        Default :func:`symgeom.codegen.user_generated_dir` (``$SYMGEOM_CACHE`` or the user cache).

    Returns
    -------
    GeneratedKernel

    Raises
    ------
    symgeom.codegen.render.WriteError
        If ``directory`` is inside site-packages or the installed symgeom, or cannot be written.
    """
    out = Path(directory).expanduser() if directory is not None else user_generated_dir()
    where = installed_location(out)
    if where is not None:
        raise WriteError(f"refusing to write the {MODULE} kernel into {out.resolve()}: it is inside {where}, an "
                         "installed location; set SYMGEOM_CACHE to another directory")
    spec = module_spec()
    signature = spec.signature()
    stem = f"{MODULE}_{signature}"
    path = out / f"{stem}.py"
    status = "hit"
    if not (path.is_file() and provenance(path.read_text(encoding="utf-8")).get("spec signature") == signature):
        write_atomic(out, path.name, render_module(spec))
        status = "miss"
    module = load(stem, out)
    if module.SIGNATURE != signature:
        raise WriteError(f"{path} has the signature {module.SIGNATURE}, expected {signature}; delete it")
    return GeneratedKernel(path.resolve(), signature, status, module)

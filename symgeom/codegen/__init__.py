"""Code generation: symbolic results -> verified NumPy modules in ``generated/``.

* :mod:`~symgeom.codegen.spec`: validated, frozen specs (:class:`FunctionSpec`, :class:`ModuleSpec`);
* :mod:`~symgeom.codegen.printer`: the one NumPy printer, CSE and flop counting;
* :mod:`~symgeom.codegen.render`: jinja2 templates, atomic writing, :func:`generate`;
* :mod:`~symgeom.codegen.catalog`: the catalogue of generated modules;
* :mod:`~symgeom.codegen.fast`: the optional numba fast path;
* :mod:`~symgeom.codegen.cli`: ``symgeom generate [--out DIR] [--check]``.

Submodules are imported lazily (``import symgeom.codegen`` imports no SymPy).

>>> import symgeom.codegen as cg
>>> cg.load('membrane_monge').__name__
'generated.membrane_monge'
"""

from __future__ import annotations

import importlib
import importlib.util
import sys
from pathlib import Path

__all__ = ["load", "generated_dir", "FunctionSpec", "ModuleSpec", "Input", "Output", "generate",
           "render_module", "entries"]

_LAZY = {
    "FunctionSpec": "spec", "ModuleSpec": "spec", "Input": "spec", "Output": "spec",
    "generate": "render", "render_module": "render", "entries": "catalog",
}


def __getattr__(name):
    if name in _LAZY:
        return getattr(importlib.import_module(f"{__name__}.{_LAZY[name]}"), name)
    raise AttributeError(f"module {__name__!r} has no attribute {name!r}")


def generated_dir() -> Path:
    """The repository's ``generated/`` directory (next to the ``symgeom`` package)."""
    return Path(__file__).resolve().parent.parent.parent / "generated"


def load(name: str, directory=None):
    """Import generated module ``name`` from ``directory`` (default :func:`generated_dir`) by path.

    The module is registered as ``generated.<name>`` (a fresh import each call when ``directory``
    is given, so tests can load modules written to a temporary directory).
    """
    d = Path(directory) if directory is not None else generated_dir()
    path = d / f"{name}.py"
    if not path.is_file():
        from ..errors import SymgeomError
        raise SymgeomError(f"no generated module {name!r} in {d} (run `symgeom generate`)")
    modname = f"generated.{name}"
    if directory is None and modname in sys.modules and getattr(sys.modules[modname], "__file__", None) == str(path):
        return sys.modules[modname]
    spec = importlib.util.spec_from_file_location(modname if directory is None else f"_generated_tmp.{name}", path)
    mod = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(mod)
    if directory is None:
        sys.modules[modname] = mod
    return mod

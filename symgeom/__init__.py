"""symgeom: machine-checked geometry and mechanics of filaments and membranes in viscous fluid.

The public API is loaded lazily: ``import symgeom`` imports no SymPy.

>>> import symgeom
>>> symgeom.__version__
'0.1.0'
"""
from ._version import __version__

_LAZY = {
    "Surface": ("symgeom.geometry.surface", "Surface"),
    "charts": ("symgeom.geometry.charts", None),
    "Tensor": ("symgeom.tensor", "Tensor"),
    "unknown": ("symgeom.jets", "unknown"),
    "total_diff": ("symgeom.jets", "total_diff"),
    "prove_zero": ("symgeom.algebra", "prove_zero"),
}

__all__ = ["__version__", *_LAZY]


def __getattr__(name):
    if name in _LAZY:
        import importlib
        mod, attr = _LAZY[name]
        m = importlib.import_module(mod)
        return m if attr is None else getattr(m, attr)
    raise AttributeError(f"module 'symgeom' has no attribute {name!r}")

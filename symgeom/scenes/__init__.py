"""Scenes (issue 10): describe a physical problem, let symgeom choose the model it needs.

The description side: :mod:`.scene` (the :class:`~symgeom.scenes.scene.Scene` value and
:func:`~symgeom.scenes.scene.load`), :mod:`.spec` (the TOML format and its validation), :mod:`.expr`
(the restricted expression parser), :mod:`.quantities` (units), :mod:`.plan` (the scale analysis of
Sec. II and the model choice) and :mod:`.cli`.  The execution side (models, run, sweep) lives in
:mod:`.models`, :mod:`.run`, :mod:`.sweep`.  Nothing is imported eagerly beyond the data model.

The function :func:`symgeom.scenes.plan.plan` shares its name with its module: import it from there.

>>> from symgeom.scenes import load
>>> from symgeom.scenes.plan import plan
>>> plan(load("tether")).model
'tube.tether'
"""

from __future__ import annotations

__all__ = ["Scene", "Sweep", "SceneError", "load", "builtin_names", "Plan", "Term", "Scale"]


_LAZY = {"Scene": "scene", "Sweep": "scene", "SceneError": "scene", "load": "scene", "builtin_names": "scene",
         "Plan": "plan", "Term": "plan", "Scale": "plan"}


def __getattr__(name):
    import importlib

    if name in _LAZY:
        mod = importlib.import_module(f"{__name__}.{_LAZY[name]}")
        value = getattr(mod, name)
        globals()[name] = value
        return value
    raise AttributeError(f"module 'symgeom.scenes' has no attribute {name!r}")

"""The catalogue of shipped generated modules: one :class:`Entry` per file of ``generated/``.

The modules belong to the problems that derive them: each registered problem declares its kernels
(:class:`symgeom.registry.Kernel`, ``shipped=True`` for the files of ``generated/``, e.g. the tube's
in ``symgeom/problems/tube/kernels.py``); this module only lists them for ``symgeom generate``, in
registry order.  Nothing here knows a physical problem.

Examples
--------
>>> {'filament_rft', 'filament_sbt', 'membrane_axisymmetric', 'membrane_monge', 'tube'} <= {e.name for e in entries()}
True
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Callable

from ..errors import SpecError
from .spec import ModuleSpec

__all__ = ["Entry", "entries", "get"]


@dataclass(frozen=True)
class Entry:
    """A catalogue entry: the module's file stem, the function building its spec, and its problem.

    Parameters
    ----------
    name : str
        The module's file stem in ``generated/`` (``tube``).
    build : callable
        ``build() -> ModuleSpec``.
    problem : str, optional
        The id of the registered problem that owns it.
    """

    name: str
    build: Callable[[], ModuleSpec]
    problem: str = ""


def entries() -> tuple:
    """The shipped kernels of every registered problem, in registry order.

    Returns
    -------
    tuple of Entry
    """
    from ..registry import all_kernels
    return tuple(Entry(k.name, k.build, p.id) for p, k in all_kernels(shipped=True))


def get(name: str) -> Entry:
    """The catalogue entry called ``name``.

    Parameters
    ----------
    name : str
        A shipped module's file stem.

    Returns
    -------
    Entry

    Examples
    --------
    >>> get("tube").problem
    'tube'

    Raises
    ------
    SpecError
        Naming the known modules.
    """
    known = entries()
    for e in known:
        if e.name == name:
            return e
    raise SpecError(f"unknown catalogue module {name!r}; known: {', '.join(e.name for e in known)}")

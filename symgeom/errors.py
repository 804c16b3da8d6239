"""Exception classes of symgeom.

Every error symgeom raises on bad input derives from :class:`SymgeomError`, so that a caller can
catch them all, and each names the offending object and the reason.
"""

from __future__ import annotations


class SymgeomError(Exception):
    """Base class of every symgeom error."""


class ChartError(SymgeomError, ValueError):
    """A parametrization is malformed: wrong number of components, coordinates that do not appear,
    or a degenerate tangent plane (t_1 x t_2 identically zero)."""


class SingularPointError(SymgeomError, ValueError):
    """A geometric quantity was evaluated where the chart is singular (e.g. the pole of a sphere)."""


class IndexError_(SymgeomError, ValueError):
    """Tensor indices were combined in a way that is not allowed (e.g. contracting two upper indices)."""


IndexPositionError = IndexError_


class JetError(SymgeomError, ValueError):
    """A jet symbol or total derivative was used inconsistently."""


class EnergyError(SymgeomError, ValueError):
    """An energy density depends on symbols that are not declared."""


class SpecError(SymgeomError, ValueError):
    """A code-generation spec is invalid (undeclared free symbols, duplicate names, ...)."""


class FrameError(SymgeomError, ValueError):
    """A director field is not orthonormal or right-handed."""


class DynamicsError(SymgeomError, RuntimeError):
    """A dynamical run cannot continue (non-finite state, blow-up, inconsistent data); the last good
    state is attached as ``err.state``."""


class ParseError(SymgeomError, ValueError):
    """A string given as an expression is not in symgeom's restricted expression language
    (:mod:`symgeom.parsing`): the message names the offending construct.  Strings are data, never
    code: nothing in them is executed."""


class SceneError(SymgeomError, ValueError):
    """A scene file or scene value is invalid, or a model cannot run it; the message names the key and the reason."""

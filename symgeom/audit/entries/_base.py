"""Helper to write curations compactly."""

from __future__ import annotations

from ..ledger import Curation


def C(id, kind, check=None, forms=(), *, status=None, note="", corrected=None, corrected_forms=(), reason="",
      expect="", context="scales", **params) -> Curation:
    """A :class:`Curation`; keyword arguments not listed become check parameters."""
    return Curation(id=id, kind=kind, check=check, forms=tuple(forms), params=tuple(sorted(params.items())),
                    status=status, note=note, corrected=corrected, corrected_forms=tuple(corrected_forms),
                    reason=reason, expect=expect, context=context)


def D(id, forms=(), note="", context="scales", kind="definition", **params) -> Curation:
    """A definition (its forms still get a dimension check)."""
    return C(id, kind, None, forms, status="definition", note=note, context=context, **params)


def Q(id, note="", forms=(), context="scales", **params) -> Curation:
    """A result quoted from the literature."""
    return C(id, "quoted from literature", None, forms, status="quoted", note=note, context=context, **params)


def N(id, reason, kind="derived", forms=(), context="scales", **params) -> Curation:
    """Not checkable, for the stated (intrinsic) reason."""
    return C(id, kind, None, forms, status="not-checkable", reason=reason, context=context, **params)


def R(id, identity, kind="derived", forms=(), context="membrane", note="", **params) -> Curation:
    """Checked by another layer's registered identity (``symgeom verify --identity NAME``)."""
    return C(id, kind, "registry", forms, identity=identity, context=context, note=note, **params)

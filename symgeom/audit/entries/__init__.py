"""The hand-curated layer of the ledger, one module per part of the review.

Each module defines ``CURATED``, a list of :class:`symgeom.audit.ledger.Curation` values (written
with the factories of :mod:`~symgeom.audit.entries.factories`) keyed by the entry ids of ``entries.json`` (``eq-NNN[.k]``, ``txt-NNN``, ``fig-NN``, ``unit-NN``, ``num-NNN``).
Forms are SymPy source strings transcribing the quoted LaTeX (ASCII names: ``k_BT`` for
k_B T, ``zeta_perp``, ``l_p``, ``lam`` for lambda; see :mod:`symgeom.units` for dimensions).
"""

from __future__ import annotations

from . import appendix, claims, sec2, sec3, sec4

ALL = (tuple(sec2.CURATED) + tuple(sec3.CURATED) + tuple(sec4.CURATED) + tuple(appendix.CURATED)
       + tuple(claims.CURATED))

"""The equation ledger of the review (``symgeom audit``).

* :mod:`~symgeom.audit.extract` -- raw entries with exact LaTeX quotes (``entries.json``);
* :mod:`~symgeom.audit.entries` -- the hand-curated layer (kind, check, transcribed SymPy forms);
* :mod:`~symgeom.audit.forms` -- parsing the transcribed forms;
* :mod:`~symgeom.audit.checks` -- check kinds and mutations; ``exact_checks``, ``rod_checks``,
  ``surface_checks``, ``membrane_checks`` -- the generic exact checks, and
  :mod:`~symgeom.audit.check_catalog` -- every check by name, generic or registered by a problem
  (``symgeom/problems/<id>/audit.py``, through :attr:`symgeom.registry.Problem.checks`);
* :mod:`~symgeom.audit.ledger` -- ``run(section=None)`` -> rows, ``summary(rows)``;
* :mod:`~symgeom.audit.report`, :mod:`~symgeom.audit.cli` -- the table, docs/audit.md and the CLI.
"""

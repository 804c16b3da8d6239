"""Documentation tooling behind ``symgeom docs``: the documentation site, the review's figures and
the checks that keep the Markdown documentation honest.

* :mod:`~symgeom.doctools.site` -- ``symgeom docs build``: the MkDocs site (navigation from
  docs/index.md, the notebooks executed, the API reference generated from the numpydoc docstrings
  at build time), with its hooks (:mod:`~symgeom.doctools.hooks`) and the reading of the
  reStructuredText docstrings as Markdown (:mod:`~symgeom.doctools.docstrings`);
* :mod:`~symgeom.doctools.figures` -- ``symgeom docs figures [--out DIR]``: the figures labelled
  circlehelix, fig:pearling and fig:buckling, and the twirling eigenfunction (needs the ``plot``
  extra);
* :mod:`~symgeom.doctools.links` -- relative links/anchors and quoted ``symgeom ...`` commands of
  the Markdown files, checked against the files and the real command-line parser;
* :mod:`~symgeom.doctools.cli` -- the ``symgeom docs`` subcommand.

Submodules are imported on demand (nothing is imported here).

>>> import symgeom.doctools as dt
>>> dt.DocsError.__mro__[1].__name__
'SymgeomError'
"""

from __future__ import annotations

from ..errors import SymgeomError

__all__ = ["DocsError"]


class DocsError(SymgeomError, RuntimeError):
    """The documentation cannot be built: a module fails to import, an optional dependency
    (matplotlib for figures) is missing, or a target path is unusable."""

"""symgeom's own physical problems: one package per problem of the review (and beyond it).

Each package defines ``PROBLEM`` (a :class:`symgeom.registry.Problem`) and is registered through
the entry-point group ``symgeom.problems`` in symgeom's ``pyproject.toml``, exactly as a user's
out-of-tree problem is (see ``docs/problems.md``).  A package's ``__init__`` only declares: the
derivations and solves run when a row, kernel or model is used.

``symgeom problems list`` shows them; the engines and tools (reproduce, generate, scenes) read
them through :mod:`symgeom.registry`.
"""

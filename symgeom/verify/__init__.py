"""The identity catalogue behind ``symgeom verify``.

Identities are registered per layer in modules listed in :data:`symgeom.verify.registry.MODULES`;
each module defines ``IDENTITIES``, a list of :class:`~symgeom.verify.registry.Identity`.
"""
from .registry import Identity, Result, run, collect  # noqa: F401

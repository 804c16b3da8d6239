"""Membrane mechanics (Sec. IV B, IV D of the review): energies, Guven's stress, forces, viscous stress.

Modules are imported on demand (no eager imports): :mod:`.energies`, :mod:`.membrane`,
:mod:`.variation`, :mod:`.viscous`, :mod:`.cli`.
"""

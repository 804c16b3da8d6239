"""Mechanics: membrane energies, Guven's stress and forces, viscous stress (Sec. IV B, IV D), rods (Sec. III).

Submodules are imported on demand (no eager imports here), e.g. :mod:`symgeom.mechanics.energies`,
:mod:`symgeom.mechanics.membrane`, :mod:`symgeom.mechanics.variation`, :mod:`symgeom.mechanics.viscous`,
:mod:`symgeom.mechanics.cli`.
"""

"""The review's three worked stability problems: twirling filament (Sec. III F), ripple on a flat
membrane (Sec. IV D), pearling and buckling of a tubular polymersome (Sec. IV E)."""

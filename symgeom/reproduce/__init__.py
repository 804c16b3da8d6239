"""``symgeom reproduce``: every quantitative result of the review (see cli)."""

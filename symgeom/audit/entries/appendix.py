"""Curation (filled below)."""

CURATED = []

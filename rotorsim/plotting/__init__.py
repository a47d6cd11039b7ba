"""Plotting: matplotlib figures from result objects (matplotlib imported lazily)."""

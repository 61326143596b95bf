"""Figures: one style for all (``style``), one module of figure functions per study."""

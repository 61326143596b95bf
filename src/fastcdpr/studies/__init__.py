"""Studies: library pieces composed into the tidy tables that the workflow writes."""

"""Measured cable forces of the six-tower FAST CDPR (aas sec. 4, Figs. 11-14, Table 6) as a
tool for any telemetry: a strict reader (:mod:`.reader`), the model's forces at both cable ends
and their derivative in the mass centre (:mod:`.model`), the least-squares mass-centre fit
(:mod:`.fit`), the three comparisons of Table 6 (:mod:`.compare`) and synthetic telemetry that
proves the tool recovers what it should (:mod:`.synthetic`)."""

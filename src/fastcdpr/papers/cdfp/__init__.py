"""The cdfp paper (the cable-driven fine-tuning platform): wrench sets and margin indices, the geometry fit, auxiliary branches and the wind simulations."""

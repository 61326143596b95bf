"""The aas paper (the six-tower FAST CDPR with catenary cables): the iteration method and the approximately analytical solution, and the telemetry comparison of its sec. 4."""

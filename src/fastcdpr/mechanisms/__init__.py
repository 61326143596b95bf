"""The configured mechanisms: UFM, six-tower FAST CDPR, CDFP."""

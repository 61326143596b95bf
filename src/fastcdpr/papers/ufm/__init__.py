"""The ufm paper (the upgraded feed mechanism): tilt limits, dimensional optimisation, tensions, mass scan and the anti-disturbance study."""

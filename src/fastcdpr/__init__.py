"""fastcdpr: cable mechanisms of the FAST feed support, statics to anti-disturbance."""

__version__ = "0.1.0"

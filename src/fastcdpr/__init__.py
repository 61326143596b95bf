"""fastcdpr: cable mechanisms of the FAST feed support, statics to anti-disturbance, and the
same analyses for any cable robot (:mod:`fastcdpr.api`)."""

__version__ = "0.1.0"

from fastcdpr.api import (  # noqa: E402
    available_wrench_set,
    disturbance_worst_case,
    margins,
    poses,
    shipped_robot,
    stiffness,
    tensions,
    workspace,
)
from fastcdpr.interference import interference  # noqa: E402
from fastcdpr.robots import Poses, Robot, load_robot  # noqa: E402

__all__ = [
    "available_wrench_set",
    "Poses",
    "Robot",
    "disturbance_worst_case",
    "interference",
    "load_robot",
    "margins",
    "poses",
    "shipped_robot",
    "stiffness",
    "tensions",
    "workspace",
]

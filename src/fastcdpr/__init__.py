"""fastcdpr: cable mechanisms of the FAST feed support, statics to anti-disturbance, and the
same analyses for any cable robot (:mod:`fastcdpr.api`)."""

__version__ = "0.1.0"

# The API's ``workspace`` and ``stiffness`` functions share their names with library modules:
# import those modules first, so that importing them later does not rebind the package
# attributes to the modules (``from fastcdpr.workspace import ...`` keeps working).
from importlib import import_module  # noqa: E402

for _module in ("fastcdpr.stiffness", "fastcdpr.workspace"):
    import_module(_module)
del import_module, _module

from fastcdpr.api import (  # noqa: E402
    disturbance_worst_case,
    margins,
    poses,
    sag_margins,
    shipped_robot,
    stiffness,
    tensions,
    workspace,
    wrench_set,
)
from fastcdpr.interference import interference  # noqa: E402
from fastcdpr.robots import Poses, Robot, load_robot  # noqa: E402

__all__ = [
    "Poses",
    "Robot",
    "disturbance_worst_case",
    "interference",
    "load_robot",
    "margins",
    "poses",
    "sag_margins",
    "shipped_robot",
    "stiffness",
    "tensions",
    "workspace",
    "wrench_set",
]

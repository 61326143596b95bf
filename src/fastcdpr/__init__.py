"""fastcdpr: cable mechanisms of the FAST feed support, statics to anti-disturbance, and the
same analyses for any cable robot (:mod:`fastcdpr.api`).

The public names below are imported on first use, so that ``import fastcdpr.plotting.ufm``
(a figure job) does not pay for scipy and the whole API. The API's ``workspace`` and
``stiffness`` functions share their names with library modules: the package always answers
those names with the functions (``from fastcdpr.workspace import ...`` keeps working)."""

import sys
from importlib import import_module
from types import ModuleType

__version__ = "0.1.0"

_PUBLIC = {
    "disturbance_worst_case": "fastcdpr.api",
    "margins": "fastcdpr.api",
    "poses": "fastcdpr.api",
    "sag_margins": "fastcdpr.api",
    "shipped_robot": "fastcdpr.api",
    "stiffness": "fastcdpr.api",
    "tensions": "fastcdpr.api",
    "workspace": "fastcdpr.api",
    "wrench_set": "fastcdpr.api",
    "interference": "fastcdpr.interference",
    "Poses": "fastcdpr.robots",
    "Robot": "fastcdpr.robots",
    "load_robot": "fastcdpr.robots",
}
__all__ = sorted(_PUBLIC)


class _Package(ModuleType):
    """The package module: public names resolve to the API's objects, imported lazily."""

    def __getattribute__(self, name: str):
        if name in _PUBLIC:
            return getattr(import_module(_PUBLIC[name]), name)
        return super().__getattribute__(name)

    def __dir__(self):
        return sorted(set(super().__dir__()) | set(_PUBLIC))


sys.modules[__name__].__class__ = _Package

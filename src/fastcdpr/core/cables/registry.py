"""The registry of cable models: model name -> model type (a :class:`~fastcdpr.core.cables.model.CableModel`
subclass), one :func:`register` per model. The robot-file schema's ``model`` enum and its cable
keys, the loader's key checks and every analysis reach the models through here or through the
groups of a :class:`~fastcdpr.core.robots.model.Robot`."""

from fastcdpr.core.cables.model import CableModel

MODELS: dict[str, type[CableModel]] = {}  # in registration order


def register(model: type[CableModel]) -> type[CableModel]:
    """Register a model type under its ``name`` (a class decorator). A type whose
    ``file_model`` differs from its name is a variant of that registered model: it takes the
    cable entries its :meth:`~fastcdpr.core.cables.model.CableModel.selects` accepts."""
    if not (isinstance(model, type) and issubclass(model, CableModel)):
        raise TypeError(f"{model!r} is not a CableModel type")
    if model.name in MODELS and MODELS[model.name] is not model:
        raise ValueError(f"a cable model {model.name!r} is registered already ({MODELS[model.name].__module__})")
    if model.file_model != model.name and model.file_model not in MODELS:
        raise ValueError(f"{model.name!r} is a variant of {model.file_model!r}, which is not registered")
    missing = [m for m in REQUIRED if next(c for c in model.__mro__ if m in c.__dict__) is CableModel]
    if missing:
        raise TypeError(f"cable model {model.name!r} does not provide {', '.join(missing)}")
    MODELS[model.name] = model
    return model


REQUIRED = ("read", "directions", "gradients", "segments")  # what CableModel leaves to each model


def file_models() -> list[str]:
    """The names a robot file's ``model:`` may take, in registration order."""
    return [name for name, model in MODELS.items() if model.file_model == name]


def model_of(cable: dict) -> type[CableModel] | None:
    """The model type of a cable entry (its defaults merged): that of its ``model:``, or a
    variant of it that selects the entry; None without a known ``model``."""
    base = MODELS.get(cable.get("model"))
    if base is None or base.file_model != base.name:
        return None
    variants = [m for m in MODELS.values() if m.file_model == base.name and m is not base and m.selects(cable)]
    return variants[0] if variants else base

"""Robot generators: a named function from arguments (numbers) to a robot, the base of a design
file that names one (``robot: {generator: ufm, arguments: {...}}``).

The core knows no paper: a package offers its generators as entry points of the group
``fastcdpr.generators`` (the project's are listed in pyproject.toml), loaded
on first use by name, so a design file naming ``ufm`` works without importing the ufm slice.
:func:`register` adds one in a session (tests, a user's own script)."""

from collections.abc import Callable, Mapping
from importlib.metadata import entry_points
from typing import NamedTuple

import numpy as np

from fastcdpr.core.robots.model import Poses, Robot

GROUP = "fastcdpr.generators"


class Generator(NamedTuple):
    """A robot generator. ``arguments``: the names it takes (a design file gives every one);
    ``data(arguments)``: the robot-file data of one design (float arguments), which names its
    points; ``robot(arguments)``: the batched :class:`Robot` of many designs, each argument an
    array (n, 1) (batch shape (n, 1), to broadcast with poses (P,)); ``poses(arguments,
    azimuth, tilt)`` (optional, rad): the generator's own poses at an azimuth and tilt (e.g. a
    moving base), broadcast to (n, P), for the ``angles`` task and the tilt capability."""

    arguments: tuple[str, ...]
    data: Callable[[Mapping[str, float]], dict]
    robot: Callable[[Mapping[str, np.ndarray]], Robot]
    poses: Callable[[Mapping[str, np.ndarray], np.ndarray, np.ndarray], Poses] | None = None


GENERATORS: dict[str, Generator] = {}


def register(name: str, generator: Generator) -> Generator:
    """Register ``generator`` under ``name`` for this session (a second one of the name is refused)."""
    if not isinstance(generator, Generator):
        raise TypeError(f"{generator!r} is not a Generator")
    if GENERATORS.get(name, generator) is not generator:
        raise ValueError(f"a robot generator {name!r} is registered already")
    GENERATORS[name] = generator
    return generator


def known() -> list[str]:
    """The names of the registered generators and of those offered as entry points."""
    return sorted({*GENERATORS, *(e.name for e in entry_points(group=GROUP))})


def generator(name: str) -> Generator:
    """The generator of ``name``: registered, else loaded from its entry point; KeyError naming
    the known ones otherwise."""
    if name not in GENERATORS:
        found = [e for e in entry_points(group=GROUP) if e.name == name]
        if not found:
            raise KeyError(f"no robot generator {name!r} (known: {', '.join(known()) or 'none'}; a generator is "
                           f"known once the package that declares it as an entry point of group {GROUP!r} is "
                           "installed, or once registered in the session with fastcdpr.core.design.generators.register)")
        register(name, found[0].load())
    return GENERATORS[name]

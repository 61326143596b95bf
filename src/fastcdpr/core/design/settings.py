"""The settings of a design search, from the ``search:`` mapping of a design file (the design
file's schema is checked where the file is read; :meth:`SearchSettings.from_mapping` still
refuses a bad value, naming its key): the swarm, the restarts, the polish, the check round the
optimum and, for two objectives, the epsilon-constraint sweep."""

import math
from collections.abc import Mapping
from dataclasses import dataclass
from typing import Any, Literal

from fastcdpr.core.pso import BOUND_HANDLINGS, PSOSettings


@dataclass(frozen=True)
class CheckSettings:
    """The grid round an optimum: ``points_per_axis`` values of each parameter over +-``span``
    of its range (a fraction of upper - lower), clipped to the box."""

    points_per_axis: int = 3
    span: float = 0.05


@dataclass(frozen=True)
class ParetoSettings:
    """The second objective of an epsilon-constraint sweep: the measure ``measure``, to
    minimise (``sense`` 'min': bounded above by each epsilon) or maximise ('max': bounded
    below), at each of ``epsilons`` (in the measure's unit)."""

    measure: str
    sense: Literal["min", "max"]
    epsilons: tuple[float, ...]


@dataclass(frozen=True)
class SearchSettings:
    """PSO ``pso``, run ``restarts`` times (restart seeds derived from ``pso.seed``), then a
    bounded COBYLA polish (:func:`~fastcdpr.core.design.refinement.polish`) of at most ``polish_max_evaluations`` designs (0: none), then
    the ``check``; ``pareto`` (or None) sweeps a second objective."""

    pso: PSOSettings
    restarts: int = 1
    polish_max_evaluations: int = 0
    check: CheckSettings = CheckSettings()
    pareto: ParetoSettings | None = None

    @classmethod
    def from_mapping(cls, search: Mapping[str, Any], path: str = "search") -> "SearchSettings":
        """Settings from a design file's ``search:`` mapping (keys: pso {n_particles,
        iterations, seed, w, c1, c2, bound_handling}, restarts, polish {max_evaluations},
        check {points_per_axis, span}, pareto {measure, sense, epsilons}); a ValueError names
        the key (under ``path``) of the first bad value."""
        keys = _Keys(search, path, required=("pso",), optional=("restarts", "polish", "check", "pareto"))
        pso = keys.section("pso", required=("n_particles", "iterations", "seed", "w", "c1", "c2"),
                           optional=("bound_handling",))
        polish = keys.section("polish", required=(), optional=("max_evaluations",))
        check = keys.section("check", required=(), optional=("points_per_axis", "span"))
        defaults = CheckSettings()
        return cls(
            pso=PSOSettings(pso.integer("n_particles", 1), pso.integer("iterations", 1), pso.integer("seed", 0),
                            pso.number("w"), pso.number("c1"), pso.number("c2"),
                            pso.choice("bound_handling", BOUND_HANDLINGS, "nearest")),
            restarts=keys.integer("restarts", 1, default=1),
            polish_max_evaluations=polish.integer("max_evaluations", 0, default=0),
            check=CheckSettings(check.integer("points_per_axis", 2, default=defaults.points_per_axis),
                                check.number("span", default=defaults.span, above_zero=True, at_most=1.0)),
            pareto=_pareto(keys.section("pareto", required=("measure", "sense", "epsilons"), optional=()))
            if "pareto" in search else None,
        )


def _pareto(keys: "_Keys") -> ParetoSettings:
    epsilons = keys.values.get("epsilons")
    if not isinstance(epsilons, (list, tuple)) or not epsilons:
        raise ValueError(f"{keys.path}.epsilons: expected a non-empty list of numbers, got {epsilons!r}")
    items = _Keys({str(k): v for k, v in enumerate(epsilons)}, f"{keys.path}.epsilons", (), ())
    measure = keys.values["measure"]
    if not isinstance(measure, str) or not measure:
        raise ValueError(f"{keys.path}.measure: expected a measure name, got {measure!r}")
    return ParetoSettings(measure, keys.choice("sense", ("min", "max"), None),
                          tuple(items.number(str(k)) for k in range(len(epsilons))))


class _Keys:
    """The values of one mapping of the settings, each read with its key path for the refusal."""

    def __init__(self, values, path: str, required: tuple[str, ...], optional: tuple[str, ...]):
        if not isinstance(values, Mapping):
            raise ValueError(f"{path}: expected a mapping, got {values!r}")
        self.values, self.path = values, path
        if required or optional:
            unknown = sorted(set(map(str, values)) - set(required) - set(optional))
            if unknown:
                raise ValueError(f"{path}.{unknown[0]}: unknown key; expected one of {', '.join(required + optional)}")
        missing = [k for k in required if k not in values]
        if missing:
            raise ValueError(f"{path}.{missing[0]}: missing")

    def section(self, key: str, required: tuple[str, ...], optional: tuple[str, ...]) -> "_Keys":
        return _Keys(self.values.get(key, {}), f"{self.path}.{key}", required, optional)

    def integer(self, key: str, minimum: int, default: int | None = None) -> int:
        value = self.values.get(key, default)
        if isinstance(value, bool) or not isinstance(value, int) or value < minimum:
            raise ValueError(f"{self.path}.{key}: expected an integer >= {minimum}, got {value!r}")
        return value

    def number(self, key: str, default: float | None = None, above_zero: bool = False,
               at_most: float = math.inf) -> float:
        value = self.values.get(key, default)
        real = not isinstance(value, bool) and isinstance(value, (int, float)) and math.isfinite(value)
        if not real or (above_zero and not 0 < value <= at_most):
            expected = f"a number in (0, {at_most:g}]" if above_zero else "a finite number"
            raise ValueError(f"{self.path}.{key}: expected {expected}, got {value!r}")
        return float(value)

    def choice(self, key: str, choices: tuple[str, ...], default: str | None) -> str:
        value = self.values.get(key, default)
        if value not in choices:
            raise ValueError(f"{self.path}.{key}: expected one of {', '.join(choices)}, got {value!r}")
        return value

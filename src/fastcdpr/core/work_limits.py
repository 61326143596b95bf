"""Work sizes and the limits a computation must stay in, estimated before it allocates.

A :class:`Estimate` is the work of one computation: its parts, each a product of
:class:`Factor` counts (poses, cable subsets, ...) with a CPU cost and the bytes held per unit.
The core uses it to refuse a wrench-set computation that would pass :data:`LIBRARY_LIMITS`
(:func:`check_margins_work`); the workflow estimates every rule with the same types
(:mod:`fastcdpr.workflow.work_estimate`). Costs measured as the workflow's are (peak RSS and CPU
time of runs at the shipped config and enlarged ones, 2-core machine, 2026-12).
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from dataclasses import dataclass, replace

GIB = 1024**3
MIB = 1024**2
BASE_MIB = 190.0  # a workflow script's Python with numpy, scipy, pandas, pyarrow (and matplotlib) loaded
BASE_S = 1.0  # its imports, CPU seconds

MARGIN_ENTRY_S = 1.0e-8  # one (pose, cable subset, complement cable) entry of method II (bench_margins_cables:
# 13 and 54 us per pose for 10 and 12 cables, 1260 and 5544 entries; 2-core machine, 2026-12)
MARGIN_ENTRY_B = 160.0  # bytes per entry of a block held at once (products, slacks, normals, the index tables)
MARGIN_PLAN_S = 4.0e-6  # method II's index tables, per entry of a pose, built once (Python; 3.3 us at 20 cables)
MARGIN_PLAN_B = 100.0  # bytes of those tables per entry (the minors' Python keys and the index arrays)
MARGIN_BLOCK_ENTRIES = 2048 * 56 * 3  # entries of one block of method II (2048 poses, 8 cables)


@dataclass(frozen=True)
class WorkLimits:
    """The limits of one computation: its estimated peak memory (GiB) and CPU time (hours)."""

    memory_gib: float = 4.0
    job_hours: float = 2.0

    @classmethod
    def of(cls, limits: "WorkLimits | Mapping[str, float] | None") -> "WorkLimits":
        """``limits`` as given to a library call: a WorkLimits, or a mapping of some of its
        fields (other keys ignored), the rest :data:`LIBRARY_LIMITS`'; None: LIBRARY_LIMITS."""
        if isinstance(limits, cls):
            return limits
        return replace(LIBRARY_LIMITS, **{k: v for k, v in (limits or {}).items() if k in cls.__dataclass_fields__})


LIBRARY_LIMITS = WorkLimits()  # the shipped config's limits, for a library call given none


@dataclass(frozen=True)
class Factor:
    """One factor of a work size: how many of ``what``, set by the config ``keys``."""

    what: str
    count: float
    keys: tuple[str, ...] = ()


@dataclass(frozen=True)
class Part:
    """One computation of a rule: the product of ``factors`` units (``unit``), each costing
    ``seconds_per_unit`` of CPU; ``held`` of them (default all) are in memory at once at
    ``bytes_per_unit`` each."""

    what: str
    factors: tuple[Factor, ...]
    unit: str
    seconds_per_unit: float = 0.0
    bytes_per_unit: float = 0.0
    held: float | None = None
    held_what: str = ""

    @property
    def count(self) -> float:
        return math.prod(f.count for f in self.factors)

    @property
    def seconds(self) -> float:
        return self.count * self.seconds_per_unit

    @property
    def bytes(self) -> float:
        return (self.count if self.held is None else self.held) * self.bytes_per_unit


@dataclass
class Estimate:
    """The work of one rule: its parts, how many jobs (e.g. one per tilt), per job."""

    rule: str
    parts: list[Part]
    jobs: int = 1
    jobs_keys: tuple[str, ...] = ()
    base_bytes: float = BASE_MIB * MIB

    @property
    def seconds(self) -> float:
        return BASE_S + sum(p.seconds for p in self.parts)

    @property
    def memory_bytes(self) -> float:
        return self.base_bytes + max((p.bytes for p in self.parts), default=0.0)

    def largest(self, by: str) -> Part:
        return max(self.parts, key=(lambda p: p.bytes) if by == "memory" else (lambda p: p.seconds))


def format_count(x: float) -> str:
    return f"{x:,.0f}" if x < 1e6 else f"{x:.2g}"


def format_bytes(b: float) -> str:
    return f"{b / GIB:.3g} GiB" if b >= 0.1 * GIB else f"{b / MIB:.0f} MiB"


def format_seconds(s: float) -> str:
    if s >= 3600:
        return f"{s / 3600:.3g} h"
    return f"{s / 60:.3g} min" if s >= 60 else f"{s:.2g} s"


class WorkLimitError(ValueError):
    """A computation that would pass the work-size limits, refused before it allocates."""


def margins_estimate(m: int, n: int, poses: int, poses_keys: tuple[str, ...] = (),
                     cables_keys: tuple[str, ...] = ()) -> Estimate:
    """The work of the wrench set by hyperplane shifting / method II (fastcdpr.core.wrench_sets)
    for ``poses`` poses of an ``m``-cable robot with ``n`` DOF: C(m, n-1) cable subsets (2 C
    facets) per pose, each with the m - n + 1 cables outside it, held a block at a time; the
    index tables (built once) are held beside the blocks (``base_bytes``). ``poses_keys`` and
    ``cables_keys`` are the config keys that set the poses and the cables, if any."""
    subsets, outside = math.comb(m, n - 1), m - n + 1
    entries = subsets * outside
    held = max(MARGIN_BLOCK_ENTRIES, entries) if poses > 0 else 0
    part = Part("the wrench set's facet pairs (method II)",
                (Factor("poses", poses, poses_keys), Factor(f"cable subsets C({m}, {n - 1})", subsets, cables_keys),
                 Factor("cables outside each", outside, cables_keys)),
                "entries", MARGIN_ENTRY_S, MARGIN_ENTRY_B, held=held, held_what="one block")  # fmt: skip
    plan = Part("its index tables (once)", (Factor("entries per pose", entries, cables_keys),), "entries", MARGIN_PLAN_S)
    return Estimate("margins", [part, plan], base_bytes=entries * MARGIN_PLAN_B)


def check_margins_work(m: int, n: int, poses: int, limits: WorkLimits | Mapping[str, float] | None = None) -> None:
    """Raise :class:`WorkLimitError` (naming the number of facets) when
    :func:`margins_estimate` passes ``limits`` (:meth:`WorkLimits.of`; default
    :data:`LIBRARY_LIMITS`, the shipped config's)."""
    limits = WorkLimits.of(limits)
    e = margins_estimate(m, n, poses)
    found = []
    if e.memory_bytes > limits.memory_gib * GIB:
        found.append(f"about {format_bytes(e.memory_bytes)} of memory > limits.memory_gib = {limits.memory_gib:g}")
    if e.seconds > limits.job_hours * 3600:
        found.append(f"about {format_seconds(e.seconds)} of CPU > limits.job_hours = {limits.job_hours:g}")
    if found:
        raise WorkLimitError(f"the available wrench set of {m} cables has {2 * math.comb(m, n - 1):,} facets "
                             f"(2 C({m}, {n - 1})) per pose; at {poses:,} poses: {' and '.join(found)} (estimated). "
                             f"Analyse a cable set of fewer cables, or raise the limits on purpose")


# --------------------------------------------------------------------------- grid sizes, figures

READ_ROW_B = 120.0  # bytes per row of a table that a figure or the scorecard reads back
READ_ROW_S = 5.0e-7
FIGURE_S = 0.6  # drawing and saving one figure


def n_arange(start: float, stop: float, step: float) -> int:
    """len(np.arange(start, stop, step))."""
    return max(0, math.ceil((stop - start) / step))


def bisections(span: float, tolerance: float) -> int:
    """Steps of fastcdpr.core.tilt_search._bisect from a bracket ``span`` to ``tolerance``."""
    return max(0, math.ceil(math.log2(max(span, tolerance) / tolerance)))


def read_back(rule: str, figure: str, what: str, factors: tuple[Factor, ...], row_bytes: float = READ_ROW_B,
               row_seconds: float = READ_ROW_S) -> Estimate:
    """One figure of a figure rule (workflow/rules/figures.smk): it reads a table back and
    draws it; the workflow's estimate joins the figures of one rule, made one after another in one job."""
    return Estimate(rule, [Part(f"{figure}: {what}", factors, "rows", row_seconds, row_bytes),
                           Part(f"{figure}: the drawing", (), "figure", FIGURE_S)])

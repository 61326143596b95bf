"""The fixed columns of the tables of a design search (runs, histories, optimum, check, broken,
stages, front, sweeps; ``step`` added to each table of a search run in steps). A parameter or a
measure of a design becomes a column of several of them, so it may be named as none of these
(:data:`RESERVED`) nor as another parameter or measure. (The pose map holds no parameter or
measure column: its columns cannot clash.)"""

from fastcdpr.core.pso import HISTORY_COLUMNS, RUN_COLUMNS

OPTIMUM_COLUMNS = ("point", "cost", "feasible", "violation", "broken")
CHECK_COLUMNS = ("points", "optimum_cost", "neighbour_cost", "improvement", "beaten")
BROKEN_COLUMNS = ("phase", "restart", "reason", "designs")
STAGE_COLUMNS = ("stage", "measure", "sense", "feasible", "optimum", "held_lower", "held_upper")
FRONT_COLUMNS = ("step", "epsilon", "feasible", "first", "second", "check_beaten", "non_dominated")
SWEEP_COLUMNS = ("design", "parameter", "value", "at_design", "cost", "broken")

RESERVED = frozenset(("step", *RUN_COLUMNS, *HISTORY_COLUMNS, *OPTIMUM_COLUMNS, *CHECK_COLUMNS, *BROKEN_COLUMNS,
                      *STAGE_COLUMNS, *FRONT_COLUMNS, *SWEEP_COLUMNS))


def reserved_refusal(name: str) -> str:
    """Why a parameter or measure may not be called ``name`` (a name of :data:`RESERVED`)."""
    return (f"{name!r} is the name of a fixed column of the search's tables; rename it "
            f"(reserved: {', '.join(sorted(RESERVED))})")

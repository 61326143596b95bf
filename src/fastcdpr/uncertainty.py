"""The plausible ranges of the INFERRED config values (config ``uncertainty:``) whose ends the
workflow reruns the studies at (rules uncertainty_*), for the scorecard's bands
(:func:`fastcdpr.scorecard.with_bands`)."""

import pandas as pd

from fastcdpr.studies.cdfp import FIT_KEYS, pairing_text

POINTS = ("low", "high")  # the two ends of every range


def range_end(bounds: list[float], point: str) -> float:
    """The ``point`` ("low" or "high") end of a [low, high] range from the config."""
    return float(bounds[POINTS.index(point)])


def profile_end_geometry(geometry: dict, profiles: pd.DataFrame, parameter: str, point: str, cost_ratio: float) -> dict:
    """The CDFP geometry at the ``point`` end of ``parameter``'s profile range: among the
    profile points of ``parameter`` (rule cdfp_geometry_profiles) whose fit cost is within
    ``cost_ratio`` x the best, the one with the lowest or highest value, with the other fitted
    parameters refitted there (the profile's geometry); the layout (anchor offset, pairing)
    stays that of ``geometry``."""
    mine = profiles[(profiles["parameter"] == parameter) & (profiles["cost_ratio"] <= cost_ratio)]
    if mine.empty:
        raise ValueError(f"no profile point of {parameter!r} within {cost_ratio} x the best cost")
    row = mine.loc[mine["value"].idxmin() if point == "low" else mine["value"].idxmax()]
    return geometry | {k: float(row[k]) for k in FIT_KEYS}


def fit_table(geometry: dict) -> pd.DataFrame:
    """A one-row table in the format of rule cdfp_geometry_fit's (its best geometry), which the
    CDFP rules read as the adopted geometry."""
    return pd.DataFrame([{**{k: v for k, v in geometry.items() if k != "pairing"},
                          "pairing": pairing_text(geometry["pairing"]), "best": True}])

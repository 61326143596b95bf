"""Tables of the UFM study (papers/000): tilt limits and their PSO counterparts."""

import numpy as np
import pandas as pd

from fastcdpr.logs import progress
from fastcdpr.mechanisms.ufm import N_CABLES, UFM, pose_margins
from fastcdpr.optimize import PSOSettings
from fastcdpr.workspace import tilt_limit_pso, tilt_limits


def azimuth_grid_deg(step_deg: float) -> np.ndarray:
    """Azimuths 0..360 deg inclusive (360 repeats 0, as in the paper's Fig. 4)."""
    return np.arange(0.0, 360.0 + step_deg / 2, step_deg)


def phimax_table(ufm: UFM, search: dict) -> pd.DataFrame:
    """phi_max(theta) by exact search (both definitions, with the binding cable and bound)
    and by PSO on eq (14) at every ``search['pso']['azimuth_every_deg']``."""
    theta_deg = azimuth_grid_deg(search["azimuth_step_deg"])
    margins = lambda theta, phi: pose_margins(ufm, theta, phi)  # noqa: E731
    upper = np.radians(search["tilt_upper_deg"])
    limits = tilt_limits(
        margins, np.radians(theta_deg), upper, np.radians(search["scan_step_deg"]), np.radians(search["tolerance_deg"])
    )
    bound = np.where(limits.binding < 0, None, np.where(limits.binding < N_CABLES, "lower", "upper"))
    cable = pd.array(np.where(limits.binding < 0, 0, limits.binding % N_CABLES + 1), dtype="Int64")
    cable[limits.binding < 0] = pd.NA

    pso = search["pso"]
    settings = PSOSettings.from_config(pso)
    phi_pso = np.full(theta_deg.size, np.nan)
    on_pso_grid = np.isclose(np.mod(theta_deg, pso["azimuth_every_deg"]), 0.0) | np.isclose(
        np.mod(theta_deg, pso["azimuth_every_deg"]), pso["azimuth_every_deg"]
    )
    for k in progress(np.flatnonzero(on_pso_grid), "PSO on eq (14)"):
        phi_pso[k] = tilt_limit_pso(margins, np.radians(theta_deg[k]), upper, settings)

    return pd.DataFrame(
        {
            "theta_deg": theta_deg,
            "phi_max_deg": np.degrees(limits.largest),
            "phi_max_connected_deg": np.degrees(limits.connected),
            "binding_cable": cable,
            "binding_bound": pd.array(bound, dtype="string"),
            "phi_max_pso_deg": np.degrees(phi_pso),
        }
    )

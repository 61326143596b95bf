"""Figures of the UFM study (papers/000), drawn from the Parquet results only."""

import numpy as np
import pandas as pd
from matplotlib.figure import Figure

from fastcdpr.plotting.style import figure


def fig04_phimax(frame: pd.DataFrame) -> Figure:
    """Fig. 4: phi_max against azimuth (polar), exact search and PSO, phi_Max marked."""
    fig, ax = figure("polar", subplot_kw={"projection": "polar"})
    theta = np.radians(frame["theta_deg"])
    ax.plot(theta, frame["phi_max_deg"], color="C0", label="exact search: largest feasible tilt")
    if not np.allclose(frame["phi_max_deg"], frame["phi_max_connected_deg"], equal_nan=True):
        ax.plot(theta, frame["phi_max_connected_deg"], "--", color="C2", label="end of interval from 0")
    pso = frame.dropna(subset=["phi_max_pso_deg"])
    ax.plot(np.radians(pso["theta_deg"]), pso["phi_max_pso_deg"], "o", ms=3.5, mfc="none", color="C1", label="PSO on eq. (14)")
    k = int(frame["phi_max_deg"].idxmin())
    low = frame.loc[k]
    ax.plot(np.radians(frame["theta_deg"]), np.full(len(frame), low["phi_max_deg"]), ":", color="C3", lw=1)
    ax.plot(np.radians(low["theta_deg"]), low["phi_max_deg"], "*", ms=11, color="C3",
            label=f"phi_Max = {low['phi_max_deg']:.2f} deg at theta = {low['theta_deg']:.0f} deg")
    ax.set_rlim(0, np.ceil(frame["phi_max_deg"].max() / 10) * 10)
    ax.set_rlabel_position(22.5)
    ax.set_title("phi_max(theta), preliminary design (deg)")
    ax.legend(loc="upper center", bbox_to_anchor=(0.5, -0.06), ncol=1)
    return fig

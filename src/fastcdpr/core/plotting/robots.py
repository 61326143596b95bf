"""Figures of the any-robot analyses, drawn from the Parquet results only."""

import numpy as np
import pandas as pd
from matplotlib.figure import Figure

from fastcdpr.core.plotting.style import figure

PANELS = 4  # z levels shown (evenly chosen among the grid's)


def workspace_fmi(margins: pd.DataFrame, name: str) -> Figure:
    """FMI (kN) over x-y at up to four heights; poses outside the wrench-feasible workspace
    left white."""
    levels = np.unique(margins["z_m"].to_numpy())
    shown = levels[np.unique(np.linspace(0, len(levels) - 1, min(PANELS, len(levels))).round().astype(int))]
    fig, axes = figure("wide", nrows=1, ncols=len(shown), squeeze=False, sharey=True)
    vmax = max(float(margins.loc[margins["feasible"], "fmi_N"].max() / 1e3), 1e-9) if margins["feasible"].any() else 1.0
    for ax, z in zip(axes[0], shown):
        f = margins[margins["z_m"] == z].sort_values(["x_m", "y_m"])
        xs, ys = np.unique(f["x_m"]), np.unique(f["y_m"])
        fmi = np.where(f["feasible"], f["fmi_N"] / 1e3, np.nan).reshape(len(xs), len(ys))
        mesh = ax.pcolormesh(xs, ys, fmi.T, vmin=0.0, vmax=vmax, shading="nearest")
        ax.set_title(f"z = {z:g} m ({np.isfinite(fmi).mean():.0%} feasible)")
        ax.set_xlabel("x (m)")
        ax.set_aspect("equal")
        ax.grid(False)
    axes[0, 0].set_ylabel("y (m)")
    fig.colorbar(mesh, ax=axes[0].tolist(), label="FMI (kN)", shrink=0.8)
    fig.suptitle(f"{name}: wrench-feasible workspace and force margin")
    return fig

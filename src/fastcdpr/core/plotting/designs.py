"""Figures of a design search (fastcdpr.core.design), drawn from its Parquet tables only."""

import numpy as np
import pandas as pd
from matplotlib.figure import Figure

from fastcdpr.core.plotting.style import figure, panels


def convergence(histories: pd.DataFrame, name: str) -> Figure:
    """The best cost after each PSO iteration, one line per restart of each step (a
    lexicographic stage, a Pareto epsilon; lower is better: a goal to maximise enters the cost
    negated, each goal scaled by its spread)."""
    fig, ax = figure("single")
    steps = histories["step"].nunique() if "step" in histories else 1
    for key, h in histories.groupby(["step", "restart"] if "step" in histories else ["restart"]):
        label = f"step {key[0]}, restart {key[-1]}" if steps > 1 else f"restart {key[-1]}"
        ax.plot(h["iteration"], h["best_cost"], label=label)
    ax.set_xlabel("PSO iteration")
    ax.set_ylabel("best cost (normalised, lower is better)")
    ax.legend(fontsize="small", ncols=2 if len(ax.lines) > 6 else 1)
    ax.set_title(f"{name}: convergence" + (f" ({steps} steps, each its own cost)" if steps > 1 else ""))
    return fig


def objective_map(sweeps: pd.DataFrame, measure: str, name: str) -> Figure:
    """``measure`` as each parameter sweeps its bounds, the others held at the initial design and
    at the optimised one (each design's own value marked); broken designs left out."""
    parameters = list(dict.fromkeys(sweeps["parameter"]))
    fig, axes = panels(parameters, nrows=1 if len(parameters) <= 3 else 2)
    for ax, parameter, letter in axes:
        for design, s in sweeps[sweeps["parameter"] == parameter].groupby("design", sort=False):
            s = s.sort_values("value")
            y = np.where(s["broken"] == "", s[measure], np.nan)
            line, = ax.plot(s["value"], y, label=design)
            own = s["at_design"].to_numpy()
            ax.plot(s["value"][own], y[own], "o", color=line.get_color())
        ax.set_xlabel(parameter)
        ax.set_ylabel(measure)
        ax.set_title(f"{letter} {parameter}")
    axes[0][0].legend(fontsize="small")
    fig.suptitle(f"{name}: {measure} about the initial and the optimised design")
    return fig


def pose_map(poses: pd.DataFrame, name: str) -> Figure:
    """The FMI (kN) over the task, the initial design beside the optimised one on one colour
    scale, the wrench-feasible boundary (FMI = 0) drawn: an angles task as tilt against
    azimuth; a pose task as x-y, each cell the smallest FMI over the task's heights there."""
    angles = "azimuth_deg" in poses
    x, y = ("azimuth_deg", "tilt_deg") if angles else ("x_m", "y_m")
    designs = list(dict.fromkeys(poses["design"]))
    fig, axes = figure("wide", nrows=1, ncols=len(designs), squeeze=False, sharey=True)
    worst = poses.groupby(["design", x, y], sort=True)[["fmi_N", "feasible"]].agg({"fmi_N": "min", "feasible": "all"})
    fmi = worst["fmi_N"] / 1e3
    vmin, vmax = float(np.nanmin(fmi)), float(np.nanmax(fmi))
    for ax, design in zip(axes[0], designs):
        grid = fmi.loc[design].unstack(y)  # rows: x values, columns: y values
        mesh = ax.pcolormesh(grid.index, grid.columns, grid.to_numpy().T, vmin=vmin, vmax=vmax, shading="nearest")
        if vmin < 0.0 < vmax:
            ax.contour(grid.index, grid.columns, grid.to_numpy().T, levels=[0.0], colors="white", linewidths=1.2)
        share = poses.loc[poses["design"] == design, "feasible"].mean()
        least = poses.loc[poses["design"] == design, "fmi_N"].min() / 1e3
        ax.set_title(f"{design}: {share:.0%} of poses feasible, min FMI {least:.3g} kN")
        ax.set_xlabel("direction angle (deg)" if angles else "x (m)")
        ax.grid(False)
        if not angles:
            ax.set_aspect("equal")
    axes[0, 0].set_ylabel("zenith angle (deg)" if angles else "y (m)")
    fig.colorbar(mesh, ax=axes[0].tolist(), label="FMI (kN)" if angles else "smallest FMI over z (kN)", shrink=0.8)
    fig.suptitle(f"{name}: force margin over the task, initial and optimised design")
    return fig


def pareto_front(front: pd.DataFrame, first: str, second: str, name: str) -> Figure:
    """The epsilon-constraint sweep: the first objective's measure ``first`` against the second
    ``second`` at each epsilon's optimum, the non-dominated points joined, the dominated and
    the infeasible ones marked apart, each epsilon's bound drawn."""
    fig, ax = figure("single")
    f = front.sort_values("second")
    keep, feasible = f["non_dominated"].to_numpy(bool), f["feasible"].to_numpy(bool)
    ax.plot(f["second"][keep], f[first][keep], "o-", label="non-dominated")
    ax.plot(f["second"][~keep & feasible], f[first][~keep & feasible], "s", label="dominated")
    ax.plot(f["second"][~feasible], f[first][~feasible], "x", color="grey", label="infeasible (bound missed)")
    for k, epsilon in enumerate(f["epsilon"]):
        ax.axvline(epsilon, color="grey", lw=0.6, ls=":", label="epsilon bounds" if k == 0 else None)
    ax.set_xlabel(second)
    ax.set_ylabel(first)
    ax.legend(fontsize="small")
    ax.set_title(f"{name}: Pareto front ({first} against {second})")
    return fig

"""Figures of the UFM study (Wang, Zhang et al., the upgraded feed mechanism), drawn from the
Parquet results only."""

import numpy as np
import pandas as pd
from matplotlib import colormaps
from matplotlib.cm import ScalarMappable
from matplotlib.colors import Normalize
from matplotlib.figure import Figure
from matplotlib.ticker import MaxNLocator

from fastcdpr.core import ties
from fastcdpr.core.plotting.style import figure, limits_3d, panels, polar_axes


def fig04_phimax(frame: pd.DataFrame) -> Figure:
    """Fig. 4: phi_max against azimuth (polar), exact search and PSO, phi_Max marked."""
    fig, ax = figure("polar", subplot_kw={"projection": "polar"})
    theta = np.radians(frame["theta_deg"])
    ax.plot(theta, frame["phi_max_deg"], color="C0", label="exact search: largest feasible tilt")
    if not np.allclose(frame["phi_max_deg"], frame["phi_max_connected_deg"], equal_nan=True):
        ax.plot(theta, frame["phi_max_connected_deg"], "--", color="C2", label="end of interval from 0")
    pso = frame.dropna(subset=["phi_max_pso_deg"])
    ax.plot(np.radians(pso["theta_deg"]), pso["phi_max_pso_deg"], "o", ms=3.5, mfc="none", color="C1", label="PSO on eq. (14)")
    k = ties.idxmin(frame["phi_max_deg"])
    low = frame.loc[k]
    ax.plot(np.radians(frame["theta_deg"]), np.full(len(frame), low["phi_max_deg"]), ":", color="C3", lw=1)
    ax.plot(np.radians(low["theta_deg"]), low["phi_max_deg"], "*", ms=11, color="C3",
            label=f"phi_Max = {low['phi_max_deg']:.2f} deg at theta = {low['theta_deg']:.0f} deg")
    polar_axes(ax, "phi_max (deg)", rmax=np.ceil(frame["phi_max_deg"].max() / 10) * 10)
    ax.set_title("phi_max(theta), preliminary design (deg)")
    ax.legend(loc="upper center", bbox_to_anchor=(0.5, -0.06), ncol=1)
    return fig


def fig05_sensitivity(frame: pd.DataFrame) -> Figure:
    """Fig. 5: phi_Max against each parameter, others at the preliminary design."""
    fig, grid = panels(list(dict.fromkeys(frame["parameter"])))
    for ax, name, letter in grid:
        f = frame[frame["parameter"] == name]
        ax.plot(f["value_m"], f["phi_Max_deg"], "-o", ms=2.5, label="largest feasible tilt")
        if not np.allclose(f["phi_Max_deg"], f["phi_Max_connected_deg"]):
            ax.plot(f["value_m"], f["phi_Max_connected_deg"], "--", color="C2", label="end of interval from 0")
        ax.set_xlabel(f"{name} (m)")
        ax.set_ylabel("phi_Max (deg)")
        ax.set_title(f"{letter} only {name} changed")
    grid[0][0].legend()
    return fig


def fig06_tensions(frame: pd.DataFrame, bounds_N: tuple[float, float], design: str = "paper") -> Figure:
    """Fig. 6: tension of each cable (mg) over theta x phi; cells out of bounds hatched."""
    f = frame[frame["design"] == design]
    theta = np.unique(f["theta_deg"])
    phi = np.unique(f["phi_deg"])
    fig, axes = figure("grid", nrows=2, ncols=3, sharex=True, sharey=True)
    t_mg = f["tension_mg"].to_numpy()
    levels = np.linspace(np.floor(t_mg.min() * 20) / 20, np.ceil(t_mg.max() * 20) / 20, 21)
    scale = f["tension_N"].iloc[0] / f["tension_mg"].iloc[0]
    for k, ax in enumerate(axes.ravel()):
        c = f[f["cable"] == k + 1].sort_values(["theta_deg", "phi_deg"])
        grid = c["tension_mg"].to_numpy().reshape(theta.size, phi.size).T
        image = ax.contourf(theta, phi, grid, levels=levels)
        out = ~c["within_bounds"].to_numpy().reshape(theta.size, phi.size).T
        if out.any():
            ax.contourf(theta, phi, out.astype(float), levels=[0.5, 1.5], colors="none", hatches=["////"])
            ax.contour(theta, phi, grid, levels=[b / scale for b in bounds_N], colors="red", linewidths=0.8)
        ax.set_title(f"({'abcdef'[k]}) T_{k + 1}, out of bounds: {out.sum()} cells")
        ax.set_xticks(np.arange(0, 361, 90))
    for ax in axes[-1]:
        ax.set_xlabel("theta (deg)")
    for ax in axes[:, 0]:
        ax.set_ylabel("phi (deg)")
    fig.colorbar(image, ax=axes, label="tension (mg)", shrink=0.8)
    return fig


def fig_mass_scan(scan: pd.DataFrame, ranges: pd.DataFrame, config_mass_kg: float, workspace_phi_deg: float) -> Figure:
    """phi_Max against platform mass for each design (both readings), the mass ranges in
    which the tensions stay in bounds on phi in [0, ``workspace_phi_deg``] shaded, the
    config's mass marked."""
    fig, ax = figure("single")
    for k, (name, f) in enumerate(scan.groupby("design", sort=False)):
        ax.plot(f["mass_kg"], f["phi_Max_deg"], "-", color=f"C{k}", label=f"{name}: largest feasible tilt")
        ax.plot(f["mass_kg"], f["phi_Max_connected_deg"], "--", color=f"C{k}", label=f"{name}: end of interval from 0")
        for r in ranges[ranges["design"] == name].itertuples():
            ax.axvspan(r.in_bounds_from_kg, r.in_bounds_to_kg, color=f"C{k}", alpha=0.12, lw=0)
    ax.axvline(config_mass_kg, color="k", lw=0.8, ls=":", label=f"config mass {config_mass_kg:.0f} kg")
    ax.set_xlabel("platform mass (kg)")
    ax.set_ylabel("phi_Max (deg)")
    ax.set_title(f"phi_Max against mass; shaded: all tensions in bounds for phi in [0, {workspace_phi_deg:g}] deg")
    ax.legend(loc="lower left")
    return fig


METHOD_STYLE = {"paper": ("o-", "C0", "increment method (paper), seeded"),
                "worst_case": ("-", "C3", "exact worst case (all directions)"),
                "first_order": (":", "C2", "first-order worst case")}


def fig_disturbance(frame: pd.DataFrame, phi_deg: float) -> Figure:
    """The layout of Figs. 7/8 (the paper's tilts 30 and 50 deg) at tilt ``phi_deg``: (a) the
    maximum disturbance force norm against azimuth (polar) by the paper's method and the exact
    worst case, (b) the minimum undisturbed tension."""
    f = frame[np.isclose(frame["phi_deg"], phi_deg)]
    fig, axes = figure("wide", ncols=2, subplot_kw={"projection": "polar"})
    for method, (style, color, label) in METHOD_STYLE.items():
        m = f[f["method"] == method].sort_values("theta_deg")
        theta = np.radians(np.append(m["theta_deg"], m["theta_deg"].iloc[0]))
        axes[0].plot(theta, np.append(m["norm_F_mg"], m["norm_F_mg"].iloc[0]), style, color=color, ms=3, label=label)
    m = f[f["method"] == "paper"].sort_values("theta_deg")
    theta = np.radians(np.append(m["theta_deg"], m["theta_deg"].iloc[0]))
    axes[1].plot(theta, np.append(m["min_tension_mg"], m["min_tension_mg"].iloc[0]), "o-", ms=3, color="C1")
    axes[0].set_title(f"(a) ||F|| of the maximum disturbance (mg), phi = {phi_deg:g} deg")
    axes[1].set_title(f"(b) minimum undisturbed tension (mg), phi = {phi_deg:g} deg")
    axes[0].legend(loc="upper center", bbox_to_anchor=(0.5, -0.08))
    polar_axes(axes[0], "||F|| (mg)")
    polar_axes(axes[1], "minimum tension (mg)")
    return fig


def _azimuth_labels(ax, f: pd.DataFrame, every_deg: float = 30.0, min_gap_deg: float = 12.0) -> None:
    """Label the xy force segments of ``f`` with theta every ``every_deg``, each placed beyond
    the data along its segment's direction and left out when within ``min_gap_deg`` of the
    direction of a label already placed (so no two labels overlap)."""
    xy = f[["force_x_mg", "force_y_mg"]].to_numpy(float)
    radius = 1.12 * np.linalg.norm(xy, axis=1).max()
    placed: list[float] = []
    for r, (x, y) in zip(f.itertuples(), xy):
        if not np.isclose(np.mod(r.theta_deg + 1e-9, every_deg), 0.0, atol=1e-6):
            continue
        angle = np.degrees(np.arctan2(y, x))
        if any(abs((angle - a + 180.0) % 360.0 - 180.0) < min_gap_deg for a in placed):
            continue
        placed.append(angle)
        px, py = radius * np.cos(np.radians(angle)), radius * np.sin(np.radians(angle))
        ax.annotate(f"{r.theta_deg:.0f}", (px, py), fontsize=6, ha="center", va="center")
    ax.set_xlim(-1.25 * radius, 1.25 * radius)
    ax.set_ylim(-1.25 * radius, 1.25 * radius)


def fig09_critical_wrenches(frame: pd.DataFrame, phi_deg: float) -> Figure:
    """Fig. 9 (the paper's tilt 50 deg) at tilt ``phi_deg``: the critical disturbance forces (a)
    and moments (b) as segments from the origin coloured by theta (colour bar), and the xy
    projection of the forces (c) labelled with theta; paper's method solid, exact worst case faint."""
    f = frame[np.isclose(frame["phi_deg"], phi_deg)]
    fig = figure("wide")[0]
    fig.clf()
    grid = fig.add_gridspec(1, 3, width_ratios=[1.0, 1.0, 0.9], wspace=0.12)
    axes = [fig.add_subplot(grid[0], projection="3d"), fig.add_subplot(grid[1], projection="3d"), fig.add_subplot(grid[2])]
    cmap, norm = colormaps["twilight"], Normalize(0.0, 360.0)
    for method, alpha in (("paper", 1.0), ("worst_case", 0.35)):
        m = f[f["method"] == method].sort_values("theta_deg")
        for r in m.itertuples():
            c = cmap(norm(r.theta_deg))
            axes[0].plot([0, r.force_x_mg], [0, r.force_y_mg], [0, r.force_z_mg], color=c, alpha=alpha, lw=1)
            axes[1].plot([0, r.moment_x_mg_m], [0, r.moment_y_mg_m], [0, r.moment_z_mg_m], color=c, alpha=alpha, lw=1)
            axes[2].plot([0, r.force_x_mg], [0, r.force_y_mg], color=c, alpha=alpha, lw=1)
    _azimuth_labels(axes[2], f[f["method"] == "paper"].sort_values("theta_deg"))
    shown = f[f["method"].isin(["paper", "worst_case"])]
    for ax, cols in zip(axes[:2], (["force_x_mg", "force_y_mg", "force_z_mg"], ["moment_x_mg_m", "moment_y_mg_m", "moment_z_mg_m"])):
        limits_3d(ax, np.vstack([np.zeros(3), shown[cols].to_numpy(float)]))
        ax.set_box_aspect(None, zoom=0.8)  # room for the three axis labels inside the panel
        for axis in (ax.xaxis, ax.yaxis, ax.zaxis):
            axis.set_major_locator(MaxNLocator(4))
        ax.tick_params(labelsize=7, pad=0)
    for ax, (symbol, unit) in zip(axes, (("F", "mg"), ("M", "mg m"), ("F", "mg"))):
        ax.set_xlabel(f"{symbol}_x ({unit})")
        ax.set_ylabel(f"{symbol}_y ({unit})")
        if ax.name == "3d":
            ax.set_zlabel(f"{symbol}_z ({unit})")
    for ax, title in zip(axes, ["(a) forces", "(b) moments", "(c) forces, xy projection"]):
        ax.set_title(title)
    axes[2].set_aspect("equal")
    fig.colorbar(ScalarMappable(norm, cmap), ax=axes, label="azimuth theta (deg)", shrink=0.7,
                 ticks=np.arange(0.0, 361.0, 60.0))
    fig.suptitle(f"Critical disturbance wrenches at phi = {phi_deg:g} deg: paper's method (solid), "
                 "exact worst case (faint)", fontsize=9)
    return fig

"""Figures of the aas study, drawn from the Parquet results only.

Paper: J.-N. Yin, P. Jiang, R. Yao, "An approximately analytical solution method for the
cable-driven parallel robot in FAST", Research in Astronomy and Astrophysics 21 (2021).
"""

import numpy as np
import pandas as pd
from matplotlib.figure import Figure

from fastcdpr.core import ties
from fastcdpr.core.plotting.style import figure, polar_axes
from fastcdpr.papers.aas.study import r_squared

COLOURS = [f"C{i}" for i in range(6)]


def fig05_force_vs_length(frame: pd.DataFrame) -> Figure:
    """Fig. 5: F_l and F_z at the lower end of each cable against s_0 / k."""
    fig, (left, right) = figure("wide", ncols=2)
    for cable, part in frame.groupby("cable"):
        c = COLOURS[int(cable) - 1]
        left.plot(part["s0_factor"], part["horizontal_force_kN"], color=c, label=f"cable {cable}")
        right.plot(part["s0_factor"], part["vertical_force_kN"], color=c, label=f"cable {cable}")
    for ax, what in ((left, "F_l, horizontal (kN)"), (right, "F_z, vertical (kN; < 0: downwards)")):
        ax.set_xlabel("unstrained length s_0 / chord k")
        ax.set_ylabel(what)
    left.set_title("F_l against s_0")
    right.set_title("F_z against s_0")
    left.legend(ncol=2)
    return fig


def fig06_fz_vs_fl(frame: pd.DataFrame) -> Figure:
    """Fig. 6: F_z against F_l over the s_0 range, with the AAS line of eq. (19) and R^2."""
    fig, ax = figure("single")
    for cable, part in frame.groupby("cable"):
        c = COLOURS[int(cable) - 1]
        fl, fz = part["horizontal_force_kN"].to_numpy(), part["vertical_force_kN"].to_numpy()
        r2 = float(r_squared(fl, fz))
        ax.plot(fl, fz, color=c, label=f"cable {cable}: 1 - R^2 = {1 - r2:.1e}")
        a, b = part["aas_a"].iloc[0], part["aas_b_kN"].iloc[0]
        ax.plot(fl, a * fl + b, ":", color="k", lw=0.8)
    ax.plot([], [], ":", color="k", lw=0.8, label="AAS line F_z = a F_l + b, eq. (19)")
    ax.set_xlabel("F_l, horizontal (kN)")
    ax.set_ylabel("F_z, vertical (kN)")
    ax.set_title("F_z against F_l")
    ax.legend()
    return fig


def fig_trajectory(frame: pd.DataFrame, case: str, title: str) -> Figure:
    """Figs. 9-10: the six cable forces along a trajectory by both methods (fitted attitude),
    and the relative error AAS vs iteration."""
    fig, (left, right) = figure("wide", ncols=2)
    part = frame[(frame["case"] == case) & (frame["attitude"] == "fitted")]
    for cable, cab in part.groupby("cable"):
        c = COLOURS[int(cable) - 1]
        it = cab[cab["method"] == "iteration"].sort_values("node")
        aas = cab[cab["method"] == "aas"].sort_values("node")
        left.plot(it["distance_m"], it["force_kN"], color=c, label=f"cable {cable}")
        left.plot(aas["distance_m"], aas["force_kN"], "o", ms=2.2, mfc="none", color=c)
        rel = 100.0 * (aas["force_kN"].to_numpy() - it["force_kN"].to_numpy()) / it["force_kN"].to_numpy()
        right.plot(it["distance_m"], rel, color=c, label=f"cable {cable}")
    left.plot([], [], "-", color="k", label="iteration")
    left.plot([], [], "o", ms=2.2, mfc="none", color="k", label="AAS")
    left.set_xlabel("distance travelled (m)")
    left.set_ylabel("cable force at the lower end (kN)")
    left.set_title(title)
    fig.legend(*left.get_legend_handles_labels(), loc="outside lower center", ncol=8)
    right.set_xlabel("distance travelled (m)")
    right.set_ylabel("(AAS - iteration) / iteration (%)")
    right.set_title("relative error of AAS")
    return fig


def fig09_line(frame: pd.DataFrame) -> Figure:
    """Fig. 9: straight line G1 -> G2."""
    return fig_trajectory(frame, "line", "straight line G1 -> G2, 101 nodes")


def fig10_circle(frame: pd.DataFrame) -> Figure:
    """Fig. 10: half circle G1 -> G2."""
    return fig_trajectory(frame, "circle", "half circle G1 -> G2, 101 nodes")


def linearity_map(frame: pd.DataFrame) -> Figure:
    """Map of log10(1 - R^2) of F_z vs F_l (worst of the six cables) over the focal surface,
    one polar panel per s_0 range (azimuth around, zenith angle outwards)."""
    ranges = list(dict.fromkeys(frame["s0_range"]))
    fig, axes = figure("wide", ncols=len(ranges), subplot_kw={"projection": "polar"})
    axes = np.atleast_1d(axes)
    for ax, name in zip(axes, ranges):
        part = frame[frame["s0_range"] == name]
        worst = part.groupby(["zenith_deg", "azimuth_deg"])["one_minus_r_squared"].max().unstack("azimuth_deg")
        zen = worst.index.to_numpy()
        az = worst.columns.to_numpy()
        # cell edges: azimuth closed around the circle, zenith from 0 outwards
        az_step = az[1] - az[0] if az.size > 1 else 360.0
        az_edges = np.radians(np.append(az - az_step / 2, az[-1] + az_step / 2))
        z_step = zen[1] - zen[0] if zen.size > 1 else 1.0
        z_edges = np.clip(np.append(zen - z_step / 2, zen[-1] + z_step / 2), 0.0, None)
        values = np.log10(worst.to_numpy())
        mesh = ax.pcolormesh(az_edges, z_edges, values, shading="flat")
        lo, hi = part["s0_factor_min"].iloc[0], part["s0_factor_max"].iloc[0]
        k = ties.idxmax(part["one_minus_r_squared"])
        ax.plot(np.radians(part.loc[k, "azimuth_deg"]), part.loc[k, "zenith_deg"], "*", color="r", ms=10,
                clip_on=False, zorder=10)  # on the rim, not clipped
        ax.set_title(f"s_0 in [{lo:g}k, {hi:g}k]: min R^2 = {part['r_squared'].min():.10f}\n(star: minimum)")
        polar_axes(ax, "zenith (deg)", "azimuth (deg)")
        fig.colorbar(mesh, ax=ax, shrink=0.8, label="log10(1 - R^2), worst cable")
    return fig

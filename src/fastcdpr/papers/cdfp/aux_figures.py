"""Figures of the cdfp study with auxiliary branches and of its sec. 5 simulations, drawn from
the Parquet results only (Figs. 8, 12, 14, 15, 16, the Davenport fit, the wind ensemble)."""

import numpy as np
import pandas as pd
from matplotlib.figure import Figure
from mpl_toolkits.mplot3d.art3d import Poly3DCollection

from fastcdpr.core import ties
from fastcdpr.papers.cdfp.figures import PLANAR_AXES, label_3d, polygon_patches, polar_map
from fastcdpr.core.plotting.style import figure, limits_3d

SCHEME_LABELS = {0: "no branch", 1: "one branch", 3: "three branches"}


# --------------------------------------------------------------------------- polar maps (Figs. 12, 14)


def _polar_map(fig, ax, f: pd.DataFrame, col: str, name: str, unit: str, clip0: bool = True, cmap=None):
    """``col`` of the branch rows ``f`` as the cdfp polar map; poses where the optimiser
    missed the MMI target hatched."""
    f = f.sort_values(["theta_deg", "zenith_deg"])
    theta, zenith = np.unique(f["theta_deg"]), np.unique(f["zenith_deg"])
    shape = (theta.size, zenith.size)
    missed = ~f["optimum_feasible"].to_numpy(bool).reshape(shape)
    polar_map(fig, ax, theta, zenith, f[col].to_numpy(float).reshape(shape), name, unit, missed, clip0, cmap)


def _branch_rows(frame: pd.DataFrame, branches: int, optimizer: str) -> pd.DataFrame:
    return frame[(frame["branches"] == branches) & (frame["optimizer"] == optimizer)]


def fig12_one_branch(frame: pd.DataFrame) -> Figure:
    """Fig. 12: (a) FMI (mg), (b) MMI (mgr) and (c) the optimal force (kN, positive
    downward) of one UPS branch over direction x zenith (exact optimum)."""
    f = _branch_rows(frame, 1, "exact")
    fig, axes = figure("wide", ncols=3, subplot_kw={"projection": "polar"})
    fig.get_layout_engine().set(wspace=0.12)  # room for each disc's colour bar
    _polar_map(fig, axes[0], f, "fmi_mg", "FMI", "mg")
    _polar_map(fig, axes[1], f, "mmi_mgr", "MMI", "mgr")
    _polar_map(fig, axes[2], f, "force1_kN", "branch force", "kN", clip0=False, cmap="coolwarm")
    axes[0].set_title("(a) FMI, one branch", pad=14)
    axes[1].set_title("(b) MMI, one branch", pad=14)
    axes[2].set_title("(c) branch force (+ downward)", pad=14)
    return fig


def fig14_three_branches(frame: pd.DataFrame, mmi_target_mgr: float) -> Figure:
    """Fig. 14: (a) FMI, (b) MMI, (c) the force of branch 1 with three branches (exact LP)
    over direction x zenith; (d) FMI and MMI over direction at the largest zenith by the LP and
    by the paper's penalty formulation solved locally (SLSQP, as fmincon), with the MMI
    constraint ``mmi_target_mgr`` (cdfp.auxiliary.mmi_min_mgr)."""
    f = _branch_rows(frame, 3, "lp")
    fig, axes = figure("grid", nrows=2, ncols=2, subplot_kw={"projection": "polar"})
    _polar_map(fig, axes[0, 0], f, "fmi_mg", "FMI", "mg")
    _polar_map(fig, axes[0, 1], f, "mmi_mgr", "MMI", "mgr")
    _polar_map(fig, axes[1, 0], f, "force1_kN", "force of branch 1", "kN", clip0=False, cmap="coolwarm")
    axes[0, 0].set_title("(a) FMI, three branches (LP)")
    axes[0, 1].set_title("(b) MMI, three branches (LP)")
    axes[1, 0].set_title("(c) force of branch 1 (+ = downward)")
    axes[1, 1].remove()
    ax = fig.add_subplot(2, 2, 4)
    s = _branch_rows(frame, 3, "slsqp")
    z = s["zenith_deg"].max() if len(s) else f["zenith_deg"].max()
    for rows, name, ls in ((f, "LP (exact)", "-"), (s, "SLSQP (penalty, local)", "--")):
        r = rows[np.isclose(rows["zenith_deg"], z)].sort_values("theta_deg")
        if len(r):
            ax.plot(r["theta_deg"], r["fmi_mg"], ls, color="C0", label=f"FMI, {name}")
            ax.plot(r["theta_deg"], r["mmi_mgr"], ls, color="C1", label=f"MMI, {name}")
    ax.axhline(mmi_target_mgr, color="0.5", ls=":", lw=0.8, label=f"MMI target {mmi_target_mgr:g} mgr")
    ax.set_xlabel("direction angle (deg)")
    ax.set_ylabel("FMI (mg) / MMI (mgr)")
    ax.set_xlim(0, 360)
    ax.set_title(f"(d) zenith {z:.0f} deg: exact LP vs the paper's formulation")
    ax.legend(fontsize=7, ncols=2)
    return fig


# --------------------------------------------------------------------------- planar example (Fig. 8)


def _el(frame: pd.DataFrame, element: str) -> pd.DataFrame:
    return frame[frame["element"] == element]


def fig08_planar_aux(aux: pd.DataFrame, planar: pd.DataFrame) -> Figure:
    """Fig. 8: (a) the planar robot with the RPR branch at A_1; (b) the AWS (faces of the
    planar example), the AAS segment and the force polygons at zero and at the optimal
    branch force; (c) FMI and MMI along the segment, the optimum marked."""
    fig, (ax_a, _, ax_c) = figure("wide", ncols=3)
    _.remove()
    ax_b = fig.add_subplot(1, 3, 2, projection="3d")
    out, anc, base = _el(aux, "outlet"), _el(aux, "anchor"), _el(aux, "branch_base")
    ax = ax_a
    anchors = anc[["x_m", "z_m"]].to_numpy(float)
    plat = anchors[np.argsort(anchors[:, 0])]
    ax.plot(plat[:, 0], plat[:, 1], color="k", lw=4, solid_capstyle="butt", label="end effector")
    for (bx, bz), (ax_, az) in zip(out[["x_m", "z_m"]].to_numpy(float), anchors):
        ax.plot([bx, ax_], [bz, az], color="C0")
    ax.plot(*out[["x_m", "z_m"]].to_numpy(float).T, "s", color="C0", label="cable outlets B_i")
    ax.plot(*anchors.T, "o", color="k", ms=4, label="anchors A_i")
    opt = _el(aux, "optimum").iloc[0]
    b = base[["x_m", "z_m"]].to_numpy(float)[0]
    a1 = anchors[0]
    ax.plot([b[0], a1[0]], [b[1], a1[1]], color="C3", lw=3, label="RPR branch")
    ax.plot(*b, "^", color="C3", ms=8)
    ax.set_aspect("equal", adjustable="datalim")
    ax.set_xlabel("x (m)")
    ax.set_ylabel("z (m)")
    ax.set_title("(a) planar robot with one branch at A_1")
    ax.legend(loc="lower right", fontsize=7)

    ax = ax_b
    faces = polygon_patches(planar, "face", PLANAR_AXES)
    ax.add_collection3d(Poly3DCollection(faces, facecolor="C0", alpha=0.08, edgecolor="C0", linewidth=0.6))
    seg = _el(aux, "segment")
    ok = seg["feasible"].astype(bool).to_numpy()
    pts = seg[list(PLANAR_AXES)].to_numpy(float)
    ax.plot(*pts.T, color="0.5", lw=1.0, ls=":")
    ax.plot(*pts[ok].T, color="C3", lw=2.0, label="AAS (inside the AWS)")
    for name, colour, label in (("polygon_zero", "C2", "force polygon, F = 0"),
                                ("polygon_optimum", "C1", "force polygon at the optimum")):
        p = _el(aux, name)
        if len(p):
            xyz = p[list(PLANAR_AXES)].to_numpy(float)
            ax.add_collection3d(Poly3DCollection([xyz], facecolor=colour, alpha=0.35, edgecolor=colour, linewidth=0.8))
            ax.plot([], [], color=colour, lw=4, label=label)
    ax.scatter(opt["fx_N"], opt["fz_N"], opt["my_Nm"], color="red", s=18, depthshade=False)
    verts = _el(planar, "vertex")[list(PLANAR_AXES)].to_numpy(float)
    limits_3d(ax, np.vstack([verts, pts]))
    ax.set_title("(b) AWS, AAS segment, force cross-sections")
    ax.legend(loc="upper left", fontsize=6)
    label_3d(ax)

    ax = ax_c
    ax.plot(seg["force_N"], seg["fmi_N"], color="C0", label="FMI (radius of the force circle)")
    ax.plot(seg["force_N"], seg["mmi_Nm"], color="C1", ls="--", label="MMI")
    ax.axhline(0.0, color="0.5", lw=0.8)
    ax.plot(opt["force_N"], opt["fmi_N"], "*", color="red", ms=10,
            label=f"optimum F = {opt['force_N']:.3g} N: FMI {opt['fmi_N']:.3g} N")
    ax.axhline(opt["fmi_zero_force_N"], color="C2", ls=":", label=f"without branch: FMI {opt['fmi_zero_force_N']:.3g} N")
    ax.set_xlabel("branch force F (N), + pushes A_1 away")
    ax.set_ylabel("FMI (N), MMI (N m)")
    ax.set_title("(c) FMI, MMI along the AAS (< 0: outside)")
    ax.legend(fontsize=7)
    return fig


# --------------------------------------------------------------------------- rotation sweep (Fig. 15(a)-(c))


def fig15abc_sweep(sweep: pd.DataFrame, jump: pd.DataFrame) -> Figure:
    """Fig. 15(a)-(c): the six cable tensions (kN) against time along the zenith sweep, one
    column per scheme, one row per rate; the minimum and the one-branch force jump marked."""
    rates = sorted(sweep["rate_deg_s"].unique())
    schemes = sorted(sweep["branches"].unique())
    fig, axes = figure("grid", nrows=len(rates), ncols=len(schemes), sharey=True, squeeze=False)
    for i, rate in enumerate(rates):
        for j, b in enumerate(schemes):
            ax = axes[i, j]
            f = sweep[(sweep["rate_deg_s"] == rate) & (sweep["branches"] == b)].sort_values("time_s")
            for c in range(6):
                ax.plot(f["time_s"], f[f"t{c + 1}_kN"], lw=0.8, label=f"cable {c + 1}")
            k = ties.idxmin(f["min_tension_kN"])
            ax.plot(f.loc[k, "time_s"], f.loc[k, "min_tension_kN"], "v", color="k", ms=5)
            ax.annotate(f"min {f.loc[k, 'min_tension_kN']:.2f} kN", (f.loc[k, "time_s"], f.loc[k, "min_tension_kN"]),
                        textcoords="offset points", xytext=(-70, 6), fontsize=7)
            if b == 1:
                jr = jump[np.isclose(jump["rate_deg_s"], rate)]
                if len(jr):
                    ax.axvline(jr["time_s"].iloc[0], color="C3", ls=":", lw=0.9,
                               label=f"force jump {jr['time_s'].iloc[0]:.1f} s")
            ax.set_title(f"({'abc'[j]}) {SCHEME_LABELS.get(int(b), b)}, {rate:g} deg/s", fontsize=9)
            if i == len(rates) - 1:
                ax.set_xlabel("time (s)")
            if j == 0:
                ax.set_ylabel("cable tension (kN)")
            if b == 1 or (i == 0 and j == 0):
                ax.legend(fontsize=6, ncols=2)
    return fig


# --------------------------------------------------------------------------- wind (Figs. 15(d)-(f), 16)


def fig16_wind_force(wind: pd.DataFrame) -> Figure:
    """Fig. 16: the wind force on the end effector (magnitude and horizontal components, kN,
    global frame) and (b) the wind speed, mean plus gust, over the run."""
    f = wind[wind["branches"] == wind["branches"].min()].sort_values("time_s")
    fig, (ax1, ax2) = figure("single", nrows=2, sharex=True)
    ax1.plot(f["time_s"], f["wind_fx_kN"], lw=0.5, label="F_x")
    ax1.plot(f["time_s"], f["wind_fy_kN"], lw=0.5, label="F_y")
    ax1.plot(f["time_s"], f["wind_force_kN"], lw=0.6, color="k", label="|F|")
    ax1.set_ylabel("wind force (kN)")
    ax1.set_title(f"(a) wind force, mean |F| {f['wind_force_kN'].mean():.2f} kN, max {f['wind_force_kN'].max():.2f} kN")
    ax1.legend(ncols=3)
    ax2.plot(f["time_s"], f["wind_speed_ms"], lw=0.5)
    ax2.set_ylabel("wind speed (m/s)")
    ax2.set_xlabel("time (s)")
    ax2.set_title(f"(b) mean speed + gust (gust std {f['gust_ms'].std():.2f} m/s); direction turns 1 deg/s")
    return fig


def fig15def_wind_tensions(wind: pd.DataFrame, bound_kN: float) -> Figure:
    """Fig. 15(d)-(f): the six cable tensions (kN) under wind for each scheme, the lower bound
    dashed, with the minimum and the share of time below the bound."""
    schemes = sorted(wind["branches"].unique())
    fig, axes = figure("grid", nrows=len(schemes), sharex=True, sharey=True)
    for k, (ax, b) in enumerate(zip(np.atleast_1d(axes), schemes)):
        f = wind[wind["branches"] == b].sort_values("time_s")
        for c in range(6):
            ax.plot(f["time_s"], f[f"t{c + 1}_kN"], lw=0.4, label=f"cable {c + 1}")
        ax.axhline(bound_kN, color="k", ls="--", lw=0.8, label=f"{bound_kN:g} kN")
        below = 100.0 * float((f["min_tension_kN"] < bound_kN).mean())
        ax.set_title(f"({'def'[k]}) {SCHEME_LABELS.get(int(b), b)}: min {f['min_tension_kN'].min():.2f} kN, max "
                     f"{f[[f't{c + 1}_kN' for c in range(6)]].to_numpy().max():.1f} kN, {below:.1f} % of the time below "
                     f"{bound_kN:g} kN", fontsize=9)
        ax.set_ylabel("tension (kN)")
    np.atleast_1d(axes)[0].legend(ncols=7, fontsize=6, loc="upper right")
    np.atleast_1d(axes)[-1].set_xlabel("time (s)")
    return fig


def fig_davenport_fit(frame: pd.DataFrame) -> Figure:
    """(a) n S(n) of the Davenport spectrum and of the fitted filter (the fit band shaded);
    (b) the error in dB."""
    c = frame[frame["element"] == "curve"].sort_values("freq_hz")
    s = frame[frame["element"] == "summary"].iloc[0]
    n = c["freq_hz"].to_numpy(float)
    fig, (ax1, ax2) = figure("wide", ncols=2)
    ax1.loglog(n, n * c["target_psd"], color="k", label="Davenport spectrum")
    ax1.loglog(n, n * c["filter_psd"], "--", color="C3", label=f"rational filter ({int(s['filter_poles'])} poles)")
    band = c[c["in_fit_band"].astype(bool)]["freq_hz"]
    for ax in (ax1, ax2):
        ax.axvspan(band.min(), band.max(), color="C0", alpha=0.08, label="fit band" if ax is ax1 else None)
    ax1.set_xlabel("frequency n (Hz)")
    ax1.set_ylabel("n S(n) (m^2/s^2)")
    ax1.set_title(f"(a) U = {s['mean_speed_ms']:g} m/s, k = {s['drag_coefficient']:g}, L = {s['length_scale_m']:g} m, "
                  f"sigma_u = {s['sigma_u_ms']:.2f} m/s", fontsize=9)
    ax1.legend()
    err = 10 * np.log10(c["filter_psd"].to_numpy(float) / c["target_psd"].to_numpy(float))
    ax2.semilogx(n, err, color="C3")
    ax2.axhline(0.0, color="0.5", lw=0.8)
    ax2.set_xlabel("frequency n (Hz)")
    ax2.set_ylabel("filter / spectrum (dB)")
    ax2.set_title(f"(b) error in the band: max {s['max_error_db']:.2f} dB, rms {s['rms_error_db']:.2f} dB; "
                  f"variance ratio {s['variance_ratio']:.3f}", fontsize=8)
    return fig


ENSEMBLE_PANELS = (("min_tension_kN", "minimum tension (kN)"), ("share_below_pct", "time with a cable below {bound:g} kN (%)"),
                   ("max_tension_kN", "maximum tension (kN)"),
                   ("mean_tension_increase_pct", "mean tension increase over no branch (%)"))  # fmt: skip
WIND_IDS = {"min_tension": "min_tension_kN", "share_below": "share_below_pct", "max_tension": "max_tension_kN",
            "mean_increase": "mean_tension_increase_pct"}  # fmt: skip
SCHEME_IDS = {"none": 0, "one": 1, "three": 3}


def paper_wind_values(entries: list[dict]) -> dict:
    """{(statistic column, branches): paper value} from paper_values.yaml entries with ids
    ``cdfp.wind_<statistic>_<scheme>`` and a numeric value."""
    out = {}
    for e in entries:
        eid = str(e.get("id", ""))
        if not eid.startswith("cdfp.wind_"):
            continue
        stat, _, scheme = eid[len("cdfp.wind_"):].rpartition("_")
        v = e.get("value")
        if stat in WIND_IDS and scheme in SCHEME_IDS and isinstance(v, (int, float)) and not isinstance(v, bool):
            out[(WIND_IDS[stat], SCHEME_IDS[scheme])] = float(v)
    return out


def fig_wind_ensemble(frame: pd.DataFrame, paper: dict, bound_kN: float) -> Figure:
    """Beyond the paper: box plots over seeds (whiskers 5-95 %) of each sec. 5 statistic per
    scheme, the paper's value as a red diamond, the lower tension bound ``bound_kN`` dashed."""
    fig, axes = figure("grid", nrows=2, ncols=2)
    schemes = sorted(frame["branches"].unique())
    n = frame["seed"].nunique()
    for k, (ax, (col, label)) in enumerate(zip(axes.ravel(), ENSEMBLE_PANELS)):
        label = label.format(bound=bound_kN)
        data = [frame.loc[frame["branches"] == b, col].to_numpy(float) for b in schemes]
        ax.boxplot(data, whis=(5, 95), showfliers=False, widths=0.5)
        ax.set_xticks(range(1, len(schemes) + 1), [SCHEME_LABELS.get(int(b), str(b)) for b in schemes])
        for i, b in enumerate(schemes):
            if (col, int(b)) in paper:
                ax.plot(i + 1, paper[(col, int(b))], "D", color="red", ms=6, label="paper" if i == 0 or
                        not any((col, int(s)) in paper for s in schemes[:i]) else None)
        if col == "min_tension_kN":
            ax.axhline(bound_kN, color="k", ls="--", lw=0.8, label=f"{bound_kN:g} kN bound")
        ax.set_xlabel("scheme")
        ax.set_ylabel(label)
        ax.set_title(f"({'abcd'[k]}) {label} over {n} seeds", fontsize=9)
        if ax.get_legend_handles_labels()[0]:
            ax.legend(fontsize=7)
    return fig

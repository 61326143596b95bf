"""Scorecard measures of the UFM study (papers/000)."""

import numpy as np
import pandas as pd

from fastcdpr.scorecard import Measured, measure


def _periodic(frame: pd.DataFrame, column: str) -> pd.Series:
    """``column`` on [0, 360) indexed by whole-degree azimuth."""
    f = frame[frame["theta_deg"] < 360]
    return pd.Series(f[column].to_numpy(), index=f["theta_deg"].round(9).to_numpy())


@measure("ufm.phi_max_preliminary", "ufm_phimax")
def phi_max_preliminary(phimax: pd.DataFrame) -> Measured:
    k = phimax["phi_max_deg"].idxmin()
    value = float(phimax.loc[k, "phi_max_deg"])
    return Measured(value, f"{value:.3f} (exact search, at theta = {phimax.loc[k, 'theta_deg']:.0f} deg)")


@measure("ufm.phi_max_preliminary_pso", "ufm_phimax")
def phi_max_preliminary_pso(phimax: pd.DataFrame) -> Measured:
    pso = phimax.dropna(subset=["phi_max_pso_deg"])
    exact = pso["phi_max_deg"].to_numpy()
    value = float(pso["phi_max_pso_deg"].min())
    gap = np.max(np.abs(pso["phi_max_pso_deg"].to_numpy() - exact))
    return Measured(value, f"{value:.3f} (PSO on a {len(pso)}-azimuth grid; max |PSO - exact| = {gap:.1e})")


@measure("ufm.fig04_threefold", "ufm_phimax")
def fig04_threefold(phimax: pd.DataFrame) -> Measured:
    s = _periodic(phimax, "phi_max_deg")
    step = s.index[1] - s.index[0]
    shift = int(round(120 / step))
    gap = float(np.max(np.abs(s.to_numpy() - np.roll(s.to_numpy(), -shift))))
    return Measured(bool(gap < 1e-3), f"max |phi_max(theta + 120) - phi_max(theta)| = {gap:.1e} deg")


@measure("ufm.fig04_minima", "ufm_phimax")
def fig04_minima(phimax: pd.DataFrame) -> Measured:
    s = _periodic(phimax, "phi_max_deg")
    v = s.to_numpy()
    local = (v <= np.roll(v, 1)) & (v <= np.roll(v, -1)) & (v < v.min() + 0.5)
    where = ", ".join(f"{t:.0f}" for t in s.index[local])
    return Measured(None, f"global minima {v.min():.2f} deg at theta = {where} deg")


def _best(optimum: pd.DataFrame) -> pd.Series:
    return optimum[optimum["best"]].iloc[0]


@measure("ufm.phi_max_optimised", "ufm_optimum")
def phi_max_optimised(optimum: pd.DataFrame) -> Measured:
    best = _best(optimum)
    methods = ", ".join(f"{r.method} {r.phi_Max_deg:.3f}" for r in optimum.itertuples())
    return Measured(float(best["phi_Max_deg"]), f"{best['phi_Max_deg']:.3f} (best of: {methods})")


@measure("ufm.phi_max_optimised_pso", "ufm_optimum")
def phi_max_optimised_pso(optimum: pd.DataFrame) -> Measured:
    pso = optimum.set_index("method").loc["pso"]
    return Measured(float(pso["phi_Max_deg"]), f"{pso['phi_Max_deg']:.3f} (PSO alone)")


@measure("ufm.phi_max_optimised_connected", "ufm_optimum")
def phi_max_optimised_connected(optimum: pd.DataFrame) -> Measured:
    best = _best(optimum)
    return Measured(None, f"{best['phi_Max_connected_deg']:.2f} deg: the workspace from phi = 0 ends there; "
                          f"phi up to {best['phi_Max_deg']:.2f} is feasible again beyond a gap")


def _optimum_parameter(name: str):
    def compute(optimum: pd.DataFrame) -> Measured:
        values = ", ".join(f"{r.method} {getattr(r, name):.4f}" for r in optimum.itertuples() if r.method != "paper")
        return Measured(float(_best(optimum)[name]), values)

    return compute


for _name in ("z_p", "h_B", "h_D", "r_p", "r"):
    measure(f"ufm.optimum_{_name}", "ufm_optimum")(_optimum_parameter(_name))


def _sensitivity_trend(name: str):
    def compute(sens: pd.DataFrame) -> Measured:
        f = sens[sens["parameter"] == name].sort_values("value_m")
        phi = f["phi_Max_deg"].to_numpy()
        steps = np.diff(phi)
        monotonic = bool(np.all(steps >= -1e-9) or np.all(steps <= 1e-9))
        rising = bool(phi[-1] > phi[0])
        text = (f"{'rises' if rising else 'falls'} from {phi[0]:.2f} to {phi[-1]:.2f} deg over "
                f"[{f['value_m'].iloc[0]:g}, {f['value_m'].iloc[-1]:g}] m{'' if monotonic else ', not monotonically'}")
        return Measured(rising, text)

    return compute


for _name in ("r_u", "z_p", "h_B", "h_D", "r_p", "r"):
    measure(f"ufm.sensitivity_{_name}_raises_phi_max", "ufm_sensitivity")(_sensitivity_trend(_name))


def _tension_cube(grid: pd.DataFrame) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Tension (mg) as (cable, theta, phi) of the paper's design, with the axes."""
    f = grid[grid["design"] == "paper"].sort_values(["cable", "theta_deg", "phi_deg"])
    theta, phi = np.unique(f["theta_deg"]), np.unique(f["phi_deg"])
    return f["tension_mg"].to_numpy().reshape(-1, theta.size, phi.size), theta, phi


@measure("ufm.tensions_in_bounds", "ufm_tension_grid")
def tensions_in_bounds(grid: pd.DataFrame) -> Measured:
    f = grid[grid["design"] == "paper"]
    bad = f[~f["within_bounds"]]
    if bad.empty:
        return Measured(True, f"all {len(f)} cable-cells in bounds")
    worst = bad.loc[bad["tension_N"].idxmin()]
    cables = ", ".join(str(c) for c in sorted(bad["cable"].unique()))
    return Measured(False, (
        f"{len(bad)} of {len(f)} cable-cells out of bounds (cables {cables}), phi {bad['phi_deg'].min():.0f}-"
        f"{bad['phi_deg'].max():.0f} deg; lowest {worst['tension_N']:.0f} N at theta = {worst['theta_deg']:.0f}, "
        f"phi = {worst['phi_deg']:.0f} deg"))


@measure("ufm.tensions_smooth", "ufm_tension_grid")
def tensions_smooth(grid: pd.DataFrame) -> Measured:
    """Smooth: the largest second difference along each axis is under half the largest first
    difference (a spike makes them about equal)."""
    cube, theta, phi = _tension_cube(grid)
    periodic = cube[:, :-1, :] if theta[-1] - theta[0] == 360 else cube
    first = max(np.abs(np.diff(np.concatenate([periodic, periodic[:, :1]], 1), axis=1)).max(), np.abs(np.diff(cube, axis=2)).max())
    wrapped = np.concatenate([periodic[:, -1:], periodic, periodic[:, :1]], axis=1)
    second = max(np.abs(np.diff(wrapped, 2, axis=1)).max(), np.abs(np.diff(cube, 2, axis=2)).max())
    return Measured(bool(second < 0.5 * first), (
        f"largest jump between neighbouring 1-deg cells {first:.4f} mg; largest second difference "
        f"{second:.4f} mg ({second / first:.2f} of it)"))


@measure("ufm.mass_in_bounds_range", "ufm_mass_in_bounds", "ufm_mass_scan")
def mass_in_bounds_range(ranges: pd.DataFrame, scan: pd.DataFrame) -> Measured:
    r = ranges[ranges["design"] == "optimised_paper"]
    spans = "; ".join(f"{x.in_bounds_from_kg:.0f}-{x.in_bounds_to_kg:.0f} kg" for x in r.itertuples()) or "no mass"
    return Measured(None, f"optimised design in bounds on phi in [0, 50] deg for {spans}")


@measure("ufm.mass_used", "ufm_mass_scan", "ufm_optimum")
def mass_used(scan: pd.DataFrame, optimum: pd.DataFrame) -> Measured:
    mass = scan.attrs["provenance"]["config"]["model"]["mass_kg"]
    return Measured(None, f"config uses {mass:.0f} kg (INFERRED, see config/config.yaml); phi_Max(m) peaks at "
                          + ", ".join(f"{f.phi_Max_deg.max():.2f} deg near {f.loc[f.phi_Max_deg.idxmax(), 'mass_kg']:.0f} kg ({n})"
                                      for n, f in scan.groupby("design", sort=False)))


@measure("ufm.mass_matching_section3", "ufm_mass_matches")
def mass_matching_section3(matches: pd.DataFrame) -> Measured:
    target = matches.attrs["provenance"]["config"]["scan"]["match_phi_Max_deg"]
    parts = []
    for mass, f in matches.groupby("mass_kg"):
        other = f[f["design"] == "optimised_paper"].iloc[0]
        parts.append(f"{mass:.0f} kg: optimised phi_Max {other.phi_Max_deg:.2f} deg, workspace tensions "
                     f"{'in' if other.workspace_in_bounds else 'out of'} bounds")
    return Measured(None, f"preliminary phi_Max = {target} deg at " + "; ".join(parts))


def _map(dist: pd.DataFrame, phi: float, method: str) -> pd.DataFrame:
    return dist[np.isclose(dist["phi_deg"], phi) & (dist["method"] == method)].sort_values("theta_deg")


def _min_norm(phi: float):
    def compute(dist: pd.DataFrame, seeds: pd.DataFrame) -> Measured:
        paper, exact = _map(dist, phi, "paper"), _map(dist, phi, "worst_case")
        spread = seeds[np.isclose(seeds["phi_deg"], phi)].groupby("seed")["norm_F_mg"].min()
        k = paper["norm_F_mg"].idxmin()
        return Measured(float(paper["norm_F_mg"].min()), (
            f"{paper['norm_F_mg'].min():.4f} (||F||; ||[F; M]|| {paper.loc[k, 'norm_wrench_mg']:.4f}) at theta = "
            f"{paper.loc[k, 'theta_deg']:.0f} deg, seed {paper.loc[k, 'seed']}; over {spread.size} seeds "
            f"{spread.min():.4f}-{spread.max():.4f} (median {spread.median():.4f}); exact worst case "
            f"{exact['norm_F_mg'].min():.4f}"))

    return compute


for _phi in (30.0, 50.0):
    measure(f"ufm.disturbance_min_phi{_phi:.0f}", "ufm_disturbance", "ufm_disturbance_seeds")(_min_norm(_phi))


@measure("ufm.disturbance_peaks", "ufm_disturbance")
def disturbance_peaks(dist: pd.DataFrame) -> Measured:
    m = _map(dist, 30.0, "worst_case")
    v, theta = m["norm_F_mg"].to_numpy(), m["theta_deg"].to_numpy()
    peaks = theta[(v > np.roll(v, 1)) & (v > np.roll(v, -1))]
    paper_peaks = _map(dist, 30.0, "paper")
    pv = paper_peaks["norm_F_mg"].to_numpy()
    top3 = np.sort(paper_peaks["theta_deg"].to_numpy()[np.argsort(pv)[-3:]])
    ok = set(peaks.astype(int)) == {30, 150, 270}
    return Measured(ok, f"exact worst case peaks at theta = {', '.join(f'{t:.0f}' for t in peaks)} deg; "
                        f"the paper's method's three largest at {', '.join(f'{t:.0f}' for t in top3)} deg")


@measure("ufm.disturbance_tracks_min_tension", "ufm_disturbance")
def disturbance_tracks_min_tension(dist: pd.DataFrame) -> Measured:
    parts, ok = [], True
    for phi in (30.0, 50.0):
        for method in ("paper", "worst_case"):
            m = _map(dist, phi, method)
            r = float(np.corrcoef(m["norm_F_mg"], m["min_tension_mg"])[0, 1])
            ok &= r > 0.9
            parts.append(f"phi {phi:.0f} {method} r = {r:.3f}")
    return Measured(ok, "Pearson correlation with the minimum tension: " + "; ".join(parts))


@measure("ufm.disturbance_weaker_at_larger_tilt", "ufm_disturbance")
def disturbance_weaker_at_larger_tilt(dist: pd.DataFrame) -> Measured:
    lo = {phi: _map(dist, phi, "worst_case")["norm_F_mg"] for phi in (30.0, 50.0)}
    ok = bool(lo[50.0].min() < lo[30.0].min() and lo[50.0].mean() < lo[30.0].mean())
    return Measured(ok, f"exact worst case min {lo[30.0].min():.4f} -> {lo[50.0].min():.4f} mg, "
                        f"mean {lo[30.0].mean():.4f} -> {lo[50.0].mean():.4f} mg from phi 30 to 50 deg")


@measure("ufm.disturbance_forces_upward", "ufm_disturbance")
def disturbance_forces_upward(dist: pd.DataFrame) -> Measured:
    parts, shares = [], {}
    for method in ("paper", "worst_case"):
        m = _map(dist, 50.0, method)
        f = m[["force_x_mg", "force_y_mg", "force_z_mg"]].to_numpy()
        in_s = np.degrees(np.arcsin(f[:, 2] / np.linalg.norm(f, axis=1)))
        in_g = m["force_elevation_G_deg"].to_numpy()
        shares[method] = float(np.mean(in_g > 0))
        parts.append(f"{method}: {100 * shares[method]:.0f} % upward in G (median elevation {np.median(in_g):+.1f} deg; "
                     f"in S {100 * np.mean(in_s > 0):.0f} %, {np.median(in_s):+.1f} deg)")
    return Measured(shares["paper"] > 0.5, "; ".join(parts))


@measure("ufm.disturbance_readings", "ufm_disturbance_readings")
def disturbance_readings(readings: pd.DataFrame) -> Measured:
    parts = [f"{r.moment_point} {r.mass_kg:.0f} kg phi {r.phi_deg:.0f}: {r.min_norm_F_mg:.4f} ({r.min_norm_wrench_mg:.4f})"
             for r in readings.itertuples()]
    return Measured(None, "exact worst case min ||F|| (||[F; M]||) mg by reading: " + "; ".join(parts))

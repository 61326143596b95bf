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

"""The three comparisons of aas Table 6 between the model and measured cable tensions:
``model_attitude`` (the attitude rule of the aas study, nominal mass centre; Fig. 12),
``measured_attitude`` (the telemetry's attitude, nominal mass centre; Fig. 13) and
``fitted_mass_centre`` (the telemetry's attitude and the mass centre fitted by :mod:`.fit`;
Fig. 14), each by the iteration method and AAS. Forces in kN, relative errors
``(model - measured) / measured`` in percent.

Samples flagged ``exclude`` in the telemetry, and samples where a method finds no cable
equilibrium at the nominal mass centre, are left out of the fit and the RMS and counted in
the outputs (``exclusion``), never dropped.
"""

from typing import NamedTuple

import numpy as np
import pandas as pd

from fastcdpr.core.catenary_settings import CatenarySolverSettings
from fastcdpr.core.telemetry.fit import AXES, MassCentreFit, fit_mass_centre
from fastcdpr.core.telemetry.model import ENDS, METHODS, end_tensions, model_forces, with_mass_centre
from fastcdpr.core.telemetry.reader import CABLES, Telemetry
from fastcdpr.papers.aas.mechanism import SixTowerCDPR, attitude_towards_point
from fastcdpr.papers.aas.settings import MassCentreFitSettings

COMPARISONS = ("model_attitude", "measured_attitude", "fitted_mass_centre")


class Comparison(NamedTuple):
    """``samples`` (per comparison, method, sample, cable), ``table6`` (RMS per comparison,
    method, cable) and ``mass_centre`` (per axis) frames, and the fit itself."""

    samples: pd.DataFrame
    table6: pd.DataFrame
    mass_centre: pd.DataFrame
    fit: MassCentreFit


def _exclusions(tel: Telemetry, nominal: dict) -> np.ndarray:
    """Per sample: '' (used), 'flagged' (telemetry column exclude) or 'no equilibrium' (some
    method finds none at the measured attitude and nominal mass centre: ``nominal``, the
    forces of each method there)."""
    valid = np.logical_and.reduce([forces.valid for forces in nominal.values()])
    return np.where(tel.excluded, "flagged", np.where(valid, "", "no equilibrium"))


def _sample_rows(tel: Telemetry, comparison: str, method: str, tension: np.ndarray, valid, exclusion) -> pd.DataFrame:
    n = tel.time.size
    end = np.asarray([ENDS.index(e) for e in tel.end])
    tension = np.where(valid[:, None, None], tension, np.nan) / 1e3
    model = np.take_along_axis(tension, end[:, None, None], -1)[..., 0]
    measured = tel.force / 1e3
    return pd.DataFrame(
        {
            "comparison": comparison,
            "method": method,
            "sample": np.repeat(np.arange(n), 6),
            "time_s": np.repeat(tel.time, 6),
            "cable": np.tile(np.asarray(CABLES), n),
            "measured_end": np.repeat(tel.end, 6),
            "measured_kN": measured.ravel(),
            "cabin_end_kN": tension[..., 0].ravel(),
            "tower_end_kN": tension[..., 1].ravel(),
            "model_kN": model.ravel(),
            "error_kN": (model - measured).ravel(),
            "relative_error_pct": (100.0 * (model / measured - 1.0)).ravel(),
            "exclusion": np.repeat(exclusion, 6),
        }
    )


def table6(samples: pd.DataFrame) -> pd.DataFrame:
    """RMS and mean of the error (kN) per comparison, method and cable over the used samples,
    with the counts of used and excluded samples."""
    keys = ["comparison", "method"]
    used = samples[samples["exclusion"] == ""]
    out = used.groupby([*keys, "cable"], sort=False).agg(
        rms_kN=("error_kN", lambda e: float(np.sqrt(np.mean(np.square(e))))),
        mean_error_kN=("error_kN", "mean"),
        max_abs_relative_error_pct=("relative_error_pct", lambda r: float(np.abs(r).max())),
        samples_used=("error_kN", "size"),
    ).reset_index()
    per_sample = samples[samples["cable"] == 1]
    counts = per_sample.assign(
        samples_flagged=per_sample["exclusion"] == "flagged", samples_no_equilibrium=per_sample["exclusion"] == "no equilibrium"
    ).groupby(keys, sort=False)[["samples_flagged", "samples_no_equilibrium"]].sum()
    out = out.merge(counts.astype(int).reset_index(), on=keys, how="left")
    return out


def mass_centre_table(fit: MassCentreFit, nominal, method: str, confidence: float, truth=None) -> pd.DataFrame:
    """One row per axis of r_e: nominal, estimate, standard error and confidence interval (m),
    whether the trajectory identifies it, and (synthetic telemetry) the true value."""
    truth = np.full(3, np.nan) if truth is None else np.asarray(truth, dtype=float)
    rows = []
    for i, axis in enumerate(AXES):
        ok = bool(fit.identifiable[i])
        statement = (
            f"identified: {1e3 * fit.std[i]:.1f} mm standard error"
            if ok
            else "not identifiable from this trajectory (the forces do not depend on it); held at the nominal value"
        )
        rows.append(
            {
                "axis": axis,
                "fit_method": method,
                "nominal_m": float(np.asarray(nominal)[i]),
                "estimate_m": float(fit.estimate[i]),
                "std_m": float(fit.std[i]),
                "confidence": confidence,
                "ci_low_m": float(fit.ci_low[i]),
                "ci_high_m": float(fit.ci_high[i]),
                "identifiable": ok,
                "statement": statement,
                "singular_value": float(fit.singular_values[i]),
                "condition": fit.condition,
                "rms_relative_residual_pct": 100.0 * fit.rms_relative,
                "residuals": fit.residuals,
                "true_m": float(truth[i]),
                "true_within_ci": bool(fit.ci_low[i] <= truth[i] <= fit.ci_high[i]) if ok and np.isfinite(truth[i]) else None,
            }
        )
    frame = pd.DataFrame(rows)
    frame["true_within_ci"] = frame["true_within_ci"].astype("boolean")
    return frame


def compare(tel: Telemetry, mech: SixTowerCDPR, factor: float, solver: CatenarySolverSettings,
            fit_settings: MassCentreFitSettings, truth=None) -> Comparison:
    """All outputs of the comparison of the telemetry ``tel`` with the model ``mech`` (its
    mass centre the nominal one) under the attitude rule ``factor``, with the fit of the mass
    centre ``fit_settings``; ``truth`` the true r_e if known."""
    nominal = {m: model_forces(mech.robot, m, tel.position, tel.rotation, mech.mass_centre, solver) for m in METHODS}
    exclusion = _exclusions(tel, nominal)
    use = exclusion == ""
    if use.sum() < 2:
        raise ValueError(f"{tel.source}: fewer than 2 usable samples ({np.count_nonzero(exclusion == 'flagged')} flagged, "
                         f"{np.count_nonzero(exclusion == 'no equilibrium')} without equilibrium)")
    method = fit_settings.fit_method
    fit = fit_mass_centre(
        mech.robot, method, tel.position[use], tel.rotation[use], tel.end[use], tel.force[use], solver,
        confidence=fit_settings.confidence, rank_tol=fit_settings.rank_tol,
    )
    rule = attitude_towards_point(tel.position, mech.curvature_centre, factor)
    cases = {
        "model_attitude": (rule, mech.mass_centre),
        "measured_attitude": (tel.rotation, mech.mass_centre),
        "fitted_mass_centre": (tel.rotation, fit.estimate),
    }
    frames = []
    for comparison, (rotation, centre) in cases.items():
        for m in METHODS:
            if comparison == "measured_attitude":  # solved once, for the exclusions
                forces = nominal[m]
            else:
                forces = model_forces(mech.robot, m, tel.position, rotation, centre, solver)
            tension, _ = end_tensions(with_mass_centre(mech.robot, centre), forces, tel.position, rotation)
            frames.append(_sample_rows(tel, comparison, m, tension, forces.valid, exclusion))
    samples = pd.concat(frames, ignore_index=True)
    return Comparison(samples, table6(samples), mass_centre_table(fit, mech.mass_centre, method, fit_settings.confidence, truth), fit)

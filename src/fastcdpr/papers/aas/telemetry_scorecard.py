"""Scorecard rows of the telemetry comparison (aas sec. 4, Table 6): reported, not compared,
since the paper's measured data are not public and ours come from synthetic telemetry (or a
user's file). RMS errors in kN, AAS against the measured forces."""

import numpy as np
import pandas as pd

from fastcdpr.papers.measures import Measured, measure
from fastcdpr.papers.aas.telemetry_compare import COMPARISONS
from fastcdpr.core.telemetry.reader import CABLES


def _rms(table6: pd.DataFrame, comparison: str, method: str = "aas") -> pd.Series:
    part = table6[(table6["comparison"] == comparison) & (table6["method"] == method)]
    return part.set_index("cable")["rms_kN"]


def _register(comparison: str, cable: int) -> None:
    @measure(f"aas.table6_{comparison}_cable{cable}", "aas_telemetry_table6")
    def rms(table6: pd.DataFrame) -> Measured:
        return Measured(None, f"{float(_rms(table6, comparison)[cable]):.3f} (iteration method {float(_rms(table6, comparison, 'iteration')[cable]):.3f})")


for _comparison in COMPARISONS:
    for _c in CABLES:
        _register(_comparison, _c)


@measure("aas.table6_mass_centre", "aas_telemetry_mass_centre")
def mass_centre(fit: pd.DataFrame) -> Measured:
    parts = []
    for r in fit.itertuples():
        if r.identifiable:
            parts.append(f"{r.axis} = {r.estimate_m:.4f} [{r.ci_low_m:.4f}, {r.ci_high_m:.4f}]")
        else:
            parts.append(f"{r.axis} not identifiable (held at {r.nominal_m:g})")
    truth = fit["true_m"].to_numpy(dtype=float)
    inside = fit["true_within_ci"].dropna()
    known = f"; true ({', '.join(f'{v:g}' for v in truth)}) m {'inside' if inside.all() else 'OUTSIDE'} the interval" if np.isfinite(truth).all() else ""
    return Measured(None, f"{', '.join(parts)} m ({100 * fit['confidence'].iloc[0]:g} % interval, {fit['fit_method'].iloc[0]} fit){known}")


@measure("aas.table6_rms_ordering", "aas_telemetry_table6")
def rms_ordering(table6: pd.DataFrame) -> Measured:
    means = [float(_rms(table6, c).mean()) for c in COMPARISONS]
    falls = all(a > b for a, b in zip(means, means[1:]))
    return Measured(None, f"mean RMS {' > '.join(f'{m:.2f}' for m in means)} kN: {'falls' if falls else 'does NOT fall'} (AAS)")

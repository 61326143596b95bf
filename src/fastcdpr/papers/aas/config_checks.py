"""The cross-key checks of the ``aas`` config section (those a schema cannot express), run by
:mod:`fastcdpr.workflow.config` before any job."""

from fastcdpr.core.ties import exceeds


def aas_errors(aas: dict) -> list[str]:
    """Cross-key checks of the ``aas`` section."""
    errors = []
    f1, f2 = aas["aas"]["length_factors"]
    if f1 == f2:
        errors.append(f"aas.aas.length_factors: the two factors must differ (both {f1})")
    ranges = {"aas.force_vs_length.s0_factor_range": aas["force_vs_length"]["s0_factor_range"]}
    ranges.update({f"aas.linearity.s0_factor_ranges.{k}": v for k, v in aas["linearity"]["s0_factor_ranges"].items()})
    errors += [f"{key}: lower factor {lo} must be below upper factor {hi}" for key, (lo, hi) in ranges.items() if lo >= hi]
    line = aas["trajectories"]["line"]
    if line["start_m"] == line["end_m"]:
        errors.append("aas.trajectories.line: start_m and end_m must differ")
    circle = aas["trajectories"]["circle"]
    if circle["start_deg"] == circle["end_deg"]:
        errors.append("aas.trajectories.circle: start_deg and end_deg must differ")
    lin = aas["linearity"]
    if lin["zenith_max_deg"] > 0 and exceeds(lin["zenith_step_deg"], lin["zenith_max_deg"]):
        errors.append("aas.linearity.zenith_step_deg must not exceed aas.linearity.zenith_max_deg")
    height = aas["mechanism"]["tower_height_m"]
    points = {f"aas.poses.{k}": v for k, v in aas["poses"].items()}
    points.update({"aas.trajectories.line.start_m": line["start_m"], "aas.trajectories.line.end_m": line["end_m"],
                   "aas.trajectories.circle.centre_m": circle["centre_m"]})
    errors += [
        f"{key}: z = {pt[2]} m must be below the tower tops (aas.mechanism.tower_height_m = {height})"
        for key, pt in points.items()
        if pt[2] >= height
    ]
    return errors

"""The checks of the ``aas`` and ``aas_telemetry`` config sections that a schema cannot
express (between keys; the user's telemetry file), run by :mod:`fastcdpr.workflow.config`
before any job."""

from pathlib import Path

import numpy as np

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


def telemetry_errors(section: dict) -> list[str]:
    """Inconsistent keys of ``aas_telemetry`` (each message names its key)."""
    errors = []
    limits = section["limits"]
    lo, hi = limits["tension_bounds_kN"]
    if lo >= hi:
        errors.append(f"aas_telemetry.limits.tension_bounds_kN: lower bound {lo} must be below upper bound {hi}")
    z_lo, z_hi = limits["workspace"]["z_range_m"]
    if z_lo >= z_hi:
        errors.append(f"aas_telemetry.limits.workspace.z_range_m: lower {z_lo} must be below upper {z_hi}")
    circle = section["synthetic"]["circle"]
    centre = np.asarray(circle["centre_m"], dtype=float)
    if np.hypot(*centre[:2]) + circle["radius_m"] > limits["workspace"]["max_radius_m"] or not z_lo <= centre[2] <= z_hi:
        errors.append("aas_telemetry.synthetic.circle: the circle leaves the workspace of aas_telemetry.limits.workspace")
    return errors


def file_errors(section: dict, workdir=".") -> list[str]:
    """``aas_telemetry.telemetry_file`` when it names no file. The path is the user's own input,
    read where it points: relative to ``workdir`` (the workflow's working folder), or absolute,
    through symbolic links, outside the folder too. It is only read, and the telemetry job
    validates it as telemetry (:func:`fastcdpr.core.telemetry.reader.read_telemetry`), which refuses
    a file that is not (``/etc/passwd`` under any name) in one line. Checked before any job,
    not by :func:`fastcdpr.workflow.config.check_config`, which a user may call from any folder."""
    path = section["telemetry_file"]
    if path is not None and not (Path(workdir) / path).is_file():
        return [f"aas_telemetry.telemetry_file: no such file {path!r} (relative to the working folder)"]
    return []

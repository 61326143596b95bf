"""The config section ``aas_telemetry``: cross-key checks (run before any job) and the solver
settings of both methods taken from ``aas.solver`` and ``aas.aas``."""

from pathlib import Path

import numpy as np

from fastcdpr.papers.aas.study import _aas_kwargs, _iteration_kwargs


def config_errors(section: dict) -> list[str]:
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


def solver_settings(aas: dict) -> dict:
    """``{'iteration': ..., 'aas': ...}`` keyword arguments of the two solvers, from the config
    section ``aas`` (its ``solver`` and ``aas.length_factors``)."""
    return {"iteration": _iteration_kwargs(aas["solver"]), "aas": _aas_kwargs(aas["solver"], aas["aas"]["length_factors"])}

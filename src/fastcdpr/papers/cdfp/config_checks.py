"""The cross-key checks of the ``cdfp`` config section (those a schema cannot express), the
Appendix constraints among them, run by :mod:`fastcdpr.workflow.config` before any job."""

from fastcdpr.core.ties import bounds_order_errors, exceeds
from fastcdpr.papers.cdfp.constraints import cdfp_geometry_errors


def _multiple(value: float, step: float) -> bool:
    k = round(value / step)
    return k >= 1 and abs(k * step - value) <= 1e-9 * max(1.0, abs(value))


def cdfp_errors(cdfp: dict) -> list[str]:
    """Cross-key checks of the ``cdfp`` section, the Appendix constraints included."""
    errors = []
    c = cdfp["constraints"]
    errors += cdfp_geometry_errors(cdfp["geometry"], c, "cdfp.geometry")
    for key, sec in (("cdfp.model", cdfp["model"]), ("cdfp.planar_example", cdfp["planar_example"])):
        if sec["tension_min_N"] >= sec["tension_max_N"]:
            errors.append(f"{key}.tension_min_N ({sec['tension_min_N']}) must be below {key}.tension_max_N "
                          f"({sec['tension_max_N']})")
    fit = cdfp["fit"]
    errors += bounds_order_errors(fit["bounds"], "cdfp.fit.bounds")
    b = fit["bounds"]
    if exceeds(b["r1_m"][1], c["r1_max_m"]):
        errors.append(f"cdfp.fit.bounds.r1_m: upper bound {b['r1_m'][1]} m exceeds Appendix constraint (1) "
                      f"(cdfp.constraints.r1_max_m = {c['r1_max_m']} m)")
    if exceeds(b["r2_m"][1], c["r2_max_m"]):
        errors.append(f"cdfp.fit.bounds.r2_m: upper bound {b['r2_m'][1]} m exceeds Appendix constraint (2) "
                      f"(cdfp.constraints.r2_max_m = {c['r2_max_m']} m)")
    d_lo, d_hi = c["distance_m"] - c["distance_tolerance_m"], c["distance_m"] + c["distance_tolerance_m"]
    if exceeds(d_lo, b["distance_m"][0], c["distance_m"]) or exceeds(b["distance_m"][1], d_hi, c["distance_m"]):
        errors.append(f"cdfp.fit.bounds.distance_m: {b['distance_m']} leaves Appendix constraint (3) "
                      f"(distance within [{d_lo:g}, {d_hi:g}] m)")
    for k, (offset, pairing) in enumerate(fit["layouts"]):
        if sorted(int(i) for i in pairing) != list(range(6)):
            errors.append(f"cdfp.fit.layouts[{k}]: pairing {pairing} must be a permutation of 0..5")
    maps = cdfp["maps"]
    if not _multiple(maps["zenith_max_deg"], maps["zenith_step_deg"]):
        errors.append("cdfp.maps.zenith_max_deg must be a multiple of cdfp.maps.zenith_step_deg")
    if not _multiple(maps["zenith_max_deg"], fit["zenith_step_deg"]):
        errors.append("cdfp.maps.zenith_max_deg must be a multiple of cdfp.fit.zenith_step_deg")
    for axis in ("theta", "zenith"):
        if not _multiple(maps[f"method1_{axis}_step_deg"], maps[f"{axis}_step_deg"]):
            errors.append(f"cdfp.maps.method1_{axis}_step_deg must be a multiple of cdfp.maps.{axis}_step_deg")
    if exceeds(cdfp["hulls"]["zenith_deg"], cdfp["pitch_schedule"]["z_max_deg"]):
        errors.append("cdfp.hulls.zenith_deg must not exceed cdfp.pitch_schedule.z_max_deg (eq. (1) range)")
    if exceeds(maps["zenith_max_deg"], cdfp["pitch_schedule"]["z_max_deg"]):
        errors.append("cdfp.maps.zenith_max_deg must not exceed cdfp.pitch_schedule.z_max_deg (eq. (1) range)")
    if all(k in cdfp for k in ("auxiliary", "sweep", "wind")):
        errors += _cdfp_aux_errors(cdfp)
    return errors


def _cdfp_aux_errors(cdfp: dict) -> list[str]:
    """Cross-key checks of the issue-7 parts of ``cdfp``: auxiliary branches, sweep, wind."""
    errors = []
    aux = cdfp["auxiliary"]
    for key in ("one_branch", "three_branches"):
        b = aux[key]
        if b["force_min_mg"] >= b["force_max_mg"]:
            errors.append(f"cdfp.auxiliary.{key}.force_min_mg ({b['force_min_mg']}) must be below force_max_mg "
                          f"({b['force_max_mg']})")
    pb = aux["planar_branch"]
    if pb["force_min_N"] >= pb["force_max_N"]:
        errors.append(f"cdfp.auxiliary.planar_branch.force_min_N ({pb['force_min_N']}) must be below force_max_N "
                      f"({pb['force_max_N']})")
    anchors = cdfp["planar_example"]["anchors_m"]
    if pb["anchor"] < len(anchors) and [float(v) for v in anchors[pb["anchor"]]] == [float(v) for v in pb["base_m"]]:
        errors.append("cdfp.auxiliary.planar_branch.base_m must differ from the anchor it joins (zero-length branch)")
    maps, z_max = cdfp["maps"], cdfp["pitch_schedule"]["z_max_deg"]
    for z in aux["slsqp"]["zeniths_deg"]:
        if exceeds(z, maps["zenith_max_deg"]) or not (z == 0 or _multiple(z, maps["zenith_step_deg"])):
            errors.append(f"cdfp.auxiliary.slsqp.zeniths_deg: {z} must be a zenith of the map (a multiple of "
                          f"cdfp.maps.zenith_step_deg up to cdfp.maps.zenith_max_deg)")
    sw = cdfp["sweep"]
    span = abs(sw["zenith_end_deg"] - sw["zenith_start_deg"])
    if span == 0:
        errors.append("cdfp.sweep: zenith_start_deg and zenith_end_deg must differ")
    for key in ("zenith_start_deg", "zenith_end_deg"):
        if exceeds(sw[key], z_max):
            errors.append(f"cdfp.sweep.{key} must not exceed cdfp.pitch_schedule.z_max_deg (eq. (1) range)")
    if span and exceeds(sw["jump_grid_deg"], span, sw["zenith_start_deg"], sw["zenith_end_deg"]):
        errors.append("cdfp.sweep.jump_grid_deg must not exceed the sweep's zenith span")
    w = cdfp["wind"]
    if exceeds(w["zenith_deg"], z_max):
        errors.append("cdfp.wind.zenith_deg must not exceed cdfp.pitch_schedule.z_max_deg (eq. (1) range)")
    if exceeds(w["dt_s"], w["duration_s"]):
        errors.append("cdfp.wind.dt_s must not exceed cdfp.wind.duration_s")
    d = w["davenport"]
    if d["fit_f_min_hz"] >= d["fit_f_max_hz"]:
        errors.append(f"cdfp.wind.davenport.fit_f_min_hz ({d['fit_f_min_hz']}) must be below fit_f_max_hz "
                      f"({d['fit_f_max_hz']})")
    names = [r["name"] for r in w["readings"]]
    dup = sorted({n for n in names if names.count(n) > 1})
    if dup:
        errors.append(f"cdfp.wind.readings: names must be unique (repeated: {', '.join(dup)})")
    return errors

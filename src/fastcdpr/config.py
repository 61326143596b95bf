"""Checks of the config that a JSON Schema cannot express (relations between keys).

The workflow validates ``config/config.yaml`` against ``workflow/schemas/config.schema.yaml``
first, then calls ``check_config``; both stop the run before any job, naming the key.
"""


class ConfigError(ValueError):
    """A config value that is well-typed but inconsistent; the message names the key."""


def _bounds_ordered(section: dict, path: str) -> list[str]:
    return [
        f"{path}.{name}: lower bound {lo} is above upper bound {hi}; expected [lower, upper]"
        for name, (lo, hi) in section.items()
        if lo > hi
    ]


def _aas_errors(aas: dict) -> list[str]:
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
    if lin["zenith_max_deg"] > 0 and lin["zenith_step_deg"] > lin["zenith_max_deg"]:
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


def cdfp_geometry_errors(geometry: dict, constraints: dict, path: str) -> list[str]:
    """The Appendix constraints of the cdfp paper that a ``cdfp.geometry``-style mapping
    violates, each message naming the key (``path``) and the constraint. The paper's
    "smaller than" / "larger than" are read as <= / >= (the fit ends on the r1 and r2
    bounds); "close to 2 m" as within ``constraints.distance_tolerance_m`` of
    ``constraints.distance_m``; constraint (4) (no interference with the receivers) needs
    the receiver geometry, which the paper does not give, and is not checked."""
    import numpy as np

    from fastcdpr.mechanisms.cdfp import CDFPGeometry

    errors = []
    c = constraints
    if geometry["r1_m"] > c["r1_max_m"]:
        errors.append(f"{path}.r1_m = {geometry['r1_m']} m violates Appendix constraint (1): the outlet-point "
                      f"circle radius must not exceed cdfp.constraints.r1_max_m = {c['r1_max_m']} m")
    if geometry["r2_m"] > c["r2_max_m"]:
        errors.append(f"{path}.r2_m = {geometry['r2_m']} m violates Appendix constraint (2): the anchor-point "
                      f"circle radius must not exceed cdfp.constraints.r2_max_m = {c['r2_max_m']} m")
    if abs(geometry["distance_m"] - c["distance_m"]) > c["distance_tolerance_m"]:
        errors.append(f"{path}.distance_m = {geometry['distance_m']} m violates Appendix constraint (3): the "
                      f"base to end-effector distance must be close to {c['distance_m']} m "
                      f"(within cdfp.constraints.distance_tolerance_m = {c['distance_tolerance_m']} m)")
    pairing = [int(i) for i in geometry["pairing"]]
    if sorted(pairing) != list(range(6)):
        errors.append(f"{path}.pairing = {pairing} must be a permutation of 0..5 (cable j: outlet j -> anchor pairing[j])")
        return errors
    geom = CDFPGeometry(
        r1=float(geometry["r1_m"]), r2=float(geometry["r2_m"]), distance=float(geometry["distance_m"]),
        phi1=float(np.deg2rad(geometry["phi1_deg"])), phi2=float(np.deg2rad(geometry["phi2_deg"])),
        anchor_offset=float(np.deg2rad(geometry["anchor_offset_deg"])), pairing=tuple(pairing),
    )  # fmt: skip
    s1, s2 = geom.min_spacing()
    for name, gap in (("outlet", s1), ("anchor", s2)):
        if gap < c["min_spacing_m"] - 1e-12:
            errors.append(f"{path}: adjacent {name} points {gap:.3f} m apart violate Appendix constraint (5): "
                          f"they must be at least cdfp.constraints.min_spacing_m = {c['min_spacing_m']} m apart")
    return errors


def _multiple(value: float, step: float) -> bool:
    k = round(value / step)
    return k >= 1 and abs(k * step - value) <= 1e-9 * max(1.0, abs(value))


def _cdfp_errors(cdfp: dict) -> list[str]:
    """Cross-key checks of the ``cdfp`` section, the Appendix constraints included."""
    errors = []
    c = cdfp["constraints"]
    errors += cdfp_geometry_errors(cdfp["geometry"], c, "cdfp.geometry")
    for key, sec in (("cdfp.model", cdfp["model"]), ("cdfp.planar_example", cdfp["planar_example"])):
        if sec["tension_min_N"] >= sec["tension_max_N"]:
            errors.append(f"{key}.tension_min_N ({sec['tension_min_N']}) must be below {key}.tension_max_N "
                          f"({sec['tension_max_N']})")
    fit = cdfp["fit"]
    errors += _bounds_ordered(fit["bounds"], "cdfp.fit.bounds")
    b = fit["bounds"]
    if b["r1_m"][1] > c["r1_max_m"]:
        errors.append(f"cdfp.fit.bounds.r1_m: upper bound {b['r1_m'][1]} m exceeds Appendix constraint (1) "
                      f"(cdfp.constraints.r1_max_m = {c['r1_max_m']} m)")
    if b["r2_m"][1] > c["r2_max_m"]:
        errors.append(f"cdfp.fit.bounds.r2_m: upper bound {b['r2_m'][1]} m exceeds Appendix constraint (2) "
                      f"(cdfp.constraints.r2_max_m = {c['r2_max_m']} m)")
    d_lo, d_hi = c["distance_m"] - c["distance_tolerance_m"], c["distance_m"] + c["distance_tolerance_m"]
    if b["distance_m"][0] < d_lo - 1e-12 or b["distance_m"][1] > d_hi + 1e-12:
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
    if cdfp["hulls"]["zenith_deg"] > cdfp["pitch_schedule"]["z_max_deg"]:
        errors.append("cdfp.hulls.zenith_deg must not exceed cdfp.pitch_schedule.z_max_deg (eq. (1) range)")
    if maps["zenith_max_deg"] > cdfp["pitch_schedule"]["z_max_deg"]:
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
        if z > maps["zenith_max_deg"] or not (z == 0 or _multiple(z, maps["zenith_step_deg"])):
            errors.append(f"cdfp.auxiliary.slsqp.zeniths_deg: {z} must be a zenith of the map (a multiple of "
                          f"cdfp.maps.zenith_step_deg up to cdfp.maps.zenith_max_deg)")
    sw = cdfp["sweep"]
    span = abs(sw["zenith_end_deg"] - sw["zenith_start_deg"])
    if span == 0:
        errors.append("cdfp.sweep: zenith_start_deg and zenith_end_deg must differ")
    for key in ("zenith_start_deg", "zenith_end_deg"):
        if sw[key] > z_max:
            errors.append(f"cdfp.sweep.{key} must not exceed cdfp.pitch_schedule.z_max_deg (eq. (1) range)")
    if span and sw["jump_grid_deg"] > span:
        errors.append("cdfp.sweep.jump_grid_deg must not exceed the sweep's zenith span")
    w = cdfp["wind"]
    if w["zenith_deg"] > z_max:
        errors.append("cdfp.wind.zenith_deg must not exceed cdfp.pitch_schedule.z_max_deg (eq. (1) range)")
    if w["dt_s"] > w["duration_s"]:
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


def check_config(config: dict) -> None:
    """Raise ``ConfigError`` listing every inconsistent key of ``config``."""
    errors = []
    ufm = config["ufm"]
    errors += _bounds_ordered(ufm["bounds"], "ufm.bounds")
    model = ufm["model"]
    if model["tension_min_N"] >= model["tension_max_N"]:
        errors.append(
            f"ufm.model.tension_min_N ({model['tension_min_N']}) must be below "
            f"ufm.model.tension_max_N ({model['tension_max_N']})"
        )
    for key in ("phimax", "design_search"):
        search = ufm[key]
        if search["tolerance_deg"] > search["scan_step_deg"]:
            errors.append(f"ufm.{key}.tolerance_deg must not exceed ufm.{key}.scan_step_deg")
        if search["scan_step_deg"] > search["tilt_upper_deg"]:
            errors.append(f"ufm.{key}.scan_step_deg must not exceed ufm.{key}.tilt_upper_deg")
    lo, hi = ufm["mass_scan"]["mass_kg"]
    if lo > hi:
        errors.append(f"ufm.mass_scan.mass_kg: lower mass {lo} is above upper mass {hi}; expected [lower, upper]")
    if "aas" in config:
        errors += _aas_errors(config["aas"])
    if "cdfp" in config:
        errors += _cdfp_errors(config["cdfp"])
    if errors:
        raise ConfigError("invalid config:\n  " + "\n  ".join(errors))

"""Checks of the config before any job: every problem at once, each message starting with
the key path.

The workflow (``workflow/rules/common.smk``) calls :func:`check_workflow_config`, which
reports, in one ``ConfigError``:

* the config files' own problems (:mod:`fastcdpr.workflow.config_files`: syntax errors with file,
  line and column, keys written twice);
* numbers that are not finite (NaN, +-infinity) anywhere in the config: no key gives them a
  meaning;
* every violation of the JSON Schema ``workflow/schemas/config.schema.yaml`` (not only the
  first);
* the relations between keys that a schema cannot express (:func:`config_errors`, the
  ``aas_telemetry`` ones among them), with inclusive bounds checked up to round-off
  (:func:`exceeds`), and a user's telemetry file that is not in the working folder;
* values that have no effect under a switch (:func:`ignored_values`);
* work sizes beyond the ``limits:`` section (:mod:`fastcdpr.workflow.work_estimate`), the margins of
  the robots of ``robots:`` among them (their files' cable counts).

Each message also says where the value was written (file and line, or ``--config``).
"""

import math
import re

from fastcdpr.core.ties import exceeds
from fastcdpr.papers.cdfp.constraints import cdfp_geometry_errors
from fastcdpr.workflow.config_files import key_path, key_text



class ConfigError(ValueError):
    """A config that cannot run: ``errors`` lists every problem, each message starting with
    the key path (or the file, for a file that cannot be read)."""

    def __init__(self, errors: list[str] | str):
        self.errors = [errors] if isinstance(errors, str) else list(errors)
        n = len(self.errors)
        super().__init__(f"invalid config ({n} problem{'s' if n > 1 else ''}, nothing was run):\n  "
                         + "\n  ".join(self.errors))


def non_finite_errors(config, path=()) -> list[str]:
    """Every NaN or infinite number in ``config`` (mappings and lists walked), by key path.
    No key of the config documents a meaning for them (an "unbounded" tension, say), so they
    are refused everywhere; the JSON Schema's "number" accepts them."""
    errors = []
    if isinstance(config, dict):
        for k, v in config.items():
            errors += non_finite_errors(v, path + (k,))
    elif isinstance(config, (list, tuple)):
        for k, v in enumerate(config):
            errors += non_finite_errors(v, path + (k,))
    elif isinstance(config, float) and not math.isfinite(config):
        what = "NaN" if math.isnan(config) else "infinite"
        errors.append(f"{key_text(path)} = {config}: {what}; numbers must be finite (no key gives NaN or infinity a "
                      "meaning: for no bound, write a finite value beyond any you expect)")
    return errors


def schema_errors(config: dict, schema: dict) -> list[str]:
    """Every violation of the JSON Schema ``schema`` (draft 2020-12), by key path (all of
    them, sorted by path, where ``snakemake.utils.validate`` stops at the first)."""
    from jsonschema import Draft202012Validator

    messages = []
    for e in Draft202012Validator(schema).iter_errors(config):
        path = tuple(e.absolute_path)
        if e.validator == "required" and isinstance(e.instance, dict):
            missing = [k for k in e.validator_value if k not in e.instance]
            messages += [(path + (k,), f"{key_text(path + (k,))}: missing (a required key)") for k in missing]
        elif e.validator == "additionalProperties" and isinstance(e.instance, dict):
            allowed = list(e.schema.get("properties", {}))
            for k in (k for k in e.instance if k not in allowed):
                messages.append((path + (k,), f"{key_text(path + (k,))}: unknown key (allowed here: {', '.join(allowed)})"))
        else:
            hint = ""
            if e.validator == "type" and isinstance(e.instance, str) and _looks_like_number(e.instance) \
                    and "e" in e.instance.lower():  # YAML 1.1 reads 1e-5 (no point, unsigned exponent) as text
                hint = (f" (YAML reads {e.instance} as text: write it with a decimal point and a signed exponent, "
                        "e.g. 1.0e-5)")
            messages.append((path, f"{key_text(path)}: {e.message}{hint}"))
    return [m for _, m in sorted(messages, key=lambda pm: [str(p) for p in pm[0]])]


def _looks_like_number(text: str) -> bool:
    try:
        float(text)
        return True
    except ValueError:
        return False


def _bounds_ordered(section: dict, path: str) -> list[str]:
    return [
        f"{path}.{name}: lower bound {lo} is above upper bound {hi}; expected [lower, upper]"
        for name, (lo, hi) in section.items()
        if exceeds(lo, hi)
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


def check_config(config: dict) -> None:
    """Raise ``ConfigError`` listing every non-finite number and every inconsistent key of
    ``config`` (schema-valid: the checks index into it)."""
    errors = non_finite_errors(config)
    if errors:
        raise ConfigError(errors)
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
        if exceeds(search["tolerance_deg"], search["scan_step_deg"]):
            errors.append(f"ufm.{key}.tolerance_deg must not exceed ufm.{key}.scan_step_deg")
        if exceeds(search["scan_step_deg"], search["tilt_upper_deg"]):
            errors.append(f"ufm.{key}.scan_step_deg must not exceed ufm.{key}.tilt_upper_deg")
    lo, hi = ufm["mass_scan"]["mass_kg"]
    if exceeds(lo, hi):
        errors.append(f"ufm.mass_scan.mass_kg: lower mass {lo} is above upper mass {hi}; expected [lower, upper]")
    if "aas" in config:
        errors += _aas_errors(config["aas"])
    if "cdfp" in config:
        errors += _cdfp_errors(config["cdfp"])
    if "aas_telemetry" in config:
        from fastcdpr.papers.aas.telemetry_settings import config_errors as telemetry_errors

        errors += telemetry_errors(config["aas_telemetry"])
    if "uncertainty" in config:
        u = config["uncertainty"]
        errors += _bounds_ordered({k: u[k] for k in ("ufm_mass_kg", "gust_drag_coefficient")}, "uncertainty")
        bounds = config.get("cdfp", {}).get("fit", {}).get("bounds", {})
        errors += [f"uncertainty.cdfp_geometry.parameters: {k} is not fitted (cdfp.fit.bounds.{k} = {bounds[k]}), so it "
                   f"has no profile range; fit it (lower < upper) or leave it out"
                   for k in u["cdfp_geometry"]["parameters"] if k in bounds and not bounds[k][0] < bounds[k][1]]
    if errors:
        raise ConfigError(errors)


def config_errors(config: dict) -> list[str]:
    """The messages of :func:`check_config` as a list (empty when ``config`` is consistent)."""
    try:
        check_config(config)
    except ConfigError as e:
        return e.errors
    return []


# --------------------------------------------------------------------------- values without effect


def _get(config, path):
    for p in path:
        if not isinstance(config, dict) or p not in config:
            return KeyError
        config = config[p]
    return config


def _no_reading_sets(config: dict, key: str, value) -> bool:
    """No entry of cdfp.wind.readings overrides ``key`` to something other than ``value``."""
    readings = _get(config, ("cdfp", "wind", "readings"))
    readings = readings if isinstance(readings, list) else []
    return not any(isinstance(r, dict) and key in r and r[key] != value for r in readings)


# Keys ignored under a switch: (switch key, the switch's value, the ignored keys, what happens
# instead, a test of the whole config that the keys really are ignored).
IGNORED_UNDER = [
    (("cdfp", "geometry_source"), "fitted", [("cdfp", "geometry")],
     "the maps, hulls, timings, sweep and wind runs use the geometry fitted by rule cdfp_geometry_fit "
     "(set cdfp.geometry_source: config to use cdfp.geometry)", lambda c: True),
    (("cdfp", "sweep", "servo_noise_kind"), "none", [("cdfp", "sweep", "servo_noise_N")],
     "there is no servo noise, in the sweep or under wind",
     lambda c: _no_reading_sets(c, "servo_noise_kind", "none")),
    (("uncertainty", "enabled"), False,
     [("uncertainty", k) for k in ("ufm_mass_kg", "ufm_design_search", "cdfp_geometry", "gust_drag_coefficient")],
     "no uncertainty run is made and the scorecard shows no bands", lambda c: True),
    (("cdfp", "auxiliary", "slsqp", "zeniths_deg"), [],
     [("cdfp", "auxiliary", "slsqp", k) for k in ("start_mg", "maxiter", "ftol")],
     "no SLSQP ring is computed", lambda c: True),
]


def ignored_values(config: dict, overlays=()) -> tuple[list[str], list[str]]:
    """(errors, warnings) for keys that have no effect under a switch (:data:`IGNORED_UNDER`).

    A key that an overlay (a ``--configfile`` or ``--config`` given on the command line;
    ``overlays`` = [(name, data)]) sets without also setting its switch is refused: the user
    wrote a value that would silently change nothing. Otherwise (the key comes with the base
    config, which keeps it as documentation, or the overlay sets the switch too) a warning
    names both keys."""
    errors, warnings = [], []
    for switch, value, keys, instead, really in IGNORED_UNDER:
        current = _get(config, switch)
        if current is KeyError or type(current) is not type(value) or current != value or not really(config):
            continue
        for key in keys:
            if _get(config, key) is KeyError:
                continue
            setters = [name for name, data in overlays if _get(data, key) is not KeyError]
            switch_set = any(_get(data, switch) is not KeyError for _, data in overlays)
            msg = f"{key_text(key)} has no effect: {key_text(switch)} = {value!r}, so {instead}"
            if setters and not switch_set:
                errors.append(f"{msg}; it is set in {', '.join(setters)}: remove it there, or set "
                              f"{key_text(switch)} there too")
            else:
                warnings.append(msg)
    return errors, warnings


# --------------------------------------------------------------------------- the workflow's one check


def check_workflow_config(
    config: dict,
    schema: dict,
    files: list[str] = (),
    overlay_files: list[str] = (),
    cli_config: dict | None = None,
    reference: dict | None = None,
    robot_cables: dict[str, int] | None = None,
) -> list[str]:
    """Everything the workflow checks before any job (see the module docstring), for the
    merged ``config`` that Snakemake built from ``files`` (every config file it loaded; the
    command-line ones ``overlay_files`` among them) and the ``--config`` entries
    ``cli_config``. ``reference`` is the shipped config: a refused work size names the key
    that grew most against it. ``robot_cables`` gives the cable count of each robot of
    ``robots:`` whose file loads (the margins' work grows as C(m, 5)). Raises ``ConfigError``
    listing every problem, each starting with its key path and saying where the value was
    written; returns the warnings."""
    from fastcdpr.workflow.config_files import key_origins, origin_of, read_config_file
    from fastcdpr.workflow.work_estimate import limit_errors

    overlay_names = [str(p) for p in overlay_files]
    # Snakemake merges the workflow's configfile first, then the command line's in their order
    ordered = [f for f in map(str, files) if f not in overlay_names] + [f for f in overlay_names if f in map(str, files)]
    read = [read_config_file(f) for f in ordered]
    file_problems = [p for f in read for p in f.problems]
    if any(f.data is None and f.problems for f in read):  # unreadable or unbounded: the merged config is not walked
        raise ConfigError(file_problems)
    origins = key_origins([f for f in read if f.data is not None], cli_config)
    errors = non_finite_errors(config)
    bad_numbers = {key_path(m) for m in errors}
    structural = [m for m in schema_errors(config, schema) if key_path(m) not in bad_numbers]
    errors += structural
    warnings: list[str] = []
    if structural or bad_numbers:
        errors.append("(the checks between keys and of the work sizes run once the values above are fixed)")
    else:
        errors += config_errors(config)
        if "aas_telemetry" in config:
            from fastcdpr.papers.aas.telemetry_settings import file_errors

            errors += file_errors(config["aas_telemetry"])
        overlays = [(f.path, f.data) for f in read if f.path in overlay_names and isinstance(f.data, dict)]
        if cli_config:
            overlays.append(("--config", cli_config))
        ignored_errors, warnings = ignored_values(config, overlays)
        errors += ignored_errors
        try:  # the estimates need consistent values only where they look (a bad relation elsewhere is fine)
            errors += limit_errors(config, reference, robot_cables)
        except (ArithmeticError, ValueError, TypeError, KeyError, IndexError):
            if not errors:
                raise
            errors.append("(the work sizes are estimated once the problems above are fixed)")

    def located(msg: str) -> str:
        where = origin_of(origins, key_path(msg))
        if where == "--config" and "is not of type" in msg:
            where += ": --config sets top-level keys and reads values inside them as strings; use a --configfile"
        return f"{msg} [{where}]" if where and where not in msg else msg

    errors = file_problems + list(dict.fromkeys(located(m) for m in errors))
    if errors:
        raise ConfigError(errors)
    return [located(w) for w in warnings]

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
* the relations between keys that a schema cannot express (:func:`config_errors`: each
  paper's own, ``fastcdpr.papers.<paper>.config_checks``, and the ``aas_telemetry`` ones),
  with inclusive bounds checked up to round-off (``fastcdpr.core.ties.exceeds``), and a
  user's telemetry file that is not in the working folder;
* values that have no effect under a switch (:func:`ignored_values`);
* work sizes beyond the ``limits:`` section (:mod:`fastcdpr.workflow.work_estimate`), the margins of
  the robots of ``robots:`` among them (their files' cable counts).

Each message also says where the value was written (file and line, or ``--config``).
"""

import math

from fastcdpr.core.ties import bounds_order_errors
from fastcdpr.papers.aas.config_checks import aas_errors, file_errors, telemetry_errors
from fastcdpr.papers.cdfp.config_checks import cdfp_errors
from fastcdpr.papers.ufm.config_checks import ufm_errors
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


def _declared(node: dict, root: dict) -> list[str]:
    """The keys a schema ``node`` declares: its ``properties`` and those of the ``$defs`` it refers to."""
    ref = node.get("$ref", "")
    inherited = _declared(root["$defs"][ref.removeprefix("#/$defs/")], root) if ref.startswith("#/$defs/") else []
    return inherited + [k for k in node.get("properties", {}) if k not in inherited]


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
        elif e.validator in ("additionalProperties", "unevaluatedProperties") and isinstance(e.instance, dict):
            allowed = _declared(e.schema, schema)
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


def check_config(config: dict) -> None:
    """Raise ``ConfigError`` listing every non-finite number and every inconsistent key of
    ``config`` (schema-valid: the checks index into it)."""
    errors = non_finite_errors(config)
    if errors:
        raise ConfigError(errors)
    errors += ufm_errors(config["ufm"])
    if "aas" in config:
        errors += aas_errors(config["aas"])
    if "cdfp" in config:
        errors += cdfp_errors(config["cdfp"])
    if "aas_telemetry" in config:
        errors += telemetry_errors(config["aas_telemetry"])
    if "uncertainty" in config:
        u = config["uncertainty"]
        errors += bounds_order_errors({k: u[k] for k in ("ufm_mass_kg", "gust_drag_coefficient")}, "uncertainty")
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
    design_sizes: dict | None = None,
) -> list[str]:
    """Everything the workflow checks before any job (see the module docstring), for the
    merged ``config`` that Snakemake built from ``files`` (every config file it loaded; the
    command-line ones ``overlay_files`` among them) and the ``--config`` entries
    ``cli_config``. ``reference`` is the shipped config: a refused work size names the key
    that grew most against it. ``robot_cables`` gives the cable count of each robot of
    ``robots:`` whose file loads (the margins' work grows as C(m, 5)); ``design_sizes`` the
    search size of each design of ``designs:`` whose file loads
    (fastcdpr.workflow.designs.DesignSize). Raises ``ConfigError``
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
            errors += file_errors(config["aas_telemetry"])
        overlays = [(f.path, f.data) for f in read if f.path in overlay_names and isinstance(f.data, dict)]
        if cli_config:
            overlays.append(("--config", cli_config))
        ignored_errors, warnings = ignored_values(config, overlays)
        errors += ignored_errors
        try:  # the estimates need consistent values only where they look (a bad relation elsewhere is fine)
            errors += limit_errors(config, reference, robot_cables, design_sizes)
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

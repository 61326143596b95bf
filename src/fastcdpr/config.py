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
    search = ufm["phimax"]
    if search["tolerance_deg"] > search["scan_step_deg"]:
        errors.append("ufm.phimax.tolerance_deg must not exceed ufm.phimax.scan_step_deg")
    if search["scan_step_deg"] > search["tilt_upper_deg"]:
        errors.append("ufm.phimax.scan_step_deg must not exceed ufm.phimax.tilt_upper_deg")
    if errors:
        raise ConfigError("invalid config:\n  " + "\n  ".join(errors))

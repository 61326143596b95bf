"""The cross-key checks of the ``ufm`` config section (those a schema cannot express), run by
:mod:`fastcdpr.workflow.config` before any job."""

from fastcdpr.core.ties import bounds_order_errors, exceeds


def ufm_errors(ufm: dict) -> list[str]:
    """Cross-key checks of the ``ufm`` section."""
    errors = bounds_order_errors(ufm["bounds"], "ufm.bounds")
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
    return errors

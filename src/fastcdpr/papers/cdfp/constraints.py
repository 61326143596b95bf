"""The Appendix constraints of the cdfp paper on a CDFP geometry (Table A1's design rules):
outlet and anchor circle radii, the base to end-effector distance, the pairing, and the
spacing of adjacent points. Checked on the config before any job and on every geometry the
fit proposes."""

import numpy as np

from fastcdpr.core.ties import exceeds
from fastcdpr.papers.cdfp.mechanism import CDFPGeometry


def cdfp_geometry_errors(geometry: dict, constraints: dict, path: str) -> list[str]:
    """The Appendix constraints of the cdfp paper that a ``cdfp.geometry``-style mapping
    violates, each message naming the key (``path``) and the constraint. The paper's
    "smaller than" / "larger than" are read as <= / >= (the fit ends on the r1 and r2
    bounds); "close to 2 m" as within ``constraints.distance_tolerance_m`` of
    ``constraints.distance_m``; constraint (4) (no interference with the receivers) needs
    the receiver geometry, which the paper does not give, and is not checked."""
    errors = []
    c = constraints
    if exceeds(geometry["r1_m"], c["r1_max_m"]):
        errors.append(f"{path}.r1_m = {geometry['r1_m']} m violates Appendix constraint (1): the outlet-point "
                      f"circle radius must not exceed cdfp.constraints.r1_max_m = {c['r1_max_m']} m")
    if exceeds(geometry["r2_m"], c["r2_max_m"]):
        errors.append(f"{path}.r2_m = {geometry['r2_m']} m violates Appendix constraint (2): the anchor-point "
                      f"circle radius must not exceed cdfp.constraints.r2_max_m = {c['r2_max_m']} m")
    if exceeds(abs(geometry["distance_m"] - c["distance_m"]), c["distance_tolerance_m"], geometry["distance_m"], c["distance_m"]):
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
        if exceeds(c["min_spacing_m"], gap):
            errors.append(f"{path}: adjacent {name} points {gap:.3f} m apart violate Appendix constraint (5): "
                          f"they must be at least cdfp.constraints.min_spacing_m = {c['min_spacing_m']} m apart")
    return errors

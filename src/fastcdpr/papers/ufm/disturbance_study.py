"""Tables of the UFM anti-disturbance study (the ufm paper, sec. IV, Figs. 7-9)."""

from dataclasses import replace

import numpy as np
import pandas as pd

from fastcdpr.papers.ufm.disturbance import Ladder, increment_method, worst_case, wrench_directions
from fastcdpr.core.progress_bar import progress
from fastcdpr.papers.ufm.mechanism import UFM, orientation
from fastcdpr.papers.ufm.platform_stiffness import ElasticUFM, RestState, rest_state
from fastcdpr.papers.ufm.settings import Disturbance

COLUMNS = ["phi_deg", "theta_deg", "method", "seed", "norm_F_mg", "norm_wrench_mg", "force_x_mg", "force_y_mg",
           "force_z_mg", "moment_x_mg_m", "moment_y_mg_m", "moment_z_mg_m", "force_elevation_G_deg", "slack_cable", "level",
           "min_tension_mg"]


def elastic_model(ufm: UFM, settings: Disturbance, moment_point: str | None = None) -> ElasticUFM:
    """The UFM with the elastic cables of sec. IV.B (EA = E A)."""
    return ElasticUFM(ufm, settings.elastic_modulus_Pa * settings.cable_area_m2,
                      moment_point or settings.moment_point)


def ladder(ufm: UFM, settings: Disturbance) -> Ladder:
    """Step 5's ladder in N from the config's mg values."""
    return Ladder(settings.initial_norm_mg * ufm.weight_N, settings.norm_step_mg * ufm.weight_N,
                  settings.max_levels)


def pose_seeds(seed: int, phi_deg: float, theta_deg: np.ndarray) -> np.ndarray:
    """One seed sequence per pose: [seed, phi in mdeg, theta in mdeg]."""
    return np.array([[seed, round(phi_deg * 1000), round(t * 1000)] for t in theta_deg])


def _rows(phi_deg, theta_deg, method, seed, force_N, direction, cable, level, rest: RestState, ufm: UFM, ratio):
    mg = ufm.weight_N
    f = direction[:, :3] * (force_N / mg)[:, None]
    up_g = orientation(np.radians(theta_deg), np.radians(phi_deg)).g_R_s[:, 2, :]  # z of G in S
    elevation = np.degrees(np.arcsin(np.einsum("pi,pi->p", direction[:, :3], up_g) / np.linalg.norm(direction[:, :3], axis=1)))
    m = direction[:, 3:] * (force_N / mg)[:, None]
    return pd.DataFrame({
        "phi_deg": np.full(theta_deg.size, float(phi_deg)), "theta_deg": theta_deg, "method": method,
        "seed": pd.array([seed] * theta_deg.size, dtype="Int64"),
        "norm_F_mg": force_N / mg, "norm_wrench_mg": force_N / mg * np.sqrt(1 + ratio**2),
        "force_x_mg": f[:, 0], "force_y_mg": f[:, 1], "force_z_mg": f[:, 2],
        "moment_x_mg_m": m[:, 0], "moment_y_mg_m": m[:, 1], "moment_z_mg_m": m[:, 2],
        "force_elevation_G_deg": elevation,
        "slack_cable": pd.array([c + 1 if c >= 0 else None for c in cable], dtype="Int64"),
        "level": pd.array([None] * theta_deg.size if level is None else [v if v >= 0 else None for v in level],
                          dtype="Int64"),
        "min_tension_mg": rest.tension.min(axis=-1) / mg,
    })[COLUMNS]


def guess_levels(exact_N: np.ndarray, lad: Ladder) -> np.ndarray:
    """Start of the bracket search: the rung just below the exact worst case (sampling can
    only overestimate it)."""
    return np.floor((exact_N - lad.start_N) / lad.step_N).astype(int)


def disturbance_table(ufm: UFM, settings: Disturbance, phi_deg: float) -> pd.DataFrame:
    """At one tilt and every azimuth of the map: the paper's increment method (seeded), the
    first-order worst case and the exact worst case, with the critical wrenches."""
    model = elastic_model(ufm, settings)
    theta_deg = np.arange(0.0, 360.0, settings.azimuth_step_deg)
    rest = rest_state(model, np.radians(theta_deg), np.radians(phi_deg))
    ratio = settings.moment_ratio
    wc = worst_case(model, rest, ratio, settings.worst_case_iterations)
    lad = ladder(ufm, settings)
    directions = wrench_directions(pose_seeds(settings.seed, phi_deg, theta_deg), settings.wrenches, ratio,
                                   settings.sampling)
    paper = increment_method(model, rest, directions, lad, settings.sub_increments, settings.ladder_search,
                             guess_levels(wc.exact_N, lad))
    no_level = np.full(theta_deg.size, -1)
    return pd.concat([
        _rows(phi_deg, theta_deg, "paper", settings.seed, paper.force_norm_N, paper.direction, paper.cable,
              paper.level, rest, ufm, ratio),
        _rows(phi_deg, theta_deg, "first_order", None, wc.first_order_N, wc.first_order_direction, no_level, None,
              rest, ufm, ratio),
        _rows(phi_deg, theta_deg, "worst_case", None, wc.exact_N, wc.direction, wc.cable, None, rest, ufm, ratio),
    ], ignore_index=True)


def seed_study_table(ufm: UFM, settings: Disturbance, phi_deg: float) -> pd.DataFrame:
    """The paper's method for ``seed_study_seeds`` seeds at the azimuths whose exact worst case
    is within ``seed_study_window`` (relative) of the tilt's minimum, where the paper's
    minimum over theta is found; with the exact worst case there."""
    model = elastic_model(ufm, settings)
    ratio = settings.moment_ratio
    all_theta = np.arange(0.0, 360.0, settings.azimuth_step_deg)
    wc_all = worst_case(model, rest_state(model, np.radians(all_theta), np.radians(phi_deg)), ratio,
                        settings.worst_case_iterations)
    near = wc_all.exact_N <= wc_all.exact_N.min() * (1 + settings.seed_study_window)
    theta_deg, exact = all_theta[near], wc_all.exact_N[near]
    rest = rest_state(model, np.radians(theta_deg), np.radians(phi_deg))
    lad = ladder(ufm, settings)
    frames = []
    for seed in progress(range(settings.seed, settings.seed + settings.seed_study_seeds), f"seed study phi={phi_deg}", every=5):
        directions = wrench_directions(pose_seeds(seed, phi_deg, theta_deg), settings.wrenches, ratio, settings.sampling)
        res = increment_method(model, rest, directions, lad, settings.sub_increments, settings.ladder_search,
                               guess_levels(exact, lad))
        frames.append(pd.DataFrame({"phi_deg": float(phi_deg), "theta_deg": theta_deg, "seed": seed,
                                    "norm_F_mg": res.force_norm_N / ufm.weight_N,
                                    "worst_case_norm_F_mg": exact / ufm.weight_N}))
    return pd.concat(frames, ignore_index=True)


def readings_table(ufm: UFM, settings: Disturbance, masses_kg: list[float]) -> pd.DataFrame:
    """The exact worst case (min over the azimuth map) under other readings of the unstated
    details: the moment point and the mass; both norms (of F, of [F; M]) as columns."""
    rows = []
    theta = np.radians(np.arange(0.0, 360.0, settings.azimuth_step_deg))
    for mass in masses_kg:
        at = replace(ufm, mass_kg=float(mass))
        for point in ("platform", "star"):
            model = elastic_model(at, settings, point)
            for phi_deg in settings.tilts_deg:
                wc = worst_case(model, rest_state(model, theta, np.radians(phi_deg)), settings.moment_ratio,
                                settings.worst_case_iterations)
                s = wc.exact_N.min() / at.weight_N
                rows.append({"mass_kg": float(mass), "moment_point": point, "phi_deg": float(phi_deg),
                             "min_norm_F_mg": s, "min_norm_wrench_mg": s * np.sqrt(1 + settings.moment_ratio ** 2)})
    return pd.DataFrame(rows)

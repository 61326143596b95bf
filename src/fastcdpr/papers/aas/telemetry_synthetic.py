"""Synthetic telemetry for the aas Fig. 11 run: the cabin goes once round a horizontal
circle (the paper's: centre (0, 0, 156.73 m), radius 71.11 m, from G3 = (0, 71.11, 156.73 m))
at constant height. The "true" cable tensions are the iteration method's with a known mass
centre, the cabin's true attitude is the attitude rule of the aas study disturbed by smooth
random Euler angles (it is what the telemetry records as measured), and the sensors read the
tensions with a relative Gaussian error (the paper: "about 3 %"). All random numbers come
from one seeded generator.
"""

import numpy as np
import pandas as pd

from fastcdpr.papers.aas.mechanism import SixTowerCDPR, attitude_towards_point
from fastcdpr.core.catenary_settings import CatenarySolverSettings
from fastcdpr.core.rotations import euler_matrix, zyx_angles
from fastcdpr.core.telemetry.model import ENDS, end_tensions, iteration_forces, with_mass_centre
from fastcdpr.core.telemetry.reader import CABLES
from fastcdpr.papers.aas.settings import SyntheticCircle, SyntheticTelemetry


def circle_positions(circle: SyntheticCircle) -> np.ndarray:
    """Positions (n, 3) m of ``samples`` evenly spaced samples going ``sweep_deg`` (signed)
    round the circle from ``start_deg`` (the last sample one step short of the end)."""
    n = circle.samples
    ang = np.radians(circle.start_deg + circle.sweep_deg * np.arange(n) / n)
    r = circle.radius_m
    return circle.centre_m + np.stack([r * np.cos(ang), r * np.sin(ang), np.zeros(n)], -1)


def smooth_noise(rng, samples: int, harmonics: int, std: float, columns: int = 3) -> np.ndarray:
    """Random periodic series (samples, columns): Fourier harmonics 1..``harmonics`` over the
    run with standard normal coefficients, scaled to the expected standard deviation ``std``."""
    phase = 2.0 * np.pi * np.arange(samples)[:, None] / samples * np.arange(1, harmonics + 1)
    basis = np.concatenate([np.cos(phase), np.sin(phase)], axis=-1)  # (samples, 2 harmonics)
    return std / np.sqrt(harmonics) * basis @ rng.standard_normal((2 * harmonics, columns))


def synthetic_telemetry(mech: SixTowerCDPR, factor: float, synthetic: SyntheticTelemetry,
                        solver: CatenarySolverSettings) -> pd.DataFrame:
    """The telemetry table (schema of :mod:`.reader`, forces in kN, angles in deg) of the
    settings ``synthetic``: ``circle``, ``sample_interval_s``, ``true_mass_centre_m``,
    ``attitude_noise_deg`` and ``attitude_noise_harmonics`` (std and smoothness of each Euler
    angle added to the attitude rule with tilt ``factor``, :func:`smooth_noise`),
    ``force_error_relative`` (std, independent per sample and cable), ``force_end`` and ``seed``."""
    rng = np.random.default_rng(synthetic.seed)
    pos = circle_positions(synthetic.circle)
    n = pos.shape[0]
    rule = attitude_towards_point(pos, mech.curvature_centre, factor)
    noise = smooth_noise(rng, n, synthetic.attitude_noise_harmonics, np.radians(synthetic.attitude_noise_deg))
    rotation = euler_matrix("ZYX", zyx_angles(rule) + noise)
    truth = with_mass_centre(mech.robot, synthetic.true_mass_centre_m)
    tension, _ = end_tensions(truth, iteration_forces(truth, pos, rotation, solver.iteration_kwargs), pos, rotation)
    measured = tension[..., ENDS.index(synthetic.force_end)] * (1.0 + synthetic.force_error_relative * rng.standard_normal((n, 6)))
    angles = np.degrees(zyx_angles(rotation))
    columns = {
        "time_s": synthetic.sample_interval_s * np.arange(n),
        "x_m": pos[:, 0],
        "y_m": pos[:, 1],
        "z_m": pos[:, 2],
        "yaw_deg": angles[:, 0],
        "pitch_deg": angles[:, 1],
        "roll_deg": angles[:, 2],
        **{f"force_{c}_kN": measured[:, c - 1] / 1e3 for c in CABLES},
        "force_end": synthetic.force_end,
    }
    return pd.DataFrame(columns)

"""The six-tower FAST cable-driven parallel robot of the aas paper: its parameterisation
(aas Table 1, eqs (1)-(2)), the robot it generates, and the cabin attitude rule the paper's
tables imply. SI units; the cable forces come from :mod:`fastcdpr.core.robots.catenary_solvers`, the
solvers every catenary robot goes through.

Geometry, eqs (1)-(2): tower tops ``B_i = (r_b cos(pi (i-1)/3), r_b sin(pi (i-1)/3), H)``,
cabin anchors ``r_A[i] = r_a (cos(pi/6 + 2 pi floor((i-1)/2)/3), sin(...), 0)`` in the cabin
frame. The value used for pi is a field (the paper's tables were computed with pi = 3.1415).

Paper: J.-N. Yin, P. Jiang, R. Yao, "An approximately analytical solution method for the
cable-driven parallel robot in FAST", Research in Astronomy and Astrophysics 21 (2021).
"""

from dataclasses import dataclass
from functools import cached_property
from typing import NamedTuple

import numpy as np

from fastcdpr.core.robots.catenary_solvers import solve_aas, solve_iteration
from fastcdpr.core.robots.write import named_points
from fastcdpr.core.robots.load import robot_from_dict
from fastcdpr.core.robots.model import Poses, Robot
from fastcdpr.core.rotations import axis_angle_matrix


@dataclass(frozen=True)
class SixTowerCDPR:
    """Parameters of the six-tower CDPR, aas Table 1 (SI units).

    ``mass_centre`` is ``r_e`` (m) in the cabin frame; ``rotate_mass_centre`` selects
    whether the moment arm of gravity is ``R r_e`` (True) or ``r_e`` unrotated (False, the
    paper's e_x, e_y taken as the fixed projections of r_e). ``pi_value`` is the value of pi in
    eqs (1)-(2). ``gravity`` is signed (-9.8 m/s^2, z up). ``reflector_radius`` R locates the
    centre of curvature at (0, 0, R).
    """

    anchor_radius: float  # r_a, m
    tower_radius: float  # r_b, m
    tower_height: float  # H, m
    elastic_modulus: float  # E, Pa
    cross_section: float  # A, m^2
    linear_density: float  # rho, kg/m
    gravity: float  # g, m/s^2 (signed)
    mass: float  # m, kg
    mass_centre: tuple[float, float, float]  # r_e, m (cabin frame)
    reflector_radius: float  # R, m
    pi_value: float  # value of pi used in eqs (1)-(2)
    rotate_mass_centre: bool

    @property
    def ea(self) -> float:
        """E*A in N."""
        return self.elastic_modulus * self.cross_section

    @cached_property
    def tower_points(self) -> np.ndarray:
        """Tower tops B_i (6, 3), eq (1)."""
        ang = self.pi_value * np.arange(6) / 3.0
        out = np.stack([self.tower_radius * np.cos(ang), self.tower_radius * np.sin(ang), np.full(6, self.tower_height)], -1)
        out.flags.writeable = False
        return out

    @cached_property
    def anchor_points(self) -> np.ndarray:
        """Cabin anchors r_A[i] (6, 3) in the cabin frame, eq (2)."""
        ang = self.pi_value / 6.0 + 2.0 * self.pi_value * (np.arange(6) // 2) / 3.0
        out = np.stack([self.anchor_radius * np.cos(ang), self.anchor_radius * np.sin(ang), np.zeros(6)], -1)
        out.flags.writeable = False
        return out

    @property
    def curvature_centre(self) -> np.ndarray:
        """Centre of curvature of the reflector, (0, 0, R)."""
        return np.array([0.0, 0.0, self.reflector_radius])

    @cached_property
    def robot(self) -> Robot:
        """The robot with six catenary cables (:func:`fastcdpr.papers.aas.mechanism.six_tower_robot`)."""
        return robot_from_dict(six_tower_robot(self))


def zenith_angle(position, point) -> np.ndarray:
    """Angle (...) in rad between the nadir at ``point`` (3,) and the direction from ``point``
    to ``position`` (..., 3), i.e. the zenith angle of the cabin seen from ``point``."""
    v = np.asarray(point, dtype=float) - np.asarray(position, dtype=float)
    return np.arctan2(np.hypot(v[..., 0], v[..., 1]), v[..., 2])


def attitude_towards_point(position, point, factor) -> np.ndarray:
    """Cabin attitude (..., 3, 3): zero-torsion tilt of the cabin z axis towards ``point``
    (e.g. the centre of curvature (0, 0, R)) by ``factor`` times :func:`zenith_angle`, about the
    horizontal axis ``z x h`` (``h`` the horizontal unit vector from the cabin towards ``point``).
    ``factor = 1`` aligns the cabin axis with the line to ``point``; an inference from aas
    Tables 3-5 (docs/inferences.md), not stated in the paper."""
    position = np.asarray(position, dtype=float)
    v = np.asarray(point, dtype=float) - position
    h = np.hypot(v[..., 0], v[..., 1])
    h_safe = np.where(h > 0.0, h, 1.0)
    axis = np.stack([-v[..., 1] / h_safe, v[..., 0] / h_safe, np.zeros_like(h)], axis=-1)
    axis = np.where((h > 0.0)[..., None], axis, np.array([1.0, 0.0, 0.0]))
    return axis_angle_matrix(axis, np.asarray(factor, dtype=float) * zenith_angle(position, point))


class AttitudeFit(NamedTuple):
    """Result of :func:`fit_attitude_factor`: ``factor`` (1), its standard error
    ``factor_std``, ``residual`` (..., 6) model minus reference in N, ``relative_residual``
    (..., 6), ``rms`` in N."""

    factor: float
    factor_std: float
    residual: np.ndarray
    relative_residual: np.ndarray
    rms: float


def fit_attitude_factor(
    mech: SixTowerCDPR,
    positions,
    tensions,
    *,
    point=None,
    method: str = "iteration",
    factor0: float = 0.4,
    length_factors: tuple[float, float] = (0.99, 1.01),
) -> AttitudeFit:
    """Least-squares fit of the tilt factor of :func:`attitude_towards_point` to reference
    lower-end tensions ``tensions`` (..., 6) N at ``positions`` (..., 3) m (e.g. aas Table 3),
    using ``method`` 'iteration' or 'aas'; ``point`` defaults to the centre of curvature."""
    from scipy.optimize import least_squares

    positions = np.asarray(positions, dtype=float)
    ref = np.asarray(tensions, dtype=float)
    point = mech.curvature_centre if point is None else np.asarray(point, dtype=float)
    if method not in ("iteration", "aas"):
        raise ValueError(f"unknown method {method!r}")

    def model(x):
        poses = Poses(positions, attitude_towards_point(positions, point, x))
        if method == "iteration":
            return solve_iteration(mech.robot, poses).tension
        return solve_aas(mech.robot, poses, length_factors=length_factors).tension

    fit = least_squares(lambda x: (model(x[0]) - ref).ravel(), [factor0], x_scale=[0.1], xtol=1e-12, ftol=1e-12)
    res = model(fit.x[0]) - ref
    dof = max(res.size - 1, 1)
    jtj = float(fit.jac[:, 0] @ fit.jac[:, 0])
    std = float(np.sqrt((res**2).sum() / dof / jtj)) if jtj > 0 else float("nan")
    return AttitudeFit(float(fit.x[0]), std, res, res / ref, float(np.sqrt(np.mean(res**2))))


# The public FAST model's tension limits (CASPR's FAST model; the aas paper states none).
FAST_TENSION_BOUNDS_N = (120000.0, 1200000.0)


def six_tower_robot(mech: SixTowerCDPR, tension_bounds_N=FAST_TENSION_BOUNDS_N, name: str = "fast_six_tower") -> dict:
    """Robot data of the six-tower FAST CDPR (see :func:`fastcdpr.papers.aas.settings.mechanism_from_config`):
    catenary cables from the tower tops B_i to the cabin anchors. The aas paper states no
    tension limits; ``tension_bounds_N`` defaults to the public FAST model's 120-1200 kN."""
    g = abs(mech.gravity)
    cables = [{"name": f"cable {i + 1}", "frame_point": f"B{i + 1}", "platform_point": f"A{i + 1}"} for i in range(6)]
    return {
        "name": name,
        "description": "six-tower FAST CDPR (aas paper, eqs (1)-(2)), catenary cables; points computed with pi = "
        f"{mech.pi_value}",
        "gravity_m_per_s2": g,
        "pose": {"orientation": "zyx"},
        "frame_points_m": named_points("B", mech.tower_points),
        "platform_points_m": named_points("A", mech.anchor_points),
        "platform": {
            "mass_kg": mech.mass,
            "centre_of_mass_m": [float(v) for v in mech.mass_centre],
            "centre_of_mass_frame": "platform" if mech.rotate_mass_centre else "base",
        },
        "cable_defaults": {
            "model": "catenary",
            "ea_N": mech.ea,
            "weight_per_length_N_per_m": mech.linear_density * g,
            "tension_min_N": float(tension_bounds_N[0]),
            "tension_max_N": float(tension_bounds_N[1]),
        },
        "cables": cables,
    }

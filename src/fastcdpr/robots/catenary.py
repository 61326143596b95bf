"""Six catenary cables: a robot's cable forces by the aas paper's two solvers
(:func:`fastcdpr.mechanisms.six_tower.solve_iteration` and ``solve_aas``), which read the
tower tops and cabin anchors of a :class:`~fastcdpr.mechanisms.six_tower.SixTowerCDPR`;
:func:`catenary_mechanism` gives them the robot's own points instead."""

from dataclasses import dataclass
from functools import cached_property

import numpy as np

from fastcdpr.mechanisms.six_tower import SixTowerCDPR
from fastcdpr.robots.model import Robot


@dataclass(frozen=True)
class _PointsCDPR(SixTowerCDPR):
    frame: tuple = ()
    platform: tuple = ()

    @cached_property
    def tower_points(self) -> np.ndarray:
        return np.array(self.frame)

    @cached_property
    def anchor_points(self) -> np.ndarray:
        return np.array(self.platform)


def catenary_mechanism(robot: Robot) -> SixTowerCDPR:
    """The six-cable catenary robot as the aas solvers' mechanism (one EA and one weight per
    length for all cables; the base frame is the world frame, z up)."""
    if robot.m != 6 or not robot.is_("catenary").all():
        raise ValueError(f"{robot.name}: the catenary solvers need six catenary cables")
    ea, w = np.unique(robot.ea), np.unique(robot.weight_per_length)
    if ea.size != 1 or w.size != 1:
        raise ValueError(f"{robot.name}: the catenary solvers need one ea_N and one weight_per_length_N_per_m for all cables")
    g = robot.gravity
    return _PointsCDPR(
        anchor_radius=float(np.max(np.linalg.norm(robot.platform_points, axis=-1))),
        tower_radius=np.nan,
        tower_height=np.nan,
        elastic_modulus=float(ea[0]),
        cross_section=1.0,
        linear_density=float(w[0]) / g,
        gravity=-g,
        mass=robot.mass,
        mass_centre=tuple(float(v) for v in robot.centre_of_mass),
        reflector_radius=np.nan,
        pi_value=np.pi,
        rotate_mass_centre=not robot.com_in_base,
        frame=tuple(map(tuple, robot.frame_points.tolist())),
        platform=tuple(map(tuple, robot.platform_points.tolist())),
    )

"""The :class:`Robot`: an immutable description of any cable robot (frame points, platform
points, one cable model per cable, tension bounds, platform load, cable sets, auxiliary
branches, pose convention), and its statics at batched poses.

Conventions (those of :mod:`fastcdpr.core.cables.straight` and :mod:`fastcdpr.core.wrench_sets`):
vectors are in the base frame (the frame of the frame points); a pose is the platform origin
``position`` (..., 3) m and ``rotation`` (..., 3, 3) in the base frame, and optionally the
rotation of the base frame in the world, ``base_rotation`` (..., 3, 3), gravity acting along
-z of the world (a robot carried by a moving base, like the CDFP under its first-level
platform or the UFM's tilting star frame). The structure matrix ``A`` (..., 6, m) has the
columns [u_i; r_i x u_i], the wrench (N, N m about the platform origin) per newton of
tension; the state point ``q`` (..., 6) is the wrench the cables must supply, minus the
gravity wrench, so that equilibrium is ``A t = q``.
"""

from dataclasses import dataclass, field
from types import MappingProxyType
from typing import NamedTuple

import numpy as np

from fastcdpr.core.cables.outlet import outlet_cable
from fastcdpr.core.cables.pulley import pulley_direction
from fastcdpr.core.cables.straight import cable_geometry, wrench_matrix
from fastcdpr.core.rotations import cross, elementary_matrix, euler_matrix, quaternion_matrix, tilt_matrix
from fastcdpr.core.balance import balances, solve_batched

MODELS = ("straight", "pulley", "catenary")
ORIENTATIONS = {"tilt_torsion": 3, "zyz": 3, "zyx": 3, "xyz": 3, "quaternion": 4}


def read_only(a) -> np.ndarray:
    """A float copy of ``a`` that cannot be written to (the Robot's arrays)."""
    a = np.array(a, dtype=float)
    a.flags.writeable = False
    return a


class UnknownCableSet(KeyError):
    """A cable set name the robot does not know; the message names the known ones."""

    def __str__(self) -> str:
        return str(self.args[0])


@dataclass(frozen=True, eq=False)
class Robot:
    """A cable robot with m cables and a 6-DOF platform (SI units, arrays read-only).

    Per cable i: ``models[i]`` in :data:`MODELS`; ``frame_points[i]`` the frame point it
    leaves from (for a pulley cable the first of its two frame points,
    ``far_frame_points[i]`` the second, NaN otherwise); ``platform_points[i]`` its platform
    attachment point (a pulley cable's pulley centre) in the platform frame;
    ``pulley_radius`` (NaN unless pulley), ``ea`` (N, inf where not given),
    ``weight_per_length`` (N/m of unstrained cable, 0 unless catenary) and the tension
    bounds (N). ``com_in_base``: the centre-of-mass offset is held in base axes instead of
    turning with the platform. A straight cable may leave the frame over an outlet pulley
    (:mod:`fastcdpr.core.cables.outlet`): ``outlet_radius`` (m; NaN for none) and the unit swivel
    ``outlet_axis``, its frame point then the entry point on that axis. ``cable_sets`` name
    subsets of these cables (indices); ``other_cable_sets`` the robots of cable sets made of
    other cables (a CASPR model's ``<cable_set>``s), by name.
    """

    name: str
    cable_names: tuple[str, ...]
    models: tuple[str, ...]
    frame_points: np.ndarray
    far_frame_points: np.ndarray
    platform_points: np.ndarray
    pulley_radius: np.ndarray
    ea: np.ndarray
    weight_per_length: np.ndarray
    tension_min: np.ndarray
    tension_max: np.ndarray
    mass: float
    centre_of_mass: np.ndarray
    com_in_base: bool
    gravity: float
    orientation: str
    cable_sets: MappingProxyType = field(default_factory=lambda: MappingProxyType({}))
    body_edges: np.ndarray = field(default_factory=lambda: read_only(np.zeros((0, 2, 3))))
    branch_names: tuple[str, ...] = ()
    branch_frame_points: np.ndarray = field(default_factory=lambda: read_only(np.zeros((0, 3))))
    branch_platform_points: np.ndarray = field(default_factory=lambda: read_only(np.zeros((0, 3))))
    branch_force_min: np.ndarray = field(default_factory=lambda: read_only(np.zeros(0)))
    branch_force_max: np.ndarray = field(default_factory=lambda: read_only(np.zeros(0)))
    description: str = ""
    source: str = ""
    outlet_radius: np.ndarray | None = None  # (m,) m, NaN where the cable has no outlet pulley
    outlet_axis: np.ndarray | None = None  # (m, 3) unit swivel axes, NaN where none
    other_cable_sets: MappingProxyType = field(default_factory=lambda: MappingProxyType({}))  # name -> Robot

    @property
    def m(self) -> int:
        """Number of cables."""
        return len(self.cable_names)

    @property
    def weight(self) -> float:
        """m g, N."""
        return self.mass * self.gravity

    @property
    def batch_shape(self) -> tuple:
        """Leading axes of a batched robot (one geometry per pose; ``()`` for a robot file):
        its frame and platform points (..., m, 3), pulley radii (..., m) and mass (...)."""
        return np.broadcast_shapes(np.shape(self.frame_points)[:-2], np.shape(self.far_frame_points)[:-2],
                                   np.shape(self.platform_points)[:-2], np.shape(self.pulley_radius)[:-1],
                                   np.shape(self.mass))

    def is_(self, model: str) -> np.ndarray:
        """Boolean mask (m,) of the cables of ``model``."""
        return np.array([k == model for k in self.models])

    def has_outlet(self) -> np.ndarray:
        """Boolean mask (m,) of the cables that leave the frame over an outlet pulley."""
        return np.zeros(self.m, dtype=bool) if self.outlet_radius is None else np.isfinite(self.outlet_radius)

    def subset(self, cable_set: str) -> "Robot":
        """The robot with only the cables of the named cable set (in the set's order), or the
        robot of a set in ``other_cable_sets``; the analyses of :mod:`fastcdpr.core.api` refuse it
        when the set has fewer than six. An unknown name raises :class:`UnknownCableSet`."""
        if cable_set not in self.cable_sets:
            if cable_set in self.other_cable_sets:
                return self.other_cable_sets[cable_set]
            known = sorted({*self.cable_sets, *self.other_cable_sets})
            raise UnknownCableSet(f"{self.name} has no cable set {cable_set!r} (known: {', '.join(known) or 'none'})")
        idx = list(self.cable_sets[cable_set])
        take = lambda a: read_only(np.asarray(a)[idx])  # noqa: E731
        return Robot(
            name=f"{self.name}[{cable_set}]",
            cable_names=tuple(self.cable_names[i] for i in idx),
            models=tuple(self.models[i] for i in idx),
            frame_points=take(self.frame_points),
            far_frame_points=take(self.far_frame_points),
            platform_points=take(self.platform_points),
            pulley_radius=take(self.pulley_radius),
            ea=take(self.ea),
            weight_per_length=take(self.weight_per_length),
            tension_min=take(self.tension_min),
            tension_max=take(self.tension_max),
            mass=self.mass,
            centre_of_mass=self.centre_of_mass,
            com_in_base=self.com_in_base,
            gravity=self.gravity,
            orientation=self.orientation,
            body_edges=self.body_edges,
            branch_names=self.branch_names,
            branch_frame_points=self.branch_frame_points,
            branch_platform_points=self.branch_platform_points,
            branch_force_min=self.branch_force_min,
            branch_force_max=self.branch_force_max,
            description=self.description,
            source=self.source,
            outlet_radius=None if self.outlet_radius is None else take(self.outlet_radius),
            outlet_axis=None if self.outlet_axis is None else take(self.outlet_axis),
        )


class Poses(NamedTuple):
    """Batched platform poses in the base frame (see the module docstring)."""

    position: np.ndarray  # (..., 3) m
    rotation: np.ndarray  # (..., 3, 3)
    base_rotation: np.ndarray | None = None  # (..., 3, 3) base frame in the world; None: identity

    @property
    def shape(self) -> tuple:
        base = () if self.base_rotation is None else np.shape(self.base_rotation)[:-2]
        return np.broadcast_shapes(np.shape(self.position)[:-1], np.shape(self.rotation)[:-2], base)


def rotation_from_angles(orientation: str, values: np.ndarray) -> np.ndarray:
    """Platform rotation (..., 3, 3) from the orientation part of a pose vector (rad):
    ``tilt_torsion`` [azimuth, tilt, torsion] is the zero-torsion tilt of
    :func:`fastcdpr.core.rotations.tilt_matrix` followed by a torsion about the tilted z axis;
    ``zyz``/``zyx``/``xyz`` intrinsic Euler angles; ``quaternion`` scalar first (normalised)."""
    values = np.asarray(values, dtype=float)
    if orientation not in ORIENTATIONS:
        raise ValueError(f"orientation must be one of {sorted(ORIENTATIONS)}, got {orientation!r}")
    if values.shape[-1] != ORIENTATIONS[orientation]:
        raise ValueError(f"{orientation} needs {ORIENTATIONS[orientation]} numbers, got {values.shape[-1]}")
    if orientation == "tilt_torsion":
        return tilt_matrix(values[..., 0], values[..., 1]) @ elementary_matrix("z", values[..., 2])
    if orientation == "quaternion":
        return quaternion_matrix(values / np.linalg.norm(values, axis=-1, keepdims=True))
    return euler_matrix(orientation.upper(), values)


def as_poses(robot: Robot, poses) -> Poses:
    """A :class:`Poses` from a :class:`Poses` or a pose-vector array (..., 3 + k):
    position (m) then the robot's orientation convention (rad)."""
    if isinstance(poses, Poses):
        return poses
    x = np.asarray(poses, dtype=float)
    k = ORIENTATIONS[robot.orientation]
    if x.shape[-1] != 3 + k:
        raise ValueError(f"{robot.name}: a pose vector is [x, y, z] + {k} {robot.orientation} numbers, got {x.shape[-1]}")
    return Poses(x[..., :3], rotation_from_angles(robot.orientation, x[..., 3:]))


class Statics(NamedTuple):
    """The straight-line statics of a robot at batched poses (see the module docstring)."""

    A: np.ndarray  # structure matrix (..., 6, m)
    q: np.ndarray  # state point (..., 6)
    arms: np.ndarray  # R a_i, platform origin to attachment, base frame (..., m, 3)
    chords: np.ndarray  # attachment to frame point (..., m, 3); pulley cables: to the first frame point


def gravity_wrench(robot: Robot, poses: Poses) -> np.ndarray:
    """Gravity force and moment about the platform origin in the base frame (..., 6)."""
    shape = np.broadcast_shapes(poses.shape, np.shape(robot.mass))
    down = -robot.gravity * np.asarray(robot.mass, dtype=float)[..., None]  # (..., 1)
    wrench = np.zeros(shape + (6,))
    if poses.base_rotation is None:
        wrench[..., 2:3] = down
    else:  # R^T [0, 0, -m g]: the third row of R (a component at a time: one strided run each)
        third_row = np.asarray(poses.base_rotation)[..., 2, :]
        for k in range(3):
            np.multiply(down[..., 0], third_row[..., k], out=wrench[..., k])
    com = robot.centre_of_mass
    if com.any():
        arm = np.broadcast_to(com, shape + (3,)) if robot.com_in_base else np.einsum("...ij,j->...i", poses.rotation, com)
        wrench[..., 3:] = cross(arm, wrench[..., :3])
    return wrench


def _core_first(a: np.ndarray) -> np.ndarray:
    """The view (3, m, ...) of a (..., 3, m) array."""
    return a.transpose((a.ndim - 2, a.ndim - 1, *range(a.ndim - 2)))


def _core_last(a: np.ndarray) -> np.ndarray:
    """The view (..., 3, m) of a (3, m, ...) array (inverse of :func:`_core_first`)."""
    return a.transpose((*range(2, a.ndim), 0, 1))


def statics(robot: Robot, poses) -> Statics:
    """Structure matrix and state point at batched poses, the one structure matrix of every
    cable model. Straight and catenary cables use the chord (a catenary's straight-cable
    limit; see :mod:`fastcdpr.core.wrench_set_sag` for sag); pulley cables the force direction of
    :func:`fastcdpr.core.cables.pulley.pulley_direction` (the resultant on the pulley per newton,
    eqs (7)-(11) of the ufm paper); cables over an outlet pulley the direction from the
    attachment to the tangent point (:func:`fastcdpr.core.cables.outlet.outlet_cable`). The robot may be batched (:attr:`Robot.batch_shape`):
    its points, radii and mass broadcast with the poses (one geometry per pose).

    Vectors are held as (..., 3, m) arrays, the layout of A's rows: this is the inner loop
    of every study."""
    poses = as_poses(robot, poses)
    A, q, arms, centres, chords = _structure(robot, poses)
    if chords is None:  # in the memory layout of the other cable models
        chords = np.ascontiguousarray(np.swapaxes(robot.frame_points, -1, -2) - centres)
    chords = np.broadcast_to(chords, arms.shape)
    return Statics(A, q, np.swapaxes(arms, -1, -2), np.swapaxes(chords, -1, -2))


def _structure(robot: Robot, poses: Poses) -> tuple:
    """A, q, the arms (broadcast to the poses) and the attachment points (..., 3, m) of
    :func:`statics`, and the chords: None for a robot of pulley cables only, whose A needs
    none (the square solve of the UFM skips them; its centres are held component-first)."""
    shape = np.broadcast_shapes(poses.shape, robot.batch_shape)
    m = robot.m
    points = np.ascontiguousarray(np.swapaxes(robot.platform_points, -1, -2))  # contiguous: a faster matmul
    arms = np.asarray(poses.rotation) @ points  # R a_i, (..., 3, m)
    position = np.broadcast_to(np.asarray(poses.position)[..., None], shape + (3, 1))  # a pose for each geometry
    pulley = robot.is_("pulley")
    if pulley.all():
        # The same numbers held component-first, (3, m, ...) in memory: each row of the pulley
        # geometry and of arm x u is then one contiguous run instead of m-element pieces.
        first = _core_first(np.broadcast_to(arms, shape + (3, m))).copy()
        moment_arms = _core_last(first)
        centres = _core_last(first + _core_first(position))
        u = pulley_direction(robot.frame_points, robot.far_frame_points, np.swapaxes(centres, -1, -2), robot.pulley_radius)
        chords = None
    else:
        moment_arms = arms
        centres = arms + position
        chords = np.swapaxes(robot.frame_points, -1, -2) - centres
        with np.errstate(invalid="ignore", divide="ignore"):
            u = chords / np.sqrt(np.sum(chords * chords, axis=-2, keepdims=True))
        u = np.broadcast_to(u, shape + (3, m)).copy()
        if pulley.any():
            pick = lambda v, tail: np.broadcast_to(v, shape + (m,) + tail)[..., pulley, *(slice(None),) * len(tail)]  # noqa: E731
            centre = np.swapaxes(np.broadcast_to(centres, shape + (3, m))[..., pulley], -1, -2)
            u[..., pulley] = np.stack(pulley_direction(pick(robot.frame_points, (3,)), pick(robot.far_frame_points, (3,)),
                                                       centre, pick(robot.pulley_radius, ())), axis=-2)
        outlet = robot.has_outlet()
        if outlet.any():
            anchor = np.swapaxes(np.broadcast_to(centres, shape + (3, m))[..., outlet], -1, -2)
            cable = outlet_cable(robot.frame_points[..., outlet, :], robot.outlet_axis[..., outlet, :],
                                 robot.outlet_radius[..., outlet], anchor)
            u[..., outlet] = np.swapaxes(cable.direction, -1, -2)
        u = (u[..., 0, :], u[..., 1, :], u[..., 2, :])
    moment_arms = np.broadcast_to(moment_arms, shape + (3, m))
    ax, ay, az = moment_arms[..., 0, :], moment_arms[..., 1, :], moment_arms[..., 2, :]
    A = np.empty(shape + (6, m))
    A[..., 0, :], A[..., 1, :], A[..., 2, :] = u
    A[..., 3, :] = ay * u[2] - az * u[1]  # arm x u
    A[..., 4, :] = az * u[0] - ax * u[2]
    A[..., 5, :] = ax * u[1] - ay * u[0]
    return A, -gravity_wrench(robot, poses), np.broadcast_to(arms, shape + (3, m)), centres, chords


def square_tensions(robot: Robot, poses) -> np.ndarray:
    """The tensions (..., 6) N that hold the weight when there are six cables: the unique
    solution of A t = q, NaN where no tensions balance it (singular poses)."""
    if robot.m != 6:
        raise ValueError(f"the square solve needs six cables, {robot.name} has {robot.m}")
    A, q = _structure(robot, as_poses(robot, poses))[:2]
    t = solve_batched(A, q)
    t[~balances(A, t, q)] = np.nan
    return t


def branch_matrix(robot: Robot, poses) -> np.ndarray:
    """Auxiliary wrench matrix ``Wa`` (..., 6, s) of the robot's branches at the poses
    (eq (11) of the cdfp paper): branch j pushes its platform point away from its frame
    point with its force (N)."""
    poses = as_poses(robot, poses)
    shape = poses.shape
    position = np.broadcast_to(poses.position, shape + (3,))
    rotation = np.broadcast_to(poses.rotation, shape + (3, 3))
    geo = cable_geometry(robot.branch_frame_points, robot.branch_platform_points, position, rotation)
    return wrench_matrix(-geo.direction, geo.arm)

"""The :class:`Robot`: an immutable description of any cable robot (frame points, platform
points, one cable model per cable, tension bounds, platform load, cable sets, auxiliary
branches, pose convention), and its statics at batched poses.

Conventions (those of :mod:`fastcdpr.core.cables` and :mod:`fastcdpr.core.wrench_sets`):
vectors are in the base frame (the frame of the frame points); a pose is the platform origin
``position`` (..., 3) m and ``rotation`` (..., 3, 3) in the base frame, and optionally the
rotation of the base frame in the world, ``base_rotation`` (..., 3, 3), gravity acting along
-z of the world (a robot carried by a moving base, like the CDFP under its first-level
platform or the UFM's tilting star frame). The structure matrix ``A`` (..., 6, m) has the
columns [u_i; r_i x u_i], the wrench (N, N m about the platform origin) per newton of
tension; the state point ``q`` (..., 6) is the wrench the cables must supply, minus the
gravity wrench, so that equilibrium is ``A t = q``.
"""

from dataclasses import dataclass, field, replace
from types import MappingProxyType
from typing import NamedTuple

import numpy as np

from fastcdpr.core.cables.model import CableModel, read_only
from fastcdpr.core.cables.straight import cable_geometry, wrench_matrix
from fastcdpr.core.rotations import cross, elementary_matrix, euler_matrix, quaternion_matrix, tilt_matrix
from fastcdpr.core.balance import balances, solve_batched

ORIENTATIONS = {"tilt_torsion": 3, "zyz": 3, "zyx": 3, "xyz": 3, "quaternion": 4}


class UnknownCableSet(KeyError):
    """A cable set name the robot does not know; the message names the known ones."""

    def __str__(self) -> str:
        return str(self.args[0])


@dataclass(frozen=True, eq=False)
class Robot:
    """A cable robot with m cables and a 6-DOF platform (SI units, arrays read-only).

    ``cables``: one group per cable model (:class:`fastcdpr.core.cables.model.CableModel`, the
    registry :data:`fastcdpr.core.cables.registry.MODELS`), each with the positions of its cables
    in the robot's cable order and the model's own per-cable data (a pulley cable's second
    frame point and radius, an outlet pulley's radius and swivel axis, a catenary's weight).
    Per cable i, whatever its model: ``frame_points[i]`` the frame point it leaves from (a
    pulley cable's first), ``platform_points[i]`` its platform attachment point (a pulley
    cable's pulley centre) in the platform frame, ``ea`` (N, inf where not given) and the
    tension bounds (N). ``com_in_base``: the centre-of-mass offset is held in base axes
    instead of turning with the platform. ``cable_sets`` name subsets of these cables
    (indices); ``other_cable_sets`` the robots of cable sets made of other cables (a CASPR
    model's ``<cable_set>``s), by name.
    """

    name: str
    cable_names: tuple[str, ...]
    cables: tuple[CableModel, ...]
    frame_points: np.ndarray
    platform_points: np.ndarray
    ea: np.ndarray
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
    other_cable_sets: MappingProxyType = field(default_factory=lambda: MappingProxyType({}))  # name -> Robot

    PER_CABLE = {"frame_points": -2, "platform_points": -2, "ea": -1, "tension_min": -1, "tension_max": -1}  # cable axis

    def __post_init__(self):
        owned = np.sort(np.concatenate([np.asarray(g.index, dtype=int) for g in self.cables] or [np.zeros(0, int)]))
        if not np.array_equal(owned, np.arange(len(self.cable_names))):
            raise ValueError(f"{self.name}: the cable groups must hold each of the {len(self.cable_names)} cables once")

    @property
    def m(self) -> int:
        """Number of cables."""
        return len(self.cable_names)

    @property
    def weight(self) -> float:
        """m g, N."""
        return self.mass * self.gravity

    @property
    def models(self) -> tuple[str, ...]:
        """The model each cable's robot-file entry names (``straight`` for a cable over an
        outlet pulley, a variant of it), in cable order."""
        names = [""] * self.m
        for group in self.cables:
            for i in group.index:
                names[i] = group.file_model
        return tuple(names)

    def is_(self, model: str) -> np.ndarray:
        """Boolean mask (m,) of the cables whose entry names ``model``."""
        return np.array([k == model for k in self.models])

    @property
    def weight_per_length(self) -> np.ndarray:
        """N/m of unstrained cable (m,): the catenary cables' weight, 0 for massless models."""
        w = np.zeros(self.m)
        for group in self.cables:
            w[group.index] = getattr(group, "weight_per_length", 0.0)
        w.flags.writeable = False
        return w

    @property
    def batch_shape(self) -> tuple:
        """Leading axes of a batched robot (one geometry per pose; ``()`` for a robot file):
        its frame and platform points (..., m, 3), its models' per-cable data and mass (...)."""
        return np.broadcast_shapes(np.shape(self.frame_points)[:-2], np.shape(self.platform_points)[:-2],
                                   *(s for g in self.cables for s in g.batch_shapes()), np.shape(self.mass))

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
        groups = []
        for group in self.cables:
            mine = {int(i): row for row, i in enumerate(group.index)}
            positions = [j for j, i in enumerate(idx) if i in mine]
            if positions:
                groups.append(group.take([mine[idx[j]] for j in positions], positions))
        arrays = {name: read_only(np.take(getattr(self, name), idx, axis=axis)) for name, axis in self.PER_CABLE.items()}
        return replace(self, name=f"{self.name}[{cable_set}]", cable_names=tuple(self.cable_names[i] for i in idx),
                       cables=tuple(groups), cable_sets=MappingProxyType({}), other_cable_sets=MappingProxyType({}),
                       **arrays)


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
    cable model: each group of :attr:`Robot.cables` gives the force directions of its cables
    (:meth:`~fastcdpr.core.cables.model.CableModel.directions`; straight and catenary cables
    their chords, a catenary's straight-cable limit, see :mod:`fastcdpr.core.wrench_set_sag` for
    sag; pulley cables the resultant on the pulley per newton, eqs (7)-(11) of the ufm paper;
    cables over an outlet pulley the direction to the tangent point). The robot may be batched (:attr:`Robot.batch_shape`):
    its points, per-cable data and mass broadcast with the poses (one geometry per pose).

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
    :func:`statics`, and the chords: None for a robot of one model that asks for the
    component-first layout (the pulley cables of the UFM, whose square solve needs no chords)."""
    shape = np.broadcast_shapes(poses.shape, robot.batch_shape)
    m = robot.m
    points = np.ascontiguousarray(np.swapaxes(robot.platform_points, -1, -2))  # contiguous: a faster matmul
    arms = np.asarray(poses.rotation) @ points  # R a_i, (..., 3, m)
    position = np.broadcast_to(np.asarray(poses.position)[..., None], shape + (3, 1))  # a pose for each geometry
    groups = robot.cables
    if len(groups) == 1 and groups[0].component_first:
        # The same numbers held component-first, (3, m, ...) in memory: each row of the cable
        # geometry and of arm x u is then one contiguous run instead of m-element pieces.
        first = _core_first(np.broadcast_to(arms, shape + (3, m))).copy()
        moment_arms = _core_last(first)
        centres = _core_last(first + _core_first(position))
        u = groups[0].directions(robot.frame_points, centres, None)
        chords = None
    else:
        moment_arms = arms
        centres = arms + position
        chords = np.swapaxes(robot.frame_points, -1, -2) - centres
        if len(groups) == 1:
            u = groups[0].directions(robot.frame_points, centres, chords)
        else:
            u = np.empty(shape + (3, m))
            for g in groups:
                u[..., :, g.index] = np.stack(g.directions(robot.frame_points[..., g.index, :], centres[..., g.index],
                                                           chords[..., g.index]), axis=-2)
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

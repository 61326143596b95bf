"""Straight (massless, inextensible) cables: structure matrix of a cable robot, eqs (A1)-(A3)
of the cdfp paper.

Cable i runs from its anchor A_i on the moving platform to its outlet point B_i on the base
and pulls A_i towards B_i. With ``a_i`` the platform-frame anchor, ``R`` the platform
rotation and ``p`` the platform centre (both in the base frame), the cable vector is
l_i = b_i - (p + R a_i) (eq (A1), written from A_i to B_i as the text describes it), its unit
vector e_i = l_i / |l_i| (eq (A2)) and the wrench per unit tension about the platform centre
is [e_i; (R a_i) x e_i] (eq (A3), ``J^T``). The structure matrix has these columns, so the
cables supply the wrench ``A @ t`` for tensions ``t``. Lengths in m, batched over leading
axes of ``position`` and ``rotation``.
"""

from dataclasses import dataclass
from typing import NamedTuple

import numpy as np

from fastcdpr.core.cables.model import CableModel
from fastcdpr.core.cables.registry import register
from fastcdpr.core.rotations import elementary_matrix


class CableGeometry(NamedTuple):
    """Straight-cable geometry, batched like the pose: ``(..., m, 3)`` vectors, ``(..., m)`` lengths."""

    vector: np.ndarray  # l_i = B_i - A_i, eq (A1), m
    length: np.ndarray  # |l_i|, m
    direction: np.ndarray  # e_i, eq (A2), unit
    arm: np.ndarray  # R a_i, from the platform centre to A_i in the base frame, m


def cable_geometry(
    outlets: np.ndarray, anchors: np.ndarray, position: np.ndarray, rotation: np.ndarray
) -> CableGeometry:
    """Cable vectors, lengths, unit directions and moment arms, eqs (A1)-(A2).

    ``outlets`` (m, 3): points B_i in the base frame; ``anchors`` (m, 3): points A_i in the
    platform frame; ``position`` (..., 3) and ``rotation`` (..., 3, 3): platform centre and
    orientation in the base frame.
    """
    outlets = np.asarray(outlets, dtype=float)
    anchors = np.asarray(anchors, dtype=float)
    position = np.asarray(position, dtype=float)
    rotation = np.asarray(rotation, dtype=float)
    arm = np.einsum("...jk,ik->...ij", rotation, anchors)
    vector = outlets - (position[..., None, :] + arm)
    length = np.linalg.norm(vector, axis=-1)
    with np.errstate(invalid="ignore", divide="ignore"):
        direction = vector / length[..., None]
    return CableGeometry(vector, length, direction, arm)


def wrench_matrix(direction: np.ndarray, arm: np.ndarray) -> np.ndarray:
    """Structure matrix ``(..., 6, m)`` from unit directions and moment arms ``(..., m, 3)``:
    column i is [e_i; arm_i x e_i], the wrench (N, N m) per newton of tension, eq (A3)."""
    direction = np.asarray(direction, dtype=float)
    arm = np.asarray(arm, dtype=float)
    moment = np.cross(arm, direction)
    return np.swapaxes(np.concatenate([direction, moment], axis=-1), -1, -2)


def structure_matrix(
    outlets: np.ndarray, anchors: np.ndarray, position: np.ndarray, rotation: np.ndarray
) -> np.ndarray:
    """Structure matrix ``(..., 6, m)`` of a spatial straight-cable robot, eqs (A1)-(A3):
    the cables supply the wrench ``A @ t`` (force in N, moment about the platform centre in
    N m) for tensions ``t`` (N). Arguments as in :func:`cable_geometry`."""
    geo = cable_geometry(outlets, anchors, position, rotation)
    return wrench_matrix(geo.direction, geo.arm)


def planar_structure_matrix(
    outlets: np.ndarray, anchors: np.ndarray, position: np.ndarray, angle: np.ndarray, dof: int = 3
) -> np.ndarray:
    """Structure matrix of a planar cable robot in the x-z plane (Fig. 5 of the cdfp paper).

    ``outlets`` (m, 2): B_i as (x, z) in the base frame; ``anchors`` (m, 2): A_i in the
    platform frame; ``position`` (..., 2): platform centre; ``angle`` (...): right-handed
    rotation about +y (rad), mapping (x, z) to (c x + s z, -s x + c z). ``dof=3`` gives rows
    [F_x, F_z, M_y] with M_y = z F_x - x F_z (the y component of arm x force); ``dof=2``
    (a point mass, arms ignored) gives [F_x, F_z]. Shape ``(..., dof, m)``. These are rows of
    :func:`structure_matrix` of the points lifted to the plane y = 0.
    """
    if dof not in (2, 3):
        raise ValueError("dof must be 2 or 3")
    lift = lambda p: np.insert(np.asarray(p, dtype=float), 1, 0.0, axis=-1)  # noqa: E731  (x, z) -> (x, 0, z)
    anchors = np.asarray(anchors, dtype=float) * (dof == 3)
    A = structure_matrix(lift(outlets), lift(anchors), lift(position), elementary_matrix("y", angle))
    return A[..., [0, 2, 4][:dof], :]


@register
@dataclass(frozen=True, eq=False)
class StraightCables(CableModel):
    """Straight cables as a model of :mod:`fastcdpr.core.cables` (the chord from the platform point
    to the frame point, eqs (A1)-(A3)): no per-cable data of its own."""

    name = "straight"
    needs = ("frame_point", "platform_point", "tension_min_N", "tension_max_N")
    forbids = ("frame_points", "radius_m", "weight_per_length_N_per_m")
    schema = {"frame_point": {"type": "string"}}
    summary = "straight: massless chord from frame_point to platform_point"

    @classmethod
    def read(cls, cable, point, fail):
        return point(("frame_point",), cable["frame_point"]), {}

    def directions(self, frame, centres, chords):
        """The unit chords (eq (A2)), normalised in the (..., 3, k) layout of ``chords``."""
        with np.errstate(invalid="ignore", divide="ignore"):
            u = chords / np.sqrt(np.sum(chords * chords, axis=-2, keepdims=True))
        return u[..., 0, :], u[..., 1, :], u[..., 2, :]

    def lengths(self, frame, attach):
        return np.linalg.norm(frame - attach, axis=-1)

    def gradients(self, frame, attach):
        """dL/dA = -e and de/dA = -(I - e e^T)/L of the chord e = (B - A)/L."""
        chord = frame - attach
        length = np.linalg.norm(chord, axis=-1)
        with np.errstate(invalid="ignore", divide="ignore"):
            u = chord / length[..., None]
            d_dir = -(np.eye(3) - u[..., :, None] * u[..., None, :]) / length[..., None, None]
        return length, u, -u, d_dir

    def segments(self, frame, attach):
        return [(attach, np.broadcast_to(frame, attach.shape))]

"""A straight cable that leaves the frame over a swivelling outlet pulley (as on real winches
and in CASPR-style models), batched over leading axes; lengths in m, angles in rad.

The cable arrives along the pulley's swivel axis ``a`` (unit, pointing from the entry point
towards the winch) at the entry point B on that axis, wraps round the pulley of radius r and
leaves it tangentially towards the platform attachment A. The pulley swivels about ``a`` so
that its plane contains A: with ``v = A - B``, ``h = v . a`` and ``e`` the unit vector of
``v - h a`` (the direction from the axis towards A, undefined when A lies on the axis), the
pulley centre is ``C = B + r e``. In the pulley plane (coordinates along ``e`` and ``a``
from C), ``A - C = (rho - r, h)`` with ``rho = |v - h a|``, at angle ``phi_A`` and distance
``D``; the cable leaves at the tangent point ``T`` at angle ``phi_T = phi_A - arccos(r/D)``,
after wrapping ``beta = (phi_T - pi) mod 2 pi`` from B (angle pi), and runs ``sqrt(D^2 - r^2)``
to A. Its length is ``r beta + sqrt(D^2 - r^2)`` (from B), and it pulls A towards T: the unit
vector from A to T is the force direction per newton of tension, and (the tangent property)
minus the derivative of the length with respect to A. With ``r -> 0`` the cable is the
straight chord from A to B.
"""

from dataclasses import dataclass
from typing import NamedTuple

import numpy as np

from fastcdpr.core.cables.model import per_cable
from fastcdpr.core.cables.registry import register
from fastcdpr.core.cables.straight import StraightCables


class OutletCable(NamedTuple):
    """Geometry of cables over outlet pulleys (batched like the inputs)."""

    tangent: np.ndarray  # T, where the cable leaves the pulley (..., 3), m
    wrap: np.ndarray  # beta, wrap angle from the entry point (...), rad
    length: np.ndarray  # r beta + |A - T| (...), m
    direction: np.ndarray  # unit vector from A towards T (..., 3)


def outlet_cable(entry, axis, radius, anchor) -> OutletCable:
    """Tangent point, wrap angle, length and force direction of cables from the entry points
    ``entry`` B (..., 3) over pulleys of radius ``radius`` r (...) swivelling about the unit
    axes ``axis`` (..., 3), to the attachment points ``anchor`` A (..., 3), all in one frame."""
    entry, axis, anchor = (np.asarray(x, dtype=float) for x in (entry, axis, anchor))
    radius = np.asarray(radius, dtype=float)
    v = anchor - entry
    h = np.sum(v * axis, axis=-1)
    radial = v - h[..., None] * axis
    rho = np.linalg.norm(radial, axis=-1)
    e = radial / rho[..., None]
    x, dist = rho - radius, np.hypot(rho - radius, h)
    phi_t = np.arctan2(h, x) - np.arccos(radius / dist)
    wrap = np.mod(phi_t - np.pi, 2.0 * np.pi)
    tangent = entry + (radius * (1.0 + np.cos(phi_t)))[..., None] * e + (radius * np.sin(phi_t))[..., None] * axis
    free = np.sqrt(dist * dist - radius * radius)
    direction = (tangent - anchor) / free[..., None]
    return OutletCable(tangent, wrap, radius * wrap + free, direction)


def outlet_direction_gradient(entry, axis, radius, anchor) -> np.ndarray:
    """d(direction)/dA (..., 3, 3) of :func:`outlet_cable`: with d the direction, l the free
    length, w = a x e the normal of the pulley plane and t = r (1 + cos phi_T) the tangent
    point's distance from the swivel axis, dd/dA = (t / rho w w^T - (I - d d^T)) / l (the
    tangent point slides along d, which d's derivative does not see, and swings with the
    plane by (w . dA) / rho about the axis). With r -> 0: -(I - d d^T) / l, the chord's."""
    entry, axis, anchor = (np.asarray(x, dtype=float) for x in (entry, axis, anchor))
    cable = outlet_cable(entry, axis, radius, anchor)
    v = anchor - entry
    radial = v - np.sum(v * axis, axis=-1)[..., None] * axis
    rho = np.linalg.norm(radial, axis=-1)
    w = np.cross(axis, radial / rho[..., None])
    t = cable.tangent - entry
    t_radial = np.linalg.norm(t - np.sum(t * axis, axis=-1)[..., None] * axis, axis=-1)
    d = cable.direction
    free = np.linalg.norm(cable.tangent - anchor, axis=-1)
    swing = (t_radial / rho)[..., None, None] * w[..., :, None] * w[..., None, :]
    return (swing - (np.eye(3) - d[..., :, None] * d[..., None, :])) / free[..., None, None]


@register
@dataclass(frozen=True, eq=False)
class OutletCables(StraightCables):
    """Straight cables over outlet pulleys as a model of :mod:`fastcdpr.core.cables`: a variant of
    ``straight`` in a robot file (a straight cable with an ``outlet``), its frame point the
    entry point B. Interference takes the chord from A to B (the pulley's few centimetres
    left out)."""

    radius: np.ndarray = per_cable(doc="pulley radius r (..., k), m")
    axis: np.ndarray = per_cable(vector=True, doc="unit swivel axis a (..., k, 3), towards the winch")

    name = "outlet"
    file_model = "straight"
    schema = {"outlet": {
        "type": "object", "additionalProperties": False, "required": ["radius_m", "axis"],
        "description": "straight cables: the cable leaves the frame over a pulley of radius_m that swivels "
                       "about axis (pointing from frame_point, the entry point on the axis, towards the winch)",
        "properties": {"radius_m": {"$ref": "#/$defs/radius"}, "axis": {"$ref": "#/$defs/point"}}}}

    @classmethod
    def selects(cls, cable):
        return "outlet" in cable

    @classmethod
    def read(cls, cable, point, fail):
        entry = point(("frame_point",), cable["frame_point"])
        axis = np.asarray(cable["outlet"]["axis"], dtype=float)
        if not np.linalg.norm(axis) > 0:
            fail(("outlet", "axis"), "the swivel axis must not be zero")
        return entry, {"radius": cable["outlet"]["radius_m"], "axis": axis / np.linalg.norm(axis)}

    def directions(self, frame, centres, chords):
        """The unit vectors from the attachment towards the tangent points (:func:`outlet_cable`)."""
        d = outlet_cable(frame, self.axis, self.radius, np.swapaxes(centres, -1, -2)).direction
        return d[..., 0], d[..., 1], d[..., 2]

    def lengths(self, frame, attach):
        return outlet_cable(frame, self.axis, self.radius, attach).length

    def gradients(self, frame, attach):
        """dL/dA = -d (the tangent property) and :func:`outlet_direction_gradient`."""
        cable = outlet_cable(frame, self.axis, self.radius, attach)
        return cable.length, cable.direction, -cable.direction, outlet_direction_gradient(frame, self.axis, self.radius, attach)

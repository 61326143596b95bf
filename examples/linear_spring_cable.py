"""A cable model of your own: a straight cable in series with a linear spring (as CASPR's
LinearSpringCable), registered, written in a robot file and analysed (docs/architecture.md,
"Adding a cable model"; tests/test_cable_models.py checks it against the straight model)."""

from dataclasses import dataclass

import numpy as np

from fastcdpr.core.cables.model import per_cable
from fastcdpr.core.cables.registry import register
from fastcdpr.core.cables.straight import StraightCables


@register
@dataclass(frozen=True, eq=False)
class LinearSpringCables(StraightCables):
    """Straight cables of spring constant k (N/m): T = k (L - L0), so the unstrained length is
    L0 = L - T/k and dT/dL = k whatever the tension. Geometry, structure matrix and
    interference are the straight chord's (inherited); only the stiffness differs."""

    spring_constant: np.ndarray = per_cable(doc="k (..., k), N/m")

    name = "linear_spring"
    needs = ("frame_point", "platform_point", "spring_constant_N_per_m", "tension_min_N", "tension_max_N")
    forbids = ("frame_points", "radius_m", "weight_per_length_N_per_m", "outlet", "ea_N")
    schema = {"frame_point": {"type": "string"},
              "spring_constant_N_per_m": {"type": "number", "exclusiveMinimum": 0, "maximum": 1.0e+15}}
    summary = "linear_spring: straight cable whose tension is spring_constant_N_per_m times its stretch"

    @classmethod
    def read(cls, cable, point, fail):
        return point(("frame_point",), cable["frame_point"]), {"spring_constant": cable["spring_constant_N_per_m"]}

    def axial_stiffness(self, length, tension, ea):
        return np.broadcast_to(self.spring_constant, np.shape(length))


if __name__ == "__main__":
    import fastcdpr as fc
    from fastcdpr.core.robots import robot_from_text

    cogiro = fc.load_robot(fc.shipped_robot("cogiro"))
    text = fc.shipped_robot("cogiro").read_text().replace("model: straight", "model: linear_spring, spring_constant_N_per_m: 2.0e+5")
    springs = robot_from_text(text, "cogiro_springs.yaml")
    pose = [0.0, 0.0, 2.0, 0.0, 0.0, 0.0]
    print("models:", springs.models[0], "x", springs.m, "; structure matrices equal:",
          np.array_equal(fc.robots.statics(springs, pose).A, fc.robots.statics(cogiro, pose).A))
    print("stiffness diagonal (N/m, N m/rad):", np.round(np.diagonal(fc.stiffness(springs, pose).stiffness), 0))

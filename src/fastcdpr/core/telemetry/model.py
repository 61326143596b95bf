"""The six-tower model's cable tensions at both ends of each cable, and their derivative with
respect to the mass centre r_e, for the iteration method and AAS. SI units.

Ends: ``cabin`` is the lower end at the cabin anchor A_i (where the aas paper's sensors sit,
"as close as possible to the anchor points A[i]"), ``tower`` the upper end at the tower top
B_i. The tower-end tension is ``T_1 = sqrt(F_l^2 + (F_z + rho g s_0)^2)`` (aas eq (6)) with
the unstrained length ``s_0`` at which the catenary with lower-end force ``F`` spans the cable's
horizontal chord ``L_h`` (eqs (14)-(15)); for the iteration method this is its own ``s_0``, for
AAS (which has no ``s_0``) it completes the approximate solution consistently.

Derivatives in r_e (m): AAS is affine in r_e (it enters only the right-hand side ``B`` of eq
(26)), so its force is ``F(r_e) = F(0) + (dF/dr_e) r_e`` exactly; the iteration method's
derivative is the implicit derivative of its 24 equations, ``dx/dr_e = -J^-1 dres/dr_e``.
"""

import dataclasses
from typing import NamedTuple

import numpy as np

from fastcdpr.core.cables.catenary import catenary_end_point_and_jacobian, failure_message
from fastcdpr.core.cables.straight import cable_geometry
from fastcdpr.core.catenary_settings import CatenarySolverSettings
from fastcdpr.core.robots.catenary_solvers import DOWN, iteration_residual_and_jacobian, solve_aas, solve_iteration
from fastcdpr.core.robots.model import Poses, Robot, gravity_wrench, read_only

ENDS = ("cabin", "tower")
METHODS = ("iteration", "aas")


class ModelForces(NamedTuple):
    """``force`` (n, 6, 3) N at the lower ends, ``d_force`` (n, 6, 3, 3) its derivative with
    respect to r_e (N/m, last axis the component of r_e), ``valid`` (n) bool (AAS: no pushing
    cable; iteration: converged)."""

    force: np.ndarray
    d_force: np.ndarray
    valid: np.ndarray


def with_mass_centre(robot: Robot, mass_centre) -> Robot:
    """The robot with its centre of mass r_e (3,) m replaced."""
    return dataclasses.replace(robot, centre_of_mass=read_only(mass_centre))


def _mass_centre_gradient(robot: Robot, rotation) -> np.ndarray:
    """d arm / d r_e (n, 3, 3) of gravity's moment: ``R`` when the mass centre turns with the
    cabin, else ``I``."""
    if robot.com_in_base:
        return np.broadcast_to(np.eye(3), np.shape(rotation))
    return np.asarray(rotation, dtype=float)


def aas_forces(robot: Robot, positions, rotations, mass_centre, aas_kwargs: dict) -> ModelForces:
    """AAS lower-end forces at r_e = ``mass_centre`` (3,) m and their exact derivative in r_e,
    from the affine dependence: one solve at r_e = 0 and one per unit vector of r_e."""
    poses = Poses(positions, rotations)
    base = solve_aas(with_mass_centre(robot, np.zeros(3)), poses, **aas_kwargs)
    unit = [solve_aas(with_mass_centre(robot, e), poses, **aas_kwargs) for e in np.eye(3)]
    d_force = np.stack([u.force - base.force for u in unit], axis=-1)
    force = base.force + d_force @ np.asarray(mass_centre, dtype=float)
    return ModelForces(force, d_force, np.hypot(force[..., 0], force[..., 1]).min(axis=-1) > 0.0)


def iteration_forces(robot: Robot, positions, rotations, iteration_kwargs: dict) -> ModelForces:
    """Iteration-method lower-end forces at the robot's centre of mass and their implicit
    derivative in r_e: gravity's moment about O' (rows (23)-(25) of the residual) is
    ``arm x (0, 0, -m g)``, linear in r_e."""
    poses = Poses(positions, rotations)
    sol = solve_iteration(robot, poses, raise_on_failure=False, **iteration_kwargs)
    _, jac = iteration_residual_and_jacobian(robot, poses, sol.force, sol.unstrained_length)
    de = _mass_centre_gradient(robot, rotations)
    weight = gravity_wrench(robot, poses)[..., None, :3]  # (n, 1, 3)
    d_res = np.zeros(jac.shape[:-2] + (24, 3))
    d_res[..., 21:, :] = np.swapaxes(np.cross(np.swapaxes(de, -1, -2), weight), -1, -2)
    dx = -np.linalg.solve(jac, d_res).reshape(jac.shape[:-2] + (6, 4, 3))
    return ModelForces(sol.force, dx[..., :3, :], sol.converged)


def model_forces(robot: Robot, method: str, positions, rotations, mass_centre,
                 solver: CatenarySolverSettings) -> ModelForces:
    """Lower-end forces by ``method`` ('iteration' or 'aas') at r_e = ``mass_centre``, with the
    two solvers' ``solver`` settings."""
    if method == "aas":
        return aas_forces(robot, positions, rotations, mass_centre, solver.aas_kwargs)
    if method == "iteration":
        return iteration_forces(with_mass_centre(robot, mass_centre), positions, rotations, solver.iteration_kwargs)
    raise ValueError(f"unknown method {method!r}; expected one of {METHODS}")


def spanning_length(robot: Robot, force, chord, *, tol: float = 1e-9, max_iter: int = 50):
    """Unstrained length s_0 (n, 6) m at which the catenary with lower-end force ``force``
    (n, 6, 3) N spans the horizontal length of ``chord`` (n, 6, 3) m, eqs (14)-(15) (Newton;
    the span grows with s_0 at the rate ``F_l (1/EA + 1/T_1)``), and ``d s_0 / d F`` (n, 6, 3)
    by implicit differentiation."""
    args = (robot.ea, robot.weight_per_length, DOWN)
    target = np.hypot(chord[..., 0], chord[..., 1])
    s = np.linalg.norm(chord, axis=-1)
    for _ in range(max_iter):
        point, jac = catenary_end_point_and_jacobian(force, s, *args)
        span = np.hypot(point[..., 0], point[..., 1])
        d_span = (point[..., 0, None] * jac[..., 0, :] + point[..., 1, None] * jac[..., 1, :]) / span[..., None]
        error = span - target
        if np.all(np.abs(error) <= tol):
            break
        s = s - error / d_span[..., 3]
    else:
        raise failure_message("spanning_length", np.abs(error) <= tol, np.abs(error), "m")
    return s, -d_span[..., :3] / d_span[..., 3:]


def end_tensions(robot: Robot, forces: ModelForces, positions, rotations, tol: float = 1e-9):
    """Tensions (n, 6, 2) N at the cabin and tower ends (order of ``ENDS``) and their
    derivatives (n, 6, 2, 3) N/m with respect to r_e."""
    chord = cable_geometry(robot.frame_points, robot.platform_points, positions, rotations).vector
    f = forces.force
    s, ds_df = spanning_length(robot, f, chord, tol=tol)
    w = -robot.weight_per_length
    t0 = np.linalg.norm(f, axis=-1)
    upper = f.copy()
    upper[..., 2] += w * s
    t1 = np.linalg.norm(upper, axis=-1)
    dt0_df = f / t0[..., None]
    dt1_df = (upper + (upper[..., 2] * w)[..., None] * ds_df) / t1[..., None]
    tension = np.stack([t0, t1], axis=-1)
    grad = np.stack([np.einsum("...k,...kj->...j", dt0_df, forces.d_force), np.einsum("...k,...kj->...j", dt1_df, forces.d_force)], axis=-2)
    return tension, grad

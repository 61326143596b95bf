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

from fastcdpr.cables.catenary import catenary_end_point_and_jacobian, failure_message
from fastcdpr.mechanisms.six_tower import (
    SixTowerCDPR,
    cable_geometry,
    iteration_residual_and_jacobian,
    solve_aas,
    solve_iteration,
)

ENDS = ("cabin", "tower")
METHODS = ("iteration", "aas")


class ModelForces(NamedTuple):
    """``force`` (n, 6, 3) N at the lower ends, ``d_force`` (n, 6, 3, 3) its derivative with
    respect to r_e (N/m, last axis the component of r_e), ``valid`` (n) bool (AAS: no pushing
    cable; iteration: converged)."""

    force: np.ndarray
    d_force: np.ndarray
    valid: np.ndarray


def _mass_centre_gradient(mech: SixTowerCDPR, rotation) -> np.ndarray:
    """d e / d r_e (n, 3, 3): ``R`` when the mass centre turns with the cabin, else ``I``."""
    if mech.rotate_mass_centre:
        return np.asarray(rotation, dtype=float)
    return np.broadcast_to(np.eye(3), np.shape(rotation))


def aas_forces(mech: SixTowerCDPR, positions, rotations, mass_centre, aas_kwargs: dict) -> ModelForces:
    """AAS lower-end forces at r_e = ``mass_centre`` (3,) m and their exact derivative in r_e,
    from the affine dependence: one solve at r_e = 0 and one per unit vector of r_e."""
    base = solve_aas(dataclasses.replace(mech, mass_centre=(0.0, 0.0, 0.0)), positions, rotations, **aas_kwargs)
    unit = [solve_aas(dataclasses.replace(mech, mass_centre=tuple(e)), positions, rotations, **aas_kwargs) for e in np.eye(3)]
    d_force = np.stack([u.force - base.force for u in unit], axis=-1)
    force = base.force + d_force @ np.asarray(mass_centre, dtype=float)
    return ModelForces(force, d_force, np.hypot(force[..., 0], force[..., 1]).min(axis=-1) > 0.0)


def iteration_forces(mech: SixTowerCDPR, positions, rotations, iteration_kwargs: dict) -> ModelForces:
    """Iteration-method lower-end forces at ``mech.mass_centre`` and their implicit derivative
    in r_e: gravity's moment about O' (rows (23)-(24) of the residual) is ``m g (e_y, -e_x)``."""
    sol = solve_iteration(mech, positions, rotations, raise_on_failure=False, **iteration_kwargs)
    _, jac = iteration_residual_and_jacobian(mech, positions, rotations, sol.force, sol.unstrained_length)
    de = _mass_centre_gradient(mech, rotations)
    d_res = np.zeros(jac.shape[:-2] + (24, 3))
    d_res[..., 21, :] = mech.weight * de[..., 1, :]
    d_res[..., 22, :] = -mech.weight * de[..., 0, :]
    dx = -np.linalg.solve(jac, d_res).reshape(jac.shape[:-2] + (6, 4, 3))
    return ModelForces(sol.force, dx[..., :3, :], sol.converged)


def model_forces(mech: SixTowerCDPR, method: str, positions, rotations, mass_centre, solver: dict) -> ModelForces:
    """Lower-end forces by ``method`` ('iteration' or 'aas') at r_e = ``mass_centre``, with
    ``solver`` = ``{'iteration': kwargs of solve_iteration, 'aas': kwargs of solve_aas}``."""
    if method == "aas":
        return aas_forces(mech, positions, rotations, mass_centre, solver["aas"])
    if method == "iteration":
        mech = dataclasses.replace(mech, mass_centre=tuple(float(v) for v in mass_centre))
        return iteration_forces(mech, positions, rotations, solver["iteration"])
    raise ValueError(f"unknown method {method!r}; expected one of {METHODS}")


def spanning_length(mech: SixTowerCDPR, force, chord, *, tol: float = 1e-9, max_iter: int = 50):
    """Unstrained length s_0 (n, 6) m at which the catenary with lower-end force ``force``
    (n, 6, 3) N spans the horizontal length of ``chord`` (n, 6, 3) m, eqs (14)-(15) (Newton;
    the span grows with s_0 at the rate ``F_l (1/EA + 1/T_1)``), and ``d s_0 / d F`` (n, 6, 3)
    by implicit differentiation."""
    args = (mech.ea, mech.linear_density, mech.gravity)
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


def end_tensions(mech: SixTowerCDPR, forces: ModelForces, positions, rotations, tol: float = 1e-9):
    """Tensions (n, 6, 2) N at the cabin and tower ends (order of ``ENDS``) and their
    derivatives (n, 6, 2, 3) N/m with respect to r_e."""
    chord, _ = cable_geometry(mech, positions, rotations)
    f = forces.force
    s, ds_df = spanning_length(mech, f, chord, tol=tol)
    w = mech.linear_density * mech.gravity
    t0 = np.linalg.norm(f, axis=-1)
    upper = f.copy()
    upper[..., 2] += w * s
    t1 = np.linalg.norm(upper, axis=-1)
    dt0_df = f / t0[..., None]
    dt1_df = (upper + upper[..., 2:3] * w * ds_df) / t1[..., None]
    tension = np.stack([t0, t1], axis=-1)
    grad = np.stack([np.einsum("...k,...kj->...j", dt0_df, forces.d_force), np.einsum("...k,...kj->...j", dt1_df, forces.d_force)], axis=-2)
    return tension, grad

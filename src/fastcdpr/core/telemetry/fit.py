"""Least-squares fit of the cabin's mass centre r_e to measured cable tensions over a whole
trajectory (aas sec. 4: "after iterative calculation ... the mass center is near (0.22 m,
0.11 m, 0.5 m)"), with its covariance and a plain statement of what the trajectory identifies.

Residuals are relative, ``(T_model(r_e) - T_measured) / T_measured`` per sample and cable at
the end each sample is measured at (the sensor error is relative, "about 3 %"). Gauss-Newton
(``scipy.optimize.least_squares``) with the analytic Jacobian of :mod:`.model`. Covariance
``s^2 (J^T J)^-1``, ``s^2 = sum r^2 / (n - p)``, at the solution; the interval is Student's
t at the configured confidence.

Identifiability: the Jacobian at the nominal r_e is decomposed (SVD); while its condition
number exceeds ``1 / rank_tol``, the parameter with the largest share of the weakest direction
cannot be identified from this trajectory and is held at its nominal value (e.g. e_z whenever
the mass centre does not turn with the cabin: gravity's moment about O' is then
``m g (e_y, -e_x, 0)``, independent of e_z).
"""

from typing import NamedTuple

import numpy as np
from scipy.optimize import least_squares
from scipy.stats import t as student_t

from fastcdpr.core.catenary_settings import CatenarySolverSettings
from fastcdpr.core.robots.model import Robot
from fastcdpr.core.telemetry.model import ENDS, end_tensions, model_forces

AXES = ("x", "y", "z")


class MassCentreFit(NamedTuple):
    """``estimate`` (3) m (held parameters at nominal), ``std`` (3) m (NaN if held),
    ``ci_low``/``ci_high`` (3) m, ``identifiable`` (3) bool, ``covariance`` (3, 3) m^2 (zero
    rows for held ones), ``singular_values`` (3) of the nominal Jacobian (relative residual per
    m), ``condition`` of the fitted parameters' Jacobian, ``rms_relative`` of the residuals,
    ``residuals`` used and ``iterations``."""

    estimate: np.ndarray
    std: np.ndarray
    ci_low: np.ndarray
    ci_high: np.ndarray
    identifiable: np.ndarray
    covariance: np.ndarray
    singular_values: np.ndarray
    condition: float
    rms_relative: float
    residuals: int
    iterations: int


def measured_end_model(robot: Robot, method, positions, rotations, ends, mass_centre, solver: CatenarySolverSettings):
    """Model tensions (n, 6) N at each sample's measured end and their derivative (n, 6, 3)
    in r_e, plus the model's validity (n)."""
    forces = model_forces(robot, method, positions, rotations, mass_centre, solver)
    tension, grad = end_tensions(robot, forces, positions, rotations)
    pick = np.asarray([ENDS.index(e) for e in ends])[:, None, None]
    return np.take_along_axis(tension, pick, -1)[..., 0], np.take_along_axis(grad, pick[..., None], -2)[..., 0, :], forces.valid


def identifiable_parameters(jac: np.ndarray, rank_tol: float) -> np.ndarray:
    """Which columns of ``jac`` (n, 3) can be estimated: drop, one at a time, the parameter
    dominating the weakest singular direction while ``s_min / s_max < rank_tol``."""
    keep = np.ones(jac.shape[1], dtype=bool)
    while keep.any():
        _, s, vt = np.linalg.svd(jac[:, keep], full_matrices=False)
        if s[-1] > rank_tol * s[0]:
            break
        keep[np.flatnonzero(keep)[np.argmax(np.abs(vt[-1]))]] = False
    return keep


def fit_mass_centre(
    robot: Robot,
    method: str,
    positions,
    rotations,
    ends,
    measured,
    solver: CatenarySolverSettings,
    *,
    confidence: float,
    rank_tol: float,
) -> MassCentreFit:
    """Fit r_e (m) to ``measured`` (n, 6) N tensions at ``ends`` (n) from the poses
    ``positions`` (n, 3) m and ``rotations`` (n, 3, 3), starting from the robot's centre of mass."""
    nominal = np.array(robot.centre_of_mass, dtype=float)
    measured = np.asarray(measured, dtype=float)

    def evaluate(x, keep):
        """Relative residuals and their Jacobian in the free parameters ``keep``."""
        e = nominal.copy()
        e[keep] = x
        tension, grad, valid = measured_end_model(robot, method, positions, rotations, ends, e, solver)
        if not valid.all():
            raise ValueError(f"{method}: no cable equilibrium at {np.count_nonzero(~valid)} samples for r_e = {e}")
        return (tension / measured - 1.0).ravel(), (grad[..., keep] / measured[..., None]).reshape(-1, int(keep.sum()))

    res, jac0 = evaluate(nominal, np.ones(3, dtype=bool))
    singular = np.linalg.svd(jac0, compute_uv=False)
    keep = identifiable_parameters(jac0, rank_tol)
    estimate, cov, iterations, jac = nominal.copy(), np.zeros((3, 3)), 0, jac0[:, keep]
    if keep.any():
        sol = least_squares(
            lambda x: evaluate(x, keep)[0], nominal[keep], jac=lambda x: evaluate(x, keep)[1], method="lm", xtol=1e-12, ftol=1e-12
        )
        estimate[keep], iterations = sol.x, int(sol.nfev)
        res, jac = evaluate(sol.x, keep)
    dof = max(res.size - int(keep.sum()), 1)
    s2 = float(res @ res) / dof
    if keep.any():
        cov[np.ix_(keep, keep)] = s2 * np.linalg.inv(jac.T @ jac)
    std = np.where(keep, np.sqrt(np.diag(cov)), np.nan)
    half = student_t.ppf(0.5 + 0.5 * confidence, dof) * std
    cond = float(np.linalg.cond(jac)) if keep.any() else np.inf
    return MassCentreFit(
        estimate, std, estimate - half, estimate + half, keep, cov, singular, cond, float(np.sqrt(s2 * dof / res.size)), res.size, iterations
    )

"""The CDFP's auxiliary branches (cdfp paper, sections 4.2, 4.3 and 5): its UPS branches (one
below the end effector, or a ring of three), their auxiliary matrix Wa and affine margins at
CDFP poses, and the quasi-static tensions of the rotation sweep with servo noise. The
branch-force optima are the core's (:mod:`fastcdpr.core.auxiliary`).
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import NamedTuple, Sequence

import numpy as np

from fastcdpr.core.auxiliary import (AffineMargins, affine_margins, auxiliary_wrench, optimize_branches_lp,
                                     optimize_one_branch)
from fastcdpr.core.balance import solve_batched
from fastcdpr.core.robots.model import branch_matrix, statics
from fastcdpr.core.wrench_sets import hyperplane_shifting
from fastcdpr.papers.cdfp.mechanism import CDFP, cdfp_model, cdfp_poses, cdfp_statics

# --------------------------------------------------------------------------- UPS branches on the CDFP


@dataclass(frozen=True)
class UPSBranches:
    """Force-controlled UPS branches between the base and the end effector (sections 4.2-4.3).

    ``base_joints`` (s, 3): C0_i in the (tilted) base frame, origin at the base centre, z up
    (towards the base side away from the end effector), m. ``ee_joints`` (s, 3): C_i in the
    end-effector frame from its centre P, m. A positive force pushes C away from C0 (the
    "downward" force of section 4.2). Bounds in N (section 4.2: +-0.3 mg).
    """

    base_joints: tuple[tuple[float, float, float], ...]
    ee_joints: tuple[tuple[float, float, float], ...]
    force_min_N: float
    force_max_N: float

    @property
    def count(self) -> int:
        return len(self.base_joints)


def single_branch(
    base_height_m: float, ee_height_m: float, force_min_N: float, force_max_N: float
) -> UPSBranches:
    """One UPS branch (section 4.2, Fig. 11): C0 ``base_height_m`` (1.15 m) above the base
    centre, C ``ee_height_m`` (1.9 m) above the end-effector centre."""
    return UPSBranches(((0.0, 0.0, base_height_m),), ((0.0, 0.0, ee_height_m),), force_min_N, force_max_N)


def ring_branches(
    base_radius_m: float,
    base_height_m: float,
    ee_radius_m: float,
    ee_height_m: float,
    base_azimuths: Sequence[float],
    ee_azimuths: Sequence[float],
    force_min_N: float,
    force_max_N: float,
) -> UPSBranches:
    """UPS branches with C0_i on a circle (``base_radius_m``, 3 m; ``base_height_m`` above the
    base) and C_i on a circle (``ee_radius_m``, 0.1 m; ``ee_height_m`` above the end effector)
    at the given azimuths (rad). Section 4.3 (Fig. 13) does not give the azimuths."""
    ab, ae = np.asarray(base_azimuths, float), np.asarray(ee_azimuths, float)
    base = tuple((base_radius_m * np.cos(a), base_radius_m * np.sin(a), base_height_m) for a in ab)
    ee = tuple((ee_radius_m * np.cos(a), ee_radius_m * np.sin(a), ee_height_m) for a in ae)
    return UPSBranches(
        tuple(tuple(map(float, p)) for p in base),
        tuple(tuple(map(float, p)) for p in ee),
        force_min_N,
        force_max_N,
    )


def branch_wrench_matrix(
    cdfp: CDFP, branches: UPSBranches, theta: np.ndarray, zenith: np.ndarray, offset: np.ndarray | None = None
) -> np.ndarray:
    """Auxiliary matrix Wa (..., 6, s) of the branches on the CDFP in the base frame (eq (11)):
    :func:`fastcdpr.core.robots.model.branch_matrix` of the CDFP robot with these branches at
    :func:`fastcdpr.papers.cdfp.mechanism.cdfp_poses` (e_ci from C0_i to C_i, c_ai = R_BP C_i,
    moments about P)."""
    return branch_matrix(cdfp_model(cdfp, branches), cdfp_poses(cdfp, theta, zenith, offset))


def cdfp_affine_margins(
    cdfp: CDFP,
    branches: UPSBranches,
    theta: np.ndarray,
    zenith: np.ndarray,
    extra_wrench: np.ndarray | None = None,
) -> tuple[AffineMargins, np.ndarray, np.ndarray]:
    """(AffineMargins, Wa, A) of the CDFP with branches at broadcast poses; ``extra_wrench``
    (..., 6) is any other external wrench on the end effector in the base frame (e.g. wind).
    The facets are those of :func:`fastcdpr.core.api.wrench_set` of the CDFP robot (one statics)."""
    theta, zenith = np.broadcast_arrays(np.asarray(theta, float), np.asarray(zenith, float))
    robot, poses = cdfp_model(cdfp, branches), cdfp_poses(cdfp, theta, zenith)
    st = statics(robot, poses)
    q0 = st.q if extra_wrench is None else st.q - np.asarray(extra_wrench, float)
    Wa = branch_matrix(robot, poses)
    facets = hyperplane_shifting(st.A, robot.tension_min, robot.tension_max)
    return affine_margins(facets, q0, Wa), Wa, st.A


# --------------------------------------------------------------------------- section 5: rotation sweep


class Trajectory(NamedTuple):
    """Pose trajectory: time (T,) s, direction theta (T,) and zenith (T,) rad."""

    time: np.ndarray
    theta: np.ndarray
    zenith: np.ndarray


def zenith_sweep(theta: float, zenith_start: float, zenith_end: float, rate: float, dt: float) -> Trajectory:
    """Section 5: direction ``theta`` held, zenith from ``zenith_start`` to ``zenith_end`` at
    ``rate`` (rad/s; the paper's "0.05%" read as 0.05 deg/s), sampled every ``dt`` s (end
    included)."""
    duration = abs(zenith_end - zenith_start) / rate
    n = int(np.floor(duration / dt + 1e-9)) + 1
    t = np.arange(n) * dt
    z = zenith_start + np.sign(zenith_end - zenith_start) * rate * t
    return Trajectory(t, np.full(n, float(theta)), z)


def servo_noise(
    rng: np.random.Generator, shape: tuple, amplitude_N: float, kind: str = "clipped_gaussian"
) -> np.ndarray:
    """Force servo error of section 5 ("Gaussian white noise with a range of [-1.20 kN,
    1.20 kN]"), N. ``kind``: ``"clipped_gaussian"`` (default: sigma = amplitude / 3, clipped
    to +-amplitude), ``"gaussian"`` (sigma = amplitude, unclipped), ``"uniform"`` (on
    +-amplitude), ``"none"``."""
    if kind == "none" or amplitude_N == 0:
        return np.zeros(shape)
    if kind == "clipped_gaussian":
        return np.clip(rng.normal(0.0, amplitude_N / 3.0, shape), -amplitude_N, amplitude_N)
    if kind == "gaussian":
        return rng.normal(0.0, amplitude_N, shape)
    if kind == "uniform":
        return rng.uniform(-amplitude_N, amplitude_N, shape)
    raise ValueError(f"unknown noise kind {kind!r}")


def quasi_static_tensions(
    cdfp: CDFP,
    theta: np.ndarray,
    zenith: np.ndarray,
    Wa: np.ndarray | None = None,
    forces: np.ndarray | None = None,
    extra_wrench: np.ndarray | None = None,
) -> np.ndarray:
    """Cable tensions (..., 6) N solving A t = q0 - Wa F - extra_wrench (eq (A4), quasi-static,
    section 5) at broadcast poses; ``Wa`` (..., 6, s) and ``forces`` (..., s) for the branches
    (None: no branch); ``extra_wrench`` (..., 6) other external wrench in the base frame.
    Not clipped to the bounds; NaN at singular poses."""
    theta, zenith = np.broadcast_arrays(np.asarray(theta, float), np.asarray(zenith, float))
    A, q = cdfp_statics(cdfp, theta, zenith, extra_wrench=extra_wrench)[:2]
    if Wa is not None and forces is not None:
        q = q - auxiliary_wrench(Wa, forces)
    return solve_batched(A, q)


class SweepResult(NamedTuple):
    """Rotation sweep: commanded forces (T, s), applied forces with servo noise (T, s),
    tensions (T, 6) N, and the optimiser's feasibility flag (T,)."""

    commanded: np.ndarray
    applied: np.ndarray
    tensions: np.ndarray
    feasible: np.ndarray


def sweep_tensions(
    cdfp: CDFP,
    trajectory: Trajectory,
    branches: UPSBranches | None,
    mmi_min: float,
    noise_amplitude_N: float,
    rng: np.random.Generator | None,
    noise_kind: str = "clipped_gaussian",
    workers: int = 1,
) -> SweepResult:
    """Quasi-static cable tensions along ``trajectory`` with no branch (``branches`` None),
    one branch (forces by :func:`optimize_one_branch`) or several (by
    :func:`optimize_branches_lp`), each force plus servo noise (:func:`servo_noise`, drawn
    from ``rng``; ``rng`` None or amplitude 0: none). ``mmi_min`` N m (0.1 mgr)."""
    th, ze = trajectory.theta, trajectory.zenith
    T = len(th)
    if branches is None:
        t = quasi_static_tensions(cdfp, th, ze)
        z = np.zeros((T, 0))
        return SweepResult(z, z, t, np.ones(T, dtype=bool))
    am, Wa, _ = cdfp_affine_margins(cdfp, branches, th, ze)
    if branches.count == 1:
        opt = optimize_one_branch(am, branches.force_min_N, branches.force_max_N, mmi_min)
    else:
        opt = optimize_branches_lp(
            am, branches.force_min_N, branches.force_max_N, mmi_min, cdfp.weight_N, workers=workers
        )
    cmd = opt.forces
    if rng is None:
        applied = cmd
    else:
        applied = cmd + servo_noise(rng, cmd.shape, noise_amplitude_N, noise_kind)
    t = quasi_static_tensions(cdfp, th, ze, Wa, applied)
    return SweepResult(cmd, applied, t, opt.feasible)

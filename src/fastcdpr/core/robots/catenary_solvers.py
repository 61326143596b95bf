"""Cable forces of a robot with six catenary cables by the aas paper's two solvers, batched
over poses: the iteration method (:func:`solve_iteration`) and the approximately analytical
solution AAS (:func:`solve_aas`). SI units; the base frame is the world frame (z up).

Each cable is the elastic catenary of :mod:`fastcdpr.core.cables.catenary` from its platform point
(lower end) to its frame point, with the robot's ``ea_N`` and ``weight_per_length_N_per_m``
(one value per cable). ``force`` ``F_i`` is the force applied to cable i at its platform end,
i.e. minus the cable's pull on the platform. With the chord ``P_i`` (platform point to frame
point, :func:`fastcdpr.core.cables.straight.cable_geometry`), ``L_h = |(P_x, P_y)|``, the horizontal
unit vector ``h_i = (P_x, P_y, 0) / L_h`` and ``F_i = -F_l h_i + F_z e_z`` (the catenary lies
in the vertical plane of its chord, aas eqs (17)-(18)), the platform balance (aas eqs
(20)-(25), the sign of ``m g e_x`` in (24) corrected) reads::

    gravity wrench + G_l F_l + G_z F_z = 0,

``G_l`` and ``G_z`` (6, 6) the structure matrices (:func:`fastcdpr.core.cables.straight.wrench_matrix`)
of the directions ``h_i`` and ``-e_z`` at the arms ``R a_i``, and the gravity wrench that of
:func:`fastcdpr.core.robots.model.gravity_wrench`.

* :func:`solve_iteration`: the catenary end-point equations (14)-(16) and the balance solved
  together by Newton's method with the analytic Jacobian, in the plane of each chord (per
  cable the unknowns ``F_l``, ``F_z`` and the unstrained length ``s_0``: 18 unknowns, the
  paper's 24 less the six force components across the planes, which vanish at the solution
  and in every Newton step of the 24-unknown form from an in-plane start). Each step is solved
  exactly through the Schur complement of the 2 x 2 cable blocks (one 6 x 6 solve per pose).
  :func:`iteration_residual_and_jacobian` is the paper's 24-unknown form.
* :func:`solve_aas`: per cable the catenary is solved for the two unstrained lengths
  ``f_1 k`` and ``f_2 k`` (``k = |P_i|``, paper 0.99 and 1.01), giving the line
  ``F_z = a F_l + b`` of eq (19); the balance becomes linear in the six ``F_l``,
  ``(G_l + G_z diag(a)) F_l = -(gravity wrench) - G_z b``, the paper's eqs (26)-(29) (rows 3,
  4 and 6 of eq (27) with the opposite sign).

Paper: J.-N. Yin, P. Jiang, R. Yao, "An approximately analytical solution method for the
cable-driven parallel robot in FAST", Research in Astronomy and Astrophysics 21 (2021).
"""

from functools import lru_cache
from typing import NamedTuple

import numpy as np

from fastcdpr.core.cables.catenary import (
    _QUIET,
    CatenaryCables,
    _plane_derivatives,
    _plane_end_point,
    catenary_end_point,
    catenary_end_point_and_jacobian,
    damped_newton,
    failure_message,
    solve_batch_last,
    solve_catenary_plane,
)
from fastcdpr.core.cables.straight import wrench_matrix
from fastcdpr.core.robots.model import Poses, Robot, as_poses, gravity_wrench

DOWN = -1.0  # the catenary model's "gravity": the weight per length acts along -z


class IterationSolution(NamedTuple):
    """Result of :func:`solve_iteration` (batch shape ``...``): ``force`` (..., 6, 3) N at the
    platform ends, ``unstrained_length`` (..., 6) m, ``tension`` (..., 6) N = |force|,
    ``converged`` (...) bool, ``iterations`` (...) int, ``residual`` (...) largest residual
    in units of the tolerances (<= 1 when converged)."""

    force: np.ndarray
    unstrained_length: np.ndarray
    tension: np.ndarray
    converged: np.ndarray
    iterations: np.ndarray
    residual: np.ndarray


class AASSolution(NamedTuple):
    """Result of :func:`solve_aas`: ``force`` (..., 6, 3) N, ``tension`` (..., 6) N,
    ``horizontal_force`` F_l (..., 6) N, and the line coefficients ``a`` (..., 6) (1) and
    ``b`` (..., 6) (N) of eq (19). ``valid`` (...) is False where some ``F_l <= 0`` (a cable
    would have to push: no cable equilibrium; AAS itself has no convergence to fail) or is NaN
    (a singular pose: its forces are NaN, the other poses' are solved)."""

    force: np.ndarray
    tension: np.ndarray
    horizontal_force: np.ndarray
    a: np.ndarray
    b: np.ndarray
    valid: np.ndarray


class _Setup(NamedTuple):
    """The poses flattened to (n,) and what the solvers need of them."""

    shape: tuple
    chord: np.ndarray  # P_i (3, 6, n) (component, cable, pose), m
    arm: np.ndarray  # R a_i (3, 6, n), m
    gravity: np.ndarray  # gravity wrench (6, n)


class _RobotTerms(NamedTuple):
    """What the solvers need of a robot alone (:func:`_robot_terms`)."""

    platform_points: np.ndarray  # a_i as (3, 6), contiguous: the layout of one matmul
    frame_points: np.ndarray  # (3, 6), m
    gravity: np.ndarray | None  # the gravity wrench (1, 6) when it is the same at every pose, else None
    moment_scale: float  # m, :func:`moment_scale`
    ea: np.ndarray  # (6, 1) N
    inverse_ea: np.ndarray  # 1/EA (6, 1), 1/N
    weight_per_length: np.ndarray  # (6, 1) N/m
    rho_g: np.ndarray  # the catenary's signed weight per length along z (6, 1), N/m


@lru_cache(maxsize=8)
def _robot_terms(robot: Robot) -> _RobotTerms:
    """The checks and pose-independent terms of ``robot``, computed once per robot (a
    :class:`~fastcdpr.core.robots.model.Robot` is immutable and hashed by identity)."""
    if robot.m != 6 or not all(isinstance(g, CatenaryCables) for g in robot.cables):
        raise ValueError(f"{robot.name}: the catenary solvers need six catenary cables, got {', '.join(robot.models)}")
    constant = robot.com_in_base and np.ndim(robot.mass) == 0  # the same gravity wrench at every pose
    origin = Poses(np.zeros((1, 3)), np.eye(3)[None])
    return _RobotTerms(
        np.ascontiguousarray(robot.platform_points.T),
        robot.frame_points.T,
        gravity_wrench(robot, origin) if constant else None,
        moment_scale(robot),
        robot.ea[:, None],
        1.0 / robot.ea[:, None],
        robot.weight_per_length[:, None],
        robot.weight_per_length[:, None] * DOWN,
    )


def _setup(robot: Robot, poses) -> _Setup:
    terms = _robot_terms(robot)
    p = as_poses(robot, poses)
    if p.base_rotation is not None:
        raise ValueError("the catenary solvers work in the world frame: give no base_rotation")
    position, rotation = np.asarray(p.position, dtype=float), np.asarray(p.rotation, dtype=float)
    shape = position.shape[:-1]
    if shape != rotation.shape[:-2]:
        shape = p.shape
        position, rotation = np.broadcast_to(position, shape + (3,)), np.broadcast_to(rotation, shape + (3, 3))
    flat = Poses(position.reshape(-1, 3), rotation.reshape(-1, 3, 3))
    # the vectors and arms of fastcdpr.core.cables.straight.cable_geometry (without its unit
    # vectors): the arms by one matmul, then batch last (C order: the arithmetic runs contiguous)
    arm = np.ascontiguousarray((flat.rotation @ terms.platform_points).transpose(1, 2, 0))
    chord = terms.frame_points[..., None] - (flat.position.T[:, None] + arm)
    n = arm.shape[-1]
    gravity = terms.gravity.T.repeat(n, axis=1) if terms.gravity is not None else np.ascontiguousarray(gravity_wrench(robot, flat).T)
    return _Setup(shape, chord, arm, gravity)


class _Plane(NamedTuple):
    """The chord planes of the poses, batch last (cable, pose): what the solvers use."""

    lh: np.ndarray  # L_h (6, n), m
    height: np.ndarray  # Z (6, n), m
    k: np.ndarray  # |P_i| (6, n), m
    c: np.ndarray  # (c, d): horizontal unit vector h_i (6, n) each
    d: np.ndarray
    g: np.ndarray  # [G_l | G_z] (6, 12, n): wrench rows, then F_l and F_z of the six cables
    gravity: np.ndarray  # gravity wrench (6, n)


def _plane(st: _Setup) -> _Plane:
    """The chord planes of ``st``: the structure matrices of the directions ``h_i`` and
    ``-e_z`` at the arms, column i ``[e; arm x e]`` (:func:`fastcdpr.core.cables.straight.wrench_matrix`
    written out for these directions)."""
    x, y, z = st.chord
    rx, ry, rz = st.arm
    squares = x * x
    squares += y * y
    lh = np.sqrt(squares)
    c, d = x / lh, y / lh
    g = np.zeros((6, 12, x.shape[-1]))
    gl, gz = g[:, :6], g[:, 6:]
    gl[0], gl[1] = c, d
    np.multiply(rz, d, out=gl[3])
    gl[3] *= -1.0
    np.multiply(rz, c, out=gl[4])
    np.multiply(rx, d, out=gl[5])
    gl[5] -= ry * c
    gz[2] = -1.0
    np.negative(ry, out=gz[3])
    gz[4] = rx
    squares += z * z
    return _Plane(lh, z, np.sqrt(squares), c, d, g, st.gravity)


def _chord_matrix(plane: _Plane) -> np.ndarray:
    """The structure matrix (6, 6, n) of the chords: their unit vector is
    ``(L_h h_i - Z (-e_z))/k``, so the matrix is ``G_l L_h/k - G_z Z/k`` (rows 2-4 of ``G_z``
    are its only nonzero ones)."""
    matrix = plane.g[:, :6] * (plane.lh / plane.k)
    matrix[2:5] -= plane.g[2:5, 6:] * (plane.height / plane.k)
    return matrix


def _wrench(g, x, out=None):
    """``g`` (6, k, n) applied to ``x`` (k, n): the wrenches (6, n) (into ``out``, if given)."""
    return np.einsum("ekn,kn->en", g, x, out=out)


def moment_scale(robot: Robot) -> float:
    """Largest platform-point radius (m): moment residuals are compared with the force
    tolerance times this arm."""
    return float(np.max(np.linalg.norm(robot.platform_points, axis=-1)))


def iteration_residual(robot: Robot, poses):
    """The paper's 24-unknown form of the iteration method at fixed ``poses``: a function of
    the platform-end forces (..., 6, 3) N and unstrained lengths (..., 6) m returning the
    residual (..., 24) (the poses' geometry computed once, for solvers that call it often).

    Unknown order: cable-major ``[F_x1, F_y1, F_z1, s_01, ..., s_06]``; equation order: the
    18 end-point errors (14)-(16) in m (cable-major x, y, z), then (20)-(25) in N and N m.
    """
    st = _setup(robot, poses)
    chord, balance = np.ascontiguousarray(st.chord.T), _balance_matrix(st)

    def residual(force, unstrained_length):
        f, s = _unknowns(st, force, unstrained_length)
        return _residual(st, chord, balance, f, catenary_end_point(f, s, robot.ea, robot.weight_per_length, DOWN))

    return residual


def iteration_residual_and_jacobian(robot: Robot, poses, force, unstrained_length):
    """The residual of :func:`iteration_residual` (..., 24) and its dense Jacobian
    (..., 24, 24) at ``poses``, forces ``force`` (..., 6, 3) N and unstrained lengths (..., 6) m."""
    st = _setup(robot, poses)
    f, s = _unknowns(st, force, unstrained_length)
    n = f.shape[0]
    pt, cj = catenary_end_point_and_jacobian(f, s, robot.ea, robot.weight_per_length, DOWN)
    top = np.einsum("niab,ij->niajb", cj, np.eye(6)).reshape(n, 18, 24)
    balance = _balance_matrix(st)
    bottom = np.zeros((n, 6, 6, 4))  # (n, equation, cable, unknown): no s_0 in the balance
    bottom[..., :3] = balance.reshape(n, 6, 6, 3)
    jacobian = np.concatenate([top, bottom.reshape(n, 6, 24)], axis=-2).reshape(st.shape + (24, 24))
    return _residual(st, st.chord.T, balance, f, pt), jacobian


def _balance_matrix(st: _Setup) -> np.ndarray:
    """The balance's derivative (n, 6, 18) with respect to the forces (cable-major
    ``F_x1, F_y1, F_z1, ...``): the structure matrices of the directions -e_x, -e_y, -e_z
    (the cable pulls with -F_i) at each arm."""
    n = st.chord.shape[-1]
    minus = np.broadcast_to(-np.eye(3), (n, 6, 3, 3))  # d(-F_i)/dF_i, one direction per component
    g = wrench_matrix(minus, st.arm.T[:, :, None, :])  # (n, cable, equation, component)
    return np.ascontiguousarray(np.transpose(g, (0, 2, 1, 3))).reshape(n, 6, 18)


def _unknowns(st: _Setup, force, unstrained_length):
    """The unknowns of the 24-unknown form, flattened to (n, 6, 3) and (n, 6)."""
    n = st.chord.shape[-1]
    f, s = np.asarray(force, dtype=float), np.asarray(unstrained_length, dtype=float)
    if f.shape != st.shape + (6, 3):  # (broadcasting costs more than a general solver's residual)
        f = np.broadcast_to(f, st.shape + (6, 3))
    if s.shape != st.shape + (6,):
        s = np.broadcast_to(s, st.shape + (6,))
    return f.reshape(n, 6, 3), s.reshape(n, 6)


def _residual(st: _Setup, chord, balance, f, end_point):
    """The residual (..., 24) from the chords (n, 6, 3), :func:`_balance_matrix`, the forces and
    the end points (n, 6, 3)."""
    n = f.shape[0]
    wrench = st.gravity.T + (balance @ f.reshape(n, 18, 1))[..., 0]
    return np.concatenate([(end_point - chord).reshape(n, 18), wrench], axis=-1).reshape(st.shape + (24,))


def _initial_guess(robot: Robot, plane: _Plane) -> np.ndarray:
    """Straight-cable start in the chord planes: rigid cables along ``P_i`` with half of each
    cable's weight hung on the platform (a 6 x 6 solve for the tensions t_i), then
    ``F_l = t_i L_h/k``, ``F_z = -t_i Z/k + w k/2`` and
    ``s_0 = (k + w_perp^2 k^3/(24 t_i^2))/(1 + t_i/EA)`` (elastic stretch and parabolic sag;
    ``w`` the weight per length, ``w_perp`` its part across the chord). Batch last: the
    unknowns ``[F_l; F_z; s_0]`` (18, n) of :func:`solve_iteration`. Under ``np.errstate``
    (divide, invalid)."""
    k, lh = plane.k, plane.lh
    terms = _robot_terms(robot)
    w, ea = terms.weight_per_length, terms.ea
    half = 0.5 * w * k  # N, carried at the platform end
    rhs = _wrench(plane.g[:, 6:], half)
    rhs += plane.gravity
    rhs *= -1.0
    t = solve_batch_last(_chord_matrix(plane), rhs)
    sag = w * lh
    sag /= k
    sag *= sag
    sag *= k**3
    sag /= 24.0 * t * t  # inf (or NaN) where t_i = 0: no sag term there
    if not sag.max(initial=0.0) < np.inf:
        sag = np.where(np.isfinite(sag), sag, 0.0)
    x = np.empty((18, k.shape[-1]))
    fl, fz, s0 = x[:6], x[6:12], x[12:]
    np.multiply(t, lh, out=fl)
    fl /= k
    np.multiply(t, plane.height, out=fz)
    fz /= k
    np.subtract(half, fz, out=fz)
    sag += k
    stretch = t / ea
    stretch += 1.0
    np.divide(sag, stretch, out=s0)
    return x


def _forces(plane: _Plane, fl, fz, shape) -> np.ndarray:
    """Platform-end forces (..., 6, 3) N from F_l and F_z (6, n): ``-F_l h_i + F_z e_z``."""
    force = np.empty((fl.shape[-1], 6, 3))
    by_component = force.transpose(2, 1, 0)  # (3, 6, n) view
    minus = -fl
    np.multiply(minus, plane.c, out=by_component[0])
    np.multiply(minus, plane.d, out=by_component[1])
    by_component[2] = fz
    return force.reshape(shape + (6, 3))


@lru_cache(maxsize=8)
def _residual_scale(tol_length: float, tol_force: float, moment_scale: float) -> np.ndarray:
    """1 over the tolerances of :func:`solve_iteration`'s residual rows (18, 1): end-point errors
    along h and z (m), forces (N) and moments (N m, the force tolerance times ``moment_scale``)."""
    scale = 1.0 / np.array([tol_length] * 12 + [tol_force] * 3 + [tol_force * moment_scale] * 3)[:, None]
    scale.flags.writeable = False
    return scale


def straight_cable_initial_guess(robot: Robot, poses):
    """The start of :func:`solve_iteration` (see :func:`_initial_guess`): force (..., 6, 3) N
    and unstrained length (..., 6) m."""
    st = _setup(robot, poses)
    plane = _plane(st)
    with np.errstate(**_QUIET):
        x = _initial_guess(robot, plane)
    return _forces(plane, x[:6], x[6:12], st.shape), x[12:].T.reshape(st.shape + (6,))


def solve_iteration(
    robot: Robot,
    poses,
    *,
    tol_length: float = 1e-9,
    tol_force: float = 1e-6,
    max_iter: int = 50,
    raise_on_failure: bool = True,
) -> IterationSolution:
    """Cable forces by the paper's iteration method (eqs (14)-(16), (20)-(25)).

    Newton's method with the analytic Jacobian and backtracking on the tolerance-scaled
    residual, batched over ``poses`` (a :class:`~fastcdpr.core.robots.model.Poses` or pose
    vectors). Converged means every end-point error component <= ``tol_length`` (m), every
    force residual <= ``tol_force`` (N), every moment residual <= ``tol_force`` times
    :func:`moment_scale` (N m) and every unstrained length positive (steps to ``s_0 <= 0``
    are rejected). Non-converged poses raise
    :class:`~fastcdpr.core.cables.catenary.ConvergenceError` naming their indices unless
    ``raise_on_failure=False`` (then check ``converged``).
    """
    st = _setup(robot, poses)
    plane = _plane(st)
    lh, height, g, gravity = plane.lh, plane.height, plane.g, plane.gravity
    cross = np.maximum(np.abs(plane.c), np.abs(plane.d))  # largest horizontal error component per unit error along h
    terms = _robot_terms(robot)
    # the residual scale and the per-cable constants as whole (k, n) arrays: numpy's loops over
    # a broadcast column cost three times those over contiguous rows at these sizes
    columns = (_residual_scale(float(tol_length), float(tol_force), terms.moment_scale), terms.ea, terms.rho_g, terms.inverse_ea)
    scale, ea, rho_g, inverse_ea = (column.repeat(lh.shape[-1], axis=1) for column in columns)

    def evaluate(x, cols):
        """The state at the unknowns x = [F_l; F_z; s_0] (18, m) (poses ``cols``): the
        catenary intermediates of its partials (:func:`~fastcdpr.core.cables.catenary._plane_end_point`)
        and the residual (18, m) (end-point errors e1 along h_i and e2 along z in m, the
        balance in N and N m); its merit (largest scaled residual, e1 counted by its largest
        horizontal component) and score (sum of squared scaled residuals)."""
        (v,) = x
        s = v[12:]
        lh_end, z_end, catenary = _plane_end_point(v[:6], v[6:12], s, ea[:, cols], rho_g[:, cols])
        res = np.empty(v.shape)
        np.subtract(lh_end, lh[:, cols], out=res[:6])
        np.subtract(z_end, height[:, cols], out=res[6:12])
        _wrench(g[..., cols], v[:12], out=res[12:])
        res[12:] += gravity[:, cols]
        scaled = res * scale[:, cols]
        score = (scaled * scaled).sum(axis=0)
        scaled = np.abs(scaled, out=scaled)
        scaled[:6] *= cross[:, cols]
        merit = scaled.max(axis=0)
        if not s.min(initial=np.inf) > 0.0:  # s_0 <= 0 solves the equations formally but is no cable
            bad = ~(s > 0.0).all(axis=0)
            merit, score = np.where(bad, np.inf, merit), np.where(bad, np.inf, score)
        return [*catenary, res], merit, score

    def step(state, cols):
        """Exact Newton step through the Schur complement of the 2 x 2 cable blocks
        ``A_i (dF_l, dF_z) + b_i ds_i = -e_i``, ``G_l dF_l + G_z dF_z = -bal``:
        ``(G_l q_l + G_z q_z) ds = bal - G_l p_l - G_z p_z`` with ``p = A^-1 e``,
        ``q = A^-1 b``; returned as minus the step, [p_l + q_l ds; p_z + q_z ds; -ds]."""
        *catenary, res = state
        # A = [[a11, -k], [k, -m]], b = (b1, -n): A^-1 = [[m, -k], [k, -a11]] / (a11 m - k^2)
        a11, k, b1, m, n = _plane_derivatives(catenary, inverse_ea[:, cols])
        e1, e2 = res[:6], res[6:12]
        inverse = a11 * m
        inverse -= k * k
        np.divide(1.0, inverse, out=inverse)  # -1/det
        pq = np.empty((4,) + e1.shape)  # [p_l, p_z, q_l, q_z]
        pl, pz, ql, qz = pq
        np.multiply(m, e1, out=pl)
        pl -= k * e2
        np.multiply(k, e1, out=pz)
        pz -= a11 * e2
        np.multiply(m, b1, out=ql)
        ql += k * n
        np.multiply(a11, n, out=qz)
        qz += k * b1
        pq *= inverse
        gc = g[..., cols]
        schur = gc[:, :6] * ql
        schur[2:5] += gc[2:5, 6:] * qz  # G_z's only nonzero rows
        rhs = _wrench(gc, pq[:2].reshape(12, -1))
        rhs -= res[12:]
        dx = np.empty(res.shape)
        minus_ds = dx[12:]
        minus_ds[...] = solve_batch_last(schur, rhs)
        minus_df = dx[:12].reshape(pq[:2].shape)
        np.multiply(pq[2:], minus_ds, out=minus_df)
        np.subtract(pq[:2], minus_df, out=minus_df)
        return [dx]

    with np.errstate(**_QUIET):  # once (the catenary's replaced branches); a singular step fails the score test
        (v,), merit, iterations = damped_newton(evaluate, step, [_initial_guess(robot, plane)], 1.0, max_iter)
    fl, fz, s = v[:6], v[6:12], v[12:]
    converged = merit <= 1.0
    result = IterationSolution(
        _forces(plane, fl, fz, st.shape),
        s.T.reshape(st.shape + (6,)),
        np.sqrt(fl * fl + fz * fz).T.reshape(st.shape + (6,)),
        converged.reshape(st.shape),
        iterations.reshape(st.shape),
        merit.reshape(st.shape),
    )
    if raise_on_failure and not converged.all():
        raise failure_message("solve_iteration", result.converged, result.residual, "x tolerance")
    return result


def aas_coefficients(
    robot: Robot,
    poses,
    *,
    length_factors: tuple[float, float] = (0.99, 1.01),
    tol: float = 1e-9,
    max_iter: int = 50,
):
    """Line coefficients ``a`` (1) and ``b`` (N), each (..., 6), of eq (19) ``F_z = a F_l + b``
    through the in-plane catenary solutions (eqs (14)-(16)) at ``s_0 = f_1 k`` and ``f_2 k``,
    ``k = |P_i|``. Raises :class:`~fastcdpr.core.cables.catenary.ConvergenceError` if a catenary
    solve fails."""
    st = _setup(robot, poses)
    a, b = _aas_lines(robot, _plane(st), length_factors, tol, max_iter)
    return a.T.reshape(st.shape + (6,)), b.T.reshape(st.shape + (6,))


def _aas_lines(robot: Robot, plane: _Plane, length_factors, tol, max_iter):
    """The lines ``F_z = a F_l + b`` (a, b (6, n)) of the chord planes."""
    fac = np.asarray(length_factors, dtype=float)
    if fac.shape != (2,) or fac[0] == fac[1]:
        raise ValueError("length_factors must be two different numbers")
    sol = solve_catenary_plane(
        plane.lh, plane.height, plane.k * fac[:, None, None], robot.ea[:, None], robot.weight_per_length[:, None], DOWN,
        tol=tol, max_iter=max_iter,
    )
    fl, fz = sol.force[..., 0], sol.force[..., 1]
    a = (fz[1] - fz[0]) / (fl[1] - fl[0])
    return a, fz[0] - a * fl[0]


def solve_aas(
    robot: Robot,
    poses,
    *,
    length_factors: tuple[float, float] = (0.99, 1.01),
    tol: float = 1e-9,
    max_iter: int = 50,
) -> AASSolution:
    """Cable forces by the AAS method, eqs (17)-(19) and (26)-(30) (see the module
    docstring), batched over ``poses``."""
    st = _setup(robot, poses)
    plane = _plane(st)
    a, b = _aas_lines(robot, plane, length_factors, tol, max_iter)
    gl, gz = plane.g[:, :6], plane.g[:, 6:]
    fl = solve_batch_last(gl + gz * a, -plane.gravity - _wrench(gz, b))
    fz = a * fl + b
    shape = st.shape
    return AASSolution(
        _forces(plane, fl, fz, shape),
        np.sqrt(fl * fl + fz * fz).T.reshape(shape + (6,)),
        fl.T.reshape(shape + (6,)),
        a.T.reshape(shape + (6,)),
        b.T.reshape(shape + (6,)),
        (fl > 0.0).all(axis=0).reshape(shape),
    )

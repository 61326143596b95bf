"""Six-tower FAST cable-driven parallel robot with catenary cables (the aas paper), batched
over poses along leading axes. SI units throughout.

Geometry, eqs (1)-(2): tower tops ``B_i = (r_b cos(pi (i-1)/3), r_b sin(pi (i-1)/3), H)``,
cabin anchors ``r_A[i] = r_a (cos(pi/6 + 2 pi floor((i-1)/2)/3), sin(...), 0)`` in the cabin
frame, cable vector ``P_i = B_i - (R r_A[i] + r_p)`` from the anchor to the tower top. The value
used for pi is a field (the paper's tables were computed with pi = 3.1415).

Forces: ``F_i = (F_x, F_y, F_z)`` is the force applied to cable i at its lower end, i.e. minus
the cable's pull on the cabin (see :mod:`fastcdpr.cables.catenary`). Cabin equilibrium,
eqs (20)-(25) with the sign of ``m g e_x`` in (24) corrected (the paper's eq (29) agrees)::

    -sum F_i + (0, 0, m g) = 0,        -sum r_i x F_i + e x (0, 0, m g) = 0,

``r_i = R r_A[i]``, ``e = (e_x, e_y, e_z)`` the mass centre relative to O' (``R r_e`` if
``rotate_mass_centre`` else ``r_e`` as given), ``g`` signed (-9.8 with z up).

Two solvers:

* :func:`solve_iteration`, the paper's "iteration method": 24 unknowns ``(F_x, F_y, F_z, s_0)``
  per cable, 18 equations (14)-(16) plus 6 equations (20)-(25), Newton with the analytic
  Jacobian (each step solved exactly through the Schur complement of the cable blocks).
* :func:`solve_aas`, the approximately analytical solution, eqs (17)-(19) and (26)-(30): per
  cable the catenary is solved for two unstrained lengths ``f_1 k`` and ``f_2 k``
  (``k = |P_i|``, paper 0.99 and 1.01), giving the line ``F_z = a F_l + b`` through the two
  points ``(F_l, F_z)``. With ``F_x = -X F_l / L_h``, ``F_y = -Y F_l / L_h``
  (``L_h = sqrt(X^2 + Y^2)``, eqs (17)-(18)) the six equilibrium equations become linear in
  the six ``F_l``: ``A F_l = B`` with columns / entries (``c = X/L_h``, ``d = Y/L_h``)::

      row 1 (20):  c_i                       B_1 = 0
      row 2 (21):  d_i                       B_2 = 0
      row 3 (22):  a_i                       B_3 = m g - sum b_i
      row 4 (23):  r_y a_i + r_z d_i         B_4 = m g e_y - sum r_y b_i
      row 5 (24):  r_x a_i + r_z c_i         B_5 = m g e_x - sum r_x b_i
      row 6 (25):  r_y c_i - r_x d_i         B_6 = 0

  Derivation: (20) ``-sum F_x = sum c F_l = 0``; (22) ``m g - sum (a F_l + b) = 0``;
  (23) ``sum(-r_y (a F_l + b) - r_z d F_l) + m g e_y = 0``; (24) corrected,
  ``sum(r_x (a F_l + b) + r_z c F_l) - m g e_x = 0``; (25)
  ``sum(r_x d F_l - r_y c F_l) = 0`` (sign-flipped to the printed row). This is the paper's
  eq (27) without its duplicated last row, and eq (29).

Paper: J.-N. Yin, P. Jiang, R. Yao, "An approximately analytical solution method for the
cable-driven parallel robot in FAST", Research in Astronomy and Astrophysics 21 (2021).
"""

from dataclasses import dataclass
from functools import cached_property
from typing import NamedTuple

import numpy as np

from fastcdpr.cables.catenary import (
    catenary_end_point_and_jacobian,
    failure_message,
    solve_catenary_plane,
)
from fastcdpr.rotations import axis_angle_matrix


@dataclass(frozen=True)
class SixTowerCDPR:
    """Parameters of the six-tower CDPR, aas Table 1 (SI units).

    ``mass_centre`` is ``r_e`` (m) in the cabin frame; ``rotate_mass_centre`` selects
    whether the moment arm of gravity is ``R r_e`` (True) or ``r_e`` unrotated (False, the
    paper's e_x, e_y taken as the fixed projections of r_e). ``pi_value`` is the value of pi in
    eqs (1)-(2). ``gravity`` is signed (-9.8 m/s^2, z up). ``reflector_radius`` R locates the
    centre of curvature at (0, 0, R).
    """

    anchor_radius: float  # r_a, m
    tower_radius: float  # r_b, m
    tower_height: float  # H, m
    elastic_modulus: float  # E, Pa
    cross_section: float  # A, m^2
    linear_density: float  # rho, kg/m
    gravity: float  # g, m/s^2 (signed)
    mass: float  # m, kg
    mass_centre: tuple[float, float, float]  # r_e, m (cabin frame)
    reflector_radius: float  # R, m
    pi_value: float  # value of pi used in eqs (1)-(2)
    rotate_mass_centre: bool

    @property
    def ea(self) -> float:
        """E*A in N."""
        return self.elastic_modulus * self.cross_section

    @property
    def weight(self) -> float:
        """m*g in N (signed, negative with z up)."""
        return self.mass * self.gravity

    @cached_property
    def tower_points(self) -> np.ndarray:
        """Tower tops B_i (6, 3), eq (1)."""
        ang = self.pi_value * np.arange(6) / 3.0
        out = np.stack([self.tower_radius * np.cos(ang), self.tower_radius * np.sin(ang), np.full(6, self.tower_height)], -1)
        out.flags.writeable = False
        return out

    @cached_property
    def anchor_points(self) -> np.ndarray:
        """Cabin anchors r_A[i] (6, 3) in the cabin frame, eq (2)."""
        ang = self.pi_value / 6.0 + 2.0 * self.pi_value * (np.arange(6) // 2) / 3.0
        out = np.stack([self.anchor_radius * np.cos(ang), self.anchor_radius * np.sin(ang), np.zeros(6)], -1)
        out.flags.writeable = False
        return out

    @property
    def curvature_centre(self) -> np.ndarray:
        """Centre of curvature of the reflector, (0, 0, R)."""
        return np.array([0.0, 0.0, self.reflector_radius])


class IterationSolution(NamedTuple):
    """Result of :func:`solve_iteration` (batch shape ``...``): ``force`` (..., 6, 3) N at the
    lower ends, ``unstrained_length`` (..., 6) m, ``tension`` (..., 6) N = |force|,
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
    would have to push: no cable equilibrium; AAS itself has no convergence to fail)."""

    force: np.ndarray
    tension: np.ndarray
    horizontal_force: np.ndarray
    a: np.ndarray
    b: np.ndarray
    valid: np.ndarray


def _pose_arrays(position, rotation):
    position = np.asarray(position, dtype=float)
    rotation = np.eye(3) if rotation is None else np.asarray(rotation, dtype=float)
    shape = np.broadcast_shapes(position.shape[:-1], rotation.shape[:-2])
    return (
        np.broadcast_to(position, shape + (3,)).reshape(-1, 3),
        np.broadcast_to(rotation, shape + (3, 3)).reshape(-1, 3, 3),
        shape,
    )


def cable_geometry(mech: SixTowerCDPR, position, rotation=None):
    """Cable vectors ``P_i = (X, Y, Z)`` (..., 6, 3) from anchor to tower top, eq (1), and the
    anchor arms ``r_i = R r_A[i]`` (..., 6, 3), in m. ``position`` r_p (..., 3), ``rotation``
    R (..., 3, 3) (None: level cabin)."""
    position = np.asarray(position, dtype=float)
    rotation = np.eye(3) if rotation is None else np.asarray(rotation, dtype=float)
    arms = np.einsum("...jk,ik->...ij", rotation, mech.anchor_points)
    return mech.tower_points - (arms + position[..., None, :]), arms


def _gravity_wrench(mech: SixTowerCDPR, rotation):
    """Constant part of the equilibrium residual (..., 6): gravity force and moment about O'."""
    e = np.asarray(mech.mass_centre, dtype=float)
    if mech.rotate_mass_centre:
        e = np.einsum("...jk,k->...j", rotation, e)
    e = np.broadcast_to(e, rotation.shape[:-2] + (3,))
    mg = mech.weight
    zero = np.zeros(e.shape[:-1])
    return np.stack([zero, zero, zero + mg, mg * e[..., 1], -mg * e[..., 0], zero], axis=-1)


def equilibrium_residual(mech: SixTowerCDPR, force, arms, rotation) -> np.ndarray:
    """Net force and moment about O' on the cabin (..., 6), eqs (20)-(25) (N, N m)."""
    gw = _gravity_wrench(mech, np.asarray(rotation, dtype=float))
    return gw + (_wrench_matrices(arms) @ np.asarray(force, dtype=float)[..., None])[..., 0].sum(axis=-2)


def iteration_residual_and_jacobian(mech: SixTowerCDPR, position, rotation, force, unstrained_length):
    """Residual (..., 24) and dense Jacobian (..., 24, 24) of the iteration method.

    Unknown order: cable-major ``[F_x1, F_y1, F_z1, s_01, ..., s_06]``; equation order: the
    18 end-point errors (14)-(16) in m (cable-major x, y, z), then (20)-(25) in N and N m.
    """
    position = np.asarray(position, dtype=float)
    rotation = np.eye(3) if rotation is None else np.asarray(rotation, dtype=float)
    p, arms = cable_geometry(mech, position, rotation)
    force = np.asarray(force, dtype=float)
    s = np.asarray(unstrained_length, dtype=float)
    pt, cj = catenary_end_point_and_jacobian(force, s, mech.ea, mech.linear_density, mech.gravity)
    rotation = np.broadcast_to(rotation, pt.shape[:-2] + (3, 3))
    res = np.concatenate([(pt - p).reshape(pt.shape[:-2] + (18,)), equilibrium_residual(mech, force, arms, rotation)], -1)
    batch = res.shape[:-1]
    top = np.einsum("...iab,ij->...iajb", cj, np.eye(6)).reshape(batch + (18, 24))
    gmat = np.broadcast_to(_wrench_matrices(arms), batch + (6, 6, 3))  # (cable, equation, F)
    blk = np.concatenate([gmat, np.zeros(batch + (6, 6, 1))], axis=-1)
    bottom = np.swapaxes(blk, -3, -2).reshape(batch + (6, 24))
    return res, np.concatenate([top, bottom], axis=-2)


def straight_cable_initial_guess(mech: SixTowerCDPR, position, rotation=None):
    """Starting point for :func:`solve_iteration`: rigid straight cables along ``P_i`` with half
    of each cable's weight hung on the cabin (a 6x6 linear solve for the tensions t_i), then
    ``F_i = -t_i u_i - (0, 0, rho g k_i / 2)`` and ``s_0 = (k_i + w_perp^2 k_i^3/(24 t_i^2))/(1 + t_i/EA)``
    (elastic stretch and parabolic sag). Returns force (..., 6, 3) N, unstrained length (..., 6) m."""
    position = np.asarray(position, dtype=float)
    rotation = np.eye(3) if rotation is None else np.asarray(rotation, dtype=float)
    p, arms = cable_geometry(mech, position, rotation)
    k = np.linalg.norm(p, axis=-1)
    u = p / k[..., None]
    w = mech.linear_density * mech.gravity
    half = np.zeros(p.shape)
    half[..., 2] = 0.5 * w * k
    rotation = np.broadcast_to(rotation, p.shape[:-2] + (3, 3))
    gmat = _wrench_matrices(arms)
    a = -(gmat @ u[..., None])[..., 0]  # (..., 6 cables, 6 rows): [u_i; r_i x u_i]
    rhs = -(_gravity_wrench(mech, rotation) - (gmat @ half[..., None])[..., 0].sum(-2))
    t = np.linalg.solve(np.swapaxes(a, -1, -2), rhs[..., None])[..., 0]
    force = -t[..., None] * u - half
    w_perp2 = (w * np.hypot(u[..., 0], u[..., 1])) ** 2
    with np.errstate(divide="ignore"):
        sag = w_perp2 * k**3 / (24.0 * t * t)
    s0 = (k + np.where(np.isfinite(sag), sag, 0.0)) / (1.0 + t / mech.ea)
    return force, s0


def _wrench_matrices(arms):
    """G_i (..., 6, 6, 3): the cabin wrench residual's derivative ``[-I; -skew(r_i)]`` with
    respect to F_i, so that the residual of (20)-(25) is ``gravity wrench + sum_i G_i F_i``."""
    g = np.zeros(arms.shape[:-1] + (6, 3))
    g[..., 0, 0] = g[..., 1, 1] = g[..., 2, 2] = -1.0
    rx, ry, rz = arms[..., 0], arms[..., 1], arms[..., 2]
    g[..., 3, 1], g[..., 3, 2] = rz, -ry
    g[..., 4, 0], g[..., 4, 2] = -rz, rx
    g[..., 5, 0], g[..., 5, 1] = ry, -rx
    return g


def _schur_step(cj, res_cable, res_eq, gmat):
    """Exact Newton step of the 24-unknown system via the Schur complement of the 3x3 cable
    blocks: ``A_i dF_i + b_i ds_i = -r_i``, ``sum G_i dF_i = -e`` give
    ``(sum G_i A_i^-1 b_i) ds = e - sum G_i A_i^-1 r_i``. Shapes: cj (N, 6, 3, 4),
    res_cable (N, 6, 3), res_eq (N, 6), gmat (N, 6, 6, 3)."""
    sol = np.linalg.solve(cj[..., :3], np.concatenate([res_cable[..., None], cj[..., 3:]], axis=-1))
    gs = gmat @ sol  # (N, 6 cable, 6 eq, 2): G A^-1 r, G A^-1 b
    m = np.swapaxes(gs[..., 1], -1, -2)  # (N, 6 eq, 6 cable)
    rhs6 = res_eq - gs[..., 0].sum(axis=-2)
    ds = np.linalg.solve(m, rhs6[..., None])[..., 0]
    df = -sol[..., 0] - sol[..., 1] * ds[..., None]
    return df, ds


def solve_iteration(
    mech: SixTowerCDPR,
    position,
    rotation=None,
    *,
    initial=None,
    tol_length: float = 1e-9,
    tol_force: float = 1e-6,
    max_iter: int = 50,
    raise_on_failure: bool = True,
) -> IterationSolution:
    """Cable forces by the paper's iteration method (24 unknowns, eqs (14)-(16), (20)-(25)).

    Newton's method with the analytic Jacobian and backtracking on the tolerance-scaled
    residual, batched over the poses ``position`` (..., 3) m and ``rotation`` (..., 3, 3).
    Converged means every end-point error <= ``tol_length`` (m), every force residual <=
    ``tol_force`` (N), every moment residual <= ``tol_force * anchor_radius`` (N m) and every
    unstrained length positive (steps to ``s_0 <= 0`` are rejected).
    ``initial`` = (force (..., 6, 3), unstrained_length (..., 6)) overrides
    :func:`straight_cable_initial_guess`. Non-converged poses raise
    :class:`~fastcdpr.cables.catenary.ConvergenceError` naming their indices unless
    ``raise_on_failure=False`` (then check ``converged``).
    """
    pos, rot, shape = _pose_arrays(position, rotation)
    n = pos.shape[0]
    p, arms = cable_geometry(mech, pos, rot)
    if initial is None:
        f, s = straight_cable_initial_guess(mech, pos, rot)
    else:
        f = np.broadcast_to(np.asarray(initial[0], dtype=float), shape + (6, 3)).reshape(n, 6, 3).copy()
        s = np.broadcast_to(np.asarray(initial[1], dtype=float), shape + (6,)).reshape(n, 6).copy()
    gw = _gravity_wrench(mech, rot)
    gmat = _wrench_matrices(arms)
    inv_scale = 1.0 / np.array([tol_force] * 3 + [tol_force * mech.anchor_radius] * 3)
    args = (mech.ea, mech.linear_density, mech.gravity)

    def evaluate(f, s, p, gmat, gw):
        pt, cj = catenary_end_point_and_jacobian(f, s, *args)
        rc = (pt - p) * (1.0 / tol_length)  # scaled residuals
        re = (gw + (gmat @ f[..., None])[..., 0].sum(axis=-2)) * inv_scale
        merit = np.maximum(np.abs(rc).max(axis=(-1, -2)), np.abs(re).max(axis=-1))
        score = (rc * rc).sum(axis=(-1, -2)) + (re * re).sum(axis=-1)
        if not (s > 0.0).all():  # unstrained lengths must stay positive (s <= 0 solves the
            bad = ~(s > 0.0).all(axis=-1)  # equations formally but is no cable)
            merit, score = np.where(bad, np.inf, merit), np.where(bad, np.inf, score)
        return cj, rc, re, merit, score

    def step(cj, rc, re, gmat):
        return _schur_step(cj, rc * tol_length, re / inv_scale, gmat)

    cj, rc, re, merit, score = evaluate(f, s, p, gmat, gw)
    iterations = np.zeros(n, dtype=int)
    active = ~(merit <= 1.0)
    for _ in range(max_iter):
        idx = np.flatnonzero(active)
        if idx.size == 0:
            break
        full = idx.size == n
        sub = (p, gmat, gw) if full else (p[idx], gmat[idx], gw[idx])
        f_a, s_a, score_a = (f, s, score) if full else (f[idx], s[idx], score[idx])
        df, ds = step(*((cj, rc, re) if full else (cj[idx], rc[idx], re[idx])), sub[1])
        nf, ns = f_a + df, s_a + ds
        ncj, nrc, nre, nmerit, nscore = evaluate(nf, ns, *sub)
        lam = None
        for _ in range(30):  # backtracking where the scaled residual did not drop
            bad = ~(nscore < score_a)
            if not bad.any():
                break
            lam = np.ones(idx.size) if lam is None else lam
            lam[bad] *= 0.5
            bf = f_a[bad] + lam[bad, None, None] * df[bad]
            bs = s_a[bad] + lam[bad, None] * ds[bad]
            out = evaluate(bf, bs, sub[0][bad], sub[1][bad], sub[2][bad])
            nf[bad], ns[bad] = bf, bs
            ncj[bad], nrc[bad], nre[bad], nmerit[bad], nscore[bad] = out
        ok = nscore < score_a
        if full and ok.all():
            f, s, cj, rc, re, merit, score = nf, ns, ncj, nrc, nre, nmerit, nscore
        else:
            keep = idx[ok]
            f[keep], s[keep], cj[keep], rc[keep], re[keep] = nf[ok], ns[ok], ncj[ok], nrc[ok], nre[ok]
            merit[keep], score[keep] = nmerit[ok], nscore[ok]
        iterations[idx] += 1
        active[idx] = ok & ~(nmerit <= 1.0)
    converged = merit <= 1.0
    result = IterationSolution(
        f.reshape(shape + (6, 3)),
        s.reshape(shape + (6,)),
        np.linalg.norm(f, axis=-1).reshape(shape + (6,)),
        converged.reshape(shape),
        iterations.reshape(shape),
        merit.reshape(shape),
    )
    if raise_on_failure and not converged.all():
        raise failure_message("solve_iteration", result.converged, result.residual, "x tolerance")
    return result


def aas_coefficients(
    mech: SixTowerCDPR,
    position,
    rotation=None,
    *,
    length_factors: tuple[float, float] = (0.99, 1.01),
    tol: float = 1e-9,
    max_iter: int = 50,
):
    """Line coefficients ``a`` (1) and ``b`` (N), each (..., 6), of eq (19) ``F_z = a F_l + b``
    through the in-plane catenary solutions (eqs (14)-(16), two unknowns F_l and F_z per
    cable: the force lies in the vertical plane of the chord) at ``s_0 = f_1 k`` and ``f_2 k``,
    ``k = |P_i|``. Also returns the cable vectors ``P`` (..., 6, 3) and arms ``R r_A`` (..., 6, 3).
    Raises :class:`~fastcdpr.cables.catenary.ConvergenceError` if a catenary solve fails."""
    p, arms = cable_geometry(mech, position, rotation)
    k = np.linalg.norm(p, axis=-1)
    fac = np.asarray(length_factors, dtype=float)
    if fac.shape != (2,) or fac[0] == fac[1]:
        raise ValueError("length_factors must be two different numbers")
    sol = solve_catenary_plane(
        np.hypot(p[..., 0], p[..., 1])[..., None], p[..., 2, None], k[..., None] * fac, mech.ea, mech.linear_density,
        mech.gravity, tol=tol, max_iter=max_iter,
    )
    fl, fz = sol.force[..., 0], sol.force[..., 1]
    a = (fz[..., 1] - fz[..., 0]) / (fl[..., 1] - fl[..., 0])
    b = fz[..., 0] - a * fl[..., 0]
    return a, b, p, arms


def solve_aas(
    mech: SixTowerCDPR,
    position,
    rotation=None,
    *,
    length_factors: tuple[float, float] = (0.99, 1.01),
    tol: float = 1e-9,
    max_iter: int = 50,
) -> AASSolution:
    """Cable forces by the AAS method, eqs (17)-(19) and (26)-(30) (derivation in the module
    docstring), batched over poses ``position`` (..., 3) m and ``rotation`` (..., 3, 3)."""
    position = np.asarray(position, dtype=float)
    rotation = np.eye(3) if rotation is None else np.asarray(rotation, dtype=float)
    a, b, p, arms = aas_coefficients(mech, position, rotation, length_factors=length_factors, tol=tol, max_iter=max_iter)
    lh = np.hypot(p[..., 0], p[..., 1])
    c, d = p[..., 0] / lh, p[..., 1] / lh
    rx, ry, rz = arms[..., 0], arms[..., 1], arms[..., 2]
    mat = np.stack([c, d, a, ry * a + rz * d, rx * a + rz * c, ry * c - rx * d], axis=-2)
    gw = _gravity_wrench(mech, np.broadcast_to(rotation, a.shape[:-1] + (3, 3)))
    # gw = (0, 0, mg, mg e_y, -mg e_x, 0): B = (0, 0, mg - sum b, mg e_y - sum r_y b, mg e_x - sum r_x b, 0)
    rhs = np.stack(
        [
            np.zeros(a.shape[:-1]),
            np.zeros(a.shape[:-1]),
            gw[..., 2] - b.sum(-1),
            gw[..., 3] - (ry * b).sum(-1),
            -gw[..., 4] - (rx * b).sum(-1),
            np.zeros(a.shape[:-1]),
        ],
        axis=-1,
    )
    fl = np.linalg.solve(mat, rhs[..., None])[..., 0]
    force = np.stack([-c * fl, -d * fl, a * fl + b], axis=-1)
    return AASSolution(force, np.linalg.norm(force, axis=-1), fl, a, b, (fl > 0.0).all(axis=-1))


def zenith_angle(position, point) -> np.ndarray:
    """Angle (...) in rad between the nadir at ``point`` (3,) and the direction from ``point``
    to ``position`` (..., 3), i.e. the zenith angle of the cabin seen from ``point``."""
    v = np.asarray(point, dtype=float) - np.asarray(position, dtype=float)
    return np.arctan2(np.hypot(v[..., 0], v[..., 1]), v[..., 2])


def attitude_towards_point(position, point, factor) -> np.ndarray:
    """Cabin attitude (..., 3, 3): zero-torsion tilt of the cabin z axis towards ``point``
    (e.g. the centre of curvature (0, 0, R)) by ``factor`` times :func:`zenith_angle`, about the
    horizontal axis ``z x h`` (``h`` the horizontal unit vector from the cabin towards ``point``).
    ``factor = 1`` aligns the cabin axis with the line to ``point``; an inference from aas
    Tables 3-5 (docs/inferences.md), not stated in the paper."""
    position = np.asarray(position, dtype=float)
    v = np.asarray(point, dtype=float) - position
    h = np.hypot(v[..., 0], v[..., 1])
    h_safe = np.where(h > 0.0, h, 1.0)
    axis = np.stack([-v[..., 1] / h_safe, v[..., 0] / h_safe, np.zeros_like(h)], axis=-1)
    axis = np.where((h > 0.0)[..., None], axis, np.array([1.0, 0.0, 0.0]))
    return axis_angle_matrix(axis, np.asarray(factor, dtype=float) * zenith_angle(position, point))


class AttitudeFit(NamedTuple):
    """Result of :func:`fit_attitude_factor`: ``factor`` (1), its standard error
    ``factor_std``, ``residual`` (..., 6) model minus reference in N, ``relative_residual``
    (..., 6), ``rms`` in N."""

    factor: float
    factor_std: float
    residual: np.ndarray
    relative_residual: np.ndarray
    rms: float


def fit_attitude_factor(
    mech: SixTowerCDPR,
    positions,
    tensions,
    *,
    point=None,
    method: str = "iteration",
    factor0: float = 0.4,
    length_factors: tuple[float, float] = (0.99, 1.01),
) -> AttitudeFit:
    """Least-squares fit of the tilt factor of :func:`attitude_towards_point` to reference
    lower-end tensions ``tensions`` (..., 6) N at ``positions`` (..., 3) m (e.g. aas Table 3),
    using ``method`` 'iteration' or 'aas'; ``point`` defaults to the centre of curvature."""
    from scipy.optimize import least_squares

    positions = np.asarray(positions, dtype=float)
    ref = np.asarray(tensions, dtype=float)
    point = mech.curvature_centre if point is None else np.asarray(point, dtype=float)

    def model(x):
        rot = attitude_towards_point(positions, point, x)
        if method == "iteration":
            return solve_iteration(mech, positions, rot).tension
        if method == "aas":
            return solve_aas(mech, positions, rot, length_factors=length_factors).tension
        raise ValueError(f"unknown method {method!r}")

    fit = least_squares(lambda x: (model(x[0]) - ref).ravel(), [factor0], x_scale=[0.1], xtol=1e-12, ftol=1e-12)
    res = model(fit.x[0]) - ref
    dof = max(res.size - 1, 1)
    jtj = float(fit.jac[:, 0] @ fit.jac[:, 0])
    std = float(np.sqrt((res**2).sum() / dof / jtj)) if jtj > 0 else float("nan")
    return AttitudeFit(float(fit.x[0]), std, res, res / ref, float(np.sqrt(np.mean(res**2))))

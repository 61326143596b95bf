"""The sag-aware available wrench set of robots with catenary cables.

With a straight cable the wrench of cable i at a fixed pose is t_i [u_i; r_i x u_i], a ray
segment over t_min <= t_i <= t_max, and the available wrench set is the zonotope of
:mod:`fastcdpr.core.wrench_sets`. A catenary cable's end force turns as its tension changes (its
sag shrinks), so its wrench traces a curve w_i(t) (t: the tension at the platform end, the
end the bounds apply to here). The set of wrenches the cables can supply is the Minkowski
sum of these curves; we use its convex hull (the sum of the curves' convex hulls), which is
what any convex margin argument needs.

Discretisation: each curve is sampled at K tensions evenly spaced over its bounds (exact
catenary solutions, :func:`sag_curves`), and the set S_K is the sum of the convex hulls of
the samples. S_K lies inside the true convexified set S, and S lies inside S_K grown by
delta = sum_i delta_i, delta_i the largest distance of curve i from its polyline. We
estimate delta_i from the exact curve at the midpoints of the samples (the sagitta kappa h^2/8
of a smooth curve; the estimate, not a proof, since the curvature is largest at low
tension). So a radius computed on S_K is at most the true one and about delta / |c_F|
below it at most (``*_error`` below, c the binding normal).

Margins (FMI, MMI): the radius of the largest ball centred at the state point q inside a
cross-section of S_K is min over normals c of (h(c) - c.q) / |c_free|, h the support
function h(c) = sum_i max_k c.w_ik (the ball-in-section duality behind method II of the
cdfp paper, section 3.3), attained at a facet normal of S_K. For straight cables these are
the zonotope's facets; with sag we start from the chord zonotope's facet normals, snap each
to the nearby facets of S_K (normals orthogonal to one chain segment of each of n - 1
cables) and shoot rays: the exit point of the ray from q along the current normal's
section direction (an LP) has a supporting hyperplane (the LP dual) whose radius is
smaller unless the ball already touches there. The result is exact for S_K up to the
chance of a local minimum far from every chord facet (tests check it with LPs along the
binding and random directions).
"""

from typing import NamedTuple

import numpy as np
from scipy.optimize import linprog

from fastcdpr.core.robots.model import Robot, as_poses, statics
from fastcdpr.core.wrench_sets import hyperplane_shifting, section_radius


class SagCurves(NamedTuple):
    """Wrench samples of each cable: ``wrench`` (P, m, K, 6) (N, N m about the platform
    origin), ``tension`` (P, m, K) at the platform end (N), ``unstrained_length`` (P, m, K)
    (m), and ``deviation`` (P, m): the largest distance of the curve from its polyline
    (wrench coordinates), evaluated at the midpoints."""

    wrench: np.ndarray
    tension: np.ndarray
    unstrained_length: np.ndarray
    deviation: np.ndarray


def sag_curves(robot: Robot, poses, samples: int = 33) -> SagCurves:
    """Sample every cable's wrench curve at ``samples`` tensions (see the module docstring).
    Each cable model gives its curve (:meth:`~fastcdpr.core.cables.model.CableModel.sag_forces`):
    catenary cables exact catenary end forces, the others rays along their force directions.
    Poses are flattened to (P,)."""
    if samples < 2:
        raise ValueError("samples must be >= 2")
    p = as_poses(robot, poses)
    if p.base_rotation is not None:
        raise ValueError("catenaries hang in the world frame: give poses without base_rotation")
    st = statics(robot, p)
    chords = st.chords.reshape(-1, robot.m, 3)
    arms = st.arms.reshape(-1, robot.m, 3)
    directions = np.swapaxes(st.A[..., :3, :], -1, -2).reshape(-1, robot.m, 3)
    u = np.linspace(0.0, 1.0, 2 * samples - 1)  # samples and their midpoints
    tension = robot.tension_min[:, None] + u * (robot.tension_max - robot.tension_min)[:, None]  # (m, 2K-1)
    tension = np.broadcast_to(tension, (len(chords),) + tension.shape)
    force = np.empty(tension.shape + (3,))  # pull on the platform
    length = np.empty(tension.shape)
    for group in robot.cables:
        i = group.index
        force[:, i], length[:, i] = group.sag_forces(chords[:, i], directions[:, i], tension[:, i], robot.ea[i], robot.gravity)
    wrench = np.concatenate([force, np.cross(arms[:, :, None, :], force)], axis=-1)  # (P, m, 2K-1, 6)
    nodes, mids = wrench[:, :, ::2], wrench[:, :, 1::2]
    deviation = np.max(np.linalg.norm(mids - 0.5 * (nodes[:, :, 1:] + nodes[:, :, :-1]), axis=-1), axis=-1)
    return SagCurves(nodes, tension[:, :, ::2], length[:, :, ::2], deviation)


class SagMargins(NamedTuple):
    """FMI (N) and MMI (N m) of the sag-aware set S_K per pose (P,), those of the chord
    zonotope (straight cables along the chords, same bounds), and the discretisation error
    bounds (N, N m) delta / |c_free| at the binding normals."""

    fmi: np.ndarray
    mmi: np.ndarray
    fmi_chord: np.ndarray
    mmi_chord: np.ndarray
    fmi_error: np.ndarray
    mmi_error: np.ndarray


def support(wrench: np.ndarray, c: np.ndarray) -> np.ndarray:
    """Support function h(c) = sum_i max_k c . w_ik of the sum of the curves' hulls; ``wrench``
    (m, K, 6), ``c`` (..., 6)."""
    return np.max(np.einsum("mkj,...j->...mk", wrench, c), axis=-1).sum(axis=-1)


def _radius(wrench, q, c, free):
    c = c / np.linalg.norm(c)
    return (support(wrench, c) - c @ q) / np.linalg.norm(c[free])


def _snap(wrench, q, c, free):
    """Snap a near-optimal normal ``c`` to facet normals of the sample polytope: for each
    cable the chain segments next to its support vertex, the n - 1 cables whose segment is
    most nearly orthogonal to c, and the normals orthogonal to one such segment per cable
    (every left/right choice); returns the smallest radius among them and c itself."""
    m, k, n = wrench.shape
    top = np.argmax(wrench @ c, axis=-1)
    options = []
    for i in range(m):
        segs = [wrench[i, j + 1] - wrench[i, j] for j in (top[i] - 1, top[i]) if 0 <= j < k - 1]
        tang = [abs(seg @ c) / max(np.linalg.norm(seg), 1e-300) for seg in segs]
        options.append((min(tang), segs))
    chosen = sorted(range(m), key=lambda i: options[i][0])[: n - 1]
    best_r, best_c = _radius(wrench, q, c, free), c
    for pick in np.ndindex(*(len(options[i][1]) for i in chosen)):
        rows = np.array([options[i][1][j] for i, j in zip(chosen, pick)])
        normal = np.linalg.svd(rows)[2][-1]
        normal = normal if normal @ c > 0 else -normal
        if np.linalg.norm(normal[free]) > 1e-12:
            r = _radius(wrench, q, normal, free)
            if r < best_r:
                best_r, best_c = r, normal
    return float(best_r), best_c


def section_radius_sag(wrench: np.ndarray, q: np.ndarray, free, starts: np.ndarray):
    """Radius of the largest ball centred at ``q`` (6,) in the cross-section (coordinates
    ``free`` vary, the others held at q) of the set with samples ``wrench`` (m, K, 6).

    From every start normal (e.g. the chord zonotope's facet normals, (k, 6)): snap to the
    nearby facet normals of the sample polytope (:func:`_snap`), then shoot rays (:func:`_refine`)
    until the radius stops falling; the smallest radius wins. Returns (radius, unit normal)."""
    free = np.asarray(free)
    best_r, best_c = np.inf, None
    for c0 in starts:
        if np.linalg.norm(c0[free]) <= 1e-12 * np.linalg.norm(c0):
            continue  # parallel to the section: never binds
        r, c = _refine(wrench, q, _snap(wrench, q, c0 / np.linalg.norm(c0), free)[1], free)
        if r < best_r:
            best_r, best_c = r, c
    return float(best_r), best_c


def sag_margins(robot: Robot, poses, samples: int = 33) -> SagMargins:
    """FMI and MMI of the platform's weight in the sag-aware available wrench set, per pose
    (flattened), with the chord zonotope's values and the discretisation error bounds."""
    p = as_poses(robot, poses)
    curves = sag_curves(robot, p, samples)
    st = statics(robot, p)
    A, q = st.A.reshape(-1, 6, robot.m), st.q.reshape(-1, 6)
    facets = hyperplane_shifting(A, robot.tension_min, robot.tension_max)
    chord_f, chord_m = section_radius(facets, q, range(3)), section_radius(facets, q, range(3, 6))
    out = np.empty((4, len(q)))
    delta = curves.deviation.sum(axis=-1)
    for k in range(len(q)):
        starts = facets.normal[k][facets.valid[k]]
        for row, free in ((0, np.arange(3)), (1, np.arange(3, 6))):
            r, c = section_radius_sag(curves.wrench[k], q[k], free, starts)
            out[row, k], out[row + 2, k] = r, delta[k] / np.linalg.norm(c[free])
    return SagMargins(out[0], out[1], chord_f, chord_m, out[2], out[3])


def _step_lp(wrench, q, direction):
    m, k, n = wrench.shape
    scale = float(np.max(np.abs(wrench)))
    a_eq = np.zeros((n + m, m * k + 1))
    a_eq[:n, :-1] = wrench.reshape(m * k, n).T / scale
    a_eq[:n, -1] = -np.asarray(direction, float) / scale
    for i in range(m):
        a_eq[n + i, i * k:(i + 1) * k] = 1.0
    b_eq = np.concatenate([np.asarray(q, float) / scale, np.ones(m)])
    cost = np.zeros(m * k + 1)
    cost[-1] = -1.0
    return linprog(cost, A_eq=a_eq, b_eq=b_eq, bounds=[(0, None)] * (m * k + 1), method="highs")


def max_step_lp(wrench: np.ndarray, q: np.ndarray, direction: np.ndarray) -> float:
    """Largest s with q + s direction in the sum of the sample hulls (an LP over convex
    weights per cable, HiGHS); NaN if q itself is outside. An independent check of
    :func:`section_radius_sag` (the radius is the minimum of this over section directions)."""
    res = _step_lp(wrench, q, direction)
    return float(res.x[-1]) if res.status == 0 else float("nan")


def _refine(wrench, q, c, free, rounds: int = 8):
    """Ray shooting: the LP's exit point along the current normal's section direction has a
    supporting hyperplane (the LP dual of the wrench rows), whose radius may be smaller;
    repeat while it falls. Returns (radius, normal)."""
    best_r, best_c = _radius(wrench, q, c, free), c
    for _ in range(rounds):
        u = np.zeros(len(q))
        u[free] = best_c[free] / np.linalg.norm(best_c[free])
        res = _step_lp(wrench, q, u)
        if res.status != 0:
            break
        y = np.asarray(res.eqlin.marginals[: len(q)])
        improved = False
        for normal in (y, -y):
            if np.linalg.norm(normal[free]) > 1e-12 * max(np.linalg.norm(normal), 1e-300):
                r = _radius(wrench, q, normal, free)
                if r < best_r * (1 - 1e-13):
                    best_r, best_c, improved = r, normal / np.linalg.norm(normal), True
        if not improved:
            break
    return best_r, best_c

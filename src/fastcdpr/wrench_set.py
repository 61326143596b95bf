"""Available wrench set (AWS) of a cable robot and its force/moment cross-sections,
sections 3.1-3.3 of the cdfp paper, for any number of cables m >= DOF n.

Conventions. ``A`` is the structure matrix ``(..., n, m)``: the cables supply the wrench
``A @ t`` for tensions ``t_min <= t <= t_max`` (N), so the AWS is the zonotope
{A t} (eq (2)). The state point ``q`` (``(..., n)``) is the wrench the cables must supply,
i.e. minus the external wrench (gravity, auxiliary branches): the robot is in equilibrium
with admissible tensions iff ``q`` lies in the AWS. The first ``n_force`` coordinates are
forces (N), the rest moments (N m).

Two representations, as in the paper:

* convex hull method (eq (3)): the 2^m vertices and their ``scipy.spatial.ConvexHull``;
* hyperplane shifting (eqs (4)-(5), Gouttefarde & Krut 2010): for every set of n-1 cables
  of rank n-1, the unit normal c orthogonal to their columns gives the facet pair
  c.x <= sum_j max(c.a_j t_min_j, c.a_j t_max_j) and -c.x <= -sum_j min(...); up to
  2 C(m, n-1) facets (12 for six cables and six DOF: a parallelotope, 64 vertices).

Cross-sections (force hull: moments held at the state moment; moment hull: forces held)
and the force / moment margin indices FMI / MMI (radius of the largest ball centred at the
state point inside the cross-section) follow method I (section 3.2, cutting the simplices
of the hull step by step) or method II (section 3.3, eq (7): substituting the fixed
coordinates into the facet inequalities). Method II is vectorised over poses.

Where the state point is outside the AWS the radius is negative (minus the largest facet
violation in the section, a lower bound of the distance to the cross-section; -inf where a
violated facet is parallel to the section, i.e. the cross-section is empty), and
``feasible`` is False. A singular structure matrix (rank < n: flat AWS without interior)
gives ``singular`` True, ``feasible`` False and radii <= 0.
"""

from itertools import combinations
from typing import NamedTuple, Sequence

import numpy as np
from scipy.optimize import linprog
from scipy.spatial import ConvexHull, QhullError

RANK_TOL = 1e-9  # relative singular-value threshold for "rank deficient"
PARALLEL_TOL = 1e-9  # |normal restricted to the section| below which a facet is parallel to it


# --------------------------------------------------------------------------- vertices, hull


def tension_combinations(m: int) -> np.ndarray:
    """All 2^m min/max choices, ``(2^m, m)`` of 0/1 (alpha of eq (3)); row k is the binary
    expansion of k, cable 0 the least significant bit."""
    return ((np.arange(2**m)[:, None] >> np.arange(m)) & 1).astype(float)


def aws_vertices(A: np.ndarray, t_min, t_max) -> np.ndarray:
    """Nodes N_k = A (t_min + alpha_k (t_max - t_min)) of eq (3) for all 2^m alpha_k in {0,1}^m.

    ``A`` (..., n, m); ``t_min``, ``t_max`` scalars or ``(..., m)`` (N). Returns
    ``(..., 2^m, n)``. For a non-redundant, non-singular robot (m = n) all are vertices.
    """
    A = np.asarray(A, dtype=float)
    m = A.shape[-1]
    t_min = np.broadcast_to(np.asarray(t_min, dtype=float), A.shape[:-2] + (m,))
    t_max = np.broadcast_to(np.asarray(t_max, dtype=float), A.shape[:-2] + (m,))
    alpha = tension_combinations(m)
    tensions = t_min[..., None, :] + alpha * (t_max - t_min)[..., None, :]
    return np.einsum("...nm,...km->...kn", A, tensions)


def _scale(points: np.ndarray) -> float:
    s = float(np.max(np.abs(points))) if points.size else 1.0
    return s if s > 0 else 1.0


def aws_hull(A: np.ndarray, t_min, t_max) -> ConvexHull | None:
    """Convex hull of the AWS nodes for one pose (``A`` (n, m)), or None when Qhull fails
    (flat AWS, singular pose). Coordinates are the wrench coordinates (N, N m)."""
    pts = aws_vertices(A, t_min, t_max)
    try:
        return ConvexHull(pts)
    except (QhullError, ValueError):
        return None


def hull_facets(hull: ConvexHull, decimals: int = 9) -> tuple[np.ndarray, np.ndarray]:
    """Distinct facets of a Qhull hull as ``(normals (k, n), offsets (k,))`` with unit normals
    and ``normal . x <= offset`` inside. Qhull returns one row per simplex; coplanar rows are
    merged (normals and offsets / scale rounded to ``decimals``)."""
    eq = hull.equations
    normal, offset = eq[:, :-1], -eq[:, -1]
    scale = _scale(hull.points)
    key = np.round(np.concatenate([normal, (offset / scale)[:, None]], axis=1), decimals)
    _, idx = np.unique(key, axis=0, return_index=True)
    idx = np.sort(idx)
    return normal[idx], offset[idx]


def in_hull_vertex_test(points: np.ndarray, q: np.ndarray) -> bool:
    """Membership test of section 3.2 step (2), eq (6): ``q`` is in conv(points) iff adding it
    does not make it a vertex of the new hull. One pose; False if Qhull fails."""
    pts = np.vstack([np.asarray(points, dtype=float), np.asarray(q, dtype=float)[None]])
    try:
        hull = ConvexHull(pts)
    except (QhullError, ValueError):
        return False
    return bool(len(pts) - 1 not in set(hull.vertices))


# --------------------------------------------------------------------------- hyperplane shifting


class Facets(NamedTuple):
    """H-representation ``normal . x <= offset`` of the AWS, batched over poses.

    ``normal`` (..., k, n) unit normals in wrench coordinates; ``offset`` (..., k); ``valid``
    (..., k) False for cable subsets of rank < n-1 (their rows are zero / +inf and never
    bind); ``singular`` (...) True where rank(A) < n.
    """

    normal: np.ndarray
    offset: np.ndarray
    valid: np.ndarray
    singular: np.ndarray


def is_singular(A: np.ndarray, rank_tol: float = RANK_TOL) -> np.ndarray:
    """True where the structure matrix ``(..., n, m)`` has rank < n: s_min <= rank_tol s_max
    of its singular values. Square stacks take :func:`_square_inverse` (an SVD only near the
    threshold)."""
    A = np.asarray(A, dtype=float)
    n, m = A.shape[-2:]
    if n == m:
        return _square_inverse(A.reshape(-1, n, n), rank_tol)[1].reshape(A.shape[:-2])
    return _svd_singular(A, rank_tol)


def _svd_singular(A: np.ndarray, rank_tol: float) -> np.ndarray:
    s = np.linalg.svd(A, compute_uv=False)
    return s[..., -1] <= rank_tol * s[..., 0]


def _square_inverse(A: np.ndarray, rank_tol: float) -> tuple[np.ndarray, np.ndarray]:
    """A^-1 and the rank flag of :func:`is_singular` for a flat stack ``(k, n, n)``.

    kappa = ||A||_F ||A^-1||_F lies between s_max / s_min and n times it, so kappa < 1 /
    rank_tol proves full rank and only the poses with a larger kappa take an SVD. Rows of
    the inverse are NaN or meaningless where singular."""
    try:
        inv = np.linalg.inv(A)
    except np.linalg.LinAlgError:  # an exactly singular pose somewhere in the stack
        singular = _svd_singular(A, rank_tol)
        inv = np.full_like(A, np.nan)
        inv[~singular] = np.linalg.inv(A[~singular])
        return inv, singular
    kappa = np.sqrt(np.einsum("kij,kij->k", A, A) * np.einsum("kij,kij->k", inv, inv))
    singular = np.zeros(len(A), dtype=bool)
    check = ~(kappa < 1.0 / rank_tol)
    if check.any():
        singular[check] = _svd_singular(A[check], rank_tol)
    return inv, singular


def _normals_general(A: np.ndarray, subsets: np.ndarray, rank_tol: float) -> tuple[np.ndarray, np.ndarray]:
    """Unit normals (..., C, n) to the columns of each cable subset by the generalised cross
    product (cofactors), and validity (rank n-1: |c| / prod |a_j| > rank_tol)."""
    n = A.shape[-2]
    cols = np.swapaxes(A, -1, -2)[..., subsets, :]  # (..., C, n-1, n): subset columns as rows
    keep = [np.array([j for j in range(n) if j != i]) for i in range(n)]
    c = np.stack([(-1) ** i * np.linalg.det(cols[..., keep[i]]) for i in range(n)], axis=-1)
    norm = np.linalg.norm(c, axis=-1)
    ref = np.prod(np.linalg.norm(cols, axis=-1), axis=-1)
    valid = norm > rank_tol * np.maximum(ref, np.finfo(float).tiny)
    with np.errstate(invalid="ignore", divide="ignore"):
        c = np.where(valid[..., None], c / norm[..., None], 0.0)
    return c, valid


def hyperplane_shifting(A: np.ndarray, t_min, t_max, rank_tol: float = RANK_TOL, general: bool = False) -> Facets:
    """Facets of the AWS by hyperplane shifting (section 3.1, eqs (4)-(5)), batched.

    For each of the C(m, n-1) cable subsets (``itertools.combinations`` order) the unit
    normal c to their columns gives the pair c.x <= b+ and -c.x <= -b-, with b+/- the
    largest / smallest c.A t over the tension box. Facets ``[0, C)`` are the "+" sides,
    ``[C, 2C)`` the "-" sides. For m = n and a non-singular pose c is the normalised row of
    A^-1 of the cable left out, so the facets are t_min <= A^-1 x <= t_max (fast path).
    ``general=True`` forces the cofactor path. ``A`` (..., n, m), ``t_min``/``t_max``
    scalars or (..., m), N.
    """
    A = np.asarray(A, dtype=float)
    n, m = A.shape[-2:]
    if n < 2 or m < n:
        raise ValueError(f"need m >= n >= 2 (got n={n}, m={m})")
    batch = A.shape[:-2]
    t_min = np.broadcast_to(np.asarray(t_min, dtype=float), batch + (m,)).reshape(-1, m)
    t_max = np.broadcast_to(np.asarray(t_max, dtype=float), batch + (m,)).reshape(-1, m)
    A = A.reshape(-1, n, m)  # flat batch inside, reshaped back at the end
    subsets = np.array(list(combinations(range(m), n - 1)))  # (C, n-1)
    if m == n and not general:
        inv, singular = _square_inverse(A, rank_tol)
        left_out = n - 1 - np.arange(n)  # subset c leaves out cable n-1-c
        g = np.where(singular[:, None, None], 1.0, inv[:, left_out, :])  # singular: below
        gn = np.linalg.norm(g, axis=-1)
        c = g / gn[..., None]
        upper = t_max[:, left_out] / gn
        lower = t_min[:, left_out] / gn
        valid = np.ones((len(A), n), dtype=bool)
        if np.any(singular):  # general path for the singular poses only
            cs, vs = _normals_general(A[singular], subsets, rank_tol)
            ps = np.where(_members(subsets, m), 0.0, np.einsum("...cn,...nm->...cm", cs, A[singular]))
            c[singular], valid[singular] = cs, vs
            upper[singular], lower[singular] = _box_extremes(ps, t_min[singular], t_max[singular])
    else:
        singular = _svd_singular(A, rank_tol) if m > n else _square_inverse(A, rank_tol)[1]
        c, valid = _normals_general(A, subsets, rank_tol)
        proj = np.where(_members(subsets, m), 0.0, np.einsum("...cn,...nm->...cm", c, A))
        upper, lower = _box_extremes(proj, t_min, t_max)
    normal = np.concatenate([c, -c], axis=-2)
    offset = np.concatenate([upper, -lower], axis=-1)
    valid = np.concatenate([valid, valid], axis=-1)
    normal = np.where(valid[..., None], normal, 0.0)
    offset = np.where(valid, offset, np.inf)
    k = 2 * len(subsets)
    return Facets(
        normal.reshape(batch + (k, n)),
        offset.reshape(batch + (k,)),
        valid.reshape(batch + (k,)),
        singular.reshape(batch),
    )


def _members(subsets: np.ndarray, m: int) -> np.ndarray:
    member = np.zeros((len(subsets), m), dtype=bool)
    member[np.arange(len(subsets))[:, None], subsets] = True
    return member


def _box_extremes(proj: np.ndarray, t_min: np.ndarray, t_max: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """max and min of sum_j proj_j t_j over the tension box, (..., C)."""
    lo_t, hi_t = t_min[..., None, :], t_max[..., None, :]
    upper = np.sum(np.maximum(proj * lo_t, proj * hi_t), axis=-1)
    lower = np.sum(np.minimum(proj * lo_t, proj * hi_t), axis=-1)
    return upper, lower


def facet_slack(facets: Facets, q: np.ndarray) -> np.ndarray:
    """``offset - normal . q`` per facet (..., k): the signed distance of ``q`` to each facet
    hyperplane in wrench coordinates (unit normals), >= 0 inside; +inf for invalid rows."""
    q = np.asarray(q, dtype=float)
    return facets.offset - np.einsum("...kn,...n->...k", facets.normal, q)


class Membership(NamedTuple):
    """Eq (8): ``feasible`` (...) and the signed margin (...): min facet slack, > 0 inside
    (N/N m mixed, unit-normal distance in wrench coordinates), < 0 outside."""

    feasible: np.ndarray
    margin: np.ndarray


def membership(facets: Facets, q: np.ndarray) -> Membership:
    """Is the state point ``q`` inside the AWS (eq (8), W^T q - b <= 0)? Singular poses are
    reported infeasible with margin <= 0."""
    margin = np.min(facet_slack(facets, q), axis=-1)
    margin = np.where(facets.singular, np.minimum(margin, 0.0), margin)
    feasible = (margin >= 0.0) & ~facets.singular
    return Membership(feasible, margin)


def section_radius(facets: Facets, q: np.ndarray, free: Sequence[int]) -> np.ndarray:
    """Method II (section 3.3, eq (7)): radius of the largest ball centred at ``q`` inside the
    cross-section of the AWS by the affine subspace through ``q`` spanned by the coordinates
    ``free`` (the others held at their values in ``q``).

    Each facet restricted to the section is w_F . x_F <= b - w_M . q_M with distance
    d_i = slack_i / |w_F,i| from q (eq (7), step (3)); the radius is min_i d_i over facets not
    parallel to the section. Negative outside (see module notes), -inf if a violated facet is
    parallel to the section (empty cross-section); <= 0 for singular poses. Shape (...).
    """
    free = np.asarray(free, dtype=int)
    slack = facet_slack(facets, q)
    wfree = np.linalg.norm(facets.normal[..., free], axis=-1)
    parallel = wfree <= PARALLEL_TOL
    with np.errstate(divide="ignore", invalid="ignore"):
        dist = np.where(parallel, np.where(slack >= 0, np.inf, -np.inf), slack / wfree)
    dist = np.where(facets.valid, dist, np.inf)
    radius = np.min(dist, axis=-1)
    return np.where(facets.singular, np.minimum(radius, 0.0), radius)


def weakest_direction(facets: Facets, q: np.ndarray, free: Sequence[int]) -> np.ndarray:
    """Unit vector in the ``free`` coordinates from ``q`` towards the tangent point of the
    inscribed ball (the binding facet's restricted normal): the weakest direction of Fig. 10.
    Shape (..., len(free))."""
    free = np.asarray(free, dtype=int)
    slack = facet_slack(facets, q)
    wf = facets.normal[..., free]
    wn = np.linalg.norm(wf, axis=-1)
    with np.errstate(divide="ignore", invalid="ignore"):
        dist = np.where((wn > PARALLEL_TOL) & facets.valid, slack / wn, np.inf)
    k = np.argmin(dist, axis=-1)
    w = np.take_along_axis(wf, k[..., None, None], axis=-2)[..., 0, :]
    return w / np.linalg.norm(w, axis=-1, keepdims=True)


class MarginIndices(NamedTuple):
    """FMI (N) and MMI (N m), the membership flag and signed margin of eq (8), and the
    singular flag, each of shape (...). ``mmi`` is NaN when there are no moment coordinates."""

    fmi: np.ndarray
    mmi: np.ndarray
    feasible: np.ndarray
    margin: np.ndarray
    singular: np.ndarray


def margin_indices(A: np.ndarray, q: np.ndarray, t_min, t_max, n_force: int = 3) -> MarginIndices:
    """FMI and MMI by method II for batched poses (section 3.3): force section at the state
    moment, moment section at the state force. ``A`` (..., n, m), ``q`` (..., n), the first
    ``n_force`` coordinates are forces. By the facets of :func:`hyperplane_shifting`; for
    square robots :func:`square_margin_indices` gives the same to round-off at about half
    the cost (the workflow keeps these bits: its CDFP geometry fit amplifies round-off)."""
    A = np.asarray(A, dtype=float)
    n = A.shape[-2]
    facets = hyperplane_shifting(A, t_min, t_max)
    return indices_from_facets(facets, q, n, n_force)


def square_margin_indices(
    A: np.ndarray, q: np.ndarray, t_min, t_max, n_force: int = 3, rank_tol: float = RANK_TOL
) -> tuple[MarginIndices, np.ndarray]:
    """Method II in closed form for m = n, with the unique tensions t = A^-1 q (N; NaN where
    singular), batched over poses.

    With g_i the rows of A^-1 the facets are t_min_i <= g_i . x <= t_max_i (section 3.1), so
    the slack of facet pair i at q is s_i = min(t_max_i - t_i, t_i - t_min_i) / |g_i| and its
    distance within a section (eq (7)) is min(...) / |g_i restricted to the free coordinates|:
    the FMI/MMI and the eq (8) margin need one inverse and row norms, no facet arrays. The
    rank test is :func:`is_singular`'s; singular poses take the general facets of
    :func:`hyperplane_shifting`, so every result equals :func:`indices_from_facets`.
    """
    A = np.asarray(A, dtype=float)
    n = A.shape[-1]
    if A.shape[-2] != n or n < 2:
        raise ValueError(f"need a square structure matrix with n >= 2, got {A.shape[-2:]}")
    batch = np.broadcast_shapes(A.shape[:-2], np.shape(q)[:-1])
    A = np.broadcast_to(A, batch + (n, n)).reshape(-1, n, n)
    q = np.broadcast_to(np.asarray(q, dtype=float), batch + (n,)).reshape(-1, n)
    t_min = np.broadcast_to(np.asarray(t_min, dtype=float), batch + (n,)).reshape(-1, n)
    t_max = np.broadcast_to(np.asarray(t_max, dtype=float), batch + (n,)).reshape(-1, n)
    inv, singular = _square_inverse(A, rank_tol)
    # cable index first, poses last: the minima over cables are then fast elementwise reductions
    t = np.einsum("kij,kj->ik", inv, q)
    row_f = np.einsum("kij,kij->ik", inv[..., :n_force], inv[..., :n_force])  # |g_i|^2, forces
    row_m = np.einsum("kij,kij->ik", inv[..., n_force:], inv[..., n_force:])  # and moments
    norm2 = row_f + row_m
    slack = np.minimum(t_max.T - t, t - t_min.T)
    margin = (slack / np.sqrt(norm2)).min(axis=0)

    def radius(norm2_free: np.ndarray) -> np.ndarray:
        parallel = norm2_free <= PARALLEL_TOL**2 * norm2
        if not parallel.any():
            return (slack / np.sqrt(norm2_free)).min(axis=0)
        with np.errstate(divide="ignore", invalid="ignore"):
            dist = np.where(parallel, np.where(slack >= 0.0, np.inf, -np.inf), slack / np.sqrt(norm2_free))
        return dist.min(axis=0)

    fmi = radius(row_f)
    mmi = radius(row_m) if n_force < n else np.full(len(A), np.nan)
    t = t.T
    if singular.any():  # rank < n: the general facets (valid subsets only)
        facets = hyperplane_shifting(A[singular], t_min[singular], t_max[singular], rank_tol, general=True)
        ref = indices_from_facets(facets, q[singular], n, n_force)
        fmi[singular], mmi[singular], margin[singular] = ref.fmi, ref.mmi, ref.margin
        t[singular] = np.nan
    feasible = (margin >= 0.0) & ~singular
    out = MarginIndices(fmi, mmi, feasible, margin, singular)
    return MarginIndices(*(a.reshape(batch) for a in out)), t.reshape(batch + (n,))


def indices_from_facets(facets: Facets, q: np.ndarray, n: int, n_force: int = 3) -> MarginIndices:
    """:func:`margin_indices` from precomputed facets (e.g. to shift the state point)."""
    mem = membership(facets, q)
    fmi = section_radius(facets, q, range(n_force))
    if n_force < n:
        mmi = section_radius(facets, q, range(n_force, n))
    else:
        mmi = np.full(np.shape(fmi), np.nan)
    return MarginIndices(fmi, mmi, mem.feasible, mem.margin, facets.singular)


# --------------------------------------------------------------------------- method I


class CrossSection(NamedTuple):
    """A cross-section by method I: ``points`` (k, d) in the free coordinates (absolute
    values), their hull (None if the section has no interior, or d == 1), and the radius of
    the ball centred at the state point (negative outside; -inf if empty)."""

    points: np.ndarray
    hull: ConvexHull | None
    radius: float


def _cut(points: np.ndarray, col: int, simplices: np.ndarray, eps: float) -> np.ndarray:
    """Points where the edges of the simplices cross the hyperplane ``x[col] = 0`` (steps (b)-(d)
    of section 3.2), with that coordinate dropped."""
    d = simplices.shape[1]
    pairs = np.array(list(combinations(range(d), 2)))
    edges = np.sort(simplices[:, pairs].reshape(-1, 2), axis=1)
    edges = np.unique(edges, axis=0)
    v = points[:, col]
    on = np.abs(v) <= eps
    vi, vj = v[edges[:, 0]], v[edges[:, 1]]
    cross = (vi * vj < 0) & ~on[edges[:, 0]] & ~on[edges[:, 1]]
    e = edges[cross]
    lam = (vi[cross] / (vi[cross] - vj[cross]))[:, None]
    inter = points[e[:, 0]] + lam * (points[e[:, 1]] - points[e[:, 0]])
    out = np.vstack([inter, points[on]])
    return np.delete(out, col, axis=1)


def simplex_cut(points: np.ndarray, col: int, simplices: np.ndarray, eps: float = 1e-12) -> np.ndarray:
    """Steps (b)-(d) of section 3.2 in one call: the points where the edges of ``simplices``
    (index rows into ``points``) cross the hyperplane ``x[col] = 0``, plus the points on it
    (``|x[col]| <= eps``), with coordinate ``col`` dropped. Translate and scale ``points``
    first (the hyperplane is at 0; ``eps`` is absolute)."""
    return _cut(np.asarray(points, dtype=float), col, np.asarray(simplices), eps)


def cross_section_method1(
    A: np.ndarray, q: np.ndarray, t_min, t_max, free: Sequence[int], rel_eps: float = 1e-12
) -> CrossSection:
    """Method I (section 3.2) for one pose: translate the AWS so that the fixed coordinates of
    ``q`` are zero (step (3)), then for each fixed coordinate in turn triangulate the hull
    boundary (Qhull), intersect every simplex edge with the hyperplane (steps (a)-(e)) and
    take the hull of the intersections in one dimension fewer (steps (4)-(6)). The final
    points are in the ``free`` coordinates (absolute values)."""
    A = np.asarray(A, dtype=float)
    q = np.asarray(q, dtype=float)
    n = A.shape[-2]
    free = list(free)
    fixed = [i for i in range(n) if i not in free]
    pts = aws_vertices(A, t_min, t_max)
    scale = _scale(pts)
    pts = pts / scale
    shift = np.zeros(n)
    shift[fixed] = q[fixed] / scale
    pts = pts - shift
    cols = list(range(n))  # original coordinate of each remaining column
    qf = q[free] / scale
    for c in fixed:
        try:
            hull = ConvexHull(pts)
        except (QhullError, ValueError):
            return CrossSection(np.empty((0, len(free))), None, -np.inf)
        j = cols.index(c)
        pts = _cut(hull.points, j, hull.simplices, rel_eps)
        cols.pop(j)
        if len(pts) == 0:
            return CrossSection(np.empty((0, len(free))), None, -np.inf)
    order = [cols.index(i) for i in free]
    pts = pts[:, order]
    if len(free) == 1:
        lo, hi = pts[:, 0].min(), pts[:, 0].max()
        radius = min(qf[0] - lo, hi - qf[0])
        return CrossSection(pts * scale, None, float(radius * scale))
    try:
        hull = ConvexHull(pts)
    except (QhullError, ValueError):
        return CrossSection(pts * scale, None, -np.inf)
    radius = float(np.min(-(hull.equations[:, :-1] @ qf + hull.equations[:, -1]))) * scale
    hull_abs = ConvexHull(pts * scale)
    return CrossSection(pts * scale, hull_abs, radius)


def margin_indices_method1(A: np.ndarray, q: np.ndarray, t_min, t_max, n_force: int = 3) -> MarginIndices:
    """FMI and MMI by method I for one pose (``A`` (n, m), ``q`` (n,)), with membership by
    the vertex test of eq (6). Slower than method II, but gives the hulls of Fig. 10."""
    A = np.asarray(A, dtype=float)
    q = np.asarray(q, dtype=float)
    n = A.shape[-2]
    singular = bool(is_singular(A))
    verts = aws_vertices(A, t_min, t_max)
    feasible = (not singular) and in_hull_vertex_test(verts, q)
    fmi = cross_section_method1(A, q, t_min, t_max, range(n_force)).radius
    mmi = cross_section_method1(A, q, t_min, t_max, range(n_force, n)).radius if n_force < n else np.nan
    hull = aws_hull(A, t_min, t_max)
    if hull is None:
        margin = 0.0 if singular else -np.inf
    else:
        normal, offset = hull_facets(hull)
        margin = float(np.min(offset - normal @ q))
    if singular:
        fmi, mmi, margin = min(fmi, 0.0), (min(mmi, 0.0) if n_force < n else mmi), min(margin, 0.0)
    return MarginIndices(
        np.float64(fmi), np.float64(mmi), np.bool_(feasible), np.float64(margin), np.bool_(singular)
    )


# --------------------------------------------------------------------------- LP check


def _lp(A, q, t_min, t_max, direction):
    A = np.asarray(A, dtype=float)
    q = np.asarray(q, dtype=float)
    n, m = A.shape
    t_min = np.broadcast_to(np.asarray(t_min, dtype=float), (m,))
    t_max = np.broadcast_to(np.asarray(t_max, dtype=float), (m,))
    tau = float(np.max(np.abs(t_max))) or 1.0  # scale tensions to ~1
    if direction is None:
        bounds = list(zip(t_min / tau, t_max / tau))
        res = linprog(np.zeros(m), A_eq=A, b_eq=q / tau, bounds=bounds, method="highs")
        return res, tau
    d = np.asarray(direction, dtype=float)
    a_eq = np.hstack([A, -d[:, None]])
    cost = np.zeros(m + 1)
    cost[-1] = -1.0
    bounds = list(zip(t_min / tau, t_max / tau)) + [(0.0, None)]
    res = linprog(cost, A_eq=a_eq, b_eq=q / tau, bounds=bounds, method="highs")
    return res, tau


def lp_feasible(A: np.ndarray, q: np.ndarray, t_min, t_max) -> tuple[bool, np.ndarray]:
    """Independent membership check (HiGHS): is there ``t_min <= t <= t_max`` with ``A t = q``?
    Returns (feasible, tensions or NaN). One pose."""
    res, tau = _lp(A, q, t_min, t_max, None)
    if res.status != 0:
        return False, np.full(np.shape(A)[-1], np.nan)
    return True, res.x * tau


def lp_max_step(A: np.ndarray, q: np.ndarray, direction: np.ndarray, t_min, t_max) -> tuple[bool, float]:
    """Largest s >= 0 such that admissible tensions supply ``q + s direction`` (HiGHS LP).

    With ``direction = [u; 0]`` (u a unit force, moments held) this is how much force the
    cables can add along u: the ray length from the state point to the boundary of the force
    cross-section, whose minimum over u is the FMI. Returns (False, NaN) when ``q`` is
    outside the AWS (the LP is infeasible). One pose; N (or N m)."""
    res, tau = _lp(A, q, t_min, t_max, direction)
    if res.status != 0:
        return False, float("nan")
    return True, float(res.x[-1] * tau)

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

from functools import lru_cache
from itertools import combinations
from math import comb
from typing import NamedTuple, Sequence

import numpy as np
from scipy.spatial import ConvexHull, QhullError

from fastcdpr.core.balance import balances, last_axis_max, within_bounds
from fastcdpr.core.ties import first_minimum
from fastcdpr.core.work_limits import MARGIN_BLOCK_ENTRIES as BLOCK_ENTRIES, check_margins_work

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
    of its singular values. An SVD only where the block inverse of :func:`_dual_basis` does
    not prove full rank."""
    A = np.asarray(A, dtype=float)
    n, m = A.shape[-2:]
    return _dual_basis(A.reshape(-1, n, m), rank_tol).singular.reshape(A.shape[:-2])


def _svd_singular(A: np.ndarray, rank_tol: float) -> np.ndarray:
    """s_min <= rank_tol s_max for a flat stack (k, n, m), each matrix scaled by its largest
    entry first (the ratio does not change; no overflow near 1e308); a matrix that is not
    finite counts as singular."""
    out = np.ones(len(A), dtype=bool)
    finite = np.flatnonzero(np.isfinite(A).all(axis=(-2, -1)))
    if finite.size:
        scale = np.abs(A[finite]).max(axis=(-2, -1), keepdims=True)
        s = np.linalg.svd(A[finite] / np.where(scale > 0, scale, 1.0), compute_uv=False)
        out[finite] = ~(s[..., -1] > rank_tol * s[..., 0])  # a zero matrix is singular too
    return out


class _DualBasis(NamedTuple):
    """What the facets of a flat stack ``A`` (k, n, m) are computed from."""

    inv: np.ndarray  # (k, n, n) B^-1, B the first n columns of A
    null: np.ndarray  # (k, m, m - n) a basis of the null space of A, [-B^-1 A_R; I]
    proven: np.ndarray  # (k,) rank n proven by the block inverse (the others: cofactors)
    singular: np.ndarray  # (k,) rank < n (by an SVD where not proven)


def _dual_basis(A: np.ndarray, rank_tol: float) -> _DualBasis:
    """:class:`_DualBasis` of a flat stack ``A`` (k, n, m) with one n x n inverse per pose.

    s_min(A) >= s_min(B) and s_max(A) <= ||A||_F, so kappa = ||A||_F ||B^-1||_F < 1 / rank_tol
    proves s_min / s_max > rank_tol; only the poses with a larger kappa take an SVD. For
    m = n this is the square inverse."""
    k, n, m = A.shape
    B = A[:, :, :n]
    try:
        inv = np.linalg.inv(B)
    except np.linalg.LinAlgError:  # an exactly singular block somewhere in the stack
        inv = np.full_like(B, np.nan)
        regular = ~_svd_singular(B, rank_tol)
        inv[regular] = np.linalg.inv(B[regular])
    with np.errstate(invalid="ignore", over="ignore"):
        kappa = np.sqrt(np.einsum("kij,kij->k", A, A) * np.einsum("kij,kij->k", inv, inv))
    proven = kappa < 1.0 / rank_tol  # False where A is not finite (NaN kappa): singular by _svd_singular
    singular = np.zeros(k, dtype=bool)
    if not proven.all():
        singular[~proven] = _svd_singular(A[~proven], rank_tol)
    null = np.zeros((k, m, m - n))
    null[:, :n] = -np.matmul(inv, A[:, :, n:])
    null[:, n:] = np.eye(m - n)
    return _DualBasis(inv, null, proven, singular)


@lru_cache(maxsize=None)
def _subsets(m: int, n: int) -> tuple[np.ndarray, np.ndarray]:
    """The cable subsets of size n-1 in ``itertools.combinations`` order (C, n-1) and their
    complements (C, m-n+1), each sorted."""
    subsets = np.array(list(combinations(range(m), n - 1)), dtype=int).reshape(-1, n - 1)
    complements = np.array([[j for j in range(m) if j not in s] for s in subsets], dtype=int)
    subsets.flags.writeable = complements.flags.writeable = False  # cached: shared by every call
    return subsets, complements


class _DualNormals(NamedTuple):
    """Unnormalised facet normals ``c`` (k, C, n) of the cable subsets, ``p`` (k, C, m-n+1)
    the products c . a_j with the complement cables, ``valid`` (k, C) rank n-1 subsets."""

    c: np.ndarray
    p: np.ndarray
    valid: np.ndarray


def _dual_normals(basis: _DualBasis, complements: np.ndarray, rank_tol: float) -> _DualNormals:
    """Facet normals of the AWS from the null space of A (no cofactors), batched.

    For the subset S with complement T the row vector p = c^T A is zero on S and, lying in
    the row space of A, orthogonal to the null space: p_T is the generalised cross product
    of the rows T of the null basis (p_T = 1 for m = n), and c = B^-T p_B (its block
    entries). Rank n-1 test of S: |p_T| > rank_tol prod_l |N_T e_l| (Hadamard's bound;
    always true for m = n)."""
    k, m, r = basis.null.shape
    C, n = len(complements), basis.inv.shape[1]
    if r == 0:
        p = np.ones((k, C, 1))
    elif r == 1:
        N = basis.null[:, complements]  # (k, C, 2, 1)
        p = np.stack([N[..., 1, 0], -N[..., 0, 0]], axis=-1)
    elif r == 2:  # the cross product of rows (a, b, c) of N is (E_bc, E_ca, E_ab), E_ij = N_i0 N_j1 - N_j0 N_i1
        outer = basis.null[:, :, 0, None] * basis.null[:, None, :, 1]  # (k, m, m): N_i0 N_j1
        minors = (outer - outer.transpose(0, 2, 1)).reshape(k, m * m)  # all m^2 minors: cheaper than a 4-D gather
        p = minors[:, _pair_minors(m, n)].transpose(0, 2, 1)  # (k, C, 3), a view of slot-first (k, 3, C)
    else:
        p = _null_cross_products(basis.null[:, :n], n, r)
    member = np.zeros((C, m))  # T's indicator: the column norms over T as one product, not a gather
    member[np.arange(C)[:, None], complements] = 1.0
    sums = (np.swapaxes(basis.null * basis.null, 1, 2).reshape(k * r, m) @ member.T).reshape(k, r, C)  # one gemm
    ref2 = last_axis_max(np.moveaxis(sums, 1, -1), np.multiply) if r else np.ones((k, C))  # their product, (k, C)
    valid = _square_sum(p) > rank_tol**2 * ref2
    face, slot = np.nonzero(complements < n)  # p on the block columns
    p_block = np.zeros((k, C, n))
    p_block[:, face, complements[face, slot]] = p[:, face, slot]
    return _DualNormals(np.matmul(p_block, basis.inv), p, valid)


def _square_sum(v: np.ndarray) -> np.ndarray:
    """sum_i v_i^2 over the last axis of a few entries (k, C, d), one (k, C) slice at a time
    (for the facet arrays: faster than einsum over their strided slices; its round-off)."""
    if v.shape[-1] == 0:
        return np.zeros(v.shape[:-1])
    total = v[..., 0] * v[..., 0]
    for i in range(1, v.shape[-1]):
        total += v[..., i] * v[..., i]
    return total


@lru_cache(maxsize=None)
def _pair_minors(m: int, n: int) -> np.ndarray:
    """For r = m - n = 2: where the entries (E_bc, E_ca, E_ab) of each complement (a, b, c)
    of :func:`_subsets` sit in the flattened m x m minors E of :func:`_dual_normals`, slot
    first (3, C)."""
    a, b, c = _subsets(m, n)[1].T
    index = np.stack([b * m + c, c * m + a, a * m + b])
    index.flags.writeable = False
    return index


@lru_cache(maxsize=None)
def _minor_plan(n: int, r: int):
    """Index tables for :func:`_null_cross_products`: per size s = 1 ... min(n, r) the s x s
    minors of an (n, r) matrix Y as a Laplace expansion along their first column,
    (rows (M_s, s), first column (M_s,), sub-minor indices into size s-1 (M_s, s), signs
    (M_s, s)); and for every complement T (r+1 of the m = n + r cables, in
    :func:`_subsets` order) and i, where its minor det(N_{T \\ t_i}) of N = [Y; I] sits in
    the concatenated minors and its sign, including the (-1)^i of the cross product."""
    levels, local, index = [], {((), ()): 0}, {((), ()): 0}  # position in its size / in all sizes
    for size in range(1, min(n, r) + 1):
        keys = [(rows, cols) for rows in combinations(range(n), size) for cols in combinations(range(r), size)]
        rows = np.array([k[0] for k in keys], dtype=int).reshape(-1, size)
        col0 = np.array([k[1][0] for k in keys], dtype=int)
        sub = np.array([[local[(k[0][:l] + k[0][l + 1:], k[1][1:])] for l in range(size)] for k in keys], dtype=int)
        levels.append((rows, col0, sub, np.tile((-1.0) ** np.arange(size), (len(keys), 1))))
        local = {key: j for j, key in enumerate(keys)}
        index.update({key: len(index) + j for j, key in enumerate(keys)})
    m = n + r
    gather, signs = [], []
    for S in combinations(range(m), n - 1):
        T = tuple(j for j in range(m) if j not in S)
        g, sg = [], []
        for i in range(r + 1):
            U = T[:i] + T[i + 1:]
            top = tuple(u for u in U if u < n)
            bottom = [u - n for u in U if u >= n]
            cols = tuple(col for col in range(r) if col not in bottom)
            # det(N_U) = sign(cols + bottom) det(Y[top, cols]): the inversions are the columns in
            # cols after each of bottom
            parity = sum(r - 1 - j - (len(bottom) - 1 - a) for a, j in enumerate(bottom))
            g.append(index[(top, cols)])
            sg.append((-1.0) ** (parity + i))
        gather.append(g)
        signs.append(sg)
    return levels, np.array(gather, dtype=int), np.array(signs)


def _null_cross_products(Y: np.ndarray, n: int, r: int) -> np.ndarray:
    """p_T (k, C, r+1) of :func:`_dual_normals` for r >= 3: the generalised cross products
    of the rows T of the null basis N = [Y; I] (Y (k, n, r)), from all the minors of Y at
    once (C(m, n) of them instead of (r+1) C(m, n-1) determinants; Jacobi: every r x r minor
    of [Y; I] is a minor of Y), each size by a Laplace expansion of the one below."""
    levels, gather, sign = _minor_plan(n, r)
    values = [np.ones((len(Y), 1))]
    for rows, col0, sub, sgn in levels:
        entries = Y[:, rows, col0[:, None]]  # (k, M_s, s)
        values.append(np.einsum("kms,kms->km", entries * sgn, values[-1][:, sub]))
    return np.concatenate(values, axis=1)[:, gather] * sign


def _normals_general(A: np.ndarray, subsets: np.ndarray, rank_tol: float) -> tuple[np.ndarray, np.ndarray]:
    """Unit normals (..., C, n) to the columns of each cable subset by the generalised cross
    product (cofactors), and validity (rank n-1: |c| / prod |a_j| > rank_tol): the path for
    the poses whose rank :func:`_dual_basis` does not prove."""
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


def _flat(A, t_min, t_max, q=None):
    """Broadcast and flatten: A (k, n, m), t_min / t_max (k, m), q (k, n) or None; the batch shape."""
    A = np.asarray(A, dtype=float)
    n, m = A.shape[-2:]
    if n < 2 or m < n:
        raise ValueError(f"need m >= n >= 2 (got n={n}, m={m})")
    batch = A.shape[:-2] if q is None else np.broadcast_shapes(A.shape[:-2], np.shape(q)[:-1])
    flat = lambda a, tail: np.broadcast_to(np.asarray(a, dtype=float), batch + tail).reshape((-1,) + tail)  # noqa: E731
    qf = None if q is None else flat(q, (n,))
    return flat(A, (n, m)), flat(t_min, (m,)), flat(t_max, (m,)), qf, batch


def hyperplane_shifting(A: np.ndarray, t_min, t_max, rank_tol: float = RANK_TOL, general: bool = False,
                        limits: dict | None = None) -> Facets:
    """Facets of the AWS by hyperplane shifting (section 3.1, eqs (4)-(5)), batched.

    For each of the C(m, n-1) cable subsets (``itertools.combinations`` order) the unit
    normal c to their columns gives the pair c.x <= b+ and -c.x <= -b-, with b+/- the
    largest / smallest c.A t over the tension box. Facets ``[0, C)`` are the "+" sides,
    ``[C, 2C)`` the "-" sides. The normals come from the null space of A
    (:func:`_dual_normals`; for m = n the rows of A^-1, so the facets are
    t_min <= A^-1 x <= t_max); poses of unproven rank, or all with ``general=True``, take
    cofactors. ``A`` (..., n, m), ``t_min``/``t_max`` scalars or (..., m), N. Refused
    (:class:`fastcdpr.workflow.work_estimate.WorkLimitError`) before anything is allocated when the
    facets pass the work-size ``limits`` (default the shipped config's).
    """
    A, t_min, t_max, _, batch = _flat(A, t_min, t_max)
    n, m = A.shape[-2:]
    check_margins_work(m, n, len(A), limits)
    subsets, complements = _subsets(m, n)
    basis = _dual_basis(A, rank_tol)
    with np.errstate(invalid="ignore", divide="ignore", over="ignore"):
        dual = _dual_normals(basis, complements, rank_tol)
        norm = np.sqrt(np.einsum("kcn,kcn->kc", dual.c, dual.c))
        c = dual.c / norm[..., None]
        upper, lower = _box_extremes(dual.p / norm[..., None], t_min[:, complements], t_max[:, complements])
    valid = dual.valid.copy()
    other = ~basis.proven | general
    if other.any():
        with np.errstate(invalid="ignore"):  # a structure matrix that is not finite: invalid facets
            cs, vs = _normals_general(A[other], subsets, rank_tol)
            ps = np.where(_members(subsets, m), 0.0, np.einsum("...cn,...nm->...cm", cs, A[other]))
        c[other], valid[other] = cs, vs
        upper[other], lower[other] = _box_extremes(ps, t_min[other][:, None], t_max[other][:, None])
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
        basis.singular.reshape(batch),
    )


def _members(subsets: np.ndarray, m: int) -> np.ndarray:
    member = np.zeros((len(subsets), m), dtype=bool)
    member[np.arange(len(subsets))[:, None], subsets] = True
    return member


def _box_extremes(proj: np.ndarray, t_min: np.ndarray, t_max: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """max and min of sum_j proj_j t_j over the tension box (bounds broadcast to ``proj``),
    summed over the last axis."""
    with np.errstate(invalid="ignore"):  # 0 x inf: the cable does not move the facet (fmax/fmin drop the NaN)
        lo, hi = proj * t_min, proj * t_max
    return np.fmax(lo, hi).sum(axis=-1), np.fmin(lo, hi).sum(axis=-1)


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
    k = first_minimum(dist)  # tied facets (the D3-symmetric ones): the first, whatever the round-off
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


def margin_indices(A: np.ndarray, q: np.ndarray, t_min, t_max, n_force: int = 3, rank_tol: float = RANK_TOL,
                   limits: dict | None = None) -> MarginIndices:
    """FMI and MMI by method II for batched poses (section 3.3): force section at the state
    moment, moment section at the state force. ``A`` (..., n, m), ``q`` (..., n), the first
    ``n_force`` coordinates are forces; any m >= n.

    The facets of :func:`hyperplane_shifting` without building them: for the cable subset S
    with normal c (:func:`_dual_normals`, c . a_j = p_j on the complement T) the slack of its
    facet pair at q is s = min(b+ - c.q, c.q - b-), c.q = p_T . t0_T with t0 any tensions
    with A t0 = q (t0 = B^-1 q, 0), and its distance within a section (eq (7)) is
    s / |c restricted to the free coordinates|. One n x n inverse per pose and O(C (m - n + 1))
    products; poses of unproven rank take the facets of :func:`hyperplane_shifting`, so every
    result equals :func:`indices_from_facets` to round-off. Refused as
    :func:`hyperplane_shifting` is when the facets pass the work-size ``limits``."""
    return _margin_indices(A, q, t_min, t_max, n_force, rank_tol, limits)[0]


def square_margin_indices(A: np.ndarray, q: np.ndarray, t_min, t_max,
                          n_force: int = 3) -> tuple[MarginIndices, np.ndarray]:
    """:func:`margin_indices` of square ``A`` (..., n, n) and the unique tensions A^-1 q
    (..., n) from the same inverse (N; NaN where singular): equal to a solve to round-off."""
    if A.shape[-1] != A.shape[-2]:
        raise ValueError(f"square_margin_indices needs square structure matrices, got {A.shape[-2:]}")
    ind, t = _margin_indices(A, q, t_min, t_max, n_force, RANK_TOL, None)
    return ind, np.where(ind.singular[..., None], np.nan, t)


def _margin_indices(A, q, t_min, t_max, n_force, rank_tol, limits) -> tuple[MarginIndices, np.ndarray | None]:
    """:func:`margin_indices` and, for square ``A``, B^-1 q (None otherwise)."""
    A, t_min, t_max, q, batch = _flat(A, t_min, t_max, q)
    n, m = A.shape[-2:]
    check_margins_work(m, n, len(A), limits)
    block = min(BLOCK, max(1, CACHE_ENTRIES // (comb(m, n - 1) * (m - n + 1))))
    parts = [_margin_block(A[i : i + block], q[i : i + block], t_min[i : i + block], t_max[i : i + block], n_force,
                           rank_tol, limits) for i in range(0, max(len(A), 1), block)]  # fmt: skip
    ind = MarginIndices(*(np.concatenate([p[0][k] for p in parts]).reshape(batch) for k in range(len(parts[0][0]))))
    return ind, (np.concatenate([p[1] for p in parts]).reshape(batch + (n,)) if m == n else None)


BLOCK = 2048  # poses per block of margin_indices at most, and at most CACHE_ENTRIES (poses, subsets,
CACHE_ENTRIES = BLOCK_ENTRIES // 4  # m - n + 1) entries: 512 poses of an 8-cable robot, whose (poses, subsets)
# arrays then stay in L2 (8.4 us a pose at 512, 10.5 us at 2048 before the layout work, 2-core machine);
# the memory estimate's block of BLOCK_ENTRIES holds them


def _margin_block(A, q, t_min, t_max, n_force, rank_tol, limits) -> tuple[MarginIndices, np.ndarray | None]:
    """:func:`_margin_indices` of a flat block of poses (``limits`` for its cofactor facets)."""
    n, m = A.shape[-2:]
    subsets, complements = _subsets(m, n)
    basis = _dual_basis(A, rank_tol)
    with np.errstate(invalid="ignore", divide="ignore", over="ignore"):
        if m == n:  # p_T = 1, c = g_j: the facets t_min_j <= g_j . x <= t_max_j, in cable order (only minima
            inv = basis.inv  # of them are taken, which no order changes)
            t = np.einsum("kij,kj->ki", inv, q)  # B^-1 q, the unique tensions
            to_upper, to_lower = t_max - t, t - t_min
            norm_f = np.einsum("kij,kij->ki", inv[..., :n_force], inv[..., :n_force])  # |c_F|^2
            norm_m = np.einsum("kij,kij->ki", inv[..., n_force:], inv[..., n_force:])  # |c_M|^2
            slack = np.minimum(to_upper, to_lower)  # (k, C)
        else:
            c, p, valid = _dual_normals(basis, complements, rank_tol)
            t0 = np.zeros((len(A), m))
            t0[:, :n] = np.einsum("kij,kj->ki", basis.inv, q)  # A t0 = q
            # b+ - c.q = sum_t max(p_t above_t, -p_t below_t), c.q - b- = sum_t max(p_t below_t, -p_t above_t):
            # no cancellation against the bounds themselves, so a huge or infinite t_max is no bound
            to_upper, to_lower = _rooms(p, complements, t_max - t0, t0 - t_min)
            norm_f, norm_m = _square_sum(c[..., :n_force]), _square_sum(c[..., n_force:])
            slack = np.where(valid, np.minimum(to_upper, to_lower), np.inf)  # (k, C)
        norm = norm_f + norm_m
        margin = _row_min(slack / np.sqrt(norm))
        tiny = PARALLEL_TOL**2 * norm

        def radius(norm_free: np.ndarray) -> np.ndarray:
            parallel = norm_free <= tiny
            dist = slack / np.sqrt(norm_free)
            if parallel.any():
                dist = np.where(parallel, np.where(slack >= 0.0, np.inf, -np.inf), dist)
            return _row_min(dist)

        fmi = radius(norm_f)
        mmi = radius(norm_m) if n_force < n else np.full(len(A), np.nan)
    other = ~basis.proven
    if other.any():  # rank not proven: the cofactor facets
        facets = hyperplane_shifting(A[other], t_min[other], t_max[other], rank_tol, general=True, limits=limits)
        ref = indices_from_facets(facets, q[other], n, n_force)
        fmi[other], mmi[other], margin[other] = ref.fmi, ref.mmi, ref.margin
    broken = ~np.isfinite(q).all(axis=-1)
    broken[other] |= ~np.isfinite(A[other]).all(axis=(-2, -1))  # a proven A is finite
    if broken.any():  # no wrench set to measure (e.g. a zero-length cable's NaN direction)
        fmi[broken], mmi[broken], margin[broken] = np.nan, np.nan, np.nan
    feasible = (margin >= 0.0) & ~basis.singular
    return MarginIndices(fmi, mmi, feasible, margin, basis.singular | broken), (t if m == n else None)


def _row_min(a: np.ndarray) -> np.ndarray:
    """``a.min(axis=-1)`` of (k, C) facet values; for few facets (the six of six cables) as a
    chain of elementwise minima (:func:`fastcdpr.core.balance.last_axis_max`), the same numbers faster."""
    return last_axis_max(a, np.minimum) if a.shape[-1] <= 8 else a.min(axis=-1)


def _rooms(p: np.ndarray, complements: np.ndarray, above: np.ndarray, below: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """The facet pairs' slacks b+ - c.q and c.q - b- (k, C) of :func:`_margin_block`: sums over
    the complement cables t of max(p_t above_t, -p_t below_t) and max(p_t below_t, -p_t above_t),
    ``above`` / ``below`` (k, m) the room of t0 to each bound. Fewer than 8 cables in T: one
    (k, C) slice of p at a time, summed in numpy's order for such short rows ((x0 + x1) + x2 ...,
    the same numbers) without the (k, C, m - n + 1) temporaries."""
    if p.shape[-1] >= 8:  # numpy's pairwise order
        pa, pb = p * above[:, complements], p * below[:, complements]
        return np.fmax(pa, -pb).sum(axis=-1), np.fmax(pb, -pa).sum(axis=-1)
    to_upper = to_lower = None
    for slot, cable in enumerate(complements.T):
        pt = p[..., slot]
        pa, pb = pt * above[:, cable], pt * below[:, cable]
        up, down = np.fmax(pa, -pb), np.fmax(pb, -pa)
        if to_upper is None:
            to_upper, to_lower = up, down
        else:
            to_upper += up
            to_lower += down
    return to_upper, to_lower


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
    values; for d >= 2 the section's vertices sorted by coordinates), their hull (None if
    the section has no interior, or d == 1), and the radius of the ball centred at the
    state point (negative outside; -inf if empty)."""

    points: np.ndarray
    hull: ConvexHull | None
    radius: float


def _cut(points: np.ndarray, col: int, simplices: np.ndarray, eps: float) -> np.ndarray:
    """Points where the edges of the simplices cross the hyperplane ``x[col] = 0`` (steps (b)-(d)
    of section 3.2), with that coordinate dropped."""
    d = simplices.shape[1]
    pairs = np.array(list(combinations(range(d), 2)))
    ends = simplices[:, pairs].astype(np.int64)  # (simplices, pairs, 2): every edge, each once per simplex
    lo, hi = np.minimum(ends[..., 0], ends[..., 1]).ravel(), np.maximum(ends[..., 0], ends[..., 1]).ravel()
    v = points[:, col]
    on = np.abs(v) <= eps
    cross = (v[lo] * v[hi] < 0) & ~on[lo] & ~on[hi]
    key = np.unique(lo[cross] * len(points) + hi[cross])  # the crossing edges once, in lexicographic order
    i, j = key // len(points), key % len(points)
    lam = (v[i] / (v[i] - v[j]))[:, None]
    inter = points[i] + lam * (points[j] - points[i])
    out = np.vstack([inter, points[on]])
    return np.delete(out, col, axis=1)


def simplex_cut(points: np.ndarray, col: int, simplices: np.ndarray, eps: float = 1e-12) -> np.ndarray:
    """Steps (b)-(d) of section 3.2 in one call: the points where the edges of ``simplices``
    (index rows into ``points``) cross the hyperplane ``x[col] = 0``, plus the points on it
    (``|x[col]| <= eps``), with coordinate ``col`` dropped. Translate and scale ``points``
    first (the hyperplane is at 0; ``eps`` is absolute)."""
    return _cut(np.asarray(points, dtype=float), col, np.asarray(simplices), eps)


def _hull_of_cuts(points: np.ndarray) -> ConvexHull:
    """Qhull's hull of cut points; where its post-processing check fails (QH6297: cuts of
    coplanar facets' diagonals lie within round-off of one another, and their last bits
    decide, as with numpy's AVX-512 kernels off), again with joggled input ('QJ'): a
    simplicial hull whose ``points`` are still the cut points themselves."""
    try:
        return ConvexHull(points)
    except QhullError:
        return ConvexHull(points, qhull_options="QJ")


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
            hull = _hull_of_cuts(pts)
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
    # Only the section's vertices, in a canonical order: the cuts of the diagonals Qhull draws
    # across coplanar facets also give points inside faces, and which diagonal it draws turns
    # on round-off (the order of the cuts too); the vertex set is the polytope's own.
    vertices = pts[hull.vertices]
    vertices = vertices[np.lexsort(np.round(vertices, 9).T[::-1])] * scale
    return CrossSection(vertices, ConvexHull(vertices), radius)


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


def lp_scale(A: np.ndarray, q: np.ndarray, t_min) -> float:
    """The tension scale of one pose that its LPs are solved in, N: the larger of the tension
    that carries the load, |q|_inf / max |A_ij|, and the largest finite |t_min| (1 if both
    are 0). Not the largest bound: a huge t_max then is no bound, and HiGHS's absolute
    tolerances (1e-10 here) are relative to the pose's own forces."""
    A, q = np.asarray(A, dtype=float), np.asarray(q, dtype=float)
    with np.errstate(invalid="ignore", divide="ignore"):
        load = np.max(np.abs(q), initial=0.0) / np.max(np.abs(A), initial=0.0)
    lower = np.max(np.abs(np.asarray(t_min, dtype=float)), initial=0.0, where=np.isfinite(t_min))
    scale = max(load if np.isfinite(load) else 0.0, float(lower))
    return scale if scale > 0 else 1.0


LP_OPTIONS = {"primal_feasibility_tolerance": 1e-10, "dual_feasibility_tolerance": 1e-10}


def lp_solve(A, q, t_min, t_max, cost, direction=None):
    """HiGHS on min cost . t s.t. A t = q (+ s direction, s >= 0 the last variable when a
    direction is given), t_min <= t <= t_max, in the units of :func:`lp_scale`; the result's
    ``x`` is in N (``status`` 0 solved, 2 infeasible, 3 unbounded). One pose."""
    from scipy.optimize import linprog  # here: scipy.optimize costs a second of import

    A = np.asarray(A, dtype=float)
    q = np.asarray(q, dtype=float)
    m = A.shape[-1]
    t_min = np.broadcast_to(np.asarray(t_min, dtype=float), (m,))
    t_max = np.broadcast_to(np.asarray(t_max, dtype=float), (m,))
    if not (np.isfinite(A).all() and np.isfinite(q).all()):
        from scipy.optimize import OptimizeResult

        return OptimizeResult(status=2, x=None, message="structure matrix or load not finite")
    tau = lp_scale(A, q, t_min)
    bounds = list(zip(t_min / tau, t_max / tau))
    if direction is not None:
        A = np.hstack([A, -np.asarray(direction, dtype=float)[:, None]])
        bounds.append((0.0, None))
    res = linprog(cost, A_eq=A, b_eq=q / tau, bounds=bounds, method="highs", options=LP_OPTIONS)
    if res.x is not None:
        res.x = res.x * tau
    return res


def lp_feasible(A: np.ndarray, q: np.ndarray, t_min, t_max) -> tuple[bool, np.ndarray]:
    """Independent membership check (HiGHS): is there ``t_min <= t <= t_max`` with ``A t = q``?
    Returns (feasible, tensions or NaN). The solution is checked as the solvers' are
    (:func:`fastcdpr.core.balance.balances`, :func:`fastcdpr.core.balance.within_bounds`). One pose."""
    m = np.shape(A)[-1]
    res = lp_solve(A, q, t_min, t_max, np.zeros(m))
    if res.status != 0:
        return False, np.full(m, np.nan)
    t = res.x
    ok = bool(balances(np.asarray(A, float), t, np.asarray(q, float)) & within_bounds(t, t_min, t_max))
    return ok, (t if ok else np.full(m, np.nan))


def lp_max_step(A: np.ndarray, q: np.ndarray, direction: np.ndarray, t_min, t_max) -> tuple[bool, float]:
    """Largest s >= 0 such that admissible tensions supply ``q + s direction`` (HiGHS LP).

    With ``direction = [u; 0]`` (u a unit force, moments held) this is how much force the
    cables can add along u: the ray length from the state point to the boundary of the force
    cross-section, whose minimum over u is the FMI. Returns (False, NaN) when ``q`` is
    outside the AWS (the LP is infeasible), (True, inf) when no bound limits s. One pose;
    N (or N m)."""
    m = np.shape(A)[-1]
    cost = np.zeros(m + 1)
    cost[-1] = -1.0
    res = lp_solve(A, q, t_min, t_max, cost, direction)
    if res.status == 3:
        return True, float("inf")
    if res.status != 0:
        return False, float("nan")
    return True, float(res.x[-1])

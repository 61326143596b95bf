"""Available wrench set: hull vs hyperplane shifting, method I vs II, LP checks, hand values."""

from itertools import combinations

import numpy as np
import pytest

from fastcdpr.core import wrench_sets as ws
from fastcdpr.core.cables.straight import planar_structure_matrix

T_MIN, T_MAX = 1.0, 40.0


def random_robot(n, m, seed):
    """A random structure matrix and a state point well inside its AWS."""
    rng = np.random.default_rng(seed)
    A = rng.normal(size=(n, m))
    t = rng.uniform(0.3 * T_MAX, 0.7 * T_MAX, m)
    return A, A @ t


def match_facets(n1, o1, n2, o2, scale):
    """Every facet (n1, o1) appears in (n2, o2)."""
    for a, b in zip(n1, o1):
        err = np.linalg.norm(n2 - a, axis=1) + np.abs(o2 - b) / scale
        assert err.min() < 1e-7


# --------------------------------------------------------------------------- hand-checkable planar robot

# Planar 3-DOF CSPR (Fig. 5 style). Anchors A = (-1, 0), (1, 0), (1, 0) on the end effector,
# cable directions (-3/5, 4/5), (0, 1), (4/5, 3/5): outlets B = A + 5 e, A + 4 e, A + 5 e.
PLANAR_OUT = np.array([[-4.0, 4.0], [1.0, 4.0], [5.0, 3.0]])
PLANAR_ANC = np.array([[-1.0, 0.0], [1.0, 0.0], [1.0, 0.0]])
W = 32.0  # weight, N: the state point is (F_x, F_z, M_y) = (0, 32, 0)


def test_planar_hand_values():
    A = planar_structure_matrix(PLANAR_OUT, PLANAR_ANC, np.zeros(2), 0.0)
    # columns [e_x, e_z, z e_x - x e_z]
    np.testing.assert_allclose(A, [[-0.6, 0, 0.8], [0.8, 1, 0.6], [0.8, -1, -0.6]], atol=1e-15)
    q = np.array([0.0, W, 0.0])
    # by hand: F_x -> t3 = 3/4 t1; M_y -> t2 = 7/20 t1; F_z -> 8/5 t1 = 32: t = (20, 7, 15)
    np.testing.assert_allclose(np.linalg.solve(A, q), [20, 7, 15])
    # A^-1 rows by cofactors: (0, 5/8, 5/8), (-3/4, 7/32, -25/32), (5/4, 15/32, 15/32).
    # FMI = min_k slack_k / |row_k restricted to (F_x, F_z)|: cable 2, 6 / (25/32) = 7.68;
    # MMI: cable 2 again, 6 / (25/32) = 7.68 (cables 1, 3: 19/(5/8), 14/(15/32) = 29.87).
    both = (ws.margin_indices(A, q, T_MIN, T_MAX, n_force=2), ws.margin_indices_method1(A, q, T_MIN, T_MAX, n_force=2))
    for r in both:
        assert r.feasible and not r.singular
        assert r.fmi == pytest.approx(7.68, rel=1e-9)
        assert r.mmi == pytest.approx(7.68, rel=1e-9)
    facets = ws.hyperplane_shifting(A, T_MIN, T_MAX)
    assert facets.normal.shape == (6, 3)  # 2 C(3, 2) planes: a parallelepiped
    assert len(ws.aws_hull(A, T_MIN, T_MAX).vertices) == 8
    u = ws.weakest_direction(facets, q, [0, 1])
    # binding facet: cable 2 at its lower bound, -row_2 . x <= -t_min; in the force plane its
    # normal is (0.75, -0.21875) / 0.78125 = (0.96, -0.28): pushing that way slackens cable 2
    np.testing.assert_allclose(u, [0.96, -0.28], atol=1e-12)
    ok, s = ws.lp_max_step(A, q, np.r_[u, 0.0], T_MIN, T_MAX)
    assert ok and s == pytest.approx(7.68, rel=1e-7)


def test_planar_point_mass_hexagon():
    # 2-DOF point mass at the origin, outlets at (-3, 4), (0, 5), (3, 4): e = (-.6, .8), (0, 1), (.6, .8)
    out = np.array([[-3.0, 4.0], [0.0, 5.0], [3.0, 4.0]])
    A = planar_structure_matrix(out, np.zeros((3, 2)), np.zeros(2), 0.0, dof=2)
    q = np.array([0.0, W])
    facets = ws.hyperplane_shifting(A, T_MIN, T_MAX)
    assert facets.normal.shape == (6, 2)  # 2 C(3, 1): a hexagon (redundant, m = 3 > n = 2)
    assert len(ws.aws_hull(A, T_MIN, T_MAX).vertices) == 6
    # by hand: normal (1, 0): |F_x| <= 0.6 * 40 - 0.6 * 1 = 23.4; normal (0.8, 0.6):
    # 0.6 t2 + 0.96 t3 in [1.56, 62.4], at q: 19.2 -> distance 17.64 (same for (-0.8, 0.6)).
    r = ws.margin_indices(A, q, T_MIN, T_MAX, n_force=2)
    assert r.fmi == pytest.approx(17.64, rel=1e-12) and np.isnan(r.mmi) and r.feasible
    assert ws.margin_indices_method1(A, q, T_MIN, T_MAX, n_force=2).fmi == pytest.approx(17.64, rel=1e-9)


# --------------------------------------------------------------------------- hull vs hyperplane shifting


@pytest.mark.parametrize("n,m", [(6, 6), (4, 6), (3, 5), (2, 4)])
def test_hull_and_hyperplane_shifting_same_polytope(n, m):
    A, _ = random_robot(n, m, seed=n * 10 + m)
    verts = ws.aws_vertices(A, T_MIN, T_MAX)
    facets = ws.hyperplane_shifting(A, T_MIN, T_MAX)
    k = 2 * len(list(combinations(range(m), n - 1)))
    assert facets.normal.shape == (k, n) and facets.valid.all()
    slack = facets.offset[None] - verts @ facets.normal.T
    scale = np.abs(verts).max()
    assert slack.min() > -1e-9 * scale  # every vertex satisfies every facet
    tight = (np.abs(slack) < 1e-9 * scale).sum(axis=0)
    assert (tight == 2 ** (n - 1)).all()  # each facet: the zonotope of n-1 generators
    hull = ws.aws_hull(A, T_MIN, T_MAX)
    hn, ho = ws.hull_facets(hull)
    assert len(hn) == k  # generic zonotope: all 2 C(m, n-1) planes are facets
    match_facets(hn, ho, facets.normal, facets.offset, scale)
    match_facets(facets.normal, facets.offset, hn, ho, scale)
    if m == n:
        assert k == 2 * n and len(hull.vertices) == 2**m  # 6x6: 12 facets, 64 vertices


def test_square_fast_path_equals_general_path():
    A, q = random_robot(6, 6, seed=3)
    A = np.stack([A, A * 1.3, A[::-1]])
    fast = ws.hyperplane_shifting(A, T_MIN, T_MAX)
    gen = ws.hyperplane_shifting(A, T_MIN, T_MAX, general=True)
    for i in range(3):  # same facets up to the sign convention of the normals
        match_facets(fast.normal[i], fast.offset[i], gen.normal[i], gen.offset[i], 1e3)
    np.testing.assert_allclose(
        ws.margin_indices(A, q, T_MIN, T_MAX).fmi,
        ws.indices_from_facets(gen, q, 6, 3).fmi,
        rtol=1e-10,
    )


# --------------------------------------------------------------------------- method I vs method II vs LP


@pytest.mark.parametrize("n,m,nf,seed", [(6, 6, 3, 0), (6, 6, 3, 1), (6, 7, 3, 2), (3, 4, 2, 3), (3, 3, 2, 4)])
def test_method1_equals_method2(n, m, nf, seed):
    A, q = random_robot(n, m, seed)
    r2 = ws.margin_indices(A, q, T_MIN, T_MAX, n_force=nf)
    r1 = ws.margin_indices_method1(A, q, T_MIN, T_MAX, n_force=nf)
    assert r1.feasible and r2.feasible
    assert r1.fmi == pytest.approx(float(r2.fmi), rel=1e-7)
    assert r1.mmi == pytest.approx(float(r2.mmi), rel=1e-7)
    assert r1.margin == pytest.approx(float(r2.margin), rel=1e-7)


def test_lp_directional_margin_vs_fmi():
    A, q = random_robot(6, 6, seed=5)
    facets = ws.hyperplane_shifting(A, T_MIN, T_MAX)
    for free in ([0, 1, 2], [3, 4, 5]):
        radius = float(ws.section_radius(facets, q, free))
        u = ws.weakest_direction(facets, q, free)
        d = np.zeros(6)
        d[free] = u
        ok, s = ws.lp_max_step(A, q, d, T_MIN, T_MAX)
        assert ok and s == pytest.approx(radius, rel=1e-6)
        rng = np.random.default_rng(1)
        steps = []
        for v in rng.normal(size=(40, 3)):
            d = np.zeros(6)
            d[free] = v / np.linalg.norm(v)
            ok, s = ws.lp_max_step(A, q, d, T_MIN, T_MAX)
            assert ok
            steps.append(s)
        assert min(steps) >= radius * (1 - 1e-7)  # the ball fits: no ray is shorter


def test_membership_matches_lp():
    A, _ = random_robot(6, 6, seed=7)
    rng = np.random.default_rng(2)
    facets = ws.hyperplane_shifting(A, T_MIN, T_MAX)
    n_in = n_out = 0
    for t_true in rng.uniform(-5.0, 46.0, size=(60, 6)):
        q = A @ t_true  # square A: q is in the AWS iff these (unique) tensions are in bounds
        truth = bool(np.all((t_true >= T_MIN) & (t_true <= T_MAX)))
        mem = ws.membership(facets, q)
        if abs(float(mem.margin)) < 1e-6:
            continue
        ok, t = ws.lp_feasible(A, q, T_MIN, T_MAX)
        assert bool(mem.feasible) == ok == truth
        assert ws.in_hull_vertex_test(ws.aws_vertices(A, T_MIN, T_MAX), q) == ok
        if ok:
            np.testing.assert_allclose(A @ t, q, atol=1e-6)
        n_in += ok
        n_out += not ok
    assert n_in > 5 and n_out > 5


def test_outside_state_point_is_flagged_not_crashing():
    A, q = random_robot(6, 6, seed=8)
    facets = ws.hyperplane_shifting(A, T_MIN, T_MAX)
    far = q + 1e3 * facets.normal[np.argmin(ws.facet_slack(facets, q))]
    r = ws.margin_indices(A, far, T_MIN, T_MAX)
    assert not r.feasible and r.margin < 0 and r.fmi < 0 and r.mmi < 0
    r1 = ws.margin_indices_method1(A, far, T_MIN, T_MAX)
    assert not r1.feasible and r1.fmi < 0 and r1.margin < 0
    assert ws.lp_max_step(A, far, np.r_[1.0, 0, 0, 0, 0, 0], T_MIN, T_MAX)[0] is False
    assert ws.lp_feasible(A, far, T_MIN, T_MAX)[0] is False


def test_singular_structure_matrix_is_flagged():
    A, q = random_robot(6, 6, seed=9)
    A[:, 5] = A[:, 4]  # two parallel cables: rank 5, flat AWS
    q = A @ np.full(6, 20.0)  # even a point of the flat AWS has no margin
    r = ws.margin_indices(A, q, T_MIN, T_MAX)
    assert r.singular and not r.feasible and r.fmi <= 0 and r.mmi <= 0 and r.margin <= 0
    batch = ws.margin_indices(np.stack([A, random_robot(6, 6, 1)[0]]), q, T_MIN, T_MAX)
    assert batch.singular.tolist() == [True, False]
    r1 = ws.margin_indices_method1(A, q, T_MIN, T_MAX)
    assert r1.singular and not r1.feasible and r1.fmi <= 0


def test_margin_indices_equals_cofactor_facets_and_svd_rank():
    """The kernel (block inverse and null space) against the cofactor facets and an SVD rank
    test, for m = n and m > n, on a batch with regular poses, one near the rank threshold on
    each side, exactly singular ones (rank 5 and a zero column), a singular first block of a
    full-rank redundant robot, and poses outside the AWS."""
    rng = np.random.default_rng(11)
    for m in (6, 7, 8, 9):
        A = rng.normal(size=(40, 6, m))
        u, s, vt = np.linalg.svd(A[0])
        for i, ratio in ((1, 3e-10), (2, 3e-9), (3, 0.0)):  # s_min / s_max below, near and at 0
            A[i] = u @ np.diag(np.r_[s[:5], ratio * s[0]]) @ vt[:6]
        A[4][:, 5] = A[4][:, 4]
        A[4][:, 6:] = A[4][:, :1]  # rank 5 whatever m
        A[5][:, 2] = 0.0
        A[5][:, 6:] = 0.0
        if m > 6:
            A[7][:, 1] = A[7][:, 0]  # the first 6 columns are singular, A is not
        q = np.einsum("kij,kj->ki", A, rng.uniform(0.2 * T_MAX, 0.8 * T_MAX, (40, m)))
        q[6] += 50.0  # some poses outside the AWS
        sv = np.linalg.svd(A, compute_uv=False)
        rank_deficient = sv[:, -1] <= ws.RANK_TOL * sv[:, 0]
        assert rank_deficient[[1, 3, 4, 5]].all() and not rank_deficient[[0, 2, 6, 7]].any()
        np.testing.assert_array_equal(ws.is_singular(A), rank_deficient)
        fast = ws.margin_indices(A, q, T_MIN, T_MAX)
        ref = ws.indices_from_facets(ws.hyperplane_shifting(A, T_MIN, T_MAX, general=True), q, 6, 3)
        facets = ws.indices_from_facets(ws.hyperplane_shifting(A, T_MIN, T_MAX), q, 6, 3)
        for name in ref._fields:
            for got in (fast, facets):
                np.testing.assert_allclose(getattr(got, name), getattr(ref, name), rtol=1e-10, atol=1e-12, err_msg=name)
        assert not fast.feasible[rank_deficient].any()
        assert not fast.feasible[6] and fast.margin[6] < 0


def test_null_space_normals_are_facet_normals():
    """For m > n each normal is orthogonal to its subset's columns, unit, and its facet
    offsets are the extremes over the tension box, checked on random tensions."""
    rng = np.random.default_rng(5)
    A = rng.normal(size=(6, 8))
    facets = ws.hyperplane_shifting(A, T_MIN, T_MAX)
    subsets = list(combinations(range(8), 5))
    C = len(subsets)
    for i, s in enumerate(subsets):
        c = facets.normal[i]
        assert np.linalg.norm(c) == pytest.approx(1.0, rel=1e-12)
        np.testing.assert_allclose(c @ A[:, list(s)], 0.0, atol=1e-12)
    t = rng.uniform(T_MIN, T_MAX, (2000, 8))
    x = t @ A.T
    worst = (x @ facets.normal[:C].T).max(axis=0)
    assert np.all(worst <= facets.offset[:C] + 1e-9)
    best = (x @ facets.normal[C:].T).max(axis=0)
    assert np.all(best <= facets.offset[C:] + 1e-9)


def test_method1_section_is_its_vertices_whatever_the_round_off():
    """Method I keeps only the section's vertices, sorted: a perturbation of A at round-off
    level (which can change how Qhull triangulates coplanar facets) leaves the points, their
    count and the radius unchanged to round-off."""
    A, q = random_robot(6, 6, seed=21)
    rng = np.random.default_rng(0)
    sections = [ws.cross_section_method1(A * (1 + 1e-13 * rng.normal(size=A.shape)), q, T_MIN, T_MAX, [0, 1, 2])
                for _ in range(4)]  # fmt: skip
    ref = sections[0]
    assert len(ref.hull.vertices) == len(ref.points)  # every point is a vertex
    for cs in sections[1:]:
        assert cs.points.shape == ref.points.shape
        np.testing.assert_allclose(cs.points, ref.points, rtol=1e-9, atol=1e-9)
        assert cs.radius == pytest.approx(ref.radius, rel=1e-9)
    r2 = ws.margin_indices(A, q, T_MIN, T_MAX)
    assert ref.radius == pytest.approx(float(r2.fmi), rel=1e-9)


# --------------------------------------------------------------------------- batches (issue 22, part 4)


def test_weakest_direction_of_a_batch_is_each_pose_s():
    """Batched weakest directions equal the pose-by-pose ones, are unit vectors, and the ray
    along each from q reaches the section boundary at the section radius (LP)."""
    rng = np.random.default_rng(11)
    A = rng.normal(size=(5, 6, 8))
    q = np.einsum("kij,kj->ki", A, rng.uniform(0.3 * T_MAX, 0.7 * T_MAX, (5, 8)))
    lo, hi = rng.uniform(0.5, 2.0, (5, 8)), rng.uniform(35.0, 45.0, (5, 8))  # per-pose bounds
    facets = ws.hyperplane_shifting(A, lo, hi)
    for free in ([0, 1, 2], [3, 4, 5]):
        batch = ws.weakest_direction(facets, q, free)
        radius = ws.section_radius(facets, q, free)
        assert batch.shape == (5, 3)
        np.testing.assert_allclose(np.linalg.norm(batch, axis=-1), 1.0, rtol=1e-12)
        for k in range(5):
            one = ws.hyperplane_shifting(A[k], lo[k], hi[k])
            np.testing.assert_allclose(batch[k], ws.weakest_direction(one, q[k], free), rtol=1e-9, atol=1e-12)
            d = np.zeros(6)
            d[free] = batch[k]
            ok, s = ws.lp_max_step(A[k], q[k], d, lo[k], hi[k])
            assert ok and s == pytest.approx(float(radius[k]), rel=1e-6)


def test_aws_vertices_take_per_pose_bounds():
    rng = np.random.default_rng(12)
    A = rng.normal(size=(3, 6, 7))
    lo, hi = rng.uniform(0.0, 2.0, (3, 7)), rng.uniform(10.0, 50.0, (3, 7))
    nodes = ws.aws_vertices(A, lo, hi)
    assert nodes.shape == (3, 2**7, 6)
    alpha = ws.tension_combinations(7)
    for k in range(3):
        np.testing.assert_allclose(nodes[k], ws.aws_vertices(A[k], lo[k], hi[k]), rtol=1e-14)
        corner = 37  # binary 0100101: cables 0, 2, 5 at t_max
        t = np.where(alpha[corner] == 1.0, hi[k], lo[k])
        np.testing.assert_allclose(nodes[k, corner], A[k] @ t, rtol=1e-13)
    assert not np.allclose(nodes[0], ws.aws_vertices(A[0], lo[1], hi[1]))


@pytest.mark.parametrize("m", [9, 10, 12])
def test_cross_products_from_all_minors_equal_the_determinants(m):
    """m - n >= 3: the facet products p_T from every minor of the null basis at once equal
    the generalised cross products by (r+1) determinants each, and the margins the cofactor
    facets'."""
    rng = np.random.default_rng(m)
    A = rng.normal(size=(4, 6, m))
    basis = ws._dual_basis(A, ws.RANK_TOL)
    _, complements = ws._subsets(m, 6)
    N = basis.null[:, complements]
    r = m - 6
    rows = [np.array([j for j in range(r + 1) if j != i]) for i in range(r + 1)]
    dets = np.stack([(-1) ** i * np.linalg.det(N[..., rows[i], :]) for i in range(r + 1)], axis=-1)
    np.testing.assert_allclose(ws._null_cross_products(basis.null[:, :6], 6, r), dets, rtol=1e-9,
                               atol=1e-12 * np.abs(dets).max())
    q = np.einsum("kij,kj->ki", A, rng.uniform(5.0, 35.0, (4, m)))
    fast = ws.margin_indices(A, q, T_MIN, T_MAX)
    ref = ws.indices_from_facets(ws.hyperplane_shifting(A, T_MIN, T_MAX, general=True), q, 6)
    np.testing.assert_allclose(fast.fmi, ref.fmi, rtol=1e-8)
    np.testing.assert_allclose(fast.mmi, ref.mmi, rtol=1e-8)
    assert fast.feasible.all()


def test_forty_cables_are_refused_before_the_allocation():
    from fastcdpr.core.work_limits import WorkLimitError

    A = np.random.default_rng(0).normal(size=(3, 6, 40))
    with pytest.raises(WorkLimitError, match=r"40 cables has 1,316,016 facets \(2 C\(40, 5\)\) per pose.*limits.memory_gib"):
        ws.margin_indices(A, np.zeros((3, 6)), T_MIN, T_MAX)
    with pytest.raises(WorkLimitError, match="1,316,016 facets"):
        ws.hyperplane_shifting(A, T_MIN, T_MAX)
    with pytest.raises(WorkLimitError, match="job_hours"):  # 12 cables are cheap, but not 10^9 poses of them
        ws.margin_indices(np.broadcast_to(A[0, :, :12], (10**9, 6, 12)), np.zeros(6), T_MIN, T_MAX)


def test_one_structure_matrix_against_a_batch_of_state_points():
    A, q = random_robot(6, 8, seed=13)
    qs = q + np.random.default_rng(13).normal(scale=5.0, size=(4, 6))
    batch = ws.margin_indices(A, qs, T_MIN, T_MAX)
    assert batch.fmi.shape == (4,)
    for k in range(4):
        one = ws.margin_indices(A, qs[k], T_MIN, T_MAX)
        np.testing.assert_allclose([batch.fmi[k], batch.mmi[k], batch.margin[k]], [one.fmi, one.mmi, one.margin],
                                   rtol=1e-12)


@pytest.mark.parametrize("tilt", [0.0, 1e-12])
def test_a_state_point_on_a_facet_parallel_to_the_section(tilt):
    """A = I / 2 (the moment row of cable 4 tilted by less than PARALLEL_TOL into the force
    coordinates): the facets t_4 = t_min, t_max are parallel to the force section. On such a
    facet (t_4 = t_min exactly) the point is feasible and the FMI is the distance to the force
    facets; just outside it the force section is empty (-inf), however small the tilt."""
    A = 0.5 * np.eye(6)
    A[3, 0] = tilt
    t = np.array([20.0, 20.0, 20.0, T_MIN, 20.0, 20.0])
    cases = [(t - [0, 0, 0, 0.5, 0, 0], -np.inf)] + ([(t, 9.5)] if tilt == 0 else [])
    for t_point, expected in cases:
        q = A @ t_point
        facets = ws.hyperplane_shifting(A, T_MIN, T_MAX)
        mi = ws.margin_indices(A, q, T_MIN, T_MAX)
        for fmi in (ws.section_radius(facets, q, [0, 1, 2]), mi.fmi):
            assert fmi == pytest.approx(expected, rel=1e-9) if np.isfinite(expected) else fmi == expected
        assert bool(mi.feasible) == np.isfinite(expected)


def test_subsets_of_lower_rank_make_no_facets():
    """Two cables along one line (column 7 = 3 x column 6): every subset holding both has rank
    n - 2, its cross products are round-off, and it must not become a facet; the dual path
    gives the cofactor facets' margins."""
    rng = np.random.default_rng(14)
    A = rng.normal(size=(3, 6, 8))
    A[:, :, 7] = 3.0 * A[:, :, 6]  # (3 x: not exact in binary, so their minors are round-off, not 0)
    q = np.einsum("kij,kj->ki", A, rng.uniform(10.0, 30.0, (3, 8)))
    fast = ws.margin_indices(A, q, T_MIN, T_MAX)
    facets = ws.hyperplane_shifting(A, T_MIN, T_MAX, general=True)
    ref = ws.indices_from_facets(facets, q, 6)
    both = np.array([6 in s and 7 in s for s in combinations(range(8), 5)])
    assert not facets.valid[:, :len(both)][:, both].any()
    assert not ws.hyperplane_shifting(A, T_MIN, T_MAX).valid[:, :len(both)][:, both].any()
    np.testing.assert_allclose(fast.fmi, ref.fmi, rtol=1e-9)
    np.testing.assert_allclose(fast.mmi, ref.mmi, rtol=1e-9)


def test_a_pose_without_a_wrench_set_is_singular_with_nan_margins():
    A, q = random_robot(6, 7, seed=15)
    A, q = np.stack([A, A, A]), np.stack([q, q, q])
    A[1, 2, 3] = np.nan
    q[2, 0] = np.inf
    m = ws.margin_indices(A, q, T_MIN, T_MAX)
    np.testing.assert_array_equal(m.singular, [False, True, True])
    np.testing.assert_array_equal(m.feasible, [True, False, False])
    assert np.isfinite(m.fmi[0]) and np.isnan(m.fmi[1:]).all() and np.isnan(m.margin[1:]).all()


def straightforward_indices(A, q, t_min, t_max, n_force=3):
    """Method II written out plainly on the kernel's null basis (the arithmetic of the kernel
    before its layout work): the cross products of the gathered rows T of the null basis
    (np.cross), c = p_B B^-1 by one matmul, the complement sums over (k, C, m - n + 1)
    arrays, in (C, k) order, subsets of rank < n - 1 left out (Hadamard's bound). The force
    and moment distances (C, k) and the margin (k,).
    Rank-proven, finite poses only."""
    k, n, m = A.shape
    _, complements = ws._subsets(m, n)
    basis = ws._dual_basis(A, ws.RANK_TOL)
    assert basis.proven.all()
    if m == n:
        c, p = basis.inv[:, complements[:, 0]], np.ones((k, n, 1))
    else:
        N = basis.null[:, complements]  # (k, C, m - n + 1, m - n)
        p = np.cross(N[..., 0], N[..., 1]) if m == n + 2 else np.stack([N[..., 1, 0], -N[..., 0, 0]], axis=-1)
        p_block = np.zeros(p.shape[:2] + (n,))
        face, slot = np.nonzero(complements < n)
        p_block[:, face, complements[face, slot]] = p[:, face, slot]
        c = p_block @ basis.inv
    t0 = np.concatenate([np.einsum("kij,kj->ki", basis.inv, q), np.zeros((k, m - n))], axis=1)
    above, below = (t_max - t0)[:, complements], (t0 - t_min)[:, complements]
    pa, pb = p * above, p * below
    rank = np.einsum("kct,kct->kc", p, p) > ws.RANK_TOL**2 * np.prod((basis.null[:, complements] ** 2).sum(-1), axis=-1)
    slack = np.where(rank, np.minimum(np.fmax(pa, -pb).sum(axis=-1), np.fmax(pb, -pa).sum(axis=-1)), np.inf).T
    norm_f = np.einsum("kci,kci->ck", c[..., :n_force], c[..., :n_force])
    norm_m = np.einsum("kci,kci->ck", c[..., n_force:], c[..., n_force:])
    norm = norm_f + norm_m
    with np.errstate(divide="ignore"):
        dist = [np.where(free <= ws.PARALLEL_TOL**2 * norm, np.where(slack >= 0, np.inf, -np.inf), slack / np.sqrt(free))
                for free in (norm_f, norm_m)]
    return dist[0], dist[1], (slack / np.sqrt(norm)).min(axis=0)


@pytest.mark.parametrize("m", [6, 7, 8])
def test_the_kernel_equals_the_straightforward_arithmetic_to_round_off(m):
    """margin_indices against :func:`straightforward_indices`, the same numbers to a few units
    in the last place (the kernel sums the squared norms and ranks in its own order: the
    same infinities, signs and ties, finite values within 8 eps of the array's scale), on random robots with poses outside the AWS, a bound that is no bound (inf), a state
    point on a facet, facets parallel to the force section (outside them: -inf), and ties:
    a symmetric robot of binary fractions at its centre, whose facets tie exactly."""
    rng = np.random.default_rng(20 + m)
    A = rng.normal(size=(300, 6, m))
    t_min = rng.uniform(0.0, 5.0, (300, m))
    t_max = t_min + rng.uniform(1.0, 40.0, (300, m))
    t_max[:30, 0] = np.inf
    q = np.einsum("kij,kj->ki", A, rng.uniform(0.0, 40.0, (300, m)))  # many outside
    A[30:60] = 0.5 * np.eye(6, m)  # ties: a robot invariant under turning x, y, z (forces and moments) in a ring
    A[30:60, :, 6:] = np.array([[0.5, 0.25]] * 3 + [[0.5, -0.25]] * 3)[:, : m - 6]
    t_min[30:60], t_max[30:60] = 1.0, 9.0
    q[30:60] = np.einsum("kij,kj->ki", A[30:60], np.full((30, m), 5.0))
    normal = ws.hyperplane_shifting(A[60], t_min[60], t_max[60]).normal[0]  # a state point on its facet:
    t = np.where(normal @ A[60] > 0, t_max[60], t_min[60])  # the facet's cables at their extremes,
    t[:5] = 0.5 * (t_min[60, :5] + t_max[60, :5])  # the others (its subset, cables 0-4: c.a_j = 0) inside
    q[60] = A[60] @ t
    A[61:80, :, 0] = [0, 0, 0, 0, 0, 1]  # cable 0 a pure moment about z, no other moment about z:
    A[61:80, 5, 1:] = 0.0  # the facets of e_z are parallel to the force section
    q[61:70] = np.einsum("kij,kj->ki", A[61:70], 0.5 * (t_min[61:70] + t_max[61:70]))  # inside
    proven = ws._dual_basis(A, ws.RANK_TOL).proven
    assert proven.all()
    fast = ws.margin_indices(A, q, t_min, t_max)
    force, moment, margin = straightforward_indices(A, q, t_min, t_max)
    for ours, theirs in ((fast.fmi, force.min(axis=0)), (fast.mmi, moment.min(axis=0)), (fast.margin, margin)):
        finite = np.isfinite(theirs)
        np.testing.assert_array_equal(ours[~finite], theirs[~finite])
        np.testing.assert_array_equal(np.sign(ours), np.sign(theirs))
        np.testing.assert_allclose(ours[finite], theirs[finite], rtol=0,
                                   atol=8 * np.finfo(float).eps * np.abs(theirs[finite]).max())
    assert (~fast.feasible).sum() > 20 and abs(fast.margin[60]) < 1e-12 * np.abs(q[60]).max()  # on it, to round-off
    assert np.isfinite(fast.fmi[61:70]).all() and (fast.fmi[70:80] == -np.inf).any()
    assert ((force[:, 30:60] == fast.fmi[30:60]).sum(axis=0) >= 2).all()  # the minimum tied

"""CDFP of the cdfp paper: eq (1), frames, symmetry, FMI/MMI cross-checks, the geometry fit."""

import numpy as np
import pytest

import fastcdpr as fc
from fastcdpr.core import wrench_sets as ws
from fastcdpr.core.cables.straight import cable_geometry
from fastcdpr.papers.cdfp.mechanism import (
    CDFP,
    CDFPGeometry,
    CDFPTargets,
    GeometryBounds,
    PitchSchedule,
    PlanarCSPR,
    StatisticsGrid,
    cdfp_index_map,
    cdfp_model,
    cdfp_poses,
    cdfp_statics,
    cdfp_statistics,
    eq1_printed_deg,
    fit_geometry,
    grid_rad,
    pitch_rotations,
)
from fastcdpr.core.rotations import axis_angle_matrix, euler_matrix

D = np.deg2rad
SCHEDULE = PitchSchedule(phi_c=D(14.0), ratio=3 / 8, z_break=D(35.0), z_max=D(50.0))
# the fitted Table A1 stand-in (proposed config: r1, r2 at their Appendix bounds)
GEOMETRY = CDFPGeometry(r1=3.3, r2=2.6, distance=1.978, phi1=D(7.06), phi2=D(11.67))


def make(geometry=GEOMETRY, schedule=SCHEDULE):
    return CDFP(
        geometry, mass_kg=4300.0, gravity=9.8, tension_min_N=1000.0, tension_max_N=42140.0, schedule=schedule
    )


@pytest.fixture(scope="module")
def cdfp():
    return make()


# --------------------------------------------------------------------------- eq (1)


def test_eq1_corrected_is_continuous_and_matches_the_printed_structure():
    z = D(np.array([35.0 - 1e-6, 35.0, 35.0 + 1e-6]))
    v = SCHEDULE.base_pitch(z)
    assert np.rad2deg(v[1]) == pytest.approx(3 / 8 * 35)
    eps = D(1e-6)
    assert abs((v[2] - v[0]) - 2 * eps * 3 / 8) < 1e-13  # no jump across 35 deg
    h = D(1e-4)
    slope_left = (SCHEDULE.base_pitch(D(35.0)) - SCHEDULE.base_pitch(D(35.0) - h)) / h
    slope_right = (SCHEDULE.base_pitch(D(35.0) + h) - SCHEDULE.base_pitch(D(35.0))) / h
    assert slope_left == pytest.approx(3 / 8, rel=1e-6) and slope_right == pytest.approx(3 / 8, rel=1e-3)
    assert np.rad2deg(SCHEDULE.base_pitch(D(50.0))) == pytest.approx(14.0)
    assert np.rad2deg(SCHEDULE.end_pitch(D(50.0))) == pytest.approx(36.0)  # sec. 2: CDFP pitch 0-36 deg
    # the corrected coefficients in degrees
    zz = np.linspace(35, 50, 7)
    c = 14.0
    poly = (c / 225 - 1 / 12) * zz**2 + (-14 * c / 45 + 149 / 24) * zz + (49 * c / 9 - 1225 / 12)
    np.testing.assert_allclose(np.rad2deg(SCHEDULE.base_pitch(D(zz))), poly, atol=1e-10)
    # as printed it jumps at 35 deg (to about 114 deg)
    assert abs(eq1_printed_deg(35.0 + 1e-9) - 13.125) > 50
    # the corrected quadratic peaks at about 14.8 deg near 43.9 deg (the text says "max 14 deg")
    fine = np.linspace(35, 50, 15001)
    vals = np.rad2deg(SCHEDULE.base_pitch(D(fine)))
    assert vals.max() == pytest.approx(14.79, abs=0.01) and fine[vals.argmax()] == pytest.approx(43.88, abs=0.02)


def test_base_and_end_rotations_compose_to_the_zenith():
    th, ze = D(np.array([0.0, 30.0, 200.0])), D(np.array([10.0, 42.0, 50.0]))
    r_ob, r_bp = pitch_rotations(SCHEDULE, th, ze)
    np.testing.assert_allclose(r_ob @ r_bp, euler_matrix("ZYZ", np.stack([th, ze, -th], -1)), atol=1e-14)
    # the end-effector axis makes the zenith angle with the global vertical
    np.testing.assert_allclose(np.arccos((r_ob @ r_bp)[:, 2, 2]), ze, atol=1e-12)


# --------------------------------------------------------------------------- model


def test_structure_matrix_is_the_gradient_of_the_cable_lengths(cdfp):
    """Virtual work: d l_i = -(e_i . dp + (arm_i x e_i) . dw), i.e. dl = -A^T [dp; dw]."""
    g = cdfp.geometry
    _, r = pitch_rotations(cdfp.schedule, D(30.0), D(45.0))
    p = np.array([0.01, -0.02, -g.distance])
    A = cdfp_statics(cdfp, D(30.0), D(45.0), offset=[0.01, -0.02, 0.0]).A  # the robot's statics
    rng = np.random.default_rng(0)
    for _ in range(3):
        dx = rng.normal(size=6) * 1e-6
        ang = np.linalg.norm(dx[3:])
        dr = axis_angle_matrix(dx[3:] / ang, ang)
        l0 = cable_geometry(g.outlets(), g.anchors(), p, r).length
        l1 = cable_geometry(g.outlets(), g.anchors(), p + dx[:3], dr @ r).length
        np.testing.assert_allclose(l1 - l0, -A.T @ dx, atol=1e-11)


def test_level_pose_equal_tensions_and_weight(cdfp):
    A, q = cdfp_statics(cdfp, 0.0, 0.0)[:2]
    assert not ws.is_singular(A)
    t = np.linalg.solve(A, q)
    np.testing.assert_allclose(t, t[0], rtol=1e-10)  # all six cables equivalent at zenith 0
    assert (A[2] * t).sum() == pytest.approx(cdfp.weight_N)
    np.testing.assert_allclose(fc.tensions(cdfp_model(cdfp), cdfp_poses(cdfp, 0.0, 0.0)).tension, t, rtol=1e-12)
    q = cdfp_statics(cdfp, D(30.0), D(50.0)).q
    assert np.linalg.norm(q[:3]) == pytest.approx(4300 * 9.8) and np.all(q[3:] == 0)
    assert q[2] == pytest.approx(42140.0 * np.cos(SCHEDULE.base_pitch(D(50.0))))  # gravity in the tilted base


def test_d3_symmetry_of_the_maps(cdfp):
    th = D(np.arange(0.0, 360.0, 5.0))
    ze = D(np.array([0.0, 20.0, 37.0, 50.0]))
    mp = cdfp_index_map(cdfp, th, ze)
    for arr in (mp.fmi_mg, mp.mmi_mgr):
        np.testing.assert_allclose(np.roll(arr, -24, axis=0), arr, atol=1e-10)  # theta + 120 deg
        mirror = arr[(-np.arange(len(th))) % len(th)]  # theta -> -theta
        np.testing.assert_allclose(mirror, arr, atol=1e-10)
    # not centrally symmetric: theta and theta + 180 differ at large zenith
    assert np.abs(np.roll(mp.fmi_mg, -36, axis=0) - mp.fmi_mg)[:, -1].max() > 0.05


@pytest.mark.parametrize("theta_deg,zenith_deg", [(30.0, 50.0), (0.0, 0.0), (200.0, 41.0)])
def test_method1_method2_lp_agree_on_the_cdfp(cdfp, theta_deg, zenith_deg):
    A, q = cdfp_statics(cdfp, D(theta_deg), D(zenith_deg))[:2]
    lo, hi = cdfp.tension_min_N, cdfp.tension_max_N
    r2 = ws.margin_indices(A, q, lo, hi)
    r1 = ws.margin_indices_method1(A, q, lo, hi)
    assert r1.feasible and r2.feasible
    assert r1.fmi == pytest.approx(float(r2.fmi), rel=1e-6)
    assert r1.mmi == pytest.approx(float(r2.mmi), rel=1e-6)
    facets = ws.hyperplane_shifting(A, lo, hi)
    d = np.r_[ws.weakest_direction(facets, q, [0, 1, 2]), 0, 0, 0]
    ok, s = ws.lp_max_step(A, q, d, lo, hi)
    assert ok and s == pytest.approx(float(r2.fmi), rel=1e-6)
    d = np.r_[0, 0, 0, ws.weakest_direction(facets, q, [3, 4, 5])]
    ok, s = ws.lp_max_step(A, q, d, lo, hi)
    assert ok and s == pytest.approx(float(r2.mmi), rel=1e-6)


def test_paper_statistics_reproduced(cdfp):
    """Section 4.1 / 5 values with the fitted geometry on the full 1 deg x 1 deg map."""
    th, ze = grid_rad(1.0, 360.0, False), grid_rad(1.0, 50.0, True)
    s = cdfp_statistics(cdfp, th, ze, D(30.0), D(50.0))
    assert s["all_feasible"]
    paper = {
        "fmi_max_mg": 0.49, "mmi_max_mgr": 0.42, "fmi_mean_50_mg": 0.19, "fmi_min_50_mg": 0.15,
        "fmi_std_50_mg": 0.045, "mmi_mean_50_mgr": 0.13, "mmi_min_50_mgr": 0.10, "mmi_std_50_mgr": 0.022,
        "min_tension_N": 4100.0,
    }  # fmt: skip
    for k, v in paper.items():
        assert s[k] == pytest.approx(v, rel=0.03), k
    # weakest direction near 30 deg: the model's are 36 and 84 deg (+ 120 k), i.e. 30 +- 6 mod 60
    assert abs(np.rad2deg(s["weakest_theta"]) % 60 - 30.0) <= 8.0
    # without the base tilt (gravity along the base's -z) the 50 deg poses are infeasible
    flat = make(schedule=PitchSchedule(0.0, 0.0, D(35.0), D(50.0)))
    assert not cdfp_statistics(flat, th[::10], ze[::10], D(30.0), D(50.0))["all_feasible"]


def test_one_statistics_grid_for_many_geometries_equals_the_maps():
    # the grid's rotations, computed once, serve every geometry: its statistics are those of
    # the maps computed from scratch (cdfp_statics, margin_indices, a solve), bit for bit, and
    # those of cdfp_index_map (written-out statics, tensions from the inverse) to round-off
    th, ze = grid_rad(6.0, 360.0, False), grid_rad(5.0, 50.0, True)
    grid = StatisticsGrid(SCHEDULE, th, ze, D(30.0), D(50.0))
    for geometry in (GEOMETRY, CDFPGeometry(3.0, 2.6, 2.1, D(20.0), D(25.0)), GEOMETRY):
        cd = make(geometry)
        A, q = cdfp_statics(cd, *np.meshgrid(th, ze, indexing="ij"))[:2]
        ind = ws.margin_indices(A, q, cd.tension_min_N, cd.tension_max_N)
        fmi, mmi = ind.fmi / cd.weight_N, ind.mmi / cd.moment_unit_Nm
        A1, q1 = cdfp_statics(cd, D(30.0), D(50.0))[:2]
        weak_fmi = ws.margin_indices(A1, q1, cd.tension_min_N, cd.tension_max_N).fmi / cd.weight_N
        s = grid.statistics(cd)
        assert s["fmi_max_mg"] == np.max(fmi) and s["mmi_max_mgr"] == np.max(mmi)
        assert s["fmi_std_50_mg"] == np.std(fmi[:, -1]) and s["mmi_min_50_mgr"] == np.min(mmi[:, -1])
        assert s["min_tension_N"] == np.min(np.linalg.solve(A1, q1)) and s["all_feasible"] == bool(ind.feasible.all())
        assert s["weak_gap_mg"] == weak_fmi - np.min(fmi[:, -1])
        mp, weak = cdfp_index_map(cd, th, ze), cdfp_index_map(cd, [D(30.0)], [D(50.0)])
        np.testing.assert_allclose(mp.fmi_mg, fmi, rtol=1e-12, atol=1e-13)
        np.testing.assert_allclose(mp.mmi_mgr, mmi, rtol=1e-12, atol=1e-13)
        np.testing.assert_array_equal(mp.feasible, ind.feasible)
        assert np.min(weak.tensions_N) == pytest.approx(s["min_tension_N"], rel=1e-12)
    with pytest.raises(ValueError, match="pitch schedule"):  # its rotations belong to one schedule
        grid.statistics(make(schedule=PitchSchedule(0.0, 0.0, D(35.0), D(50.0))))


def test_outside_and_singular_cdfp_poses_are_flagged(cdfp):
    heavy = CDFP(GEOMETRY, 3 * 4300.0, 9.8, 1000.0, 42140.0, SCHEDULE)  # 3 mg: beyond 6 cables' pull at 50 deg
    r = fc.margins(cdfp_model(heavy), cdfp_poses(heavy, D(30.0), D(50.0)))
    assert not r.feasible and r.fmi < 0 and r.margin < 0
    flat = CDFPGeometry(2.0, 2.0, 2.0, D(10.0), D(10.0), anchor_offset=0.0, pairing=(0, 1, 2, 3, 4, 5))
    r = fc.margins(cdfp_model(make(flat)), cdfp_poses(make(flat), 0.0, 0.0))  # six vertical cables: no horizontal force, singular
    assert r.singular and not r.feasible and r.fmi <= 0


def test_fit_recovers_the_shape():
    """A short fit from a perturbed start (lengths held at the Appendix bounds)."""
    targets = CDFPTargets(0.49, 0.42, 0.19, 0.15, 0.045, 0.13, 0.10, 0.022, 4100.0, D(30.0))
    bounds = GeometryBounds((3.3, 3.3), (2.6, 2.6), (2.0, 2.0), (D(2.0), D(40.0)), (D(2.0), D(40.0)), 0.3)
    th, ze = grid_rad(4.0, 360.0, False), grid_rad(5.0, 50.0, True)
    layouts = [(D(60.0), (5, 0, 1, 2, 3, 4))]
    starts = [(3.3, 2.6, 2.0, D(9.0), D(16.0))]
    res = fit_geometry(make(), targets, bounds, layouts, starts, th, ze, D(50.0), max_nfev=15)
    assert res.cost < 0.003
    assert np.rad2deg(res.geometry.phi1) == pytest.approx(6.3, abs=0.6)
    assert np.rad2deg(res.geometry.phi2) == pytest.approx(12.1, abs=0.6)
    assert all(abs(res.residuals[k]) < 0.04 for k in res.residuals)


def test_planar_cspr_dataclass():
    robot = PlanarCSPR(
        outlets=((-4.0, 4.0), (1.0, 4.0), (5.0, 3.0)),
        anchors=((-1.0, 0.0), (1.0, 0.0), (1.0, 0.0)),
        weight_N=32.0,
        tension_min_N=1.0,
        tension_max_N=40.0,
    )
    r = robot.indices()
    assert r.fmi == pytest.approx(7.68) and r.mmi == pytest.approx(7.68) and r.feasible
    # centre of mass 0.1 m right of P: the state moment is -x_g W
    off = PlanarCSPR(robot.outlets, robot.anchors, 32.0, 1.0, 40.0, com_offset=(0.1, 0.0))
    np.testing.assert_allclose(off.state_point(), [0.0, 32.0, -3.2])


def test_from_config_section():
    section = {
        "model": {"mass_kg": 4300.0, "gravity": 9.8, "tension_min_N": 1000.0, "tension_max_N": 42140.0},
        "pitch_schedule": {"phi_c_deg": 14.0, "ratio": 0.375, "z_break_deg": 35.0, "z_max_deg": 50.0},
        "geometry": {
            "r1_m": 3.3, "r2_m": 2.6, "distance_m": 1.978, "phi1_deg": 7.06, "phi2_deg": 11.67,
            "anchor_offset_deg": 60.0, "pairing": [5, 0, 1, 2, 3, 4],
        },
    }  # fmt: skip
    cd = CDFP.from_config(section)
    assert cd.geometry.phi1 == pytest.approx(GEOMETRY.phi1) and cd.geometry.pairing == GEOMETRY.pairing
    assert cd.schedule.phi_c == pytest.approx(SCHEDULE.phi_c) and cd.weight_N == pytest.approx(42140.0)
    assert cd.moment_unit_Nm == pytest.approx(109564.0)


def test_the_cdfp_tensions_are_the_cores_square_solve_bit_for_bit(cdfp):
    """The CDFP's unique tensions A^-1 q (map, quasi-static sweep) are
    :func:`fastcdpr.core.balance.solve_batched`, bit for bit the former paper-side solves:
    np.linalg.solve with the flagged-singular matrices swapped for I and their rows NaN."""
    from fastcdpr.core.balance import solve_batched
    from fastcdpr.papers.cdfp import branches as cb

    th, ze = np.meshgrid(D(np.linspace(0.0, 360.0, 37)), D(np.linspace(0.0, 50.0, 11)), indexing="ij")
    A, q = cdfp_statics(cdfp, th, ze)[:2]
    singular = ws.is_singular(A)
    singular[3, 4] = True  # a pose flagged singular by the caller's own test
    safe = np.where(singular[..., None, None], np.eye(6), A)
    former = np.where(singular[..., None], np.nan, np.linalg.solve(safe, q[..., None])[..., 0])
    assert np.array_equal(solve_batched(A, q, singular), former, equal_nan=True)
    assert np.isnan(former[3, 4]).all() and np.isfinite(former[~singular]).all()
    np.testing.assert_allclose(cdfp_index_map(cdfp, th[:, 0], ze[0]).tensions_N,  # from the inverse: to round-off
                               np.where(ws.is_singular(A)[..., None], np.nan, np.linalg.solve(A, q[..., None])[..., 0]),
                               rtol=1e-12, atol=1e-9)
    assert np.array_equal(cb.quasi_static_tensions(cdfp, th, ze), np.linalg.solve(A, q[..., None])[..., 0])

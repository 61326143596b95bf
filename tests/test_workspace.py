"""Tilt-limit search: synthetic limits with known answers, the UFM profile, PSO agreement."""

import importlib

import numpy as np
import pytest

from fastcdpr.papers.ufm.study import pose_margins
from fastcdpr.core.pso import PSOSettings
from fastcdpr.core.tilt_search import lowest_tilt_limits, tilt_limit_pso, tilt_limits

DEG = np.pi / 180
TOL = 1e-5 * DEG
SETTINGS = PSOSettings(n_particles=20, iterations=60, seed=5, w=0.73, c1=1.5, c2=1.5)


def _island_margins(theta, phi):
    """Feasible on [0, a(theta)] and [b, c], with a = 20 + 5 sin(theta) deg, b = 40, c = 55 deg."""
    theta, phi = np.broadcast_arrays(theta, phi)
    a = (20 + 5 * np.sin(theta)) * DEG
    outside_gap = np.maximum(a - phi, phi - 40 * DEG)
    return np.stack([outside_gap, 55 * DEG - phi], axis=-1)


def test_synthetic_limits_with_a_feasibility_gap():
    theta = np.linspace(0, 2 * np.pi, 13)
    limits = tilt_limits(_island_margins, theta, 90 * DEG, 0.25 * DEG, TOL)
    np.testing.assert_allclose(limits.largest, 55 * DEG, atol=TOL)
    np.testing.assert_allclose(limits.connected, (20 + 5 * np.sin(theta)) * DEG, atol=TOL)
    assert np.all(limits.binding == 1)


def test_feasible_to_the_top_and_nowhere():
    always = lambda t, p: np.ones(np.broadcast(t, p).shape + (1,))  # noqa: E731
    never = lambda t, p: -np.ones(np.broadcast(t, p).shape + (1,))  # noqa: E731
    top = tilt_limits(always, [0.0, 1.0], 90 * DEG, DEG, TOL)
    assert np.all(top.largest == 90 * DEG) and np.all(top.connected == 90 * DEG) and np.all(top.binding == -1)
    none = tilt_limits(never, [0.0], 90 * DEG, DEG, TOL)
    assert np.isnan(none.largest).all() and np.isnan(none.connected).all()


def test_bad_search_settings_are_rejected():
    with pytest.raises(ValueError, match="tolerance"):
        tilt_limits(_island_margins, [0.0], 90 * DEG, 0.1 * DEG, 1.0 * DEG)


def test_ufm_limit_is_a_boundary_and_threefold(preliminary):
    theta = np.radians(np.arange(0, 360, 1.0))
    limits = tilt_limits(lambda t, p: pose_margins(preliminary, t, p), theta, 90 * DEG, 0.25 * DEG, TOL)
    inside = pose_margins(preliminary, theta, limits.largest)
    outside = pose_margins(preliminary, theta, limits.largest + 2 * TOL)
    assert np.all(inside >= 0)
    assert np.all(np.any(outside < 0, axis=-1) | (limits.largest >= 90 * DEG - TOL))
    np.testing.assert_allclose(np.roll(limits.largest, -120), limits.largest, atol=2 * TOL)
    # mirror symmetry about the 90-deg axis: phi_max(180 - theta) = phi_max(theta)
    np.testing.assert_allclose(limits.largest[(180 - np.arange(360)) % 360], limits.largest, atol=2 * TOL)


@pytest.mark.parametrize("azimuth_deg", [0.0, 50.0, 80.0, 150.0])
def test_pso_agrees_with_exact_search(preliminary, azimuth_deg):
    margins = lambda t, p: pose_margins(preliminary, t, p)  # noqa: E731
    exact = tilt_limits(margins, [azimuth_deg * DEG], 90 * DEG, 0.25 * DEG, TOL).largest[0]
    pso = tilt_limit_pso(margins, azimuth_deg * DEG, 90 * DEG, SETTINGS)
    assert pso <= exact + TOL  # PSO returns a feasible point: never above the exact limit
    assert pso == pytest.approx(exact, abs=0.01 * DEG)


def _random_islands(rows: int, seed: int):
    """Per row r feasible on [0, a_r] and [b_r, c_r] (deg, drawn so that some rows have holes,
    no feasible tilt, a feasible top or ties), as ``tilt_limits`` margins (theta = row index)."""
    rng = np.random.default_rng(seed)
    a = rng.choice([-1.0, 30.0, 30.5, 45.2, 90.0], rows) + rng.choice([0.0, 0.013], rows)
    b, c = a + rng.uniform(0.3, 3.0, rows), rng.choice([0.0, 50.0, 95.0], rows) + rng.uniform(0, 10, rows)

    def margins(theta, phi):
        r = np.asarray(theta).astype(int)
        phi_deg = np.asarray(phi) / DEG
        inside = np.maximum(a[r] - phi_deg, np.minimum(phi_deg - b[r], c[r] - phi_deg))
        return np.stack(np.broadcast_arrays(inside, 1.0 + 0 * phi_deg), axis=-1)

    return margins


@pytest.mark.parametrize("seed", range(6))
@pytest.mark.parametrize("scan_step, tolerance", [(1.0, 1e-4), (0.25, 1e-5), (1.0, 1.0 / 1024)])
def test_lowest_limits_equal_the_minimum_of_the_full_search(seed, scan_step, tolerance):
    """Bit for bit the group minima (NaN as 0) and first argmin of tilt_limits, both readings,
    on rows with holes, no feasible tilt, a feasible top and ties; 1/1024 deg puts the scan
    step at a power of two of the tolerance (the step count then depends on the bracket)."""
    groups, per = 7, 9
    margins = _random_islands(groups * per, seed)
    args = (90 * DEG, scan_step * DEG, tolerance * DEG)
    full = tilt_limits(margins, np.arange(groups * per, dtype=float), *args)
    largest = np.nan_to_num(full.largest).reshape(groups, per)
    connected = np.nan_to_num(full.connected).reshape(groups, per)
    row_margins = lambda rows, phi: margins(rows.astype(float), phi)  # noqa: E731
    for want_connected in (True, False):
        low = lowest_tilt_limits(row_margins, (groups, per), *args, connected=want_connected)
        np.testing.assert_array_equal(low.largest, largest.min(axis=1))
        np.testing.assert_array_equal(low.row, largest.argmin(axis=1))
        if want_connected:
            np.testing.assert_array_equal(low.connected, connected.min(axis=1))
        else:
            assert np.isnan(low.connected).all()



def _tied_islands(groups: int, per: int, seed: int):
    """Rows r feasible on [0, a_r] and on an island [b_r, c_r] (deg; theta = row index): each
    group's a at one base level plus offsets that make exact ties, ties within the tolerance,
    rows at the same scan level, rows higher; islands inside the bracket above a (which the
    bisection can meet), at the next two levels and higher; rows feasible nowhere or to the top."""
    rng = np.random.default_rng(seed)
    rows = groups * per
    base = np.repeat(rng.uniform(5.0, 80.0, groups), per)
    a = base + rng.choice([0.0, 0.0, 0.0, 1e-7, 3e-5, 0.3, 0.7, 1.0, 2.5, 30.0], rows)
    a = np.where(rng.uniform(size=rows) < 0.03, rng.choice([-1.0, 95.0], rows), a)
    b = a + rng.choice([0.02, 0.2, 0.6, 1.2, 1.9, 2.7, 8.0], rows) * rng.uniform(0.5, 1.0, rows)
    c = np.where(rng.uniform(size=rows) < 0.4, b + rng.uniform(1e-3, 1.5, rows), -10.0)

    def margins(r, phi):
        r, phi_deg = np.asarray(r).astype(int), np.asarray(phi) / DEG
        inside = np.maximum(a[r] - phi_deg, np.minimum(phi_deg - b[r], c[r] - phi_deg))
        return np.stack(np.broadcast_arrays(inside, 1.0 + 0 * phi_deg), axis=-1)

    return margins


@pytest.mark.parametrize("seed", range(12))
@pytest.mark.parametrize("scan_step, tolerance", [(1.0, 1e-4), (0.25, 1e-5)])
def test_lowest_limits_with_many_tied_rows_equal_the_full_search(seed, scan_step, tolerance):
    """Groups of 61 rows, many of them at the lowest scan level (exact ties, ties within the
    tolerance, islands just above): the minimum and its first row bit for bit as tilt_limits,
    with and without a caller's first row."""
    groups, per = 10, 61
    margins = _tied_islands(groups, per, seed)
    args = (90 * DEG, scan_step * DEG, tolerance * DEG)
    full = np.nan_to_num(tilt_limits(margins, np.arange(groups * per, dtype=float), *args).largest).reshape(groups, per)
    first = np.random.default_rng(seed).integers(0, per, groups)
    for below in (None, np.full(groups, np.nan)):
        low = lowest_tilt_limits(margins, (groups, per), *args, connected=False, below=below, first=first)
        np.testing.assert_array_equal(low.largest, full.min(axis=1))
        np.testing.assert_array_equal(low.row, full.argmin(axis=1))


def test_ufm_phi_Max_equals_the_minimum_of_the_full_scan(preliminary):
    """The design file's tilt capability and phi_Max_many on random UFM designs (with the
    Table I design and a mirror-symmetric sector, whose end azimuths tie) equal the minimum
    over azimuths of tilt_limits on each design, bit for bit, with its azimuth."""
    import fastcdpr as fc
    from fastcdpr.papers.ufm.settings import TiltSearch
    from fastcdpr.papers.ufm.study import phi_Max_many, with_design

    problem = fc.load_design(fc.shipped_design("ufm_eq16"))
    x = np.vstack([problem.base_position(),
                   problem.lower + np.random.default_rng(3).random((7, 5)) * (problem.upper - problem.lower)])
    ufms = [with_design(preliminary, **dict(zip(problem.names, map(float, row)))) for row in x]
    spec = problem.space.data["measures"]["phi_max_deg"]
    search = TiltSearch(azimuth_step_deg=1.0, tilt_upper_deg=spec["upper_deg"], scan_step_deg=spec["scan_step_deg"],
                        tolerance_deg=spec["tolerance_deg"])
    theta = np.radians(np.arange(30.0, 90.5, 1.0))
    args = np.radians([spec["upper_deg"], spec["scan_step_deg"], spec["tolerance_deg"]])
    full = np.array([np.nan_to_num(tilt_limits(lambda t, p, u=u: pose_margins(u, t, p), theta, *args).largest)
                     for u in ufms])
    largest, _, azimuth = phi_Max_many(ufms, search, connected=False)
    np.testing.assert_array_equal(largest, np.degrees(full.min(axis=1)))
    np.testing.assert_array_equal(azimuth, np.arange(30.0, 90.5, 1.0)[full.argmin(axis=1)])
    measured = problem.measure(x)
    ok = measured.broken == ""
    np.testing.assert_array_equal(measured.values["phi_max_deg"][ok], largest[ok])


def test_bisection_tree_takes_the_steps_of_one_bisection_at_a_time(monkeypatch):
    """Several steps per margins call (few rows) give the numbers of one step per call."""
    margins = _random_islands(5, 1)
    theta = np.arange(5, dtype=float)
    deep = tilt_limits(margins, theta, 90 * DEG, DEG, 1e-6 * DEG)
    module = importlib.import_module("fastcdpr.core.tilt_search")  # (fastcdpr.core.tilt_search is also the API's function)
    monkeypatch.setattr(module, "CALL_COST_POSES", 0)  # depth 1: one step per call
    plain = tilt_limits(margins, theta, 90 * DEG, DEG, 1e-6 * DEG)
    for a, b in zip(deep, plain):
        np.testing.assert_array_equal(a, b)


@pytest.mark.parametrize("seed", range(4))
def test_lowest_limits_skip_only_the_groups_below_their_bound(seed):
    """A group is skipped (NaN) only when its minimum is below its bound; the others keep
    the numbers of the full search."""
    groups, per = 9, 7
    margins = _random_islands(groups * per, seed)
    args = (90 * DEG, DEG, 1e-4 * DEG)
    full = np.nan_to_num(tilt_limits(margins, np.arange(groups * per, dtype=float), *args).largest).reshape(groups, per)
    rng = np.random.default_rng(seed)
    below = np.where(rng.uniform(size=groups) < 0.2, np.nan, full.min(axis=1) + rng.choice([-1e-3, 1e-3], groups))
    first = np.where(rng.uniform(size=groups) < 0.6, full.argmin(axis=1), rng.integers(0, per, groups))
    low = lowest_tilt_limits(lambda r, p: margins(r.astype(float), p), (groups, per), *args, connected=False,
                             below=below, first=first)
    skipped = np.isnan(low.largest)
    assert np.all(full.min(axis=1)[skipped] < below[skipped]) and np.all(low.row[skipped] == first[skipped])
    np.testing.assert_array_equal(low.largest[~skipped], full.min(axis=1)[~skipped])
    np.testing.assert_array_equal(low.row[~skipped], full.argmin(axis=1)[~skipped])
    assert skipped.any() and not skipped.all()

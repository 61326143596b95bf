"""Tables of the cdfp study (the cdfp paper, Duan et al. 2024): the planar example of
Figs. 5-7, the reconstruction of the missing Table A1 by a geometry fit, the FMI/MMI maps of
Fig. 9, the force and moment hulls of Fig. 10 and the method I / II timings of sec. 4.3.

Every function takes plain config mappings (the ``cdfp`` section's parts, degrees where a key
says ``_deg``) or library objects, and returns tidy ``pandas`` frames; no I/O. Tables that a
later study extends with auxiliary branches (sec. 3.4, 4.2, 4.3) take the branch count and
the auxiliary wrench as arguments (``branches``, ``extra_wrench``).
"""

from dataclasses import replace
from typing import Sequence

import numpy as np
import pandas as pd

from fastcdpr.core import wrench_sets as ws
from fastcdpr.core.balance import solve_batched
from fastcdpr.papers.cdfp.constraints import cdfp_geometry_errors
from fastcdpr.core.progress_bar import progress
from fastcdpr.core.timing import median_time
from fastcdpr.papers.cdfp.mechanism import (
    CDFP,
    STAT_NAMES,
    CDFPGeometry,
    PlanarCSPR,
    cdfp_statics,
    cdfp_statistics,
    fit_geometry,
    grid_rad,
)
from fastcdpr.core.ties import idxmin
from fastcdpr.papers.cdfp.settings import FitTargets, GeometryFit, MapGrid

GEOMETRY_KEYS = ("r1_m", "r2_m", "distance_m", "phi1_deg", "phi2_deg", "anchor_offset_deg", "pairing")
FIT_NAMES = ("r1", "r2", "distance", "phi1", "phi2")  # CDFPGeometry fields the fit varies
FIT_KEYS = ("r1_m", "r2_m", "distance_m", "phi1_deg", "phi2_deg")  # the same as config keys


# --------------------------------------------------------------------------- geometry plumbing


def build_cdfp(model: dict, pitch_schedule: dict, geometry: dict) -> CDFP:
    """The CDFP from the config parts ``cdfp.model``, ``cdfp.pitch_schedule`` and a geometry
    mapping with the keys of ``cdfp.geometry``."""
    return CDFP.from_config({"model": model, "pitch_schedule": pitch_schedule, "geometry": geometry})


def geometry_to_config(geometry: CDFPGeometry) -> dict:
    """A CDFPGeometry as a ``cdfp.geometry`` mapping (m, deg, pairing as a list)."""
    return {
        "r1_m": float(geometry.r1),
        "r2_m": float(geometry.r2),
        "distance_m": float(geometry.distance),
        "phi1_deg": float(np.rad2deg(geometry.phi1)),
        "phi2_deg": float(np.rad2deg(geometry.phi2)),
        "anchor_offset_deg": float(np.rad2deg(geometry.anchor_offset)),
        "pairing": [int(i) for i in geometry.pairing],
    }


def pairing_text(pairing: Sequence[int]) -> str:
    return ",".join(str(int(i)) for i in pairing)


def geometry_from_fit(fit: pd.DataFrame) -> dict:
    """The best geometry of a :func:`geometry_fit_tables` candidates table, as a
    ``cdfp.geometry`` mapping."""
    best = fit[fit["best"]]
    if len(best) != 1:
        raise ValueError(f"the fit table must mark exactly one best geometry (found {len(best)})")
    row = best.iloc[0]
    out = {k: float(row[k]) for k in GEOMETRY_KEYS if k != "pairing"}
    out["pairing"] = [int(i) for i in str(row["pairing"]).split(",")]
    return out


def adopted_geometry(geometry_param, fit: pd.DataFrame | None) -> dict:
    """The geometry a rule works with: ``geometry_param`` is the config's ``cdfp.geometry``
    mapping (``geometry_source: config``) or the string ``"fitted"``, in which case the best
    geometry of the fit table ``fit`` (rule cdfp_geometry_fit) is used."""
    if isinstance(geometry_param, str):
        if geometry_param != "fitted" or fit is None:
            raise ValueError("geometry 'fitted' needs the table of rule cdfp_geometry_fit")
        return geometry_from_fit(fit)
    return {k: geometry_param[k] for k in GEOMETRY_KEYS}


# --------------------------------------------------------------------------- planar example (Figs. 5-7)


def face_polygons(points: np.ndarray, normals: np.ndarray, offsets: np.ndarray, rel_tol: float = 1e-7) -> list[np.ndarray]:
    """For each facet ``normal . x = offset`` of a 3-D convex polytope, the indices of the
    ``points`` on it, ordered around the face (counter-clockwise seen from outside)."""
    scale = float(np.max(np.abs(points))) or 1.0
    faces = []
    for n, b in zip(normals, offsets):
        on = np.flatnonzero(np.abs(points @ n - b) <= rel_tol * scale)
        if len(on) < 3:
            faces.append(on)
            continue
        centre = points[on].mean(axis=0)
        u = points[on[0]] - centre
        u /= np.linalg.norm(u)
        v = np.cross(n, u)
        rel = points[on] - centre
        faces.append(on[np.argsort(np.arctan2(rel @ v, rel @ u))])
    return faces


def planar_example_table(robot: PlanarCSPR) -> pd.DataFrame:
    """Figs. 5-7 for the planar robot: the AWS parallelepiped in (F_x, F_z, M_y) by both
    methods and its force cross-section at the state moment.

    One row per element (``element`` column; coordinates ``fx_N``, ``fz_N``, ``my_Nm``):

    * ``vertex`` 1..8: the AWS nodes N_k (eq (3)); ``choice`` the min (-) / max (+) tension per cable;
    * ``face`` (index = face, corner = position): the faces A_i as ordered vertex numbers, with
      ``facet`` the number of the hyperplane alpha_i it lies on;
    * ``simplex``: the 12 triangles of the faces (Fig. 6(b)), corners as vertex numbers;
    * ``cut``: the intersections C_i of the simplex edges with M_y = M_y(state) (Fig. 6(c));
    * ``polygon``: the force polygon (hull of the cuts, Fig. 6(d)), ordered, with ``cut`` its C number;
    * ``facet`` 1..6: hyperplane shifting, normal (``w_fx, w_fz, w_my``), offset ``b`` (eq (5)),
      distance ``d_N`` of the state point to the restricted line alpha'_i (eq (10)) and
      ``redundant`` (alpha'_i does not touch the force polygon: an "invalid constraint");
    * ``state``: the state point, the FMI by method I (``fmi_method1_N``) and II (``fmi_method2_N``),
      the MMI by both, the tensions ``t1_N..t3_N`` and whether the point is in the AWS.
    """
    lo, hi = robot.tension_min_N, robot.tension_max_N
    A = robot.structure_matrix()
    q = robot.state_point() + 0.0  # + 0.0: no negative zeros in the table
    verts = ws.aws_vertices(A, lo, hi)
    hull = ws.aws_hull(A, lo, hi)
    facets = ws.hyperplane_shifting(A, lo, hi)
    rows = []
    alpha = ws.tension_combinations(A.shape[-1]).astype(int)
    for k, v in enumerate(verts):
        choice = "".join("+" if a else "-" for a in alpha[k])
        rows.append({"element": "vertex", "index": k + 1, "fx_N": v[0], "fz_N": v[1], "my_Nm": v[2], "choice": choice})
    if hull is not None:
        normals, offsets = ws.hull_facets(hull)
        for f, idx in enumerate(face_polygons(verts, normals, offsets)):
            alpha_i = int(np.argmax(facets.normal @ normals[f])) + 1  # the hyperplane-shifting facet it lies on
            for c, i in enumerate(idx):
                rows.append({"element": "face", "index": f + 1, "corner": c, "vertex": int(i) + 1, "facet": alpha_i,
                             "fx_N": verts[i, 0], "fz_N": verts[i, 1], "my_Nm": verts[i, 2]})
        for s, simplex in enumerate(hull.simplices):
            for c, i in enumerate(simplex):
                rows.append({"element": "simplex", "index": s + 1, "corner": c, "vertex": int(i) + 1,
                             "fx_N": verts[i, 0], "fz_N": verts[i, 1], "my_Nm": verts[i, 2]})
        # Fig. 6(c): translate so that the state moment is 0, cut the simplex edges (sec. 3.2)
        scale = float(np.max(np.abs(verts))) or 1.0
        shifted = (verts - np.array([0.0, 0.0, q[2]])) / scale
        cuts = ws.simplex_cut(shifted, 2, hull.simplices) * scale
        for c, p in enumerate(cuts):
            rows.append({"element": "cut", "index": c + 1, "fx_N": p[0], "fz_N": p[1], "my_Nm": q[2]})
        polygon = _polygon_order(cuts)
        for c, i in enumerate(polygon):
            rows.append({"element": "polygon", "index": c + 1, "cut": int(i) + 1,
                         "fx_N": cuts[i, 0], "fz_N": cuts[i, 1], "my_Nm": q[2]})
    else:  # flat AWS (singular pose): no faces, no section
        polygon, cuts = np.array([], dtype=int), np.empty((0, 2))
    slack = ws.facet_slack(facets, q)
    wf = np.linalg.norm(facets.normal[:, :2], axis=-1)
    b_m = facets.offset - facets.normal[:, 2] * q[2]  # eq (10): b - w_M M_e
    for i in range(len(facets.offset)):
        touches = len(polygon) > 0 and np.min(b_m[i] - cuts[polygon] @ facets.normal[i, :2]) <= 1e-9 * max(1.0, abs(b_m[i]))
        rows.append({"element": "facet", "index": i + 1, "w_fx": facets.normal[i, 0], "w_fz": facets.normal[i, 1],
                     "w_my": facets.normal[i, 2], "b": facets.offset[i], "b_M": b_m[i],
                     "d_N": slack[i] / wf[i] if wf[i] > ws.PARALLEL_TOL else np.inf, "redundant": not touches})
    m2 = robot.indices()
    m1 = ws.margin_indices_method1(A, q, lo, hi, n_force=2)
    t = solve_batched(A, q, np.asarray(m2.singular))
    rows.append({"element": "state", "index": 1, "fx_N": q[0], "fz_N": q[1], "my_Nm": q[2],
                 "fmi_method1_N": float(m1.fmi), "fmi_method2_N": float(m2.fmi), "mmi_method1_Nm": float(m1.mmi),
                 "mmi_method2_Nm": float(m2.mmi), "feasible": bool(m2.feasible), "margin": float(m2.margin),
                 "t1_N": t[0], "t2_N": t[1], "t3_N": t[2]})
    frame = pd.DataFrame(rows, columns=PLANAR_COLUMNS)
    for col in ("index", "corner", "vertex", "facet", "cut"):
        frame[col] = frame[col].astype("Int64")
    frame["redundant"] = frame["redundant"].astype("boolean")
    frame["feasible"] = frame["feasible"].astype("boolean")
    frame["element"] = frame["element"].astype("string")
    frame["choice"] = frame["choice"].astype("string")
    return frame


PLANAR_COLUMNS = [
    "element", "index", "corner", "vertex", "facet", "cut", "fx_N", "fz_N", "my_Nm", "choice",
    "w_fx", "w_fz", "w_my", "b", "b_M", "d_N", "redundant",
    "fmi_method1_N", "fmi_method2_N", "mmi_method1_Nm", "mmi_method2_Nm", "feasible", "margin", "t1_N", "t2_N", "t3_N",
]  # fmt: skip


def _polygon_order(points: np.ndarray) -> np.ndarray:
    """Indices of the 2-D hull vertices of ``points`` in counter-clockwise order."""
    from scipy.spatial import ConvexHull, QhullError

    try:
        return ConvexHull(points).vertices  # counter-clockwise in 2-D
    except (QhullError, ValueError):
        return np.array([], dtype=int)


# --------------------------------------------------------------------------- geometry fit (Table A1)


def _fit_inputs(model, pitch_schedule, fit: GeometryFit, start_geometry=None):
    """Targets, bounds, candidate layouts (only without ``start_geometry``), the base CDFP
    (whose geometry the fit replaces) and the fit's direction grid."""
    layouts = None
    if start_geometry is None:
        layouts = [(float(np.deg2rad(off)), pairing) for off, pairing in fit.layouts]
        offset, pairing = fit.layouts[0]
        start_geometry = dict(zip(FIT_KEYS, fit.starts[0])) | {"anchor_offset_deg": offset, "pairing": pairing}
    base = build_cdfp(model, pitch_schedule, start_geometry)
    theta = grid_rad(fit.theta_step_deg, 360.0, False)
    return fit.targets.statistics, fit.bounds, layouts, base, theta


def _start_rad(start: Sequence[float]) -> tuple[float, ...]:
    r1, r2, d, p1, p2 = (float(v) for v in start)
    return (r1, r2, d, float(np.deg2rad(p1)), float(np.deg2rad(p2)))


def geometry_fit_tables(
    model: dict, pitch_schedule: dict, constraints: dict, fit: GeometryFit, maps: MapGrid
) -> tuple[pd.DataFrame, pd.DataFrame]:
    """Reconstruct Table A1: fit (r1, r2, distance, phi1, phi2) for every candidate layout
    ``(anchor_offset, pairing)`` of ``fit.layouts`` from every start of ``fit.starts``
    to the sec. 4.1 / 5 statistics (:func:`fastcdpr.papers.cdfp.mechanism.fit_geometry`), within the
    Appendix constraints.

    Returns (candidates, residuals). ``candidates``: one row per (layout, start) with the
    geometry, the cost 0.5 sum r^2, the map evaluations, the Appendix check
    (``satisfies_constraints``, ``violations``) and ``best`` (lowest cost among those that
    satisfy the constraints). ``residuals``: for the best geometry, each statistic: the
    target, ours on the fit grid and on the full map grid of ``maps``, and the relative
    residuals (the weak-direction term is the FMI gap at the target direction, in units of the
    target minimum FMI; the weakest direction is reduced to [0, 60] deg by the D3 symmetry)."""
    zmax = float(np.deg2rad(maps.zenith_max_deg))
    zenith = grid_rad(fit.zenith_step_deg, maps.zenith_max_deg, True)
    targets, bounds, layouts, base, theta = _fit_inputs(model, pitch_schedule, fit)
    rows = []
    for li, layout in enumerate(layouts):
        for si, start in enumerate(progress(fit.starts, f"fit layout {li + 1}/{len(layouts)}", every=1)):
            res = fit_geometry(base, targets, bounds, [layout], [_start_rad(start)], theta, zenith, zmax, fit.max_nfev)
            geom = geometry_to_config(res.geometry)
            errors = cdfp_geometry_errors(geom, constraints, "fit")
            s1, s2 = res.geometry.min_spacing()
            rows.append({"layout": li + 1, "start": si + 1, **{k: geom[k] for k in GEOMETRY_KEYS if k != "pairing"},
                         "pairing": pairing_text(geom["pairing"]), "cost": res.cost, "map_evaluations": res.nfev,
                         "outlet_spacing_m": s1, "anchor_spacing_m": s2,
                         "satisfies_constraints": not errors, "violations": "; ".join(errors)})
    cand = pd.DataFrame(rows)
    ok = cand[cand["satisfies_constraints"]]
    if ok.empty:
        raise ValueError("no fitted geometry satisfies the Appendix constraints:\n" + "\n".join(cand["violations"]))
    cand["best"] = cand.index == idxmin(ok["cost"])
    best = geometry_from_fit(cand)
    cd = build_cdfp(model, pitch_schedule, best)
    on_fit = cdfp_statistics(cd, theta, zenith, targets.weak_theta, zmax)
    full_theta = grid_rad(maps.theta_step_deg, 360.0, False)
    full_zenith = grid_rad(maps.zenith_step_deg, maps.zenith_max_deg, True)
    on_map = cdfp_statistics(cd, full_theta, full_zenith, targets.weak_theta, zmax)
    return cand, residual_table(on_fit, on_map, fit.targets)


STAT_UNITS = {"fmi_max_mg": "mg", "mmi_max_mgr": "mgr", "fmi_mean_50_mg": "mg", "fmi_min_50_mg": "mg",
              "fmi_std_50_mg": "mg", "mmi_mean_50_mgr": "mgr", "mmi_min_50_mgr": "mgr", "mmi_std_50_mgr": "mgr",
              "min_tension_N": "N"}  # fmt: skip


def residual_table(on_fit: dict, on_map: dict, targets: FitTargets) -> pd.DataFrame:
    """Paper vs ours for each fitted statistic (:data:`STAT_NAMES`) and the weak-direction
    term, on the fit grid and the full map grid; ``residual_*`` = (ours - paper) / paper."""
    rows = []
    for k in STAT_NAMES:
        paper = getattr(targets, k)
        rows.append({"statistic": k, "unit": STAT_UNITS[k], "paper": paper, "ours_fit_grid": on_fit[k],
                     "ours_map": on_map[k], "residual_fit_grid": (on_fit[k] - paper) / paper,
                     "residual_map": (on_map[k] - paper) / paper})
    fmin = targets.fmi_min_50_mg
    rows.append({"statistic": "weak_direction_gap", "unit": "mg", "paper": 0.0,
                 "ours_fit_grid": on_fit["weak_gap_mg"], "ours_map": on_map["weak_gap_mg"],
                 "residual_fit_grid": on_fit["weak_gap_mg"] / fmin, "residual_map": on_map["weak_gap_mg"] / fmin})
    rows.append({"statistic": "weakest_theta_deg", "unit": "deg", "paper": targets.weak_theta_deg,
                 "ours_fit_grid": fundamental_direction(np.rad2deg(on_fit["weakest_theta"])),
                 "ours_map": fundamental_direction(np.rad2deg(on_map["weakest_theta"])), "residual_fit_grid": np.nan,
                 "residual_map": np.nan})
    return pd.DataFrame(rows)


def fundamental_direction(theta_deg: float) -> float:
    """The image in [0, 60] deg of a direction angle under the D3 symmetry of the layout
    (rotations by 120 deg, mirror lines at multiples of 60 deg)."""
    t = float(np.mod(theta_deg, 120.0))
    return 120.0 - t if t > 60.0 else t


def profile_values(best: float, lo: float, hi: float, points: int, half_width: float | None) -> np.ndarray:
    """``points`` values spanning [lo, hi] (or best +- half_width clipped to it), with the
    best value itself included, sorted."""
    a, b = (lo, hi) if half_width is None else (max(lo, best - half_width), min(hi, best + half_width))
    grid = np.linspace(a, b, points)
    grid = grid[np.abs(grid - best) > 1e-6 * max(b - a, 1e-12)]  # the best replaces a grid point it (nearly) hits
    return np.sort(np.append(grid, best))


def geometry_profile_table(
    model: dict, pitch_schedule: dict, fit: GeometryFit, maps: MapGrid, best: dict
) -> pd.DataFrame:
    """Profiles of the fit cost: for each fitted parameter (lower < upper bound), hold it at
    ``fit.profiles.points`` values (lengths over their bounds, angles within
    +-``angle_half_width_deg`` of the best) and refit the others (``profiles.max_nfev``),
    walking outwards from the best geometry ``best`` with warm starts. A flat profile means a
    parameter the statistics do not pin down. Columns: parameter, value (``unit``), the profile
    cost and its ratio to the best cost, and the refitted geometry."""
    prof = fit.profiles
    zmax = float(np.deg2rad(maps.zenith_max_deg))
    zenith = grid_rad(fit.zenith_step_deg, maps.zenith_max_deg, True)
    targets, bounds, _, base, theta = _fit_inputs(model, pitch_schedule, fit, best)
    layout = (float(np.deg2rad(best["anchor_offset_deg"])), tuple(best["pairing"]))
    x_best = _start_rad([best[k] for k in FIT_KEYS])
    rows = []
    best_cost = None
    for i, name in enumerate(FIT_NAMES):
        lo, hi = getattr(bounds, name)
        if lo == hi:
            continue
        angle = name.startswith("phi")
        half = float(np.deg2rad(prof.angle_half_width_deg)) if angle else None
        values = profile_values(x_best[i], lo, hi, prof.points, half)
        k0 = int(np.argmin(np.abs(values - x_best[i])))
        results = {}  # value -> (cost, refitted geometry)

        def refit(v, start, name=name):
            fixed = replace(bounds, **{name: (float(v), float(v))})
            res = fit_geometry(base, targets, fixed, [layout], [start], theta, zenith, zmax, prof.max_nfev)
            g = res.geometry
            results[float(v)] = (res.cost, g)
            return [g.r1, g.r2, g.distance, g.phi1, g.phi2]

        at_best = refit(values[k0], list(x_best))
        for branch in (values[k0 + 1 :], values[k0 - 1 :: -1] if k0 > 0 else values[:0]):  # outwards, warm starts
            start = list(at_best)
            for v in progress(branch, f"profile {name}", every=max(1, len(branch))):
                start[i] = float(v)
                start = refit(v, start)
        for v in values:
            cost, g = results[float(v)]
            geom = geometry_to_config(g)
            rows.append({"parameter": FIT_KEYS[i], "value": float(np.rad2deg(v)) if angle else float(v),
                         "unit": "deg" if angle else "m", "cost": cost, **{k: geom[k] for k in FIT_KEYS},
                         "is_best": bool(np.isclose(v, x_best[i], rtol=0, atol=1e-12))})
        best_cost = results[float(values[k0])][0] if best_cost is None else min(best_cost, results[float(values[k0])][0])
    frame = pd.DataFrame(rows)
    frame["cost_ratio"] = frame["cost"] / best_cost
    return frame


# --------------------------------------------------------------------------- FMI / MMI maps (Fig. 9)


def pose_grid_deg(maps: MapGrid) -> tuple[np.ndarray, np.ndarray]:
    """Direction angles 0..<360 and zenith angles 0..zenith_max inclusive (deg) of ``maps``."""
    return grid_deg(maps.theta_step_deg, 360.0, False), grid_deg(maps.zenith_step_deg, maps.zenith_max_deg, True)


def grid_deg(step: float, stop: float, endpoint: bool) -> np.ndarray:
    """0, step, ... (< stop, or <= stop with ``endpoint``) in exact multiples of step (deg);
    the same points as :func:`fastcdpr.papers.cdfp.mechanism.grid_rad`."""
    n = int(round(stop / step)) + (1 if endpoint else 0)
    return np.arange(n) * float(step)


def margins_table(
    cdfp: CDFP, theta_deg: np.ndarray, zenith_deg: np.ndarray, branches: int = 0, extra_wrench: np.ndarray | None = None
) -> pd.DataFrame:
    """FMI and MMI by method II (sec. 3.3) on the grid ``theta_deg`` x ``zenith_deg``, one
    row per pose (theta varying slowest).

    ``extra_wrench`` (len(theta), len(zenith), 6), or None: the wrench of the ``branches``
    auxiliary branches on the end effector (base frame, about P; N, N m), which shifts the
    state point (sec. 3.4). ``feasible`` is False where the state point is outside the AWS or
    the structure matrix is singular; ``margin`` is the signed eq (8) margin (unit-normal
    wrench distance, N and N m mixed; negative outside) and the FMI/MMI are then signed too.
    ``min_tension_kN`` is the smallest of the unique six tensions (NaN where singular)."""
    td, zd = np.meshgrid(np.asarray(theta_deg, float), np.asarray(zenith_deg, float), indexing="ij")
    th, ze = np.deg2rad(td), np.deg2rad(zd)
    A, q = cdfp_statics(cdfp, th, ze, extra_wrench=extra_wrench)[:2]
    ind = ws.margin_indices(A, q, cdfp.tension_min_N, cdfp.tension_max_N, n_force=3)
    return _margin_frame(cdfp, td, zd, branches, "II", ind, _min_tension(A, q, ind.singular))


def method1_table(
    cdfp: CDFP, theta_deg: np.ndarray, zenith_deg: np.ndarray, branches: int = 0, extra_wrench: np.ndarray | None = None
) -> pd.DataFrame:
    """The same columns as :func:`margins_table` by method I (sec. 3.2: Qhull and step-by-step
    cross-sections, membership by the vertex test of eq (6)), pose by pose (slow)."""
    td, zd = np.meshgrid(np.asarray(theta_deg, float), np.asarray(zenith_deg, float), indexing="ij")
    th, ze = np.deg2rad(td), np.deg2rad(zd)
    A, q = cdfp_statics(cdfp, th, ze, extra_wrench=extra_wrench)[:2]
    fields = {k: np.empty(th.shape) for k in ("fmi", "mmi", "margin")}
    feas, sing = np.empty(th.shape, bool), np.empty(th.shape, bool)
    for idx in progress(list(np.ndindex(th.shape)), "method I", every=max(1, th.size // 4)):
        r = ws.margin_indices_method1(A[idx], q[idx], cdfp.tension_min_N, cdfp.tension_max_N)
        fields["fmi"][idx], fields["mmi"][idx], fields["margin"][idx] = r.fmi, r.mmi, r.margin
        feas[idx], sing[idx] = r.feasible, r.singular
    ind = ws.MarginIndices(fields["fmi"], fields["mmi"], feas, fields["margin"], sing)
    return _margin_frame(cdfp, td, zd, branches, "I", ind, _min_tension(A, q, sing))


def _min_tension(A, q, singular):
    return solve_batched(A, q, singular).min(axis=-1)


def _margin_frame(cdfp, theta_deg, zenith_deg, branches, method, ind, t_min):
    n = theta_deg.size
    return pd.DataFrame(
        {
            "theta_deg": theta_deg.ravel(),
            "zenith_deg": zenith_deg.ravel(),
            "branches": np.full(n, int(branches)),
            "method": pd.array(np.full(n, method), dtype="string"),
            "fmi_mg": (ind.fmi / cdfp.weight_N).ravel(),
            "mmi_mgr": (ind.mmi / cdfp.moment_unit_Nm).ravel(),
            "fmi_kN": (ind.fmi / 1e3).ravel(),
            "mmi_kNm": (ind.mmi / 1e3).ravel(),
            "feasible": np.asarray(ind.feasible, bool).ravel(),
            "singular": np.asarray(ind.singular, bool).ravel(),
            "margin": np.asarray(ind.margin, float).ravel(),
            "min_tension_kN": (t_min / 1e3).ravel(),
        }
    )


def subgrid_deg(theta_deg: np.ndarray, zenith_deg: np.ndarray, theta_step: float, zenith_step: float):
    """The poses of the grid on multiples of the coarser steps (deg)."""
    on = lambda v, s: np.isclose(np.mod(v + s / 2, s) - s / 2, 0.0, atol=1e-9)  # noqa: E731
    return theta_deg[on(theta_deg, theta_step)], zenith_deg[on(zenith_deg, zenith_step)]


def margins_study(cdfp: CDFP, maps: MapGrid) -> pd.DataFrame:
    """Fig. 9 without auxiliary branch: method II on the full grid of ``maps`` and method I on
    its sub-grid ``maps.method1_theta_step_deg`` x ``maps.method1_zenith_step_deg``."""
    theta, zenith = pose_grid_deg(maps)
    frame = margins_table(cdfp, theta, zenith)
    t1, z1 = subgrid_deg(theta, zenith, maps.method1_theta_step_deg, maps.method1_zenith_step_deg)
    return pd.concat([frame, method1_table(cdfp, t1, z1)], ignore_index=True)


def zenith_statistics(frame: pd.DataFrame, zenith_deg: float, branches: int = 0, method: str = "II") -> dict:
    """Mean, min, population std of FMI (mg) and MMI (mgr) over direction at one zenith."""
    f = frame[(frame["branches"] == branches) & (frame["method"] == method) & np.isclose(frame["zenith_deg"], zenith_deg)]
    return {"fmi_mean": f["fmi_mg"].mean(), "fmi_min": f["fmi_mg"].min(), "fmi_std": f["fmi_mg"].std(ddof=0),
            "mmi_mean": f["mmi_mgr"].mean(), "mmi_min": f["mmi_mgr"].min(), "mmi_std": f["mmi_mgr"].std(ddof=0),
            "n": len(f)}  # fmt: skip


# --------------------------------------------------------------------------- hulls (Fig. 10)


HULL_COLUMNS = ["space", "element", "index", "corner", "x", "y", "z", "radius", "unit"]


def hulls_table(cdfp: CDFP, theta_deg: float, zenith_deg: float, extra_wrench=None) -> pd.DataFrame:
    """Fig. 10 at one pose: the force hull (moments held at the state moment) and the moment
    hull (forces held) by method I, in kN / kN m.

    ``space`` force / moment; ``element``: ``point`` (the section points of method I),
    ``face`` (each facet's points in order, ``corner``), ``state`` (the state point),
    ``sphere`` (centre and ``radius`` of the inscribed sphere, method I), ``sphere_method2``
    (the radius by method II), ``tangent`` (the tangent point = state + radius x weakest
    direction, method II's binding facet)."""
    th, ze = np.deg2rad(theta_deg), np.deg2rad(zenith_deg)
    A, q = cdfp_statics(cdfp, th, ze, extra_wrench=extra_wrench)[:2]
    lo, hi = cdfp.tension_min_N, cdfp.tension_max_N
    facets = ws.hyperplane_shifting(A, lo, hi)
    rows = []
    for space, free, unit in (("force", [0, 1, 2], "kN"), ("moment", [3, 4, 5], "kNm")):
        cs = ws.cross_section_method1(A, q, lo, hi, free)
        r2 = float(ws.section_radius(facets, q, free))
        pts = cs.points / 1e3
        for k, p in enumerate(pts):
            rows.append({"space": space, "element": "point", "index": k, "x": p[0], "y": p[1], "z": p[2], "unit": unit})
        if cs.hull is not None:
            normals, offsets = ws.hull_facets(cs.hull)
            for f, idx in enumerate(face_polygons(cs.points, normals, offsets)):
                for c, i in enumerate(idx):
                    p = pts[i]
                    rows.append({"space": space, "element": "face", "index": f, "corner": c, "x": p[0], "y": p[1],
                                 "z": p[2], "unit": unit})
        s = q[free] / 1e3
        rows.append({"space": space, "element": "state", "index": 0, "x": s[0], "y": s[1], "z": s[2], "unit": unit})
        rows.append({"space": space, "element": "sphere", "index": 0, "x": s[0], "y": s[1], "z": s[2],
                     "radius": cs.radius / 1e3, "unit": unit})
        rows.append({"space": space, "element": "sphere_method2", "index": 0, "x": s[0], "y": s[1], "z": s[2],
                     "radius": r2 / 1e3, "unit": unit})
        d = ws.weakest_direction(facets, q, free)
        t = s + r2 / 1e3 * d
        rows.append({"space": space, "element": "tangent", "index": 0, "x": t[0], "y": t[1], "z": t[2],
                     "radius": r2 / 1e3, "unit": unit})
    frame = pd.DataFrame(rows, columns=HULL_COLUMNS)
    frame["index"] = frame["index"].astype("Int64")
    frame["corner"] = frame["corner"].astype("Int64")
    for col in ("space", "element", "unit"):
        frame[col] = frame[col].astype("string")
    return frame


def aws_summary_table(cdfp: CDFP, theta_deg: float, zenith_deg: float) -> pd.DataFrame:
    """Sec. 3.1 at one pose: the six-cable AWS by the convex hull method (Qhull on the 2^6
    nodes) and by hyperplane shifting; the counts and the largest mismatch of the facets."""
    th, ze = np.deg2rad(theta_deg), np.deg2rad(zenith_deg)
    A = cdfp_statics(cdfp, th, ze).A
    lo, hi = cdfp.tension_min_N, cdfp.tension_max_N
    nodes = ws.aws_vertices(A, lo, hi)
    hull = ws.aws_hull(A, lo, hi)
    facets = ws.hyperplane_shifting(A, lo, hi)
    n_q, o_q = ws.hull_facets(hull)
    # every Qhull facet matches a shifting facet (normal and offset)
    mismatch = 0.0
    for n, o in zip(n_q, o_q):
        err = np.abs(facets.normal - n).max(axis=-1) + np.abs(facets.offset - o) / cdfp.tension_max_N
        mismatch = max(mismatch, float(err.min()))
    return pd.DataFrame([{
        "theta_deg": float(theta_deg), "zenith_deg": float(zenith_deg), "nodes": len(nodes),
        "hull_vertices": len(hull.vertices), "hull_facets": len(n_q), "shifting_facets": int(facets.valid.sum()),
        "facet_mismatch": mismatch,
    }])  # fmt: skip


# --------------------------------------------------------------------------- timings (sec. 4.3)


def timing_table(cdfp: CDFP, poses_deg: Sequence[Sequence[float]], maps: MapGrid, repeats: int) -> pd.DataFrame:
    """Wall time per pose (median of ``repeats``) of FMI + MMI without auxiliary branch:
    method I (one pose), method II one pose per call, and method II batched over the map grid
    of ``maps`` (total / poses). Run to run these vary: keep them out of compared tables."""
    rows = []
    lo, hi = cdfp.tension_min_N, cdfp.tension_max_N
    for theta_deg, zenith_deg in poses_deg:
        A, q = cdfp_statics(cdfp, np.deg2rad(theta_deg), np.deg2rad(zenith_deg))[:2]
        for method, call, inner in (
            ("I", lambda: ws.margin_indices_method1(A, q, lo, hi), 1),
            ("II", lambda: ws.margin_indices(A, q, lo, hi), 200),
        ):
            rows.append({"method": method, "variant": "one pose per call", "theta_deg": theta_deg,
                         "zenith_deg": zenith_deg, "seconds_per_pose": median_time(call, repeats, inner)})
    theta, zenith = pose_grid_deg(maps)
    n = theta.size * zenith.size
    rows.append({"method": "II", "variant": f"batched over the {theta.size} x {zenith.size} map", "theta_deg": np.nan,
                 "zenith_deg": np.nan,
                 "seconds_per_pose": median_time(lambda: margins_table(cdfp, theta, zenith), repeats, 1) / n})
    return pd.DataFrame(rows)


PAPER_TIMINGS = [  # sec. 4.3 (MATLAB fmincon, i7-12700F): solving the auxiliary force(s) per pose
    ("II", 1, 0.014), ("II", 3, 0.032), ("I", 1, 0.97), ("I", 3, 10.6),
]  # fmt: skip


def timing_markdown(frame: pd.DataFrame) -> str:
    """The timing comparison as Markdown (results/cdfp/timings.md)."""
    lines = [
        "# cdfp: method I vs method II per pose (sec. 4.3)",
        "",
        "Ours: FMI + MMI of one pose without auxiliary branch (Python, this machine; varies run to run).",
        "The paper's: solving the auxiliary force(s) per pose with MATLAB fmincon (i7-12700F), which",
        "evaluates the indices many times; the branch optimisation is a later issue.",
        "",
        "| method | what | pose (deg) | ours per pose | paper per pose |",
        "|---|---|---|---|---|",
    ]
    paper = {("I", 1): "0.97 s (1 branch)", ("I", 3): "10.6 s (3 branches)",
             ("II", 1): "14 ms (1 branch)", ("II", 3): "32 ms (3 branches)"}  # fmt: skip
    for r in frame.itertuples():
        pose = "" if np.isnan(r.theta_deg) else f"{r.theta_deg:g}, {r.zenith_deg:g}"
        p = f"{paper[(r.method, 1)]}; {paper[(r.method, 3)]}"
        lines.append(f"| {r.method} | {r.variant} | {pose} | {_fmt_seconds(r.seconds_per_pose)} | {p} |")
    one = frame[frame["variant"] == "one pose per call"].groupby("method")["seconds_per_pose"].median()
    if {"I", "II"} <= set(one.index):
        lines += ["", f"Method I / method II (one pose per call, median over poses): {one['I'] / one['II']:.0f}x "
                  f"(paper: {0.97 / 0.014:.0f}x with one branch, {10.6 / 0.032:.0f}x with three)."]
    return "\n".join(lines) + "\n"


def _fmt_seconds(s: float) -> str:
    if s >= 1:
        return f"{s:.3g} s"
    if s >= 1e-3:
        return f"{s * 1e3:.3g} ms"
    return f"{s * 1e6:.3g} us"

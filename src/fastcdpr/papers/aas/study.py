"""Tables of the aas study (the aas paper): the six-tower FAST CDPR solved
by the iteration method and by the approximately analytical solution (AAS).

Every function takes the typed settings of :mod:`.settings` (built once from the config) or
arrays and returns a tidy
``pandas.DataFrame``; forces are the lower-end cable tensions ``|F|`` in kN unless the column
says otherwise, relative errors ``(AAS - iteration) / iteration`` in percent. Wall times are
kept apart (:func:`timings_table`) because they vary from run to run.
"""

import dataclasses
import math

import numpy as np
import pandas as pd

from scipy.optimize import root

from fastcdpr.core import ties
from fastcdpr.core.cables.catenary import solve_catenary_plane
from fastcdpr.core.cables.straight import cable_geometry
from fastcdpr.core.catenary_settings import CatenarySolverSettings
from fastcdpr.papers.aas.mechanism import SixTowerCDPR, attitude_towards_point, fit_attitude_factor, zenith_angle
from fastcdpr.core.robots.catenary_solvers import (
    DOWN,
    aas_coefficients,
    iteration_residual,
    moment_scale,
    solve_aas,
    solve_iteration,
    straight_cable_initial_guess,
)
from fastcdpr.core.robots.model import Poses
from fastcdpr.core.timing import median_time
from fastcdpr.papers.aas.settings import AttitudeFit, ForceVsLength, Linearity, PointCases, Trajectories

CABLES = np.arange(1, 7)
METHODS = ("iteration", "aas")


def solve_both(mech: SixTowerCDPR, positions, rotations, solver: CatenarySolverSettings):
    """Iteration and AAS solutions at the poses (batched), on the mechanism's robot."""
    poses = Poses(np.asarray(positions, dtype=float), np.asarray(rotations, dtype=float))
    it = solve_iteration(mech.robot, poses, **solver.iteration_kwargs)
    aas = solve_aas(mech.robot, poses, **solver.aas_kwargs)
    if not np.all(aas.valid):
        raise ValueError("AAS gives a pushing cable (F_l <= 0) at some pose")
    return it, aas


def tilt_deg(mech: SixTowerCDPR, positions, factor: float) -> np.ndarray:
    """Tilt of the cabin axis (deg) under the attitude rule: factor x zenith angle seen from
    the centre of curvature."""
    return np.degrees(factor * zenith_angle(np.asarray(positions, dtype=float), mech.curvature_centre))


# ---------------------------------------------------------------- attitude fit (Table 3)


def attitude_fit_table(mech: SixTowerCDPR, position, attitude: AttitudeFit, length_factors) -> pd.DataFrame:
    """Least-squares fit of the attitude factor to each row of the paper's Table 3
    (``attitude.table3_kN[method]``, six forces in kN at ``position``), solving with that
    row's method. One row per (fit_data, cable) with the fitted forces and residuals; ``used``
    marks the fit named by ``attitude.fit_to``, whose factor the rest of the study uses."""
    rows = []
    for method in METHODS:
        ref = np.asarray(attitude.table3_kN[method], dtype=float) * 1e3
        fit = fit_attitude_factor(
            mech, position, ref, method=method, factor0=attitude.initial_factor, length_factors=tuple(length_factors)
        )
        for i, cable in enumerate(CABLES):
            rows.append(
                {
                    "fit_data": method,
                    "used": method == attitude.fit_to,
                    "factor": fit.factor,
                    "factor_std": fit.factor_std,
                    "tilt_deg": float(tilt_deg(mech, position, fit.factor)),
                    "rms_residual_N": fit.rms,
                    "cable": int(cable),
                    "paper_force_kN": ref[i] / 1e3,
                    "fitted_force_kN": (ref[i] + fit.residual[i]) / 1e3,
                    "residual_N": fit.residual[i],
                    "relative_residual_pct": 100.0 * fit.relative_residual[i],
                }
            )
    return pd.DataFrame(rows)


def fitted_factor(fit: pd.DataFrame) -> float:
    """The attitude factor the study uses (the ``used`` fit of :func:`attitude_fit_table`)."""
    values = fit.loc[fit["used"], "factor"].unique()
    if values.size != 1:
        raise ValueError(f"attitude fit table must hold exactly one used factor, found {values.tolist()}")
    return float(values[0])


# ---------------------------------------------------------------- Tables 2-3 (point cases)


def _long_rows(base: dict, it, aas) -> list[dict]:
    """Tidy rows (cable x method) of one pose's two solutions."""
    rows = []
    for method, sol in (("iteration", it), ("aas", aas)):
        fl = np.hypot(sol.force[..., 0], sol.force[..., 1])
        for i, cable in enumerate(CABLES):
            rows.append(
                {
                    **base,
                    "cable": int(cable),
                    "method": method,
                    "force_kN": sol.tension[i] / 1e3,
                    "horizontal_force_kN": fl[i] / 1e3,
                    "vertical_force_kN": sol.force[i, 2] / 1e3,
                }
            )
    return rows


def point_cases(mech: SixTowerCDPR, poses: PointCases, factor: float) -> list[dict]:
    """The point cases of sec. 4 (1)-(2): name, mechanism, position, attitude label, rotation.

    ``K1`` (Table 2; the attitude rule is level there), ``K1_exact_pi`` (the same with exact
    pi, for the symmetry claim), ``K2_level`` and ``K2_fitted`` (Table 3 with a level cabin and
    with the fitted attitude rule)."""
    k1, k2 = poses.k1, poses.k2
    exact = dataclasses.replace(mech, pi_value=math.pi)
    centre = mech.curvature_centre
    return [
        {"case": "K1", "mech": mech, "position": k1, "attitude": "fitted", "rotation": attitude_towards_point(k1, centre, factor), "factor": factor},
        {"case": "K1_exact_pi", "mech": exact, "position": k1, "attitude": "fitted", "rotation": attitude_towards_point(k1, centre, factor), "factor": factor},
        {"case": "K2_level", "mech": mech, "position": k2, "attitude": "level", "rotation": np.eye(3), "factor": 0.0},
        {"case": "K2_fitted", "mech": mech, "position": k2, "attitude": "fitted", "rotation": attitude_towards_point(k2, centre, factor), "factor": factor},
    ]


def point_cases_table(mech: SixTowerCDPR, poses: PointCases, factor: float, solver: CatenarySolverSettings) -> pd.DataFrame:
    """Tables 2-3: forces at the lower ends of the six cables by both methods at each point
    case of :func:`point_cases`; one row per (case, cable, method). ``newton_steps`` is the
    iteration method's step count (missing for AAS)."""
    rows = []
    for c in point_cases(mech, poses, factor):
        it, aas = solve_both(c["mech"], c["position"], c["rotation"], solver)
        x, y, z = c["position"]
        base = {
            "case": c["case"],
            "attitude": c["attitude"],
            "pi_value": c["mech"].pi_value,
            "x_m": x,
            "y_m": y,
            "z_m": z,
            "tilt_deg": float(tilt_deg(mech, c["position"], c["factor"])),
        }
        part = _long_rows(base, it, aas)
        for r in part:
            r["newton_steps"] = int(it.iterations) if r["method"] == "iteration" else None
        rows += part
    frame = pd.DataFrame(rows)
    frame["newton_steps"] = frame["newton_steps"].astype("Int64")
    return frame


def relative_errors(frame: pd.DataFrame, keys=("case", "cable")) -> pd.DataFrame:
    """Iteration and AAS forces side by side with ``relative_error_pct`` = 100 (AAS -
    iteration) / iteration, one row per ``keys`` (from a point-case or trajectory table)."""
    keys = list(keys)
    wide = frame.pivot_table(index=keys, columns="method", values="force_kN", aggfunc="first").reset_index()
    wide.columns.name = None
    wide = wide.rename(columns={"iteration": "iteration_kN", "aas": "aas_kN"})
    wide["relative_error_pct"] = 100.0 * (wide["aas_kN"] - wide["iteration_kN"]) / wide["iteration_kN"]
    return wide


# ---------------------------------------------------------------- Tables 4-5 (trajectories)


def trajectory_poses(trajectories: Trajectories) -> dict[str, tuple[np.ndarray, np.ndarray]]:
    """Node positions (n, 3) m and distance travelled (n,) m of the line G1 -> G2 and of the
    circular arc, ``trajectories.nodes`` evenly spaced nodes each (sec. 4 cases (3)-(4))."""
    n = trajectories.nodes
    u = np.linspace(0.0, 1.0, n)
    a, b = trajectories.line_start, trajectories.line_end
    line_pos = a + u[:, None] * (b - a)
    ang0, ang1 = np.radians(trajectories.circle_start_deg), np.radians(trajectories.circle_end_deg)
    ang = ang0 + u * (ang1 - ang0)
    r = trajectories.circle_radius
    circ_pos = trajectories.circle_centre + np.stack([r * np.cos(ang), r * np.sin(ang), np.zeros(n)], axis=-1)
    return {
        "line": (line_pos, u * np.linalg.norm(b - a)),
        "circle": (circ_pos, u * r * abs(ang1 - ang0)),
    }


def trajectories_table(mech: SixTowerCDPR, trajectories: Trajectories, factor: float,
                       solver: CatenarySolverSettings) -> pd.DataFrame:
    """Tables 4-5 / Figs. 9-10: forces of the six cables along each trajectory by both
    methods, with the fitted attitude rule and (for comparison) a level cabin; one row per
    (case, attitude, node, cable, method)."""
    frames = []
    for case, (pos, dist) in trajectory_poses(trajectories).items():
        for attitude, f in (("fitted", factor), ("level", 0.0)):
            rot = attitude_towards_point(pos, mech.curvature_centre, f)
            it, aas = solve_both(mech, pos, rot, solver)
            n = pos.shape[0]
            for method, sol in (("iteration", it), ("aas", aas)):
                frames.append(
                    pd.DataFrame(
                        {
                            "case": case,
                            "attitude": attitude,
                            "node": np.repeat(np.arange(n), 6),
                            "distance_m": np.repeat(dist, 6),
                            "x_m": np.repeat(pos[:, 0], 6),
                            "y_m": np.repeat(pos[:, 1], 6),
                            "z_m": np.repeat(pos[:, 2], 6),
                            "tilt_deg": np.repeat(tilt_deg(mech, pos, f), 6),
                            "cable": np.tile(CABLES, n),
                            "method": method,
                            "force_kN": sol.tension.reshape(-1) / 1e3,
                        }
                    )
                )
    return pd.concat(frames, ignore_index=True)


def max_relative_errors(trajectories: pd.DataFrame) -> pd.DataFrame:
    """Tables 4-5: the largest |AAS - iteration| / iteration (percent) over the nodes, per
    (case, attitude, cable)."""
    rel = relative_errors(trajectories, keys=("case", "attitude", "node", "cable"))
    rel["abs_relative_error_pct"] = rel["relative_error_pct"].abs()
    return rel.groupby(["case", "attitude", "cable"], as_index=False)["abs_relative_error_pct"].max()


# ---------------------------------------------------------------- wall times (not compared)

FORCE_SCALE = 1e5  # N: unknowns of the generic solve are F / FORCE_SCALE and s_0 in m


def solve_iteration_generic(mech: SixTowerCDPR, position, rotation, solver: CatenarySolverSettings) -> np.ndarray:
    """The iteration method as a general-purpose solver would run it, for timing only: the
    24 equations (14)-(16), (20)-(25) of one pose solved by MINPACK's hybrid method
    (``scipy.optimize.root``, 'hybr') with a finite-difference Jacobian, from the same
    straight-cable start as :func:`~fastcdpr.core.robots.catenary_solvers.solve_iteration`.
    Returns the lower-end tensions (6,) in N; raises if it does not converge."""
    robot, poses = mech.robot, Poses(np.asarray(position, dtype=float), np.asarray(rotation, dtype=float))
    f0, s0 = straight_cable_initial_guess(robot, poses)
    x0 = np.concatenate([f0 / FORCE_SCALE, s0[:, None]], axis=-1).ravel()
    # residuals in units of the tolerances of solve_iteration (converged: all <= 1)
    tol_f = solver.iteration_tol_force_N
    scale = 1.0 / np.r_[np.full(18, solver.iteration_tol_length_m), np.full(3, tol_f), np.full(3, tol_f * moment_scale(robot))]

    equations = iteration_residual(robot, poses)

    def residual(x):
        x = x.reshape(6, 4)
        return equations(x[:, :3] * FORCE_SCALE, x[:, 3]) * scale

    sol = root(residual, x0, method="hybr", options={"xtol": 1e-13})
    if not (np.abs(residual(sol.x)) <= 1.0).all():
        raise RuntimeError(f"generic iteration did not converge at {position}: {sol.message}")
    x = sol.x.reshape(6, 4)
    return np.linalg.norm(x[:, :3] * FORCE_SCALE, axis=-1)





def timings_table(
    mech: SixTowerCDPR, poses: PointCases, trajectories: Trajectories, factor: float, solver: CatenarySolverSettings,
    repeats: int,
) -> pd.DataFrame:
    """Wall times (median of ``repeats`` runs) on this machine of both methods and of the
    iteration method run by a general-purpose solver (``iteration_generic``,
    :func:`solve_iteration_generic`): the point cases K1 and K2 (fitted attitude) one pose at
    a time, and the 101-node trajectories node by node (as the paper solved them) and, for
    our two solvers, as one batch. Varies run to run: never baseline-compared."""
    centre = mech.curvature_centre
    it_kw, aas_kw = solver.iteration_kwargs, solver.aas_kwargs
    jobs = []
    for case, pos in (("K1", poses.k1), ("K2", poses.k2)):
        jobs.append((case, "single", pos[None], attitude_towards_point(pos, centre, factor)[None], False))
    for case, (pos, _) in trajectory_poses(trajectories).items():
        rot = attitude_towards_point(pos, centre, factor)
        jobs.append((case, "node_by_node", pos, rot, False))
        jobs.append((case, "batched", pos, rot, True))
    robot = mech.robot
    solvers = {
        "iteration": lambda p, r: solve_iteration(robot, Poses(p, r), **it_kw),
        "aas": lambda p, r: solve_aas(robot, Poses(p, r), **aas_kw),
        "iteration_generic": lambda p, r: solve_iteration_generic(mech, p, r, solver),
    }
    rows = []
    for case, mode, pos, rot, batched in jobs:
        for method, one in solvers.items():
            if batched and method == "iteration_generic":
                continue  # one pose at a time only
            if batched:
                run = lambda: one(pos, rot)  # noqa: E731
            else:
                run = lambda: [one(pos[k], rot[k]) for k in range(pos.shape[0])]  # noqa: E731
            one(pos[0], rot[0]) if not batched else run()  # warm-up
            rows.append(
                {"case": case, "mode": mode, "poses": int(pos.shape[0]), "method": method, "wall_time_s": median_time(run, repeats), "repeats": repeats}
            )
    return pd.DataFrame(rows)


# ---------------------------------------------------------------- Figs. 5-6 and R^2


def r_squared(x, y) -> np.ndarray:
    """Coefficient of determination of the least-squares line of ``y`` on ``x`` along the last
    axis (= squared Pearson correlation), batched over leading axes."""
    x = np.asarray(x, dtype=float)
    y = np.asarray(y, dtype=float)
    xc = x - x.mean(axis=-1, keepdims=True)
    yc = y - y.mean(axis=-1, keepdims=True)
    sxy = (xc * yc).sum(axis=-1)
    return sxy * sxy / ((xc * xc).sum(axis=-1) * (yc * yc).sum(axis=-1))


def _chords(mech: SixTowerCDPR, position, rotation) -> np.ndarray:
    """Cable chords P_i (..., 6, 3) m of the mechanism's robot, platform point to tower top."""
    robot = mech.robot
    return cable_geometry(robot.frame_points, robot.platform_points, position, rotation).vector


def _horizontal_vertical(mech: SixTowerCDPR, p, factors, solver: CatenarySolverSettings):
    """F_l and F_z (N) of the cables with vectors ``p`` (..., 6, 3) for ``s_0 = factors k``
    (..., 6, n), by the inverse catenary (eqs (14)-(16))."""
    k = np.linalg.norm(p, axis=-1)
    robot = mech.robot
    sol = solve_catenary_plane(np.hypot(p[..., 0], p[..., 1])[..., None], p[..., 2, None], k[..., None] * factors,
                               robot.ea[:, None], robot.weight_per_length[:, None], DOWN, tol=solver.catenary_tol_m,
                               max_iter=solver.max_iter)
    return sol.force[..., 0], sol.force[..., 1], k


def force_vs_length_table(mech: SixTowerCDPR, position, rotation, force_vs_length: ForceVsLength,
                          solver: CatenarySolverSettings) -> pd.DataFrame:
    """Figs. 5-6: F_l and F_z at the lower end of each cable against the unstrained length
    s_0 over ``s0_factor_range`` x k at one pose, with the AAS line F_z = a F_l + b of eq. (19)
    (columns ``aas_a``, ``aas_b_kN``). One row per (cable, sample). F_z is the force applied
    to the cable (negative: downwards)."""
    lo, hi = force_vs_length.s0_factor_range
    factors = np.linspace(lo, hi, force_vs_length.samples)
    p = _chords(mech, np.asarray(position, dtype=float), np.asarray(rotation, dtype=float))
    fl, fz, k = _horizontal_vertical(mech, p, factors, solver)
    a, b = aas_coefficients(mech.robot, Poses(np.asarray(position, dtype=float), np.asarray(rotation, dtype=float)),
                            **solver.aas_kwargs)
    n = factors.size
    return pd.DataFrame(
        {
            "cable": np.repeat(CABLES, n),
            "s0_factor": np.tile(factors, 6),
            "s0_m": (k[:, None] * factors).reshape(-1),
            "chord_m": np.repeat(k, n),
            "horizontal_force_kN": fl.reshape(-1) / 1e3,
            "vertical_force_kN": fz.reshape(-1) / 1e3,
            "aas_a": np.repeat(a, n),
            "aas_b_kN": np.repeat(b, n) / 1e3,
        }
    )


def focal_surface_grid(mech: SixTowerCDPR, linearity: Linearity):
    """Cabin positions (nz, na, 3) on the focal sphere of radius ``focal_radius_m`` about the
    centre of curvature, zenith 0..``zenith_max_deg`` and azimuth 0..360 (exclusive) deg, and
    the zenith and azimuth grids (deg)."""
    zen = np.arange(0.0, linearity.zenith_max_deg + 1e-9, linearity.zenith_step_deg)
    az = np.arange(0.0, 360.0 - 1e-9, linearity.azimuth_step_deg)
    zz, aa = np.meshgrid(np.radians(zen), np.radians(az), indexing="ij")
    r = linearity.focal_radius_m
    pos = mech.curvature_centre + r * np.stack([np.sin(zz) * np.cos(aa), np.sin(zz) * np.sin(aa), -np.cos(zz)], axis=-1)
    return pos, zen, az


def linearity_table(mech: SixTowerCDPR, linearity: Linearity, factor: float, solver: CatenarySolverSettings) -> pd.DataFrame:
    """R^2 of F_z against F_l (s_0 sampled uniformly, ``s0_samples`` values) for every cable at
    every grid position of :func:`focal_surface_grid` (fitted attitude rule), for each named
    range of ``s0_factor_ranges``. One row per (s0_range, zenith, azimuth, cable)."""
    pos, zen, az = focal_surface_grid(mech, linearity)
    rot = attitude_towards_point(pos, mech.curvature_centre, factor)
    p = _chords(mech, pos, rot)
    frames = []
    zz, aa = np.meshgrid(zen, az, indexing="ij")
    for name, (lo, hi) in linearity.s0_factor_ranges.items():
        factors = np.linspace(lo, hi, linearity.s0_samples)
        fl, fz, _ = _horizontal_vertical(mech, p, factors, solver)
        r2 = r_squared(fl, fz)  # (nz, na, 6)
        xc = fl - fl.mean(-1, keepdims=True)
        yc = fz - fz.mean(-1, keepdims=True)
        # 1 - R^2 without cancellation: residual sum of squares over total (of F_z)
        one_minus = ((xc * xc).sum(-1) * (yc * yc).sum(-1) - (xc * yc).sum(-1) ** 2) / ((xc * xc).sum(-1) * (yc * yc).sum(-1))
        frames.append(
            pd.DataFrame(
                {
                    "s0_range": name,
                    "s0_factor_min": lo,
                    "s0_factor_max": hi,
                    "zenith_deg": np.repeat(zz.reshape(-1), 6),
                    "azimuth_deg": np.repeat(aa.reshape(-1), 6),
                    "x_m": np.repeat(pos[..., 0].reshape(-1), 6),
                    "y_m": np.repeat(pos[..., 1].reshape(-1), 6),
                    "z_m": np.repeat(pos[..., 2].reshape(-1), 6),
                    "cable": np.tile(CABLES, zz.size),
                    "r_squared": r2.reshape(-1),
                    "one_minus_r_squared": one_minus.reshape(-1),
                }
            )
        )
    return pd.concat(frames, ignore_index=True)


def linearity_minimum(linearity: pd.DataFrame, s0_range: str) -> pd.Series:
    """The row of the smallest R^2 over the workspace grid for one named s_0 range: the largest
    1 - R^2 (R^2 lies within 1e-6 of 1, too close for a tie rule relative to its scale)."""
    part = linearity[linearity["s0_range"] == s0_range]
    return part.loc[ties.idxmax(part["one_minus_r_squared"])]


# ---------------------------------------------------------------- tables.md


def _paper(entries: dict, entry_id: str):
    e = entries.get(entry_id)
    return (np.nan if e is None or e.get("value") is None else float(e["value"])), ("" if e is None else e.get("text", ""))


def _fmt(v, spec):
    return "" if v is None or (isinstance(v, float) and np.isnan(v)) else format(v, spec)


def _force_table(title: str, rel: pd.DataFrame, entries: dict, prefix: str | None, level_note: str = "") -> list[str]:
    lines = [f"### {title}", "", "| row | " + " | ".join(f"cable {c}" for c in CABLES) + " |", "|---|" + "---|" * 6]
    def row(label, values):
        return f"| {label} | " + " | ".join(values) + " |"
    it = rel.set_index("cable")
    for method, col in (("iteration", "iteration_kN"), ("aas", "aas_kN")):
        label = "Iteration" if method == "iteration" else "AAS"
        if prefix:
            lines.append(row(f"{label}, paper (kN)", [_fmt(_paper(entries, f"{prefix}_{method}_cable{c}")[0], ".4f") for c in CABLES]))
        lines.append(row(f"{label}, ours (kN)", [_fmt(float(it.loc[c, col]), ".4f") for c in CABLES]))
    if prefix:
        lines.append(row("Relative error, paper (%)", [_fmt(_paper(entries, f"{prefix}_relerr_cable{c}")[0], ".4f") for c in CABLES]))
    lines.append(row("Relative error, ours (%)", [_fmt(abs(float(it.loc[c, "relative_error_pct"])), ".4f") for c in CABLES]))
    lines.append("")
    if level_note:
        lines += [level_note, ""]
    return lines


def _timing_lines(timings: pd.DataFrame, entries: dict, steps: str) -> list[str]:
    lines = [
        "### Wall times (ours vary run to run; not compared with baselines)",
        "",
        "| case | paper (Maple) | ours, one pose at a time: AAS / iteration / generic iteration | AAS / iteration | AAS / generic iteration | ours batched: AAS / iteration (ratio) |",
        "|---|---|---|---|---|---|",
    ]
    t = timings.set_index(["case", "mode", "method"])["wall_time_s"]
    for case, table, mode in (("K1", "table2", "single"), ("K2", "table3", "single"), ("line", "table4", "node_by_node"), ("circle", "table5", "node_by_node")):
        value, text = _paper(entries, f"aas.{table}_time_ratio")
        paper = f"{text} (ratio {value:.3f})" if text else _fmt(value, ".3f")
        it, aas, gen = t[(case, mode, "iteration")], t[(case, mode, "aas")], t[(case, mode, "iteration_generic")]
        batched = ""
        if (case, "batched", "aas") in t.index:
            bi, ba = t[(case, "batched", "iteration")], t[(case, "batched", "aas")]
            batched = f"{ba * 1e3:.2f} ms / {bi * 1e3:.2f} ms ({ba / bi:.2f})"
        lines.append(
            f"| {case} | {paper} | {aas * 1e3:.2f} ms / {it * 1e3:.2f} ms / {gen * 1e3:.2f} ms | {aas / it:.2f} | {aas / gen:.2f} | {batched} |"
        )
    lines += [
        "",
        "Ours: numpy, one process, median of the configured repeats. Our iteration method is a Newton",
        f"solve of all 24 unknowns with the analytic Jacobian ({steps}, from the straight-cable start);",
        "AAS inverts 12 catenaries (two per cable, each a Newton solve) and one 6x6 system, so the two",
        "cost about the same. The 'generic iteration' solves the same 24 equations from the same start",
        "with MINPACK's hybrid method and a finite-difference Jacobian, as a general-purpose solver",
        "(Maple's fsolve, say) would: against it AAS saves about as much as in the paper. The paper's",
        "79-94 % saving measures its iteration solver, not the method alone.",
        "",
    ]
    return lines


def tables_markdown(fit: pd.DataFrame, cases: pd.DataFrame, trajectories: pd.DataFrame, timings: pd.DataFrame, paper_values: list[dict]) -> str:
    """results/aas/tables.md: Tables 2-5 of the paper beside ours, the attitude fit, and the
    wall times (the only place where our timings are shown)."""
    entries = {e["id"]: e for e in paper_values if e.get("paper") == "aas"}
    rel = relative_errors(cases)
    used = fit[fit["used"]]
    lines = [
        "# aas paper: Tables 2-5, paper beside ours",
        "",
        "Forces are lower-end cable tensions |F| in kN; relative error = |AAS - iteration| / iteration",
        f"(the paper prints it unsigned). pi = {cases.loc[cases['case'] == 'K1', 'pi_value'].iloc[0]:g} in eqs (1)-(2),",
        f"e_x = e_y = 0 (INFERRED, see config). Attitude: tilt towards (0, 0, R) by {fitted_factor(fit):.5f} x",
        f"the zenith angle seen from there, fitted to Table 3 ({used['fit_data'].iloc[0]} row): "
        f"{used['tilt_deg'].iloc[0]:.3f} deg at K2, rms residual {used['rms_residual_N'].iloc[0]:.1f} N.",
        "",
    ]
    lines += _force_table("Table 2: K1 (0, 0, 140 m)", rel[rel["case"] == "K1"], entries, "aas.table2")
    lines += _force_table("Table 3: K2, fitted attitude", rel[rel["case"] == "K2_fitted"], entries, "aas.table3_fitted")
    level = rel[rel["case"] == "K2_level"]
    paper_it = np.array([_paper(entries, f"aas.table3_level_iteration_cable{c}")[0] for c in CABLES])
    off = 100.0 * np.abs(level.sort_values("cable")["iteration_kN"].to_numpy() / paper_it - 1.0)
    lines += _force_table(
        "Table 3: K2, level cabin", level, entries, None,
        f"With a level cabin the iteration forces are {np.nanmin(off):.0f}-{np.nanmax(off):.0f} % off the paper's Table 3 (paper rows above).",
    )
    mx = max_relative_errors(trajectories)
    for table, case in (("4", "line"), ("5", "circle")):
        lines += [f"### Table {table}: {case}, largest relative error over the nodes (%)", "",
                  "| row | " + " | ".join(f"cable {c}" for c in CABLES) + " |", "|---|" + "---|" * 6]
        lines.append("| paper | " + " | ".join(_fmt(_paper(entries, f"aas.table{table}_max_relerr_cable{c}")[0], ".4f") for c in CABLES) + " |")
        for attitude in ("fitted", "level"):
            part = mx[(mx["case"] == case) & (mx["attitude"] == attitude)].set_index("cable")["abs_relative_error_pct"]
            lines.append(f"| ours, {attitude} | " + " | ".join(f"{part[c]:.4f}" for c in CABLES) + " |")
        lines.append("")
    steps = cases[cases["method"] == "iteration"].groupby("case")["newton_steps"].first()
    lines += _timing_lines(timings, entries, f"{steps['K1']} steps at K1, {steps['K2_fitted']} at K2")
    return "\n".join(lines)

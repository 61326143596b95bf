"""Tables of the UFM study (the ufm paper): tilt limits, sensitivity, workspace tensions and the
mass scan (the dimensional optimisation, eq. (16), is :mod:`fastcdpr.papers.ufm.dimensional`)."""

from collections.abc import Mapping
from dataclasses import replace

import numpy as np
import pandas as pd

from fastcdpr.core.progress_bar import progress
from fastcdpr.papers.ufm.mechanism import N_CABLES, SYMMETRY_SECTOR_DEG, UFM, UFMDesign, tension_margins
from fastcdpr.core.robots.model import square_tensions
from fastcdpr.core.tilt_search import lowest_tilt_limits, tilt_limit_pso, tilt_limits
from fastcdpr.papers.ufm.robot import ufm_model, ufm_poses
from fastcdpr.papers.ufm.settings import MassScan, Sensitivity, TensionGrid, TiltSearch

CHUNK = 4096  # poses per square solve: its temporaries (about 6 MiB) stay in cache and in the heap (fastcdpr.workflow.heap)


def tensions(ufm: UFM, theta, phi) -> np.ndarray:
    """Cable tensions T = A^-1 q of eq (13), in N (..., 6), by the square solve of any robot
    (:func:`fastcdpr.core.robots.model.square_tensions`) on the UFM's robot and poses
    (:func:`fastcdpr.papers.ufm.robot.ufm_model`, ``ufm_poses``); NaN where nothing balances.

    The design's fields and the mass may be arrays that broadcast with the poses (one design
    per pose: many designs in one call). Poses are solved in chunks that fit the cache,
    which is several times faster on large grids."""
    theta, phi = np.broadcast_arrays(np.asarray(theta, float), np.asarray(phi, float))
    fields = {name: np.asarray(getattr(ufm.design, name), dtype=float) for name in UFMDesign.names()}
    mass = np.asarray(ufm.mass_kg, dtype=float)
    per_pose = mass.ndim > 0 or any(v.ndim for v in fields.values())
    shape = np.broadcast_shapes(theta.shape, mass.shape, *(v.shape for v in fields.values()))
    flat = lambda a: np.broadcast_to(a, shape).ravel()  # noqa: E731
    theta, phi = flat(theta), flat(phi)
    if per_pose:
        fields, mass = {name: flat(v) for name, v in fields.items()}, flat(mass)
    else:
        robot = ufm_model(ufm)
    out = np.empty((theta.size, N_CABLES))
    for start in range(0, theta.size, CHUNK):
        chunk = slice(start, start + CHUNK)
        at = ufm
        if per_pose:
            at = replace(ufm, design=UFMDesign(**{k: v[chunk] for k, v in fields.items()}), mass_kg=mass[chunk])
            robot = ufm_model(at)
        out[chunk] = square_tensions(robot, ufm_poses(at.design.z_p, theta[chunk], phi[chunk]))
    return out.reshape(shape + (N_CABLES,))


def pose_margins(ufm: UFM, theta, phi) -> np.ndarray:
    """Tension margins (..., 12) of the poses (theta, phi) (see ``tension_margins``)."""
    return tension_margins(ufm, tensions(ufm, theta, phi))


def azimuth_grid_deg(step_deg: float) -> np.ndarray:
    """Azimuths 0..360 deg inclusive (360 repeats 0, as in the paper's Fig. 4)."""
    return np.arange(0.0, 360.0 + step_deg / 2, step_deg)


def phimax_table(ufm: UFM, search: TiltSearch) -> pd.DataFrame:
    """phi_max(theta) by exact search (both definitions, with the binding cable and bound)
    and by PSO on eq (14) at every ``search.pso.azimuth_every_deg``."""
    theta_deg = azimuth_grid_deg(search.azimuth_step_deg)
    margins = lambda theta, phi: pose_margins(ufm, theta, phi)  # noqa: E731
    upper = np.radians(search.tilt_upper_deg)
    limits = tilt_limits(
        margins, np.radians(theta_deg), upper, np.radians(search.scan_step_deg), np.radians(search.tolerance_deg)
    )
    bound = np.where(limits.binding < 0, None, np.where(limits.binding < N_CABLES, "lower", "upper"))
    cable = pd.array(np.where(limits.binding < 0, 0, limits.binding % N_CABLES + 1), dtype="Int64")
    cable[limits.binding < 0] = pd.NA

    every = search.pso.azimuth_every_deg
    phi_pso = np.full(theta_deg.size, np.nan)
    on_pso_grid = np.isclose(np.mod(theta_deg, every), 0.0) | np.isclose(np.mod(theta_deg, every), every)
    for k in progress(np.flatnonzero(on_pso_grid), "PSO on eq (14)"):
        phi_pso[k] = tilt_limit_pso(margins, np.radians(theta_deg[k]), upper, search.pso.swarm)

    return pd.DataFrame(
        {
            "theta_deg": theta_deg,
            "phi_max_deg": np.degrees(limits.largest),
            "phi_max_connected_deg": np.degrees(limits.connected),
            "binding_cable": cable,
            "binding_bound": pd.array(bound, dtype="string"),
            "phi_max_pso_deg": np.degrees(phi_pso),
        }
    )


# --- phi_Max of whole designs (Definition 2, eq (15)) -------------------------------------


def phi_Max(ufm: UFM, search: TiltSearch) -> tuple[float, float, float]:
    """phi_Max = min over theta of phi_max (deg), both readings, and the azimuth of the
    minimum (deg), by the exact search on the symmetry sector at the configured resolution."""
    largest, connected, theta = phi_Max_many([ufm], search)
    return float(largest[0]), float(connected[0]), float(theta[0])


def phi_Max_many(ufms: list[UFM], search: TiltSearch,
                 connected: bool = True) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """:func:`phi_Max` of many UFMs (designs and masses may differ; gravity and tension bounds
    must not) in one exact search: every (UFM, azimuth) pair is one row of
    :func:`fastcdpr.core.tilt_search.lowest_tilt_limits`, so each scan block and bisection step is one
    batched tension solve. The same numbers, bit for bit, as ``tilt_limits`` on one UFM at a
    time (tested). Arrays (len(ufms),); the connected reading is NaN unless ``connected``."""
    base = ufms[0]
    if any((u.gravity, u.tension_min_N, u.tension_max_N) != (base.gravity, base.tension_min_N, base.tension_max_N)
           for u in ufms):
        raise ValueError("phi_Max_many: the UFMs must share gravity and tension bounds")
    lo, hi = SYMMETRY_SECTOR_DEG
    step = search.azimuth_step_deg
    theta_deg = np.arange(lo, hi + step / 2, step)
    rows = {n: np.repeat([getattr(u.design, n) for u in ufms], theta_deg.size) for n in UFMDesign.names()}
    mass = np.repeat([u.mass_kg for u in ufms], theta_deg.size)
    theta = np.tile(np.radians(theta_deg), len(ufms))

    def margins(r, phi):
        design = UFMDesign(**{n: v[r] for n, v in rows.items()})
        return pose_margins(replace(base, design=design, mass_kg=mass[r]), theta[r], phi)

    limits = lowest_tilt_limits(
        margins,
        (len(ufms), theta_deg.size),
        np.radians(search.tilt_upper_deg),
        np.radians(search.scan_step_deg),
        np.radians(search.tolerance_deg),
        connected,
    )
    return np.degrees(limits.largest), np.degrees(limits.connected), theta_deg[limits.row]


def with_design(ufm: UFM, **changes: float) -> UFM:
    return replace(ufm, design=replace(ufm.design, **changes))


def sensitivity_table(ufm: UFM, bounds: Mapping[str, tuple[float, float]], settings: Sensitivity,
                      search: TiltSearch) -> pd.DataFrame:
    """Fig. 5: phi_Max as one parameter at a time sweeps its Table I bounds, the others at
    the design of ``ufm``."""
    rows = []
    for name in progress(settings.parameters, "sensitivity", every=1):
        values = np.linspace(*bounds[name], settings.n_values)
        largest, connected, _ = phi_Max_many([with_design(ufm, **{name: float(value)}) for value in values], search)
        rows += [{"parameter": name, "value_m": v, "phi_Max_deg": float(a), "phi_Max_connected_deg": float(c)}
                 for v, a, c in zip(values, largest, connected)]
    return pd.DataFrame(rows)


# --- Tension grid over the workspace (Fig. 6) ---------------------------------------------


def tension_grid_table(designs: dict[str, UFM], grid: TensionGrid) -> pd.DataFrame:
    """The six cable tensions on theta x phi (deg grid of ``grid``), for each named design."""
    theta_deg = azimuth_grid_deg(grid.theta_step_deg)
    phi_deg = np.arange(0.0, grid.phi_max_deg + grid.phi_step_deg / 2, grid.phi_step_deg)
    th, ph = np.meshgrid(theta_deg, phi_deg, indexing="ij")
    frames = []
    for name, ufm in designs.items():
        t = tensions(ufm, np.radians(th), np.radians(ph))
        n = t.size
        frames.append(pd.DataFrame({
            "design": np.full(n, name),
            "theta_deg": np.repeat(th.ravel(), N_CABLES),
            "phi_deg": np.repeat(ph.ravel(), N_CABLES),
            "cable": np.tile(np.arange(1, N_CABLES + 1), th.size),
            "tension_N": t.ravel(),
            "tension_mg": t.ravel() / ufm.weight_N,
            "within_bounds": (t.ravel() >= ufm.tension_min_N) & (t.ravel() <= ufm.tension_max_N),
        }))
    return pd.concat(frames, ignore_index=True)


# --- Mass scan (beyond the paper) ---------------------------------------------------------


def workspace_tension_range(ufm: UFM, phi_top_deg: float, step_deg: float) -> tuple[float, float]:
    """Smallest and largest tension (N) over theta in the symmetry sector x phi in [0, phi_top]."""
    lo, hi = SYMMETRY_SECTOR_DEG
    th, ph = np.meshgrid(np.arange(lo, hi + step_deg / 2, step_deg), np.arange(0, phi_top_deg + step_deg / 2, step_deg))
    t = tensions(ufm, np.radians(th), np.radians(ph))
    return float(np.nanmin(t)), float(np.nanmax(t))


def in_bounds_on_workspace(ufm: UFM, phi_top_deg: float, step_deg: float) -> bool:
    t_min, t_max = workspace_tension_range(ufm, phi_top_deg, step_deg)
    return t_min >= ufm.tension_min_N and t_max <= ufm.tension_max_N


def scan_masses_kg(scan: MassScan) -> np.ndarray:
    """The masses of the scan (kg): scan.mass_range_kg ends inclusive, every scan.step_kg."""
    (lo, hi), step = scan.mass_range_kg, scan.step_kg
    return np.arange(lo, hi + step / 2, step)


def mass_scan_rows(designs: dict[str, UFM], masses: np.ndarray, scan: MassScan, search: TiltSearch) -> pd.DataFrame:
    """phi_Max (both readings) and the workspace tension range (theta in the symmetry sector x
    phi in [0, scan.workspace_phi_deg]) of each design at each of ``masses`` (kg); every
    row is computed on its own, so the rows of a block of masses are those of the whole scan."""
    top, step = scan.workspace_phi_deg, scan.workspace_step_deg
    rows = []
    for name, ufm in designs.items():
        phi_max = phi_Max_many([replace(ufm, mass_kg=float(m)) for m in masses], search)
        for m, largest, connected in zip(progress(masses, f"mass scan {name}", every=20), *phi_max[:2]):
            at = replace(ufm, mass_kg=float(m))
            t_min, t_max = workspace_tension_range(at, top, step)
            rows.append({"design": name, "mass_kg": m, "phi_Max_deg": float(largest), "phi_Max_connected_deg": float(connected),
                         "workspace_min_tension_N": t_min, "workspace_max_tension_N": t_max,
                         "workspace_in_bounds": t_min >= at.tension_min_N and t_max <= at.tension_max_N})
    return pd.DataFrame(rows)


def gathered_mass_scan(blocks: list[pd.DataFrame], designs: dict[str, UFM]) -> pd.DataFrame:
    """The rows of :func:`mass_scan_rows` over consecutive mass blocks as one scan: designs in
    the order of ``designs``, masses ascending within each (the order of one whole-scan job)."""
    frame = pd.concat(blocks, ignore_index=True)
    order = frame["design"].map({name: k for k, name in enumerate(designs)})
    return frame.iloc[np.lexsort((frame["mass_kg"].to_numpy(), order.to_numpy()))].reset_index(drop=True)


def in_bounds_ranges(designs: dict[str, UFM], rows: pd.DataFrame, scan: MassScan) -> pd.DataFrame:
    """Per design the mass intervals over which every tension stays in bounds on the workspace
    phi in [0, scan.workspace_phi_deg], from the scan ``rows`` (:func:`mass_scan_rows` of
    every mass of the scan), their inner ends bisected to scan.mass_tolerance_kg."""
    top, step = scan.workspace_phi_deg, scan.workspace_step_deg
    ranges = []
    for name, ufm in designs.items():
        mine = rows[rows["design"] == name].sort_values("mass_kg")
        masses, ok = mine["mass_kg"].to_numpy(), mine["workspace_in_bounds"].to_numpy(dtype=bool)

        def edge(a: float, b: float) -> float:
            """Bisect the mass between a (in bounds) and b (not) to the tolerance."""
            while abs(b - a) > scan.mass_tolerance_kg:
                mid = 0.5 * (a + b)
                a, b = (mid, b) if in_bounds_on_workspace(replace(ufm, mass_kg=mid), top, step) else (a, mid)
            return a

        for start, stop in _runs(ok):
            lower = masses[start] if start == 0 else edge(masses[start], masses[start - 1])
            upper = masses[stop] if stop == len(masses) - 1 else edge(masses[stop], masses[stop + 1])
            ranges.append({"design": name, "in_bounds_from_kg": lower, "in_bounds_to_kg": upper,
                           "open_below": start == 0, "open_above": stop == len(masses) - 1})
    return pd.DataFrame(ranges, columns=["design", "in_bounds_from_kg", "in_bounds_to_kg", "open_below", "open_above"])


def mass_scan_tables(designs: dict[str, UFM], scan: MassScan, search: TiltSearch) -> tuple[pd.DataFrame, pd.DataFrame]:
    """phi_Max (both readings) and the workspace tension range against mass for each design
    (:func:`mass_scan_rows` on :func:`scan_masses_kg`), and per design the in-bounds mass
    intervals (:func:`in_bounds_ranges`); rule ufm_mass_scan computes the rows in mass blocks."""
    rows = mass_scan_rows(designs, scan_masses_kg(scan), scan, search)
    return rows, in_bounds_ranges(designs, rows, scan)


def mass_matches(designs: dict[str, UFM], scan: pd.DataFrame, settings: MassScan, search: TiltSearch) -> pd.DataFrame:
    """The masses at which design ``settings.match_design`` has phi_Max =
    ``settings.match_phi_Max_deg`` (each sign change on the scan grid bisected to the mass
    tolerance), with every design's phi_Max (both readings) and the workspace in-bounds check there."""
    reference, target_deg = settings.match_design, settings.match_phi_Max_deg
    ref = scan[scan["design"] == reference].sort_values("mass_kg")
    masses, excess = ref["mass_kg"].to_numpy(), ref["phi_Max_deg"].to_numpy() - target_deg
    rows = []
    for k in np.flatnonzero(np.sign(excess[:-1]) * np.sign(excess[1:]) <= 0):
        a, b = masses[k], masses[k + 1]
        f = lambda m: phi_Max_many([replace(designs[reference], mass_kg=m)], search, connected=False)[0][0] - target_deg  # noqa: E731
        fa = f(a)
        while b - a > settings.mass_tolerance_kg:
            mid = 0.5 * (a + b)
            fm = f(mid)
            a, b, fa = (mid, b, fm) if np.sign(fm) == np.sign(fa) else (a, mid, fa)
        mass = 0.5 * (a + b)
        for name, ufm in designs.items():
            at = replace(ufm, mass_kg=mass)
            largest, connected, _ = phi_Max(at, search)
            rows.append({"mass_kg": mass, "design": name, "phi_Max_deg": largest, "phi_Max_connected_deg": connected,
                         "workspace_in_bounds": in_bounds_on_workspace(at, settings.workspace_phi_deg,
                                                                      settings.workspace_step_deg)})
    return pd.DataFrame(rows, columns=["mass_kg", "design", "phi_Max_deg", "phi_Max_connected_deg", "workspace_in_bounds"])


def _runs(flags: np.ndarray) -> list[tuple[int, int]]:
    """(first, last) index of every run of True in ``flags``."""
    edges = np.diff(np.concatenate([[0], flags.astype(int), [0]]))
    return list(zip(np.flatnonzero(edges == 1), np.flatnonzero(edges == -1) - 1))

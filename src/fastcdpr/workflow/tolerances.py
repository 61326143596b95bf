"""How closely each result table reproduces on any CPU: one tolerance per table column, derived
from the precision of the computation that produces it, written once here per table (keyed by
its name in fastcdpr.workflow.catalogue) and listed in results/README.md.

A value v reproduces its reference r when |v - r| <= atol + rtol |r| (numpy.isclose, NaN equal
to NaN). ``atol=None`` is the floor on the column's scale: rtol x the largest |r| of the column,
because a value computed from larger ones (a tension near zero, a gust crossing zero) carries
their absolute error, not its own relative one. Columns that are not floats compare exactly.

Derivations, in short: float64 round-off is 2.2e-16; the batched solves and closed forms
amplify it by the conditioning of their matrices (structure matrices, catenary Jacobians:
below 1e6: 2.2e-10), so ROUND_OFF = 1e-9 leaves a margin of about 5. Columns that come out of an
iteration take its stopping tolerance (bisection, Newton, SLSQP ftol, least_squares xtol).
A rerun on the same machine is bit-identical; the second numeric path of .ci/run (AVX-512 off,
a lower OpenBLAS core type, one thread) measures the margins (tests/compare_runs.py).
"""

import re
from dataclasses import dataclass

import numpy as np
import pandas as pd

from fastcdpr.workflow.catalogue import OUTPUTS, name_of


@dataclass(frozen=True)
class Tolerance:
    """``rtol``, ``atol`` (None: rtol x the column's scale) and ``why`` (the derivation).
    ``rows`` (column, value) limits it to those rows (the column's first tolerance holds
    elsewhere); ``relative_to`` takes rtol of another column's magnitude (a difference of it);
    ``units`` (a, b): ``atol`` is in the unit of column a, converted by the table's own ratio
    b / a of two columns of one quantity (e.g. an FMI in m g and in kN)."""

    rtol: float
    atol: float | None = None
    why: str = ""
    rows: tuple[str, str] | None = None
    relative_to: str | None = None
    units: tuple[str, str] | None = None


ROUND_OFF = Tolerance(1e-9, None, "closed forms and batched solves: round-off x conditioning (< 1e6)")
CATENARY = Tolerance(1e-9, 1e-6, "catenary Newton: end-point error 1e-9 m, force residual 1e-6 N (config aas.solver); "
                                 "1e-6 in kN is 1e3 x the force stop")
LP = Tolerance(1e-8, None, "LP optimum (HiGHS / certified basis): tolerance 1e-9 in m g units "
                           "(config cdfp.auxiliary.lp.tol) x 10")
SLSQP_VALUE = 5e-5  # mg (mgr): SLSQP stops on ftol 1e-6 (config cdfp.auxiliary.slsqp.ftol); at a mirror direction of a
#   profile-end geometry (uncertainty reruns; two branches tied) the two numeric paths of CI ended 1.67e-5 mg apart
#   (theta 300 deg, zenith 50 deg, phi2 high), 3 x that; on the shipped ring they moved <= 1.64e-6 mg
SLSQP_MMI = 1e-4  # mgr: SLSQP's own MMI at its stop; the same tied direction moved 3.84e-5 mgr between the paths
#   (2.6 x that; <= 2.43e-6 mgr on the shipped ring and under a 1e-13 input perturbation)
SLSQP_FORCES = 2e-4  # mg: SLSQP_VALUE x 20; the minimum-norm forces moved <= 1.93e-5 mg, 11.7 x the FMI (measured, as SLSQP_MMI)
MG = ("fmi_mg", "fmi_kN")  # m g in kN: the table's ratio of its FMI columns
MGR = ("mmi_mgr", "mmi_kNm")  # m g r2 in kN m
SLSQP = ("optimizer", "slsqp")
WIND = Tolerance(1e-7, None, "wind run: the rational filter's coefficients are fitted (least_squares, xtol 1e-8) and "
                             "their variance normalised (variance_ratio to 1e-9); 1e-7 of the column's scale")
DISTURBANCE = Tolerance(1e-8, None, "exact worst case: the onset of slack bisected to rtol 1e-8 (disturbance.onset_scale)")

# The scorecard rows of the SLSQP ring, absolute from their column of cdfp/aux_margins: a mean or minimum moves no
# more than the values it is taken over, a population std neither (|std(x + d) - std(x)| <= std(d) <= max |d|); a
# gain 100 (x / x0 - 1) moves 100 / x0 times x, x0 the no-branch ring statistic (>= 0.10 mg, mgr at zenith 50 deg).
RING_ROWS = tuple(
    Tolerance(0.0, tol * (100 / 0.1 if stat.startswith("gain") else 1.0),
              f"SLSQP ring's {index.upper()} ({tol:g} absolute)" + (": x 100 / 0.1, a gain" if stat.startswith("gain") else ""),
              ("id", f"cdfp.aux3_slsqp_{stat}"))
    for index, tol in (("fmi", SLSQP_VALUE), ("mmi", SLSQP_MMI))
    for stat in (f"{index}_mean_50", f"{index}_min_50", f"{index}_std_50", f"gain_{index}_mean", f"gain_{index}_min"))

# The stops of the bisections and searches, each the shipped config value it names (tests/test_tolerances.py)
PHIMAX_STOP = Tolerance(0.0, 1e-5, "bisection stop ufm.phimax.tolerance_deg = 1e-5 deg")
DESIGN_STOP = Tolerance(0.0, 1e-4, "bisection stop ufm.design_search.tolerance_deg = 1e-4 deg")
DESIGN_SEARCH = Tolerance(1e-7, 1e-4, "a seeded search (the same swarm each run) whose polish (COBYLA) ends on "
                                      "constraints: measured between CI's two numeric paths, cdfp_table_a1's answer moves "
                                      "2.4e-8 relative (phi2 1.9e-7 deg on its two spacing constraints and two bounds), its "
                                      "margins 8.7e-9 (the pose map), so 1e-7 relative; a tilt capability to its "
                                      "bisection stop (the shipped design files' tolerance_deg: 1e-4 deg)")
MASS_STOP_KG = 1.0  # ufm.mass_scan.mass_tolerance_kg

# The tolerance of each column; "*" for the table's columns not named.
TABLES: dict[str, dict[str, Tolerance | tuple[Tolerance, ...]]] = {
    "ufm_phimax": {
        "*": ROUND_OFF,
        "phi_max_deg": PHIMAX_STOP,
        "phi_max_connected_deg": PHIMAX_STOP,
    },
    "ufm_sensitivity": {
        "*": ROUND_OFF,
        "phi_Max_deg": DESIGN_STOP,
        "phi_Max_connected_deg": DESIGN_STOP,
    },
    "ufm_optimization_history": {"*": Tolerance(0.0, DESIGN_STOP.atol, "phi_Max of each design to the bisection stop 1e-4 deg "
                                                           "(ufm.design_search.tolerance_deg); best_cost is the design "
                                                           "search's normalised cost, best_phi_Max_deg in deg")},
    "ufm_optimum": {"*": Tolerance(0.0, DESIGN_STOP.atol, "COBYLA polish and bounded line search xatol 1e-5 on the "
                                              "design; phi_Max to the bisection stop 1e-4 deg")},
    "ufm_tension_grid": {"*": ROUND_OFF},
    "ufm_mass_scan": {
        "*": ROUND_OFF,
        "phi_Max_deg": DESIGN_STOP,
        "phi_Max_connected_deg": DESIGN_STOP,
    },
    "ufm_mass_in_bounds": {"*": Tolerance(0.0, MASS_STOP_KG, "ends bisected to ufm.mass_scan.mass_tolerance_kg = 1 kg")},
    "ufm_mass_matches": {
        "*": Tolerance(0.0, MASS_STOP_KG, "masses bisected to ufm.mass_scan.mass_tolerance_kg = 1 kg"),
        "phi_Max_deg": DESIGN_STOP,
        "phi_Max_connected_deg": DESIGN_STOP,
    },
    "ufm_disturbance": {"*": DISTURBANCE},
    "ufm_disturbance_seeds": {"*": DISTURBANCE},
    "ufm_disturbance_readings": {"*": DISTURBANCE},
    "ufm_sobol": {"*": ROUND_OFF},
    "ufm_sobol_designs": {"*": Tolerance(0.0, 1e-4, "phi_Max to the bisection stop 1e-4 deg")},
    "aas_attitude_fit": {
        "*": Tolerance(1e-9, None, "least_squares xtol = ftol = 1e-12 on the factor, catenary forces (CATENARY)"),
        "factor_std": Tolerance(1e-6, None, "from least_squares' 2-point finite-difference Jacobian "
                                            "(error ~ sqrt(eps) = 1.5e-8)"),
        "residual_N": Tolerance(1e-9, 3e-4, "paper - fitted force: the fitted force's 1e-9 of its ~300 kN, in N"),
        "relative_residual_pct": Tolerance(1e-9, 2e-7, "residual_N's 3e-4 N over forces of ~180 kN, in %"),
    },
    "aas_point_cases": {"*": CATENARY},
    "aas_trajectories": {"*": CATENARY},
    "aas_force_vs_length": {"*": CATENARY},
    "aas_linearity": {
        "*": ROUND_OFF,
        "one_minus_r_squared": Tolerance(1e-9, 1e-13, "1 - R^2 cancels at 1: round-off of the sums over ~100 points (n eps)"),
    },
    "aas_telemetry_synthetic": {"*": CATENARY},
    "aas_telemetry_samples": {"*": CATENARY},
    "aas_telemetry_table6": {"*": CATENARY},
    "aas_telemetry_mass_centre": {"*": Tolerance(1e-9, None, "linear least squares of catenary forces (CATENARY)")},
    "cdfp_planar": {"*": ROUND_OFF},
    "cdfp_fit": {"*": Tolerance(1e-8, None, "least_squares stopped after max_nfev evaluations: no convergence "
                                                     "stop; its iterate carries round-off x the fit's conditioning")},
    "cdfp_residuals": {"*": Tolerance(1e-8, None, "statistics of the fitted geometry (cdfp/geometry_fit)")},
    "cdfp_profiles": {"*": Tolerance(1e-8, None, "refits of the geometry (cdfp/geometry_fit)")},
    "cdfp_margins": {"*": ROUND_OFF},
    "cdfp_hulls": {"*": ROUND_OFF},
    "cdfp_aws": {"*": ROUND_OFF, "facet_mismatch": Tolerance(0.0, 1e-12, "a round-off measure of unit normals")},
    "cdfp_aux_margins": {
        "*": (LP,),
        "fmi_mg": (LP, Tolerance(0.0, SLSQP_VALUE, "SLSQP ring: SLSQP_VALUE (ftol 1e-6 m g; measured at a tied direction)", SLSQP)),
        "mmi_mgr": (LP, Tolerance(0.0, SLSQP_MMI, "SLSQP ring: SLSQP's own MMI at its stop (measured)", SLSQP)),
        "fmi_kN": (LP, Tolerance(0.0, SLSQP_VALUE, "SLSQP ring: SLSQP_VALUE in kN", SLSQP, units=MG)),
        "mmi_kNm": (LP, Tolerance(0.0, SLSQP_MMI, "SLSQP ring: SLSQP_MMI in kN m", SLSQP, units=MGR)),
        "margin": (LP, Tolerance(0.0, SLSQP_MMI * 1e3, "SLSQP ring: SLSQP_MMI in N m (the larger unit)", SLSQP,
                                 units=MGR)),
        **{f"force{i}_mg": (LP, Tolerance(0.0, SLSQP_FORCES, "SLSQP ring: minimum-norm forces at SLSQP's two levels", SLSQP))
           for i in (1, 2, 3)},
        **{f"force{i}_kN": (LP, Tolerance(0.0, SLSQP_FORCES, "SLSQP_FORCES in kN", SLSQP, units=MG)) for i in (1, 2, 3)},
        "min_tension_kN": (LP, Tolerance(0.0, SLSQP_FORCES, "SLSQP ring: tensions move with the forces", SLSQP,
                                         units=MG)),
    },
    "cdfp_aux_tradeoff": {"*": LP},
    "cdfp_planar_aux": {"*": ROUND_OFF},
    "cdfp_sweep": {"*": LP},
    "cdfp_force_jump": {"*": LP},
    "cdfp_sweep_ensemble": {"*": LP},
    "cdfp_davenport": {"*": Tolerance(1e-6, None, "least_squares (trf) default xtol = ftol = 1e-8 x the rational "
                                                      "fit's conditioning (~1e2)")},
    "cdfp_wind": {"*": WIND},
    "cdfp_wind_held_pose": {"*": LP},
    "cdfp_wind_ensemble": {
        "*": WIND,
        "share_below_pct": Tolerance(0.0, 0.02, "a count of time steps below 1 kN: one step (1/9000 = 0.011 %) may "
                                                "change side within WIND"),
    },
    "cdfp_wind_readings": {"*": Tolerance(1e-7, None, "statistics over seeds of cdfp/wind_ensemble (WIND)")},
    "robots_tensions": {"*": ROUND_OFF},
    "robots_margins": {"*": ROUND_OFF},
    "robots_interference": {"*": ROUND_OFF},
    "robots_stiffness": {"*": Tolerance(1e-7, None, "catenary cables (robots/catenary, Newton tol 1e-9 m on ~10 m) "
                                                      "differentiated for the stiffness: 1e-7")},
    "robots_view": {"*": Tolerance(1e-8, None, "the tensions of robots/tensions (ROUND_OFF) and the points of the "
                                               "cables' paths; a catenary's from its force at that tension, Newton "
                                               "to 1e-8 of it (catenary_forces_at_tensions)")},
    **{f"design_{t}": {"*": DESIGN_SEARCH}
       for t in ("reference", "restarts", "history", "optimum", "check", "stages", "front", "sweeps")},
    "design_pose_map": {"*": DESIGN_SEARCH},  # the margins at each task pose of the initial and the searched design
    "design_broken": {"*": Tolerance(0.0, 0.0, "counts of broken designs: exact (a seeded search)")},
    "scorecard": {
        "*": Tolerance(0.0, 0.0, "the paper's values and tolerances, copied from config/paper_values.yaml: exact"),
        **{c: (Tolerance(2 * SLSQP_VALUE, 0.0, "the other rows (LP, bisection, fit, wind inputs; tighter), relative as before"),
               *RING_ROWS) for c in ("band_low", "band_high")},  # the SLSQP ring's bands: its rows rerun at the geometry's ends
        "ours": (Tolerance(2 * SLSQP_VALUE, 0.0, "the other rows (LP, bisection, fit, wind inputs; tighter), relative as before"),
                 *RING_ROWS),
        "difference": (Tolerance(2 * SLSQP_VALUE, 0.0, "ours - paper: ours' tolerance", relative_to="ours"), *RING_ROWS),
    },
}


def table_key(rel: str) -> str:
    """The TABLES key of a results-relative Parquet path: its name in the catalogue (an
    uncertainty run's copy as the configured run's table, a robot's as every robot's)."""
    return name_of(rel)


def column_tolerances(rel: str, column: str) -> tuple[Tolerance, ...]:
    """The tolerances of ``column`` of table ``rel`` (KeyError if the table has none)."""
    table = TABLES[table_key(rel)]
    tol = table.get(column, table["*"])
    return tol if isinstance(tol, tuple) else (tol,)


def unit_ratio(table: pd.DataFrame, a: str, b: str) -> float:
    """The unit of column ``b`` per unit of column ``a``, two columns of one quantity: the
    median of b / a over the rows where a is finite and not zero (NaN if there are none)."""
    x, y = (table[c].to_numpy(dtype=float, na_value=np.nan) for c in (a, b))
    ok = np.isfinite(x) & np.isfinite(y) & (x != 0.0)
    return float(np.median(y[ok] / x[ok])) if ok.any() else np.nan


def allowed(rel: str, column: str, expected: pd.DataFrame) -> np.ndarray:
    """The largest |actual - expected| each row of ``column`` allows (expected's rows): the
    column's first tolerance, then each with ``rows`` on its rows."""
    ref = expected[column].to_numpy(dtype=float, na_value=np.nan)
    finite = np.abs(ref[np.isfinite(ref)])
    scale = finite.max(initial=0.0)
    out = np.zeros(len(expected))
    for tol in column_tolerances(rel, column):
        base = expected[tol.relative_to].to_numpy(dtype=float, na_value=np.nan) if tol.relative_to else ref
        unit = unit_ratio(expected, *tol.units) if tol.units else 1.0
        atol = tol.rtol * scale if tol.atol is None else tol.atol * unit
        bound = atol + tol.rtol * np.nan_to_num(np.abs(base))
        rows = True if tol.rows is None else (expected[tol.rows[0]] == tol.rows[1]).to_numpy(bool)
        out = np.where(rows, bound, out)
    return out


def differing(rel: str, column: str, actual: pd.DataFrame, expected: pd.DataFrame) -> np.ndarray:
    """Rows where float ``column`` of ``actual`` is not within its tolerance of ``expected``
    (NaN equal to NaN, infinities equal to themselves)."""
    a = actual[column].to_numpy(dtype=float, na_value=np.nan)
    e = expected[column].to_numpy(dtype=float, na_value=np.nan)
    with np.errstate(invalid="ignore"):
        close = (np.abs(a - e) <= allowed(rel, column, expected)) | (a == e) | (np.isnan(a) & np.isnan(e))
    return ~close


def _shown(name: str) -> str:
    """A table's path below results/ as listed: without .parquet, a wildcard as ``*``."""
    return re.sub(r"\{\w+\}", "*", OUTPUTS[name].path).removesuffix(".parquet")


def markdown() -> str:
    """The tolerances as the Markdown table of results/README.md."""
    lines = ["| table | column | rtol | atol | why |", "|---|---|---|---|---|"]
    for name, table in TABLES.items():
        for column, tols in table.items():
            for tol in tols if isinstance(tols, tuple) else (tols,):
                where = f" ({tol.rows[0]} = {tol.rows[1]})" if tol.rows else ""
                atol = "rtol x column scale" if tol.atol is None else f"{tol.atol:.3g}"
                if tol.units:
                    atol += f" x `{tol.units[1]}` / `{tol.units[0]}`"
                rel = f"{tol.rtol:g}" + (f" of `{tol.relative_to}`" if tol.relative_to else "")
                lines.append(f"| `{_shown(name)}` | `{column}`{where} | {rel} | {atol} | {tol.why} |")
    return "\n".join(lines) + "\n"

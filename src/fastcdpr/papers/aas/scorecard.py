"""Scorecard measures of the aas study (Yin, Jiang & Yao 2021): Tables 2-5, the attitude fit, the
linearity claim and the timing claims.

Forces are lower-end tensions in kN; relative errors are |AAS - iteration| / iteration in
percent (the paper prints them unsigned). Timing measures return text only: wall times vary
from run to run and the scorecard is compared with baselines (ours are in tables.md).
"""

import pandas as pd

from fastcdpr.papers.measures import Measured, measure
from fastcdpr.papers.aas.study import fitted_factor, linearity_minimum, max_relative_errors, relative_errors

CABLES = range(1, 7)
POINT_TABLES = {"table2": "K1", "table3_fitted": "K2_fitted", "table3_level": "K2_level"}


_LAST_RELATIVE: list = [None, None]  # the last table and its relative_errors


def _relative_errors(cases: pd.DataFrame) -> pd.DataFrame:
    """relative_errors(cases), computed once for the 54 point measures that read one table in a
    row (the cache holds that table, so it is the same object, not one that reuses its id)."""
    if _LAST_RELATIVE[0] is not cases:
        _LAST_RELATIVE[:] = [cases, relative_errors(cases)]
    return _LAST_RELATIVE[1]


def _point(cases: pd.DataFrame, case: str, cable: int) -> pd.Series:
    rel = _relative_errors(cases)
    return rel[(rel["case"] == case) & (rel["cable"] == cable)].iloc[0]


def _register_point(table: str, case: str, cable: int) -> None:
    @measure(f"aas.{table}_iteration_cable{cable}", "aas_point_cases")
    def iteration(cases: pd.DataFrame) -> Measured:
        v = float(_point(cases, case, cable)["iteration_kN"])
        return Measured(v, f"{v:.4f}")

    @measure(f"aas.{table}_aas_cable{cable}", "aas_point_cases")
    def aas(cases: pd.DataFrame) -> Measured:
        v = float(_point(cases, case, cable)["aas_kN"])
        return Measured(v, f"{v:.4f}")

    @measure(f"aas.{table}_relerr_cable{cable}", "aas_point_cases")
    def relerr(cases: pd.DataFrame) -> Measured:
        signed = float(_point(cases, case, cable)["relative_error_pct"])
        return Measured(abs(signed), f"{abs(signed):.5f} (AAS {'below' if signed < 0 else 'above'} iteration)")


def _register_trajectory(table: str, case: str, cable: int) -> None:
    @measure(f"aas.{table}_max_relerr_cable{cable}", "aas_trajectories")
    def max_relerr(trajectories: pd.DataFrame) -> Measured:
        mx = max_relative_errors(trajectories).set_index(["case", "attitude", "cable"])["abs_relative_error_pct"]
        v, level = float(mx[(case, "fitted", cable)]), float(mx[(case, "level", cable)])
        return Measured(v, f"{v:.4f} (fitted attitude; level cabin {level:.4f})")


for _table, _case in POINT_TABLES.items():
    for _c in CABLES:
        _register_point(_table, _case, _c)
for _table, _case in (("table4", "line"), ("table5", "circle")):
    for _c in CABLES:
        _register_trajectory(_table, _case, _c)


@measure("aas.k1_symmetry_exact_pi", "aas_point_cases")
def k1_symmetry_exact_pi(cases: pd.DataFrame) -> Measured:
    out = []
    for case in ("K1_exact_pi", "K1"):
        f = cases[cases["case"] == case].groupby("method")["force_kN"]
        out.append(float(((f.max() - f.min()) / f.mean()).max()))
    exact, paper_pi = out
    # round-off-level spreads are shown as a bound, so the text is the same on every machine
    shown = "< 1e-12" if exact < 1e-12 else f"{exact:.1e}"
    return Measured(
        bool(exact < 1e-9),
        f"largest spread (max - min) / mean of the six forces: {shown} with exact pi, {paper_pi:.1e} with the config's pi",
    )


@measure("aas.attitude_factor", "aas_attitude_fit")
def attitude_factor(fit: pd.DataFrame) -> Measured:
    used = fit[fit["used"]].iloc[0]
    other = fit[~fit["used"]].iloc[0]
    return Measured(
        None,
        f"{fitted_factor(fit):.5f} +- {used['factor_std']:.5f} from the Table 3 {used['fit_data']} row "
        f"({used['tilt_deg']:.3f} deg at K2; the {other['fit_data']} row gives {other['factor']:.5f})",
    )


def _register_time(table: str, what: str) -> None:
    @measure(f"aas.{table}_time_ratio")
    def time_ratio() -> Measured:
        return Measured(None, f"not in the scorecard (wall times vary): see results/aas/tables.md, {what}")


for _table, _what in (("table2", "K1"), ("table3", "K2"), ("table4", "line"), ("table5", "circle")):
    _register_time(_table, _what)


def _register_linearity(name: str) -> None:
    @measure(f"aas.linearity_r2_min_{name}", "aas_linearity")
    def r2_min(linearity: pd.DataFrame) -> Measured:
        row = linearity_minimum(linearity, name)
        part = linearity[linearity["s0_range"] == name]
        n_zen, n_az = part["zenith_deg"].nunique(), part["azimuth_deg"].nunique()
        return Measured(
            float(row["r_squared"]),
            f"{row['r_squared']:.11f} (1 - R^2 = {row['one_minus_r_squared']:.2e}) over s_0 in "
            f"[{row['s0_factor_min']:g}k, {row['s0_factor_max']:g}k], {n_zen} zenith x {n_az} azimuth grid x 6 cables; "
            f"min at zenith {row['zenith_deg']:.0f} deg, azimuth {row['azimuth_deg']:.0f} deg, cable {int(row['cable'])}",
        )


for _name in ("paper", "taut"):
    _register_linearity(_name)

del _table, _case, _c, _what, _name

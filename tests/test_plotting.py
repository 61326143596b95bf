import runpy
from pathlib import Path
from types import SimpleNamespace

import numpy as np
import pandas as pd
import pytest

from fastcdpr.plotting.style import figure, round_colorbar_ticks, save, unlabelled
from fastcdpr.plotting.ufm import fig04_phimax, fig09_critical_wrenches
from tests.regression import BASELINE, ROOT


def _frame():
    theta = np.arange(0, 361, 1.0)
    phi = 40 + 5 * np.cos(np.radians(3 * theta))
    pso = np.where(theta % 10 == 0, phi, np.nan)
    return pd.DataFrame({"theta_deg": theta, "phi_max_deg": phi, "phi_max_connected_deg": phi, "phi_max_pso_deg": pso})


def test_figures_are_byte_identical_on_rerun_and_untagged(tmp_path):
    save(fig04_phimax(_frame()), tmp_path / "a.png")
    save(fig04_phimax(_frame()), tmp_path / "b.png")
    a, b = (tmp_path / "a.png").read_bytes(), (tmp_path / "b.png").read_bytes()
    assert a == b
    assert b"Software" not in a and b"matplotlib" not in a.lower()


# --- every figure of the workflow, drawn by its script from the baseline data


FIGURE_SCRIPTS = {  # figure -> (script, its inputs in tests/baseline/, params)
    "ufm_fig04_phimax": ("ufm_fig04", ["ufm/phimax_preliminary.parquet"], {}),
    "ufm_fig05_sensitivity": ("ufm_fig05", ["ufm/sensitivity.parquet"], {}),
    "ufm_fig06_tensions": ("ufm_fig06", ["ufm/tension_grid.parquet"], {}),
    **{f"ufm_fig_disturbance_phi{phi:g}": ("ufm_fig_disturbance", ["ufm/disturbance.parquet"], {"phi": phi})
       for phi in (30.0, 50.0)},
    **{f"ufm_fig09_critical_wrenches_phi{phi:g}": ("ufm_fig09", ["ufm/disturbance.parquet"], {"phi": phi})
       for phi in (30.0, 50.0)},
    "ufm_mass_scan": ("ufm_fig_mass", {"scan": "ufm/mass_scan.parquet", "ranges": "ufm/mass_in_bounds.parquet"}, {}),
    "aas_fig05_force_vs_length": ("aas_fig05", ["aas/force_vs_length.parquet"], {}),
    "aas_fig06_fz_vs_fl": ("aas_fig06", ["aas/force_vs_length.parquet"], {}),
    "aas_fig09_line": ("aas_fig09", ["aas/trajectories.parquet"], {}),
    "aas_fig10_circle": ("aas_fig10", ["aas/trajectories.parquet"], {}),
    "aas_linearity_map": ("aas_linearity_map", ["aas/linearity.parquet"], {}),
    "cdfp_fig06_planar_decomposition": ("cdfp_fig06", ["cdfp/planar_example.parquet"], {}),
    "cdfp_fig07_planar_hyperplanes": ("cdfp_fig07", ["cdfp/planar_example.parquet"], {}),
    "cdfp_fig08_planar_aux": ("cdfp_aux_fig08", {"aux": "cdfp/planar_aux.parquet", "planar": "cdfp/planar_example.parquet"}, {}),
    "cdfp_fig09_fmi_mmi": ("cdfp_fig09", ["cdfp/margins.parquet"], {}),
    "cdfp_fig10_hulls": ("cdfp_fig10", ["cdfp/hulls.parquet"], {}),
    "cdfp_fig12_one_branch": ("cdfp_aux_fig12", ["cdfp/aux_margins.parquet"], {}),
    "cdfp_fig14_three_branches": ("cdfp_aux_fig14", ["cdfp/aux_margins.parquet"], {}),
    "cdfp_fig15abc_sweep": ("cdfp_sweep_fig15abc", {"sweep": "cdfp/rotation_sweep.parquet", "jump": "cdfp/force_jump.parquet"}, {}),
    "cdfp_fig15def_wind_tensions": ("cdfp_wind_fig15def", ["cdfp/wind.parquet"], {}),
    "cdfp_fig16_wind_force": ("cdfp_wind_fig16", ["cdfp/wind.parquet"], {}),
    "cdfp_geometry_profiles": ("cdfp_fig_profiles", {"profiles": "cdfp/geometry_profiles.parquet"}, {}),
    "cdfp_davenport_fit": ("cdfp_wind_fig_davenport", ["cdfp/davenport_fit.parquet"], {}),
    "cdfp_wind_ensemble": ("cdfp_wind_fig_ensemble", {"ensemble": "cdfp/wind_ensemble.parquet", "paper_values": None}, {}),
    **{f"aas_telemetry_{name}": ("aas_telemetry_figure", {"samples": "aas_telemetry/samples.parquet"},
                                 {"comparison": name.split("_", 1)[1]})
       for name in ("fig12_model_attitude", "fig13_measured_attitude", "fig14_fitted_mass_centre")},
    **{f"robots_{robot}_workspace": ("robots_fig_workspace", [f"robots/{robot}/margins.parquet"], {})
       for robot in ("cogiro", "fast_straight")},
}


class Namedlist(list):
    """Like Snakemake's input/output lists: positional, and by name when built from a dict."""

    def __init__(self, items=(), fromdict=None):
        super().__init__(fromdict.values() if fromdict else items)
        self.__dict__.update(fromdict or {})


def test_every_figure_of_the_workflow_is_drawn_here():
    assert set(FIGURE_SCRIPTS) == {p.stem for p in (BASELINE / "figures").glob("*.png")}


@pytest.mark.parametrize("name", sorted(FIGURE_SCRIPTS))
def test_figure_has_labelled_axes_and_titles(name, tmp_path):
    """Each figure script on the baseline data: save() refuses a figure with an unlabelled
    axis, colour bar or a missing title, so drawing it is the check."""
    script, inputs, params = FIGURE_SCRIPTS[name]

    def path(rel):
        return str(ROOT / "config" / "paper_values.yaml") if rel is None else str(BASELINE / rel)

    if isinstance(inputs, dict):
        named = Namedlist(fromdict={k: path(v) for k, v in inputs.items()})
    else:
        named = Namedlist([path(v) for v in inputs])
    fake = SimpleNamespace(input=named, output=Namedlist([str(tmp_path / f"{name}.png")]),
                           log=Namedlist([str(tmp_path / "log")]), params=SimpleNamespace(**params))
    runpy.run_path(str(ROOT / "workflow" / "scripts" / f"{script}.py"), init_globals={"snakemake": fake})
    assert (tmp_path / f"{name}.png").stat().st_size > 10_000


def test_unlabelled_axes_are_named():
    fig, axes = figure("wide", ncols=2)
    axes[0].plot([0, 1])
    axes[0].set_title("left")
    axes[0].set_xlabel("x (m)")
    image = axes[1].imshow(np.eye(3))
    fig.colorbar(image, ax=axes[1])
    problems = unlabelled(fig)
    assert problems == ["left: no y label", "axes 1: no title", "axes 1: no x label", "axes 1: no y label",
                        "a colour bar without a label"], problems
    with pytest.raises(ValueError, match="left: no y label"):
        save(fig, "never_written.png")
    assert not Path("never_written.png").exists()


def test_colorbar_ticks_are_round():
    fig, ax = figure()
    image = ax.contourf(np.linspace(0.0, 0.15, 40).reshape(5, 8), levels=np.linspace(0.0, 0.15, 9))
    cb = fig.colorbar(image, ax=ax)
    round_colorbar_ticks(fig)
    ticks = cb.get_ticks()
    assert len(ticks) >= 3
    assert np.allclose(ticks / 0.02, np.round(ticks / 0.02)) or np.allclose(ticks / 0.05, np.round(ticks / 0.05))


def test_hull_edges_of_a_cube_are_its_twelve_edges():
    from scipy.spatial import ConvexHull

    from fastcdpr.plotting.cdfp import _hull_edges

    cube = np.array([[x, y, z] for x in (0, 1) for y in (0, 1) for z in (0, 1)], dtype=float)
    edges = _hull_edges(ConvexHull(cube))
    assert len(edges) == 12  # the diagonals that split the six squares are not drawn
    assert all(np.isclose(np.linalg.norm(cube[a] - cube[b]), 1.0) for a, b in edges)

"""The whole workflow on configs that no paper has (tests/configs/, overlays on the shipped
config): every target of `rule all` built, numbers where the shipped run has numbers,
equilibrium at round-off, and a scorecard that marks what is not comparable instead of
passing or failing it.

The overlays live in tests/configs/ rather than Snakemake's `.test/` convention because they
are overlays (`--configfile`, merged over config/config.yaml), not a second copy of config/
and data: each names only what it changes.
"""

import shutil
from pathlib import Path

import numpy as np
import pandas as pd
import pytest
import yaml

from fastcdpr.workflow import scorecard
from fastcdpr.workflow.catalogue import OUTPUTS
from fastcdpr.core.io import read_parquet
from fastcdpr.papers.ufm.mechanism import UFM
from fastcdpr.papers.ufm.robot import ufm_model, ufm_poses
from fastcdpr.core.robots.model import statics
from fastcdpr.workflow.work_estimate import merge_config
from tests.regression import (BASELINE, ROOT, make_workdir, planned_jobs, result_files, scorecard_tables,
                              snakemake)

pytestmark = pytest.mark.workflow

CONFIGS = ROOT / "tests" / "configs"
OVERLAYS = {"coarse": ["coarse.yaml"], "user_design": ["coarse.yaml", "user_design.yaml"]}
# searches that may find nothing for a design: the masses keeping every tension in bounds, and
# those at which the preliminary design gives the paper's phi_Max; a design search's broken
# designs (none when every design it tried is sound); a design's tables that its kind leaves
# empty: the stages but of a lexicographic objective, the front but of a Pareto sweep, the
# pose map of a design without a task
NO_STAGES, NO_FRONT = ("ufm_eq16", "cdfp_table_a1", "cogiro_pareto"), ("ufm_eq16", "cogiro_frame", "cdfp_table_a1")
MAY_BE_EMPTY = {OUTPUTS["ufm_mass_in_bounds"].path, OUTPUTS["ufm_mass_matches"].path,
                *(OUTPUTS["design_broken"].path.format(design=d) for d in {*NO_STAGES, *NO_FRONT}),
                *(OUTPUTS["design_stages"].path.format(design=d) for d in NO_STAGES),
                *(OUTPUTS["design_front"].path.format(design=d) for d in NO_FRONT),
                OUTPUTS["design_pose_map"].path.format(design="ufm_eq16")}


def overlay_args(name: str) -> list[str]:
    return ["--configfile", *(str(CONFIGS / f) for f in OVERLAYS[name])]  # last: it takes several values


# The user design is run the way a user edits a config: on top of the finished coarse run, so
# Snakemake reruns exactly the jobs whose params (or inputs) the edit changes. A job it keeps has
# the same params, code and inputs as its coarse run, so its outputs are the ones a from-scratch
# run would write (deterministic rules); test_workflow checks that an edit reruns exactly the
# dependent rules.
STARTS_FROM = {"user_design": "coarse"}
FINISHED: dict[str, Path] = {}


def finished_run(name: str, tmp_path_factory) -> Path:
    """The work folder after `snakemake -c2` on the overlay ``name`` (see STARTS_FROM), run once."""
    if name not in FINISHED:
        work = tmp_path_factory.mktemp(name)
        if name in STARTS_FROM:
            start = finished_run(STARTS_FROM[name], tmp_path_factory)
            shutil.copytree(start, work, symlinks=True, dirs_exist_ok=True)  # keeps the mtimes
            planned = planned_jobs(snakemake(work, "-n", *overlay_args(name)).stdout)
            assert planned and not any(rule.startswith("aas") for rule in planned), planned  # it edits ufm and cdfp only
        else:
            make_workdir(work)
        snakemake(work, "-c2", *overlay_args(name))
        FINISHED[name] = work
    return FINISHED[name]


@pytest.fixture(scope="module", params=list(OVERLAYS))
def run(request, tmp_path_factory):
    """(overlay name, work folder) after `snakemake -c2` on the overlay."""
    return request.param, finished_run(request.param, tmp_path_factory)


def merged_config(name: str) -> dict:
    """config/config.yaml with the overlays merged over it, as Snakemake merges them."""
    config = yaml.safe_load((ROOT / "config" / "config.yaml").read_text())
    for f in OVERLAYS[name]:
        merge_config(config, yaml.safe_load((CONFIGS / f).read_text()))
    return config


def test_every_target_is_built(run):
    name, work = run
    assert planned_jobs(snakemake(work, "-n", *overlay_args(name)).stdout) == {}
    figures = work / "results" / "figures"
    for phi in merged_config(name)["ufm"]["disturbance"]["tilts_deg"]:  # one Fig. 7/8 and one Fig. 9 per tilt
        for stem in ("ufm_fig_disturbance", "ufm_fig09_critical_wrenches"):
            assert (figures / f"{stem}_phi{phi:g}.png").stat().st_size > 10_000
    _, base_figures = result_files(BASELINE)
    _, ours = result_files(work / "results")
    assert {f.name for f in base_figures if not f.name.startswith("ufm_fig")} <= {f.name for f in ours}


def test_numbers_wherever_the_shipped_run_has_numbers(run):
    """A column without NaN in the baseline has none here (NaN only where it means something,
    e.g. no PSO at an azimuth), and every table has the baseline's columns."""
    _, work = run
    parquet, _ = result_files(work / "results")
    base, _ = result_files(BASELINE)
    extra = {rel for rel in set(parquet) - set(base) if rel.parts[0] == "uncertainty"}  # uncertainty.ufm_design_search
    assert set(parquet) - extra == set(base)
    for rel in set(parquet) - extra:
        ours, expected = read_parquet(work / "results" / rel)[0], read_parquet(BASELINE / rel)[0]
        assert list(ours.columns) == list(expected.columns), rel
        assert len(ours) > 0 or rel.as_posix() in MAY_BE_EMPTY, rel
        for col in expected.columns:
            if pd.api.types.is_numeric_dtype(expected[col]) and expected[col].notna().all():
                assert ours[col].notna().all(), f"{rel}: NaN in {col}"


def test_ufm_tensions_balance_the_weight_at_round_off(run):
    """The stored tensions put the platform in equilibrium: |A t - q| of the UFM's robot (in
    the star frame; a balance holds in every frame) at round-off of the weight, for every
    design on the grid."""
    name, work = run
    grid, provenance = read_parquet(work / "results" / "ufm" / "tension_grid.parquet")
    designs = {"paper": provenance["config"]["paper_design"], "ours": provenance["config"]["ours"]}
    for design, f in grid.groupby("design"):
        ufm = UFM.from_config(provenance["config"]["model"], designs[design])
        f = f.sort_values(["theta_deg", "phi_deg", "cable"])
        t = f["tension_N"].to_numpy().reshape(-1, 6)
        poses = f[f["cable"] == 1]
        theta, phi = np.radians(poses["theta_deg"].to_numpy()), np.radians(poses["phi_deg"].to_numpy())
        st = statics(ufm_model(ufm), ufm_poses(ufm.design.z_p, theta, phi))  # balance in S, as in G
        residual = np.einsum("pij,pj->pi", st.A, t) - st.q
        assert np.abs(residual).max() < 1e-9 * ufm.weight_N, (name, design)


def test_wrench_set_facets_agree_at_round_off(run):
    _, work = run
    aws = read_parquet(work / "results" / "cdfp" / "aws_summary.parquet")[0]
    assert (aws["facet_mismatch"] < 1e-9).all()


def test_scorecard_marks_what_is_not_comparable(run):
    """No row FAILS; a row is "not comparable" exactly when one of its tables was computed from
    config values other than the paper's (and says which); the rows left comparable keep their
    baseline status."""
    name, work = run
    card = pd.read_parquet(work / "results" / "scorecard.parquet")
    assert not (card["status"] == "FAIL").any(), card[card["status"] == "FAIL"][["id", "ours_text", "reason"]]
    tables = scorecard_tables(work / "results")
    inputs = yaml.safe_load((ROOT / "config" / "paper_inputs.yaml").read_text())
    entries = {e["id"]: e for e in yaml.safe_load((ROOT / "config" / "paper_values.yaml").read_text())}
    scorecard.register_all()
    baseline = pd.read_parquet(BASELINE / "scorecard.parquet").set_index("id")["status"]
    for row in card.itertuples():
        used = scorecard.MEASURES[entries[row.id].get("measure", row.id)].inputs
        changed = [t for t in used if scorecard.input_differences(tables[t].attrs["provenance"], inputs[t])]
        if changed:
            assert row.status == "not comparable", row.id
            assert row.reason.startswith("Config differs from the paper's inputs (") and all(f"{t}: " in row.reason for t in changed)
        elif row.id in baseline.index:  # the timing rows have no baseline
            assert row.status == baseline[row.id], row.id
    comparable = card[card["status"] != "not comparable"]
    assert len(comparable) > 0  # e.g. the planar example, whose inputs no overlay changes
    summary = (work / "results" / "scorecard.md").read_text().splitlines()[2]
    assert f"{len(card) - len(comparable)} not comparable" in summary and "0 FAIL" in summary


def test_user_design_rows_name_the_changed_keys(run):
    """On the user design the rows of the edited inputs name them: the mass, the CDFP geometry,
    and rows about a tilt or rate that is not configured say so."""
    name, work = run
    if name != "user_design":
        pytest.skip("rows of the user design only")
    card = pd.read_parquet(work / "results" / "scorecard.parquet").set_index("id")
    phimax = card.loc["ufm.phi_max_preliminary", "reason"]
    assert "ufm_phimax: design.h_B = 0.3 (paper: 0.0)" in phimax and "model.mass_kg" in phimax
    assert "geometry = {" in card.loc["cdfp.fmi_max", "reason"]  # the config geometry instead of the fitted one
    assert card.loc["ufm.disturbance_min_phi30", "ours_text"] == "not computed: tilt 30 deg not in ufm.disturbance.tilts_deg"
    assert card.loc["cdfp.aux1_force_jump_time", "ours_text"].startswith("not computed: rate 0.1 deg/s")

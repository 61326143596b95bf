import copy
from pathlib import Path

import pytest
import yaml

from fastcdpr.workflow.heap import keep_freed_memory
from fastcdpr.papers.ufm.mechanism import UFM

keep_freed_memory()  # the test process and the workflows it starts run as the workflow's jobs do

ROOT = Path(__file__).resolve().parents[1]
SCHEMA = str(ROOT / "workflow" / "schemas" / "config.schema.yaml")


@pytest.fixture(scope="session")
def full_run(tmp_path_factory) -> Path:
    """One full `snakemake -c2` in a scratch folder, shared by every workflow test of the session."""
    from tests.regression import make_workdir, snakemake

    work = make_workdir(tmp_path_factory.mktemp("workflow"))
    snakemake(work, "-c2")
    return work


@pytest.fixture(scope="session", autouse=True)
def slurm_runs(request, tmp_path_factory):
    """The Slurm workflows (tests/slurm_runs.py) that the session's selected tests name in their
    ``slurm_runs`` marker, started with its first test when Slurm is up: {name: (workdir,
    process)}, else {}. Those still going at the end are stopped as Ctrl-C would."""
    from tests import slurm_runs as runs

    names = {n for item in request.session.items for mark in item.iter_markers("slurm_runs") for n in mark.args}
    started = runs.start(sorted(names), tmp_path_factory) if names and runs.available() else {}
    yield started
    runs.stop(started)


@pytest.fixture(scope="session")
def shipped_dry_run(tmp_path_factory) -> str:
    """The output of one `snakemake -n` of the shipped config in a fresh folder (the plan of
    `rule all`), read by every test that checks what a run would do."""
    from tests.regression import make_workdir, snakemake

    run = snakemake(make_workdir(tmp_path_factory.mktemp("dry_run")), "-n")
    return run.stdout + run.stderr


@pytest.fixture(scope="session")
def config() -> dict:
    with open(ROOT / "config" / "config.yaml") as f:
        return yaml.safe_load(f)


@pytest.fixture(scope="module")
def cdfp_section(config) -> dict:
    """A copy of the config's cdfp section (tests may change it)."""
    return copy.deepcopy(config["cdfp"])


@pytest.fixture(scope="module")
def cdfp(cdfp_section):
    """The CDFP of the config (model, pitch schedule, config geometry)."""
    from fastcdpr.papers.cdfp.study import build_cdfp

    return build_cdfp(cdfp_section["model"], cdfp_section["pitch_schedule"], cdfp_section["geometry"])


@pytest.fixture(scope="session")
def preliminary(config) -> UFM:
    """The preliminary design of the ufm paper with the config's load."""
    return UFM.from_config(config["ufm"]["model"], config["ufm"]["designs"]["preliminary"])


@pytest.fixture(scope="session")
def optimised(config) -> UFM:
    """The paper's optimised design with the config's load."""
    return UFM.from_config(config["ufm"]["model"], config["ufm"]["designs"]["optimised_paper"])


def edited(config: dict, path: tuple, value) -> dict:
    """A deep copy of ``config`` with the key at ``path`` set to ``value`` (deleted if
    ``value`` is KeyError): the bad-config tests' one way to break a config."""
    c = copy.deepcopy(config)
    *parents, key = path
    node = c
    for part in parents:
        node = node[part]
    if value is KeyError:
        del node[key]
    else:
        node[key] = value
    return c

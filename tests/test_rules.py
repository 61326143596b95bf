"""Every rule is ready for a scheduler: it declares threads, mem_mb and runtime (minutes), and
writes a benchmark file named after itself under results/benchmarks/."""

import re

import pytest

from tests.conftest import ROOT

RULE_FILES = sorted((ROOT / "workflow" / "rules").glob("*.smk"))
RULES = [(m.group(1), m.group(2)) for f in RULE_FILES
         for m in re.finditer(r"^rule (\w+):\n(.*?)(?=^rule |\Z)", f.read_text(), re.M | re.S)]


USED = [(m.group(1), m.group(2)) for f in RULE_FILES
        for m in re.finditer(r"^use rule \w+ as (\w+) with:\n(.*?)(?=^\S|\Z)", f.read_text(), re.M | re.S)]


@pytest.mark.parametrize("name, body", USED, ids=[n for n, _ in USED])
def test_a_rule_used_under_another_name_writes_its_own_log_and_benchmark(name, body):
    """A `use rule ... as NAME` (the uncertainty runs) keeps the resources of the rule it reuses,
    and writes its own log and a benchmark named after itself."""
    assert re.search(r"^    log:\n        \"results/logs/", body, re.M), "no log of its own"
    assert re.search(rf'^    benchmark:\n        "results/benchmarks/{name}(_[\w{{}}]+)?\.tsv",?$', body, re.M), "no benchmark"


def test_rules_found():
    assert len(RULES) > 40


@pytest.mark.parametrize("name, body", RULES, ids=[n for n, _ in RULES])
def test_rule_declares_resources_and_benchmark(name, body):
    assert re.search(r"^    threads: \S", body, re.M), "no threads"
    mem = re.search(r"^        mem_mb=(\d+),", body, re.M)
    runtime = re.search(r"^        runtime=(\d+),", body, re.M)
    assert mem and 0 < int(mem.group(1)) <= 8000, "no mem_mb (MB)"
    assert runtime and 0 < int(runtime.group(1)) <= 240, "no runtime (minutes)"
    bench = re.search(rf'^    benchmark:\n        "results/benchmarks/{name}(_[\w{{}}]+)?\.tsv",?$', body, re.M)
    assert bench, "no benchmark file named after the rule"


def test_cost_summary_lists_jobs_by_wall_time(tmp_path):
    from fastcdpr.workflow.costs import cost_table, write_cost_summary

    header = "s\th:m:s\tmax_rss\tmax_vms\tmax_uss\tmax_pss\tio_in\tio_out\tmean_load\tcpu_time\n"
    for job, wall, rss in [("fast", 1.5, 100.0), ("slow_phi30", 20.0, 300.0)]:
        (tmp_path / f"{job}.tsv").write_text(header + f"{wall}\t0:00:01\t{rss}\t1\t1\t1\t0\t0\t50\t{wall / 2}\n")
    table = cost_table(tmp_path)
    assert list(table["job"]) == ["slow_phi30", "fast"] and table["cpu_s"].tolist() == [10.0, 0.75]
    write_cost_summary(tmp_path)
    text = (tmp_path / "summary.md").read_text()
    assert "| slow_phi30 | 20.0 | 10.0 | 300 |" in text and text.index("slow_phi30") < text.index("| fast |")
    assert "2 jobs (those of the last run's targets), 21.5 s" in text
    # with the names of the run's jobs, the files of jobs the workflow no longer has are left out
    for gone in ("gone_rule", "slow_phi30_old_shard"):
        (tmp_path / f"{gone}.tsv").write_text((tmp_path / "fast.tsv").read_text())
    assert list(cost_table(tmp_path, {"fast.tsv", "slow_phi30.tsv"})["job"]) == ["slow_phi30", "fast"]
    assert {"gone_rule", "slow_phi30_old_shard"} <= set(cost_table(tmp_path)["job"])


def test_the_work_estimate_names_rules_of_the_workflow(config):
    """Every rule that fastcdpr.workflow.work_estimate estimates (with the optional studies on) is a rule
    of workflow/rules/, so a renamed or merged rule cannot leave its estimate behind."""
    from fastcdpr.workflow.work_estimate import estimates
    from tests.conftest import edited

    c = edited(edited(config, ("ufm", "sobol", "enabled"), True), ("uncertainty", "ufm_design_search"), True)
    defined = {name for name, _ in RULES} | {name for name, _ in USED}
    assert {e.rule for e in estimates(c)} - defined == set()

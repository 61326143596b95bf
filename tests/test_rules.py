"""Every rule is ready for a scheduler: it declares threads, mem_mb and runtime (minutes), and
writes a benchmark file named after itself under results/benchmarks/."""

import re

import pytest

from tests.conftest import ROOT

RULE_FILES = sorted((ROOT / "workflow" / "rules").glob("*.smk"))
RULES = [(m.group(1), m.group(2)) for f in RULE_FILES
         for m in re.finditer(r"^rule (\w+):\n(.*?)(?=^rule |\Z)", f.read_text(), re.M | re.S)]


def test_rules_found():
    assert len(RULES) > 50


@pytest.mark.parametrize("name, body", RULES, ids=[n for n, _ in RULES])
def test_rule_declares_resources_and_benchmark(name, body):
    assert re.search(r"^    threads: \S", body, re.M), "no threads"
    mem = re.search(r"^        mem_mb=(\d+),", body, re.M)
    runtime = re.search(r"^        runtime=(\d+),", body, re.M)
    assert mem and 0 < int(mem.group(1)) <= 8000, "no mem_mb (MB)"
    assert runtime and 0 < int(runtime.group(1)) <= 240, "no runtime (minutes)"
    bench = re.search(rf'^    benchmark:\n        "results/benchmarks/{name}(_[\w{{}}]+)?\.tsv",', body, re.M)
    assert bench, "no benchmark file named after the rule"

"""The table of what each file holds, in the README of results/, stays true to the output
catalogue (src/fastcdpr/workflow/catalogue.py): every table of the catalogue (shards aside) has
a row naming the rule that writes it, and every table a row names is in the catalogue."""

import itertools
import re

from fastcdpr.workflow.catalogue import OUTPUTS
from tests.conftest import ROOT

TABLES = (".parquet", ".md")


def expand(item: str) -> list[str]:
    """``a/{b,c}.parquet`` -> [a/b.parquet, a/c.parquet]; ``<robot>`` written as ``{robot}``."""
    item = re.sub(r"<(\w+)>", r"{\1}", item)
    parts = re.split(r"\{([^{}]*,[^{}]*)\}", item)
    options = [[p] if i % 2 == 0 else p.split(",") for i, p in enumerate(parts)]
    return ["".join(choice) for choice in itertools.product(*options)]


def readme_rows() -> dict[str, set[str]]:
    """{table path: the rules its row names} from the table's rows (a file named without a
    folder is in the folder of the one before it)."""
    rows = {}
    for line in (ROOT / "results" / "README.md").read_text().splitlines():
        cells = [c.strip() for c in line.strip().strip("|").split("|")]
        if len(cells) != 3 or not cells[0].startswith("`"):
            continue
        rules = set(re.findall(r"`(\w+)`", cells[2]))
        folder = ""
        for item in re.findall(r"`([^`]+)`", cells[0]):
            for path in expand(item):
                if "/" in path:
                    folder = path.rsplit("/", 1)[0] + "/"
                else:
                    path = folder + path
                if path.endswith(TABLES):
                    rows[path] = rules
    return rows


def test_every_catalogued_table_has_its_row_with_its_rule():
    rows = readme_rows()
    missing = {o.path for o in OUTPUTS.values() if not o.temp and o.path.endswith(TABLES)} - set(rows)
    assert not missing, f"results/README.md has no row for {sorted(missing)}"
    wrong = {o.path: o.rule for o in OUTPUTS.values() if o.path in rows and o.rule not in rows[o.path]}
    assert not wrong, f"results/README.md names another rule for {wrong}"


def test_every_table_a_row_names_is_catalogued():
    """(results/benchmarks/, each rule's costs and their summary, is per rule and not catalogued.)"""
    catalogued = {o.path for o in OUTPUTS.values()}
    assert not {p for p in readme_rows() if not p.startswith("benchmarks/")} - catalogued

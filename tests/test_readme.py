"""The README's Python examples run as written: each ```python block is executed in a folder
that holds the repository's robots/ and config/ and a results table from tests/baseline/ (the
one the library example reads), so a renamed module or a changed signature fails here."""

import re
import shutil

import pytest

from fastcdpr.workflow.catalogue import OUTPUTS, results_path
from tests.conftest import ROOT

BLOCKS = re.findall(r"```python\n(.*?)```", (ROOT / "README.md").read_text(), flags=re.S)


def test_the_readme_has_its_examples():
    assert len(BLOCKS) >= 2


@pytest.mark.parametrize("block", BLOCKS, ids=[f"block{i}" for i in range(len(BLOCKS))])
def test_readme_example_runs(block, tmp_path, monkeypatch):
    for folder in ("robots", "config"):
        (tmp_path / folder).symlink_to(ROOT / folder)
    table = tmp_path / results_path("ufm_phimax")  # the table the library example reads
    table.parent.mkdir(parents=True)
    shutil.copy(ROOT / "tests" / "baseline" / OUTPUTS["ufm_phimax"].path, table)
    monkeypatch.chdir(tmp_path)
    exec(compile(block, "README.md", "exec"), {})

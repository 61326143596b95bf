import pandas as pd
import pytest
import yaml

from fastcdpr import scorecard
from fastcdpr.scorecard import _status, Measured
from tests.conftest import ROOT


@pytest.mark.parametrize(
    "entry, ours, status",
    [
        ({"value": 10.0, "tolerance": 0.5}, 10.4, "pass"),
        ({"value": 10.0, "tolerance": 0.5}, 10.6, "FAIL"),
        ({"value": 10.0, "tolerance": 0.5, "known_deviation": "because"}, 10.6, "known deviation"),
        ({"value": 10.0, "tolerance": 0.05, "tolerance_kind": "rel"}, 10.4, "pass"),
        ({"value": 10.0, "tolerance": 0.01, "tolerance_kind": "rel"}, 10.4, "FAIL"),
        ({"value": True}, True, "pass"),
        ({"value": True}, False, "FAIL"),
        ({"value": None}, 3.0, "reported"),
    ],
)
def test_status(entry, ours, status):
    assert _status(entry, Measured(ours, ""))[0] == status


def test_every_paper_value_has_a_measure_and_its_fields():
    entries = yaml.safe_load((ROOT / "config" / "paper_values.yaml").read_text())
    scorecard.register_all()
    ids = [e["id"] for e in entries]
    assert len(ids) == len(set(ids))
    for e in entries:
        assert e["id"] in scorecard.MEASURES, e["id"]
        assert {"paper", "where", "quantity"} <= e.keys(), e["id"]
        if isinstance(e.get("value"), (int, float)) and not isinstance(e["value"], bool):
            assert "tolerance" in e, e["id"]


def test_markdown_escapes_pipes_and_counts():
    card = pd.DataFrame(
        [dict(id="x", paper="ufm", where="Fig. 4", quantity="|a|", unit="deg", paper_value=1.0, paper_text="1.0",
              ours=1.0, ours_text="max |d| = 0", difference=0.0, tolerance=0.1, tolerance_kind="abs",
              status="pass", reason="")]
    )
    md = scorecard.to_markdown(card)
    assert "1 pass of 1 rows" in md and "max \\|d\\| = 0" in md
    assert all(line.count("|") - line.count("\\|") == 10 for line in md.splitlines() if line.startswith("| ufm"))

"""The scorecard: every number we reproduce beside the paper's.

``config/paper_values.yaml`` lists what the papers report (value, unit, tolerance, where).
Each entry's ``id`` names a *measure*, a function registered here with ``@measure`` that
computes our counterpart from the workflow's result tables. A row passes when ours is within
the tolerance (or, for a yes/no claim, equal); otherwise it is a known deviation when the
entry explains it (``known_deviation``), else it FAILS. Entries without a paper value
(figure-only features) are reported.
"""

from collections.abc import Callable
from dataclasses import dataclass

import numpy as np
import pandas as pd


@dataclass(frozen=True)
class Measured:
    value: float | bool | None  # ours, comparable with the paper's value
    text: str  # how ours reads, with any detail


@dataclass(frozen=True)
class Measure:
    inputs: tuple[str, ...]  # names of the result tables it reads
    compute: Callable[..., Measured]
    wants_paper: bool = False  # compute also takes paper=<the entry's value>


MEASURES: dict[str, Measure] = {}


def measure(measure_id: str, *inputs: str, paper: bool = False):
    """Register ``fn(*tables) -> Measured`` as the measure ``measure_id``; with ``paper=True``
    it is called as ``fn(*tables, paper=value)`` with the entry's value from paper_values.yaml
    (for a measure whose text compares with it), so no paper number is copied into code."""

    def register(fn):
        if measure_id in MEASURES:
            raise ValueError(f"measure {measure_id!r} registered twice")
        MEASURES[measure_id] = Measure(tuple(inputs), fn, paper)
        return fn

    return register


def register_all() -> None:
    """Import every study module of this package, which registers its measures."""
    import importlib
    import pkgutil

    for info in pkgutil.iter_modules(__path__):
        importlib.import_module(f"{__name__}.{info.name}")


def _status(entry: dict, ours: Measured) -> tuple[str, float]:
    paper = entry.get("value")
    if paper is None or ours.value is None:
        return "reported", np.nan
    if isinstance(paper, bool) or isinstance(ours.value, bool):
        ok, diff = bool(paper) == bool(ours.value), np.nan
    else:
        diff = float(ours.value) - float(paper)
        scale = abs(float(paper)) if entry.get("tolerance_kind", "abs") == "rel" else 1.0
        ok = abs(diff) <= float(entry["tolerance"]) * scale
    if ok:
        return "pass", diff
    return ("known deviation" if entry.get("known_deviation") else "FAIL"), diff


def build(entries: list[dict], tables: dict[str, pd.DataFrame]) -> pd.DataFrame:
    """The scorecard frame for ``entries`` (from paper_values.yaml), given the result tables
    by name (each with its provenance in ``attrs['provenance']``). Raises KeyError naming an
    entry whose measure or table is missing."""
    register_all()
    rows = []
    for entry in entries:
        if entry["id"] not in MEASURES:
            raise KeyError(f"paper_values.yaml entry {entry['id']!r}: no measure of that name")
        m = MEASURES[entry["id"]]
        missing = [name for name in m.inputs if name not in tables]
        if missing:
            raise KeyError(f"paper_values.yaml entry {entry['id']!r} needs result tables {missing}")
        args = [tables[name] for name in m.inputs]
        ours = m.compute(*args, paper=entry.get("value")) if m.wants_paper else m.compute(*args)
        status, diff = _status(entry, ours)
        paper = entry.get("value")
        rows.append(
            {
                "id": entry["id"],
                "paper": entry["paper"],
                "where": entry["where"],
                "quantity": entry["quantity"],
                "unit": entry.get("unit", ""),
                "paper_value": float(paper) if paper is not None else np.nan,
                "paper_text": entry.get("text", "" if paper is None else f"{paper}"),
                "ours": float(ours.value) if ours.value is not None else np.nan,
                "ours_text": ours.text,
                "difference": diff,
                "tolerance": float(entry.get("tolerance", np.nan)),
                "tolerance_kind": entry.get("tolerance_kind", "abs"),
                "status": status,
                "reason": entry.get("known_deviation", "") if status == "known deviation" else entry.get("note", ""),
            }
        )
    return pd.DataFrame(rows)


def to_markdown(card: pd.DataFrame) -> str:
    """The scorecard as a Markdown table (for results/scorecard.md and the README)."""
    counts = card["status"].value_counts()
    lines = [
        "# Scorecard: ours beside the papers'",
        "",
        ", ".join(f"{n} {s}" for s, n in counts.items()) + f" of {len(card)} rows.",
        "",
        "| paper | where | quantity | paper | ours | difference | tolerance | status | why / note |",
        "|---|---|---|---|---|---|---|---|---|",
    ]
    cell = lambda text: str(text).strip().replace("|", "\\|")  # noqa: E731
    for r in card.itertuples():
        tol = "" if np.isnan(r.tolerance) else f"{r.tolerance:g}{' (rel)' if r.tolerance_kind == 'rel' else ''}"
        diff = "" if np.isnan(r.difference) else f"{r.difference:+.4g}"
        unit = f" {r.unit}" if r.unit else ""
        lines.append(
            f"| {r.paper} | {cell(r.where)} | {cell(r.quantity)} | {cell(r.paper_text)}{unit if r.paper_text else ''} | "
            f"{cell(r.ours_text)} | {diff} | {tol} | {r.status} | {cell(r.reason)} |"
        )
    return "\n".join(lines) + "\n"

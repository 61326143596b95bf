"""results/aas_telemetry/table6.md: Table 6 in the paper's layout (RMS error per cable, kN)
with the paper's rows (from config/paper_values.yaml) beside ours, and the fitted mass centre."""

import pandas as pd

from fastcdpr.papers.aas.telemetry_compare import COMPARISONS

LABELS = {  # ours: the paper's row name
    "model_attitude": ("model attitude", "AAS"),
    "measured_attitude": ("measured attitude", "AAS with actual attitudes"),
    "fitted_mass_centre": ("measured attitude, fitted mass centre", "AAS with actual attitudes and corrected coordinates"),
}


def table6_markdown(table6: pd.DataFrame, mass_centre: pd.DataFrame, paper_values: list[dict], source: str) -> str:
    """The Markdown page; ``source`` names the telemetry compared."""
    paper = {e["id"]: e.get("text", "") for e in paper_values if e["id"].startswith("aas.table6_")}
    rms = table6.set_index(["comparison", "method", "cable"])["rms_kN"]
    cables = sorted(table6["cable"].unique())
    lines = [
        "# aas Table 6: RMS error of the cable forces against the measured ones (kN)",
        "",
        f"Telemetry: {source}. Paper: FAST's measured forces (not public).",
        "",
        "| row | " + " | ".join(f"cable {c}" for c in cables) + " |",
        "|---|" + "---|" * len(cables),
    ]
    for comparison in COMPARISONS:
        ours, theirs = LABELS[comparison]
        lines.append(f"| {ours}: paper ('{theirs}') | " + " | ".join(paper.get(f"aas.table6_{comparison}_cable{c}", "") for c in cables) + " |")
        for method, name in (("aas", "AAS"), ("iteration", "iteration method")):
            lines.append(f"| {ours}: ours, {name} | " + " | ".join(f"{rms[(comparison, method, c)]:.3f}" for c in cables) + " |")
    counts = table6.iloc[0]
    lines += [
        "",
        f"Samples: {counts['samples_used']} used, {counts['samples_flagged']} flagged exclude, "
        f"{counts['samples_no_equilibrium']} without a cable equilibrium.",
        "",
        "## Fitted mass centre (m)",
        "",
        "| axis | nominal | estimate | standard error | interval | true | identifiability |",
        "|---|---|---|---|---|---|---|",
    ]
    for r in mass_centre.itertuples():
        interval = f"[{r.ci_low_m:.4f}, {r.ci_high_m:.4f}] ({100 * r.confidence:g} %)" if r.identifiable else ""
        std = f"{r.std_m:.4f}" if r.identifiable else ""
        true = "" if pd.isna(r.true_m) else f"{r.true_m:g}"
        lines.append(f"| {r.axis} | {r.nominal_m:g} | {r.estimate_m:.4f} | {std} | {interval} | {true} | {r.statement} |")
    lines += ["", f"Paper: {paper.get('aas.table6_mass_centre', '')}.", ""]
    return "\n".join(lines)

"""Figures of the telemetry comparison (aas Figs. 12-14), drawn from samples.parquet only."""

import pandas as pd
from matplotlib.figure import Figure

from fastcdpr.papers.aas.figures import COLOURS
from fastcdpr.core.plotting.style import figure

TITLES = {
    "model_attitude": "AAS, attitude rule, nominal mass centre (Fig. 12)",
    "measured_attitude": "AAS, measured attitude (Fig. 13)",
    "fitted_mass_centre": "AAS, measured attitude, fitted mass centre (Fig. 14)",
}


def comparison_figure(samples: pd.DataFrame, comparison: str, method: str = "aas") -> Figure:
    """Left: the six model tensions (lines) and the measured ones (dots) at the measured end
    against time; right: the relative error (model - measured) / measured. Excluded samples
    are not drawn."""
    fig, (left, right) = figure("wide", ncols=2)
    part = samples[(samples["comparison"] == comparison) & (samples["method"] == method) & (samples["exclusion"] == "")]
    for cable, cab in part.groupby("cable"):
        c = COLOURS[int(cable) - 1]
        cab = cab.sort_values("time_s")
        left.plot(cab["time_s"], cab["measured_kN"], ".", ms=1.5, color=c, alpha=0.5)
        left.plot(cab["time_s"], cab["model_kN"], color=c, label=f"cable {cable}")
        right.plot(cab["time_s"], cab["relative_error_pct"], color=c, lw=0.8, label=f"cable {cable}")
    left.plot([], [], "-", color="k", label="model")
    left.plot([], [], ".", color="k", label="measured")
    ends = ", ".join(sorted(part["measured_end"].unique()))
    left.set_xlabel("time (s)")
    left.set_ylabel(f"cable tension at the {ends} end (kN)")
    left.set_title(TITLES[comparison])
    fig.legend(*left.get_legend_handles_labels(), loc="outside lower center", ncol=8)
    right.set_xlabel("time (s)")
    right.set_ylabel("(model - measured) / measured (%)")
    right.set_title("relative error")
    return fig

"""The one plotting style of every figure, made for byte-identical reruns and reading at a glance.

Agg backend, matplotlib defaults reset, DejaVu Sans (shipped with matplotlib), fixed size
and DPI, no software tag or timestamp in the PNG, atomic save. Before saving, every colour bar
gets ticks at round values and the figure is checked for labelled axes and titles.
"""

import math
import string

import matplotlib

matplotlib.use("Agg")

import matplotlib.patheffects as patheffects  # noqa: E402
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
from matplotlib.figure import Figure  # noqa: E402
from matplotlib.ticker import MaxNLocator  # noqa: E402

from fastcdpr.core.io import atomic_path  # noqa: E402

DPI = 120
SIZES = {"single": (6.4, 4.8), "polar": (6.0, 6.0), "wide": (10.0, 4.2), "grid": (10.0, 6.6)}
STYLE = {
    "font.family": "DejaVu Sans",
    "font.size": 9,
    "axes.titlesize": 10,
    "axes.grid": True,
    "grid.alpha": 0.35,
    "lines.linewidth": 1.4,
    "legend.fontsize": 8,
    "legend.frameon": False,
    "savefig.dpi": DPI,
    "figure.dpi": DPI,
    "image.cmap": "viridis",
    "svg.hashsalt": "fastcdpr",
    "path.simplify": False,
}


def figure(size: str = "single", **subplot_kw) -> tuple[Figure, object]:
    """A new figure of one of the fixed ``SIZES`` with the project style; returns (fig, axes)
    like ``plt.subplots``, whose keyword arguments pass through."""
    matplotlib.rcdefaults()
    matplotlib.rcParams.update(STYLE)
    return plt.subplots(figsize=SIZES[size], layout="constrained", **subplot_kw)


def panels(names: list[str], nrows: int = 2) -> tuple[Figure, list[tuple]]:
    """A "grid" figure of one panel per name in ``nrows`` rows, the panels left over hidden:
    (fig, [(ax, name, "(a)"), ...]), each with the letter of its title."""
    fig, axes = figure("grid", nrows=nrows, ncols=max(1, math.ceil(len(names) / nrows)), squeeze=False)
    axes = axes.ravel()
    for ax in axes[len(names):]:
        ax.set_visible(False)
    return fig, [(ax, name, f"({string.ascii_lowercase[k]})") for k, (ax, name) in enumerate(zip(axes, names))]


def polar_axes(ax, radial_label: str, angle_label: str | None = None, rmax: float | None = None) -> None:
    """Make a polar axes read at a glance: at most five radial ticks, their labels outlined
    in white so they stand off the data, the radial quantity named with its unit (as the y
    label) and the angle, if given, as the x label; ``rmax`` fixes the outer radius."""
    if rmax is not None:
        ax.set_rlim(0, rmax)
    ax.yaxis.set_major_locator(MaxNLocator(nbins=5, steps=[1, 2, 5, 10], prune="lower"))
    ax.set_rlabel_position(22.5)
    outline = [patheffects.withStroke(linewidth=2.5, foreground="white")]
    for tick in ax.yaxis.get_major_ticks():
        tick.label1.set_path_effects(outline)
        tick.label1.set_fontsize(7)
    ax.set_ylabel(radial_label, labelpad=34)  # clear of the 180-degree label
    if angle_label:
        ax.set_xlabel(angle_label)


def _colorbars(fig: Figure) -> list:
    """The colour bars of ``fig`` (found through the artist each describes, or its own axes)."""
    found = []
    for ax in fig.axes:
        for artist in (*ax.collections, *ax.images):
            cb = getattr(artist, "colorbar", None)
            if cb is not None and cb not in found:
                found.append(cb)
        cb = getattr(ax, "_colorbar", None)  # a colour bar of a free ScalarMappable draws no artist
        if cb is not None and cb not in found:
            found.append(cb)
    return found


def round_colorbar_ticks(fig: Figure, nbins: int = 6) -> None:
    """Put every colour bar's ticks at round values (steps 1, 2 or 5 x 10^k) instead of at
    contour levels such as 0.0375, 0.1125."""
    for cb in _colorbars(fig):
        cb.locator = MaxNLocator(nbins=nbins, steps=[1, 2, 5, 10])
        cb.update_ticks()


def _label_nearby(ax, plots: list, axis: str) -> bool:
    """Whether ``ax`` or a plot in its grid column (x) or row (y) has a label on ``axis``:
    panels of a grid may share their outer labels."""
    if getattr(ax, f"get_{axis}label")():
        return True
    spec = ax.get_subplotspec()
    if spec is None or ax.name != "rectilinear":
        return False
    span = (lambda s: s.colspan) if axis == "x" else (lambda s: s.rowspan)
    for other in plots:
        s = other.get_subplotspec()
        if other.name == "rectilinear" and s is not None and set(span(s)) & set(span(spec)):
            if getattr(other, f"get_{axis}label")():
                return True
    return False


def unlabelled(fig: Figure) -> list[str]:
    """What a reader would miss: each visible plot without a title (a suptitle counts for a
    single plot) or without a label on its x and y axes (z too in 3-D; on a polar plot the
    radial one), where grid panels may share the label of their column or row, and each
    colour bar without a label."""
    colorbar_axes = {cb.ax for cb in _colorbars(fig)}
    plots = [ax for ax in fig.axes if ax.get_visible() and ax not in colorbar_axes]
    problems = []
    for i, ax in enumerate(plots):
        title = ax.get_title() or ax.get_title("left") or ax.get_title("right")
        if not (title or (fig.get_suptitle() and len(plots) == 1)):
            problems.append(f"axes {i}: no title")
        needed = {"3d": ("x", "y", "z"), "polar": ("y",)}.get(ax.name, ("x", "y"))
        problems += [f"{title or f'axes {i}'}: no {axis} label" for axis in needed if not _label_nearby(ax, plots, axis)]
    problems += ["a colour bar without a label" for ax in colorbar_axes if ax.get_visible() and not (ax.get_ylabel() or ax.get_xlabel())]
    return problems


def save(fig: Figure, path) -> None:
    """Save ``fig`` as PNG at the fixed DPI, without metadata that changes between runs, after
    rounding its colour-bar ticks; raises ValueError naming every unlabelled axis or title."""
    round_colorbar_ticks(fig)
    problems = unlabelled(fig)
    if problems:
        plt.close(fig)
        raise ValueError(f"{path}: figure not readable at a glance: " + "; ".join(problems))
    with atomic_path(path) as tmp:
        fig.savefig(tmp, format="png", dpi=DPI, metadata={"Software": None})
    plt.close(fig)


def limits_3d(ax, points, pad: float = 0.05, equal_scale: bool = False) -> None:
    """Set a 3-D axes' limits to the box of ``points`` (n, 3) widened by ``pad`` of each span.
    mplot3d's autoscaling with polygon collections did not always give the same limits for the
    same data, so every 3-D figure sets them itself; ``equal_scale`` also sets the box aspect
    to the spans (one unit is one length on every axis)."""
    points = np.asarray(points, dtype=float).reshape(-1, 3)
    lo, hi = points.min(axis=0), points.max(axis=0)
    margin = pad * np.maximum(hi - lo, 1e-9)
    ax.set_xlim3d(lo[0] - margin[0], hi[0] + margin[0])
    ax.set_ylim3d(lo[1] - margin[1], hi[1] + margin[1])
    ax.set_zlim3d(lo[2] - margin[2], hi[2] + margin[2])
    if equal_scale:
        ax.set_box_aspect(tuple(hi - lo + 2 * margin))

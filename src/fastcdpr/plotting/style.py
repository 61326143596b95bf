"""The one plotting style of every figure, made for byte-identical reruns.

Agg backend, matplotlib defaults reset, DejaVu Sans (shipped with matplotlib), fixed size
and DPI, no software tag or timestamp in the PNG, atomic save.
"""

import matplotlib

matplotlib.use("Agg")

import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
from matplotlib.figure import Figure  # noqa: E402

from fastcdpr.io import atomic_path  # noqa: E402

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


def save(fig: Figure, path) -> None:
    """Save ``fig`` as PNG at the fixed DPI, without metadata that changes between runs."""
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

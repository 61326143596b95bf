import numpy as np
import pandas as pd

from fastcdpr.plotting.style import save
from fastcdpr.plotting.ufm import fig04_phimax, fig09_critical_wrenches


def _frame():
    theta = np.arange(0, 361, 1.0)
    phi = 40 + 5 * np.cos(np.radians(3 * theta))
    pso = np.where(theta % 10 == 0, phi, np.nan)
    return pd.DataFrame({"theta_deg": theta, "phi_max_deg": phi, "phi_max_connected_deg": phi, "phi_max_pso_deg": pso})


def test_figures_are_byte_identical_on_rerun_and_untagged(tmp_path):
    save(fig04_phimax(_frame()), tmp_path / "a.png")
    save(fig04_phimax(_frame()), tmp_path / "b.png")
    a, b = (tmp_path / "a.png").read_bytes(), (tmp_path / "b.png").read_bytes()
    assert a == b
    assert b"Software" not in a and b"matplotlib" not in a.lower()


def _disturbance(phi_deg: float) -> pd.DataFrame:
    """A toy disturbance table at one tilt: critical forces whose direction turns with theta,
    bunched so that several azimuth labels would share a place."""
    rows = []
    for method, scale in (("paper", 1.0), ("worst_case", 0.9)):
        for theta in np.arange(0.0, 360.0, 10.0):
            a = np.radians(theta / 3.0)  # directions cover a third of the circle only
            f = scale * 0.1 * np.array([np.cos(a), np.sin(a), 0.2])
            rows.append({"phi_deg": phi_deg, "theta_deg": theta, "method": method, "force_x_mg": f[0], "force_y_mg": f[1],
                         "force_z_mg": f[2], "moment_x_mg_m": f[1] / 4, "moment_y_mg_m": -f[0] / 4, "moment_z_mg_m": f[2] / 4})
    return pd.DataFrame(rows)


def test_fig09_labels_every_axis_has_a_theta_colour_bar_and_no_overlapping_azimuth_labels():
    fig = fig09_critical_wrenches(_disturbance(42.5), 42.5)
    fig.canvas.draw()
    panels = [ax for ax in fig.axes if ax.get_label() != "<colorbar>"]
    assert len(panels) == 3
    for ax in panels:
        assert ax.get_xlabel() and ax.get_ylabel() and (ax.name != "3d" or ax.get_zlabel())
    bars = [ax for ax in fig.axes if ax.get_label() == "<colorbar>"]
    assert len(bars) == 1 and "theta" in bars[0].get_ylabel()
    labels = [t for t in panels[2].texts if t.get_text().isdigit()]
    assert len(labels) >= 2
    boxes = [t.get_window_extent() for t in labels]
    assert not any(a.overlaps(b) for i, a in enumerate(boxes) for b in boxes[i + 1:])
    assert "phi = 42.5 deg" in fig._suptitle.get_text()

import numpy as np
import pandas as pd

from fastcdpr.plotting.style import save
from fastcdpr.plotting.ufm import fig04_phimax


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

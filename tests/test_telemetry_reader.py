"""The strict telemetry reader: a good file reads back in SI units; every kind of bad file is
refused with the column (and row) named."""

from dataclasses import replace

import numpy as np
import pandas as pd
import pytest

from fastcdpr.core.rotations import euler_matrix
from fastcdpr.core.telemetry.reader import TelemetryError, read_telemetry
from fastcdpr.papers.aas.settings import telemetry_limits_from_config


@pytest.fixture(scope="module")
def limits(config):
    return telemetry_limits_from_config(config["aas_telemetry"]["limits"])


@pytest.fixture
def good():
    """A small valid telemetry table (forces in kN, angles in deg)."""
    n = 12
    ang = np.radians(90.0 + 30.0 * np.arange(n))
    frame = pd.DataFrame(
        {
            "time_s": 10.0 * np.arange(n),
            "x_m": 71.11 * np.cos(ang),
            "y_m": 71.11 * np.sin(ang),
            "z_m": np.full(n, 156.73),
            "yaw_deg": np.linspace(-3.0, 3.0, n),
            "pitch_deg": np.linspace(5.0, -5.0, n),
            "roll_deg": np.full(n, 2.0),
            **{f"force_{c}_kN": 100.0 + 10.0 * c + np.arange(n) for c in range(1, 7)},
            "force_end": "cabin",
        }
    )
    return frame


def write(frame: pd.DataFrame, path, kind: str):
    path = path / f"telemetry.{kind}"
    frame.to_csv(path, index=False) if kind == "csv" else frame.to_parquet(path, index=False)
    return path


def refused(frame, tmp_path, limits, kind="csv") -> str:
    with pytest.raises(TelemetryError) as err:
        read_telemetry(write(frame, tmp_path, kind), limits)
    return str(err.value)


@pytest.mark.parametrize("kind", ["csv", "parquet"])
def test_good_file_reads_in_si_units(good, tmp_path, limits, kind):
    tel = read_telemetry(write(good, tmp_path, kind), limits)
    assert np.allclose(tel.force[:, 2], 1e3 * good["force_3_kN"])
    assert np.allclose(tel.position[:, 1], good["y_m"])
    angles = np.radians(good[["yaw_deg", "pitch_deg", "roll_deg"]].to_numpy())
    assert np.allclose(tel.rotation, euler_matrix("ZYX", angles))
    assert list(tel.end) == ["cabin"] * len(good) and not tel.excluded.any()


def test_accepted_units_convert(good, tmp_path, limits):
    other = good.rename(columns={"force_2_kN": "force_2_N", "roll_deg": "roll_rad"})
    other["force_2_N"] *= 1e3
    other["roll_rad"] = np.radians(other["roll_rad"])
    a = read_telemetry(write(good, tmp_path, "csv"), limits)
    b = read_telemetry(write(other, tmp_path, "parquet"), limits)
    assert np.allclose(a.force, b.force) and np.allclose(a.rotation, b.rotation)


@pytest.mark.parametrize("kind", ["csv", "parquet"])
def test_missing_column(good, tmp_path, limits, kind):
    msg = refused(good.drop(columns="force_3_kN"), tmp_path, limits, kind)
    assert "missing column force_3_<unit>" in msg


def test_every_missing_column_is_named_in_the_one_line(good, tmp_path, limits):
    msg = refused(good[["time_s", "x_m"]], tmp_path, limits)
    assert ("missing columns y_<unit>, z_<unit> (length; unit m); missing columns yaw_<unit>, pitch_<unit>, roll_<unit> "
            "(angle; unit deg or rad); missing columns force_1_<unit>, force_2_<unit>, force_3_<unit>, force_4_<unit>, "
            "force_5_<unit>, force_6_<unit> (force; unit kN or N); missing column 'force_end'") in msg
    assert "more problems" not in msg and "\n" not in msg


def test_misnamed_column(good, tmp_path, limits):
    msg = refused(good.rename(columns={"pitch_deg": "Pitch_deg"}), tmp_path, limits)
    assert "'Pitch_deg': not in the telemetry schema" in msg and "missing column pitch_<unit>" in msg


@pytest.mark.parametrize("old, new", [("force_1_kN", "force_1_lbf"), ("z_m", "z_mm"), ("time_s", "time_ms")])
def test_unit_that_does_not_fit(good, tmp_path, limits, old, new):
    msg = refused(good.rename(columns={old: new}), tmp_path, limits)
    assert f"column {new!r}: unit" in msg and "does not fit" in msg


def test_same_quantity_twice(good, tmp_path, limits):
    frame = good.assign(force_1_N=1e3 * good["force_1_kN"])
    assert "force_1 is already given by column 'force_1_kN'" in refused(frame, tmp_path, limits)


def test_missing_force_end(good, tmp_path, limits):
    assert "missing column 'force_end'" in refused(good.drop(columns="force_end"), tmp_path, limits)


@pytest.mark.parametrize("kind", ["csv", "parquet"])
def test_nan_sample_named_by_column_and_row(good, tmp_path, limits, kind):
    good.loc[7, "force_2_kN"] = np.nan
    msg = refused(good, tmp_path, limits, kind)
    assert "'force_2_kN': NaN or infinite sample at row 7" in msg


def test_text_in_a_numeric_column(good, tmp_path, limits):
    good["x_m"] = good["x_m"].astype(object)
    good.loc[3, "x_m"] = "12,5"
    assert "'x_m': not a number at row 3 (line 5)" in refused(good, tmp_path, limits)


def test_text_column_in_parquet(good, tmp_path, limits):
    good["y_m"] = good["y_m"].astype(str)
    assert "'y_m': must be numeric" in refused(good, tmp_path, limits, "parquet")


def test_time_not_increasing(good, tmp_path, limits):
    good.loc[5, "time_s"] = good.loc[4, "time_s"]
    assert "'time_s': time does not increase at row 5" in refused(good, tmp_path, limits)


def test_negative_force(good, tmp_path, limits):
    good.loc[2, "force_4_kN"] = -5.0
    assert "'force_4_kN': force <= 0 (a cable cannot push) at row 2" in refused(good, tmp_path, limits)


def test_force_outside_tension_bounds(good, tmp_path, limits):
    hi = limits.tension_bounds_kN[1]
    good.loc[[1, 9], "force_6_kN"] = hi + 1.0
    assert "'force_6_kN': force outside the tension bounds" in (msg := refused(good, tmp_path, limits))
    assert "rows 1 (line 3), 9 (line 11)" in msg


def test_position_outside_workspace(good, tmp_path, limits):
    good.loc[4, "x_m"] = limits.max_radius_m + 5.0
    good.loc[6, "z_m"] = limits.z_range_m[1] + 1.0
    msg = refused(good, tmp_path, limits)
    assert "'x_m', 'y_m': position outside the workspace" in msg and "at row 4" in msg
    assert "'z_m': position outside the workspace" in msg and "at row 6" in msg


def test_bad_force_end_and_exclude_values(good, tmp_path, limits):
    good.loc[3, "force_end"] = "winch"
    good["exclude"] = ["maybe"] + ["0"] * (len(good) - 1)
    msg = refused(good, tmp_path, limits)
    assert "'force_end': must be cabin or tower at row 3" in msg and "'exclude': must be true/false or 1/0 at row 0" in msg


def test_exclude_flags_are_read(good, tmp_path, limits):
    good["exclude"] = [i in (2, 5) for i in range(len(good))]
    tel = read_telemetry(write(good, tmp_path, "csv"), limits)
    assert list(np.flatnonzero(tel.excluded)) == [2, 5] and tel.time.size == len(good)


def test_size_limits(good, tmp_path, limits):
    assert "more than the limit of 5 samples" in refused(good, tmp_path, replace(limits, max_samples=5))
    assert "more than the limit of 5 samples" in refused(good, tmp_path, replace(limits, max_samples=5), "parquet")
    assert "MB, more than the limit" in refused(good, tmp_path, replace(limits, max_megabytes=1e-4))


def test_unknown_format_and_missing_file(good, tmp_path, limits):
    path = tmp_path / "telemetry.json"
    good.to_json(path)
    with pytest.raises(TelemetryError, match="must be a .parquet or .csv file"):
        read_telemetry(path, limits)
    with pytest.raises(TelemetryError, match="does not exist"):
        read_telemetry(tmp_path / "none.csv", limits)


def test_the_telemetry_file_is_read_where_it_points_and_validated_as_telemetry(good, tmp_path, limits, monkeypatch):
    """The decided path policy (fastcdpr.papers.aas.config_checks.file_errors): a path written in the
    user's own config is read relative to the working folder, outside it too, or absolute,
    through symbolic links; it is only read, then validated, so /etc/passwd is not telemetry."""
    from fastcdpr.papers.aas.config_checks import file_errors

    work = tmp_path / "work"
    work.mkdir()
    good.to_csv(tmp_path / "outside.csv", index=False)
    (work / "passwd.csv").symlink_to("/etc/passwd")
    monkeypatch.chdir(work)
    for path in ("../outside.csv", str(tmp_path / "outside.csv"), "passwd.csv"):
        assert file_errors({"telemetry_file": path}) == [], path  # the pre-job check: the file exists
    assert read_telemetry("../outside.csv", limits).force.shape == (len(good), 6)
    assert read_telemetry(tmp_path / "outside.csv", limits).time.size == len(good)
    with pytest.raises(TelemetryError, match=r"^passwd.csv(:\d+)?: not a (telemetry table|readable CSV table)"):
        read_telemetry("passwd.csv", limits)
    assert file_errors({"telemetry_file": "../none.csv"}) == [
        "aas_telemetry.telemetry_file: no such file '../none.csv' (relative to the working folder)"]

import pandas as pd
import pytest

from fastcdpr import __version__
from fastcdpr.core.io import atomic_path, read_parquet, write_parquet


def test_parquet_round_trip_keeps_data_and_provenance(tmp_path):
    frame = pd.DataFrame({"theta_deg": [0.0, 1.0], "cable": pd.array([1, pd.NA], dtype="Int64"), "bound": ["lower", None]})
    section = {"model": {"mass_kg": 3000.0}, "list": [1, 2]}
    write_parquet(frame, tmp_path / "sub" / "x.parquet", section, seed=42)
    back, meta = read_parquet(tmp_path / "sub" / "x.parquet")
    pd.testing.assert_frame_equal(back, frame, check_dtype=False)
    assert back["cable"].isna().tolist() == [False, True]
    assert meta["config"] == section and meta["seed"] == 42 and meta["version"] == __version__
    assert "git_commit" in meta


def test_failed_write_leaves_no_file(tmp_path):
    target = tmp_path / "y.parquet"
    with pytest.raises(RuntimeError):
        with atomic_path(target) as tmp:
            tmp.write_text("half")
            raise RuntimeError("job died")
    assert list(tmp_path.iterdir()) == []

"""Strict reader of a telemetry table (Parquet or CSV), one row per sample. The schema:

=====================  =========================================================================
column                 meaning
=====================  =========================================================================
``time_s``             sample time, strictly increasing (s)
``x_m, y_m, z_m``      cabin position r_p, the origin O' of the cabin frame (m)
``yaw_<u>``,           measured cabin attitude, intrinsic Z-Y-X Euler angles
``pitch_<u>``,         (``R = R_z(yaw) R_y(pitch) R_x(roll)``); unit ``<u>`` deg or rad
``roll_<u>``
``force_1_<u>`` ..     measured tension of cables 1-6 (aas eq (2) numbering); unit ``<u>`` kN or N
``force_6_<u>``
``force_end``          where the six forces are measured: ``cabin`` (lower end, at the cabin
                       anchor A_i, as on FAST) or ``tower`` (upper end, at the tower top B_i)
``exclude``            optional: true/1 for a sample left out on purpose (counted, not dropped)
=====================  =========================================================================

Anything else is refused with a :class:`TelemetryError`, one line naming the file and the
column (and the rows): a missing, misnamed or unknown column, a unit that does not fit,
non-numeric or NaN values, time not increasing, a force <= 0 or outside the tension bounds, a
position outside the workspace, a file or table over the size limits, and a file that is not
the table its suffix says (empty, not UTF-8 text, unterminated quotes, Parquet bytes in a
.csv, a truncated or damaged Parquet file, a column name written twice). The file is only
parsed as data.
"""

import io
import os
import re
from collections import Counter
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import pandas as pd
import pyarrow as pa
import pyarrow.parquet as pq

from fastcdpr.core.refusals import FileRefused
from fastcdpr.core.rotations import euler_matrix
from fastcdpr.core.safe_yaml import NotTextError, decode_text
from fastcdpr.core.telemetry.model import ENDS

CABLES = range(1, 7)
UNITS = {  # quantity kind -> accepted unit -> factor to SI
    "time": {"s": 1.0},
    "length": {"m": 1.0},
    "angle": {"deg": np.pi / 180.0, "rad": 1.0},
    "force": {"kN": 1e3, "N": 1.0},
}
QUANTITIES = {
    "time": "time",
    "x": "length",
    "y": "length",
    "z": "length",
    "yaw": "angle",
    "pitch": "angle",
    "roll": "angle",
    **{f"force_{c}": "force" for c in CABLES},
}
TEXT_COLUMNS = ("force_end", "exclude")
SHOWN_ROWS = 5
SHOWN_PROBLEMS = 10  # of a refusal's problems; SHOWN_ROWS of unknown columns
PARQUET_MAGIC = b"PAR1"  # the first and last four bytes of a Parquet file


@dataclass(frozen=True)
class TelemetryLimits:
    """What :func:`read_telemetry` refuses: a file over ``max_megabytes`` MB or
    ``max_samples`` samples, a force outside ``tension_bounds_kN`` (lower, upper) kN, a
    position beyond ``max_radius_m`` (horizontal) or outside ``z_range_m`` (lower, upper) m."""

    max_megabytes: float
    max_samples: int
    tension_bounds_kN: tuple[float, float]
    max_radius_m: float
    z_range_m: tuple[float, float]


class TelemetryError(FileRefused):
    """Bad telemetry; the message (one line) names the file, the column and the rows."""


def _refuse(path: Path, what: str, problems: list[str]):
    shown = "; ".join(problems[:SHOWN_PROBLEMS])
    more = f"; and {len(problems) - SHOWN_PROBLEMS} more problems" if len(problems) > SHOWN_PROBLEMS else ""
    raise TelemetryError(f"{path}: {what}: {shown}{more}")


@dataclass(frozen=True)
class Telemetry:
    """A checked telemetry table in SI units: ``time`` (n) s, ``position`` (n, 3) m,
    ``rotation`` (n, 3, 3) (from the yaw, pitch, roll columns), ``force`` (n, 6) N,
    ``end`` (n) str in ``ENDS``, ``excluded`` (n) bool, and the source file name."""

    time: np.ndarray
    position: np.ndarray
    rotation: np.ndarray
    force: np.ndarray
    end: np.ndarray
    excluded: np.ndarray
    source: str


def _rows(mask: np.ndarray, csv: bool) -> str:
    idx = np.flatnonzero(mask)
    shown = ", ".join(f"{i} (line {i + 2})" if csv else str(i) for i in idx[:SHOWN_ROWS])
    more = f" and {idx.size - SHOWN_ROWS} more" if idx.size > SHOWN_ROWS else ""
    return f"row{'s' if idx.size > 1 else ''} {shown}{more}"


def _csv_line(message: str) -> str:
    """``:N`` for the file line a pandas parser error names ("in line N", 1-based, or "at row
    N", 0-based from the header line), else ``""``."""
    if found := re.search(r"\bin line (\d+)", message):
        return f":{found.group(1)}"
    if found := re.search(r"\bat row (\d+)", message):
        return f":{int(found.group(1)) + 1}"
    return ""


def resolve_columns(names: list[str]) -> tuple[dict[str, tuple[str, float]], list[str]]:
    """Map each quantity of the schema to its column and SI factor; also the list of problems
    (missing, misnamed or unknown columns, units that do not fit)."""
    problems, found, unknown = [], {}, []
    pattern = re.compile(r"^(time|x|y|z|yaw|pitch|roll|force_[1-6])_(.+)$")
    for name, count in Counter(names).items():
        if count > 1:
            problems.append(f"column {name!r}: written {count} times")
    for name in names:
        match = pattern.match(name)
        if name in TEXT_COLUMNS:
            continue
        if not match:
            unknown.append(name)
            continue
        quantity, unit = match.groups()
        units = UNITS[QUANTITIES[quantity]]
        if unit not in units:
            problems.append(
                f"column {name!r}: unit {unit!r} does not fit a {QUANTITIES[quantity]}; "
                f"use {' or '.join(f'{quantity}_{u}' for u in units)}"
            )
        elif quantity in found:
            problems.append(f"column {name!r}: {quantity} is already given by column {found[quantity][0]!r}")
        else:
            found[quantity] = (name, units[unit])
    missing = [q for q in QUANTITIES if q not in found and not any(p.startswith(f"column '{q}_") for p in problems)]
    for kind in dict.fromkeys(QUANTITIES[q] for q in missing):  # one problem per kind: none hidden by SHOWN_PROBLEMS
        columns = [f"{q}_<unit>" for q in missing if QUANTITIES[q] == kind]
        problems.append(f"missing column{'s' if len(columns) > 1 else ''} {', '.join(columns)} ({kind}; unit {' or '.join(UNITS[kind])})")
    if "force_end" not in names:
        problems.append(f"missing column 'force_end' (where the forces are measured: {' or '.join(ENDS)})")
    if unknown:
        more = f" and {len(unknown) - SHOWN_ROWS} more" if len(unknown) > SHOWN_ROWS else ""
        problems.insert(0, f"column{'s' if len(unknown) > 1 else ''} {', '.join(map(repr, unknown[:SHOWN_ROWS]))}{more}: "
                        "not in the telemetry schema (misnamed?)")
    return found, problems


def _load_parquet(path: Path, raw: bytes, max_samples: int) -> pd.DataFrame:
    if len(raw) < 12 or not (raw.startswith(PARQUET_MAGIC) and raw.endswith(PARQUET_MAGIC)):
        text = " (ASCII text: a CSV file?)" if raw and raw[:256].isascii() else ""
        raise TelemetryError(f"{path}: not a Parquet file: {len(raw)} bytes without the PAR1 marker at both ends{text}")
    try:
        file = pq.ParquetFile(io.BytesIO(raw))
        names = file.schema_arrow.names
        if twice := [n for n, k in Counter(names).items() if k > 1]:
            raise TelemetryError(f"{path}: column {twice[0]!r} is written {Counter(names)[twice[0]]} times")
        if file.metadata.num_rows > max_samples:
            raise TelemetryError(f"{path}: {file.metadata.num_rows} samples, more than the limit of {max_samples} samples")
        return file.read().to_pandas()
    except (pa.ArrowException, OSError, ValueError) as err:
        if isinstance(err, TelemetryError):
            raise
        raise TelemetryError(f"{path}: a damaged Parquet file: {str(err).splitlines()[0]}") from None


def _load_csv(path: Path, raw: bytes, max_samples: int) -> pd.DataFrame:
    if raw.startswith(PARQUET_MAGIC):
        raise TelemetryError(f"{path}: Parquet bytes in a .csv file: name it .parquet")
    try:
        text = decode_text(raw, str(path))
    except NotTextError as err:
        raise TelemetryError(str(err)) from None
    if not text.strip():
        raise TelemetryError(f"{path}:1: empty: no header line (time_s, x_m, ...)")
    try:
        frame = pd.read_csv(io.StringIO(text), dtype=str, keep_default_na=False, nrows=max_samples + 1, comment=None)
    except (pd.errors.ParserError, ValueError) as err:
        raise TelemetryError(f"{path}{_csv_line(str(err))}: not a readable CSV table: {str(err).splitlines()[0]}") from None
    if len(frame) > max_samples:
        raise TelemetryError(f"{path}: more than the limit of {max_samples} samples")
    return frame


def _load(path: Path, max_samples: int) -> tuple[pd.DataFrame, bool]:
    """The raw table; CSV values are read as text (converted and checked by the caller)."""
    loaders = {".parquet": (_load_parquet, False), ".csv": (_load_csv, True)}
    if path.suffix.lower() not in loaders:
        raise TelemetryError(f"{path}: telemetry must be a .parquet or .csv file")
    load, csv = loaders[path.suffix.lower()]
    return load(path, path.read_bytes(), max_samples), csv


def _numeric(frame: pd.DataFrame, column: str, csv: bool, problems: list[str]) -> np.ndarray:
    raw = frame[column]
    bad = np.zeros(len(frame), dtype=bool)
    if csv:
        text = raw.str.strip()
        values = pd.to_numeric(text, errors="coerce").to_numpy(dtype=float)
        blank = text.str.lower().isin(["", "nan", "na", "null", "none"]).to_numpy()
        bad = np.isnan(values) & ~blank
        if bad.any():
            problems.append(f"column {column!r}: not a number at {_rows(bad, csv)}")
    elif pd.api.types.is_numeric_dtype(raw) and not pd.api.types.is_bool_dtype(raw):
        values = raw.to_numpy(dtype=float, na_value=np.nan)
    else:
        problems.append(f"column {column!r}: must be numeric, found {raw.dtype}")
        return np.full(len(frame), np.nan)
    missing = ~np.isfinite(values) & ~bad
    if missing.any():
        problems.append(f"column {column!r}: NaN or infinite sample at {_rows(missing, csv)}")
    return values


def _exclude_flags(frame: pd.DataFrame, csv: bool, problems: list[str]) -> np.ndarray:
    if "exclude" not in frame:
        return np.zeros(len(frame), dtype=bool)
    text = frame["exclude"].astype(str).str.strip().str.lower()
    truth = {"true": True, "1": True, "1.0": True, "false": False, "0": False, "0.0": False}
    bad = ~text.isin(list(truth)).to_numpy()
    if bad.any():
        problems.append(f"column 'exclude': must be true/false or 1/0 at {_rows(bad, csv)}")
    return text.map(truth).fillna(False).to_numpy(dtype=bool)


def read_telemetry(path, limits: TelemetryLimits) -> Telemetry:
    """Read and check the telemetry file ``path`` against ``limits``. Raises
    :class:`TelemetryError` listing every problem found."""
    path = Path(path)
    if not path.is_file():
        raise TelemetryError(f"telemetry file {str(path)!r} does not exist")
    size_mb = os.stat(path).st_size / 1e6
    if size_mb > limits.max_megabytes:
        raise TelemetryError(f"{path}: {size_mb:.1f} MB, more than the limit of {limits.max_megabytes} MB")
    frame, csv = _load(path, limits.max_samples)
    found, problems = resolve_columns([str(c) for c in frame.columns])
    if not found and "force_end" not in frame:
        first = f" (first: {str(frame.columns[0])[:40]!r})" if frame.shape[1] else ""
        raise TelemetryError(f"{path}: not a telemetry table: none of its {frame.shape[1]} columns{first} "
                             "is in the telemetry schema (time_s, x_m, ..., force_end)")
    if problems:
        _refuse(path, "bad columns", problems)
    if len(frame) < 2:
        raise TelemetryError(f"{path}: {len(frame)} samples; at least 2 are needed")
    values = {q: _numeric(frame, name, csv, problems) * factor for q, (name, factor) in found.items()}
    end = frame["force_end"].astype(str).str.strip().to_numpy()
    bad_end = ~np.isin(end, ENDS)
    if bad_end.any():
        problems.append(f"column 'force_end': must be {' or '.join(ENDS)} at {_rows(bad_end, csv)}")
    excluded = _exclude_flags(frame, csv, problems)
    t = values["time"]
    back = np.r_[False, ~(np.diff(t) > 0.0)] & np.isfinite(t) & np.isfinite(np.r_[t[0], t[:-1]])
    if back.any():
        problems.append(f"column {found['time'][0]!r}: time does not increase at {_rows(back, csv)}")
    lo, hi = (1e3 * v for v in limits.tension_bounds_kN)
    for c in CABLES:
        name, f = found[f"force_{c}"][0], values[f"force_{c}"]
        if (negative := f <= 0.0).any():
            problems.append(f"column {name!r}: force <= 0 (a cable cannot push) at {_rows(negative, csv)}")
        if (outside := ((f < lo) | (f > hi)) & ~negative).any():
            problems.append(
                f"column {name!r}: force outside the tension bounds {list(limits.tension_bounds_kN)} kN at {_rows(outside, csv)}"
            )
    radius = np.hypot(values["x"], values["y"])
    if (far := radius > limits.max_radius_m).any():
        problems.append(
            f"columns {found['x'][0]!r}, {found['y'][0]!r}: position outside the workspace "
            f"(horizontal radius > {limits.max_radius_m} m) at {_rows(far, csv)}"
        )
    z_lo, z_hi = limits.z_range_m
    if (off := (values["z"] < z_lo) | (values["z"] > z_hi)).any():
        problems.append(f"column {found['z'][0]!r}: position outside the workspace (z not in {list(limits.z_range_m)} m) at {_rows(off, csv)}")
    if problems:
        _refuse(path, "bad values", problems)
    angles = np.stack([values["yaw"], values["pitch"], values["roll"]], axis=-1)
    return Telemetry(
        time=t,
        position=np.stack([values["x"], values["y"], values["z"]], axis=-1),
        rotation=euler_matrix("ZYX", angles),
        force=np.stack([values[f"force_{c}"] for c in CABLES], axis=-1),
        end=end,
        excluded=excluded,
        source=path.name,
    )

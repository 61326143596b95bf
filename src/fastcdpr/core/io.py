"""Tidy results as Parquet files that carry their provenance.

The provenance is JSON in the Parquet schema metadata under the key ``fastcdpr``: the
config section the result was computed from, the package version, the git commit when the
code runs from a checkout, and the seed. Files are written atomically (temporary file in
the same folder, then rename), so a half-written file never looks finished; the temporary
file is created with the user's umask (as ``open`` would), so results are as readable as any
other file the user writes.
"""

import json
import os
import subprocess
import secrets
from contextlib import contextmanager
from pathlib import Path

import pandas as pd
import pyarrow as pa
import pyarrow.parquet as pq

from fastcdpr import __version__

METADATA_KEY = b"fastcdpr"


def git_commit() -> str | None:
    """The commit of the checkout this package runs from (with '+dirty' if modified), else None."""
    here = Path(__file__).resolve().parent
    try:
        run = lambda *args: subprocess.run(  # noqa: E731
            ["git", *args], cwd=here, capture_output=True, text=True, timeout=10, check=True
        ).stdout.strip()
        commit = run("rev-parse", "HEAD")
        return commit + ("+dirty" if run("status", "--porcelain", "--untracked-files=no") else "")
    except (OSError, subprocess.SubprocessError):
        return None


def provenance(config_section: dict, seed: int | None = None) -> dict:
    return {"config": config_section, "version": __version__, "git_commit": git_commit(), "seed": seed}


def _create_beside(path: Path) -> Path:
    """Create an empty, uniquely named hidden file beside ``path``. Unlike ``tempfile.mkstemp``
    (always mode 0600) the mode is 0666 less the umask, so the renamed result gets the
    permissions any file the user creates would get."""
    while True:
        tmp = path.parent / f".{path.name}.{secrets.token_hex(4)}.tmp"
        try:
            os.close(os.open(tmp, os.O_WRONLY | os.O_CREAT | os.O_EXCL, 0o666))
            return tmp
        except FileExistsError:
            continue


@contextmanager
def atomic_path(path: str | os.PathLike):
    """Yield a temporary path beside ``path``; rename it to ``path`` only if the block succeeds."""
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    tmp = _create_beside(path)
    try:
        yield Path(tmp)
        os.replace(tmp, path)
    finally:
        if os.path.exists(tmp):
            os.remove(tmp)


def write_parquet(frame: pd.DataFrame, path, config_section: dict, seed: int | None = None) -> None:
    """Write ``frame`` to ``path`` with provenance (see module docstring)."""
    table = pa.Table.from_pandas(frame, preserve_index=False)
    meta = dict(table.schema.metadata or {})
    meta[METADATA_KEY] = json.dumps(provenance(config_section, seed), sort_keys=True).encode()
    table = table.replace_schema_metadata(meta)
    with atomic_path(path) as tmp:
        pq.write_table(table, tmp)


def read_parquet(path) -> tuple[pd.DataFrame, dict]:
    """The frame and its provenance dict (empty if the file has none)."""
    table = pq.read_table(path)
    raw = (table.schema.metadata or {}).get(METADATA_KEY)
    return table.to_pandas(), (json.loads(raw) if raw else {})

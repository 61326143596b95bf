"""A seeded fuzzer of the files users bring (robot YAML, CASPR XML, telemetry CSV/Parquet, config
overlays): mutants of good files, each read as the library reads it and classed as

* ``refused``: the file's own error type (RobotFileError, TelemetryError, ConfigError) naming
  the file;
* ``crashed``: any other exception, or no answer within :data:`TIMEOUT_S`;
* ``silent``: loaded, but what was loaded breaks an invariant of its kind (a non-finite or
  unbounded number, unordered bounds, time not increasing), or a loaded robot's analyses at
  three poses do (tensions flagged feasible but out of bounds or off balance, feasible margins
  that are not finite); an analysis that raises is ``crashed``;
* ``accepted``: loaded and sound (a mutation that kept the file valid).

Deterministic: the mutants depend on the seed only. ``tests/test_fuzz_inputs.py`` runs it;
``python -m tests.fuzz_inputs [--seed N] [--show]`` prints the counts by file kind (it
runs against whatever ``fastcdpr`` is importable, so against an older checkout too).
"""

import argparse
import copy
import io
import random
import re
import signal
import tempfile
from collections import Counter
from contextlib import contextmanager
from pathlib import Path

import numpy as np
import pandas as pd
import yaml

ROOT = Path(__file__).resolve().parents[1]
CASPR = ROOT / "tests" / "data" / "caspr" / "models"
TIMEOUT_S = 10.0
REFUSALS = ("RobotFileError", "TelemetryError", "ConfigError")
SEED = 22
PER_KIND = {"robot YAML": 160, "CASPR XML": 90, "telemetry": 90, "config overlay": 40}

NUMBER = re.compile(r"(?<![\w.\-])-?\d+(\.\d+)?([eE][-+]?\d+)?(?![\w.])")
WORD = re.compile(r"[A-Za-z_]{3,}")
BAD_NUMBERS = [".nan", ".inf", "-.inf", "1.0e+400", "1" + "0" * 400, "-1", "0", "1.0e+300", "-1.0e+300", "1.0e+15",
               "1.0e-320", "abc", "", "1e400", "nan", "inf", "0x10"]
ALIAS_BOMB = "".join(f"{c}: &{c} [{', '.join([f'*{p}'] * 9 if p else ['x'] * 9)}]\n"
                     for p, c in zip([None, *"abcdefgh"], "abcdefghi"))
YAML_BOMBS = [ALIAS_BOMB, "loop: &a [*a]\n", "deep: " + "[" * 100_000 + "\n", "big: " + "1" * 5000 + "\n",
              "obj: !!python/object/apply:os.system ['true']\n", "tab:\t1\n", "? [a, b]\n: 1\n"]
XML_BOMBS = ['<!DOCTYPE c [<!ENTITY a "aaaaaaaaaa"><!ENTITY b "&a;&a;&a;&a;&a;&a;&a;&a;">]>\n',
             '<!DOCTYPE c [<!ENTITY e SYSTEM "file:///etc/passwd">]>\n']


# --------------------------------------------------------------------------- mutations


def _lines(text: str) -> list[str]:
    return text.splitlines(keepends=True)


def text_mutant(text: str, rng: random.Random, numbers=BAD_NUMBERS, bombs=()) -> tuple[str, bytes]:
    """One mutation of ``text``: (label, bytes)."""
    lines = _lines(text)
    op = rng.choice(["number", "number", "number", "delete", "duplicate", "swap", "truncate", "byte", "nul",
                     "utf16", "latin1", "rename", "indent"] + (["bomb", "bomb"] if bombs else []))
    if op == "number":
        spots = list(NUMBER.finditer(text))
        hit = rng.choice(spots)
        new = rng.choice(numbers)
        return f"number {hit.group()} -> {new[:12]}", (text[:hit.start()] + new + text[hit.end():]).encode()
    if op == "delete":
        k = rng.randrange(len(lines))
        return f"delete line {k + 1}", "".join(lines[:k] + lines[k + 1:]).encode()
    if op == "duplicate":
        k = rng.randrange(len(lines))
        return f"duplicate line {k + 1}", "".join(lines[:k + 1] + lines[k:]).encode()
    if op == "swap":
        i, j = sorted(rng.sample(range(len(lines)), 2))
        lines[i], lines[j] = lines[j], lines[i]
        return f"swap lines {i + 1}, {j + 1}", "".join(lines).encode()
    if op == "truncate":
        k = rng.randrange(len(text))
        return f"truncate at {k}", text[:k].encode()
    if op in ("byte", "nul"):
        raw = bytearray(text.encode())
        k = rng.randrange(len(raw))
        raw[k] = 0 if op == "nul" else rng.randrange(256)
        return f"byte {k} -> {raw[k]:#x}", bytes(raw)
    if op == "utf16":
        return "UTF-16", text.encode("utf-16")
    if op == "latin1":
        k = rng.randrange(len(lines))
        return f"latin-1 e-acute on line {k + 1}", "".join(lines[:k] + ["# \xe9\n" if bombs is YAML_BOMBS else "<!-- \xe9 -->\n"] + lines[k:]).encode("latin-1", "replace")
    if op == "rename":
        words = list(WORD.finditer(text))
        hit = rng.choice(words)
        new = rng.choice(words).group()
        return f"word {hit.group()} -> {new}", (text[:hit.start()] + new + text[hit.end():]).encode()
    if op == "indent":
        k = rng.randrange(len(lines))
        lines[k] = (" " + lines[k]) if rng.random() < 0.5 else lines[k].lstrip(" ")
        return f"indent line {k + 1}", "".join(lines).encode()
    bomb = rng.choice(bombs)
    if bombs is XML_BOMBS:  # before the root element, after the XML declaration
        head, _, body = text.partition("\n")
        return f"entity {bomb[:30]}", (f"{head}\n{bomb}{body}" if head.startswith("<?xml") else bomb + text).encode()
    return f"bomb {bomb[:20]!r}", (text + bomb).encode()


def _good_telemetry(n: int = 8) -> pd.DataFrame:
    ang = np.radians(90.0 + 30.0 * np.arange(n))
    return pd.DataFrame({
        "time_s": 10.0 * np.arange(n), "x_m": 71.11 * np.cos(ang), "y_m": 71.11 * np.sin(ang),
        "z_m": np.full(n, 156.73), "yaw_deg": np.linspace(-3.0, 3.0, n), "pitch_deg": np.linspace(5.0, -5.0, n),
        "roll_deg": np.full(n, 2.0), **{f"force_{c}_kN": 100.0 + 10.0 * c + np.arange(n) for c in range(1, 7)},
        "force_end": "cabin",
    })


def _parquet(frame: pd.DataFrame) -> bytes:
    buf = io.BytesIO()
    frame.to_parquet(buf, index=False)
    return buf.getvalue()


def telemetry_mutant(rng: random.Random) -> tuple[str, bytes, str]:
    """(label, bytes, suffix) of one mutant telemetry file."""
    frame = _good_telemetry()
    csv_text = frame.to_csv(index=False)
    op = rng.choice(["csv text", "csv text", "csv text", "csv text", "drop column", "duplicate column", "many columns",
                     "parquet bytes", "parquet bytes", "parquet value", "csv as parquet", "parquet as csv", "empty",
                     "unterminated quote"])
    if op == "csv text":
        label, raw = text_mutant(csv_text, rng)
        return f"csv {label}", raw, ".csv"
    if op == "drop column":
        column = rng.choice(list(frame.columns))
        return f"drop {column}", frame.drop(columns=column).to_csv(index=False).encode(), rng.choice([".csv", ".parquet"])
    if op == "duplicate column":
        column = rng.choice(list(frame.columns))
        import pyarrow as pa
        import pyarrow.parquet as pq

        table = pa.Table.from_pandas(frame, preserve_index=False)
        table = table.append_column(column, table[column])
        buf = io.BytesIO()
        pq.write_table(table, buf)
        return f"parquet column {column} twice", buf.getvalue(), ".parquet"
    if op == "many columns":
        count = rng.choice([50, 10_000])
        header = ",".join(list(frame.columns) + [f"extra_{k}" for k in range(count)])
        body = "\n".join(",".join(row.split(",") + ["1"] * count) for row in csv_text.splitlines()[1:])
        return f"{count} unknown columns", f"{header}\n{body}\n".encode(), ".csv"
    if op == "parquet bytes":
        raw = bytearray(_parquet(frame))
        how = rng.choice(["truncate", "zero footer", "flip"])
        if how == "truncate":
            raw = raw[: rng.randrange(len(raw))]
        elif how == "zero footer":
            raw[-8:-4] = b"\0\0\0\0"
        else:
            for _ in range(4):
                raw[rng.randrange(len(raw))] = rng.randrange(256)
        return f"parquet {how}", bytes(raw), ".parquet"
    if op == "parquet value":
        column = rng.choice([c for c in frame.columns if c != "force_end"])
        frame.loc[rng.randrange(len(frame)), column] = rng.choice([np.nan, np.inf, -np.inf, 1e300, -1.0, 0.0])
        return f"parquet value in {column}", _parquet(frame), ".parquet"
    if op == "csv as parquet":
        return "CSV text named .parquet", csv_text.encode(), ".parquet"
    if op == "parquet as csv":
        return "Parquet bytes named .csv", _parquet(frame), ".csv"
    if op == "empty":
        return "empty", rng.choice([b"", b"\n", b"\r\n", b" "]), rng.choice([".csv", ".parquet"])
    k = rng.randrange(1, len(csv_text.splitlines()))
    lines = csv_text.splitlines(keepends=True)
    lines[k] = '"' + lines[k]
    return f"unterminated quote on line {k + 1}", "".join(lines).encode(), ".csv"


# --------------------------------------------------------------------------- reading and judging


class _Hung(Exception):
    pass


@contextmanager
def _deadline(seconds: float):
    def expire(*_):
        raise _Hung(f"no answer within {seconds} s")

    previous = signal.signal(signal.SIGALRM, expire)
    signal.setitimer(signal.ITIMER_REAL, seconds)
    try:
        yield
    finally:
        signal.setitimer(signal.ITIMER_REAL, 0)
        signal.signal(signal.SIGALRM, previous)


def _robot_faults(robot) -> list[str]:
    faults = []
    for name in ("frame_points", "platform_points", "tension_min", "tension_max", "centre_of_mass"):
        a = np.asarray(getattr(robot, name), dtype=float)
        if not np.isfinite(a).all() or (np.abs(a) > 1e15).any():
            faults.append(f"{name} not finite or huge")
    if not (np.isfinite(robot.mass) and 0 <= robot.mass <= 1e9 and np.isfinite(robot.gravity)):
        faults.append("mass or gravity not finite")
    if (np.asarray(robot.tension_min) > np.asarray(robot.tension_max)).any() or (np.asarray(robot.tension_min) < 0).any():
        faults.append("tension bounds unordered or negative")
    if robot.m < 6 or len(set(robot.cable_names)) != robot.m:
        faults.append("fewer than 6 cables or a name twice")
    radii = [np.asarray(getattr(g, "radius", []), dtype=float) for g in robot.cables]  # outlet and pulley radii
    if any((r > 1e3).any() or not np.isfinite(r).all() for r in radii) or not np.isfinite(robot.ea[np.isfinite(robot.ea)]).all():
        faults.append("pulley radius or EA out of range")
    return faults or _analysis_faults(robot)


# Platform positions below the frame points' centre, in units of their horizontal span: where
# the three base robots (cogiro, ufm, fast_straight) hold their platforms feasibly
ANALYSIS_OFFSETS = np.array([[0.0, 0.0, -0.12], [0.05, 0.03, -0.15], [-0.04, 0.02, -0.18]])


def _analysis_faults(robot) -> list[str]:
    """The faults of fc.tensions (its default method) and fc.margins at three level poses below
    the frame points (:data:`ANALYSIS_OFFSETS`): feasible tensions outside their bounds or off
    balance (1e-6 of the load and the tensions' scale), feasible margins that are not finite.
    Exceptions propagate."""
    import fastcdpr as fc
    from fastcdpr.core.robots.model import statics

    points = robot.frame_points
    span = np.ptp(points[:, :2], axis=0).max()
    rest = [1.0, 0.0, 0.0, 0.0] if robot.orientation == "quaternion" else [0.0, 0.0, 0.0]
    poses = fc.poses(robot, np.hstack([points.mean(axis=0) + span * ANALYSIS_OFFSETS, np.tile(rest, (3, 1))]))
    with np.errstate(all="ignore"):
        t, m, st = fc.tensions(robot, poses), fc.margins(robot, poses), statics(robot, poses)
    faults = []
    ok = np.asarray(t.feasible, bool)
    if ok.any():
        ten = t.tension[ok]
        scale = np.abs(ten).max(axis=-1, keepdims=True) + np.linalg.norm(st.q[ok], axis=-1, keepdims=True)
        tol = 1e-6 * scale
        if not np.isfinite(ten).all() or (ten < robot.tension_min - tol).any() or (ten > robot.tension_max + tol).any():
            faults.append("feasible tensions out of bounds")
        elif set(robot.models) <= {"straight", "pulley"} and \
                (np.linalg.norm(np.einsum("...ij,...j->...i", st.A[ok], ten) - st.q[ok], axis=-1) > tol[:, 0]).any():
            faults.append("feasible tensions off balance")
    if (np.asarray(m.feasible, bool) & ~np.isfinite(m.fmi)).any():
        faults.append("feasible margins not finite")
    return faults


def _telemetry_faults(tel) -> list[str]:
    arrays = (tel.time, tel.position, tel.force)
    if not all(np.isfinite(a).all() for a in arrays):
        return ["non-finite values"]
    if not (np.diff(tel.time) > 0).all():
        return ["time not increasing"]
    return []


def _outcome(run, name: str) -> tuple[str, str]:
    """(class, message) of reading one mutant (see the module docstring)."""
    try:
        with _deadline(TIMEOUT_S):
            faults = run()
    except _Hung as err:
        return "crashed", str(err)
    except MemoryError:
        return "crashed", "MemoryError"
    except Exception as err:  # noqa: BLE001 - classing every exception is the point
        kind = type(err).__name__
        text = str(err)
        if kind in REFUSALS and (name in text or kind == "ConfigError"):
            return "refused", text
        return "crashed", f"{kind}: {text[:300]}"
    return ("silent", "; ".join(faults)) if faults else ("accepted", "")


def _shipped_config() -> dict:
    with open(ROOT / "config" / "config.yaml") as f:
        return yaml.safe_load(f)


def _merge(base: dict, over: dict) -> dict:
    """Snakemake's merge of an overlay over the config: key by key, dicts recursively."""
    out = dict(base)
    for key, value in over.items():
        out[key] = _merge(base[key], value) if isinstance(value, dict) and isinstance(base.get(key), dict) else value
    return out


def cases(seed: int = SEED, per_kind: dict = PER_KIND):
    """Every mutant: (kind, label, write) with ``write(folder) -> reader`` writing the files and
    returning the call that reads them (for :func:`_outcome`, with the file name)."""
    rng = random.Random(seed)
    robots = [(ROOT / "robots" / f).read_text() for f in ("cogiro.yaml", "ufm.yaml", "fast_straight.yaml")]
    for k in range(per_kind["robot YAML"]):
        label, raw = text_mutant(rng.choice(robots), rng, bombs=YAML_BOMBS)
        yield "robot YAML", label, _robot_yaml(raw)
    models = [(CASPR / m / f"{m}_cables.xml", CASPR / m / f"{m}_bodies.xml") for m in ("CoGiRo", "CAROCA", "Example_spatial")]
    for k in range(per_kind["CASPR XML"]):
        cables, bodies = rng.choice(models)
        on_bodies = rng.random() < 0.2
        label, raw = text_mutant((bodies if on_bodies else cables).read_text(), rng, bombs=XML_BOMBS)
        yield "CASPR XML", f"{'bodies' if on_bodies else 'cables'} {label}", _caspr(cables, bodies, raw, on_bodies)
    for k in range(per_kind["telemetry"]):
        label, raw, suffix = telemetry_mutant(rng)
        yield "telemetry", label, _telemetry(raw, suffix)
    overlay = (ROOT / "tests" / "configs" / "user_design.yaml").read_text()
    for k in range(per_kind["config overlay"]):
        label, raw = text_mutant(overlay, rng, bombs=YAML_BOMBS)
        yield "config overlay", label, _overlay(raw)


def _robot_yaml(raw: bytes):
    def write(folder: Path):
        path = folder / "mutant.yaml"
        path.write_bytes(raw)

        def run():
            import fastcdpr as fc

            return _robot_faults(fc.load_robot(path))

        return run, path.name
    return write


def _caspr(cables: Path, bodies: Path, raw: bytes, on_bodies: bool):
    def write(folder: Path):
        path, body = folder / "Mutant_cables.xml", folder / "Mutant_bodies.xml"
        path.write_bytes(cables.read_bytes() if on_bodies else raw)
        body.write_bytes(raw if on_bodies else bodies.read_bytes())

        def run():
            import fastcdpr as fc

            robot = fc.load_robot(path)
            return _robot_faults(robot) + [f for name in robot.other_cable_sets for f in _robot_faults(robot.subset(name))]

        return run, (body if on_bodies else path).name
    return write


def _telemetry(raw: bytes, suffix: str):
    def write(folder: Path):
        path = folder / f"mutant{suffix}"
        path.write_bytes(raw)

        def run():
            from fastcdpr.core.telemetry.reader import read_telemetry
            from fastcdpr.papers.aas.settings import telemetry_limits_from_config

            limits = telemetry_limits_from_config(_shipped_config()["aas_telemetry"]["limits"])
            return _telemetry_faults(read_telemetry(path, limits))

        return run, path.name
    return write


def check_overlay(path: Path) -> None:
    """The workflow's check of the shipped config with the overlay ``path`` (ConfigError)."""
    from fastcdpr.workflow.config import ConfigError, check_workflow_config
    from fastcdpr.workflow.config_files import read_config_file

    shipped = ROOT / "config" / "config.yaml"
    over = read_config_file(path)
    if over.data is None and over.problems:
        raise ConfigError(over.problems)
    base = _shipped_config()
    merged = _merge(base, over.data) if isinstance(over.data, dict) else base
    with open(ROOT / "workflow" / "schemas" / "config.schema.yaml") as f:
        schema = yaml.safe_load(f)
    check_workflow_config(copy.deepcopy(merged), schema, files=[str(shipped), str(path)],
                          overlay_files=[str(path)], reference=base)


def _overlay(raw: bytes):
    def write(folder: Path):
        path = folder / "overlay.yaml"
        path.write_bytes(raw)

        def run():
            check_overlay(path)
            return []

        return run, path.name
    return write


def run_all(seed: int = SEED, per_kind: dict = PER_KIND) -> list[tuple[str, str, str, str]]:
    """(kind, label, class, message) of every mutant."""
    out = []
    with tempfile.TemporaryDirectory() as tmp:
        for k, (kind, label, write) in enumerate(cases(seed, per_kind)):
            folder = Path(tmp) / str(k)
            folder.mkdir()
            run, name = write(folder)
            out.append((kind, label, *_outcome(run, name)))
    return out


def counts(results) -> dict:
    """{kind: Counter of classes}."""
    table: dict = {}
    for kind, _, outcome, _ in results:
        table.setdefault(kind, Counter())[outcome] += 1
    return table


def main(argv=None) -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--seed", type=int, default=SEED)
    parser.add_argument("--show", action="store_true", help="list the crashed and silently accepted mutants")
    args = parser.parse_args(argv)
    results = run_all(args.seed)
    print("| file kind | mutants | refused | crashed | silently accepted | accepted (still valid) |")
    print("|---|---|---|---|---|---|")
    for kind, c in counts(results).items():
        print(f"| {kind} | {sum(c.values())} | {c['refused']} | {c['crashed']} | {c['silent']} | {c['accepted']} |")
    if args.show:
        for kind, label, outcome, message in results:
            if outcome in ("crashed", "silent"):
                print(f"{kind} | {label} | {outcome} | {message[:200]}")


if __name__ == "__main__":
    main()

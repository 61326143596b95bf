"""The fuzz campaign of issue 22 as tests: the seeded mutants of tests/fuzz_inputs.py (none may
crash or be accepted unsound) and its crash cases as fixed regression inputs, each refused in
one line naming the file, the line (or row or column) and the reason. The CASPR XML cases
(NaN, inf, 1e400, non-UTF-8) are in tests/test_caspr_models.py."""

import io

import numpy as np
import pyarrow as pa
import pyarrow.parquet as pq
import pytest

import fastcdpr as fc
from fastcdpr.workflow.config import ConfigError
from fastcdpr.workflow.config_files import read_config_file
from fastcdpr.core.robots import RobotFileError, robot_from_text
from fastcdpr.core.telemetry.reader import TelemetryError, read_telemetry
from fastcdpr.papers.aas.settings import telemetry_limits_from_config

from . import fuzz_inputs as F
from .conftest import ROOT


@pytest.fixture(scope="module")
def fuzzed():
    return F.run_all()


def test_no_mutant_crashes_or_is_accepted_unsound(fuzzed):
    bad = [(kind, label, outcome, message) for kind, label, outcome, message in fuzzed if outcome in ("crashed", "silent")]
    assert not bad, "\n".join(map(str, bad))
    table = F.counts(fuzzed)
    assert set(table) == set(F.PER_KIND)
    for kind, c in table.items():
        assert sum(c.values()) == F.PER_KIND[kind] and c["refused"] >= 0.6 * F.PER_KIND[kind], (kind, c)


def test_the_analysis_check_finds_feasible_tensions_out_of_bounds_or_off_balance(monkeypatch):
    """The fuzzer's analysis step can fail: tensions flagged feasible at their bound, then 1 %
    beyond it, then balanced wrongly (all at the upper bound), are each classed as faults."""
    from fastcdpr.core import api

    robot = fc.load_robot(fc.shipped_robot("cogiro"))
    assert F._analysis_faults(robot) == []
    real = api.tensions
    for change, fault in [(lambda t: t, None), (lambda t: t * 0 + robot.tension_max * 1.01, "out of bounds"),
                          (lambda t: t * 0 + robot.tension_max, "off balance")]:
        def fake(robot, poses, method="auto", change=change):
            t = real(robot, poses, method)
            return t._replace(tension=change(t.tension), feasible=np.ones_like(t.feasible))
        monkeypatch.setattr(api, "tensions", fake)  # fc.tensions answers with api.tensions
        faults = F._analysis_faults(robot)
        assert (faults == []) if fault is None else any(fault in f for f in faults), (fault, faults)


def test_every_refusal_of_a_robot_caspr_or_telemetry_file_is_one_line_naming_the_file(fuzzed):
    for kind, label, outcome, message in fuzzed:
        if outcome == "refused" and kind != "config overlay":
            assert "\n" not in message and "mutant" in message.lower() and len(message) < 1000, (kind, label, message)


def test_the_mutants_are_the_same_for_the_same_seed():
    first = [(kind, label) for kind, label, _ in F.cases(5, dict.fromkeys(F.PER_KIND, 20))]
    assert first == [(kind, label) for kind, label, _ in F.cases(5, dict.fromkeys(F.PER_KIND, 20))]
    assert first != [(kind, label) for kind, label, _ in F.cases(6, dict.fromkeys(F.PER_KIND, 20))]


# --------------------------------------------------------------------------- robot YAML

COGIRO = (ROOT / "robots" / "cogiro.yaml").read_text()


def _robot_refused(tmp_path, raw: bytes) -> str:
    path = tmp_path / "bad.yaml"
    path.write_bytes(raw)
    with pytest.raises(RobotFileError) as err:
        fc.load_robot(path)
    message = str(err.value)
    assert message.startswith(str(path)) and "\n" not in message, message
    return message.removeprefix(str(path))


@pytest.mark.parametrize("raw, message", [
    (COGIRO.replace("# ", "# \xe9 ", 1).encode("latin-1"), ":1: not UTF-8 text (byte"),
    (COGIRO.encode("utf-16"), ":1: UTF-16 text; save the file as UTF-8"),
    (bytes(range(256)) * 4, ":1: a NUL byte (byte 0): a binary file, not text"),
    (COGIRO.replace("name: cogiro", "name: cogi\x00ro").encode(), ": a NUL byte"),
    (COGIRO.replace("name: cogiro", "name: cogi\x07ro").encode(), ": not valid YAML: character #x0007 is not allowed"),
    ((COGIRO + F.ALIAS_BOMB).encode(), ": not valid YAML: more than 200000 values once aliases are expanded"),
    ((COGIRO + "loop: &a [*a]\n").encode(), ": not valid YAML: an alias refers to a node that contains it"),
    ((COGIRO + "deep: " + "[" * 100_000 + "\n").encode(), ": not valid YAML: nesting deeper than 50 levels"),
    (COGIRO.replace("mass_kg: 91.058", "mass_kg: 1" + "0" * 400).encode(), ": not valid YAML: an integer longer than 300 characters"),
    (COGIRO.replace("mass_kg: 91.058", "mass_kg: 0x" + "f" * 280).encode(), ":33: not valid YAML: an integer too large for a float"),
    (COGIRO.replace("mass_kg: 91.058", "mass_kg: 1.0e+400").encode(), ": platform.mass_kg: inf is not a finite number"),
    (COGIRO.replace("mass_kg: 91.058", "mass_kg: 1.0e+12").encode(), ": platform.mass_kg: 1000000000000.0 is greater than the maximum"),
    (COGIRO.replace("tension_max_N: 5000.0", "tension_max_N: 1.0e+300", 1).encode(),
     ":35: cable_defaults.tension_max_N: 1e+300 is greater than the maximum of 1000000000000000.0"),
])
def test_the_crash_cases_of_robot_files_are_refused(tmp_path, raw, message):
    assert raw != COGIRO.encode()
    assert message in _robot_refused(tmp_path, raw)


@pytest.mark.parametrize("levels, refused", [(24, False), (26, True)])
def test_nesting_counts_the_levels_an_alias_brings_to_each_use(levels, refused):
    """A list ``levels`` deep, anchored, used inside another ``levels`` deep: 2 levels + 1
    (the mapping) in all, against the loader's 50, whether or not the anchor was walked first."""
    import yaml

    from fastcdpr.core.safe_yaml import BoundedLoader

    deep = "[" * levels + "1" + "]" * levels
    text = f"a: &d {deep}\nb: " + "[" * levels + "*d" + "]" * levels + "\n"
    if refused:
        with pytest.raises(yaml.MarkedYAMLError, match="nesting deeper than 50 levels once aliases are expanded"):
            yaml.load(text, Loader=BoundedLoader)
    else:
        assert yaml.load(text, Loader=BoundedLoader)["b"] is not None


def test_a_coordinate_of_1e300_is_refused_naming_its_key(tmp_path):
    text = COGIRO.replace("B1: [-7.1775, -5.4361, 5.3911]", "B1: [1.0e+300, -1.0e+300, 5.39]")
    assert _robot_refused(tmp_path, text.encode()).startswith(":15: frame_points_m.B1[0]: 1e+300 is greater than the maximum of 1000000.0")


def test_an_outlet_radius_of_a_megametre_is_refused(tmp_path):
    text = COGIRO.replace("tension_max_N: 5000.0", "tension_max_N: 5000.0, outlet: {radius_m: 1.0e+6, axis: [0, 0, 1]}", 1)
    assert "outlet.radius_m: 1000000.0 is greater than the maximum of 1000.0" in _robot_refused(tmp_path, text.encode())


def test_huge_finite_tension_bounds_up_to_1e15_stay_accepted():
    robot = robot_from_text(COGIRO.replace("tension_max_N: 5000.0", "tension_max_N: 1.0e+15"))
    assert robot.tension_max.max() == 1e15


SMALL = """\
name: small
gravity_m_per_s2: 9.81
pose: {orientation: zyx}
frame_points_m: {B1: [1.0, 0.0, 3.0], B2: [-1.0, 0.0, 3.0], B3: [0.0, 1.0, 3.0]}
platform_points_m: {A1: [0.1, 0.0, 0.0]}
platform: {mass_kg: 1.0}
cable_defaults: {model: straight, platform_point: A1, tension_min_N: 0.0, tension_max_N: 10.0}
cables:
- {name: c1, frame_point: B1}
- {name: c2, frame_point: B2}
- {name: c3, frame_point: B3}
- {name: c4, frame_point: B1}
- {name: c5, frame_point: B2}
- {name: c6, frame_point: B3}
"""


def test_cable_defaults_refuse_a_key_their_own_model_does_not_read():
    assert robot_from_text(SMALL).m == 6
    bad = SMALL.replace("tension_max_N: 10.0}", "tension_max_N: 10.0, weight_per_length_N_per_m: 2.0}")
    with pytest.raises(RobotFileError, match=r"my.yaml:7: cable_defaults.weight_per_length_N_per_m: "
                                             r"weight_per_length_N_per_m has no meaning for a straight cable"):
        robot_from_text(bad, "my.yaml")
    on_a_cable = SMALL.replace("{name: c1, frame_point: B1}", "{name: c1, frame_point: B1, weight_per_length_N_per_m: 2.0}")
    with pytest.raises(RobotFileError, match=r"my.yaml:9: cables\[0\].weight_per_length_N_per_m: .* no meaning for a straight"):
        robot_from_text(on_a_cable, "my.yaml")


# --------------------------------------------------------------------------- telemetry


@pytest.fixture(scope="module")
def limits():
    return telemetry_limits_from_config(F._shipped_config()["aas_telemetry"]["limits"])


def _parquet(frame=None) -> bytes:
    return F._parquet(F._good_telemetry() if frame is None else frame)


def _duplicate_columns() -> bytes:
    table = pa.Table.from_pandas(F._good_telemetry(), preserve_index=False)
    buf = io.BytesIO()
    pq.write_table(table.append_column("x_m", table["x_m"]), buf)
    return buf.getvalue()


GOOD_CSV = F._good_telemetry().to_csv(index=False)
UNKNOWN = ",".join(list(F._good_telemetry().columns) + [f"c{k}" for k in range(10_000)])


@pytest.mark.parametrize("name, raw, message", [
    ("t.csv", b"", ":1: empty: no header line"),
    ("t.csv", b"\n", ":1: empty: no header line"),
    ("t.csv", GOOD_CSV.encode("utf-16"), ":1: UTF-16 text; save the file as UTF-8"),
    ("t.csv", GOOD_CSV.replace("cabin", "cab\xeen", 3).encode("latin-1"), ":2: not UTF-8 text (byte"),
    ("t.csv", _parquet(), ": Parquet bytes in a .csv file: name it .parquet"),
    ("t.csv", GOOD_CSV.replace("\n1", '\n"1', 1).encode(), ":3: not a readable CSV table: Error tokenizing data"),
    ("t.csv", "\n".join(line + ",9" * (k == 2) for k, line in enumerate(GOOD_CSV.splitlines())).encode(),
     ":3: not a readable CSV table: Error tokenizing data. C error: Expected 14 fields in line 3, saw 15"),
    ("t.parquet", GOOD_CSV.encode(), ": not a Parquet file: 1"),
    ("t.parquet", _parquet()[:500], ": not a Parquet file: 500 bytes without the PAR1 marker at both ends"),
    ("t.parquet", b"", ": not a Parquet file: 0 bytes"),
    ("t.parquet", _parquet()[:-8] + b"\0\0\0\0PAR1", ": a damaged Parquet file:"),
    ("t.parquet", _duplicate_columns(), ": column 'x_m' is written 2 times"),
    ("t.csv", f"{UNKNOWN}\n".encode(), ": bad columns: columns 'c0', 'c1', 'c2', 'c3', 'c4' and 9995 more: not in the telemetry schema"),
    ("t.csv", b"root:x:0:0:root:/root:/bin/bash\ndaemon:x:1:1:daemon:/usr/sbin:/usr/sbin/nologin\n",
     ": not a telemetry table: none of its 1 columns"),
])
def test_the_crash_cases_of_telemetry_files_are_refused_in_one_line(tmp_path, limits, name, raw, message):
    path = tmp_path / name
    path.write_bytes(raw)
    with pytest.raises(TelemetryError) as err:
        read_telemetry(path, limits)
    text = str(err.value)
    assert text.startswith(f"{path}{message}") and "\n" not in text and len(text) < 1000, text


def test_a_good_telemetry_file_still_reads(tmp_path, limits):
    (tmp_path / "t.csv").write_text(GOOD_CSV)
    (tmp_path / "t.parquet").write_bytes(_parquet())
    a, b = read_telemetry(tmp_path / "t.csv", limits), read_telemetry(tmp_path / "t.parquet", limits)
    np.testing.assert_allclose(a.force, b.force)
    assert a.force.shape == (8, 6)


# --------------------------------------------------------------------------- config overlays


@pytest.mark.parametrize("raw, message", [
    ((F.ALIAS_BOMB + "ufm: {model: {mass_kg: 3400.0}}\n").encode(), ":6:4: YAML syntax error: more than 200000 values"),
    ("ufm:\n  model: {mass_kg: 3400.0}  # \xe9\n".encode("latin-1"), ":2: not UTF-8 text (byte 35)"),
    ("ufm: {model: {mass_kg: 3400.0}}\n".encode("utf-16"), ":1: UTF-16 text"),
    (b"ufm: &a {model: *a}\n", ":1:6: YAML syntax error: an alias refers to a node that contains it"),
])
def test_a_bad_overlay_is_refused_before_anything_walks_it(tmp_path, raw, message):
    overlay = tmp_path / "my.yaml"
    overlay.write_bytes(raw)
    with pytest.raises(ConfigError) as err:
        F.check_overlay(overlay)
    assert f"{overlay}{message}" in str(err.value), str(err.value)



def test_an_overlay_with_a_128_bit_seed_is_read(tmp_path):
    """The integer bound refuses numbers no float holds, not the large seeds numpy recommends
    (``secrets.randbits(128)``: up to 39 digits)."""
    overlay = tmp_path / "my.yaml"
    overlay.write_text(f"ufm:\n  sobol:\n    seed: {2**128 - 1}\n")
    assert read_config_file(overlay).data == {"ufm": {"sobol": {"seed": 2**128 - 1}}}
    F.check_overlay(overlay)

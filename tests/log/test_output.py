"""tools/log/swarmhh_log/output.py: numbers written as the shortest text that
reads back as the decoded value, exact seconds, CSV and JSON values, and a
file that appears whole or not at all."""

import io
import json
import math
import os
import struct

import pytest

import conftest  # noqa: F401  (puts tools/log on sys.path)
from swarmhh_log import output
from swarmhh_log.reader import Message


def as_float32(x):
    return struct.unpack(">f", struct.pack(">f", x))[0]


@pytest.mark.parametrize("x", [0.1, 1 / 3, 0.67, 1e-8, 3.4028234e38, 1.4e-45, -2.682242, 16777217.0, 0.5, 0.0])
def test_float32_text_reads_back_as_the_same_float32(x):
    v = as_float32(x)
    text = output.float32_text(v)
    assert as_float32(float(text)) == v
    # And no shorter text would: one digit fewer no longer reads back (unless it is already minimal).
    digits = len(text.lstrip("-").replace(".", "").split("e")[0].lstrip("0"))
    if digits > 1:
        assert as_float32(float("%.*g" % (digits - 1, v))) != v


def test_float32_text_drops_the_doubles_noise_digits():
    assert output.float32_text(as_float32(0.1)) == "0.1"  # not 0.10000000149011612
    assert output.float32_text(as_float32(0.67)) == "0.67"
    assert output.float32_text(math.nan) == "nan"
    assert output.float32_text(-math.inf) == "-inf"


@pytest.mark.parametrize("ms, text", [(0, "0.000"), (1, "0.001"), (40050, "40.050"), (12000, "12.000"),
                                      (-1500, "-1.500")])
def test_seconds_text_is_exact_milliseconds(ms, text):
    assert output.seconds_text(ms) == text


def message(fields, channel="SWARMHH_X", type_name="swarmhh.telemetry.x_t"):
    return Message(0, 0, channel, type_name, tuple(fields), dict(fields)["time_ms"], 1)


def test_json_lines_write_booleans_arrays_and_non_finite_floats_as_json_can():
    out = io.StringIO()
    output.JsonLines(out).write(message([("time_ms", 1500), ("locked", True), ("scores", (0.5, math.nan)),
                                         ("x_m", math.inf)]))
    line = out.getvalue()
    assert line == ('{"t_s": 1.500, "channel": "SWARMHH_X", "type": "swarmhh.telemetry.x_t", "time_ms": 1500, '
                    '"locked": true, "scores": [0.5, null], "x_m": null}\n')
    assert json.loads(line)["scores"] == [0.5, None]


def test_csv_writes_the_header_first_booleans_as_0_1_and_arrays_space_separated():
    out = io.StringIO()
    w = output.CsvRows(out, ["time_ms", "locked", "scores"])
    w.write(message([("time_ms", 0), ("locked", False), ("scores", (0.25, 1.0))]))
    assert out.getvalue() == "t_s,channel,time_ms,locked,scores\n0.000,SWARMHH_X,0,0,0.25 1\n"


def test_atomic_file_appears_only_when_complete(tmp_path):
    path = tmp_path / "rows.csv"
    with output.AtomicFile(path) as f:
        f.write("half")
        assert not path.exists()  # still the hidden sibling
        assert [p.name for p in tmp_path.iterdir()] == [f".rows.csv.partial-{os.getpid()}"]
    assert path.read_text() == "half"
    assert os.listdir(tmp_path) == ["rows.csv"]


def test_atomic_file_leaves_the_earlier_file_on_an_error(tmp_path):
    path = tmp_path / "rows.csv"
    path.write_text("earlier")
    with pytest.raises(RuntimeError):
        with output.AtomicFile(path) as f:
            f.write("new")
            raise RuntimeError("a problem half-way")
    assert path.read_text() == "earlier"
    assert os.listdir(tmp_path) == ["rows.csv"]

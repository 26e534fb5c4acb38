"""Writing messages as rows: CSV (one message type's columns) or JSON lines,
every number as the text that reads back as exactly the decoded value, and
--out FILE written whole or not at all.

A row is  t_s, channel, then the message's fields in the .lcm file's order.
t_s is the message's own time_ms (simulated time) in seconds, written with
its three decimals of milliseconds; JSON lines add "type" after "channel".
"""

import csv
import json
import math
import os
import struct

_F32 = struct.Struct(">f")
# Digits enough for any float32 to read back as itself (FLT_DECIMAL_DIG).
_F32_DIGITS_MAX = 9
# A normal float32 is within 2^-24 of its value (relative), far inside half
# a unit of a 6th digit, so when fewer digits read back, "%.6g" (which drops
# trailing zeros) gives the same text: no need to try them. Subnormals below
# FLT_MIN are coarser and are tried from one digit.
_F32_DIGITS_NORMAL_MIN = 6
_F32_MIN_NORMAL = 1.1754943508222875e-38  # FLT_MIN = 2^-126


def float32_text(x):
    """The shortest decimal that reads back as the float32 x ("nan", "inf",
    "-inf" for non-finite values). LCM floats are float32: Python holds them
    as the double of the same value, whose repr would print noise digits."""
    if not math.isfinite(x):
        return "nan" if math.isnan(x) else ("inf" if x > 0 else "-inf")
    first = _F32_DIGITS_NORMAL_MIN if abs(x) >= _F32_MIN_NORMAL else 1
    for digits in range(first, _F32_DIGITS_MAX + 1):
        text = "%.*g" % (digits, x)
        if _F32.unpack(_F32.pack(float(text)))[0] == x:
            return text
    return "%.*g" % (_F32_DIGITS_MAX, x)  # x was not a float32 value: its nearest 9-digit text


def seconds_text(time_ms):
    """Milliseconds as exact seconds with three decimals: 40050 -> "40.050"."""
    sign = "-" if time_ms < 0 else ""
    whole, ms = divmod(abs(time_ms), 1000)
    return f"{sign}{whole}.{ms:03d}"


def _csv_value(v):
    if isinstance(v, bool):
        return "1" if v else "0"
    if isinstance(v, float):
        return float32_text(v)
    if isinstance(v, (list, tuple)):  # a fixed-size array field: its elements, space separated
        return " ".join(_csv_value(e) for e in v)
    return str(v)


def _json_value(v):
    if isinstance(v, bool):
        return "true" if v else "false"
    if isinstance(v, float):
        return float32_text(v) if math.isfinite(v) else "null"  # JSON has no NaN
    if isinstance(v, (list, tuple)):
        return "[" + ", ".join(_json_value(e) for e in v) + "]"
    if isinstance(v, int):
        return str(v)
    return json.dumps(v)


class CsvRows:
    """CSV of one message type: a header of t_s, channel and the type's
    fields (`columns`), written even when no row follows."""

    def __init__(self, out, columns):
        self._writer = csv.writer(out, lineterminator="\n")
        self._writer.writerow(["t_s", "channel", *columns])

    def write(self, m):
        self._writer.writerow([seconds_text(m.time_ms), m.channel, *(_csv_value(v) for _, v in m.fields)])


class JsonLines:
    """One JSON object a line: t_s, channel, type, then the fields."""

    def __init__(self, out, columns=None):  # columns: each line names its own fields
        self._out = out

    def write(self, m):
        parts = [f'"t_s": {seconds_text(m.time_ms)}', f'"channel": {json.dumps(m.channel)}',
                 f'"type": {json.dumps(m.type_name)}']
        parts += [f"{json.dumps(name)}: {_json_value(v)}" for name, v in m.fields]
        self._out.write("{" + ", ".join(parts) + "}\n")


WRITERS = {"csv": CsvRows, "jsonl": JsonLines}


class AtomicFile:
    """A text file that appears at `path` whole, or not at all: written as a
    hidden sibling .<name>.partial-<pid>, then flushed, synced and renamed
    over `path` in one step; on an exception the sibling is removed and
    `path` stays as it was."""

    def __init__(self, path):
        self.path = path
        folder, name = os.path.split(os.path.abspath(path))
        self.temp_path = os.path.join(folder, f".{name}.partial-{os.getpid()}")
        self._f = None

    def __enter__(self):
        self._f = open(self.temp_path, "x", encoding="utf-8", newline="")
        return self._f

    def __exit__(self, exc_type, exc, tb):
        try:
            if exc_type is None:
                self._f.flush()
                os.fsync(self._f.fileno())
            self._f.close()
            if exc_type is None:
                os.replace(self.temp_path, self.path)
        finally:
            if os.path.exists(self.temp_path):
                os.remove(self.temp_path)
        return False

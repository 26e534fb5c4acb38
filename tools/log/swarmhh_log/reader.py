"""Reading a telemetry log: the file's framing checked, every event read with
LCM's own reader (the lcm module's EventLog) and its payload decoded, by its
fingerprint, into the lcm-gen Python type of proto/ (package swarmhh_lcm).

Why the framing is checked first: LCM's reader (1.5.3) scans for the next
sync word, so it silently skips bytes that are not an event, reads a file
with no event at all as an empty log, and ends quietly at an event that the
file cuts short. A log that is not whole must be an error, named with its
byte offset, before anything is written.

An LCM log is a sequence of events (LCM's log file format, the one
lcm_eventlog_write_event writes): a 28-byte big-endian header -- sync word
0xEDA1DA01, event number (int64), timestamp [us] (int64), channel length
(int32), data length (int32) -- then the channel name and the data.
"""

import importlib
import io
import os
import pkgutil
import struct
import sys
from dataclasses import dataclass

SYNC_WORD = 0xEDA1DA01
HEADER = struct.Struct(">IqqII")  # sync, event number, timestamp [us], channel length, data length
CHANNEL_LEN_MAX = 1000  # LCM's reader refuses channel names of this length or more
TYPES_PACKAGE = "swarmhh_lcm"  # lcm-gen's --package-prefix (proto/CMakeLists.txt)
FINGERPRINT_LEN = 8  # an LCM payload starts with its type's 64-bit fingerprint


class LogError(Exception):
    """The input is not a whole, decodable swarmhh telemetry log (exit 2)."""


class SetupError(Exception):
    """This machine lacks what reading needs: the lcm module or the generated types (exit 1)."""


@dataclass(frozen=True)
class Message:
    """One decoded telemetry message."""
    index: int      # the event's place in the log, from 0
    offset: int     # [bytes] where its event starts in the file
    channel: str
    type_name: str  # the .lcm type, e.g. swarmhh.telemetry.robot_pose_t
    fields: tuple   # (name, value) in the .lcm file's order
    time_ms: int    # the message's own time_ms: simulated time [ms]
    robot_id: int   # the message's robot_id as the uint16 it is; None if it has none


def load_types(types_dir):
    """{fingerprint: (type name, class)} of every type lcm-gen generated into
    types_dir/swarmhh_lcm."""
    if not os.path.isfile(os.path.join(types_dir, TYPES_PACKAGE, "__init__.py")):
        raise SetupError(f"no generated Python types in {types_dir} (no {TYPES_PACKAGE}/ package): build them "
                         "with `cmake --build --preset release --target swarmhh_lcm_python`, or pass --types DIR")
    sys.path.insert(0, types_dir)
    try:
        package = importlib.import_module(TYPES_PACKAGE)
        types = {}
        for info in pkgutil.walk_packages(package.__path__, TYPES_PACKAGE + "."):
            module = importlib.import_module(info.name)
            short = info.name.rsplit(".", 1)[-1]
            cls = getattr(module, short, None)
            if isinstance(cls, type) and hasattr(cls, "_get_packed_fingerprint"):
                types[cls._get_packed_fingerprint()] = (info.name[len(TYPES_PACKAGE) + 1:], cls)
    finally:
        sys.path.remove(types_dir)
    if not types:
        raise SetupError(f"{types_dir}/{TYPES_PACKAGE} holds no LCM types")
    return types


def _import_lcm():
    try:
        import lcm
    except ImportError:
        raise SetupError("the lcm Python module is missing: run tools/install_deps.sh (it makes .venv/ with "
                         "tools/python-requirements.txt) and run swarmhh-log as tools/swarmhh-log") from None
    return lcm


def check_framing(path):
    """The number of events in the log; LogError unless the file is exactly a
    sequence of whole events."""
    try:
        size = os.path.getsize(path)
        f = open(path, "rb")
    except FileNotFoundError:
        raise LogError(f"{path}: no such file") from None
    except IsADirectoryError:
        raise LogError(f"{path}: is a folder, not an LCM log (a run's log is <out>/telemetry.lcmlog)") from None
    except OSError as e:
        raise LogError(f"{path}: cannot read: {e.strerror}") from None
    with f:
        if size == 0:
            raise LogError(f"{path}: empty file (0 bytes), not an LCM log")
        sync = struct.pack(">I", SYNC_WORD)
        offset = 0
        count = 0
        while offset < size:
            head = f.read(HEADER.size)
            if head[:4] != sync:
                if count == 0:
                    raise LogError(f"{path}: not an LCM log (it does not start with LCM's event sync word "
                                   f"0x{SYNC_WORD:08X})")
                if len(head) < 4 and sync.startswith(head):
                    raise LogError(f"{path}: truncated log: it ends inside the header of event {count} at "
                                   f"byte {offset} ({len(head)} of {HEADER.size} bytes)")
                raise LogError(f"{path}: corrupt log: the bytes at byte {offset}, after event {count - 1}, "
                               f"are not an LCM event (no sync word)")
            if len(head) < HEADER.size:
                raise LogError(f"{path}: truncated log: it ends inside the header of event {count} at byte "
                               f"{offset} ({len(head)} of {HEADER.size} bytes)")
            _, _, _, channel_len, data_len = HEADER.unpack(head)
            if channel_len == 0 or channel_len >= CHANNEL_LEN_MAX:
                raise LogError(f"{path}: corrupt log: event {count} at byte {offset} has a channel name of "
                               f"{channel_len} bytes (LCM allows 1 to {CHANNEL_LEN_MAX - 1})")
            end = offset + HEADER.size + channel_len + data_len
            if end > size:
                raise LogError(f"{path}: truncated log: it ends inside event {count} at byte {offset} "
                               f"({size - offset} of its {end - offset} bytes)")
            f.seek(end)
            offset = end
            count += 1
    return count


def _decode(path, types, index, offset, channel, data):
    where = f"{path}: event {index} (byte {offset}) on {channel}"
    entry = types.get(bytes(data[:FINGERPRINT_LEN]))
    if entry is None:
        raise LogError(f"{where}: the payload is no proto/ type (fingerprint "
                       f"0x{bytes(data[:FINGERPRINT_LEN]).hex()}): not a swarmhh log, or the types were "
                       "built from other .lcm files")
    type_name, cls = entry
    buf = io.BytesIO(data)
    try:
        msg = cls.decode(buf)
    except (struct.error, ValueError):
        raise LogError(f"{where}: the payload of {len(data)} bytes is too short for {type_name}") from None
    if buf.tell() != len(data):
        raise LogError(f"{where}: {len(data) - buf.tell()} bytes left over after {type_name}")
    names = list(cls.__slots__)
    if "time_ms" not in names:
        raise LogError(f"{where}: {type_name} carries no simulated time (time_ms): not a telemetry message")
    fields = tuple((n, _uint16_id(n, getattr(msg, n))) for n in names)
    robot_id = _uint16_id("robot_id", msg.robot_id) if "robot_id" in names else None
    return Message(index, offset, channel, type_name, fields, msg.time_ms, robot_id)


def _uint16_id(name, value):
    """Robot ids travel as uint16 in an int16 (the .lcm files' "two's
    complement"): fields named *_id are given back as the uint16."""
    if name.endswith("_id") and isinstance(value, int) and value < 0:
        return value & 0xFFFF
    return value


def read(path, types):
    """Every message of the log, decoded, in log order; LogError at the first
    problem (check_framing first)."""
    count = check_framing(path)
    lcm = _import_lcm()
    log = lcm.EventLog(path, "r")
    try:
        offset = 0
        index = 0
        while True:
            ev = log.read_next_event()
            if ev is None:
                break
            data = ev.data
            channel = ev.channel if isinstance(ev.channel, str) else ev.channel.decode("utf-8", "replace")
            # Framing was checked, so LCM's reader must have read exactly the next event.
            end = log.tell()
            if end - offset != HEADER.size + len(channel.encode("utf-8")) + len(data):
                raise LogError(f"{path}: event {index} at byte {offset} does not read back whole")
            yield _decode(path, types, index, offset, channel, data)
            offset = end
            index += 1
        if index != count:
            raise LogError(f"{path}: LCM's reader read {index} of the {count} events")
    finally:
        log.close()

"""The swarmhh-log command: arguments, the two passes over the log (the
first checks the whole log and the selection, the second writes), exit
status."""

import argparse
import decimal
import fnmatch
import os
import signal
import sys
from dataclasses import dataclass, field

from . import output, reader

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.dirname(os.path.realpath(__file__)))))
# Where `cmake --build --preset P` puts the generated types (proto/CMakeLists.txt).
DEFAULT_TYPES_DIRS = [os.path.join(ROOT, "build", p, "python") for p in ("release", "host")]
ROBOT_ID_MAX = 0xFFFF  # robot ids are uint16

EPILOG = """\
Rows are in log order. t_s is each message's own time_ms (the simulated time
it was made at), in seconds; the log's event timestamps are not used. Robot
ids (robot_id, leader_id) are written as the uint16 they are.

Exit status: 0 done; 2 bad flags or input -- not an LCM log, a truncated or
corrupt log, an undecodable message, a --channel or --robot that the log does
not hold, --out in a missing folder (nothing is written); 1 the lcm module or
the generated types are missing, or writing failed.

Examples:
  tools/swarmhh-log runs/demo/telemetry.lcmlog --list
  tools/swarmhh-log runs/demo/telemetry.lcmlog --channel SWARMHH_POSE --robot 2 --format csv
  tools/swarmhh-log runs/demo/telemetry.lcmlog --channel 'SWARMHH_*' --from 40 --to 80 --out rows.jsonl
"""


class UsageError(Exception):
    """A flag's value that does not fit the log or the machine (exit 2)."""


def _parse_args(argv):
    p = argparse.ArgumentParser(
        prog="swarmhh-log",
        description="Dump a swarmhh-sim telemetry log (<out>/telemetry.lcmlog) per channel as CSV or JSON "
                    "lines, in simulated time, or list its channels.",
        epilog=EPILOG, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("log", help="the LCM log file, e.g. runs/demo/telemetry.lcmlog")
    p.add_argument("--list", action="store_true",
                   help="print each channel's type, message count and simulated time span instead of the rows")
    p.add_argument("--format", choices=sorted(output.WRITERS), default="jsonl",
                   help="jsonl (default): one JSON object a message, any mix of channels; csv: one message "
                        "type's fields as columns, so the selection must be channels of one type")
    p.add_argument("--channel", action="append", metavar="NAME", default=[],
                   help="only channels matching NAME, a glob (SWARMHH_POSE, 'SWARMHH_*'); repeat or comma "
                        "separate for several; each must match a channel of the log")
    p.add_argument("--robot", action="append", metavar="ID", default=[],
                   help="only messages of robot ID (1-based, as in metrics.csv); repeat or comma separate "
                        "for several; each must be in the log")
    p.add_argument("--from", dest="from_s", metavar="S", help="only messages at simulated time >= S [s]")
    p.add_argument("--to", dest="to_s", metavar="S", help="only messages at simulated time <= S [s]")
    p.add_argument("--out", metavar="FILE",
                   help="write to FILE (replaced whole once complete; nothing written on an error) "
                        "instead of standard output")
    p.add_argument("--types", metavar="DIR",
                   help="the folder holding the generated swarmhh_lcm package (default: $SWARMHH_LCM_TYPES, "
                        "else build/release/python, else build/host/python)")
    return p.parse_args(argv)


def _seconds_to_ms(flag, text):
    """[ms] as an exact Decimal, so --from 0.7 selects a message at 700 ms."""
    if text is None:
        return None
    try:
        s = decimal.Decimal(text)
    except decimal.InvalidOperation:
        raise UsageError(f"{flag} {text!r}: not a number of seconds") from None
    if not s.is_finite():
        raise UsageError(f"{flag} {text!r}: not a finite number of seconds")
    return s * 1000


def _robot_ids(values):
    ids = set()
    for v in ",".join(values).split(","):
        try:
            i = int(v)
        except ValueError:
            raise UsageError(f"--robot {v!r}: not a robot id (an integer 0..{ROBOT_ID_MAX})") from None
        if not 0 <= i <= ROBOT_ID_MAX:
            raise UsageError(f"--robot {v}: out of range 0..{ROBOT_ID_MAX}")
        ids.add(i)
    return ids


def _channel_patterns(values):
    patterns = [c for v in values for c in v.split(",")]
    if any(c == "" for c in patterns):
        raise UsageError(f"--channel {','.join(values)!r}: an empty channel name")
    return patterns


def _types_dir(flag):
    if flag:
        return flag
    if os.environ.get("SWARMHH_LCM_TYPES"):
        return os.environ["SWARMHH_LCM_TYPES"]
    for d in DEFAULT_TYPES_DIRS:
        if os.path.isdir(os.path.join(d, reader.TYPES_PACKAGE)):
            return d
    return DEFAULT_TYPES_DIRS[0]


def _check_out(out, log):
    folder = os.path.dirname(os.path.abspath(out))
    if not os.path.isdir(folder):
        raise UsageError(f"--out {out}: the folder {folder} does not exist")
    if os.path.isdir(out):
        raise UsageError(f"--out {out}: is a folder; name a file")
    if os.path.exists(out) and os.path.exists(log) and os.path.samefile(out, log):
        raise UsageError(f"--out {out}: is the log being read")


@dataclass
class Selection:
    patterns: list
    robots: set
    from_ms: decimal.Decimal
    to_ms: decimal.Decimal

    def channel(self, name):
        return not self.patterns or any(fnmatch.fnmatchcase(name, p) for p in self.patterns)

    def message(self, m):
        return (self.channel(m.channel)
                and (not self.robots or m.robot_id in self.robots)
                and (self.from_ms is None or m.time_ms >= self.from_ms)
                and (self.to_ms is None or m.time_ms <= self.to_ms))


@dataclass
class ChannelStats:
    type_name: str
    columns: list
    messages: int = 0   # selected ones
    first_ms: int = None
    last_ms: int = None


@dataclass
class Survey:
    channels: dict = field(default_factory=dict)  # name -> ChannelStats, every channel of the log
    robots: set = field(default_factory=set)      # every robot id in the log


def _survey(messages, sel, path):
    """Pass 1: the whole log read and decoded; what it holds and what the
    selection takes from it."""
    s = Survey()
    for m in messages:
        st = s.channels.get(m.channel)
        if st is None:
            st = s.channels[m.channel] = ChannelStats(m.type_name, [n for n, _ in m.fields])
        elif st.type_name != m.type_name:
            raise reader.LogError(f"{path}: event {m.index} (byte {m.offset}) on {m.channel} is a "
                                  f"{m.type_name}, the channel's earlier ones {st.type_name}")
        if m.robot_id is not None:
            s.robots.add(m.robot_id)
        if sel.message(m):
            st.messages += 1
            st.first_ms = m.time_ms if st.first_ms is None else min(st.first_ms, m.time_ms)
            st.last_ms = m.time_ms if st.last_ms is None else max(st.last_ms, m.time_ms)
    for p in sel.patterns:
        if not any(fnmatch.fnmatchcase(c, p) for c in s.channels):
            raise UsageError(f"--channel {p}: no channel of {path} matches it (its channels: "
                             f"{', '.join(sorted(s.channels))})")
    missing = sorted(sel.robots - s.robots)
    if missing:
        raise UsageError(f"--robot {','.join(map(str, missing))}: no message of "
                         f"{'that robot' if len(missing) == 1 else 'those robots'} in {path} (its robots: "
                         f"{', '.join(map(str, sorted(s.robots)))})")
    return s


def _write_list(out, survey, sel):
    rows = [("channel", "type", "messages", "from_s", "to_s")]
    for name in sorted(survey.channels):
        st = survey.channels[name]
        if not sel.channel(name):
            continue
        span = ((output.seconds_text(st.first_ms), output.seconds_text(st.last_ms))
                if st.messages else ("-", "-"))
        rows.append((name, st.type_name, str(st.messages), *span))
    widths = [max(len(r[i]) for r in rows) for i in range(len(rows[0]))]
    for r in rows:
        cells = [r[0].ljust(widths[0]), r[1].ljust(widths[1])] + [c.rjust(w) for c, w in zip(r[2:], widths[2:])]
        out.write("  ".join(cells).rstrip() + "\n")


def _run(args, out):
    sel = Selection(_channel_patterns(args.channel), _robot_ids(args.robot) if args.robot else set(),
                    _seconds_to_ms("--from", args.from_s), _seconds_to_ms("--to", args.to_s))
    if sel.from_ms is not None and sel.to_ms is not None and sel.from_ms > sel.to_ms:
        raise UsageError(f"--from {args.from_s} is after --to {args.to_s}")
    if args.out:
        _check_out(args.out, args.log)
    types = reader.load_types(_types_dir(args.types))
    survey = _survey(reader.read(args.log, types), sel, args.log)
    chosen = {n: st for n, st in survey.channels.items() if sel.channel(n)}
    if not args.list and args.format == "csv" and len({st.type_name for st in chosen.values()}) > 1:
        raise UsageError("--format csv holds one message type's columns, and the selection has "
                         + ", ".join(f"{n} ({st.type_name})" for n, st in sorted(chosen.items()))
                         + ": choose channels of one type with --channel, or use --format jsonl")

    def emit(f):
        if args.list:
            _write_list(f, survey, sel)
            return
        writer = output.WRITERS[args.format](f, next(iter(chosen.values())).columns)
        for m in reader.read(args.log, types):  # pass 2: the log is known to be whole
            if sel.message(m):
                writer.write(m)

    if args.out:
        with output.AtomicFile(args.out) as f:
            emit(f)
    else:
        emit(out)


def main(argv=None):
    signal.signal(signal.SIGPIPE, signal.SIG_DFL)  # `| head` ends us quietly, as it does cat
    args = _parse_args(argv)
    try:
        _run(args, sys.stdout)
    except (reader.LogError, UsageError) as e:
        print(f"swarmhh-log: {e}", file=sys.stderr)
        return 2
    except reader.SetupError as e:
        print(f"swarmhh-log: {e}", file=sys.stderr)
        return 1
    except OSError as e:
        print(f"swarmhh-log: cannot write {args.out or 'standard output'}: {e.strerror or e}", file=sys.stderr)
        return 1
    return 0

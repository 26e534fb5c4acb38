"""Shared fixtures of the swarmhh-log tests: the programs under test (from
the environment ctest sets, else the release build), two short simulator
runs made once per session, the C-side reader's rows, and a writer of LCM
log files for inputs no simulator run would make."""

import json
import os
import struct
import subprocess
import sys
from pathlib import Path

import pytest

sys.dont_write_bytecode = True  # keep __pycache__ out of the source tree
ROOT = Path(__file__).resolve().parents[2]
BUILD = ROOT / "build" / "release"
TOOL = ROOT / "tools" / "swarmhh-log"
SIM = Path(os.environ.get("SWARMHH_SIM") or BUILD / "sim_host" / "swarmhh-sim")
CDUMP = Path(os.environ.get("SWARMHH_LCMLOG_CDUMP") or BUILD / "tests" / "log" / "lcmlog_cdump")
TYPES = Path(os.environ.get("SWARMHH_LCM_TYPES") or BUILD / "python")
sys.path.insert(0, str(ROOT / "tools" / "log"))  # swarmhh_log's output module needs no lcm


def swarmhh_log(*args, python=None, env=None):
    """Run tools/swarmhh-log (as a user would: its #! line, or `python` given);
    returns CompletedProcess (text)."""
    e = dict(os.environ, SWARMHH_LCM_TYPES=str(TYPES))
    e.update(env or {})
    cmd = ([str(python)] if python else []) + [str(TOOL), *map(str, args)]
    return subprocess.run(cmd, capture_output=True, text=True, env=e, timeout=120, stdin=subprocess.DEVNULL)


def ok(p):
    assert p.returncode == 0, f"exit {p.returncode}\nstderr:\n{p.stderr}"
    return p.stdout


def jsonl(text):
    return [json.loads(line) for line in text.splitlines()]


def simulate(out, *flags):
    p = subprocess.run([str(SIM), *flags, "--quiet", "--out", str(out)], capture_output=True, text=True,
                       timeout=120, stdin=subprocess.DEVNULL)
    assert p.returncode == 0, f"swarmhh-sim {' '.join(flags)}: exit {p.returncode}\n{p.stderr}"
    return out


@pytest.fixture(scope="session")
def programs():
    for what, path in (("swarmhh-sim", SIM), ("lcmlog_cdump", CDUMP)):
        if not path.is_file():
            pytest.fail(f"{what} not built: {path} (cmake --build --preset release)")
    if not (TYPES / "swarmhh_lcm" / "__init__.py").is_file():
        pytest.fail(f"generated Python types not built in {TYPES} (target swarmhh_lcm_python)")


@pytest.fixture(scope="session")
def mab_run(programs, tmp_path_factory):
    """3 robots, the MAB hyper-heuristic with voting, 12 s in intervals of
    4 s: every telemetry channel (poses, LEDs, heuristics, rewards, group
    decisions and leads)."""
    return simulate(tmp_path_factory.mktemp("mab") / "run", "--robots", "3", "--controller", "mab",
                    "--seconds", "12", "--interval", "4")


@pytest.fixture(scope="session")
def q_run(programs, tmp_path_factory):
    """3 robots with the tabular Q-learning controller for 6 s: its
    iterations (SWARMHH_Q), one a second."""
    return simulate(tmp_path_factory.mktemp("q") / "run", "--robots", "3", "--controller", "q", "--seconds", "6")


@pytest.fixture(scope="session")
def falls_run(programs, tmp_path_factory):
    """5 robots exploring the gaps preset without gap avoidance for 12 s:
    two of them fall (robot 4 at 4.05 s and robot 1 at 8.75 s with seed 1)."""
    return simulate(tmp_path_factory.mktemp("falls") / "run", "--scenario", "gaps", "--no-gap-avoidance",
                    "--robots", "5", "--controller", "fixed:exploring", "--seconds", "12", "--seed", "1")


def c_rows(log):
    """The log as the C side decodes it (tests/log/lcmlog_cdump.cpp)."""
    p = subprocess.run([str(CDUMP), str(log)], capture_output=True, text=True, timeout=60)
    assert p.returncode == 0, p.stderr
    return jsonl(p.stdout)


# ---- Writing LCM logs by hand ------------------------------------------------
# LCM's log format, written here independently of the lcm module: per event a
# 28-byte big-endian header (sync word, event number, timestamp [us],
# channel length, data length), the channel, the data.
SYNC_WORD = 0xEDA1DA01


def lcm_event(number, utime, channel, data):
    ch = channel.encode()
    return struct.pack(">IqqII", SYNC_WORD, number, utime, len(ch), len(data)) + ch + data


def write_log(path, events):
    """events: (utime [us], channel, data bytes) each; returns the path."""
    path.write_bytes(b"".join(lcm_event(i, t, c, d) for i, (t, c, d) in enumerate(events)))
    return path


def lcm_type(dotted):
    """A generated type, e.g. lcm_type("swarmhh.telemetry.robot_pose_t");
    the generated code needs only the standard library."""
    if str(TYPES) not in sys.path:
        sys.path.insert(0, str(TYPES))
    import importlib
    module = importlib.import_module("swarmhh_lcm." + dotted)
    return getattr(module, dotted.rsplit(".", 1)[-1])


def encode(dotted, **fields):
    msg = lcm_type(dotted)()
    for k, v in fields.items():
        setattr(msg, k, v)
    return msg.encode()


def pose(time_ms, robot_id, x_m=1.0, y_m=2.0, heading_rad=0.5):
    return encode("swarmhh.telemetry.robot_pose_t", time_ms=time_ms, robot_id=robot_id, x_m=x_m, y_m=y_m,
                  heading_rad=heading_rad)

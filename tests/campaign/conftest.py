"""Shared fixtures of the campaign tests: the simulator under test
($SWARMHH_SIM, else the release build), the swarmhh-campaign command, small
campaign files, wrapper simulators that log every call, fail on a chosen
seed, rewrite outputs or wait at a gate, and the named pipes a test waits on
instead of sleeping (the runner's SWARMHH_CAMPAIGN_EVENTS hook)."""

import json
import os
import select
import stat
import subprocess
import sys
import textwrap
import time
from pathlib import Path

import pytest

sys.dont_write_bytecode = True  # keep __pycache__ out of the source tree
ROOT = Path(__file__).resolve().parents[2]
sys.path.insert(0, str(ROOT / "tools" / "campaign"))

CLI = ROOT / "tools" / "campaign" / "swarmhh-campaign"
SIM = Path(os.environ.get("SWARMHH_SIM") or ROOT / "build" / "release" / "sim_host" / "swarmhh-sim")


@pytest.fixture(scope="session")
def sim():
    if not SIM.is_file():
        pytest.skip(f"simulator not built: {SIM} (set SWARMHH_SIM)")
    return SIM


def cli(*args, env=None, check=None, timeout=300):
    """Run swarmhh-campaign; returns CompletedProcess (text)."""
    e = dict(os.environ)
    if env:
        e.update(env)
    p = subprocess.run([sys.executable, str(CLI), *map(str, args)], capture_output=True, text=True,
                       env=e, timeout=timeout, stdin=subprocess.DEVNULL)
    if check is not None:
        assert p.returncode == check, f"exit {p.returncode}\nstdout:\n{p.stdout}\nstderr:\n{p.stderr}"
    return p


def write_campaign(path: Path, body: str) -> Path:
    path.write_text(textwrap.dedent(body))
    return path


def tiny_campaign(tmp_path: Path, seeds=4, seconds=40, scenarios='["empty", "gaps"]',
                  extra="", name="tiny") -> Path:
    return write_campaign(tmp_path / f"{name}.toml", f"""
        name = "{name}"
        seconds = {seconds}
        seeds = {seeds}
        scenarios = {scenarios}
        controllers = ["fixed:exploring"]
        [flags]
        robots = 2
        image-px = 96
        {extra}
    """)


def make_wrapper(tmp_path: Path, real: Path, log: Path, fail_seed=None, fail_first_only=False,
                 postprocess=None) -> Path:
    """A simulator that logs each campaign run to `log` ("start <session> <seed> <out>",
    "end <session> <seed> <out> <rc>"), then runs the real one. Calls whose
    --out is not a campaign run folder (dry checks, --help, --version) pass
    straight through unlogged. fail_seed: exit 1 with a message on stderr
    for that seed (only on its first call with fail_first_only).
    postprocess: Python code run on `out` (a Path) after a successful run.
    With a Gate's env (WRAP_GATE...), the runs it holds write "gated <out>" to
    $SWARMHH_CAMPAIGN_EVENTS (when set) and wait until the gate opens."""
    w = tmp_path / f"wrapped-sim-{len(list(tmp_path.glob('wrapped-sim-*')))}"
    w.write_text(textwrap.dedent(f"""\
        #!{sys.executable}
        import os, subprocess, sys
        from pathlib import Path
        args = sys.argv[1:]
        real, log = {str(real)!r}, {str(log)!r}
        def opt(name):
            return args[args.index(name) + 1] if name in args else ""
        out, seed = opt("--out"), opt("--seed")
        if ".tmp-" not in out:
            os.execv(real, [real] + args)
        session = os.environ.get("WRAP_SESSION", "-")
        def note(line):
            with open(log, "a") as f:
                f.write(line + "\\n")
        note(f"start {{session}} {{seed}} {{out}}")
        gate = os.environ.get("WRAP_GATE")
        if gate:
            ticket = 0  # this run's place in start order, taken atomically
            while True:
                try:
                    os.close(os.open(f"{{gate}}.tickets/{{ticket}}", os.O_CREAT | os.O_EXCL | os.O_WRONLY))
                    break
                except FileExistsError:
                    ticket += 1
            first, last = int(os.environ["WRAP_GATE_FROM"]), os.environ.get("WRAP_GATE_TO")
            if ticket >= first and (not last or ticket < int(last)):
                fd = os.open(gate, os.O_RDONLY | os.O_NONBLOCK)  # never blocks, even with no writer
                os.set_blocking(fd, True)
                events = os.environ.get("SWARMHH_CAMPAIGN_EVENTS")
                if events:
                    with open(events, "a") as f:
                        f.write(f"gated {{out}}\\n")
                os.read(fd, 1)  # until the test writes a byte or closes its end (EOF)
                os.close(fd)
        fail_seed, first_only = {fail_seed!r}, {fail_first_only!r}
        if fail_seed is not None and seed == str(fail_seed):
            marker = Path(log).with_name(f"failed-once-{{seed}}")
            if not first_only or not marker.exists():
                marker.touch()
                print(f"wrapper: deliberate failure on seed {{seed}}", file=sys.stderr)
                note(f"end {{session}} {{seed}} {{out}} 1")
                sys.exit(1)
        import ctypes, signal
        prctl = ctypes.CDLL(None).prctl  # the real simulator dies with this wrapper
        rc = subprocess.call([real] + args, preexec_fn=lambda: prctl(1, int(signal.SIGKILL), 0, 0, 0))
        if rc == 0 and {postprocess is not None!r}:
            out = Path(out)
            exec({postprocess!r})
        note(f"end {{session}} {{seed}} {{out}} {{rc}}")
        sys.exit(rc)
    """))
    w.chmod(w.stat().st_mode | stat.S_IXUSR | stat.S_IXGRP | stat.S_IXOTH)
    return w


def read_log(log: Path):
    """[(kind, session, seed, run id)] where run id is '<condition>/seed-NNNN'."""
    rows = []
    if not log.exists():
        return rows
    for line in log.read_text().splitlines():
        parts = line.split()
        if len(parts) < 4 or parts[0] not in ("start", "end"):
            continue  # a line cut short by a signal
        kind, session, seed, out = parts[0], parts[1], parts[2], parts[3]
        p = Path(out)
        rid = f"{p.parent.name}/{p.name.split('.tmp-')[0]}"
        rows.append((kind, session, seed, rid))
    return rows


def manifest_events(out: Path):
    evs = []
    for line in (out / "manifest.jsonl").read_text().splitlines():
        try:
            evs.append(json.loads(line))
        except ValueError:
            pass
    return evs


def planned_ids(out: Path):
    return [r["id"] for r in json.loads((out / "plan.json").read_text())["runs"]]


class Fifo:
    """A named pipe this process holds open read-write, so a writer's open()
    never blocks and a read never sees EOF. lines: what was read so far."""

    def __init__(self, path: Path):
        self.path = path
        os.mkfifo(path)
        self.fd = os.open(path, os.O_RDWR | os.O_NONBLOCK)
        self.buf, self.lines = b"", []

    def wait_for(self, pred, what, timeout_s=60.0):
        """Read lines until pred(lines) holds; fail after timeout_s. Waits in
        select() on the pipe: no sleep, and the bound only catches a hang."""
        deadline = time.monotonic() + timeout_s
        while not pred(self.lines):
            left = deadline - time.monotonic()
            ready, _, _ = select.select([self.fd], [], [], max(0.0, left))
            if not ready:
                raise AssertionError(f"no {what} within {timeout_s:g} s; events so far: {self.lines}")
            self.buf += os.read(self.fd, 65536)
            *complete, self.buf = self.buf.split(b"\n")
            self.lines += [ln.decode() for ln in complete]
        return self.lines

    def count(self, event):
        return sum(1 for ln in self.lines if ln.split(" ", 1)[0] == event)

    def close(self):
        if self.fd is not None:
            os.close(self.fd)
            self.fd = None


class Gate(Fifo):
    """Holds a wrapper's runs number first .. last-1 in start order (all from
    first on when last is None) until open() is called; env() is what the
    runner must be given for the wrappers it starts to see the gate."""

    def __init__(self, tmp_path: Path, first: int, last=None):
        super().__init__(tmp_path / "gate")
        (tmp_path / "gate.tickets").mkdir()
        self.first, self.last = first, last

    def env(self):
        e = {"WRAP_GATE": str(self.path), "WRAP_GATE_FROM": str(self.first)}
        if self.last is not None:
            e["WRAP_GATE_TO"] = str(self.last)
        return e

    def open(self):
        self.close()  # the last writer gone: every waiting read returns, and later ones at once


def wait_gone(pids, what, timeout_s=60.0):
    """Wait until every process in pids has exited (pidfd: no polling)."""
    deadline = time.monotonic() + timeout_s
    for pid in pids:
        try:
            fd = os.pidfd_open(pid)
        except ProcessLookupError:
            continue
        try:
            ready, _, _ = select.select([fd], [], [], max(0.0, deadline - time.monotonic()))
            if not ready:
                raise AssertionError(f"{what}: process {pid} still alive after {timeout_s:g} s")
        finally:
            os.close(fd)

"""A campaign's folder on disk: the manifest of finished runs (append-only
JSON lines, fsynced), the run folders and their integrity check, the lock
that keeps two runners apart, and the scan that says what is done, what is
broken and what is left.

    DIR/campaign.toml   verbatim copy of the campaign file (latest run)
    DIR/campaign.json   the campaign as validated (the report reads it)
    DIR/plan.json       every planned run: id, flags, config hash
    DIR/manifest.jsonl  one event per line: done, failed, invalid
    DIR/runs/<condition>/seed-NNNN/   the simulator's outputs + run.json

The simulator writes its completion marker (complete.json, listing every
file it wrote with its size) last, and moves its folder into place only
then; a run whose outputs lack it, or whose files differ from what it
lists, is not done. Runs recorded before the simulator wrote a marker (their
manifest entry lists none) stay done on their checksums alone: resuming an
older campaign does not redo them.
"""

from __future__ import annotations

import errno
import fcntl
import hashlib
import json
import os
import re
import shutil
import time
from dataclasses import dataclass, field
from pathlib import Path

MANIFEST = "manifest.jsonl"
PLAN = "plan.json"
CAMPAIGN_JSON = "campaign.json"
CAMPAIGN_COPY = "campaign.toml"
RUNS = "runs"
LOCK = ".lock"
RUN_JSON = "run.json"
# What every successful swarmhh-sim run leaves in --out (besides snapshots).
COMPLETE_MARKER = "complete.json"
REQUIRED_OUTPUTS = ("metrics.csv", "team.csv", "metrics.json", "telemetry.lcmlog", "final.png")
SNAPSHOT_RE = re.compile(r"^snapshot_.*s\.png$")
TMP_RE = re.compile(r"\.tmp-\d+$")
# The simulator's own temporary folder beside its --out (.<name>.partial-<pid>),
# left only by a simulator killed outright.
SIM_PARTIAL_RE = re.compile(r"^\..+\.partial-\d+(\.old)?$")


def sha256_file(path: Path) -> str:
    h = hashlib.sha256()
    with open(path, "rb") as f:
        for block in iter(lambda: f.read(1 << 20), b""):
            h.update(block)
    return h.hexdigest()


def fsync_dir(path: Path):
    fd = os.open(path, os.O_RDONLY | os.O_DIRECTORY)
    try:
        os.fsync(fd)
    finally:
        os.close(fd)


def write_json_atomic(path: Path, data, fsync=True):
    tmp = path.with_name(f".{path.name}.part-{os.getpid()}")
    with open(tmp, "w", encoding="utf-8") as f:
        json.dump(data, f, indent=2, sort_keys=False)
        f.write("\n")
        f.flush()
        if fsync:
            os.fsync(f.fileno())
    os.replace(tmp, path)
    if fsync:
        fsync_dir(path.parent)


def write_text_atomic(path: Path, text: str):
    tmp = path.with_name(f".{path.name}.part-{os.getpid()}")
    with open(tmp, "w", encoding="utf-8") as f:
        f.write(text)
        f.flush()
        os.fsync(f.fileno())
    os.replace(tmp, path)
    fsync_dir(path.parent)


def now_iso() -> str:
    return time.strftime("%Y-%m-%dT%H:%M:%S%z")


def expected_snapshots(argv) -> int:
    argv = list(argv)
    if "--snapshot" in argv:
        return len(argv[argv.index("--snapshot") + 1].split(","))
    return 0


def marker_problem(run_dir: Path, files: dict) -> str | None:
    """None when run_dir's completion marker lists exactly the other files
    of `files` with their sizes."""
    try:
        marker = json.loads((run_dir / COMPLETE_MARKER).read_text(encoding="utf-8"))
        listed = marker["files"]
        if marker.get("complete") is not True or not isinstance(listed, dict):
            raise ValueError
    except (OSError, ValueError, KeyError, TypeError):
        return f"{COMPLETE_MARKER} missing or unreadable: the simulator did not finish this run"
    outputs = {n: m.get("bytes") for n, m in files.items() if n not in (COMPLETE_MARKER, RUN_JSON)}
    if listed != outputs:
        return f"the outputs differ from what {COMPLETE_MARKER} lists (files of another run mixed in?)"
    return None


def output_problem(files: dict, argv, require_marker=True) -> str | None:
    """What is missing from a run's output listing, or None."""
    required = REQUIRED_OUTPUTS + ((COMPLETE_MARKER,) if require_marker else ())
    missing = [n for n in required if n not in files]
    if missing:
        return f"output missing: {', '.join(missing)}"
    snaps = sum(1 for n in files if SNAPSHOT_RE.match(n))
    want = expected_snapshots(argv)
    if snaps != want:
        return f"{snaps} snapshot picture(s), expected {want}"
    return None


class ManifestLockedError(Exception):
    pass


class Lock:
    """An exclusive flock on DIR/.lock for the runner's lifetime; the kernel
    drops it when the process dies, SIGKILL included."""

    def __init__(self, out_dir: Path):
        self.path = out_dir / LOCK
        self.fd = None

    def acquire(self):
        fd = os.open(self.path, os.O_RDWR | os.O_CREAT, 0o644)
        try:
            fcntl.flock(fd, fcntl.LOCK_EX | fcntl.LOCK_NB)
        except OSError as e:
            os.close(fd)
            if e.errno in (errno.EWOULDBLOCK, errno.EAGAIN):
                raise ManifestLockedError(
                    f"{self.path.parent}: another runner is working on this campaign "
                    f"(pid {holder_pid(self.path.parent) or '?'})") from e
            raise
        os.ftruncate(fd, 0)
        os.write(fd, f"{os.getpid()}\n".encode())
        self.fd = fd

    def release(self):
        if self.fd is not None:
            os.close(self.fd)
            self.fd = None


def holder_pid(out_dir: Path):
    """The pid of a live runner holding the lock, or None."""
    p = out_dir / LOCK
    if not p.exists():
        return None
    fd = os.open(p, os.O_RDONLY)
    try:
        try:
            fcntl.flock(fd, fcntl.LOCK_SH | fcntl.LOCK_NB)
        except OSError:
            txt = p.read_text().strip()
            return int(txt) if txt.isdigit() else -1
        fcntl.flock(fd, fcntl.LOCK_UN)
        return None
    finally:
        os.close(fd)


class Manifest:
    """Append-only JSON lines. A line cut short by a crash is skipped (and
    reported); the next append starts on a fresh line."""

    def __init__(self, path: Path):
        self.path = path
        self.f = None
        self.warnings = []

    def read(self) -> list:
        events = []
        self.warnings = []
        if not self.path.exists():
            return events
        with open(self.path, "rb") as f:
            for n, raw in enumerate(f, 1):
                line = raw.strip()
                if not line:
                    continue
                try:
                    ev = json.loads(line)
                    if not isinstance(ev, dict) or "event" not in ev or "run" not in ev:
                        raise ValueError("not an event")
                except ValueError:
                    self.warnings.append(f"{self.path}: line {n} is unreadable (cut short?); ignored")
                    continue
                events.append(ev)
        return events

    def open(self):
        self.f = open(self.path, "ab")
        if self.f.tell() > 0:
            with open(self.path, "rb") as r:
                r.seek(-1, os.SEEK_END)
                if r.read(1) != b"\n":
                    self.f.write(b"\n")  # end a line a crash cut short

    def append(self, event: dict):
        event = {"event": event.pop("event"), "run": event.pop("run"), **event}
        self.f.write((json.dumps(event, sort_keys=False) + "\n").encode())
        self.f.flush()
        os.fsync(self.f.fileno())

    def close(self):
        if self.f:
            self.f.close()
            self.f = None


def verify_run(run_dir: Path, entry: dict, argv) -> str | None:
    """None when the folder holds exactly what the manifest entry says."""
    if not run_dir.is_dir():
        return "in the manifest, but its folder is missing"
    rj = run_dir / RUN_JSON
    if not rj.is_file():
        return "run.json missing"
    try:
        info = json.loads(rj.read_text(encoding="utf-8"))
        files = info["files"]
    except (ValueError, KeyError, TypeError):
        return "run.json unreadable"
    if info.get("config_hash") != entry.get("config_hash"):
        return "run.json's configuration differs from the manifest's"
    if files != entry.get("files"):
        return "run.json's file list or checksums differ from the manifest's"
    # An entry without the marker was recorded before the simulator wrote
    # one: its checksums below are its proof of completeness.
    legacy = COMPLETE_MARKER not in (entry.get("files") or {})
    problem = output_problem(files, argv, require_marker=not legacy)
    if problem:
        return problem
    present = {p.name for p in run_dir.iterdir()}
    extra = sorted(present - set(files) - {RUN_JSON})
    if extra:
        return f"unexpected file(s): {', '.join(extra)}"
    for name, meta in files.items():
        p = run_dir / name
        if not p.is_file():
            return f"file missing: {name}"
        if p.stat().st_size != meta.get("bytes"):
            return f"size mismatch: {name} ({p.stat().st_size} bytes, expected {meta.get('bytes')})"
        if sha256_file(p) != meta.get("sha256"):
            return f"checksum mismatch: {name}"
    return None


@dataclass
class Scan:
    done: dict = field(default_factory=dict)        # run id -> manifest done event
    invalid: list = field(default_factory=list)     # (run id, reason)
    leftovers: list = field(default_factory=list)   # half-written *.tmp-<pid> and .*.partial-<pid> folders
    legacy: list = field(default_factory=list)      # done runs recorded before completion markers
    missing: list = field(default_factory=list)     # planned, never finished
    failures: dict = field(default_factory=dict)    # run id -> [failed events], all history
    conflicts: list = field(default_factory=list)   # (run id, manifest hash, planned hash)
    foreign: list = field(default_factory=list)     # run folders not in the plan
    warnings: list = field(default_factory=list)


def run_dir_of(out_dir: Path, run_id: str) -> Path:
    return out_dir / RUNS / run_id


def scan(out_dir: Path, runs, manifest: Manifest) -> Scan:
    """Compare the manifest, the run folders and the plan (read-only)."""
    s = Scan()
    events = manifest.read()
    s.warnings += manifest.warnings
    state = {}
    for ev in events:
        if ev["event"] in ("done", "invalid"):
            state[ev["run"]] = ev
        elif ev["event"] == "failed":
            s.failures.setdefault(ev["run"], []).append(ev)
    planned = {r.id: r for r in runs}
    for r in runs:
        d = run_dir_of(out_dir, r.id)
        ev = state.get(r.id)
        if ev is not None and ev["event"] == "done":
            if ev.get("config_hash") != r.config_hash:
                s.conflicts.append((r.id, ev.get("config_hash"), r.config_hash))
                continue
            reason = verify_run(d, ev, r.argv)
            if reason is None:
                s.done[r.id] = ev
                if COMPLETE_MARKER not in (ev.get("files") or {}):
                    s.legacy.append(r.id)
            else:
                s.invalid.append((r.id, reason))
        elif d.exists():
            s.invalid.append((r.id, "folder present, but not in the manifest"))
        else:
            s.missing.append(r.id)
    runs_root = out_dir / RUNS
    if runs_root.is_dir():
        for cond in sorted(runs_root.iterdir()):
            if not cond.is_dir():
                continue
            for d in sorted(cond.iterdir()):
                rid = f"{cond.name}/{d.name}"
                if TMP_RE.search(d.name) or SIM_PARTIAL_RE.match(d.name):
                    s.leftovers.append(d)
                elif rid not in planned:
                    s.foreign.append(d)
    return s


def remove_tree(path: Path):
    if path.is_dir() and not path.is_symlink():
        shutil.rmtree(path)
    elif path.exists() or path.is_symlink():
        path.unlink()

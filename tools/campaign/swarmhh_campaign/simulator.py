"""What the swarmhh-sim binary is and accepts: its flags (parsed from --help),
its version, its checksum, and the dry check that asks it whether it accepts
a run's flags before a campaign starts."""

from __future__ import annotations

import hashlib
import os
import re
import shutil
import subprocess
import tempfile
from concurrent.futures import ThreadPoolExecutor
from dataclasses import dataclass
from pathlib import Path

# The repository root: tools/campaign/swarmhh_campaign/ is three levels down.
REPO_ROOT = Path(__file__).resolve().parents[3]
DEFAULT_SIMULATOR = REPO_ROOT / "build" / "release" / "sim_host" / "swarmhh-sim"
SIMULATOR_ENV = "SWARMHH_SIM"

# Simulated time of a dry check [s]: long enough to build the world and run
# a few control ticks, short enough to cost nothing.
DRY_CHECK_SECONDS = 0.05
# A simulator that hangs on --help / --version / a dry check is broken [s].
PROBE_TIMEOUT_S = 60.0

# "  --radio-loss FLOAT:FLOAT in [0 - 1]=0" or "  -h,--help  Print ...".
_HELP_FLAG = re.compile(r"^\s*(?:-\w,)?--([a-z0-9][a-z0-9-]*)(?:\s+(\S+))?")
_VALUE_TYPES = ("TEXT", "INT", "UINT", "FLOAT", "NUMBER")
_HELP_HINT = re.compile(r"^Run with --help( or --help-all)? for more information\.?$")


class SimulatorError(Exception):
    """The simulator is missing or does not answer --help / --version."""


@dataclass(frozen=True)
class SimulatorInfo:
    path: Path
    version: str
    sha256: str
    # flag name (no dashes) -> True when it takes a value, False for a switch.
    flags: dict

    def to_json(self) -> dict:
        return {"path": str(self.path), "version": self.version, "sha256": self.sha256}


def default_simulator() -> Path:
    env = os.environ.get(SIMULATOR_ENV)
    return Path(env) if env else DEFAULT_SIMULATOR


def file_sha256(path: Path) -> str:
    h = hashlib.sha256()
    with open(path, "rb") as f:
        for block in iter(lambda: f.read(1 << 20), b""):
            h.update(block)
    return h.hexdigest()


def parse_help(text: str) -> dict:
    """Flag name -> takes a value, from CLI11's --help text."""
    flags = {}
    for line in text.splitlines():
        m = _HELP_FLAG.match(line)
        if not m:
            continue
        name, after = m.group(1), m.group(2) or ""
        flags[name] = after.split(":")[0].split("=")[0] in _VALUE_TYPES
    return flags


def probe(path: Path) -> SimulatorInfo:
    """Ask the binary for its flags and version; raise SimulatorError if it can't say."""
    path = Path(path)
    if not path.is_file():
        raise SimulatorError(
            f"simulator not found: {path} (build it: cmake --preset release && "
            f"cmake --build --preset release, or pass --simulator)")
    if not os.access(path, os.X_OK):
        raise SimulatorError(f"simulator is not executable: {path}")
    try:
        h = subprocess.run([str(path), "--help"], capture_output=True, text=True,
                           timeout=PROBE_TIMEOUT_S, stdin=subprocess.DEVNULL)
        v = subprocess.run([str(path), "--version"], capture_output=True, text=True,
                           timeout=PROBE_TIMEOUT_S, stdin=subprocess.DEVNULL)
    except (OSError, subprocess.TimeoutExpired) as e:
        raise SimulatorError(f"simulator {path} does not answer --help/--version: {e}") from e
    if h.returncode != 0 or v.returncode != 0:
        raise SimulatorError(
            f"simulator {path}: --help exited {h.returncode}, --version exited {v.returncode}: "
            f"{(h.stderr or v.stderr).strip()}")
    flags = parse_help(h.stdout)
    if "out" not in flags or "seed" not in flags:
        raise SimulatorError(f"simulator {path}: --help lists no --out/--seed; is it swarmhh-sim?")
    return SimulatorInfo(path=path.resolve(), version=v.stdout.strip(),
                         sha256=file_sha256(path), flags=flags)


@dataclass(frozen=True)
class DryResult:
    index: int
    exit_code: int
    message: str  # the simulator's stderr (exit 2) or a description


def dry_check(sim: Path, argv_tails: list, jobs: int) -> list:
    """Run each flag set for DRY_CHECK_SECONDS into a scratch folder.

    argv_tails: lists of flags (without the binary, --out, --seconds and
    --quiet). Returns a DryResult for each one the simulator refused."""
    scratch = Path(tempfile.mkdtemp(prefix="swarmhh-dry-"))
    try:
        def one(i_tail):
            i, tail = i_tail
            argv = [str(sim), *tail, "--seconds", str(DRY_CHECK_SECONDS), "--quiet",
                    "--out", str(scratch / f"c{i}")]
            try:
                p = subprocess.run(argv, capture_output=True, text=True,
                                   timeout=PROBE_TIMEOUT_S, stdin=subprocess.DEVNULL)
            except subprocess.TimeoutExpired:
                return DryResult(i, -1, f"no answer within {PROBE_TIMEOUT_S:.0f} s")
            except OSError as e:
                return DryResult(i, -1, f"could not start: {e}")
            if p.returncode == 0:
                return None
            msg = (p.stderr or p.stdout).strip()
            # CLI11's pointer to --help means nothing inside a campaign file.
            msg = "\n".join(ln for ln in msg.splitlines() if not _HELP_HINT.match(ln.strip())).strip()
            for prefix in (f"{sim}:", f"{Path(sim).name}:"):
                msg = msg.removeprefix(prefix).strip()
            return DryResult(i, p.returncode, msg or f"exit status {p.returncode}")

        with ThreadPoolExecutor(max_workers=max(1, jobs)) as pool:
            results = list(pool.map(one, enumerate(argv_tails)))
        return [r for r in results if r is not None]
    finally:
        shutil.rmtree(scratch, ignore_errors=True)

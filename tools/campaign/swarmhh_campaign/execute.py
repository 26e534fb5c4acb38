"""One run, the same on every engine: the simulator writes into
<run>.tmp-<pid>; on success the outputs are checksummed, run.json is written
beside them, everything is fsynced and the folder is renamed to <run>. The
result (a plain dict) goes back to the runner, which alone writes the
manifest. Nothing here imports an engine."""

from __future__ import annotations

import ctypes
import os
import shlex
import signal
import socket
import subprocess
import sys
import time
from pathlib import Path

from . import store

# How much of a failed run's error output is kept in the manifest [chars].
STDERR_KEEP_CHARS = 8000
_sha_cache = {}


def _simulator_sha(path: str) -> str:
    st = os.stat(path)
    key = (path, st.st_mtime_ns, st.st_size)
    if key not in _sha_cache:
        _sha_cache[key] = store.sha256_file(Path(path))
    return _sha_cache[key]


_PR_SET_PDEATHSIG = 1  # <linux/prctl.h>


def die_with_parent():
    """A preexec_fn that makes the child get SIGKILL when the thread that
    started it dies (Linux), so a runner killed with SIGKILL leaves no
    simulator running on; None where that is not available."""
    if not sys.platform.startswith("linux"):
        return None
    try:
        prctl = ctypes.CDLL(None, use_errno=True).prctl
    except (OSError, AttributeError):
        return None
    parent = os.getpid()

    def preexec():
        prctl(_PR_SET_PDEATHSIG, int(signal.SIGKILL), 0, 0, 0)
        if os.getppid() != parent:  # the parent died before prctl took effect
            os._exit(70)
    return preexec


def _tail(text: str, n: int = STDERR_KEEP_CHARS) -> str:
    text = text or ""
    return text if len(text) <= n else "…" + text[-n:]


def execute_run(task: dict, register=None) -> dict:
    """Run task (see runner.make_task); register(popen) lets a local engine
    stop the process on an interrupt. Never raises for a failed run."""
    run_dir = Path(task["run_dir"])
    tmp = run_dir.with_name(f"{run_dir.name}.tmp-{os.getpid()}")
    sim = task["simulator"]
    argv = [sim["path"], *task["argv"], "--out", str(tmp)]
    result = {"run": task["run"], "attempt": task["attempt"], "ok": False,
              "host": socket.gethostname(), "pid": os.getpid(), "argv": argv,
              "started": store.now_iso()}
    t0 = time.monotonic()

    def fail(reason, exit_code=None, stderr="", stdout=""):
        store.remove_tree(tmp)
        # A simulator killed outright (timeout) leaves its own temporary folder.
        for d in tmp.parent.glob(f".{tmp.name}.partial-*"):
            store.remove_tree(d)
        result.update(reason=reason, exit=exit_code, stderr=_tail(stderr), stdout=_tail(stdout, 2000),
                      wall_s=round(time.monotonic() - t0, 3), finished=store.now_iso())
        return result

    try:
        if _simulator_sha(sim["path"]) != sim["sha256"]:
            return fail(f"the simulator at {sim['path']} on {result['host']} is not the binary "
                        f"the campaign was validated with (sha256 differs)")
    except OSError as e:
        return fail(f"simulator not found on {result['host']}: {e}")

    store.remove_tree(tmp)
    tmp.parent.mkdir(parents=True, exist_ok=True)
    try:
        p = subprocess.Popen(argv, stdin=subprocess.DEVNULL, stdout=subprocess.PIPE,
                             stderr=subprocess.PIPE, text=True, errors="replace",
                             preexec_fn=die_with_parent())
    except OSError as e:
        return fail(f"could not start the simulator: {e}")
    if register:
        register(p, True)
    try:
        out, err = p.communicate(timeout=task.get("timeout_s") or None)
    except subprocess.TimeoutExpired:
        p.kill()
        out, err = p.communicate()
        return fail(f"no result within {task['timeout_s']} s (killed)", p.returncode, err, out)
    finally:
        if register:
            register(p, False)
    if p.returncode != 0:
        how = (f"killed by signal {-p.returncode}" if p.returncode < 0
               else f"exit status {p.returncode}")
        return fail(f"swarmhh-sim: {how}", p.returncode, err, out)

    # Checksum every output, then write run.json beside them.
    if not tmp.is_dir():
        return fail("swarmhh-sim exited 0 but wrote no output folder", 0, err, out)
    files = {}
    for f in sorted(tmp.iterdir()):
        if f.is_file():
            files[f.name] = {"sha256": store.sha256_file(f), "bytes": f.stat().st_size}
    problem = store.output_problem(files, task["argv"]) or store.marker_problem(tmp, files)
    if problem:
        return fail(f"swarmhh-sim exited 0 but: {problem}", 0, err, out)
    wall_s = round(time.monotonic() - t0, 3)
    info = {
        "run": task["run"],
        "campaign": task["campaign"],
        "condition": task["condition"],
        "seed": task["seed"],
        "attempt": task["attempt"],
        "config_hash": task["config_hash"],
        "command": argv,
        "command_line": shlex.join(argv),
        "out_final": str(run_dir),
        "simulator": sim,
        "host": result["host"],
        "started": result["started"],
        "finished": store.now_iso(),
        "wall_s": wall_s,
        "stdout": _tail(out, 2000),
        "stderr": _tail(err, 2000),
        "files": files,
    }
    store.write_json_atomic(tmp / store.RUN_JSON, info, fsync=False)
    for f in tmp.iterdir():
        fd = os.open(f, os.O_RDONLY)
        try:
            os.fsync(fd)
        finally:
            os.close(fd)
    store.fsync_dir(tmp)
    if run_dir.exists():
        store.remove_tree(run_dir)
    os.rename(tmp, run_dir)
    store.fsync_dir(run_dir.parent)
    result.update(ok=True, files=files, wall_s=wall_s, finished=info["finished"])
    return result

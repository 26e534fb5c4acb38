"""One run: the simulator writes into <run>.tmp-<pid>; on success the
outputs are checksummed, run.json is written beside them, everything is
fsynced and the folder is renamed to <run>. The result (a plain dict) goes
back to the runner, which alone writes the manifest. The local engine runs
execute_run; the Dask engine runs the same simulate() on a worker into the
worker's own folder and the client commits what comes back (remote.py).
Nothing here imports an engine."""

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


def simulate(task: dict, sim_path: str, tmp: Path, result: dict, register=None):
    """Run the simulator of task with --out tmp and check what it wrote.
    Returns (argv, files, stdout, stderr) on success, or None after filling
    result with the failure (tmp and the simulator's leftovers removed).
    Shared by execute_run (beside the run's folder) and remote.run_remote
    (in a worker's own scratch folder)."""
    argv = [str(sim_path), *task["argv"], "--out", str(tmp)]
    result["argv"] = argv
    t0 = time.monotonic()

    def fail(reason, exit_code=None, stderr="", stdout=""):
        discard(tmp)
        result.update(reason=reason, exit=exit_code, stderr=_tail(stderr), stdout=_tail(stdout, 2000),
                      wall_s=round(time.monotonic() - t0, 3), finished=store.now_iso())
        return None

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

    if not tmp.is_dir():
        return fail("swarmhh-sim exited 0 but wrote no output folder", 0, err, out)
    files = {}
    for f in sorted(tmp.iterdir()):
        if f.is_file():
            files[f.name] = {"sha256": store.sha256_file(f), "bytes": f.stat().st_size}
    problem = store.output_problem(files, task["argv"]) or store.marker_problem(tmp, files)
    if problem:
        return fail(f"swarmhh-sim exited 0 but: {problem}", 0, err, out)
    return argv, files, out, err


def discard(tmp: Path):
    """Remove a run's temporary folder and, when a simulator killed outright
    (timeout) left it, the simulator's own hidden one beside it."""
    store.remove_tree(tmp)
    if tmp.parent.is_dir():
        for d in tmp.parent.glob(f".{tmp.name}.partial-*"):
            store.remove_tree(d)


def run_info(task: dict, result: dict, sim: dict, argv, files, out, err) -> dict:
    """run.json's content for a finished run."""
    return {
        "run": task["run"],
        "campaign": task["campaign"],
        "condition": task["condition"],
        "seed": task["seed"],
        "attempt": task["attempt"],
        "config_hash": task["config_hash"],
        "command": argv,
        "command_line": shlex.join(argv),
        "out_final": task["run_dir"],
        "simulator": sim,
        "host": result["host"],
        "started": result["started"],
        "finished": store.now_iso(),
        "wall_s": result["wall_s"],
        "stdout": _tail(out, 2000),
        "stderr": _tail(err, 2000),
        "files": files,
    }


def commit(tmp: Path, run_dir: Path, info: dict):
    """Write run.json into tmp, fsync everything and rename tmp to run_dir:
    the run's folder appears whole or not at all."""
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


def new_result(task: dict) -> dict:
    return {"run": task["run"], "attempt": task["attempt"], "ok": False,
            "host": socket.gethostname(), "pid": os.getpid(), "argv": None,
            "started": store.now_iso()}


def execute_run(task: dict, register=None) -> dict:
    """Run task (see runner.make_task) beside its run folder, on a machine
    that sees the campaign folder; register(popen) lets a local engine
    stop the process on an interrupt. Never raises for a failed run."""
    run_dir = Path(task["run_dir"])
    tmp = run_dir.with_name(f"{run_dir.name}.tmp-{os.getpid()}")
    sim = task["simulator"]
    result = new_result(task)
    result["argv"] = [sim["path"], *task["argv"], "--out", str(tmp)]
    t0 = time.monotonic()

    def fail(reason):
        result.update(reason=reason, wall_s=round(time.monotonic() - t0, 3), finished=store.now_iso())
        return result

    try:
        if _simulator_sha(sim["path"]) != sim["sha256"]:
            return fail(f"the simulator at {sim['path']} on {result['host']} is not the binary "
                        f"the campaign was validated with (sha256 differs)")
    except OSError as e:
        return fail(f"simulator not found on {result['host']}: {e}")

    done = simulate(task, sim["path"], tmp, result, register)
    if done is None:
        return result
    argv, files, out, err = done
    result["wall_s"] = round(time.monotonic() - t0, 3)
    info = run_info(task, result, sim, argv, files, out, err)
    commit(tmp, run_dir, info)
    result.update(ok=True, files=files, finished=info["finished"])
    return result

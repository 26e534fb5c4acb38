"""Runs on Dask workers that share no folder with the client: the worker
finds its own swarmhh-sim by the client's --version, runs into its own
scratch folder and sends the run's files back in the task's result; the
client writes and checksums them into the campaign folder, atomically as a
local run (execute.commit).

The transfer, one task result per run:

    result["files"]    {name: {"sha256", "bytes"}}  as the worker read them
    result["payload"]  {name: (codec, data)}        codec "zlib" or "raw"

Each file is zlib-compressed when that saves at least a tenth (metrics.json
and the CSVs do; the PNGs are deflated already); the client decompresses
each one and checks its size and sha256 against the worker's before
writing. The whole payload of one run is held in the worker's memory until
the client fetches it, then in the client's: a run whose compressed outputs
exceed TRANSFER_MAX_BYTES fails with that reason rather than exhaust either.

Nothing here imports Dask at module level (the local engine never loads it).
"""

from __future__ import annotations

import hashlib
import os
import shutil
import socket
import subprocess
import tempfile
import threading
import time
import uuid
import zlib
from pathlib import Path

from . import store
from .execute import commit, discard, new_result, run_info, simulate
from .simulator import PROBE_TIMEOUT_S, file_sha256

# Where a worker looks for swarmhh-sim (os.pathsep-separated files, or
# folders whose swarmhh-sim* and */swarmhh-sim are candidates). When set it
# is the only place searched; unset: $SWARMHH_SIM, the client's path, PATH.
SIM_PATH_ENV = "SWARMHH_SIM_PATH"
SIM_ENV = "SWARMHH_SIM"
SIM_NAME = "swarmhh-sim"
# The largest compressed payload one run may send back [bytes]: 1 GiB, far
# above a long run's (metrics.json of ~30 MB compresses to a few MB), low
# enough that one result never takes a worker's memory.
TRANSFER_MAX_BYTES = 1 << 30
# A file is sent compressed only if that saves at least this share of it.
COMPRESS_MIN_SAVING = 0.1
ZLIB_LEVEL = 6  # zlib's default: most of level 9's ratio at a fraction of its time
# The scratch folder's name inside the worker's local directory.
SCRATCH_DIR = "swarmhh-runs"

# (path, mtime_ns, size) -> (version or None, sha256 or None, problem or None)
_probe_cache: dict = {}
_probe_lock = threading.Lock()
# session token -> {Popen}: the simulators a client's runs have running here.
_live: dict = {}
_live_lock = threading.Lock()


def _probe(path: Path):
    """(version, sha256, problem) of one candidate binary, cached by its
    mtime and size so a worker asks each binary once."""
    try:
        st = path.stat()
    except OSError as e:
        return None, None, f"{path}: {e.strerror or e}"
    key = (str(path), st.st_mtime_ns, st.st_size)
    with _probe_lock:
        if key in _probe_cache:
            return _probe_cache[key]
    if not os.access(path, os.X_OK) or not path.is_file():
        got = (None, None, f"{path}: not an executable file")
    else:
        try:
            v = subprocess.run([str(path), "--version"], capture_output=True, text=True,
                               timeout=PROBE_TIMEOUT_S, stdin=subprocess.DEVNULL)
            got = ((v.stdout.strip(), file_sha256(path), None) if v.returncode == 0
                   else (None, None, f"{path}: --version exited {v.returncode}"))
        except (OSError, subprocess.TimeoutExpired) as e:
            got = (None, None, f"{path}: --version: {e}")
    with _probe_lock:
        _probe_cache[key] = got
    return got


def candidates(client_path: str) -> list:
    """The binaries this worker would try, in order (see SIM_PATH_ENV)."""
    listed = os.environ.get(SIM_PATH_ENV)
    out = []
    if listed:
        for entry in filter(None, listed.split(os.pathsep)):
            p = Path(entry).expanduser()
            if p.is_dir():
                out += sorted(p.glob(f"{SIM_NAME}*")) + sorted(p.glob(f"*/{SIM_NAME}"))
            else:
                out.append(p)
    else:
        if os.environ.get(SIM_ENV):
            out.append(Path(os.environ[SIM_ENV]))
        out.append(Path(client_path))
        found = shutil.which(SIM_NAME)
        if found:
            out.append(Path(found))
    seen, unique = set(), []
    for p in out:
        key = os.path.realpath(p)
        if key not in seen:
            seen.add(key)
            unique.append(p)
    return unique


def locate(version: str, sha256: str, client_path: str) -> dict:
    """This worker's swarmhh-sim whose --version is `version` (the one with
    the client's sha256 if there is one, else the first): {"ok": True,
    "path", "version", "sha256", "host"}, or {"ok": False, "reason"} naming
    what was tried. Also what the client calls on each worker (Client.run)
    to accept or refuse it."""
    host = socket.gethostname()
    tried, match = [], None
    for p in candidates(client_path):
        v, sha, problem = _probe(p)
        if problem:
            tried.append(problem)
            continue
        if v != version:
            tried.append(f"{p}: version {v!r}")
            continue
        if sha == sha256:
            match = (p, sha)
            break
        match = match or (p, sha)
        tried.append(f"{p}: version matches, another build (sha256 {sha[:12]})")
    if match is None:
        where = (f"${SIM_PATH_ENV}={os.environ[SIM_PATH_ENV]}" if os.environ.get(SIM_PATH_ENV)
                 else f"${SIM_ENV}, {client_path}, PATH")
        return {"ok": False, "host": host,
                "reason": f"no {SIM_NAME} of version {version!r} on {host} (searched {where}: "
                          + ("; ".join(tried) or "nothing found") + ")"}
    return {"ok": True, "host": host, "path": str(Path(match[0]).resolve()), "version": version,
            "sha256": match[1]}


def _scratch_root() -> Path:
    """The worker's local directory (Dask removes those of dead workers when
    the next worker starts in the same place), else the system's temp."""
    try:
        from distributed import get_worker
        return Path(get_worker().local_directory) / SCRATCH_DIR
    except (ImportError, ValueError, AttributeError):
        return Path(tempfile.gettempdir()) / SCRATCH_DIR


def _pack(tmp: Path, files: dict):
    """{name: (codec, data)} of the run's files, each read once and checked
    against its listed sha256; (payload, bytes) or (None, problem)."""
    payload, total = {}, 0
    for name, meta in files.items():
        raw = (tmp / name).read_bytes()
        if hashlib.sha256(raw).hexdigest() != meta["sha256"]:
            return None, f"{name} changed on the worker after it was checksummed"
        packed = zlib.compress(raw, ZLIB_LEVEL)
        entry = ("zlib", packed) if len(packed) <= (1 - COMPRESS_MIN_SAVING) * len(raw) else ("raw", raw)
        payload[name] = entry
        total += len(entry[1])
        if total > TRANSFER_MAX_BYTES:
            return None, (f"the outputs are over {TRANSFER_MAX_BYTES} bytes compressed, more than "
                          f"one run may send back to the client")
    return payload, total


def run_remote(task: dict, token: str) -> dict:
    """The Dask task: one run on this worker, its files in the result. Never
    raises for a failed run; writes nothing outside the worker's scratch."""
    sim = task["simulator"]
    result = new_result(task)
    t0 = time.monotonic()
    try:
        from distributed import get_worker
        result["worker"] = get_worker().address
    except (ImportError, ValueError, AttributeError):
        result["worker"] = None
    found = locate(sim["version"], sim["sha256"], sim["path"])
    if not found["ok"]:
        result.update(reason=f"worker refused: {found['reason']}", finished=store.now_iso(),
                      wall_s=round(time.monotonic() - t0, 3))
        return result
    root = _scratch_root()
    root.mkdir(parents=True, exist_ok=True)
    scratch = Path(tempfile.mkdtemp(prefix=f"{task['run'].replace('/', '__')}-", dir=root))
    tmp = scratch / f"out.tmp-{os.getpid()}"

    def register(p, alive):
        with _live_lock:
            live = _live.setdefault(token, set())
            (live.add if alive else live.discard)(p)

    try:
        done = simulate(task, found["path"], tmp, result, register)
        if done is None:
            return result
        argv, files, out, err = done
        payload, size = _pack(tmp, files)
        if payload is None:
            result.update(reason=f"cannot send the run back: {size}", finished=store.now_iso(),
                          wall_s=round(time.monotonic() - t0, 3))
            return result
        result.update(ok=True, argv=argv, files=files, payload=payload, payload_bytes=size,
                      stdout=out, stderr=err, wall_s=round(time.monotonic() - t0, 3),
                      simulator={k: found[k] for k in ("path", "version", "sha256")},
                      scratch=str(tmp))
        return result
    finally:
        discard(tmp)
        store.remove_tree(scratch)
        with _live_lock:
            if not _live.get(token):
                _live.pop(token, None)


def stop_runs(token: str) -> int:
    """Terminate this worker's simulators of one client session (Client.run
    on an interrupt: a cancelled Dask task would otherwise run to its end)."""
    with _live_lock:
        procs = list(_live.get(token, ()))
    for p in procs:
        p.terminate()
    return len(procs)


def _plain_name(name) -> bool:
    return (isinstance(name, str) and name not in ("", ".", "..") and "/" not in name
            and os.sep not in name and not name.startswith(".") and name != store.RUN_JSON)


def commit_remote(task: dict, res: dict) -> dict:
    """On the client: write a worker's result into task's run folder (via
    <run>.tmp-<pid>, checked and renamed as a local run) and return the
    result without its payload; a payload that does not match its listing
    is a failed attempt and leaves nothing behind."""
    payload = res.pop("payload", None)
    if not res.get("ok"):
        return res
    run_dir = Path(task["run_dir"])
    tmp = run_dir.with_name(f"{run_dir.name}.tmp-{os.getpid()}")
    files = res["files"]

    def fail(reason):
        store.remove_tree(tmp)
        res.update(ok=False, reason=reason, files=None)
        return res

    if not isinstance(payload, dict) or set(payload) != set(files) or not all(map(_plain_name, files)):
        return fail("the worker's result does not carry exactly the files it lists")
    store.remove_tree(tmp)
    tmp.mkdir(parents=True)
    try:
        for name in sorted(files):
            codec, data = payload.pop(name)
            if codec not in ("zlib", "raw"):
                return fail(f"{name}: unknown transfer codec {codec!r}")
            try:
                raw = zlib.decompress(data) if codec == "zlib" else data
            except zlib.error as e:
                return fail(f"{name} arrived from the worker damaged (zlib: {e})")
            meta = files[name]
            if len(raw) != meta["bytes"] or hashlib.sha256(raw).hexdigest() != meta["sha256"]:
                return fail(f"{name} arrived from the worker damaged (size or sha256 differs)")
            with open(tmp / name, "wb") as f:
                f.write(raw)
            del raw, data
        problem = store.output_problem(files, task["argv"]) or store.marker_problem(tmp, files)
        if problem:
            return fail(f"the outputs the worker sent: {problem}")
        info = run_info(task, res, res["simulator"], res["argv"], files,
                        res.pop("stdout", ""), res.pop("stderr", ""))
        info["worker"] = {"address": res.get("worker"), "out": res.get("scratch"),
                          "transfer_bytes": res.get("payload_bytes")}
        commit(tmp, run_dir, info)
    except OSError as e:
        return fail(f"writing the worker's outputs: {e}")
    except BaseException:
        store.remove_tree(tmp)
        raise
    res.update(finished=info["finished"], simulator_sha256=res["simulator"]["sha256"])
    return res


def new_token() -> str:
    return uuid.uuid4().hex

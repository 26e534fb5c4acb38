"""Runs on Dask workers that share no folder with the client: the worker
finds its own swarmhh-sim by the client's --version, runs into its own
scratch folder and sends the run's files back; the client writes and
checksums them into the campaign folder, atomically as a local run
(execute.commit).

The transfer. The task's result lists the files as the worker read them,
result["files"] = {name: {"sha256", "bytes"}}, and carries them one of two
ways, chosen by their total size against the task's inline_max_bytes
(INLINE_MAX_BYTES unless the client says otherwise):

- inline, up to that size: result["payload"] = {name: (codec, data)};
- streamed, above it: result["stream"] names the worker's folder, which the
  worker keeps; the client pulls each file in chunks of STREAM_CHUNK_BYTES
  (read_chunk, through Client.run on that worker) and then has the folder
  removed (drop_scratch). Neither side then holds more than a chunk.

Each file or chunk is zlib-compressed when that saves at least a tenth
(codec "zlib", else "raw": metrics.json and the logs shrink, the PNGs are
deflated already). The client decompresses, hashes as it writes, and checks
every file's size and sha256 against the worker's before the run counts.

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
# Runs whose files total at most this travel inside the task's result; larger
# ones are streamed [bytes]. 64 MiB: every run measured so far (a 2000 s,
# 5-robot run has 1.25 MB) goes in one round trip, and a result never holds
# more than this in a worker's or the client's memory.
INLINE_MAX_BYTES = 64 << 20
# One streamed piece of a file [bytes] (before compression).
STREAM_CHUNK_BYTES = 16 << 20
# A streamed run's folder that no client fetched within this is removed by
# the worker's next run (its client died) [s]; a fetch follows the run at once.
STALE_STREAM_S = 6 * 3600
# Written into a streamed run's scratch folder when it waits for its client.
AWAITING = ".awaiting-client"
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


def _encode(raw: bytes):
    """(codec, data): zlib when it saves at least COMPRESS_MIN_SAVING."""
    packed = zlib.compress(raw, ZLIB_LEVEL)
    return ("zlib", packed) if len(packed) <= (1 - COMPRESS_MIN_SAVING) * len(raw) else ("raw", raw)


def _decode(codec, data) -> bytes:
    if codec == "zlib":
        return zlib.decompress(data)
    if codec == "raw":
        return data
    raise ValueError(f"unknown transfer codec {codec!r}")


def _pack(tmp: Path, files: dict):
    """{name: (codec, data)} of the run's files, each read once and checked
    against its listed sha256; (payload, bytes) or (None, problem)."""
    payload, total = {}, 0
    for name, meta in files.items():
        raw = (tmp / name).read_bytes()
        if hashlib.sha256(raw).hexdigest() != meta["sha256"]:
            return None, f"{name} changed on the worker after it was checksummed"
        payload[name] = _encode(raw)
        total += len(payload[name][1])
    return payload, total


def _sweep_stale(root: Path):
    """Remove streamed runs' folders that waited for a client too long."""
    for marker in root.glob(f"*/{AWAITING}"):
        try:
            if time.time() - marker.stat().st_mtime > STALE_STREAM_S:
                store.remove_tree(marker.parent)
        except OSError:
            pass  # another run of this worker removed it first


def _inside_scratch(path: str) -> Path:
    """path as a run's output folder here (<scratch root>/<run>/<out>), or
    ValueError: the client names only folders that a run here returned."""
    p, root = Path(path).resolve(), _scratch_root().resolve()
    if p.parent.parent != root:
        raise ValueError(f"{path} is not a run folder of this worker")
    return p


def read_chunk(path: str, name: str, offset: int, length: int):
    """(codec, data) of bytes offset .. offset+length of a streamed run's
    file (Client.run on the worker that ran it)."""
    if not _plain_name(name):
        raise ValueError(f"not a run's file: {name!r}")
    with open(_inside_scratch(path) / name, "rb") as f:
        f.seek(offset)
        return _encode(f.read(min(length, STREAM_CHUNK_BYTES)))


def drop_scratch(path: str) -> bool:
    """Remove a streamed run's scratch folder once its client has it."""
    store.remove_tree(_inside_scratch(path).parent)
    return True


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
    _sweep_stale(root)
    scratch = Path(tempfile.mkdtemp(prefix=f"{task['run'].replace('/', '__')}-", dir=root))
    tmp = scratch / f"out.tmp-{os.getpid()}"

    def register(p, alive):
        with _live_lock:
            live = _live.setdefault(token, set())
            (live.add if alive else live.discard)(p)

    keep = False
    try:
        done = simulate(task, found["path"], tmp, result, register)
        if done is None:
            return result
        argv, files, out, err = done
        result.update(argv=argv, files=files, stdout=out, stderr=err, scratch=str(tmp),
                      simulator={k: found[k] for k in ("path", "version", "sha256")})
        if sum(m["bytes"] for m in files.values()) > task.get("inline_max_bytes", INLINE_MAX_BYTES):
            (scratch / AWAITING).touch()
            keep = True
            result.update(ok=True, stream=str(tmp), wall_s=round(time.monotonic() - t0, 3))
            return result
        payload, size = _pack(tmp, files)
        if payload is None:
            result.update(reason=f"cannot send the run back: {size}", finished=store.now_iso(),
                          wall_s=round(time.monotonic() - t0, 3))
            return result
        result.update(ok=True, payload=payload, payload_bytes=size, wall_s=round(time.monotonic() - t0, 3))
        return result
    finally:
        if not keep:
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


def commit_remote(task: dict, res: dict, fetch=None) -> dict:
    """On the client: write a worker's result into task's run folder (via
    <run>.tmp-<pid>, checked and renamed as a local run) and return the
    result without its payload. fetch(folder, name, offset, length) gives a
    streamed run's chunks (read_chunk on its worker). Files that do not
    match their listing are a failed attempt and leave nothing behind."""
    payload = res.pop("payload", None)
    stream = res.pop("stream", None)
    if not res.get("ok"):
        return res
    run_dir = Path(task["run_dir"])
    tmp = run_dir.with_name(f"{run_dir.name}.tmp-{os.getpid()}")
    files = res["files"]

    def fail(reason):
        store.remove_tree(tmp)
        res.update(ok=False, reason=reason, files=None)
        return res

    if not all(map(_plain_name, files)) or not (
            (stream is not None and fetch is not None)
            or (isinstance(payload, dict) and set(payload) == set(files))):
        return fail("the worker's result does not carry exactly the files it lists")
    store.remove_tree(tmp)
    tmp.mkdir(parents=True)
    sent = 0
    try:
        for name in sorted(files):
            meta, h, n = files[name], hashlib.sha256(), 0
            with open(tmp / name, "wb") as f:
                while True:
                    if stream is None:
                        if name not in payload:
                            break
                        codec, data = payload.pop(name)
                    elif n < meta["bytes"]:
                        try:
                            codec, data = fetch(stream, name, n, STREAM_CHUNK_BYTES)
                        except Exception as e:  # the worker gone, or its folder
                            return fail(f"fetching {name} from the worker: {type(e).__name__}: {e}")
                    else:
                        break
                    try:
                        raw = _decode(codec, data)
                    except (ValueError, zlib.error) as e:
                        return fail(f"{name} arrived from the worker damaged ({e})")
                    if stream is not None and not raw:
                        return fail(f"{name} arrived from the worker short ({n} of {meta['bytes']} bytes)")
                    sent += len(data)
                    h.update(raw)
                    n += len(raw)
                    f.write(raw)
                    del raw, data
            if n != meta["bytes"] or h.hexdigest() != meta["sha256"]:
                return fail(f"{name} arrived from the worker damaged (size or sha256 differs)")
        problem = store.output_problem(files, task["argv"]) or store.marker_problem(tmp, files)
        if problem:
            return fail(f"the outputs the worker sent: {problem}")
        info = run_info(task, res, res["simulator"], res["argv"], files,
                        res.pop("stdout", ""), res.pop("stderr", ""))
        info["worker"] = {"address": res.get("worker"), "out": res.get("scratch"),
                          "transfer": "stream" if stream else "inline", "transfer_bytes": sent}
        commit(tmp, run_dir, info)
    except OSError as e:
        return fail(f"writing the worker's outputs: {e}")
    except BaseException:
        store.remove_tree(tmp)
        raise
    res.update(finished=info["finished"], simulator_sha256=res["simulator"]["sha256"], transfer_bytes=sent)
    return res


def new_token() -> str:
    return uuid.uuid4().hex

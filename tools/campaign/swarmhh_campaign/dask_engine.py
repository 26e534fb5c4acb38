"""The Dask distributed engine: the campaign's runs as tasks on an existing
cluster (--scheduler) or on a LocalCluster bound to 127.0.0.1.

Workers need no folder in common with the client: each task finds the
worker's own swarmhh-sim by the client's --version, runs into the worker's
scratch folder and returns the run's files in its result, or streams them
in chunks when they are large (remote.py); the client writes them into the
campaign folder. At the start, and whenever runs are
submitted after a new worker joined, the client asks each worker which
binary it would use (remote.locate) and refuses those that have none of
the client's version: each run is submitted to the workers accepted by
then, and only to them. When none of those is connected any more, the run
becomes a failed attempt, retried (on the workers accepted by then) like
any failed run, rather than wait for ever. A worker that dies
mid-run leaves nothing in the campaign folder; the scheduler reruns its
task on another worker (up to distributed.scheduler.allowed-failures,
then the attempt fails and the runner retries it)."""

from __future__ import annotations

import logging
import os
import time
from pathlib import Path

from . import remote
from .runner import LOOPBACK, RunnerError

# How often submit() looks for workers that joined since the last look [s].
WORKER_REFRESH_S = 2.0
# How long to wait for an external scheduler to answer [s].
CONNECT_TIMEOUT_S = 30
# The client's override of remote.INLINE_MAX_BYTES [bytes]: runs whose files
# total more are streamed (0: every run; the tests use it).
INLINE_ENV = "SWARMHH_DASK_INLINE_BYTES"


class DaskEngine:
    name = "dask"

    def __init__(self, jobs: int, sim: dict, scheduler=None, log=print):
        try:
            from dask.distributed import Client, LocalCluster
        except ImportError as e:
            raise RunnerError(f"--engine dask needs dask.distributed (python3-distributed): {e}") from e
        self.sim = sim
        self.log = log
        self.token = remote.new_token()
        self.tasks = {}     # future key -> task
        self.accepted = {}  # worker address -> remote.locate's answer
        self.refused = {}   # worker address -> reason
        self.orphaned = set()  # keys of futures given up for want of an accepted worker
        self.restricted = {}   # future key -> the accepted workers it was submitted to
        self.last_refresh = 0.0
        self.inline_max = int(os.environ.get(INLINE_ENV) or remote.INLINE_MAX_BYTES)
        self.cluster = None
        if scheduler:
            try:
                self.client = Client(scheduler, timeout=f"{CONNECT_TIMEOUT_S}s")
            except OSError as e:
                raise RunnerError(f"no Dask scheduler at {scheduler}: {e}") from e
            try:
                self._upload_package()
            except Exception as e:  # whatever a worker raised while taking the package
                self.client.close()
                raise RunnerError(f"could not send this package to the workers of {scheduler}: "
                                  f"{type(e).__name__}: {e}") from e
        else:
            # Workers are spawned processes: make sure they import this package.
            pkg_parent = str(Path(__file__).resolve().parents[1])
            pp = os.environ.get("PYTHONPATH", "")
            if pkg_parent not in pp.split(os.pathsep):
                os.environ["PYTHONPATH"] = pkg_parent + (os.pathsep + pp if pp else "")
            # No dashboard; and the HTTP servers that scheduler and workers start
            # anyway (health, metrics routes) would bind every interface unless
            # told otherwise: keep everything on loopback.
            self.cluster = LocalCluster(n_workers=jobs, threads_per_worker=1, processes=True,
                                        host=LOOPBACK, scheduler_port=0, dashboard_address=None,
                                        scheduler_kwargs={"dashboard_address": f"{LOOPBACK}:0"},
                                        worker_dashboard_address=f"{LOOPBACK}:0",
                                        silence_logs=logging.ERROR)
            self.client = Client(self.cluster)
        try:
            self._refresh()
            if not self.accepted:
                why = "; ".join(f"{a}: {r}" for a, r in sorted(self.refused.items()))
                raise RunnerError(f"no Dask worker can run this campaign's simulator "
                                  f"(version {sim['version']!r}): "
                                  + (why or "the scheduler has no workers"))
        except BaseException:
            self.close()
            raise
        n = len(self.accepted)
        log(f"dask: {n} worker(s) with swarmhh-sim {sim['version']}"
            + (f", {len(self.refused)} refused" if self.refused else ""))

    def _upload_package(self):
        """Send this package to every worker. A worker that served an earlier
        client keeps that client's modules in sys.modules (upload_file reloads
        only the top-level package): forget them first, so every submodule is
        imported afresh from this upload. exec and the code travel as a
        builtin and a string, since the package may not be there yet."""
        import tempfile
        import zipfile
        forget = ("import sys\n"
                  "for m in [m for m in sys.modules if m.split('.')[0] == 'swarmhh_campaign']:\n"
                  "    del sys.modules[m]\n")
        self.client.run(exec, forget, {})
        pkg = Path(__file__).resolve().parent
        with tempfile.TemporaryDirectory() as d:
            z = Path(d) / "swarmhh_campaign.zip"
            with zipfile.ZipFile(z, "w") as zf:
                for f in sorted(pkg.glob("*.py")):
                    zf.write(f, f"swarmhh_campaign/{f.name}")
            self.client.upload_file(str(z))

    def _refresh(self) -> set:
        """Ask the workers not seen before which simulator they would use;
        returns the addresses of the workers connected now."""
        self.last_refresh = time.monotonic()
        known = set(self.accepted) | set(self.refused)
        connected = set(self.client.scheduler_info()["workers"])
        new = sorted(connected - known)
        if not new:
            return connected
        answers = self.client.run(remote.locate, self.sim["version"], self.sim["sha256"],
                                  self.sim["path"], workers=new, on_error="return")
        for addr, ans in sorted(answers.items()):
            if isinstance(ans, dict) and ans.get("ok"):
                self.accepted[addr] = ans
            else:
                reason = ans.get("reason") if isinstance(ans, dict) else f"{type(ans).__name__}: {ans}"
                self.refused[addr] = reason
                self.log(f"dask: refused worker {addr}: {reason}")
        return connected

    def submit(self, task):
        if time.monotonic() - self.last_refresh > WORKER_REFRESH_S:
            self._refresh()
        task = dict(task, inline_max_bytes=self.inline_max)
        # Strict restrictions: with loose ones Dask's work stealing hands
        # queued runs to any idle worker, refused ones included.
        fut = self.client.submit(remote.run_remote, task, self.token,
                                 key=f"{task['run']}#{task['attempt']}-{time.time_ns()}",
                                 pure=False, retries=0, workers=sorted(self.accepted),
                                 allow_other_workers=False)
        self.tasks[fut.key] = task
        self.restricted[fut.key] = frozenset(self.accepted)
        return fut

    def wait_first(self, futures):
        from dask.distributed import wait
        if time.monotonic() - self.last_refresh > WORKER_REFRESH_S:
            connected = self._refresh()
            # A run none of whose workers is connected any more would wait for
            # ever: it becomes a failed attempt, and its retry goes to the
            # workers accepted by then.
            orphans = [f for f in futures if not f.done() and not self.restricted[f.key] & connected]
            if orphans:
                self.client.cancel(orphans)
                self.orphaned.update(f.key for f in orphans)
                return set(orphans)
        try:
            res = wait(futures, timeout=0.5, return_when="FIRST_COMPLETED")
        except Exception:  # distributed raises TimeoutError on timeout
            return set()
        return set(res.done)

    def result(self, fut):
        task = self.tasks.pop(fut.key)
        allowed = self.restricted.pop(fut.key)
        if fut.key in self.orphaned:
            self.orphaned.discard(fut.key)
            return {"run": task["run"], "attempt": task["attempt"], "ok": False,
                    "reason": "none of the workers this run was given to is connected any more "
                              f"({', '.join(sorted(allowed))})"}
        res = fut.result()
        fut.release()  # the worker may drop the payload now
        stream, addr = res.get("stream"), res.get("worker")
        if stream is None:
            return remote.commit_remote(task, res)

        def fetch(folder, name, offset, length):
            return self.client.run(remote.read_chunk, folder, name, offset, length, workers=[addr])[addr]

        try:
            return remote.commit_remote(task, res, fetch)
        finally:
            try:
                self.client.run(remote.drop_scratch, stream, workers=[addr], on_error="ignore")
            except Exception:  # the worker gone: its folder goes with its local directory
                pass

    def interrupt(self, futures):
        self.client.cancel(list(futures))
        try:
            self.client.run(remote.stop_runs, self.token, on_error="ignore")
        except Exception:  # a worker gone meanwhile: nothing of ours runs there
            pass

    def close(self):
        self.client.close()
        if self.cluster is not None:
            self.cluster.close()

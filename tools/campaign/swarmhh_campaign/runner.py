"""The campaign runner: checks what is already done, reruns what is broken,
runs the rest in parallel (local processes, or a Dask distributed cluster:
dask_engine.py),
retries a failed run once, and records every outcome in the manifest.

Only this module's main thread writes the manifest, so an engine's workers
never need to share a file handle; a run counts as done once its 'done'
line is on disk (fsynced), and not before."""

from __future__ import annotations

import json
import os
import signal
import sys
import threading
from concurrent.futures import FIRST_COMPLETED, ThreadPoolExecutor
from concurrent.futures import wait as futures_wait
from pathlib import Path

from . import store
from .execute import execute_run


LOOPBACK = "127.0.0.1"
# Test hook: when this names a file (the tests give a FIFO they hold open),
# the main thread writes "<event> <run id>" to it after each manifest line it
# appends for a run ('done' or 'failed'), so a test waits for an outcome
# instead of sleeping. Unset in normal use: nothing is written.
EVENTS_ENV = "SWARMHH_CAMPAIGN_EVENTS"


class _Events:
    """The EVENTS_ENV sink: one line per recorded outcome, or nothing."""

    def __init__(self):
        path = os.environ.get(EVENTS_ENV)
        self.f = open(path, "a", buffering=1, encoding="utf-8") if path else None

    def emit(self, event, run_id):
        if self.f:
            self.f.write(f"{event} {run_id}\n")  # one short line: a single atomic write

    def close(self):
        if self.f:
            self.f.close()


class RunnerError(Exception):
    """The campaign folder can't be used (locked, or holds other runs)."""


def default_jobs() -> int:
    try:
        return len(os.sched_getaffinity(0))
    except AttributeError:
        return os.cpu_count() or 1


def make_task(camp, out_dir: Path, run, attempt: int, timeout_s=None) -> dict:
    return {
        "run": run.id,
        "run_dir": str(store.run_dir_of(out_dir, run.id)),
        "campaign": camp.name,
        "condition": {"id": run.condition.id, "label": run.condition.label,
                      "factors": run.condition.factors},
        "seed": run.seed,
        "argv": list(run.argv),
        "config_hash": run.config_hash,
        "simulator": camp.sim_info.to_json(),
        "attempt": attempt,
        "timeout_s": timeout_s,
    }


class LocalEngine:
    """A thread per job, each waiting on one simulator process."""

    name = "local"

    def __init__(self, jobs: int):
        self.pool = ThreadPoolExecutor(max_workers=jobs, thread_name_prefix="run")
        self.live = set()
        self.lock = threading.Lock()
        self.stopping = False

    def _register(self, p, alive):
        with self.lock:
            if alive:
                self.live.add(p)
                if self.stopping:
                    p.terminate()
            else:
                self.live.discard(p)

    def submit(self, task):
        return self.pool.submit(execute_run, task, self._register)

    def wait_first(self, futures):
        done, _ = futures_wait(futures, timeout=0.5, return_when=FIRST_COMPLETED)
        return done

    def result(self, fut):
        return fut.result()

    def interrupt(self, futures):
        with self.lock:
            self.stopping = True
            for f in futures:
                f.cancel()
            for p in list(self.live):
                p.terminate()
        futures_wait(futures)

    def close(self):
        self.pool.shutdown(wait=True, cancel_futures=True)


class _Progress:
    def __init__(self, total, enabled):
        self.bar = None
        self.count = 0
        self.total = total
        if enabled and total:
            try:
                from tqdm import tqdm
                self.bar = tqdm(total=total, unit="run", dynamic_ncols=True, file=sys.stderr,
                                smoothing=0.1)
            except ImportError:
                self.bar = None

    def add_total(self, n):
        self.total += n
        if self.bar:
            self.bar.total = self.total
            self.bar.refresh()

    def note(self, line):
        if self.bar:
            self.bar.write(line, file=sys.stderr)
        else:
            print(line, file=sys.stderr, flush=True)

    def update(self, line):
        self.count += 1
        if self.bar:
            self.bar.update(1)
            if line.startswith("FAILED"):
                self.bar.write(line, file=sys.stderr)
        else:
            print(f"[{self.count:>{len(str(self.total))}}/{self.total}] {line}", file=sys.stderr, flush=True)

    def close(self):
        if self.bar:
            self.bar.close()


def _check_folder(out_dir: Path, camp):
    cj = out_dir / store.CAMPAIGN_JSON
    if cj.exists():
        try:
            old = json.loads(cj.read_text(encoding="utf-8"))
        except ValueError:
            old = {}
        if old.get("name") and old["name"] != camp.name:
            raise RunnerError(f"{out_dir} holds campaign '{old['name']}', not '{camp.name}': "
                              f"use another --out")


def run_campaign(camp, out_dir, jobs=None, engine="local", scheduler=None, retries=1,
                 timeout_s=None, progress=None, log=None) -> int:
    """Run every planned run not yet done. Returns the exit status:
    0 all done, 1 some run failed after its retries, 130 interrupted."""
    out_dir = Path(out_dir).resolve()
    jobs = jobs or default_jobs()
    log = log or (lambda msg: print(msg, file=sys.stderr, flush=True))
    if progress is None:
        progress = sys.stderr.isatty()
    out_dir.mkdir(parents=True, exist_ok=True)
    lock = store.Lock(out_dir)
    try:
        lock.acquire()
    except store.ManifestLockedError as e:
        raise RunnerError(str(e)) from e
    manifest = store.Manifest(out_dir / store.MANIFEST)
    try:
        _check_folder(out_dir, camp)
        sc = store.scan(out_dir, camp.runs, manifest)
        if sc.conflicts:
            rid, old, new = sc.conflicts[0]
            raise RunnerError(
                f"{out_dir}: {len(sc.conflicts)} finished run(s) were made with a different "
                f"configuration than {camp.path} now gives (e.g. {rid}: {old} vs {new}); "
                f"use another --out, or restore the campaign file")
        store.write_text_atomic(out_dir / store.CAMPAIGN_COPY, camp.source_text)
        store.write_json_atomic(out_dir / store.CAMPAIGN_JSON, camp.normalized())
        store.write_json_atomic(out_dir / store.PLAN, {
            "campaign": camp.name, "simulator": camp.sim_info.to_json(),
            "runs": [r.to_json() for r in camp.runs]})
        for w in sc.warnings:
            log(f"warning: {w}")
        manifest.open()
        for d in sc.leftovers:
            log(f"removing half-written run folder {d.relative_to(out_dir)}")
            store.remove_tree(d)
        for rid, reason in sc.invalid:
            log(f"rerun {rid}: {reason}")
            store.remove_tree(store.run_dir_of(out_dir, rid))
            manifest.append({"event": "invalid", "run": rid, "reason": reason, "time": store.now_iso()})
        other = sum(1 for ev in sc.done.values()
                    if ev.get("simulator_sha256") not in (None, camp.sim_info.sha256))
        if other:
            log(f"note: {other} finished run(s) were made by another simulator binary than "
                f"{camp.sim_info.path} is now; they are kept (use another --out to redo them)")
        if sc.foreign:
            log(f"note: {len(sc.foreign)} run folder(s) under runs/ are not in this campaign; left alone")

        todo = [r for r in camp.runs if r.id not in sc.done]
        log(f"{camp.name}: {len(camp.runs)} runs ({len(camp.conditions)} conditions x "
            f"{len(camp.seeds)} seeds): {len(sc.done)} done, {len(todo)} to run"
            + (f" ({len(sc.invalid)} rerun as broken)" if sc.invalid else "")
            + (f"; engine dask, scheduler {scheduler}" if engine == "dask" and scheduler
               else f"; engine {engine}, {jobs} jobs"))
        if not todo:
            return 0
        return _execute(camp, out_dir, todo, jobs, engine, scheduler, retries, timeout_s,
                        progress, log, manifest)
    finally:
        manifest.close()
        lock.release()


def _execute(camp, out_dir, todo, jobs, engine_name, scheduler, retries, timeout_s,
             progress, log, manifest) -> int:
    if engine_name == "dask":
        from .dask_engine import DaskEngine
        eng = DaskEngine(jobs, camp.sim_info.to_json(), scheduler, log)
    else:
        eng = LocalEngine(jobs)
    by_id = {r.id: r for r in todo}
    bar = _Progress(len(todo), progress)
    pending = {}
    final_failures = []
    retried = []
    done_count = 0
    interrupted = False
    events = _Events()

    def submit(run, attempt):
        fut = eng.submit(make_task(camp, out_dir, run, attempt, timeout_s))
        pending[fut] = (run, attempt)

    def record(res, run, attempt):
        nonlocal done_count
        if res.get("ok"):
            manifest.append({"event": "done", "run": run.id, "config_hash": run.config_hash,
                             "attempt": attempt, "seed": run.seed, "files": res["files"],
                             "wall_s": res.get("wall_s"), "host": res.get("host"),
                             "simulator_sha256": res.get("simulator_sha256") or camp.sim_info.sha256,
                             "time": store.now_iso()})
            done_count += 1
            events.emit("done", run.id)
            return "ok", f"ok     {run.id} ({res.get('wall_s', 0):.1f} s)"
        final = attempt > retries
        manifest.append({"event": "failed", "run": run.id, "config_hash": run.config_hash,
                         "attempt": attempt, "final": final, "seed": run.seed,
                         "reason": res.get("reason"), "exit": res.get("exit"),
                         "stderr": res.get("stderr", ""), "command": res.get("argv"),
                         "host": res.get("host"), "time": store.now_iso()})
        events.emit("failed", run.id)
        if final:
            final_failures.append((run, res))
            return "failed", f"FAILED {run.id} (attempt {attempt}): {res.get('reason')}"
        retried.append(run.id)
        return "retry", f"retry  {run.id} (attempt {attempt} failed: {res.get('reason')})"

    old_term = signal.getsignal(signal.SIGTERM)

    def on_term(signum, frame):
        raise KeyboardInterrupt

    if threading.current_thread() is threading.main_thread():
        signal.signal(signal.SIGTERM, on_term)
    try:
        for r in todo:
            submit(r, 1)
        while pending:
            for fut in eng.wait_first(list(pending)):
                run, attempt = pending.pop(fut)
                try:
                    res = eng.result(fut)
                except Exception as e:  # an engine error is a failed attempt, never a lost run
                    res = {"ok": False, "reason": f"engine error: {type(e).__name__}: {e}"}
                what, line = record(res, run, attempt)
                if what == "retry":
                    bar.note(line)
                    submit(run, attempt + 1)
                else:
                    bar.update(line)
    except KeyboardInterrupt:
        interrupted = True
        bar.close()
        log("interrupted: stopping the runs in progress ...")
        futs = list(pending)
        eng.interrupt(futs)
        # Keep what finished cleanly while stopping; the rest runs next time.
        for fut in futs:
            run, attempt = pending.pop(fut)
            try:
                res = eng.result(fut) if fut.done() and not fut.cancelled() else None
            except Exception:
                res = None
            if res and res.get("ok"):
                record(res, run, attempt)
    finally:
        if threading.current_thread() is threading.main_thread():
            signal.signal(signal.SIGTERM, old_term)
        bar.close()
        eng.close()
        events.close()

    total = len(camp.runs)
    already = total - len(todo)
    log(f"{camp.name}: {already + done_count} of {total} runs done"
        + (f"; {len(set(retried))} needed a retry" if retried else "")
        + (f"; {len(final_failures)} FAILED" if final_failures else ""))
    for run, res in final_failures:
        log(f"  FAILED {run.id}: {res.get('reason')}")
        err = (res.get("stderr") or "").strip()
        if err:
            for line in err.splitlines()[-5:]:
                log(f"      {line}")
        log(f"      command: {' '.join(res.get('argv') or [])}")
    if interrupted:
        log(f"interrupted: run the same command again to resume ({total - already - done_count} left)")
        return 130
    return 1 if final_failures else 0

"""The Dask distributed engine gives the same runs and tables as the default
local engine, on a LocalCluster on 127.0.0.1 and on an external scheduler
whose workers share no folder with the client (scheduler and workers on
loopback, each worker in its own folder with its own simulator); a worker
of another simulator version is refused; a worker killed mid-run leaves
nothing half-written. The default engine needs no Dask."""

import json
import os
import re
import select
import shutil
import signal
import subprocess
import sys
import textwrap
import threading
import time
from pathlib import Path

import pytest

from conftest import CLI, ROOT, Fifo, Gate, cli, make_wrapper, manifest_events, tiny_campaign, wait_gone
from swarmhh_campaign import store
from swarmhh_campaign.runner import LOOPBACK


def _files(out):
    return {e["run"]: e["files"] for e in manifest_events(out) if e["event"] == "done"}


def test_dask_local_cluster_gives_the_same_results_as_the_local_engine(tmp_path, sim):
    pytest.importorskip("distributed")
    camp = tiny_campaign(tmp_path, seeds=3, seconds=80, extra="[record]\nsnapshots = [40]")
    local, dask = tmp_path / "local", tmp_path / "dask"
    cli("run", camp, "--out", local, "--simulator", sim, "--jobs", "2", "--report", check=0)
    p = cli("run", camp, "--out", dask, "--simulator", sim, "--jobs", "2", "--engine", "dask", "--report",
            check=0)
    assert "engine dask" in p.stderr
    a, b = _files(local), _files(dask)
    assert len(a) == 6 and a == b  # every output file bit-identical, run by run
    for rid in a:
        ra = json.loads((local / "runs" / rid / "run.json").read_text())
        rb = json.loads((dask / "runs" / rid / "run.json").read_text())
        assert ra["command"][:-1] == rb["command"][:-1] and ra["config_hash"] == rb["config_hash"]
    for t in ("iterations.csv", "area_per_interval.csv", "heuristic_usage.csv"):
        assert (local / "report" / "tables" / t).read_text() == (dask / "report" / "tables" / t).read_text()


def test_the_local_engine_never_imports_dask(tmp_path, sim):
    camp = tiny_campaign(tmp_path, seeds=1, scenarios='["empty"]')
    code = (
        "import sys; sys.path.insert(0, %r)\n"
        "from swarmhh_campaign import cli\n"
        "rc = cli.main(['run', %r, '--out', %r, '--simulator', %r])\n"
        "rc = rc or cli.main(['report', %r])\n"
        "bad = [m for m in sys.modules if m == 'dask' or m.startswith(('dask.', 'distributed'))]\n"
        "print('rc', rc, 'dask modules', bad)\n"
        "sys.exit(1 if rc or bad else 0)\n"
    ) % (str(ROOT / "tools" / "campaign"), str(camp), str(tmp_path / "out"), str(sim), str(tmp_path / "out"))
    p = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=120)
    assert p.returncode == 0, p.stdout + p.stderr


# --- an external cluster whose workers share no folder with the client -------

class LoopbackCluster:
    """`dask scheduler` and `dask worker` processes on 127.0.0.1 only (every
    listening socket, dashboards included), each worker in its own folder
    with its own swarmhh-sim (SWARMHH_SIM_PATH) and without this package on
    its path: the client uploads it, as to any cluster."""

    def __init__(self, root):
        self.root = root
        self.procs, self.workers = [], {}
        self.env = {k: v for k, v in os.environ.items()
                    if k not in ("PYTHONPATH", "SWARMHH_SIM", "SWARMHH_SIM_PATH", "SWARMHH_CAMPAIGN_EVENTS")}
        self.env["PYTHONDONTWRITEBYTECODE"] = "1"
        d = root / "scheduler"
        d.mkdir(parents=True)
        p = self._start([sys.executable, "-m", "distributed.cli.dask_scheduler", "--host", LOOPBACK,
                         "--port", "0", "--dashboard-address", f"{LOOPBACK}:0"], d, self.env)
        self.address = self._field(self._read_until(p, "Scheduler at:"), "Scheduler at:")
        assert self.address.startswith(f"tcp://{LOOPBACK}:"), self.address

    def _start(self, argv, cwd, env):
        p = subprocess.Popen(argv, cwd=cwd, env=env, stdin=subprocess.DEVNULL,
                             stdout=subprocess.DEVNULL, stderr=subprocess.PIPE)
        self.procs.append(p)
        return p

    def _read_until(self, p, marker, timeout_s=60.0):
        """Read p's stderr until a line holds marker (select, no sleep); return
        what was read, and copy the rest to a log file in the background so
        the pipe never fills."""
        deadline, buf = time.monotonic() + timeout_s, b""
        fd = p.stderr.fileno()
        while marker.encode() not in buf or not buf.endswith(b"\n"):
            ready, _, _ = select.select([fd], [], [], max(0.0, deadline - time.monotonic()))
            chunk = os.read(fd, 65536) if ready else b""
            if not chunk:
                raise AssertionError(f"no '{marker}' from {p.args[2]} within {timeout_s:g} s:\n{buf.decode()}")
            buf += chunk
        log = open(self.root / f"log-{p.pid}.txt", "wb")
        log.write(buf)
        threading.Thread(target=shutil.copyfileobj, args=(p.stderr, log), daemon=True).start()
        return buf.decode(errors="replace")

    @staticmethod
    def _field(text, label):
        return re.search(rf"{label}\s+(tcp://\S+)", text).group(1)

    def add_worker(self, name, simulator, extra_env=None):
        """A worker in root/<name>/ whose SWARMHH_SIM_PATH holds only a copy of simulator."""
        d = self.root / name
        (d / "bin").mkdir(parents=True)
        shutil.copy2(simulator, d / "bin" / "swarmhh-sim")
        env = dict(self.env, SWARMHH_SIM_PATH=str(d / "bin"), **(extra_env or {}))
        p = self._start([sys.executable, "-m", "distributed.cli.dask_worker", self.address,
                         "--host", LOOPBACK, "--dashboard-address", f"{LOOPBACK}:0", "--no-nanny",
                         "--nthreads", "1", "--name", name, "--local-directory", str(d / "space")],
                        d, env)
        # Registered with the scheduler once this line is out: no wait for workers is needed.
        text = self._read_until(p, "Registered to:")
        addr = self._field(text, "Start worker at:")
        self.workers[name] = (p, addr, d)
        return addr

    def close(self):
        """Workers first, each gone before the next, the scheduler last: a
        worker stopping after its scheduler waits out a connect timeout."""
        for p in reversed(self.procs):
            if p.poll() is None:
                p.terminate()
            try:
                p.wait(timeout=30)
            except subprocess.TimeoutExpired:
                p.kill()
                p.wait()


@pytest.fixture
def cluster(tmp_path):
    pytest.importorskip("distributed")
    c = LoopbackCluster(tmp_path / "cluster")
    yield c
    c.close()


def _fake_sim(path, version, log):
    """A binary of another version: answers --version, logs and fails at anything else."""
    path.write_text(textwrap.dedent(f"""\
        #!{sys.executable}
        import sys
        with open({str(log)!r}, "a") as f:
            f.write(" ".join(sys.argv[1:]) + "\\n")
        if sys.argv[1:] == ["--version"]:
            print({version!r})
            sys.exit(0)
        sys.exit(3)
    """))
    path.chmod(0o755)
    return path


def test_workers_without_a_shared_folder_run_the_campaign_and_a_worker_of_another_version_is_refused(
        tmp_path, sim, cluster):
    client_dir = tmp_path / "client"
    client_dir.mkdir()
    camp = tiny_campaign(client_dir, seeds=2, seconds=40)
    out = client_dir / "out"
    fake_log = tmp_path / "fake-calls.txt"
    fake = _fake_sim(tmp_path / "other-swarmhh-sim", "0.0.0-another-build", fake_log)

    # Only a worker of another version: refused, and nothing runs.
    cluster.add_worker("old", fake)
    p = cli("run", camp, "--out", out, "--simulator", sim, "--engine", "dask",
            "--scheduler", cluster.address, check=2)
    assert "no Dask worker can run this campaign's simulator" in p.stderr
    assert "0.0.0-another-build" in p.stderr
    assert not any(store.run_dir_of(out, r).exists() for r in ("empty__fixed-exploring/seed-0001",))

    w1, w2 = cluster.add_worker("w1", sim), cluster.add_worker("w2", sim)
    p = cli("run", camp, "--out", out, "--simulator", sim, "--engine", "dask",
            "--scheduler", cluster.address, check=0)
    assert "dask: 2 worker(s) with swarmhh-sim" in p.stderr and "1 refused" in p.stderr
    assert "refused worker" in p.stderr
    assert all(line == "--version" for line in fake_log.read_text().splitlines())  # never asked to run

    # Every run is done and bit-identical to the local engine's, its files
    # written by the client: each worker ran its own binary into its own folder.
    local = client_dir / "local"
    cli("run", camp, "--out", local, "--simulator", sim, "--jobs", "2", check=0)
    a, b = _files(local), _files(out)
    assert len(a) == 4 and a == b
    used = {}
    for rid in b:
        info = json.loads((out / "runs" / rid / "run.json").read_text())
        name = next(n for n, (_, addr, d) in cluster.workers.items() if addr == info["worker"]["address"])
        d = cluster.workers[name][2]
        assert info["command"][0] == str((d / "bin" / "swarmhh-sim").resolve())
        assert info["command"][-1].startswith(str(d / "space"))  # --out in the worker's own folder
        assert info["out_final"] == str(out / "runs" / rid)
        used[name] = used.get(name, 0) + 1
    assert set(used) == {"w1", "w2"}, used
    for name in ("w1", "w2"):  # the workers' folders keep no run outputs
        d = cluster.workers[name][2]
        assert not [f for f in d.rglob("*") if f.name in store.REQUIRED_OUTPUTS]
        assert out not in d.parents and d not in out.parents
    cli("status", out, check=0)

    # Resuming finds everything done and submits nothing.
    p = cli("run", camp, "--out", out, "--simulator", sim, "--engine", "dask",
            "--scheduler", cluster.address, check=0)
    assert "4 done, 0 to run" in p.stderr


def test_a_worker_killed_mid_run_leaves_nothing_half_written_and_the_run_finishes_elsewhere(
        tmp_path, sim, cluster):
    client_dir = tmp_path / "client"
    client_dir.mkdir()
    camp = tiny_campaign(client_dir, seeds=2, seconds=40)
    out = client_dir / "out"
    # w1's simulator (same version, another build: a wrapper) holds its first run at a gate.
    gate = Gate(tmp_path, 0, 1)
    events = Fifo(tmp_path / "events")
    wrapped = make_wrapper(tmp_path, sim, tmp_path / "calls.log")
    cluster.add_worker("w1", wrapped, dict(gate.env(), SWARMHH_CAMPAIGN_EVENTS=str(events.path)))
    cluster.add_worker("w2", sim)
    runner_p = subprocess.Popen(
        [sys.executable, str(CLI), "run", str(camp), "--out", str(out), "--simulator", str(sim),
         "--engine", "dask", "--scheduler", cluster.address],
        stdin=subprocess.DEVNULL, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    try:
        events.wait_for(lambda lines: any(ln.startswith("gated ") for ln in lines), "gated run on w1")
        w1 = cluster.workers["w1"][0]
        w1.kill()  # SIGKILL mid-run: its simulator dies with it (PR_SET_PDEATHSIG)
        w1.wait(timeout=30)
        _, err = runner_p.communicate(timeout=240)
    finally:
        if runner_p.poll() is None:
            runner_p.kill()
            runner_p.wait()
        gate.open()
        events.close()
    assert runner_p.returncode == 0, err
    calls = (tmp_path / "calls.log").read_text().splitlines()
    assert len(calls) == 1 and calls[0].startswith("start "), calls  # w1 began one run, never ended it
    done = _files(out)
    assert len(done) == 4
    for rid in done:
        info = json.loads((out / "runs" / rid / "run.json").read_text())
        assert info["worker"]["address"] == cluster.workers["w2"][1]  # w1 finished nothing
    leftovers = [p for p in (out / "runs").rglob("*") if ".tmp-" in p.name or ".partial-" in p.name]
    assert leftovers == []
    assert cli("status", out, check=0)


def test_runs_left_without_an_accepted_worker_fail_instead_of_waiting_and_rerun_on_a_new_one(
        tmp_path, sim, cluster):
    client_dir = tmp_path / "client"
    client_dir.mkdir()
    camp = tiny_campaign(client_dir, seeds=2, scenarios='["empty"]')
    out = client_dir / "out"
    fake_log = tmp_path / "fake-calls.txt"
    cluster.add_worker("old", _fake_sim(tmp_path / "other-swarmhh-sim", "0.0.0-another-build", fake_log))
    gate, events = Gate(tmp_path, 0), Fifo(tmp_path / "events")  # w1 holds whatever it starts
    wrapped = make_wrapper(tmp_path, sim, tmp_path / "calls.log")
    cluster.add_worker("w1", wrapped, dict(gate.env(), SWARMHH_CAMPAIGN_EVENTS=str(events.path)))
    runner_p = subprocess.Popen(
        [sys.executable, str(CLI), "run", str(camp), "--out", str(out), "--simulator", str(sim),
         "--engine", "dask", "--scheduler", cluster.address],
        stdin=subprocess.DEVNULL, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    try:
        events.wait_for(lambda lines: any(ln.startswith("gated ") for ln in lines), "a gated run on w1")
        cluster.workers["w1"][0].kill()  # the only accepted worker; the refused one stays idle
        _, err = runner_p.communicate(timeout=120)
    finally:
        if runner_p.poll() is None:
            runner_p.kill()
            runner_p.wait()
        gate.open()
        events.close()
    assert runner_p.returncode == 1, err
    assert err.count("FAILED empty__fixed-exploring/seed-") == 2 * 2  # each run: its line and the summary's
    assert "none of the workers this run was given to is connected any more" in err
    assert all(line == "--version" for line in fake_log.read_text().splitlines())

    cluster.add_worker("w2", sim)
    p = cli("run", camp, "--out", out, "--simulator", sim, "--engine", "dask", "--scheduler", cluster.address,
            check=0)
    assert "0 done, 2 to run" in p.stderr and len(_files(out)) == 2
    assert all(line == "--version" for line in fake_log.read_text().splitlines())


def test_runs_too_large_to_inline_are_streamed_from_their_worker(tmp_path, sim, cluster):
    client_dir = tmp_path / "client"
    client_dir.mkdir()
    camp = tiny_campaign(client_dir, seeds=2, scenarios='["empty"]')
    out = client_dir / "out"
    cluster.add_worker("w1", sim)
    cli("run", camp, "--out", out, "--simulator", sim, "--engine", "dask", "--scheduler", cluster.address,
        env={"SWARMHH_DASK_INLINE_BYTES": "0"}, check=0)  # every run above the inline limit
    for rid in _files(out):
        info = json.loads((out / "runs" / rid / "run.json").read_text())
        assert info["worker"]["transfer"] == "stream"
    assert not list((cluster.workers["w1"][2] / "space").rglob("out.tmp-*"))  # each folder dropped
    cli("status", out, check=0)


def _children(pid):
    kids = []
    for t in Path(f"/proc/{pid}/task").iterdir():
        kids += [int(k) for k in (t / "children").read_text().split()]
    return kids


def test_an_interrupted_campaign_stops_its_simulators_on_the_workers(tmp_path, sim, cluster):
    client_dir = tmp_path / "client"
    client_dir.mkdir()
    camp = tiny_campaign(client_dir, seeds=2, scenarios='["empty"]')
    out = client_dir / "out"
    gate, events = Gate(tmp_path, 0), Fifo(tmp_path / "events")  # every run waits at the gate
    wrapped = make_wrapper(tmp_path, sim, tmp_path / "calls.log")
    cluster.add_worker("w1", wrapped, dict(gate.env(), SWARMHH_CAMPAIGN_EVENTS=str(events.path)))
    runner_p = subprocess.Popen(
        [sys.executable, str(CLI), "run", str(camp), "--out", str(out), "--simulator", str(sim),
         "--engine", "dask", "--scheduler", cluster.address],
        stdin=subprocess.DEVNULL, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True,
        start_new_session=True, preexec_fn=lambda: signal.signal(signal.SIGINT, signal.SIG_DFL))
    try:
        events.wait_for(lambda lines: any(ln.startswith("gated ") for ln in lines), "a gated run on w1")
        held = _children(cluster.workers["w1"][0].pid)  # the simulator (wrapper) waiting at the gate
        assert len(held) == 1
        os.killpg(runner_p.pid, signal.SIGINT)
        _, err = runner_p.communicate(timeout=120)
        assert runner_p.returncode == 130, err
        # Without the runner's stop the held run would wait at the gate until it opens.
        wait_gone(held, "the worker's simulator after the interrupt")
    finally:
        if runner_p.poll() is None:
            runner_p.kill()
            runner_p.wait()
        gate.open()
        events.close()
    assert not (out / "runs").exists() or not list((out / "runs").rglob("*.tmp-*"))

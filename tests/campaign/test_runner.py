"""The runner: atomic run folders, resume after SIGKILL and SIGINT, broken
folders rerun, failed runs retried once and reported.

No test sleeps or depends on timing. Where a runner must be caught mid-way,
a Gate holds every run from a chosen one on inside the wrapper simulator,
so exactly the runs before it can finish; the test waits (in select(), with
a bound that only catches a hang) on the runner's event pipe for those
runs' 'done' lines and for the held runs' 'gated' lines, and only then
signals. Processes are waited on with communicate() or a pidfd."""

import json
import os
import signal
import subprocess
import sys
from collections import Counter
from pathlib import Path

from conftest import (CLI, Fifo, Gate, cli, make_wrapper, manifest_events, planned_ids, read_log,
                      tiny_campaign, wait_gone)
from swarmhh_campaign import store
from swarmhh_campaign.runner import EVENTS_ENV


def _done_ids(out):
    return [e["run"] for e in manifest_events(out) if e["event"] == "done"]


def _session_members(sid):
    """Live processes of session sid (from /proc/<pid>/stat; zombies don't count)."""
    members = []
    for d in Path("/proc").iterdir():
        if d.name.isdigit():
            try:
                stat = (d / "stat").read_text()
            except OSError:
                continue
            fields = stat[stat.rindex(")") + 2:].split()  # state ppid pgrp session ...
            if fields[0] != "Z" and int(fields[3]) == sid:
                members.append(int(d.name))
    return members


def _start_runner(camp, out, simulator, session, jobs=2, gate=None, events=None):
    env = dict(os.environ, WRAP_SESSION=session)
    env.pop(EVENTS_ENV, None)
    if gate:
        env.update(gate.env())
    if events:
        env[EVENTS_ENV] = str(events.path)
    return subprocess.Popen([sys.executable, str(CLI), "run", str(camp), "--out", str(out),
                             "--jobs", str(jobs), "--simulator", str(simulator)],
                            stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, env=env,
                            stdin=subprocess.DEVNULL, start_new_session=True,
                            # SIGINT may be ignored by whoever started the tests (a background job)
                            preexec_fn=lambda: signal.signal(signal.SIGINT, signal.SIG_DFL))


def test_run_json_records_command_seed_version_and_checksums(tmp_path, sim):
    camp = tiny_campaign(tmp_path, seeds=2, scenarios='["empty"]', extra="[record]\nsnapshots = [20]")
    out = tmp_path / "out"
    cli("run", camp, "--out", out, "--simulator", sim, check=0)
    rid = "empty__fixed-exploring/seed-0002"
    d = out / "runs" / rid
    info = json.loads((d / "run.json").read_text())
    assert info["seed"] == 2 and info["run"] == rid
    assert info["command"][0] == str(sim.resolve())
    assert info["command"][info["command"].index("--seed") + 1] == "2"
    assert info["command"][-2:] == ["--out", str(d) + f".tmp-{info['command'][-1].rsplit('-', 1)[1]}"]
    assert info["simulator"]["version"] == subprocess.run([str(sim), "--version"], capture_output=True,
                                                          text=True).stdout.strip()
    assert info["condition"]["factors"] == {"scenario": "empty", "controller": "fixed:exploring"}
    names = {p.name for p in d.iterdir()} - {"run.json"}
    assert names == set(info["files"]) >= {"metrics.csv", "team.csv", "metrics.json", "telemetry.lcmlog",
                                           "final.png", "snapshot_0000020s.png"}
    for name, meta in info["files"].items():
        assert store.sha256_file(d / name) == meta["sha256"]
    assert not list((out / "runs" / "empty__fixed-exploring").glob("*.tmp-*"))
    # Running again finds everything done and runs nothing.
    again = cli("run", camp, "--out", out, "--simulator", sim, check=0)
    assert "2 done, 0 to run" in again.stderr


def test_sigkill_mid_campaign_then_resume_runs_every_run_exactly_once(tmp_path, sim):
    log = tmp_path / "calls.log"
    wrapper = make_wrapper(tmp_path, sim, log)
    camp = tiny_campaign(tmp_path, seeds=6)  # 2 scenarios x 6 seeds = 12 runs
    out = tmp_path / "out"
    gate, events = Gate(tmp_path, first=3), Fifo(tmp_path / "events")  # runs 4.. wait at the gate
    p = _start_runner(camp, out, wrapper, "1", gate=gate, events=events)
    # Three runs finished and recorded, both job slots held at the gate: the
    # runner can do nothing more, so what it has done is fixed.
    events.wait_for(lambda _: events.count("done") == 3 and events.count("gated") == 2,
                    what="3 finished runs and 2 held ones")
    members = _session_members(p.pid)
    assert len(members) == 3  # the runner and the two held simulators
    os.kill(p.pid, signal.SIGKILL)  # the runner only, as after a crash or the OOM killer
    p.communicate(timeout=60)
    done1 = set(_done_ids(out))
    all_ids = set(planned_ids(out))
    assert len(done1) == 3 and done1 == {ln.split()[1] for ln in events.lines if ln.startswith("done ")}
    # Its simulators die with it (no orphan keeps writing).
    wait_gone(members, what="the killed runner's simulators")
    assert not _session_members(p.pid)
    events.close()
    gate.close()

    p2 = _start_runner(camp, out, wrapper, "2")
    o, e = p2.communicate(timeout=120)
    assert p2.returncode == 0, e
    second = [rid for kind, s, _, rid in read_log(log) if kind == "start" and s == "2"]
    # Exactly the runs not finished before the kill, each once; no finished run redone.
    assert sorted(second) == sorted(all_ids - done1)
    assert Counter(_done_ids(out)) == Counter({rid: 1 for rid in all_ids})
    st = cli("status", out, check=0)
    assert "12 of 12 runs done" in st.stdout and "0 half-written" in st.stdout


def test_sigint_stops_cleanly_and_the_next_run_completes(tmp_path, sim):
    log = tmp_path / "calls.log"
    wrapper = make_wrapper(tmp_path, sim, log)
    camp = tiny_campaign(tmp_path, seeds=5)
    out = tmp_path / "out"
    gate, events = Gate(tmp_path, first=2), Fifo(tmp_path / "events")  # runs 3.. wait at the gate
    p = _start_runner(camp, out, wrapper, "1", gate=gate, events=events)
    events.wait_for(lambda _: events.count("done") == 2 and events.count("gated") == 2,
                    what="2 finished runs and 2 held ones")
    os.killpg(p.pid, signal.SIGINT)  # Ctrl-C: the whole foreground group
    o, e = p.communicate(timeout=60)
    assert p.returncode == 130, e
    assert "run the same command again to resume" in e
    assert "(8 left)" in e  # 10 planned, the 2 that finished kept, the 2 held stopped
    assert not list((out / "runs").glob("*/*.tmp-*"))
    done1 = set(_done_ids(out))
    assert len(done1) == 2
    events.close()
    gate.close()
    p2 = _start_runner(camp, out, wrapper, "2")
    p2.communicate(timeout=120)
    assert p2.returncode == 0
    second = [rid for kind, s, _, rid in read_log(log) if kind == "start" and s == "2"]
    assert not done1 & set(second)
    assert Counter(_done_ids(out)) == Counter({rid: 1 for rid in planned_ids(out)})


def test_broken_run_folders_are_detected_and_rerun(tmp_path, sim):
    log = tmp_path / "calls.log"
    wrapper = make_wrapper(tmp_path, sim, log)
    camp = tiny_campaign(tmp_path, seeds=6, scenarios='["empty"]')
    out = tmp_path / "out"
    cli("run", camp, "--out", out, "--simulator", wrapper, "--jobs", "2", check=0)
    runs = out / "runs" / "empty__fixed-exploring"
    ids = [f"empty__fixed-exploring/seed-{s:04d}" for s in range(1, 7)]

    # seed 1: a flipped byte in an output (checksum mismatch)
    f = runs / "seed-0001" / "team.csv"
    b = bytearray(f.read_bytes())
    b[-2] = ord("7") if b[-2] != ord("7") else ord("8")
    f.write_bytes(bytes(b))
    # seed 2: an output file missing
    (runs / "seed-0002" / "metrics.json").unlink()
    # seed 3: crashed mid-run: half-written .tmp folder, no run folder, still in the manifest
    half = runs / "seed-0003.tmp-99999"
    (runs / "seed-0003").rename(half)
    (half / "final.png").unlink()
    # seed 4: folder present but its manifest line gone
    lines = (out / "manifest.jsonl").read_text().splitlines(keepends=True)
    lines = [ln for ln in lines if '"empty__fixed-exploring/seed-0004"' not in ln]
    # seed 5: the manifest's last line cut short by a crash while writing it
    lines = [ln for ln in lines if '"empty__fixed-exploring/seed-0005"' not in ln]
    five = next(ln for ln in (out / "manifest.jsonl").read_text().splitlines(keepends=True)
                if '"empty__fixed-exploring/seed-0005"' in ln)
    (out / "manifest.jsonl").write_text("".join(lines) + five[: len(five) // 2])
    # seed 6: run.json deleted
    (runs / "seed-0006" / "run.json").unlink()

    st = cli("status", out)
    assert st.returncode == 1
    assert "0 of 6 runs done" in st.stdout and "1 half-written" in st.stdout

    before = len(read_log(log))
    p = cli("run", camp, "--out", out, "--simulator", wrapper, "--jobs", "2", check=0)
    rerun = [rid for kind, _, _, rid in read_log(log)[before:] if kind == "start"]
    assert sorted(rerun) == ids
    for needle in ("seed-0001: checksum mismatch: team.csv", "seed-0002: file missing: metrics.json",
                   "seed-0003: in the manifest, but its folder is missing",
                   "half-written run folder runs/empty__fixed-exploring/seed-0003.tmp-99999",
                   "seed-0004: folder present, but not in the manifest",
                   "seed-0005: folder present, but not in the manifest",
                   "seed-0006: run.json missing", "line "):
        assert needle in p.stderr, f"{needle!r} not in:\n{p.stderr}"
    assert not half.exists()
    st = cli("status", out, check=0)
    assert "6 of 6 runs done" in st.stdout and "0 broken" in st.stdout


def test_a_failing_run_is_retried_once_recorded_and_reported(tmp_path, sim):
    log = tmp_path / "calls.log"
    wrapper = make_wrapper(tmp_path, sim, log, fail_seed=2)
    camp = tiny_campaign(tmp_path, seeds=3, scenarios='["empty"]')
    out = tmp_path / "out"
    p = cli("run", camp, "--out", out, "--simulator", wrapper, "--jobs", "2", check=1)
    starts = Counter(rid for kind, _, _, rid in read_log(log) if kind == "start")
    bad = "empty__fixed-exploring/seed-0002"
    assert starts == {"empty__fixed-exploring/seed-0001": 1, bad: 2, "empty__fixed-exploring/seed-0003": 1}
    fails = [e for e in manifest_events(out) if e["event"] == "failed"]
    assert [(e["run"], e["attempt"], e["final"]) for e in fails] == [(bad, 1, False), (bad, 2, True)]
    assert all("deliberate failure on seed 2" in e["stderr"] for e in fails)
    assert f"FAILED {bad}" in p.stderr and "deliberate failure on seed 2" in p.stderr
    assert "2 of 3 runs done" in p.stderr
    st = cli("status", out, check=1)
    assert f"FAILED {bad}: swarmhh-sim: exit status 1" in st.stdout
    cli("report", out, check=0)
    md = (out / "report" / "report.md").read_text()
    assert "campaign is incomplete: 1 of 3 runs are not done (1 failed" in md
    assert f"{bad}: FAILED (not done)" in md and "deliberate failure on seed 2" in md


def test_a_run_that_fails_once_succeeds_on_retry_and_is_reported(tmp_path, sim):
    log = tmp_path / "calls.log"
    wrapper = make_wrapper(tmp_path, sim, log, fail_seed=1, fail_first_only=True)
    camp = tiny_campaign(tmp_path, seeds=2, scenarios='["empty"]')
    out = tmp_path / "out"
    p = cli("run", camp, "--out", out, "--simulator", wrapper, check=0)
    assert "1 needed a retry" in p.stderr
    evs = [(e["event"], e["attempt"]) for e in manifest_events(out)
           if e["run"] == "empty__fixed-exploring/seed-0001"]
    assert evs == [("failed", 1), ("done", 2)]
    cli("report", out, check=0)
    md = (out / "report" / "report.md").read_text()
    assert "empty__fixed-exploring/seed-0001: done after retry" in md


def test_a_second_runner_on_the_same_folder_is_refused(tmp_path, sim):
    wrapper = make_wrapper(tmp_path, sim, tmp_path / "calls.log")
    camp = tiny_campaign(tmp_path, seeds=4, scenarios='["empty"]')
    out = tmp_path / "out"
    gate, events = Gate(tmp_path, first=0, last=1), Fifo(tmp_path / "events")  # only the first run waits
    p = _start_runner(camp, out, wrapper, "1", jobs=1, gate=gate, events=events)
    # A run in progress: the first runner holds the folder's lock.
    events.wait_for(lambda _: events.count("gated") == 1, what="the first runner's first run")
    second = cli("run", camp, "--out", out, "--simulator", wrapper, check=2)
    assert "another runner is working on this campaign" in second.stderr
    gate.open()
    o, e = p.communicate(timeout=120)
    assert p.returncode == 0, e
    assert Counter(_done_ids(out)) == Counter({rid: 1 for rid in planned_ids(out)})
    events.close()


def test_a_run_without_the_completion_marker_is_not_done(tmp_path, sim):
    # A simulator that exits 0 but leaves no complete.json (or one that does
    # not list what the folder holds) has not finished a run: it is failed,
    # retried, and never recorded as done.
    log = tmp_path / "calls.log"
    no_marker = make_wrapper(tmp_path, sim, log, postprocess="(out / 'complete.json').unlink()")
    camp = tiny_campaign(tmp_path, seeds=1, scenarios='["empty"]')
    out = tmp_path / "out"
    p = cli("run", camp, "--out", out, "--simulator", no_marker, "--jobs", "1", check=1)
    assert "output missing: complete.json" in p.stderr, p.stderr
    assert _done_ids(out) == []
    mixed = make_wrapper(tmp_path, sim, log, postprocess="(out / 'metrics.csv').write_text('another run')")
    out2 = tmp_path / "out2"
    p = cli("run", camp, "--out", out2, "--simulator", mixed, "--jobs", "1", check=1)
    assert "the outputs differ from what complete.json lists" in p.stderr, p.stderr
    assert _done_ids(out2) == []


def test_a_done_run_that_loses_its_marker_is_rerun_and_older_runs_stay_done(tmp_path, sim):
    camp = tiny_campaign(tmp_path, seeds=2, scenarios='["empty"]')
    out = tmp_path / "out"
    cli("run", camp, "--out", out, "--simulator", sim, "--jobs", "2", check=0)
    runs = out / "runs" / "empty__fixed-exploring"
    assert (runs / "seed-0001" / "complete.json").is_file()
    (runs / "seed-0001" / "complete.json").unlink()
    # seed 2 as a campaign recorded before markers: none in its folder,
    # run.json or manifest entry; its checksums still hold.
    (runs / "seed-0002" / "complete.json").unlink()
    rj = runs / "seed-0002" / "run.json"
    info = json.loads(rj.read_text())
    del info["files"]["complete.json"]
    rj.write_text(json.dumps(info))
    lines = []
    for ln in (out / "manifest.jsonl").read_text().splitlines():
        ev = json.loads(ln)
        if ev["run"].endswith("seed-0002") and ev["event"] == "done":
            del ev["files"]["complete.json"]
        lines.append(json.dumps(ev))
    (out / "manifest.jsonl").write_text("\n".join(lines) + "\n")
    # A simulator killed outright leaves its hidden temporary folder.
    (runs / ".seed-0003.tmp-1.partial-2").mkdir()

    st = cli("status", out)
    assert "1 of 2 runs done" in st.stdout and "1 broken" in st.stdout, st.stdout
    assert "broken empty__fixed-exploring/seed-0001: file missing: complete.json" in st.stdout
    assert "1 half-written" in st.stdout
    assert "1 done run(s) were recorded before the simulator wrote complete.json" in st.stdout
    p = cli("run", camp, "--out", out, "--simulator", sim, "--jobs", "2", check=0)
    assert "rerun empty__fixed-exploring/seed-0001" in p.stderr
    assert "rerun empty__fixed-exploring/seed-0002" not in p.stderr
    assert not (runs / ".seed-0003.tmp-1.partial-2").exists()
    assert (runs / "seed-0001" / "complete.json").is_file()


def test_status_verbose_lists_every_run_with_its_state(tmp_path, sim):
    camp = tiny_campaign(tmp_path, seeds=2, scenarios='["empty"]')
    out = tmp_path / "out"
    cli("run", camp, "--out", out, "--simulator", sim, "--jobs", "2", check=0)
    (out / "runs" / "empty__fixed-exploring" / "seed-0002" / "team.csv").unlink()
    short = cli("status", out).stdout
    verbose = cli("status", out, "-v").stdout
    assert verbose != short and verbose.startswith(short)
    assert "    done     empty__fixed-exploring/seed-0001  attempt 1, " in verbose
    assert "    broken   empty__fixed-exploring/seed-0002: file missing: team.csv" in verbose

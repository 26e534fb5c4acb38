"""remote.py without a cluster: a worker finds its simulator by --version
(refusing other versions), sends a run's files compressed and checksummed
or streams a large run in chunks, and the client writes them only when
every byte matches; a worker reads and removes only its own run folders."""

import json
import os
import shutil
import stat
import sys
import textwrap
import time
from pathlib import Path

import pytest

from conftest import tiny_campaign
from swarmhh_campaign import remote, runner, spec, store


def _fake_sim(path, version, log=None):
    """An executable that answers --version with `version` and fails at
    anything else (logging its arguments to `log`)."""
    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_text(textwrap.dedent(f"""\
        #!{sys.executable}
        import sys
        if {str(log) if log else None!r}:
            with open({str(log)!r}, "a") as f:
                f.write(" ".join(sys.argv[1:]) + "\\n")
        if sys.argv[1:] == ["--version"]:
            print({version!r})
            sys.exit(0)
        sys.exit(3)
    """))
    path.chmod(path.stat().st_mode | stat.S_IXUSR)
    return path


def _task(tmp_path, sim, seed=1):
    camp = spec.load(tiny_campaign(tmp_path, seeds=seed, seconds=40, scenarios='["empty"]'),
                     simulator=sim, dry_check=False)
    return camp, runner.make_task(camp, tmp_path / "out", camp.runs[-1], 1)


def test_a_worker_takes_the_binary_of_the_clients_version_and_refuses_others(tmp_path, sim, monkeypatch):
    _, task = _task(tmp_path, sim)
    want = task["simulator"]
    other = _fake_sim(tmp_path / "a" / "swarmhh-sim", "swarmhh-sim 0.0.0-other")
    mine = tmp_path / "b" / "swarmhh-sim"
    mine.parent.mkdir()
    shutil.copy2(sim, mine)
    monkeypatch.setenv(remote.SIM_PATH_ENV, os.pathsep.join([str(other.parent), str(mine.parent)]))
    got = remote.locate(want["version"], want["sha256"], "/nonexistent/swarmhh-sim")
    assert got["ok"] and got["path"] == str(mine.resolve()) and got["sha256"] == want["sha256"]

    # Only another version where the worker is told to look: refused, even
    # though the client's own path would have the right binary.
    monkeypatch.setenv(remote.SIM_PATH_ENV, str(other.parent))
    got = remote.locate(want["version"], want["sha256"], want["path"])
    assert not got["ok"]
    assert repr(want["version"]) in got["reason"] and "0.0.0-other" in got["reason"]


def test_a_remote_run_arrives_whole_or_not_at_all(tmp_path, sim, monkeypatch):
    monkeypatch.delenv(remote.SIM_PATH_ENV, raising=False)
    camp, task = _task(tmp_path, sim)
    res = remote.run_remote(task, remote.new_token())
    assert res["ok"], res.get("reason")
    assert res["payload"]["metrics.json"][0] == "zlib" and res["payload"]["final.png"][0] == "raw"
    assert res["payload_bytes"] < sum(m["bytes"] for m in res["files"].values())
    assert not os.path.exists(res["scratch"])  # the worker's scratch folder is gone
    run_dir = store.run_dir_of(tmp_path / "out", task["run"])

    # One byte changed on the way: a failed attempt, and nothing in the campaign folder.
    # (a raw file: caught by its sha256; a compressed one: by zlib's check or the sha256)
    for name, why in (("final.png", "size or sha256 differs"), ("metrics.json", "damaged")):
        bad = json.loads(json.dumps({k: v for k, v in res.items() if k != "payload"}))
        codec, data = res["payload"][name]
        bad["payload"] = dict(res["payload"], **{name: (codec, data[:-1] + bytes([data[-1] ^ 1]))})
        got = remote.commit_remote(task, bad)
        assert not got["ok"] and f"{name} arrived from the worker damaged" in got["reason"]
        assert why in got["reason"]
        assert not run_dir.exists() and list(run_dir.parent.iterdir()) == []

    got = remote.commit_remote(task, res)
    assert got["ok"] and "payload" not in got
    entry = {"config_hash": task["config_hash"], "files": got["files"]}
    assert store.verify_run(run_dir, entry, task["argv"]) is None
    info = json.loads((run_dir / store.RUN_JSON).read_text())
    assert info["out_final"] == str(run_dir) and info["worker"]["transfer_bytes"] == res["payload_bytes"]
    assert info["command"][-1] == res["scratch"]  # where the worker's simulator wrote
    assert [p.name for p in run_dir.parent.iterdir()] == [run_dir.name]  # no .tmp left


def test_a_large_run_is_streamed_in_chunks_and_its_worker_folder_removed_after(tmp_path, sim, monkeypatch):
    monkeypatch.delenv(remote.SIM_PATH_ENV, raising=False)
    monkeypatch.setattr(remote, "STREAM_CHUNK_BYTES", 4096)  # several chunks per file
    monkeypatch.setattr(remote, "_scratch_root", lambda: tmp_path / "worker" / remote.SCRATCH_DIR)
    stale = tmp_path / "worker" / remote.SCRATCH_DIR / "a-run-no-client-fetched"
    stale.mkdir(parents=True)
    (stale / remote.AWAITING).touch()
    old = time.time() - remote.STALE_STREAM_S - 60
    os.utime(stale / remote.AWAITING, (old, old))
    camp, task = _task(tmp_path, sim)
    task = dict(task, inline_max_bytes=0)
    res = remote.run_remote(task, remote.new_token())
    assert res["ok"] and "payload" not in res and os.path.isdir(res["stream"])
    assert not stale.exists()  # an abandoned streamed run's folder is swept by the next run
    run_dir = store.run_dir_of(tmp_path / "out", task["run"])
    calls = []

    def fetch(folder, name, offset, length):
        calls.append((name, offset))
        return remote.read_chunk(folder, name, offset, length)

    # The worker lost half-way: a failed attempt, nothing written.
    def dies(folder, name, offset, length):
        if len(calls) > 3:
            raise OSError("worker gone")
        return fetch(folder, name, offset, length)

    got = remote.commit_remote(task, dict(res), dies)
    assert not got["ok"] and "fetching" in got["reason"] and "worker gone" in got["reason"]
    assert not run_dir.exists() and list(run_dir.parent.iterdir()) == []

    calls.clear()
    got = remote.commit_remote(task, dict(res), fetch)
    assert got["ok"], got.get("reason")
    big = max(res["files"], key=lambda n: res["files"][n]["bytes"])
    assert [o for n, o in calls if n == big] == list(range(0, res["files"][big]["bytes"], 4096))
    assert store.verify_run(run_dir, {"config_hash": task["config_hash"], "files": got["files"]},
                            task["argv"]) is None
    assert json.loads((run_dir / store.RUN_JSON).read_text())["worker"]["transfer"] == "stream"
    for elsewhere in (run_dir, Path(res["stream"]).parent):  # only the worker's own run folders
        with pytest.raises(ValueError):
            remote.read_chunk(str(elsewhere), "team.csv", 0, 10)
        with pytest.raises(ValueError):
            remote.drop_scratch(str(elsewhere))
    remote.drop_scratch(res["stream"])
    assert list((tmp_path / "worker" / remote.SCRATCH_DIR).iterdir()) == []

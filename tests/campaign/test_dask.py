"""The Dask distributed engine (a LocalCluster on 127.0.0.1) gives the same
runs and tables as the default local engine; the default needs no Dask."""

import json
import subprocess
import sys

import pytest

from conftest import ROOT, cli, manifest_events, tiny_campaign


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

"""results.py reads the rows as the simulator flags them: a partial last
interval is left out of the per-interval series (its falls and end-of-run
columns still count), and a failed robot is not counted in heuristic usage."""

import csv

from conftest import cli, tiny_campaign
from swarmhh_campaign import results


def test_a_partial_interval_and_a_failed_robot_are_read_as_flagged(tmp_path, sim):
    # 100 s with T = 40 s: intervals 0 and 1 whole, 2 partial (80..100 s);
    # robot 2 of 2 fails at 50 s, inside interval 1.
    camp = tiny_campaign(tmp_path, seeds=1, seconds=100, scenarios='["empty"]', extra='fail = "2@50"')
    out = tmp_path / "out"
    cli("run", camp, "--out", out, "--simulator", sim, "--jobs", "1", check=0)
    run_dir = out / "runs" / "empty__fixed-exploring" / "seed-0001"
    with open(run_dir / "metrics.csv", newline="") as f:
        rows = list(csv.DictReader(f))
    assert [r["partial"] for r in rows] == ["0", "0", "0", "0", "1", "1"]
    assert [(r["robot"], r["failed"], r["heuristic"]) for r in rows[2:4]] == [
        ("1", "0", "exploring"), ("2", "1", "none")]

    data = results.load(out)
    rd = data.runs["empty__fixed-exploring"][0]
    assert rd.n_intervals == 2 and list(rd.end_s) == [40.0, 80.0]
    assert rd.usage[0] == {"exploring": 2}
    assert rd.usage[1] == {"exploring": 1}  # the failed robot runs nothing, and no "none" share

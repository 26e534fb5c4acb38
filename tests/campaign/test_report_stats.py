"""The tested table of the report on a small synthetic campaign: raw
Mann-Whitney p from scipy directly, Holm-adjusted p and Cliff's delta
worked out by hand, marks from the adjusted p, falls per run, and a pooled
Overall row that is descriptive only (no mark, no test)."""

import csv
import math
from pathlib import Path

import numpy as np
import pytest
from scipy import stats as sps

import conftest  # noqa: F401  (puts tools/campaign on sys.path)
from swarmhh_campaign import report, results, stats
from swarmhh_campaign.document import Document


def _run(cid, seed, cum, falls=0):
    cum = np.asarray(cum, dtype=float)
    return results.RunData(run_id=f"{cid}/{seed}", condition=cid, seed=seed, path=Path("."),
                           end_s=40.0 * np.arange(1, len(cum) + 1), units=np.diff(cum, prepend=0.0),
                           cum_units=cum, falls=falls, usage=[], consensus=None, snapshots=[],
                           final_png=None)


# Two environments x (reference B, condition A); two iterations each; the
# cumulative units at iteration 1 and 2 of every seed.
DATA = {
    ("e1", "A"): [[3, 7], [4, 8], [5, 9], [6, 10]],
    ("e1", "B"): [[1, 2], [2, 3], [3, 4], [2.5, 5]],
    ("e2", "A"): [[1, 5], [2, 3], [3, 7], [4, 2]],
    ("e2", "B"): [[2, 4], [1.5, 6], [3.5, 1], [5, 8]],
}
FALLS = {("e1", "A"): [0, 1, 0, 1], ("e1", "B"): [0, 0, 0, 0], ("e2", "A"): [2, 0, 0, 0],
         ("e2", "B"): [0, 0, 0, 0]}


def _design():
    conds, runs = [], {}
    for (env, ctl), rows in DATA.items():
        cid = f"{env}__{ctl}"
        conds.append({"id": cid, "label": f"{env} {ctl}", "factors": {"scenario": env, "controller": ctl},
                      "variant": ctl})
        runs[cid] = [_run(cid, k + 1, r, FALLS[(env, ctl)][k]) for k, r in enumerate(rows)]
    data = results.CampaignData(out_dir=Path("."), campaign={}, plan={}, conditions=conds, runs=runs,
                                scan=None)
    return report._Design(data)


def _cliff_by_hand(x, y):
    gt = sum(1 for a in x for b in y if a > b)
    lt = sum(1 for a in x for b in y if a < b)
    return (gt - lt) / (len(x) * len(y))


def _table(tmp_path):
    doc = Document("t")
    report._one_iteration_table(doc, _design(), tmp_path, [1, 2], {"controller": "B"}, "iterations.csv",
                                "caption (m = {m})")
    with open(tmp_path / "tables" / "iterations.csv") as f:
        return doc.markdown(), list(csv.DictReader(f))


def test_holm_adjusts_p_over_every_cell_of_the_table_and_delta_is_cliffs(tmp_path):
    md, rows = _table(tmp_path)
    tested = [r for r in rows if r["p_two_sided"]]
    # Four tests (2 environments x 2 iterations for A; B is the reference).
    assert len(tested) == 4
    raw = {}
    for r in tested:
        env, t = r["environment"], int(r["iteration"])
        x = [row[t - 1] for row in DATA[(env, "A")]]
        y = [row[t - 1] for row in DATA[(env, "B")]]
        p = sps.mannwhitneyu(x, y, alternative="two-sided",
                             method=r["test_method"]).pvalue
        raw[(env, t)] = p
        assert float(r["p_two_sided"]) == pytest.approx(p)
        assert float(r["cliffs_delta"]) == pytest.approx(_cliff_by_hand(x, y))
    # e1 at iteration 2 separates completely: delta = +1.
    assert float(next(r for r in tested if r["environment"] == "e1" and r["iteration"] == "2")
                 ["cliffs_delta"]) == 1.0
    # Holm by hand: sort the four raw p, multiply by 4, 3, 2, 1, keep monotone, cap at 1.
    order = sorted(raw, key=raw.get)
    want, running = {}, 0.0
    for i, k in enumerate(order):
        running = max(running, min(1.0, (4 - i) * raw[k]))
        want[k] = running
    for r in tested:
        assert float(r["p_holm"]) == pytest.approx(want[(r["environment"], int(r["iteration"]))])
    # The smallest raw p (e1, iteration 2: 2/70, exact) is multiplied by 4.
    assert raw[("e1", 2)] == pytest.approx(2 / 70)
    assert want[("e1", 2)] == pytest.approx(8 / 70)
    assert "(m = 4)" in md


def test_marks_follow_the_adjusted_p_not_the_raw_one(tmp_path):
    md, rows = _table(tmp_path)
    # e1 iteration 2: raw p = 0.029 < 0.05 but Holm-adjusted 0.114: ⊖, not ‡.
    r = next(r for r in rows if r["environment"] == "e1" and r["iteration"] == "2" and r["p_two_sided"])
    assert float(r["p_two_sided"]) < stats.ALPHA < float(r["p_holm"])
    line = next(ln for ln in md.splitlines() if ln.startswith("| e1 | A |"))
    assert "‡" not in line and line.count("⊖") == 2
    # The p table shows raw p, adjusted p and delta side by side (iteration 1:
    # one tie, 15 of 16 pairs greater, delta = 15/16; normal approximation).
    assert "| e1 | A | 0.042 / 0.126 / +0.94 | 0.029 / 0.114 / +1.00 |" in md


def test_the_overall_row_is_descriptive_and_carries_no_mark(tmp_path):
    md, rows = _table(tmp_path)
    overall = [ln for ln in md.splitlines() if ln.startswith("| Overall")]
    assert len(overall) == 2  # one per strategy
    for ln in overall:
        assert "‡" not in ln and "⊖" not in ln
    assert all(not r["p_two_sided"] and not r["p_holm"] and not r["cliffs_delta"]
               for r in rows if r["environment"].startswith("Overall"))
    # ... and its numbers are the pooled runs' (8 runs of A at iteration 2).
    a2 = [row[1] for env in ("e1", "e2") for row in DATA[(env, "A")]]
    o = next(r for r in rows if r["environment"].startswith("Overall") and r["strategy"] == "A"
             and r["iteration"] == "2")
    assert int(o["n"]) == 8 and float(o["mean_units"]) == pytest.approx(np.mean(a2))


def test_falls_per_run_are_in_the_table(tmp_path):
    md, rows = _table(tmp_path)
    e1a = next(ln for ln in md.splitlines() if ln.startswith("| e1 | A |"))
    assert e1a.rstrip().endswith(f"| 0.50 ± {np.std([0, 1, 0, 1], ddof=1):.2f} |")
    assert "falls / run" in md
    assert float(next(r for r in rows if r["environment"] == "e2" and r["strategy"] == "A")
                 ["falls_per_run"]) == 0.5


def test_holm_by_hand():
    assert stats.holm([0.01, 0.04, 0.03, 0.005]) == pytest.approx([0.03, 0.06, 0.06, 0.02])
    out = stats.holm([0.2, None, 0.9])
    assert out[0] == pytest.approx(0.4) and math.isnan(out[1]) and out[2] == pytest.approx(0.9)
    assert stats.holm([0.6, 0.7]) == pytest.approx([1.0, 1.0])  # capped at 1


def test_each_comparison_gets_its_own_tested_table(tmp_path, sim):
    from conftest import cli, write_campaign
    camp = write_campaign(tmp_path / "cmp.toml", """
        name = "cmp"
        seconds = 80
        seeds = 3
        scenarios = ["empty_small"]
        controllers = ["fixed:exploring", "fixed:circling", "none"]
        [flags]
        robots = 2
        image-px = 96
        [report]
        baseline = { controller = "none" }
        comparisons = [{ name = "against circling", baseline = { controller = "fixed:circling" } }]
        intervals = [1, 2]
    """)
    out = tmp_path / "out"
    cli("run", camp, "--out", out, "--simulator", sim, check=0)
    cli("report", out, check=0)
    md = (out / "report" / "report.md").read_text()
    assert "## Team cleaned units: against circling" in md
    assert md.count("Iteration 1: p / p_Holm / δ") == 2
    # Against 'none' two strategies are tested at two iterations: m = 4; against circling also 4.
    assert md.count("(Holm over 4 tests)") == 2
    with open(out / "report" / "tables" / "iterations_1.csv") as f:
        rows = list(csv.DictReader(f))
    assert {r["strategy"] for r in rows if r["p_two_sided"]} == {"fixed:exploring", "none"}
    assert all(-1.0 <= float(r["cliffs_delta"]) <= 1.0 for r in rows if r["cliffs_delta"])

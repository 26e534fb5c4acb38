"""The report's figures read right: every heuristic of a condition's set is
a heat-map row (one never chosen included, at 0 %), the rows are the same in
every panel, the colour scale is fitted to the data and stated; an
improvement pair that compares a condition with itself, or with another of
the same configuration, draws no panel; few seeds are said to give ⊖ low
power."""

import csv

from conftest import cli, make_wrapper, write_campaign

PNG_MAGIC = b"\x89PNG\r\n\x1a\n"

# The runs' robots alternate exploring (even intervals) and circling (odd):
# sweeping, in the first controller's set, is never chosen.
ALTERNATE = r'''
import csv, json
rows = list(csv.reader(open(out / "metrics.csv")))
h = rows[0].index("heuristic")
for r in rows[1:]:
    r[h] = "exploring" if int(r[0]) % 2 == 0 else "circling"
csv.writer(open(out / "metrics.csv", "w", newline="")).writerows(rows)
m = json.loads((out / "complete.json").read_text())
m["files"]["metrics.csv"] = (out / "metrics.csv").stat().st_size
(out / "complete.json").write_text(json.dumps(m))
'''


def _report(tmp_path, sim):
    camp = write_campaign(tmp_path / "figs.toml", """
        name = "figs"
        seconds = 160
        seeds = 2
        scenarios = ["empty"]
        controllers = [
          { name = "three", controller = "random:exploring,circling,sweeping" },
          { name = "two", controller = "random:exploring,circling" },
          { name = "two again", controller = "random:exploring,circling" },
        ]
        [flags]
        robots = 2
        image-px = 96
        [report]
        usage_bin = 2
        baseline = { controller = "two" }
        improvement = [
          { name = "two vs two", learner = { controller = "two" }, reference = { controller = "two" } },
          { name = "two again vs two", learner = { controller = "two again" }, reference = { controller = "two" } },
          { name = "three vs two", learner = { controller = "three" }, reference = { controller = "two" } },
        ]
    """)
    wrapper = make_wrapper(tmp_path, sim, tmp_path / "calls.log", postprocess=ALTERNATE)
    out = tmp_path / "out"
    cli("run", camp, "--out", out, "--simulator", wrapper, check=0)
    cli("report", out, check=0)
    return out / "report"


def _panel(rep, label):
    rows = list(csv.reader(open(rep / "tables" / f"usage_empty__{label}.csv", newline="")))
    return rows[0], {r[0]: r[1:] for r in rows[1:]}, [r[0] for r in rows[1:]]


def test_heat_maps_keep_every_heuristic_of_the_set_and_skip_self_comparisons(tmp_path, sim):
    rep = _report(tmp_path, sim)
    md = (rep / "report.md").read_text()

    # Heat maps: the same rows in every panel, Table 7.1's order; sweeping
    # is a row of zeros where it is in the set, grey (empty) where it is not.
    header, three, order3 = _panel(rep, "three")
    _, two, order2 = _panel(rep, "two")
    assert order3 == order2 == ["sweeping", "exploring", "circling"]
    assert header == ["heuristic", "from_1", "from_3"]
    assert three["sweeping"] == ["0.0000", "0.0000"]
    assert three["exploring"] == three["circling"] == ["50.0000", "50.0000"]
    assert two["sweeping"] == ["", ""]
    assert two["exploring"] == ["50.0000", "50.0000"]
    for label in ("three", "two", "two-again"):
        assert (rep / "figures" / f"usage_empty__{label}.png").read_bytes()[:8] == PNG_MAGIC
    # The colour scale is fitted to the largest share (50 %) and stated.
    assert "Colour scale: 0 to 50 % in every panel" in md
    assert "colour 0–50 %" in md
    # The usage table: 0.00 for a heuristic of the set never chosen, — outside it.
    assert "| Environment: strategy | H1 sweeping | H2 exploring | H4 circling | falls / run |" in md
    assert "| empty: three | 0.00 | 50.00 | 50.00 |" in md
    assert "| empty: two | — | 50.00 | 50.00 |" in md

    # Improvement: the two self-comparisons draw nothing and say so; the
    # real pair draws its one panel.
    assert not (rep / "figures" / "improvement_0.png").exists()
    assert not (rep / "figures" / "improvement_1.png").exists()
    assert (rep / "figures" / "improvement_2.png").read_bytes()[:8] == PNG_MAGIC
    assert md.count("Not drawn, being compared with itself") == 2
    assert "figures/improvement_2.png" in md
    assert "| empty | three | two |" in md

    # Two seeds per group: the smallest p is the normal approximation's
    # 0.245 (the exact test's is 1/3), so no ‡ is reachable, and the table
    # says so.
    assert "no test of this table can reach ‡" in md
    assert "smallest p the test can give is 0.245" in md


def test_the_heat_map_rows_are_the_union_of_the_drawn_sets_in_table_7_1_order():
    from swarmhh_campaign import report
    conds = [{"id": "a"}, {"id": "b"}]
    sets = {"a": ["exploring", "circling"], "b": ["bridging_v", "sweeping"]}
    assert report.usage_heat_map_rows(sets, conds) == ["sweeping", "exploring", "circling", "bridging_v"]
    assert report.usage_heat_map_rows(sets, []) == []


def test_the_smallest_reachable_p_is_what_the_test_gives_at_the_extreme():
    from scipy.stats import mannwhitneyu
    from swarmhh_campaign import stats
    for n1, n2 in ((2, 2), (3, 3), (4, 5), (10, 10)):
        lo, hi = list(range(n1)), list(range(100, 100 + n2))  # every value of one group below the other
        got = min(mannwhitneyu(lo, hi, alternative="two-sided", method=m).pvalue for m in ("exact", "asymptotic"))
        assert abs(stats.min_two_sided_p(n1, n2) - got) < 1e-12, (n1, n2)

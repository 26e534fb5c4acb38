"""End to end: the shipped smoke campaign gives its tables, figures and (on
request) index.html and snapshots; optional sections appear exactly when the
data carries them; the default report is Markdown, CSV and figures only."""

import csv
import html.parser
import re
from pathlib import Path

from conftest import ROOT, cli, make_wrapper, tiny_campaign
from test_docs import image_links

PNG_MAGIC = b"\x89PNG\r\n\x1a\n"


class _Links(html.parser.HTMLParser):
    def __init__(self):
        super().__init__()
        self.srcs, self.scripts = [], 0

    def handle_starttag(self, tag, attrs):
        a = dict(attrs)
        if tag == "img":
            self.srcs.append(a["src"])
        if tag == "script":
            self.scripts += 1


def test_smoke_campaign_end_to_end_produces_tables_figures_and_index(tmp_path, sim):
    out = tmp_path / "smoke"
    p = cli("run", ROOT / "campaigns" / "smoke.toml", "--out", out, "--simulator", sim, "--report",
            "--html", "--snapshots", check=0)
    assert "24 of 24 runs done" in p.stderr
    rep = out / "report"
    md = (rep / "report.md").read_text()
    # Table 4.3 form: every iteration column, marks against the 'none' baseline.
    assert "| Environment | Strategy | Iteration 1 | Iteration 2 | Iteration 3 |" in md
    # Per-environment tests only: the pooled Overall row is descriptive.
    row = next(ln for ln in md.splitlines()
               if ln.startswith("| Overall (descriptive) | fixed:exploring robots=3 |"))
    assert "‡" not in row and "⊖" not in row
    row = next(ln for ln in md.splitlines() if ln.startswith("| empty | fixed:exploring robots=3 |"))
    assert row.count("‡") + row.count("⊖") == 3
    assert re.search(r"\| empty \| none robots=2 \| 0\.00 ± 0\.00 \| 0\.00 ± 0\.00 \| 0\.00 ± 0\.00 \|", md)
    # The baseline-per-interval table and the usage table (Table 7.1 form).
    assert "| Strategy | empty | gaps |" in md
    # The idle controller runs no heuristic: "none" is no column, its row has no shares.
    assert "| Environment: strategy | H2 exploring | falls / run |" in md
    assert "| empty: fixed:exploring robots=2 | 100.00 | 0.00 ± 0.00 |" in md
    assert "| empty: none robots=2 | — | 0.00 ± 0.00 |" in md
    assert "The runs carry no consensus data" in md
    with open(rep / "tables" / "iterations.csv") as f:
        rows = list(csv.DictReader(f))
    assert len(rows) == 12 * 3  # (8 conditions + 4 overall) x 3 iterations
    assert {r["test_method"] for r in rows} <= {"exact", "asymptotic", "degenerate", ""}
    assert all(r["p_holm"] == "" for r in rows if r["environment"].startswith("Overall"))
    assert all(r["p_holm"] != "" and float(r["p_holm"]) >= float(r["p_two_sided"])
               for r in rows if r["p_two_sided"])
    for name in ("learning_curve.png", "cumulative.png", "final_boxplot.png", "improvement_0.png"):
        assert (rep / "figures" / name).read_bytes()[:8] == PNG_MAGIC
    # index.html shows every picture, each of which exists; no scripts.
    parser = _Links()
    parser.feed((rep / "index.html").read_text())
    assert parser.scripts == 0
    srcs = set(parser.srcs)
    pngs = {str(p.relative_to(rep)) for p in rep.rglob("*.png")}
    assert srcs == pngs
    assert len([s for s in srcs if s.startswith("snapshots/")]) == 8 * 2  # 40 s + final, one seed per condition
    for s in srcs:
        assert (rep / s).read_bytes()[:8] == PNG_MAGIC


def test_consensus_and_usage_heat_maps_appear_when_the_runs_carry_them(tmp_path, sim):
    # A wrapper makes the outputs look like a learner's: robots alternate two
    # heuristics by interval, and team.csv's decision columns get values:
    # interval 0 one forced decision (no consensus time), intervals 1-3 one
    # agreed each (0.25, 0.5, 0.75 s; applied by all at 0.35, 0.6, 0.85 s),
    # and a lead open at the end.
    post = r'''
import csv
rows = list(csv.reader(open(out / "metrics.csv")))
h = rows[0].index("heuristic")
for r in rows[1:]:
    r[h] = "exploring" if int(r[0]) % 2 == 0 else "circling"
csv.writer(open(out / "metrics.csv", "w", newline="")).writerows(rows)
team = list(csv.DictReader(open(out / "team.csv")))
fields = list(team[0].keys())
for i, r in enumerate(team):
    r.update(decisions="1", agreed="0" if i == 0 else "1", forced="1" if i == 0 else "0", alone="0",
             fallbacks="0", consensus_s="" if i == 0 else str(0.25 * i),
             apply_s="" if i == 0 else str(0.1 + 0.25 * i), censored="0", apply_censored="0")
team[-1]["censored"] = "1"
w = csv.DictWriter(open(out / "team.csv", "w", newline=""), fieldnames=fields)
w.writeheader()
w.writerows(team)
del w  # closes team.csv
# The outputs stand in for a learner's, so their completion marker must too.
import json
m = json.loads((out / "complete.json").read_text())
for n in ("metrics.csv", "team.csv"):
    m["files"][n] = (out / n).stat().st_size
(out / "complete.json").write_text(json.dumps(m))
'''
    wrapper = make_wrapper(tmp_path, sim, tmp_path / "calls.log", postprocess=post)
    camp = tiny_campaign(tmp_path, seeds=2, seconds=160, scenarios='["empty"]',
                         extra="[report]\nusage_bin = 2")
    out = tmp_path / "out"
    cli("run", camp, "--out", out, "--simulator", wrapper, check=0)
    cli("report", out, check=0)
    md = (out / "report" / "report.md").read_text()
    # 4 intervals: exploring in 0 and 2, circling in 1 and 3.
    assert "| Environment: strategy | H2 exploring | H4 circling |" in md
    assert "| empty: fixed:exploring | 50.00 | 50.00 |" in md
    assert (out / "report" / "figures" / "usage_empty__fixed-exploring.png").read_bytes()[:8] == PNG_MAGIC
    # 8 decisions over two seeds: 6 agreed, 2 forced; consensus over the
    # agreed ones only (0.5 s in both seeds, the forced one not in it);
    # apply 0.6 s; one censored lead per run.
    assert ("| empty | fixed:exploring | 8 | 75.0 % | 25.0 % | 0.0 % | 0.500 ± 0.000 | 0.600 ± 0.000 | 0 | 2 | 0 |"
            in md)
    assert "no consensus data" not in md
    table = (out / "report" / "tables" / "consensus.csv").read_text().splitlines()
    assert table[0].startswith("scenario,strategy,runs,decisions,agreed,forced,alone,fallbacks,censored")
    assert table[1].startswith("empty,fixed:exploring,2,8,6,2,0,0,2,0,")


def test_report_into_another_folder_is_self_contained(tmp_path, sim):
    camp = tiny_campaign(tmp_path, seeds=2, scenarios='["empty"]', extra="[record]\nsnapshots = [20]")
    out = tmp_path / "out"
    cli("run", camp, "--out", out, "--simulator", sim, check=0)
    dest = tmp_path / "docs" / "tiny"
    p = cli("report", out, "--into", dest, "--html", "--snapshots", check=0)
    assert Path(p.stdout.strip()) == dest / "index.html"
    html_text = (dest / "index.html").read_text()
    assert "../" not in html_text and str(out) not in html_text
    assert (dest / "snapshots" / "empty__fixed-exploring" / "snapshot_0000020s.png").exists()
    # Each run's replay (swarmhh-view), copied in and linked.
    for seed in (1, 2):
        assert f'href="replays/empty__fixed-exploring/seed-{seed:04d}.html"' in html_text
        page = (dest / "replays" / "empty__fixed-exploring" / f"seed-{seed:04d}.html").read_text()
        assert 'id="replay-data"' in page


def test_the_default_report_is_markdown_csv_and_the_figures_it_shows(tmp_path, sim):
    camp = tiny_campaign(tmp_path, seeds=2, scenarios='["empty"]', extra="[record]\nsnapshots = [20]")
    out = tmp_path / "out"
    cli("run", camp, "--out", out, "--simulator", sim, check=0)
    dest = tmp_path / "docs" / "tiny"
    # A full report first, then the default one into the same folder: nothing
    # of the full one may be left behind.
    cli("report", out, "--into", dest, "--html", "--snapshots", check=0)
    assert (dest / "index.html").exists() and (dest / "snapshots").is_dir()
    p = cli("report", out, "--into", dest, check=0)
    assert Path(p.stdout.strip()) == dest / "report.md"
    assert not (dest / "index.html").exists() and not (dest / "snapshots").exists()
    md = (dest / "report.md").read_text()
    assert "report DIR --snapshots" in md
    shown = {(dest / link).resolve() for link in image_links(md)}
    pngs = {q.resolve() for q in dest.rglob("*.png")}
    assert shown == pngs and len(pngs) >= 3  # every figure shown, every one shown exists
    for q in pngs:
        assert q.read_bytes()[:8] == PNG_MAGIC


def test_compact_png_keeps_every_pixel(tmp_path):
    import numpy as np
    from PIL import Image
    from swarmhh_campaign import report
    rng = np.random.default_rng(1)
    rgba = np.dstack([rng.integers(0, 256, (40, 60, 3), dtype=np.uint8), np.full((40, 60), 255, np.uint8)])
    rgba[:20, :30, :3] = 7  # a flat patch, so re-encoding has something to gain
    f = tmp_path / "a.png"
    Image.fromarray(rgba, "RGBA").save(f, compress_level=0)
    before = f.stat().st_size
    report.compact_png(f)
    with Image.open(f) as im:
        assert im.mode == "RGB" and f.stat().st_size < before
        assert np.array_equal(np.asarray(im.convert("RGBA")), rgba)
    # A picture with transparency keeps its alpha channel.
    rgba[0, 0, 3] = 0
    g = tmp_path / "b.png"
    Image.fromarray(rgba, "RGBA").save(g, compress_level=0)
    report.compact_png(g)
    with Image.open(g) as im:
        assert im.mode == "RGBA" and np.array_equal(np.asarray(im), rgba)

"""A campaign's report in the thesis's forms: Markdown, CSV tables and PNG
figures in one folder; on request (html=True) a static index.html of the
same content, and (snapshots=True) the cleaning-progress pictures copied in
from the runs.

Sections: area per interval (the single-heuristic baseline), team cleaned
units at chosen iterations with significance marks against a baseline
(Table 4.3; per environment, Holm-Bonferroni over each table's tests, Cliff's
delta beside p, the pooled Overall rows descriptive only), learning curves with 95 % CI bands (Fig. 4.18, 5.9), box plots
of final performance (Fig. 4.15), the learning-improvement curve e(t)
(Fig. 4.16, 4.19), heuristic usage tables and heat maps (Table 7.1,
Fig. 7.2-7.10), consensus times (Table 7.3, when the runs carry them),
cleaning-progress pictures (Fig. 4.13, with snapshots=True), and every
failure and retry.

Why the two are opt-in: the reports under docs/ are tracked, and there the
HTML page only repeats report.md while the pictures of one seed per
condition are most of the bytes (about 33 MB of the 43 MB docs/ held when
both were tracked). Both come back from the campaign folder on demand.
Figures are written as PNG re-encoded losslessly (RGB when the picture is
opaque, best deflate), about 12 % smaller than matplotlib's own RGBA files,
pixel for pixel the same."""

from __future__ import annotations

import csv
import io
import math
import shutil
import subprocess
import time
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
from matplotlib.ticker import MaxNLocator  # noqa: E402
import numpy as np  # noqa: E402

from . import results, stats, store  # noqa: E402
from .document import Document  # noqa: E402
from .simulator import REPO_ROOT  # noqa: E402
from .spec import fmt_value  # noqa: E402

# Table 7.1's numbering (H0..H8) of the 9-heuristic repository.
HEURISTIC_ORDER = ("bridging_h", "sweeping", "exploring", "flocking", "circling",
                   "raster_h", "raster_v", "neighbourhood", "bridging_v")
# Heat maps aim at about this many time bins when report.usage_bin is 0.
USAGE_BINS = 10
# Fewer seeds per group than this and the tables say that ⊖ comes with low
# power (with n = 10 per group, Mann-Whitney detects a shift of 1.3 sd about
# three times in four at the 5 % level: a t test 0.78; with fewer, less).
FEW_SEEDS = 10
FIG_DPI = 110
UNIT_AREA_M2 = 2.98  # §4.5.2: one robot at full speed for one interval of 40 s
GENERATED = ("figures", "snapshots", "tables", "replays")
SNAPSHOTS_HINT = ("Pictures of the arena for one seed per condition at the recorded times and at the end "
                  "(the form of Fig. 4.13) are not in this report: `swarmhh-campaign report DIR --snapshots` "
                  "copies them in from the campaign folder.")


def _fmt(x, nd=2):
    return "—" if x is None or (isinstance(x, float) and math.isnan(x)) else f"{x:.{nd}f}"


def _pm(summary, nd=2):
    if summary.n == 0:
        return "—"
    if summary.n == 1:
        return f"{_fmt(summary.mean, nd)} (n = 1)"
    return f"{_fmt(summary.mean, nd)} ± {_fmt(summary.sd, nd)}"


def _h_label(name):
    return f"H{HEURISTIC_ORDER.index(name)} {name}" if name in HEURISTIC_ORDER else name


def _h_sort(names):
    return sorted(names, key=lambda n: (HEURISTIC_ORDER.index(n) if n in HEURISTIC_ORDER else 99, n))


class _Design:
    """Conditions arranged as scenario x variant, and baseline matching."""

    def __init__(self, data: results.CampaignData):
        self.data = data
        self.conds = data.conditions
        self.scenarios = list(dict.fromkeys(c["factors"]["scenario"] for c in self.conds))
        self.variants = list(dict.fromkeys(c["variant"] for c in self.conds))
        self.cell = {(c["factors"]["scenario"], c["variant"]): c for c in self.conds}
        self.variant_factors = {c["variant"]: {k: v for k, v in c["factors"].items() if k != "scenario"}
                                for c in self.conds}

    def runs(self, c):
        return self.data.runs.get(c["id"], [])

    def find(self, factors):
        for c in self.conds:
            if all(_same(c["factors"].get(k), v) for k, v in factors.items()) and \
                    len(c["factors"]) == len(factors):
                return c
        return None

    def counterpart(self, c, selector):
        """The condition equal to c except for the selector's factors."""
        if not selector or all(_same(c["factors"].get(k), v) for k, v in selector.items()):
            return None
        return self.find({**c["factors"], **selector})

    def variant_counterpart(self, variant, selector):
        if not selector or "scenario" in selector:
            return None
        f = self.variant_factors[variant]
        if all(_same(f.get(k), v) for k, v in selector.items()):
            return None
        want = {**f, **selector}
        for v, vf in self.variant_factors.items():
            if len(vf) == len(want) and all(_same(vf.get(k), x) for k, x in want.items()):
                return v
        return None

    def pooled(self, variant):
        return [r for s in self.scenarios if (s, variant) in self.cell for r in self.runs(self.cell[(s, variant)])]


def _same(a, b):
    if isinstance(a, bool) or isinstance(b, bool):
        return a is b or a == b and type(a) is type(b)
    return a == b


def _at(runs, attr, it):
    """Values of a per-interval attribute at iteration it (1-based) across runs."""
    return [getattr(r, attr)[it - 1] for r in runs if len(getattr(r, attr)) >= it]


def _run_mean_units(r):
    return float(np.nanmean(r.units)) if len(r.units) else math.nan


def _final_cum(r):
    return float(r.cum_units[-1]) if len(r.cum_units) else math.nan


def _write_csv(path: Path, header, rows):
    path.parent.mkdir(parents=True, exist_ok=True)
    with open(path, "w", newline="", encoding="utf-8") as f:
        w = csv.writer(f)
        w.writerow(header)
        w.writerows(rows)


def _legend(ax):
    if ax.get_legend_handles_labels()[0]:
        ax.legend(fontsize=7)


def _subplots(n):
    cols = min(n, 2)
    rows = math.ceil(n / cols)
    fig, axes = plt.subplots(rows, cols, figsize=(6.4 * cols, 3.9 * rows), squeeze=False)
    for ax in axes.flat[n:]:
        ax.set_visible(False)
    return fig, list(axes.flat[:n])


def compact_png(path: Path):
    """Re-encode a PNG in place, losslessly: RGB instead of RGBA when every
    pixel is opaque, and Pillow's best deflate. Left as it is when Pillow
    (Debian's python3-pil, which python3-matplotlib depends on) is missing."""
    try:
        from PIL import Image
    except ImportError:
        return
    with Image.open(path) as im:
        im.load()
    if im.mode == "RGBA" and im.getchannel("A").getextrema() == (255, 255):
        im = im.convert("RGB")
    buf = io.BytesIO()
    im.save(buf, "PNG", optimize=True)
    if buf.tell() < path.stat().st_size:
        path.write_bytes(buf.getvalue())


def _savefig(fig, path: Path):
    fig.savefig(path, dpi=FIG_DPI)
    plt.close(fig)
    compact_png(path)


def build(out_dir, into=None, html=False, snapshots=False) -> Path:
    """Write the report; returns its report.md (index.html when html)."""
    data = results.load(out_dir)
    rep = Path(into).resolve() if into else data.out_dir / "report"
    rep.mkdir(parents=True, exist_ok=True)
    for sub in GENERATED:
        store.remove_tree(rep / sub)
    for sub in GENERATED:
        if (sub != "snapshots" or snapshots) and (sub != "replays" or html):
            (rep / sub).mkdir()
    d = _Design(data)
    camp = data.campaign
    rspec = camp.get("report", {})
    doc = Document(f"Campaign {camp['name']}: report")

    _overview(doc, data, d)
    _area_table(doc, data, d, rep)
    _iteration_table(doc, data, d, rep, rspec)
    _learning_curves(doc, data, d, rep)
    _box_plots(doc, data, d, rep)
    _improvement(doc, data, d, rep, rspec)
    _usage(doc, data, d, rep, rspec)
    _consensus(doc, data, d, rep)
    _snapshots(doc, data, d, rep, snapshots)
    _replays(doc, data, d, rep, html)
    _failures(doc, data)

    (rep / "report.md").write_text(doc.markdown(), encoding="utf-8")
    index = rep / "index.html"
    if html:
        index.write_text(doc.html(), encoding="utf-8")
        return index
    if index.exists():  # from an earlier report with html: it would show the old content
        index.unlink()
    return rep / "report.md"


def _overview(doc, data, d):
    camp, sc = data.campaign, data.scan
    planned = len(data.plan["runs"])
    done = len(sc.done)
    if camp.get("description"):
        doc.para(camp["description"])
    cfile = Path(camp["file"])
    try:
        cfile = cfile.relative_to(REPO_ROOT)
    except ValueError:
        pass
    reproduce = (f"tools/campaign/swarmhh-campaign run {cfile} --out DIR; "
                 f"tools/campaign/swarmhh-campaign report DIR")
    sims = ", ".join(f"{s.get('version')} (sha256 {str(s.get('sha256'))[:12]}…)" for s in data.simulators) or "—"
    doc.table(["", ""], [
        ["campaign file", str(cfile)],
        ["reproduce", reproduce],
        ["runs done / planned", f"{done} / {planned}"],
        ["conditions", f"{len(d.conds)} ({len(d.scenarios)} scenario(s) x {len(d.variants)} variant(s))"],
        ["seeds", ", ".join(str(s) for s in camp["seeds"]) if len(camp["seeds"]) <= 12
         else f"{camp['seeds'][0]} … {camp['seeds'][-1]} ({len(camp['seeds'])})"],
        ["simulated time per run", f"{camp['seconds']:g} s ({camp['seconds'] / camp['interval_s']:g} intervals "
                                   f"of T = {camp['interval_s']:g} s)"],
        ["simulator", sims],
        ["generated", time.strftime("%Y-%m-%d %H:%M")],
    ], caption="Campaign", align_left_cols=2)
    if len(data.simulators) > 1:
        doc.note("the runs were made by more than one simulator binary (see the table above).")
    missing = planned - done
    if missing:
        finals = [rid for rid in sc.missing if rid in sc.failures]
        doc.note(f"the campaign is incomplete: {missing} of {planned} runs are not done"
                 + (f" ({len(finals)} failed: see Failures)" if finals else "")
                 + (f"; {len(sc.invalid)} run folder(s) are broken and will be rerun" if sc.invalid else "")
                 + ". Statistics below use the runs present.")
    doc.para("Performance is the area the team cleaned, in the thesis's unit area: 2.98 m², what one robot "
             "cleans in one interval T = 40 s at full speed (§4.5.2).")
    rows = []
    for s in d.scenarios:
        r = next((r for v in d.variants if (s, v) in d.cell for r in d.runs(d.cell[(s, v)])), None)
        if r is None:
            continue
        a = r.layout.get("arena") or {}
        rows.append([s, f"{a.get('width_m', math.nan):g} m x {a.get('height_m', math.nan):g} m",
                     str(r.layout.get("obstacles", "—")), str(r.layout.get("surfaces", "—")),
                     _fmt(r.dirt_initial_m2, 1), _fmt(r.dirt_initial_m2 / UNIT_AREA_M2, 1)])
    if rows:
        doc.table(["Environment", "arena", "obstacles", "surfaces", "dirt at start [m²]", "[unit area]"], rows,
                  caption="Environments (first finished run of each; obstacle and gap positions vary by seed; "
                          "dirt at start is the reachable surface: none over gaps or under pillars)")


def _area_table(doc, data, d, rep):
    doc.heading(1, "Area cleaned per interval")
    doc.para("Mean ± sd across seeds of each run's mean team area cleaned per interval [unit area]: "
             "the single-heuristic baseline table; after it, in brackets, the robots that fell into gaps "
             "per run (mean).")
    header = ["Strategy"] + d.scenarios
    rows, csvrows = [], []
    for v in d.variants:
        row = [v]
        for s in d.scenarios:
            c = d.cell.get((s, v))
            runs = d.runs(c) if c else []
            vals = [_run_mean_units(r) for r in runs]
            sm = stats.summarize(vals)
            falls = float(np.mean([r.falls for r in runs])) if runs else math.nan
            row.append(f"{_pm(sm, 3)} [falls {_fmt(falls)}]" if c else "")
            if c:
                csvrows.append([s, v, sm.n, sm.mean, sm.sd, sm.ci_half, falls])
        rows.append(row)
    doc.table(header, rows, caption="Team area per interval [unit area], mean ± sd [falls per run]")
    _write_csv(rep / "tables" / "area_per_interval.csv",
               ["scenario", "strategy", "n", "mean_units", "sd_units", "ci95_half", "falls_per_run"], csvrows)
    doc.para("Data: `tables/area_per_interval.csv`.")


def _falls(runs):
    """Falls per run, mean ± sd (the robots lost into gaps in a run)."""
    return _pm(stats.summarize([r.falls for r in runs]), 2)


def _comparisons(rspec):
    """The tested tables: report.baseline first, then report.comparisons."""
    out = []
    if rspec.get("baseline"):
        out.append({"name": "", "baseline": rspec["baseline"]})
    out += [c for c in (rspec.get("comparisons") or []) if c.get("baseline")]
    return out


def _iteration_table(doc, data, d, rep, rspec):
    intervals = rspec.get("intervals") or []
    doc.heading(1, "Team cleaned units at chosen iterations")
    if not intervals:
        doc.para("No iterations chosen (report.intervals).")
        return
    comps = _comparisons(rspec)
    doc.para("Total area cleaned by the team up to each iteration [unit area], mean ± sd across seeds "
             "(the form of Table 4.3), and the robots that fell into gaps per run. Tests are per "
             "environment only: each condition against its reference in the same environment, by the "
             "two-sided Mann–Whitney U test, with the Holm–Bonferroni correction over all the tests of the "
             "table (every environment, strategy and iteration: one family per table); ‡ adjusted "
             "p < 0.05, ⊖ adjusted p ≥ 0.05; reference rows carry no mark. Effect size: Cliff's delta "
             "δ = P(X > Y) − P(X < Y) (equal to the rank-biserial r), > 0 when the condition cleaned more "
             "than its reference. The Overall rows pool every environment's runs and are descriptive only: "
             "no test, no mark (pooling environments of different difficulty is not a test of anything).")
    if not comps:
        doc.para("No reference named (report.baseline, report.comparisons), so no tests and no marks.")
        _one_iteration_table(doc, d, rep, intervals, None, "iterations.csv",
                             "Team cleaned units (cumulative), mean ± sd")
        return
    for k, comp in enumerate(comps):
        btxt = ", ".join(f"{kk} = {fmt_value(v)}" for kk, v in comp["baseline"].items())
        title = comp["name"] or f"against {btxt}"
        if k:
            doc.heading(2, f"Team cleaned units: {title}")
        fname = "iterations.csv" if k == 0 else f"iterations_{k}.csv"
        _one_iteration_table(doc, d, rep, intervals, comp["baseline"], fname,
                             f"Team cleaned units (cumulative), mean ± sd; tests against {btxt} "
                             f"(Holm over {{m}} tests)")


def _one_iteration_table(doc, d, rep, intervals, base, fname, caption):
    header = ["Environment", "Strategy"] + [f"Iteration {t}" for t in intervals] + ["falls / run"]
    cells = []   # (env, strategy, runs, base_runs or None, pooled)
    for s in d.scenarios:
        for v in d.variants:
            c = d.cell.get((s, v))
            if not c:
                continue
            b = d.counterpart(c, base) if base else None
            cells.append((s, v, d.runs(c), d.runs(b) if b else None, False))
    if len(d.scenarios) > 1:
        for v in d.variants:
            cells.append(("Overall (descriptive)", v, d.pooled(v), None, True))
    # Every test of the table first: one Holm family.
    tests = {}
    for i, (_, _, runs, base_runs, _) in enumerate(cells):
        for t in intervals:
            if base_runs is not None:
                tests[(i, t)] = stats.mann_whitney(_at(runs, "cum_units", t), _at(base_runs, "cum_units", t))
    keys = [k for k, mw in tests.items() if mw is not None]
    adj = dict(zip(keys, stats.holm([tests[k].p for k in keys])))
    rows, prow, csvrows = [], [], []
    for i, (env, strategy, runs, base_runs, pooled) in enumerate(cells):
        row, pr = [env, strategy], [env, strategy]
        for t in intervals:
            x = _at(runs, "cum_units", t)
            sm = stats.summarize(x)
            mw = tests.get((i, t))
            pa = adj.get((i, t))
            row.append(_pm(sm) + (f" {stats.significance_mark(pa)}" if mw else ""))
            pr.append(f"{_p(mw.p)} / {_p(pa)} / {mw.delta:+.2f}" if mw else "—")
            csvrows.append([env, strategy, t, sm.n, sm.mean, sm.sd, sm.ci_half,
                            mw.u if mw else "", mw.p if mw else "", pa if mw else "",
                            mw.delta if mw else "", mw.method if mw else "",
                            float(np.mean([r.falls for r in runs])) if runs else ""])
        row.append(_falls(runs))
        rows.append(row)
        if any((i, t) in tests for t in intervals):
            prow.append(pr)
    doc.table(header, rows, caption=caption.replace("{m}", str(len(keys))), align_left_cols=2)
    _power_note(doc, [tests[k] for k in keys])
    if prow:
        doc.table(["Environment", "Strategy"] + [f"Iteration {t}: p / p_Holm / δ" for t in intervals], prow,
                  caption=f"Tests of the table above: raw two-sided p, Holm-adjusted p (m = {len(keys)}), "
                          f"Cliff's delta", align_left_cols=2)
    _write_csv(rep / "tables" / fname,
               ["environment", "strategy", "iteration", "n", "mean_units", "sd_units", "ci95_half",
                "mannwhitney_u", "p_two_sided", "p_holm", "cliffs_delta", "test_method", "falls_per_run"],
               csvrows)
    doc.para(f"Data with U statistics, raw and Holm-adjusted p-values, Cliff's delta, the test method (exact "
             f"without ties and up to {stats.EXACT_MAX_N} runs per group, otherwise the normal approximation "
             f"with tie and continuity corrections) and falls per run: `tables/{fname}`.")


def _power_note(doc, tests):
    """Say when the seeds are too few for ⊖ to mean much, or for ‡ to be
    reachable at all under Holm's correction."""
    if not tests:
        return
    small = min(tests, key=lambda mw: (min(mw.n1, mw.n2), mw.n1 + mw.n2))
    n = min(small.n1, small.n2)
    floor = stats.min_two_sided_p(small.n1, small.n2)
    m = len(tests)
    if floor * m >= stats.ALPHA:
        doc.note(f"with {n} seeds in the smallest group the smallest p the test can give is {floor:.3g}, "
                 f"and Holm's correction multiplies the smallest p by m = {m}: no test of this table can reach ‡. "
                 f"Every ⊖ here says only that the test had no power, not that the conditions clean alike.")
    elif n < FEW_SEEDS:
        doc.note(f"few seeds ({n} in the smallest group, fewer than {FEW_SEEDS}): the tests have low power, "
                 f"so a ⊖ is weak evidence; it does not show that the conditions clean alike.")


def _p(p):
    if p is None or (isinstance(p, float) and math.isnan(p)):
        return "—"
    return f"{p:.2g}" if p < 0.001 else f"{p:.3f}"


def _learning_curves(doc, data, d, rep):
    doc.heading(1, "Learning curves")
    for attr, fname, ylabel, what in (
            ("units", "learning_curve.png", "team area per interval [unit area]",
             "Team area cleaned in each interval"),
            ("cum_units", "cumulative.png", "team area cleaned so far [unit area]",
             "Total team area cleaned up to each iteration")):
        fig, axes = _subplots(len(d.scenarios))
        for ax, s in zip(axes, d.scenarios):
            for v in d.variants:
                c = d.cell.get((s, v))
                if not c or not d.runs(c):
                    continue
                agg = stats.aggregate(results.matrix(d.runs(c), attr))
                t = np.arange(1, len(agg["mean"]) + 1)
                line, = ax.plot(t, agg["mean"], label=v, lw=1.4)
                half = np.nan_to_num(agg["ci_half"])
                ax.fill_between(t, agg["mean"] - half, agg["mean"] + half, color=line.get_color(),
                                alpha=0.2, lw=0)
            ax.set_title(s)
            ax.xaxis.set_major_locator(MaxNLocator(integer=True))
            ax.set_xlabel(f"iteration (T = {data.campaign['interval_s']:g} s)")
            ax.set_ylabel(ylabel)
            ax.grid(alpha=0.3)
            _legend(ax)
        fig.tight_layout()
        _savefig(fig, rep / "figures" / fname)
        doc.image(f"figures/{fname}", f"{what}: mean across seeds with 95 % confidence band "
                                      f"(Student t) (the form of Fig. 4.18, 5.9).")


def _box_plots(doc, data, d, rep):
    doc.heading(1, "Final performance")
    nv = len(d.variants)
    # At least 0.45 in per box, so boxes, dots and labels stay legible.
    fig, ax = plt.subplots(figsize=(max(6.4, 1.2 + len(d.scenarios) * (0.5 + 0.45 * nv)), 4.6))
    width = 0.8 / max(nv, 1)
    colors = plt.rcParams["axes.prop_cycle"].by_key()["color"]
    flat = []
    for j, v in enumerate(d.variants):
        vals, pos = [], []
        for i, s in enumerate(d.scenarios):
            c = d.cell.get((s, v))
            x = [_final_cum(r) for r in d.runs(c)] if c else []
            x = [y for y in x if not math.isnan(y)]
            if x:
                vals.append(x)
                pos.append(i - 0.4 + width * (j + 0.5))
        if vals:
            colour = colors[j % len(colors)]
            bp = ax.boxplot(vals, positions=pos, widths=width * 0.85, patch_artist=True, manage_ticks=False,
                            medianprops={"color": "black", "lw": 1.5}, showfliers=False)
            for box in bp["boxes"]:
                box.set_facecolor(colour)
                box.set_alpha(0.45)
            # Every run as a dot, spread across the box (evenly, not at
            # random: the figure is reproducible), so a group whose runs
            # all cleaned the same shows as a row of dots, not as nothing.
            for x, p0 in zip(vals, pos):
                spread = np.linspace(-0.3, 0.3, len(x)) * width if len(x) > 1 else np.zeros(1)
                ax.scatter(p0 + spread, x, s=14, color=colour, edgecolors="black", linewidths=0.4, zorder=3)
                if len(x) > 1 and max(x) == min(x):
                    flat.append(f"{d.scenarios[round(p0)]}: {v}")
            ax.plot([], [], "s", color=colour, label=v)
    ax.set_xticks(range(len(d.scenarios)))
    ax.set_xticklabels(d.scenarios, fontsize=9)
    ax.tick_params(axis="y", labelsize=9)
    ax.set_ylabel("team area cleaned in the run [unit area]", fontsize=9)
    ax.grid(axis="y", alpha=0.3)
    if ax.get_legend_handles_labels()[0]:  # below the axes: it never hides a box
        ax.legend(fontsize=8, loc="upper center", bbox_to_anchor=(0.5, -0.1), ncol=min(nv, 4), frameon=False)
    fig.tight_layout()
    _savefig(fig, rep / "figures" / "final_boxplot.png")
    doc.image("figures/final_boxplot.png", "Distribution across seeds of the total area cleaned per run, "
                                           "by environment (the form of Fig. 4.15): box from the first to the "
                                           "third quartile, black line the median, whiskers to 1.5 IQR, every "
                                           "run a dot.")
    if flat:
        doc.para("Every run cleaned the same (no spread, the box is a line of dots): " + "; ".join(flat) + ".")


def _improvement(doc, data, d, rep, rspec):
    pairs = rspec.get("improvement") or []
    doc.heading(1, "Improvement by learning")
    doc.para("e(t) = Σ_{i≤t} (f_i^L − f_i^NL) / Σ_{i≤t} f_i^NL (§4.5.3), f_i the mean across seeds of the team "
             "area cleaned in interval i, for a learning condition L against a reference NL.")
    if not pairs:
        doc.para("No pairs named in the campaign (report.improvement), so no curve.")
        return
    intervals = rspec.get("intervals") or []
    for k, pair in enumerate(pairs):
        matches = []
        for c in d.conds:
            if all(_same(c["factors"].get(f), v) for f, v in pair["learner"].items()):
                ref = d.find({**c["factors"], **pair["reference"]})
                if ref and d.runs(c) and d.runs(ref):
                    matches.append((c, ref))
        doc.heading(2, f"e(t): {pair['name']}")
        itself = [c for c, ref in matches if _same_condition(data, c, ref)]
        matches = [(c, ref) for c, ref in matches if not _same_condition(data, c, ref)]
        if itself:
            doc.para("Not drawn, being compared with itself (the learner and the reference are the same "
                     "configuration, so e(t) = 0 by construction): " + "; ".join(c["label"] for c in itself) + ".")
        if not matches:
            doc.para("No matching pair of different conditions with finished runs.")
            continue
        fig, axes = _subplots(len(matches))
        rows = []
        for ax, (c, ref) in zip(axes, matches):
            fl = stats.aggregate(results.matrix(d.runs(c), "units"))["mean"]
            fn = stats.aggregate(results.matrix(d.runs(ref), "units"))["mean"]
            e = stats.improvement_curve(fl, fn)
            t = np.arange(1, len(e) + 1)
            ax.plot(t, 100 * e, "o", ms=3, label="e(t)")
            slope, icpt = stats.trend(e)
            if not math.isnan(slope):
                ax.plot(t, 100 * (slope * t + icpt), "-", color="tab:blue", lw=1, label="trend")
            ax.axhline(0, color="k", lw=0.6)
            ax.xaxis.set_major_locator(MaxNLocator(integer=True))
            ax.set_title(f"{c['label']}\nvs {ref['variant']}", fontsize=8)
            ax.set_xlabel("iteration")
            ax.set_ylabel("e(t) [%]")
            ax.grid(alpha=0.3)
            _legend(ax)
            ok = ~np.isnan(e)
            above = 100.0 * float(np.mean(e[ok] > 0)) if ok.any() else math.nan
            rows.append([c["factors"]["scenario"], c["variant"], ref["variant"]]
                        + [_fmt(100 * e[t_ - 1], 1) if t_ <= len(e) else "—" for t_ in intervals]
                        + [_fmt(above, 0), _falls(d.runs(c)), _falls(d.runs(ref))])
        fig.tight_layout()
        fname = f"improvement_{k}.png"
        _savefig(fig, rep / "figures" / fname)
        doc.table(["Environment", "Learner", "Reference"] + [f"e({t}) [%]" for t in intervals]
                  + ["points > 0 [%]", "falls / run (learner)", "falls / run (reference)"], rows,
                  caption=f"e(t): {pair['name']}", align_left_cols=3)
        doc.image(f"figures/{fname}", f"e(t) per iteration with its least-squares trend "
                                      f"(the form of Fig. 4.16, 4.19): {pair['name']}.")


def _same_condition(data, a, b):
    """Whether conditions a and b run the same simulator configuration: the
    same condition, or planned runs with the same configuration hashes."""
    if a["id"] == b["id"]:
        return True
    hashes = {}
    for r in data.plan.get("runs", []):
        hashes.setdefault(r["condition"], set()).add(r.get("config_hash"))
    ha, hb = hashes.get(a["id"]), hashes.get(b["id"])
    return bool(ha) and ha == hb and None not in ha


def _condition_set(runs):
    """The heuristics a condition's controller chooses among (metrics.json's
    config.heuristics) and any its runs used besides (all of them for runs
    written before config.heuristics), in Table 7.1's order."""
    hs = set()
    for r in runs:
        hs |= set(r.heuristics or ()) | {h for cnt in r.usage for h in cnt}
    return _h_sort(hs)


def _nice_ceiling(x):
    """x rounded up to a whole 1, 5 or 10 %: the heat maps' colour scale top."""
    if not x > 0:
        return 100.0
    step = 10.0 if x > 20 else 5.0 if x > 5 else 1.0
    return min(100.0, step * math.ceil(x / step - 1e-9))


def _usage(doc, data, d, rep, rspec):
    doc.heading(1, "Heuristic usage")
    start = max(1, int(rspec.get("usage_from") or 1))
    sets = {c["id"]: _condition_set(d.runs(c)) for c in d.conds}
    used = set()
    per_cond = {}
    for c in d.conds:
        total = {}
        for r in d.runs(c):
            for i, cnt in enumerate(r.usage):
                if i + 1 >= start:
                    for h, n in cnt.items():
                        total[h] = total.get(h, 0) + n
        per_cond[c["id"]] = total
        used |= set(total)
    names = _h_sort(used.union(*sets.values()))
    if not names:
        doc.para("No heuristic data in the runs.")
        return
    doc.para("Share of robot-intervals spent in each heuristic [%]"
             + (f", from iteration {start} on" if start > 1 else "")
             + " (the form of Table 7.1; H numbers as in Table 7.1). Every heuristic of a condition's set has "
               "a number, 0.00 when it was never chosen; — marks a heuristic outside the condition's set. "
               "Robots that failed or fell run nothing and are not counted.")
    rows, csvrows = [], []
    for c in d.conds:
        tot = per_cond[c["id"]]
        n = sum(tot.values())
        mine = set(sets[c["id"]]) | set(tot)
        rows.append([f"{c['factors']['scenario']}: {c['variant']}"]
                    + [_fmt(100.0 * tot.get(h, 0) / n, 2) if n and h in mine else "—" for h in names]
                    + [_falls(d.runs(c))])
        csvrows += [[c["factors"]["scenario"], c["variant"], h, tot.get(h, 0), n] for h in names if h in mine]
    doc.table(["Environment: strategy"] + [_h_label(h) for h in names] + ["falls / run"], rows,
              caption="Heuristic percentage")
    _write_csv(rep / "tables" / "heuristic_usage.csv",
               ["scenario", "strategy", "heuristic", "robot_intervals", "total_robot_intervals"], csvrows)
    _usage_heat_maps(doc, d, rep, rspec, sets)


def usage_heat_map_rows(sets, conds):
    """The heat maps' rows: every heuristic of every drawn condition's set,
    in Table 7.1's order, the same in every panel so that panels line up."""
    return _h_sort(set().union(*(sets[c["id"]] for c in conds))) if conds else []


def _usage_heat_maps(doc, d, rep, rspec, sets):
    doc.heading(2, "Heuristic usage over time")
    single, drawn = [], []
    for c in d.conds:
        runs = d.runs(c)
        if not runs:
            continue
        hs = sets[c["id"]]
        if len(hs) <= 1:
            single.append(f"{c['label']} ({hs[0] if hs else 'runs no heuristic'})")
        else:
            drawn.append(c)
    rows = usage_heat_map_rows(sets, drawn)
    panels = []
    for c in drawn:
        runs = d.runs(c)
        n = max(r.n_intervals for r in runs)
        bin_n = int(rspec.get("usage_bin") or 0) or max(1, math.ceil(n / USAGE_BINS))
        nb = max(1, math.ceil(n / bin_n))
        share = np.zeros((len(rows), nb))
        for b in range(nb):
            cnt = {}
            for r in runs:
                for cn in r.usage[b * bin_n:(b + 1) * bin_n]:
                    for h, k in cn.items():
                        cnt[h] = cnt.get(h, 0) + k
            tot = sum(cnt.values())
            if tot:
                share[:, b] = [100.0 * cnt.get(h, 0) / tot for h in rows]
        outside = np.array([h not in sets[c["id"]] for h in rows])
        share[outside, :] = np.nan  # not in this condition's set: grey
        panels.append((c, bin_n, nb, share, outside))
    if not panels:
        if single:
            doc.para("One heuristic throughout, so no heat map: " + "; ".join(single) + ".")
        return
    top = max(float(np.nanmax(p[3])) if np.any(~np.isnan(p[3])) else 0.0 for p in panels)
    vmax = _nice_ceiling(top)
    doc.para(f"Each panel has the same rows, every heuristic of the sets drawn (H numbers as in Table 7.1), "
             f"a heuristic never chosen included as a row of 0 %; rows in grey are not in that condition's set. "
             f"Colour scale: 0 to {vmax:g} % in every panel, fitted to the largest share in any bin "
             f"({top:.1f} %); each cell also carries its share in whole per cent.")
    cmap = matplotlib.colormaps["viridis"].copy()
    cmap.set_bad("0.85")
    for c, bin_n, nb, share, outside in panels:
        fig, ax = plt.subplots(figsize=(max(5.0, 2.2 + 0.5 * nb), 1.0 + 0.38 * len(rows)))
        im = ax.imshow(np.ma.masked_invalid(share), aspect="auto", cmap=cmap, vmin=0, vmax=vmax,
                       interpolation="nearest")
        for i in range(len(rows)):
            for b in range(nb):
                if not outside[i]:
                    v = share[i, b]
                    ax.text(b, i, f"{v:.0f}", ha="center", va="center", fontsize=6,
                            color="black" if v > 0.6 * vmax else "white")
        ax.set_yticks(range(len(rows)))
        ax.set_yticklabels([_h_label(h) + (" (not in set)" if out else "") for h, out in zip(rows, outside)],
                           fontsize=8)
        ax.set_xticks(range(nb))
        ax.set_xticklabels([f"{b * bin_n + 1}" for b in range(nb)], fontsize=7)
        ax.set_xlabel(f"iteration (bins of {bin_n})", fontsize=8)
        ax.set_title(c["label"], fontsize=9)
        cb = fig.colorbar(im, ax=ax)
        cb.set_label(f"share [%], 0–{vmax:g}", fontsize=8)
        cb.ax.tick_params(labelsize=7)
        fig.tight_layout()
        fname = f"usage_{c['id']}.png"
        _savefig(fig, rep / "figures" / fname)
        _write_csv(rep / "tables" / f"usage_{c['id']}.csv", ["heuristic"] + [f"from_{b * bin_n + 1}" for b in range(nb)],
                   [[h] + (["" if out else f"{v:.4f}" for v in share[i]]) for i, (h, out) in
                    enumerate(zip(rows, outside))])
        doc.image(f"figures/{fname}", f"Share of robot-intervals per heuristic in bins of {bin_n} iterations, "
                                      f"all seeds, colour 0–{vmax:g} % (the form of Fig. 7.2–7.10): {c['label']}.")
    if single:
        doc.para("One heuristic throughout, so no heat map: " + "; ".join(single) + ".")


def _consensus(doc, data, d, rep):
    has = [c for c in d.conds if any((r.consensus is not None and np.any(~np.isnan(r.consensus))) or
                                     (r.decisions is not None and
                                      (np.nansum(r.decisions["decisions"]) > 0 or r.decisions["censored"] > 0))
                                     for r in d.runs(c))]
    if not has:
        doc.heading(1, "Time to reach consensus")
        doc.para("The runs carry no consensus data (team.csv's consensus_s column is empty), so there is no "
                 "Table 7.3 here; the section fills in once a group-decision controller reports the time "
                 "its collective decisions take.")
        return
    doc.heading(1, "Time to reach consensus")
    if all(r.decisions is not None for c in has for r in d.runs(c)):  # team.csv's decision columns
        _consensus_shares(doc, d, rep, has)
        return
    doc.para("Mean ± sd across seeds of each run's mean time to reach a collective decision [s] "
             "(the form of Table 7.3).")
    rows, csvrows = [], []
    for c in has:
        per_run = [float(np.nanmean(r.consensus)) for r in d.runs(c)
                   if r.consensus is not None and np.any(~np.isnan(r.consensus))]
        decisions = sum(int(np.sum(~np.isnan(r.consensus))) for r in d.runs(c) if r.consensus is not None)
        sm = stats.summarize(per_run)
        rows.append([c["factors"]["scenario"], c["variant"], _pm(sm, 3), str(decisions), _falls(d.runs(c))])
        csvrows.append([c["factors"]["scenario"], c["variant"], sm.n, sm.mean, sm.sd, decisions])
    doc.table(["Environment", "Strategy", "consensus time [s]", "decisions", "falls / run"], rows,
              align_left_cols=2)
    _write_csv(rep / "tables" / "consensus.csv",
               ["scenario", "strategy", "runs", "mean_s", "sd_s", "decisions"], csvrows)


def _share(part, whole):
    return f"{100.0 * part / whole:.1f} %" if whole > 0 else "–"


def _consensus_shares(doc, d, rep, has):
    """Table 7.3 with how the decisions came about (team.csv's decision columns)."""
    doc.para("Every group decision is counted once, at the robot that led it: **agreed** (voting: Eq. 4.6 "
             "met over at least one reply; MAX-SUM / MAX-MIN: Eq. 4.7 / 4.8 over at least one peer's row), "
             "**forced** (voting only: every round up to the cap `rounds=` rejected, the last candidate "
             "imposed; not an agreement) or **alone** (the leader heard nobody). Shares are of all decisions "
             "of the condition's runs. Followers that gave up on a silent leader led no decision and are "
             "counted apart (*fallbacks*). **consensus time**: the leader's time from its first proposal / "
             "request to its result, over agreed decisions only: mean ± sd across seeds of each run's mean "
             "(the form of Table 7.3). For MAX-SUM / MAX-MIN it is the configured reply window (256 ms, "
             "ended at the next 50 ms tick: 0.300 s) by construction. **apply time**: from the leader's first "
             "proposal / request to the tick at which the last robot that took the decision runs the decided "
             "heuristic (radio latency, lost FINALs and locked heuristics included), over every decision "
             "led, mean ± sd across seeds. **censored**: decisions still under way when a run ended (leads "
             "open at the end), not in any share or time; *apply open*: decisions whose takers had not all "
             "switched by the end.")
    rows, csvrows = [], []
    for c in has:
        runs = d.runs(c)
        tot = {k: int(sum(np.nansum(r.decisions[k]) for r in runs))
               for k in ("decisions", "agreed", "forced", "alone", "fallbacks")}
        censored = sum(r.decisions["censored"] for r in runs)
        apply_open = sum(r.decisions["apply_censored"] for r in runs)
        per_run_cons = []
        for r in runs:  # the run's mean over its agreed decisions (rows weighted by their count)
            w = np.nan_to_num(r.decisions["agreed"])
            ok = (w > 0) & ~np.isnan(r.consensus)
            if np.any(ok):
                per_run_cons.append(float(np.sum(r.consensus[ok] * w[ok]) / np.sum(w[ok])))
        per_run_apply = [float(np.nanmean(r.decisions["apply_s"])) for r in runs
                         if np.any(~np.isnan(r.decisions["apply_s"]))]
        sc, sa = stats.summarize(per_run_cons), stats.summarize(per_run_apply)
        n = tot["decisions"]
        rows.append([c["factors"]["scenario"], c["variant"], str(n), _share(tot["agreed"], n),
                     _share(tot["forced"], n), _share(tot["alone"], n),
                     _pm(sc, 3) if per_run_cons else "–", _pm(sa, 3) if per_run_apply else "–",
                     str(tot["fallbacks"]), str(censored), str(apply_open)])
        csvrows.append([c["factors"]["scenario"], c["variant"], len(runs), n, tot["agreed"], tot["forced"],
                        tot["alone"], tot["fallbacks"], censored, apply_open, sc.n, sc.mean, sc.sd,
                        sa.n, sa.mean, sa.sd])
    doc.table(["Environment", "Strategy", "decisions", "agreed", "forced", "alone", "consensus time [s]",
               "apply time [s]", "fallbacks", "censored", "apply open"], rows, align_left_cols=2)
    _write_csv(rep / "tables" / "consensus.csv",
               ["scenario", "strategy", "runs", "decisions", "agreed", "forced", "alone", "fallbacks", "censored",
                "apply_open", "consensus_runs", "consensus_mean_s", "consensus_sd_s", "apply_runs",
                "apply_mean_s", "apply_sd_s"], csvrows)


def _snapshots(doc, data, d, rep, wanted):
    doc.heading(1, "Cleaning progress")
    if not wanted:
        doc.para(SNAPSHOTS_HINT)
        return
    shown = []
    times = sorted({t for c in d.conds for r in d.runs(c)[:1] for t, _ in r.snapshots})
    for c in d.conds:
        runs = d.runs(c)
        if not runs:
            continue
        r = runs[0]
        dest = rep / "snapshots" / c["id"]
        dest.mkdir(parents=True, exist_ok=True)
        by_t = {}
        for t, p in r.snapshots:
            shutil.copyfile(p, dest / p.name)
            by_t[t] = f"snapshots/{c['id']}/{p.name}"
        cells = [(by_t.get(t), f"t = {t:g} s") for t in times]
        if r.final_png:
            shutil.copyfile(r.final_png, dest / "final.png")
            end = r.end_s[-1] if len(r.end_s) else data.campaign["seconds"]
            cells.append((f"snapshots/{c['id']}/final.png", f"final ({end:g} s)"))
        shown.append((f"{c['label']} (seed {r.seed})", cells))
    if not shown:
        doc.para("No finished runs.")
        return
    doc.para("The arena of one seed per condition at the recorded times and at the end: cleaned area, "
             "obstacles and gaps as the simulator draws them (the form of Fig. 4.13).")
    doc.grid(["Condition"] + [f"{t:g} s" for t in times] + ["final"], shown)


def _replays(doc, data, d, rep, wanted):
    """index.html links each finished run's replay page (swarmhh-view RUN_DIR), made here
    when it is missing or older than the run's telemetry log, and copied into the report's
    replays/ (each page is self-contained), so the report links nothing outside itself."""
    doc.heading(1, "Replays")
    if not wanted:
        doc.para("Each run's replay in the browser is linked from this report's index.html "
                 "(`swarmhh-campaign report DIR --html`); `tools/swarmhh-view RUN_DIR` writes one by hand.")
        return
    view = REPO_ROOT / "tools" / "swarmhh-view"
    rows = []
    for c in d.conds:
        links = []
        for r in d.runs(c):
            page, log = Path(r.path) / "replay.html", Path(r.path) / "telemetry.lcmlog"
            if log.is_file() and (not page.is_file() or page.stat().st_mtime < log.stat().st_mtime):
                subprocess.run([str(view), str(r.path)], check=False, stdout=subprocess.DEVNULL,
                               stderr=subprocess.DEVNULL)
            if page.is_file():
                dest = rep / "replays" / c["id"]
                dest.mkdir(parents=True, exist_ok=True)
                shutil.copyfile(page, dest / f"seed-{r.seed:04d}.html")
                links.append((f"seed {r.seed}", f"replays/{c['id']}/seed-{r.seed:04d}.html"))
        if links:
            rows.append((c["label"], links))
    if not rows:
        doc.para("No run has a replay (no telemetry log).")
        return
    doc.para("Each run replayed in the browser from its telemetry log and metrics (swarmhh-view): the map with "
             "robots, heuristics, LEDs, gripper links and falls, the cleaned area and heuristic usage over time.")
    doc.links(rows)


def _failures(doc, data):
    sc = data.scan
    doc.heading(1, "Failures and retries")
    if not sc.failures and not sc.missing and not sc.invalid:
        doc.para("Every planned run finished, none needed a retry.")
        return
    items = []
    for rid, evs in sorted(sc.failures.items()):
        outcome = ("done after retry" if rid in sc.done
                   else "FAILED (not done)" if any(e.get("final") for e in evs) else "not done")
        items.append((rid, outcome, evs))
    if items:
        doc.table(["Run", "Outcome", "Failed attempts", "Last reason"],
                  [[rid, o, str(len(evs)), evs[-1].get("reason") or ""] for rid, o, evs in items],
                  caption="Runs with failed attempts", align_left_cols=4)
        for rid, o, evs in items:
            last = evs[-1]
            doc.heading(2, f"{rid}: {o}")
            doc.pre("command: " + " ".join(last.get("command") or []) + "\n\n"
                    + "\n---\n".join(f"attempt {e.get('attempt')} ({e.get('time', '')}): {e.get('reason')}\n"
                                     + (e.get("stderr") or "").rstrip() for e in evs))
    never = [rid for rid in sc.missing if rid not in sc.failures]
    if never:
        doc.para(f"Not run yet: {len(never)} run(s): " + ", ".join(never[:20]) + (" …" if len(never) > 20 else ""))
    if sc.invalid:
        doc.para("Broken run folders (rerun at the next `run`): "
                 + "; ".join(f"{rid}: {why}" for rid, why in sc.invalid))

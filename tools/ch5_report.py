#!/usr/bin/env python3
"""Chapter 5's figures in the thesis's form, from chapter-5 campaign folders.

For each environment and strategy of the campaigns given (runs/ch5_q,
runs/ch5_q_long: tools/campaign/swarmhh-campaign run campaigns/ch5_q*.toml):
the team reward per iteration (the sum of the five robots' Eq. 3.4 f, in the
percent units of the thesis's Fig. 5.9-5.18: a robot earns 0-50 per 1 s
iteration) over the first 300 iterations (the "head start" of §5.5.1) and
over the final 10 % of the run (not a converged value: the curves still
fall as the robots thin the dirt around them), the area cleaned by ground
truth (the primary end measure), the dirt left at the end, and falls per
run; for the Q learners, how much of the run was held (controller/q.h: a
bridging line kept from assembly to crossing), the held stretches per run
and how many of them the hold's cap ended; then every strategy against Q on
the three measures (two-sided Mann-Whitney U, Holm-corrected over each
table's cells, with the effect size A = P(X > Y) + P(X = Y)/2, Vargha and
Delaney's).

    /usr/bin/python3 tools/ch5_report.py runs/ch5_q runs/ch5_q_long --into docs/ch5

Writes INTO/tables.md (Markdown tables) and INTO/tables.csv, and a learning-
curve figure per environment (mean and 10-90 % band over the runs, a 100-
iteration moving mean) as INTO/curve_<env>.png.
"""
import argparse
import csv
import json
import math
import sys
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parent / "campaign"))
from swarmhh_campaign import stats  # noqa: E402

PERCENT_PER_MPS = 100.0  # f [m/s] with D_t a fraction -> L_t * 100 D_t (controller/q.h)
HEAD_ITERATIONS = 300    # §5.5.1's first 300 iterations
TAIL_SHARE = 0.1         # the final value: the last 10 % of iterations
SMOOTH = 100             # the curves' moving mean [iterations]


def load_campaign(folder: Path):
    camp = json.loads((folder / "campaign.json").read_text(encoding="utf-8"))
    out = []
    for cond in camp["conditions"]:
        runs = []
        cdir = folder / "runs" / cond["id"]
        for seed_dir in sorted(cdir.glob("seed-*")):
            if not (seed_dir / "complete.json").exists():
                continue
            with open(seed_dir / "team.csv", newline="", encoding="utf-8") as f:
                rows = [r for r in csv.DictReader(f) if r.get("partial") != "1"]
            meta = json.loads((seed_dir / "metrics.json").read_text(encoding="utf-8"))
            reward = np.array([float(r["team_reward"]) for r in rows]) * PERCENT_PER_MPS
            group = {k: sum(float(r.get(k) or 0) for r in rows)
                     for k in ("decisions", "agreed", "forced", "alone", "fallbacks", "censored")}
            runs.append({
                "seed": seed_dir.name,
                "reward": reward,
                "cleaned_m2": float(meta["totals"]["team_cleaned_m2"]),
                "dirt_initial_m2": float(meta["totals"]["dirt_initial_m2"]),
                "dirt_left_m2": float(meta["totals"]["dirt_remaining_m2"]),
                "falls": int(meta["totals"]["falls"]),
                "q": [r.get("q") for r in meta["totals"].get("robots", []) if r.get("q")],
                "mab": [r.get("mab") for r in meta["totals"].get("robots", []) if r.get("mab")],
                "usage": usage(seed_dir),
                "group": group,
            })
        env = cond["factors"].get("scenario", cond["label"].split(" / ")[0])
        strategy = cond["factors"].get("controller", cond["label"])
        extra = [f"{k} {v}" for k, v in cond["factors"].items() if k not in ("scenario", "controller")]
        if extra:  # a grid factor (a pilot's interval): part of the strategy's name
            strategy += ", " + ", ".join(extra)
        out.append({"env": env, "strategy": strategy, "runs": runs, "seconds": camp["seconds"]})
    return out


# Table 7.2's heuristics in its order (H0-H7) and its rows for the deep-Q, Q
# and MAB hyper-heuristics, in percent.
TABLE_7_2_ORDER = ["bridging_h", "raster_h", "circling", "neighbourhood", "raster_v", "flocking", "sweeping",
                   "exploring"]
TABLE_7_2 = {
    ("empty", "DQN"): [2.25, 0.95, 0.98, 3.19, 1.09, 14.04, 1.94, 76.37],
    ("obstacles", "DQN"): [11.52, 0.86, 1.87, 23.02, 1.28, 24.04, 7.93, 29.79],
    ("gaps", "DQN"): [24.79, 1.79, 4.30, 26.99, 2.25, 12.99, 9.39, 17.66],
    ("empty", "Q"): [18.5, 1.36, 2.65, 20.3, 1.28, 15.66, 14.69, 26.33],
    ("empty", "MAB"): [13.72, 3.46, 5.18, 20.84, 1.79, 19.54, 12.47, 23.83],
    ("obstacles", "Q"): [23.10, 1.68, 3.50, 17.94, 2.76, 15.82, 15.60, 16.59],
    ("obstacles", "MAB"): [12.79, 2.55, 8.30, 18.86, 2.41, 18.85, 12.42, 24.15],
    ("gaps", "Q"): [27.46, 3.59, 5.27, 15.44, 3.30, 13.90, 14.32, 16.90],
    ("gaps", "MAB"): [22.25, 7.27, 8.11, 14.51, 7.19, 13.65, 13.87, 13.32],
}


def usage(run_dir: Path):
    """Share of robot-iterations per heuristic (metrics.csv), in percent."""
    counts = {h: 0 for h in TABLE_7_2_ORDER}
    total = 0
    with open(run_dir / "metrics.csv", newline="", encoding="utf-8") as f:
        for r in csv.DictReader(f):
            if r.get("failed") == "1" or r.get("partial") == "1" or r.get("fallen") == "1" or r["heuristic"] == "none":
                continue  # a failed or fallen robot runs nothing
            if r["heuristic"] in counts:
                counts[r["heuristic"]] += 1
            total += 1
    return np.array([counts[h] * 100.0 / max(total, 1) for h in TABLE_7_2_ORDER])


def effect_a(x, y):
    """Vargha-Delaney A: P(X > Y) + P(X = Y) / 2."""
    x, y = np.asarray(x, float), np.asarray(y, float)
    gt = (x[:, None] > y[None, :]).sum()
    eq = (x[:, None] == y[None, :]).sum()
    return (gt + 0.5 * eq) / (len(x) * len(y))


def fmt(v, d=2):
    return "—" if v is None or (isinstance(v, float) and math.isnan(v)) else f"{v:.{d}f}"


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("campaigns", nargs="+", type=Path)
    ap.add_argument("--into", type=Path, required=True)
    ap.add_argument("--reference", default="Q", help="the strategy every other is tested against")
    a = ap.parse_args(argv)
    conds = []
    for c in a.campaigns:
        if not (c / "campaign.json").exists():
            ap.error(f"{c} is not a campaign folder (no campaign.json)")
        conds += load_campaign(c)
    a.into.mkdir(parents=True, exist_ok=True)
    envs = list(dict.fromkeys(c["env"] for c in conds))
    md = []
    csv_rows = [["environment", "strategy", "runs", "head_mean", "head_sd", "tail_mean", "tail_sd",
                 "cleaned_m2_mean", "cleaned_m2_sd", "dirt_left_pct", "falls_per_run", "held_pct",
                 "stretches_per_run", "capped_per_run", "p_head", "p_head_holm", "A_head",
                 "p_tail", "p_tail_holm", "A_tail", "p_cleaned", "p_cleaned_holm", "A_cleaned"]]
    held_md = []
    share_md = []
    how_md = []
    for env in envs:
        cs = [c for c in conds if c["env"] == env and c["runs"]]
        ref = next((c for c in cs if c["strategy"] == a.reference), None)
        n_it = min(len(r["reward"]) for c in cs for r in c["runs"])
        tail = max(1, int(round(TAIL_SHARE * n_it)))
        rows = []
        raw_p = []
        for c in cs:
            head = np.array([r["reward"][:HEAD_ITERATIONS].mean() for r in c["runs"]])
            last = np.array([r["reward"][n_it - tail:n_it].mean() for r in c["runs"]])
            c["head"], c["tail"] = head, last
            c["cleaned"] = np.array([r["cleaned_m2"] for r in c["runs"]])
        for c in cs:
            tests = []
            for key in ("head", "tail", "cleaned"):
                if ref is None or c is ref:
                    tests.append((None, None))
                    continue
                mw = stats.mann_whitney(c[key], ref[key])
                tests.append((mw.p if mw else None, effect_a(c[key], ref[key])))
            raw_p += [t[0] for t in tests]
            rows.append((c, tests))
        adj = stats.holm(raw_p)
        md.append(f"### {env}: {len(cs[0]['runs'])} runs per strategy, {n_it} iterations of 1 s\n")
        md.append("| strategy | team reward, first 300 it. | final 10 % | cleaned [m²] | dirt left | falls / run | "
                  f"p vs {a.reference} (raw / Holm), A: first 300 | final 10 % | cleaned |")
        md.append("| --- | ---: | ---: | ---: | ---: | ---: | --- | --- | --- |")
        for k, (c, tests) in enumerate(rows):
            left = np.mean([r["dirt_left_m2"] / r["dirt_initial_m2"] for r in c["runs"]]) * 100
            falls = np.mean([r["falls"] for r in c["runs"]])
            cells = []
            for j, (raw, eff) in enumerate(tests):
                cells.append("reference" if raw is None else f"{fmt(raw, 4)} / {fmt(adj[3 * k + j], 4)}, A {fmt(eff)}")
            md.append(f"| {c['strategy']} | {fmt(c['head'].mean())} ± {fmt(c['head'].std(ddof=1))} | "
                      f"{fmt(c['tail'].mean())} ± {fmt(c['tail'].std(ddof=1))} | "
                      f"{c['cleaned'].mean():.1f} ± {c['cleaned'].std(ddof=1):.1f} | {left:.0f} % | {falls:.2f} | "
                      + " | ".join(cells) + " |")
            held = stretches = capped = math.nan
            qs = [r["q"] for r in c["runs"] if r["q"]]
            if qs:
                its = sum(x.get("iterations", 0) for q in qs for x in q)
                held = 100.0 * sum(x.get("locked", 0) for q in qs for x in q) / max(its, 1)
                stretches = sum(x.get("stretches", 0) for q in qs for x in q) / len(qs)
                capped = sum(x.get("capped", 0) for q in qs for x in q) / len(qs)
                if not c["strategy"].startswith("Q over actions"):
                    held_md.append(f"| {env} | {c['strategy']} | {held:.1f} % | {stretches:.1f} | {capped:.1f} |")
            n_runs = len(c["runs"])
            g = {k: sum(r["group"][k] for r in c["runs"]) for k in c["runs"][0]["group"]}
            if g["decisions"] > 0:  # a MAB: how its group decisions ended (team.csv)
                d = g["decisions"]
                how_md.append(f"| {env} | {c['strategy']} | {d / n_runs:.0f} | {100 * g['agreed'] / d:.1f} % | "
                              f"{100 * g['forced'] / d:.1f} % | {100 * g['alone'] / d:.2f} % | "
                              f"{g['fallbacks'] / n_runs:.1f} | {g['censored'] / n_runs:.1f} | — | — | — |")
            if qs and any(x.get("asked", 0) for q in qs for x in q):  # advising: requests and answers
                asked = sum(x.get("asked", 0) for q in qs for x in q)
                answers = sum(x.get("answers", 0) for q in qs for x in q)
                advised = sum(x.get("advised", 0) for q in qs for x in q)
                its = sum(x.get("iterations", 0) for q in qs for x in q)
                how_md.append(f"| {env} | {c['strategy']} | — | — | — | — | — | — | {asked / n_runs:.0f} "
                              f"({100 * asked / max(its, 1):.1f} % of iterations) | {100 * (asked - advised) / max(asked, 1):.0f} % | "
                              f"{answers / max(asked, 1):.2f} |")
            ms = [x for r in c["runs"] for x in r["mab"]]
            if ms:
                ups = sum(x["updates"] for x in ms)
                team = sum(x["team_updates"] for x in ms)
                mates = sum(x["teammates"] for x in ms)
                share_md.append(f"| {env} | {c['strategy']} | {100.0 * team / max(ups, 1):.1f} % | "
                                f"{mates / max(team, 1):.2f} | {ups / len(c['runs']):.0f} |")
            csv_rows.append([env, c["strategy"], len(c["runs"]), c["head"].mean(), c["head"].std(ddof=1),
                             c["tail"].mean(), c["tail"].std(ddof=1), c["cleaned"].mean(), c["cleaned"].std(ddof=1),
                             left, falls, held, stretches, capped]
                            + [v for j, (raw, eff) in enumerate(tests) for v in (raw, adj[3 * k + j], eff)])
        md.append("")
        try:
            import matplotlib
            matplotlib.use("Agg")
            import matplotlib.pyplot as plt
            fig, ax = plt.subplots(figsize=(7, 4))
            for c in cs:
                m = np.array([r["reward"][:n_it] for r in c["runs"]])
                ker = np.ones(SMOOTH) / SMOOTH
                sm = np.array([np.convolve(row, ker, mode="valid") for row in m])
                x = np.arange(sm.shape[1]) + SMOOTH
                ax.plot(x, sm.mean(axis=0), label=c["strategy"])
                ax.fill_between(x, np.percentile(sm, 10, axis=0), np.percentile(sm, 90, axis=0), alpha=0.15)
            ax.set_xlabel("iteration (1 s)")
            ax.set_ylabel(f"team reward per iteration ({SMOOTH}-it. mean)")
            ax.set_title(f"{env}: mean and 10-90 % band over runs")
            ax.legend(fontsize=8)
            fig.tight_layout()
            fig.savefig(a.into / f"curve_{env.split()[0]}.png", dpi=90)
            plt.close(fig)
        except ImportError:
            pass
    if held_md:
        md.append("### Held stretches (controller/q.h): a bridging line kept from assembly to its crossing\n")
        md.append("| environment | strategy | robot-iterations held | stretches / run | ended by the cap / run |")
        md.append("| --- | --- | ---: | ---: | ---: |")
        md += held_md
        md.append("")
    if how_md:
        md.append("### How decisions ended: the MAB's group decisions (team.csv) and Q's advice requests\n")
        md.append("| environment | strategy | group decisions / run | agreed | forced (round cap) | decided alone | "
                  "followers' fallbacks / run | open at the end / run | advice requests / run | "
                  "requests with no answer | answers heard per request (all requests for the same state share them) |")
        md.append("| --- | --- | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: |")
        md += how_md
        md.append("")
    if share_md:
        md.append("### MAB with team reward averaging (§5.5.3): bandit updates learnt from a team average\n")
        md.append("| environment | strategy | robot-updates from a team average | teammates averaged, mean | "
                  "robot-updates / run |")
        md.append("| --- | --- | ---: | ---: | ---: |")
        md += share_md
        md.append("")
    # Table 7.2: heuristic use of the learners, against the thesis's rows.
    from scipy import stats as sps
    md.append("### Heuristic use (Table 7.2's form): percent of robot-iterations\n")
    md.append("| environment, strategy | " + " | ".join(f"H{i} {h}" for i, h in enumerate(TABLE_7_2_ORDER)) +
              " | Spearman ρ with the thesis's row |")
    md.append("| --- |" + " ---: |" * (len(TABLE_7_2_ORDER) + 1))
    for c in conds:
        if not c["runs"] or c["strategy"] not in ("Q", "Q + advising", "MAB", "MAB + sharing", "DQN"):
            continue
        u = np.mean([r["usage"] for r in c["runs"]], axis=0)
        key = (c["env"].split()[0], "MAB" if c["strategy"].startswith("MAB") else
               "DQN" if c["strategy"] == "DQN" else "Q")
        ref_row = TABLE_7_2.get(key)
        rho = sps.spearmanr(u, ref_row).statistic if ref_row else math.nan
        md.append(f"| {c['env']}, {c['strategy']} | " + " | ".join(f"{v:.1f}" for v in u) + f" | {fmt(rho)} |")
        if ref_row and c["strategy"] in ("Q", "MAB", "DQN"):
            md.append(f"| *thesis: {key[0]}, {key[1]} HH* | " + " | ".join(f"{v:.1f}" for v in ref_row) + " | |")
    md.append("")
    (a.into / "tables.md").write_text("\n".join(md) + "\n", encoding="utf-8")
    with open(a.into / "tables.csv", "w", newline="", encoding="utf-8") as f:
        csv.writer(f).writerows(csv_rows)
    print("\n".join(md))
    return 0


if __name__ == "__main__":
    sys.exit(main())

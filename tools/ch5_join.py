#!/usr/bin/env python3
"""§7.2.2 of the thesis: new robots joining a learned swarm.

For each seed k: five robots learn on the chapter-5 empty surface (40 m)
with `q` for LEARN_S iterations and save their policies (--save-policy);
then ten robots run JOIN_S iterations, robots 1-5 loading those policies
(--load-policy DIR:1-5, "experienced") or not ("new"), with `q` or
`q:advise`. The measure is what robots 6-10 (new in every condition) do:
the area they clean (ground truth), their mean local reward and how many of
the states they met they met alone (without advice). Each condition is
tested against "Q + advising, experienced" (two-sided Mann-Whitney U, Holm
over the table's tests, Vargha-Delaney A). Falls are counted per run.

    /usr/bin/python3 tools/ch5_join.py --seeds 30 --out runs/ch5_join --into docs/ch5

Runs already complete in --out are kept (rerunning resumes). Writes
INTO/join.md and INTO/join.csv.
"""
import argparse
import csv
import json
import subprocess
import sys
from concurrent.futures import ThreadPoolExecutor
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parent / "campaign"))
from swarmhh_campaign import stats  # noqa: E402
from ch5_report import effect_a  # noqa: E402  (tools/, this script's folder)

ROOT = Path(__file__).resolve().parent.parent
SCENARIO = ROOT / "campaigns" / "scenarios" / "ch5_empty.toml"
LEARN_S, JOIN_S = 5880, 1200
CONDITIONS = [("Q + advising", "q:advise", True), ("Q + advising", "q:advise", False),
              ("Q", "q", True), ("Q", "q", False)]
REFERENCE = 0


def sim(exe, args):
    r = subprocess.run([str(exe)] + args + ["--quiet"], capture_output=True, text=True)
    if r.returncode != 0:
        raise RuntimeError(f"swarmhh-sim {' '.join(args)} failed ({r.returncode}): {r.stderr.strip()}")


def learn(exe, out, seed):
    run, pol = out / f"learn_{seed}", out / f"policies_{seed}"
    if not (run / "complete.json").exists():
        sim(exe, ["--scenario", str(SCENARIO), "--robots", "5", "--controller", "q", "--seconds", str(LEARN_S),
                  "--interval", "1", "--seed", str(seed), "--out", str(run), "--replace", "--image-px", "64",
                  "--save-policy", str(pol)])
    return pol


def join(exe, out, seed, ctrl, experienced, pol):
    run = out / f"join_{seed}_{ctrl.replace(':', '-')}_{'exp' if experienced else 'new'}"
    if not (run / "complete.json").exists():
        args = ["--scenario", str(SCENARIO), "--robots", "10", "--controller", ctrl, "--seconds", str(JOIN_S),
                "--interval", "1", "--seed", str(1000 + seed), "--out", str(run), "--replace", "--image-px", "64"]
        if experienced:
            args += ["--load-policy", f"{pol}:1-5"]
        sim(exe, args)
    t = json.loads((run / "metrics.json").read_text(encoding="utf-8"))["totals"]
    new = [r for r in t["robots"] if r["robot"] > 5]
    return {"cleaned": sum(r["cleaned_m2"] for r in new),
            "reward": float(np.mean([r["q"]["reward_mean"] for r in new])),
            "alone": sum(r["q"]["states_alone"] for r in new), "met": sum(r["q"]["states"] for r in new),
            "falls": int(t["falls"])}


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--seeds", type=int, default=30)
    ap.add_argument("--out", type=Path, required=True)
    ap.add_argument("--into", type=Path, required=True)
    ap.add_argument("--jobs", type=int, default=2)
    ap.add_argument("--simulator", type=Path, default=ROOT / "build" / "release" / "sim_host" / "swarmhh-sim")
    a = ap.parse_args(argv)
    if a.seeds < 2:
        ap.error("--seeds must be at least 2 (a test needs two runs per condition)")
    if not a.simulator.exists():
        ap.error(f"{a.simulator}: no such simulator (build the release preset, or give --simulator)")
    a.out.mkdir(parents=True, exist_ok=True)
    seeds = list(range(1, a.seeds + 1))
    with ThreadPoolExecutor(a.jobs) as ex:
        pols = dict(zip(seeds, ex.map(lambda s: learn(a.simulator, a.out, s), seeds)))
        jobs = [(s, c) for c in range(len(CONDITIONS)) for s in seeds]
        res = list(ex.map(lambda j: (j, join(a.simulator, a.out, j[0], CONDITIONS[j[1]][1], CONDITIONS[j[1]][2],
                                             pols[j[0]])), jobs))
    by = {c: [r for (s, cc), r in res if cc == c] for c in range(len(CONDITIONS))}
    ref = np.array([r["cleaned"] for r in by[REFERENCE]])
    raw = [None if c == REFERENCE else stats.mann_whitney(np.array([r["cleaned"] for r in by[c]]), ref)
           for c in range(len(CONDITIONS))]
    adj = stats.holm([m.p if m else None for m in raw])
    md = [f"| strategy | robots 1-5 | cleaned by robots 6-10 [m²] | p vs Q + advising, experienced (raw / Holm), A "
          f"| their mean r_u | states met alone / met | falls / run |",
          "| --- | --- | ---: | --- | ---: | ---: | ---: |"]
    rows = [["strategy", "robots_1_5", "runs", "cleaned_mean", "cleaned_sd", "p", "p_holm", "A", "reward_mean",
             "states_alone", "states_met", "falls_per_run"]]
    for c, (name, _, exp) in enumerate(CONDITIONS):
        x = np.array([r["cleaned"] for r in by[c]])
        m = raw[c]
        cell = "reference" if m is None else f"{m.p:.4f} / {adj[c]:.4f}, A {effect_a(x, ref):.2f}"
        alone, met = sum(r["alone"] for r in by[c]), sum(r["met"] for r in by[c])
        rew = float(np.mean([r["reward"] for r in by[c]]))
        falls = float(np.mean([r["falls"] for r in by[c]]))
        md.append(f"| {name} | {'experienced' if exp else 'new'} | {x.mean():.1f} ± {x.std(ddof=1):.1f} | {cell} "
                  f"| {rew:.2f} | {alone} / {met} | {falls:.2f} |")
        rows.append([name, "experienced" if exp else "new", len(x), x.mean(), x.std(ddof=1),
                     None if m is None else m.p, adj[c], None if m is None else effect_a(x, ref), rew, alone, met,
                     falls])
    a.into.mkdir(parents=True, exist_ok=True)
    head = (f"{a.seeds} runs per condition: 5 robots learn {LEARN_S} iterations (seed k), then 10 robots run "
            f"{JOIN_S} iterations (seed 1000 + k).\n")
    (a.into / "join.md").write_text(head + "\n" + "\n".join(md) + "\n", encoding="utf-8")
    with open(a.into / "join.csv", "w", newline="", encoding="utf-8") as f:
        csv.writer(f).writerows(rows)
    print(head + "\n".join(md))
    return 0


if __name__ == "__main__":
    sys.exit(main())

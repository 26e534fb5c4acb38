#!/usr/bin/env python3
"""Does the MAB learner follow the single-heuristic baseline?

Runs, with the built simulator, every heuristic of Table 7.1 alone (the
baseline) and each learner / control, on each environment, 5 robots, and
prints per environment and controller: Spearman's rho between the heuristics'
usage over intervals 26-50 (robot-intervals) and each of two yardsticks, the
yardstick's top three's share of that usage, the two bridging heuristics'
share, the team's cleaned area against the best single heuristic's, and falls.

The two yardsticks:
  alone     each heuristic run alone for the whole run (the single-heuristic
            baseline): the team's area over the run.
  in-seq    each heuristic inside a random sequence: the mean area a robot
            cleans in an interval of intervals 26-50 in which it ran that
            heuristic, over the Simple-Random-with-voting runs (the whole group
            runs one heuristic per interval, as under a learner, and the
            sequence is random, so no heuristic is favoured by what ran before
            it). This is what a learner paid per interval can see.
Beside them: "T7.1 rho", Spearman's rho of usage against the thesis's Table
7.1 row for the environment (nine heuristics; empty, obstacles, gaps,
gaps_obstacles); "locked", the runs that spent >= 90 % of intervals 26-50 on
one heuristic; "of best", the team's area against the best single heuristic's
over the seeds both have (paired: 1..--baseline-seeds, same layouts).
A third line per environment splits the in-seq yardstick by whether the
heuristic followed itself (a learner that repeats a heuristic sees the
"after itself" payoff far more often than SR + voting does).
Runs already in --out are reused, so a second call only reports.

  tools/mab_usage.py --out runs/mab_usage --seeds 20 --baseline-seeds 3

Uniform usage gives a top-three share of 33 % and a bridging share of 22 %.
"""
import argparse
import csv
import os
import statistics
import subprocess
import sys
from concurrent.futures import ThreadPoolExecutor

from scipy.stats import spearmanr

HEURISTICS = ["bridging_h", "sweeping", "exploring", "flocking", "circling",
              "raster_h", "raster_v", "neighbourhood", "bridging_v"]
CONTROLLERS = ["mab:rw:vote:9", "mab:gr:maxsum:9", "mab:sr:vote:9", "random:9",
               "mab:rw:vote:9:readings=v2", "mab:gr:maxsum:9:readings=v2",
               "mab:rw:vote:9:readings=v1:reward=gps", "mab:gr:maxsum:9:readings=v1:reward=gps"]
SECOND_HALF_FROM = 25  # interval index: intervals 26-50
# Table 7.1 (nine heuristics), % of use, in HEURISTICS order (H0..H8).
TABLE_7_1 = {
    "empty": [1.47, 3.20, 28.80, 16.67, 4.27, 1.60, 1.20, 41.33, 1.47],
    "obstacles": [1.87, 1.87, 26.00, 18.93, 6.53, 2.13, 2.13, 38.93, 1.60],
    "gaps": [5.60, 2.67, 34.00, 14.53, 11.07, 1.33, 1.47, 26.40, 2.93],
    "gaps_obstacles": [5.33, 2.27, 29.73, 12.67, 17.47, 2.40, 1.60, 25.73, 2.80],
}
LOCKED = 0.9  # a run "locked" on one heuristic: this share of intervals 26-50 or more
SEQUENCE = "mab:sr:vote:9"  # the in-sequence yardstick's runs


def run(sim, scenario, controller, seed, seconds, out):
    if os.path.exists(os.path.join(out, "metrics.csv")):
        return
    subprocess.run([sim, "--scenario", scenario, "--controller", controller, "--seed", str(seed),
                    "--seconds", str(seconds), "--robots", "5", "--quiet", "--image-px", "100",
                    "--out", out], check=True, stdout=subprocess.DEVNULL)


def rows(path):
    with open(os.path.join(path, "metrics.csv"), newline="") as f:
        return list(csv.DictReader(f))


def folder(out, scenario, controller, seed):
    return os.path.join(out, scenario, controller.replace(":", "_").replace("=", "-"), str(seed))


def run_all(sim, out, scenarios, controllers, seeds, baseline_seeds, seconds, jobs):
    """Every run the measurement needs that is not in `out` yet."""
    work = []
    for s in scenarios:
        work += [(s, "fixed:" + h, k) for h in HEURISTICS for k in range(1, baseline_seeds + 1)]
        work += [(s, c, k) for c in dict.fromkeys(list(controllers) + [SEQUENCE]) for k in range(1, seeds + 1)]
    with ThreadPoolExecutor(jobs) as pool:
        for f in [pool.submit(run, sim, s, c, k, seconds, folder(out, s, c, k)) for s, c, k in work]:
            f.result()


def team_area(out, scenario, controller, seeds):
    """The team's m² over each run, seeds 1..seeds."""
    return [sum(float(r["cleaned_m2"]) for r in rows(folder(out, scenario, controller, k)))
            for k in range(1, seeds + 1)]


def yardsticks(out, scenario, seeds, baseline_seeds):
    """(alone, inseq): per heuristic, the team's area over a run alone, and the
    mean m² per robot-interval in intervals 26-50 of the SR + voting runs."""
    alone = {h: statistics.mean(team_area(out, scenario, "fixed:" + h, baseline_seeds)) for h in HEURISTICS}
    cells = {h: [] for h in HEURISTICS}
    for k in range(1, seeds + 1):
        for r in rows(folder(out, scenario, SEQUENCE, k)):
            if int(r["interval"]) >= SECOND_HALF_FROM and r["heuristic"] in cells:
                cells[r["heuristic"]].append(float(r["cleaned_m2"]))
    inseq = {h: statistics.mean(v) if v else 0.0 for h, v in cells.items()}
    return alone, inseq


def repeat_split(out, scenario, seeds):
    """Per heuristic, the in-seq yardstick's mean m² per robot-interval (26-50)
    after another heuristic and after itself: ({h: m²}, {h: m²}, {h: n after itself})."""
    other = {h: [] for h in HEURISTICS}
    same = {h: [] for h in HEURISTICS}
    for k in range(1, seeds + 1):
        prev = {}
        for r in rows(folder(out, scenario, SEQUENCE, k)):
            h = r["heuristic"]
            if int(r["interval"]) >= SECOND_HALF_FROM and h in other:
                (same if prev.get(r["robot"]) == h else other)[h].append(float(r["cleaned_m2"]))
            prev[r["robot"]] = h
    mean = lambda v: statistics.mean(v) if v else float("nan")
    return ({h: mean(other[h]) for h in HEURISTICS}, {h: mean(same[h]) for h in HEURISTICS},
            {h: len(same[h]) for h in HEURISTICS})


def usage(out, scenario, controller, seeds):
    """(share per heuristic over intervals 26-50, team m² per run, falls per run,
    runs locked on one heuristic)."""
    use = {h: 0 for h in HEURISTICS}
    team, falls, locked = [], [], 0
    for k in range(1, seeds + 1):
        rs = rows(folder(out, scenario, controller, k))
        team.append(sum(float(r["cleaned_m2"]) for r in rs))
        last = max(int(r["interval"]) for r in rs)
        falls.append(sum(1 for r in rs if int(r["interval"]) == last and r["fallen"] in ("1", "true")))
        mine = {h: 0 for h in HEURISTICS}
        for r in rs:
            if int(r["interval"]) >= SECOND_HALF_FROM and r["heuristic"] in use:
                use[r["heuristic"]] += 1
                mine[r["heuristic"]] += 1
        if sum(mine.values()) and max(mine.values()) >= LOCKED * sum(mine.values()):
            locked += 1
    n = sum(use.values())
    return {h: use[h] / n for h in HEURISTICS}, team, falls, locked


def follows(share, yardstick):
    """(Spearman rho of usage against the yardstick, the yardstick's top three's share)."""
    order = sorted(HEURISTICS, key=lambda h: -yardstick[h])
    rho = spearmanr([yardstick[h] for h in HEURISTICS], [share[h] for h in HEURISTICS]).statistic
    return rho, sum(share[h] for h in order[:3])


def bridging(share):
    return share["bridging_h"] + share["bridging_v"]


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--sim", default="build/release/sim_host/swarmhh-sim")
    ap.add_argument("--out", required=True, help="folder for the runs (reused)")
    ap.add_argument("--scenarios", default="obstacles,empty")
    ap.add_argument("--controllers", default=",".join(CONTROLLERS), help="comma list; ';' inside none")
    ap.add_argument("--seeds", type=int, default=20)
    ap.add_argument("--baseline-seeds", type=int, default=3)
    ap.add_argument("--seconds", type=float, default=2000.0)
    ap.add_argument("--jobs", type=int, default=2)
    a = ap.parse_args()
    if not os.access(a.sim, os.X_OK):
        sys.exit(f"mab_usage: no simulator at {a.sim} (build the release preset, or pass --sim)")
    scenarios = a.scenarios.split(",")
    controllers = a.controllers.split(",")
    run_all(a.sim, a.out, scenarios, controllers, a.seeds, a.baseline_seeds, a.seconds, a.jobs)
    for s in scenarios:
        alone, inseq = yardsticks(a.out, s, a.seeds, a.baseline_seeds)
        best = max(alone.values())  # the best heuristic's mean over seeds 1..baseline_seeds
        print(f"{s}: alone: team area over {a.seconds:.0f} s [m²], {a.baseline_seeds} seeds: "
              + ", ".join(f"{h} {alone[h]:.0f}" for h in sorted(HEURISTICS, key=lambda h: -alone[h])))
        print(f"{s}: in-seq: m² per robot-interval, intervals 26-50 of {SEQUENCE}, {a.seeds} seeds: "
              + ", ".join(f"{h} {inseq[h]:.2f}" for h in sorted(HEURISTICS, key=lambda h: -inseq[h])))
        other, same, n_same = repeat_split(a.out, s, a.seeds)
        print(f"{s}: in-seq after another / after itself (n): " + ", ".join(
            f"{h} {other[h]:.2f}/{same[h]:.2f} ({n_same[h]})" for h in sorted(HEURISTICS, key=lambda h: -inseq[h])))
        seeds_best = min(a.seeds, a.baseline_seeds)
        print(f"  {'controller':40s} {'rho':>5s} {'top-3':>6s} {'rho':>5s} {'top-3':>6s} {'bridging':>8s} "
              f"{'T7.1':>5s} {'locked':>6s} {'team m²':>8s} {'of best':>7s} {'falls/run':>9s}  usage %")
        print(f"  {'':40s} {'alone':>12s} {'in-seq':>12s} {'':8s} {'rho':>5s} {'':6s} {'':8s} "
              f"{'paired':>7s} {'':9s}  ({', '.join(HEURISTICS)})")
        for c in controllers:
            share, team, falls, locked = usage(a.out, s, c, a.seeds)
            rho_a, top3_a = follows(share, alone)
            rho_s, top3_s = follows(share, inseq)
            t71 = (f"{spearmanr(TABLE_7_1[s], [share[h] for h in HEURISTICS]).statistic:5.2f}"
                   if s in TABLE_7_1 else f"{'-':>5s}")
            paired = statistics.mean(team[:seeds_best]) / best
            print(f"  {c:40s} {rho_a:5.2f} {top3_a * 100:5.1f}% {rho_s:5.2f} {top3_s * 100:5.1f}% "
                  f"{bridging(share) * 100:7.1f}% {t71} {locked:3d}/{a.seeds:<2d} {statistics.mean(team):8.1f} "
                  f"{paired * 100:6.1f}% {statistics.mean(falls):9.2f}  "
                  + " ".join(f"{share[h] * 100:.0f}" for h in HEURISTICS))


if __name__ == "__main__":
    main()

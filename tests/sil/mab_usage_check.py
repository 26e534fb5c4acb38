#!/usr/bin/env python3
"""SIL check: on `obstacles` the MAB swarm's usage over
intervals 26-50 follows what the heuristics pay, for both defaults (RW +
voting, GR + MAX-SUM), and Simple Random with voting — the same swarm without
learning — does not.

What the heuristics pay is measured in the same call, from the simulator, by
tools/mab_usage.py's two yardsticks: each heuristic alone over the whole run,
and each heuristic inside a random group sequence (the SR + voting runs: the
m² a robot cleans in an interval of intervals 26-50 in which it ran it). Per
learner, over SEEDS seeds of 2000 s, 5 robots:
  - Spearman's rho of usage against the in-sequence yardstick >= 0.4 (six of
    the nine heuristics pay within 0.39-0.45 m² per interval of each other
    there, so their order among themselves is noise; rho is carried by the
    top three against the rest, which the next bound measures directly);
  - the in-sequence yardstick's top three take >= 50 % of robot-intervals
    (uniform: 33 %);
  - the two bridging heuristics <= 10 % (uniform: 22 %);
  - the three heuristics the alone yardstick ranks last <= 20 % (uniform:
    33 %).
The control must miss the middle two by far (top three < 42 %, bridging >
15 %), so the check tells learning from no learning. (The v2 readings fail
it on bridging over the same 10 seeds: 17.6 % under RW + voting, 11.6 % under
GR + MAX-SUM.)

  tests/sil/mab_usage_check.py build/release/sim_host/swarmhh-sim [--out DIR]
"""
import argparse
import os
import sys
import tempfile

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "tools"))
import mab_usage as mu  # noqa: E402

SCENARIO = "obstacles"
LEARNERS = ["mab:rw:vote:9", "mab:gr:maxsum:9"]
SEEDS = 10
BASELINE_SEEDS = 1


def check(out, sim):
    mu.run_all(sim, out, [SCENARIO], LEARNERS, SEEDS, BASELINE_SEEDS, 2000.0, 2)
    alone, inseq = mu.yardsticks(out, SCENARIO, SEEDS, BASELINE_SEEDS)
    last3 = sorted(mu.HEURISTICS, key=lambda h: alone[h])[:3]
    print("in-seq m² per robot-interval: " + ", ".join(
        f"{h} {inseq[h]:.2f}" for h in sorted(mu.HEURISTICS, key=lambda h: -inseq[h])))
    print("alone, last three: " + ", ".join(f"{h} {alone[h]:.0f} m²" for h in last3))
    failures = []
    for c in LEARNERS + [mu.SEQUENCE]:
        share, _, _, _ = mu.usage(out, SCENARIO, c, SEEDS)
        rho, top3 = mu.follows(share, inseq)
        br = mu.bridging(share)
        low = sum(share[h] for h in last3)
        print(f"{c:20s} rho {rho:5.2f}  in-seq top-3 {top3 * 100:5.1f} %  bridging {br * 100:5.1f} %  "
              f"alone's last three {low * 100:5.1f} %")
        if c == mu.SEQUENCE:
            if not (top3 < 0.42 and br > 0.15):
                failures.append(f"{c}: the control looks like learning (top-3 {top3:.3f}, bridging {br:.3f})")
            continue
        for ok, what in ((rho >= 0.4, f"rho {rho:.2f} < 0.4"), (top3 >= 0.5, f"top-3 {top3:.3f} < 0.5"),
                         (br <= 0.10, f"bridging {br:.3f} > 0.10"), (low <= 0.20, f"last three {low:.3f} > 0.20")):
            if not ok:
                failures.append(f"{c}: {what}")
    return failures


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("sim")
    ap.add_argument("--out", help="folder for the runs (reused); default a temporary one")
    a = ap.parse_args()
    if a.out:
        failures = check(a.out, a.sim)
    else:
        with tempfile.TemporaryDirectory() as out:
            failures = check(out, a.sim)
    for f in failures:
        print("FAIL " + f)
    sys.exit(1 if failures else 0)


if __name__ == "__main__":
    main()

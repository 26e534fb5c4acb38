"""Independent tabular Q over heuristics in pure Python, through swarmhh.parallel_env,
beside the firmware's own `q` controller (q:alone: no teams, so like for like) run by swarmhh-sim.
Run: .venv/bin/python3 examples/python/q_over_heuristics.py [--seconds S] [--plot FILE.png]"""
import argparse, csv, subprocess, tempfile
from collections import defaultdict
from pathlib import Path

import numpy as np
import swarmhh

ROOT = Path(__file__).resolve().parents[2]
ap = argparse.ArgumentParser()
ap.add_argument("--scenario", default="obstacles"); ap.add_argument("--robots", type=int, default=5)
ap.add_argument("--seconds", type=int, default=1800); ap.add_argument("--seed", type=int, default=1)
ap.add_argument("--window", type=int, default=150, help="seconds per point of the curve")
ap.add_argument("--plot", help="write the curves to this PNG"); args = ap.parse_args()

# Table 5.2: alpha 0.01, gamma 0.7, epsilon 0.5 x0.8 every 200 iterations; Q0 = 20 (controller/q.h).
ALPHA, GAMMA, EPS0, DECAY, EVERY, Q0 = 0.01, 0.7, 0.5, 0.8, 200, 20.0
env = swarmhh.parallel_env(scenario=args.scenario, robots=args.robots, seed=args.seed, seconds=args.seconds)
n = env.action_space(env.possible_agents[0]).n
Q = {a: defaultdict(lambda: np.full(n, Q0)) for a in env.possible_agents}
rng = np.random.default_rng(args.seed)
key = lambda o: int(o @ (1 << np.arange(13)))  # the 13 bits back into the firmware's packed state
obs, _ = env.reset(seed=args.seed)
state = {a: key(o) for a, o in obs.items()}
curve, t = defaultdict(list), 1
while env.agents:
    eps = EPS0 * DECAY ** (t // EVERY)
    act = {a: int(rng.integers(n)) if rng.random() < eps else int(np.argmax(Q[a][state[a]])) for a in env.agents}
    obs, rew, term, trunc, info = env.step(act)
    t += 1  # the iteration just ended at t s
    for a, r in rew.items():
        s2 = key(obs[a])
        q = Q[a][state[a]]
        q[act[a]] += ALPHA * (r + GAMMA * Q[a][s2].max() - q[act[a]])  # Eq. 5.6 (alone: r = r_u)
        state[a] = s2
        curve[(t - 1) // args.window].append(r)

# The firmware's q over the same set, scenario, robots and seed, through the CLI.
with tempfile.TemporaryDirectory() as tmp:
    subprocess.run([str(ROOT / "build/release/sim_host/swarmhh-sim"), "--scenario", args.scenario, "--robots",
                    str(args.robots), "--controller", "q:8:alone", "--seconds", str(args.seconds), "--seed",
                    str(args.seed), "--quiet", "--out", f"{tmp}/q"], check=True)
    fw = defaultdict(list)
    for row in csv.DictReader(open(f"{tmp}/q/metrics.csv")):
        fw[(round(float(row["end_s"])) - 1) // args.window].append(float(row["reward"]) / 0.01)  # f [m/s] -> percent

print(f"team cleaned: {next(iter(info.values()))['team_cleaned_m2']:.1f} m² (python Q)")
print(f"mean reward per robot and iteration (Eq. 5.3, percent units), {args.window} s windows")
print(f"{'until [s]':>9} {'python Q':>9} {'firmware q':>10}")
rows = [(k, np.mean(curve[k]), np.mean(fw[k])) for k in sorted(set(curve) & set(fw))]
for k, p, f in rows:
    print(f"{min((k + 1) * args.window, args.seconds):9d} {p:9.2f} {f:10.2f}")
if args.plot:
    import matplotlib; matplotlib.use("Agg"); import matplotlib.pyplot as plt
    x = [min((k + 1) * args.window, args.seconds) for k, _, _ in rows]
    plt.plot(x, [p for _, p, _ in rows], label="Python tabular Q via parallel_env")
    plt.plot(x, [f for _, _, f in rows], label="firmware q:8:alone via swarmhh-sim")
    plt.xlabel("simulated time [s]"); plt.ylabel("mean r_u per robot-iteration [%]"); plt.legend()
    plt.title(f"{args.scenario}, {args.robots} robots, seed {args.seed}"); plt.savefig(args.plot, dpi=100)

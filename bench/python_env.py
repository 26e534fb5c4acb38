"""Steps per second through Python (swarmhh.parallel_env) against the CLI for the same run.

The run: SCENARIO with N robots, seed 1, every robot on the host controller's choice 0 for
SECONDS (`host:8` in swarmhh-sim, whose robots get no host choice and keep choice 0; every
action 0 through the env): the same run, which the bench checks (the team's cleaned area
agrees). Three timings, wall clock on one core:
  cli     swarmhh-sim --controller host:8 ... --out DIR (process start and its outputs included)
  core    swarmhh._core.Run.advance() per iteration, no PettingZoo layer
  env     parallel_env step() per iteration (observations, rewards, infos as dicts)
A step is one 1 s iteration of the whole team. Prints figures, never judges them.
Run: .venv/bin/python3 bench/python_env.py [SCENARIO N SECONDS]
"""
import json, subprocess, sys, tempfile, time
from pathlib import Path

import swarmhh
from swarmhh import _core

ROOT = Path(__file__).resolve().parents[1]
scenario, robots, seconds = (sys.argv[1], int(sys.argv[2]), int(sys.argv[3])) if len(sys.argv) > 3 else ("obstacles", 5, 2000)

with tempfile.TemporaryDirectory() as tmp:
    t0 = time.perf_counter()
    subprocess.run([str(ROOT / "build/release/sim_host/swarmhh-sim"), "--scenario", scenario, "--robots", str(robots),
                    "--controller", "host:8", "--seconds", str(seconds), "--seed", "1", "--quiet",
                    "--out", f"{tmp}/run"], check=True, stdout=subprocess.DEVNULL)
    cli_s = time.perf_counter() - t0
    cli_cleaned = json.load(open(f"{tmp}/run/metrics.json"))["totals"]["team_cleaned_m2"]

t0 = time.perf_counter()
run = _core.Run(scenario, robots, "host:8", 1, float(seconds))
steps = 0
while run.ticks < run.total_ticks:
    run.advance()
    steps += 1
core_s = time.perf_counter() - t0
core_cleaned = run.team_cleaned_m2

t0 = time.perf_counter()
env = swarmhh.parallel_env(scenario=scenario, robots=robots, seed=1, seconds=seconds)
env.reset()
env_steps = 1
while env.agents:
    _, _, _, _, infos = env.step({a: 0 for a in env.agents})
    env_steps += 1
env_s = time.perf_counter() - t0
env_cleaned = env._run.team_cleaned_m2

print(f"{scenario}, {robots} robots, {seconds} s simulated, seed 1, every robot on choice 0 ({env.choices[0]})")
print(f"same run: team cleaned {cli_cleaned:.4f} m² (cli), {core_cleaned:.4f} (core), {env_cleaned:.4f} (env)")
print(f"{'':6} {'wall [s]':>9} {'steps/s':>9} {'robot-steps/s':>14} {'x cli':>6}")
for name, wall, n in (("cli", cli_s, seconds), ("core", core_s, steps), ("env", env_s, env_steps)):
    print(f"{name:6} {wall:9.3f} {n / wall:9.0f} {robots * n / wall:14.0f} {cli_s / wall:6.2f}")

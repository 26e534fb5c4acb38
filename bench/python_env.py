"""Steps per second through Python (swarmhh.parallel_env) against the CLI for the same run.

The run: SCENARIO with N robots, seed 1, every robot on the host controller with the set
{exploring} for SECONDS (`host:exploring` in swarmhh-sim, whose robots get no host choice and
keep choice 0; action 0 every step through the env): the same run, which the bench checks
(the team's cleaned area agrees). Three timings, wall clock on one core, best of REPEAT:
  cli     swarmhh-sim --controller host:exploring --seconds SECONDS+0.05 ... --out DIR (process
          start and every output file included: metrics, telemetry log, final picture); the
          env's run is one 50 ms tick longer than SECONDS (the tick in which the firmware
          reports the last iteration), so the CLI runs that too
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
REPEAT = 3
SPEC = "host:exploring"


def timed(fn):
    t0 = time.perf_counter()
    out = fn()
    return time.perf_counter() - t0, out


def cli():
    with tempfile.TemporaryDirectory() as tmp:
        subprocess.run([str(ROOT / "build/release/sim_host/swarmhh-sim"), "--scenario", scenario, "--robots",
                        str(robots), "--controller", SPEC, "--seconds", str(seconds + 0.05), "--seed", "1", "--quiet",
                        "--out", f"{tmp}/run"], check=True, stdout=subprocess.DEVNULL)
        return json.load(open(f"{tmp}/run/metrics.json"))["totals"]["team_cleaned_m2"], seconds


def core():
    run = _core.Run(scenario, robots, SPEC, 1, float(seconds))
    steps = 0
    while run.ticks < run.total_ticks:
        run.advance()
        steps += 1
    return run.team_cleaned_m2, steps


def env():
    e = swarmhh.parallel_env(scenario=scenario, robots=robots, seed=1, seconds=seconds, heuristics="exploring")
    e.reset()
    steps = 1
    while e.agents:
        e.step({a: 0 for a in e.agents})
        steps += 1
    return e._run.team_cleaned_m2, steps


# Interleaved (cli, core, env, cli, ...), so a change in the machine's load falls on all three.
cases = (("cli", cli), ("core", core), ("env", env))
runs = {name: [] for name, _ in cases}
for _ in range(REPEAT):
    for name, fn in cases:
        runs[name].append(timed(fn))
results = [(name, *min(runs[name], key=lambda r: r[0])) for name, _ in cases]
cli_s = results[0][1]
print(f"{scenario}, {robots} robots, {seconds} s simulated, seed 1, {SPEC} (every robot exploring), best of {REPEAT}")
print("same run: team cleaned " + ", ".join(f"{c:.4f} m² ({n})" for n, _, (c, _) in results))
print("a step: one 1 s iteration of the team (20 control ticks per robot)")
print(f"{'':6} {'wall [s]':>9} {'steps/s':>9} {'robot-iterations/s':>19} {'x cli':>6}")
for name, wall, (_, n) in results:
    print(f"{name:6} {wall:9.3f} {n / wall:9.0f} {robots * n / wall:19.0f} {cli_s / wall:6.2f}")


"""What the env's observations, rewards, infos and picture hold."""
import numpy as np

import swarmhh


def test_observations_are_table_5_1_bits_and_rewards_eq_5_3_percent():
    env = swarmhh.parallel_env(scenario="empty", robots=3, seed=1, seconds=30)
    assert len(env.choices) == 8 and env.choices[0] == "bridging_h"  # Table 7.2's set, the q default
    explore = env.choices.index("exploring")
    obs, infos = env.reset()
    assert set(obs) == set(env.possible_agents)
    for o in obs.values():
        assert o.shape == (13,) and set(np.unique(o)) <= {0, 1}
        assert env.observation_space("robot_1").contains(o)
    total = {a: 0.0 for a in env.agents}
    for _ in range(10):
        obs, rew, term, trunc, infos = env.step({a: explore for a in env.agents})
        for a, r in rew.items():
            assert 0.0 <= r <= 50.0  # percent units: 0-50 per 1 s iteration (README)
            total[a] += r
    assert all(t > 0 for t in total.values())  # on fresh dirt every robot earns
    i = infos["robot_1"]
    assert i["heuristic"] == "exploring" and i["ran"] == explore
    assert i["team_size"] == 3 and i["falls"] == 0 and not i["fallen"]
    assert abs(i["time_s"] - 11.0) < 0.06  # reset's iteration and ten steps of 1 s


def test_the_host_choice_is_the_heuristic_that_runs():
    env = swarmhh.parallel_env(scenario="empty", robots=2, seed=1, seconds=30)
    env.reset()
    for k in (3, 5):
        _, _, _, _, infos = env.step({a: k for a in env.agents})
        for i in infos.values():
            assert i["heuristic"] == env.choices[k] and i["ran"] == k


def test_render_is_the_cleaning_map_as_rgb():
    env = swarmhh.parallel_env(scenario="empty", robots=2, seed=1, seconds=30, render_px=200)
    env.reset()
    before = env.render()
    for _ in range(15):
        env.step({a: 1 for a in env.agents})
    after = env.render()
    assert before.dtype == np.uint8 and before.ndim == 3 and before.shape[2] == 3
    assert before.shape == after.shape and before.shape[1] >= 200
    assert np.count_nonzero(np.any(before != after, axis=2)) > 100  # the robots cleaned and moved


def test_the_envs_run_is_the_clis_run(tmp_path):
    """swarmhh-sim --controller host:exploring (no host choice: choice 0 throughout) and the env
    with action 0 are the same run (the env's is one tick longer than its seconds, so the CLI's
    is asked for 30.05 s): the same area cleaned, and each robot's reward per iteration is the
    CLI's metrics.csv reward (Eq. 3.4's f [m/s]) in percent units (Eq. 5.3), the last one too."""
    import csv
    import json
    import subprocess
    from pathlib import Path
    root = Path(__file__).resolve().parents[2]
    subprocess.run([str(root / "build/release/sim_host/swarmhh-sim"), "--scenario", "obstacles", "--robots", "3",
                    "--controller", "host:exploring", "--seconds", "30.05", "--seed", "4", "--quiet",
                    "--out", str(tmp_path / "run")], check=True, stdout=subprocess.DEVNULL)
    cli = {(int(r["interval"]), int(r["robot"])): float(r["reward"])
           for r in csv.DictReader(open(tmp_path / "run" / "metrics.csv"))}
    env = swarmhh.parallel_env(scenario="obstacles", robots=3, seed=4, seconds=30, heuristics="exploring")
    env.reset()
    k = 1  # reset ran interval 0
    while env.agents:
        _, rew, _, _, infos = env.step({a: 0 for a in env.agents})
        for a, r in rew.items():
            assert abs(r - cli[(k, int(a.split("_")[1]))] / 0.01) < 1e-3, (k, a)
            assert abs(infos[a]["time_s"] - (k + 1)) < 1e-9  # a fresh report of this iteration
        k += 1
    assert k == 30
    total = json.load(open(tmp_path / "run" / "metrics.json"))["totals"]["team_cleaned_m2"]
    assert abs(infos["robot_1"]["team_cleaned_m2"] - total) < 1e-8 * total  # metrics.json keeps 9 digits


def test_a_step_can_be_the_mabs_t():
    env = swarmhh.parallel_env(scenario="empty", robots=2, seed=1, seconds=200, interval_s=40.0)
    _, infos = env.reset()
    assert abs(infos["robot_1"]["time_s"] - 40.0) < 1e-9
    steps = 0
    while env.agents:
        _, rew, _, _, infos = env.step({a: env.choices.index("exploring") for a in env.agents})
        steps += 1
        assert abs(infos["robot_1"]["time_s"] - 40.0 * (steps + 1)) < 1e-9
        assert all(0.0 < r <= 50.0 for r in rew.values())  # Eq. 5.3 over 40 s: still percent of V_max·D
    assert steps == 4

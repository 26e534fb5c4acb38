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

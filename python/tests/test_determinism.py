"""Seed determinism: the same seed and actions give the same observations,
rewards and infos; another seed gives other ones."""
import numpy as np

import swarmhh


def rollout(seed, level="heuristic", steps=25):
    env = swarmhh.parallel_env(scenario="obstacles", robots=4, level=level, seed=seed, seconds=60)
    obs, _ = env.reset()
    trace = [{a: o.tolist() for a, o in obs.items()}]
    rng = np.random.default_rng(7)  # the actions: the same sequence for every rollout
    n = env.action_space(env.possible_agents[0]).n
    for _ in range(steps):
        actions = {a: int(rng.integers(n)) for a in env.possible_agents}
        obs, rew, term, trunc, infos = env.step({a: actions[a] for a in env.agents})
        trace.append(({a: o.tolist() for a, o in obs.items()}, rew,
                      {a: (i["heuristic"], i["ran"], i["time_s"]) for a, i in infos.items()}))
    frame = env.render()
    return trace, frame


def test_same_seed_same_observations_and_rewards():
    a, fa = rollout(5)
    b, fb = rollout(5)
    assert a == b
    assert np.array_equal(fa, fb)
    rewards = [r for step in a[1:] for r in step[1].values()]
    assert any(r > 0 for r in rewards)  # the robots cleaned: the rewards are not all zero


def test_same_seed_same_trace_at_the_action_level():
    assert rollout(2, level="action", steps=10)[0] == rollout(2, level="action", steps=10)[0]


def test_another_seed_another_trace():
    assert rollout(5, steps=10)[0] != rollout(6, steps=10)[0]

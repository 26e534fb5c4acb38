"""PettingZoo's own API test on swarmhh.parallel_env, both levels."""
import pytest
from pettingzoo.test import parallel_api_test

import swarmhh


@pytest.mark.parametrize("level", ["heuristic", "action"])
def test_parallel_api_test_passes(level):
    env = swarmhh.parallel_env(scenario="empty", robots=3, level=level, seed=3, seconds=40)
    parallel_api_test(env, num_cycles=60)


def test_a_robot_that_falls_leaves_the_agents():
    # gaps preset, gap avoidance (Alg. 5) off, every robot driving straight
    # at V_max (bin 6, "full", of Eq. 5.2): robots fall into the gaps.
    env = swarmhh.parallel_env(scenario="gaps", robots=5, level="action", seed=1, seconds=120,
                               gap_avoidance=False)
    env.reset()
    gone = []
    falls = 0
    for _ in range(119):
        obs, rew, term, trunc, infos = env.step({a: 6 for a in env.agents})
        for a, t in term.items():
            if t:
                gone.append(a)
                assert infos[a]["fallen"] and rew[a] == 0.0
        assert not set(gone) & set(env.agents)
        falls = max([falls] + [i["falls"] for i in infos.values()])
        if not env.agents:
            break
    assert gone, "no robot fell: the test drove none into a gap"
    assert len(gone) == falls

"""swarmhh: the hyper-heuristic swarm simulator from Python.

``swarmhh.parallel_env(...)`` is a PettingZoo ``ParallelEnv`` whose agents are
simulated robots running the real firmware (software in the loop); see
``swarmhh.env``. ``swarmhh._core`` is the simulator itself (pybind11).
"""
from swarmhh._core import scenario_presets  # noqa: F401
from swarmhh.env import SwarmParallelEnv, parallel_env  # noqa: F401

__all__ = ["parallel_env", "SwarmParallelEnv", "scenario_presets"]

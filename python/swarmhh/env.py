"""A PettingZoo ParallelEnv over the swarmhh simulator.

Every agent is one simulated robot running the firmware with its ``host``
controller (firmware/controller/host.h), which takes its choice from the
host through the HAL: the env hands each agent's action to its robot, and
the simulator steps one iteration, 1 s (the Q learners' iteration, §5.5.1).

* ``level="heuristic"``: an action is a heuristic's index in the set (default
  Table 7.2's eight, as for the firmware's ``q``); ``env.choices`` names them.
* ``level="action"``: an action is one of the Q-action baseline's 14 bins
  (Eq. 5.2, firmware/behaviours/action.h), as ``q:actions`` chooses among.

Observations are Table 5.1's 13 state bits (``MultiBinary(13)``, bit k of the
firmware's packed state at index k) as the firmware reported them at the
iteration's end; rewards are Eq. 5.3's r_u of what ran (Eq. 3.4's f in
percent units), per robot. Both come from each robot's own q_iteration
telemetry. A robot that falls into a gap, or fails, is terminated and leaves
``agents``; every agent is truncated when the run reaches ``seconds``.
``render()`` returns the cleaning map (the simulator's picture) as an RGB
array. The first observation is the state after one iteration of choice 0
(the robots' sensors and neighbour tables need an iteration to fill). The
simulation runs one control tick past ``seconds``: the firmware reports an
iteration in the tick after it ends.
"""
from __future__ import annotations

import functools

import numpy as np
from gymnasium import spaces
from pettingzoo import ParallelEnv

from swarmhh import _core

STATE_BITS = 13        # Table 5.1
LEVELS = ("heuristic", "action")


def _bits(state: int) -> np.ndarray:
    return np.array([(state >> k) & 1 for k in range(STATE_BITS)], dtype=np.int8)


class SwarmParallelEnv(ParallelEnv):
    metadata = {"name": "swarmhh_v0", "render_modes": ["rgb_array"], "is_parallelizable": True}

    def __init__(self, scenario: str = "empty", robots: int = 5, level: str = "heuristic",
                 seed: int | None = None, seconds: float = 600.0, heuristics: str = "8",
                 noise: bool = True, gap_avoidance: bool = True, interval_s: float = 0.0, render_mode: str | None = "rgb_array", render_px: int = 400):
        if level not in LEVELS:
            raise ValueError(f"level must be one of {LEVELS}, not {level!r}")
        if render_mode not in (None, "rgb_array"):
            raise ValueError("render_mode is 'rgb_array' or None")
        self.scenario, self.robots, self.level = scenario, int(robots), level
        self.seconds, self.noise, self.gap_avoidance = float(seconds), bool(noise), bool(gap_avoidance)
        self.interval_s = float(interval_s)  # one step [s]; 0: 1 s (§5.5.1); 40: the MAB's T (Table 4.2)
        self.render_mode, self.render_px = render_mode, int(render_px)
        self.controller = "host:actions" if level == "action" else f"host:{heuristics}"
        self._seed = 1 if seed is None else int(seed)
        self.possible_agents = [f"robot_{i + 1}" for i in range(self.robots)]
        self._index = {a: i for i, a in enumerate(self.possible_agents)}
        self.agents: list[str] = []
        self._run = None
        probe = self._make(0.1)
        self.choices = list(probe.choices)  # heuristic names, or the action bins' names
        self._n_actions = len(self.choices)

    def _make(self, seconds):
        return _core.Run(self.scenario, self.robots, self.controller, self._seed, seconds, self.noise,
                         self.gap_avoidance, self.interval_s)

    # Spaces: the same for every robot.
    @functools.lru_cache(maxsize=None)
    def observation_space(self, agent):
        return spaces.MultiBinary(STATE_BITS)

    @functools.lru_cache(maxsize=None)
    def action_space(self, agent):
        return spaces.Discrete(self._n_actions)

    def _info(self, i: int) -> dict:
        r = self._run
        h = r.heuristic(i)
        _, _, _, ran, _, t = r.iteration(i)
        return {"fallen": r.fallen(i), "failed": r.failed(i), "falls": r.falls,
                "team_size": sum(r.running(k) for k in range(self.robots)),
                "organism_size": r.organism_size(i),
                "heuristic": _core.heuristic_label(h) if h >= 0 else None,
                "ran": ran, "time_s": t, "cleaned_m2": r.cleaned_m2(i),
                "team_cleaned_m2": r.team_cleaned_m2}

    def reset(self, seed: int | None = None, options: dict | None = None):
        if seed is not None:
            self._seed = int(seed)
        self._run = self._make(self.seconds)
        for i in range(self.robots):
            self._run.set_choice(i, 0)
        self._run.advance()
        self.agents = [a for a in self.possible_agents if self._run.running(self._index[a])]
        obs = {a: _bits(self._run.iteration(self._index[a])[2]) for a in self.agents}
        return obs, {a: self._info(self._index[a]) for a in self.agents}

    def step(self, actions: dict):
        r = self._run
        for a in self.agents:
            if a in actions and actions[a] is not None:
                c = int(actions[a])
                if not 0 <= c < self._n_actions:
                    raise ValueError(f"{a}: action {c} is outside 0..{self._n_actions - 1}")
                r.set_choice(self._index[a], c)
        r.advance()
        end = r.ticks >= r.total_ticks
        obs, rew, term, trunc, infos = {}, {}, {}, {}, {}
        for a in self.agents:
            i = self._index[a]
            _, _, s_next, _, r_u, _ = r.iteration(i)
            obs[a] = _bits(s_next)
            out = not r.running(i)
            rew[a] = float(r_u) if not out else 0.0
            term[a] = out
            trunc[a] = end and not out
            infos[a] = self._info(i)
        self.agents = [a for a in self.agents if not (term[a] or trunc[a])]
        return obs, rew, term, trunc, infos

    def render(self):
        if self.render_mode is None or self._run is None:
            return None
        return self._run.render(self.render_px)

    def state(self) -> np.ndarray:
        """Every robot's 13 bits, robot order (zeros for one out of the run)."""
        rows = [(_bits(self._run.iteration(i)[2]) if self._run.running(i) else np.zeros(STATE_BITS, np.int8))
                for i in range(self.robots)]
        return np.stack(rows)

    def close(self):
        self._run = None


def parallel_env(scenario: str = "empty", robots: int = 5, level: str = "heuristic", seed: int | None = None,
                 **kwargs) -> SwarmParallelEnv:
    """A PettingZoo ParallelEnv over the simulator (see this module's doc)."""
    return SwarmParallelEnv(scenario=scenario, robots=robots, level=level, seed=seed, **kwargs)

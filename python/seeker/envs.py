"""Seeker's missions as Gymnasium-style environments (docs/python.md).

``SearchEnv`` follows Gymnasium's ``Env`` API: ``reset(*, seed=None, options=None) -> (obs, info)``,
``step(action) -> (obs, reward, terminated, truncated, info)``, ``observation_space``,
``action_space``, ``render()`` and ``close()``. ``VectorEnv`` steps N of them in C++ across
threads with Gymnasium's next-step autoreset. Both subclass Gymnasium's classes when Gymnasium
can be imported; nothing here needs it.
"""

from __future__ import annotations

import os
from typing import Any, Optional, Sequence

import numpy as np

from . import _seeker
from ._spaces import _gym, batch_box, make_box

_EnvBase = _gym.Env if _gym is not None else object
try:
    from gymnasium.vector import AutoresetMode as _AutoresetMode
    from gymnasium.vector import VectorEnv as _VectorBase

    _NEXT_STEP = _AutoresetMode.NEXT_STEP
except ImportError:  # pragma: no cover - depends on the machine
    _VectorBase = object
    _NEXT_STEP = "NextStep"

_SEED_LIMIT = 2**63


def _fresh_seed() -> int:
    return int(np.random.SeedSequence().entropy % _SEED_LIMIT)


def _check_seed(seed) -> int:
    if isinstance(seed, (bool, np.bool_)) or not isinstance(seed, (int, np.integer)):
        raise TypeError(f"a seed must be an int, not {type(seed).__name__}")
    if not 0 <= int(seed) < 2**64:
        raise ValueError(f"a seed must lie in 0 .. 2**64 - 1, not {seed}")
    return int(seed)


def _source(scenario):
    """A scenario argument as the engine takes it: a Scenario, RandomMissions or a path."""
    if isinstance(scenario, (_seeker.Scenario, _seeker.RandomMissions)):
        return scenario
    if isinstance(scenario, (str, os.PathLike)):
        return _seeker.load(scenario)
    raise TypeError(
        "a mission must be a seeker.Scenario, seeker.RandomMissions or a scenario file's path, "
        f"not {type(scenario).__name__}"
    )


class SearchEnv(_EnvBase):
    """One Seeker mission as a Gymnasium environment.

    scenario: a ``seeker.Scenario``, a scenario file's path, or ``seeker.RandomMissions(...)``
    (a new random training mission every episode).
    seed: the first episode's seed when ``reset()`` is called without one; episode seeds then
    follow as ``seed + 1, seed + 2, ...``, as ``seeker-cli evaluate --seed`` numbers them.
    observation: ``"seeker-obs/2"`` (the search observation, any map, docs/agent.md),
    ``"seeker-obs/3"`` (the scale-free one: egocentric maps of r/2, 2r and 8r cells, the endurance
    and the way home), ``"seeker-obs/4"`` (version 3 with a third channel in each map: the motion
    law's particles predicted ahead), ``"seeker-obs/5"`` (version 4 and the UAV's last move over L,
    two values at the end) or ``"seeker-obs/1"`` (the paper's). action: ``"unit"`` (u in [-1, 1]^2, length ``L*min(1,|u|)``,
    heading ``atan2(u_y, u_x)``) or ``"paper"`` ((l, theta) in [0, L] x [-pi, 2 pi], float64: the
    model's [0, 2 pi) and atan2's [-pi, pi] both).
    render_mode: None, ``"rgb_array"`` (an H x W x 3 uint8 image through the engine's drawing)
    or ``"ansi"`` (text). belief: keep the belief over the targets (as the search planners need).
    info_belief: put the belief grid (ny x nx, float32) into every ``info`` as ``"belief"``.
    """

    metadata = {"render_modes": ["rgb_array", "ansi"], "render_fps": 10}

    def __init__(
        self,
        scenario,
        seed: Optional[int] = None,
        observation: str = "seeker-obs/2",
        *,
        action: str = "unit",
        render_mode: Optional[str] = None,
        belief: bool = True,
        info_belief: bool = True,
        render_size: int = 480,
    ):
        if render_mode is not None and render_mode not in self.metadata["render_modes"]:
            raise ValueError(f"render_mode must be None, 'rgb_array' or 'ansi', not {render_mode!r}")
        self.render_mode = render_mode
        if isinstance(render_size, bool) or not isinstance(render_size, (int, np.integer)) or not 16 <= render_size <= 4096:
            raise ValueError(f"render_size must be an int in 16 .. 4096 pixels, not {render_size!r}")
        self._render_size = int(render_size)
        self._core = _seeker._EnvCore(
            _source(scenario), observation, action, bool(belief), bool(info_belief), render_mode == "rgb_array"
        )
        self.observation_space = make_box(self._core.observation_low, self._core.observation_high, np.float32)
        action_dtype = np.float32 if action == "unit" else np.float64
        self.action_space = make_box(self._core.action_low, self._core.action_high, action_dtype)
        self.observation_kind = observation
        self.action_kind = action
        self._next_seed = None if seed is None else _check_seed(seed)
        self._seed_rng = None
        self.closed = False

    # Gymnasium's Env API ------------------------------------------------------------------
    def reset(self, *, seed: Optional[int] = None, options: Optional[dict] = None):
        """A new episode: of ``seed``, else the next seed in order (see the class)."""
        if options is not None and not isinstance(options, dict):
            raise TypeError("options must be a dict or None")
        if options:
            raise ValueError(f"SearchEnv.reset takes no options, got {sorted(options)}")
        if _gym is not None:
            super().reset(seed=seed)
        if seed is not None:
            episode_seed = _check_seed(seed)
        elif self._next_seed is not None:
            episode_seed = self._next_seed
        else:
            episode_seed = _fresh_seed()
        self._next_seed = (episode_seed + 1) % 2**64
        return self._core.reset(episode_seed)

    def step(self, action):
        return self._core.step(action)

    def render(self):
        if self.render_mode == "rgb_array":
            return self._core.render_rgb(self._render_size)
        if self.render_mode == "ansi":
            return self._core.render_ansi()
        return None

    def close(self):
        self.closed = True

    # Seeker's additions --------------------------------------------------------------------
    @property
    def scenario(self) -> "_seeker.Scenario":
        """The mission being flown (a random source: this episode's)."""
        return self._core.scenario

    def belief(self):
        """The belief over the targets now, ny x nx float32 (None without a belief)."""
        return self._core.belief()

    def episode_metrics(self) -> dict:
        """The current episode's metrics so far (whole once it has ended)."""
        return self._core.outcome()

    def trajectory(self):
        """The UAV's positions this episode, one row per step (with render_mode='rgb_array')."""
        return self._core.trajectory()

    def planner(self, name: str, generalist=None) -> "Planner":
        return Planner(name, self, generalist=generalist)

    def __repr__(self) -> str:
        return f"<SearchEnv {self._core.scenario!r} observation={self.observation_kind} action={self.action_kind}>"


class Planner:
    """A planner of the engine (``seeker.planner_names()``) flying one SearchEnv, or sub-environment
    ``index`` of a VectorEnv (the planner then starts each episode that sub-environment starts).
    The learned planners, ``generalist`` and ``generalist-lookahead``, fly the shipped generalist
    file, or ``generalist`` (a path, from ``seeker-cli train-generalist``).

    ``act(observation=None)`` returns the planner's action for the environment's current step, in
    the environment's action form. The search planners decide from what the UAV may know, read
    from the environment through the engine; the oracle and Dijkstra know everything (they
    measure, they are not searchers). The observation argument is accepted so that a planner can
    stand where an agent stands; it is not read."""

    def __init__(self, name: str, env, index: Optional[int] = None, generalist=None):
        self._env = env
        self._p = _seeker._planner(_core_of(env, index), name, -1 if index is None else int(index), generalist)

    @property
    def name(self) -> str:
        return self._p.name

    def act(self, observation=None):
        return self._p.act(observation)


class TrainedPolicy(Planner):
    """A trained policy file (a per-map checkpoint or a generalist) flying one SearchEnv (or a
    VectorEnv's sub-environment index)."""

    def __init__(self, path, env, index: Optional[int] = None):
        self._env = env
        self._p = _seeker._policy(_core_of(env, index), path, -1 if index is None else int(index))


def load_policy(path, env, index: Optional[int] = None) -> TrainedPolicy:
    return TrainedPolicy(path, env, index)


def _core_of(env, index):
    if isinstance(env, SearchEnv):
        if index is not None:
            raise ValueError("a SearchEnv has no sub-environments: leave index out")
        return env._core
    if isinstance(env, VectorEnv):
        if index is None:
            raise ValueError("a planner flies one sub-environment of a VectorEnv: give its index")
        return env._core
    raise TypeError(f"a planner flies a seeker.SearchEnv or a seeker.VectorEnv's sub-environment, not {type(env).__name__}")


class VectorEnv(_VectorBase):
    """N missions stepped together in C++ across threads (Gymnasium's vector API, next-step autoreset).

    scenarios: one mission for all (a Scenario, a path or ``RandomMissions``), or a list given to
    the sub-environments in turn. Sub-environment i's episodes use seeds ``s + i, s + i + N, ...``
    after ``reset(seed=s)``. With ``copy=False`` the observations are a read-only view of the
    engine's buffer, overwritten by the next step."""

    metadata = {"autoreset_mode": _NEXT_STEP}
    render_mode = None

    def __init__(
        self,
        scenarios,
        num_envs: int,
        *,
        observation: str = "seeker-obs/2",
        action: str = "unit",
        belief: bool = True,
        threads: Optional[int] = None,
        copy: bool = True,
        seed: Optional[int] = None,
    ):
        if isinstance(num_envs, bool) or not isinstance(num_envs, (int, np.integer)) or not 1 <= num_envs <= 1024:
            raise ValueError(f"num_envs must be an int in 1 .. 1024, not {num_envs!r}")
        listed = scenarios if isinstance(scenarios, (list, tuple)) else [scenarios]
        if not listed:
            raise ValueError("a vector environment needs at least one mission")
        sources = [_source(s) for s in listed]
        self.num_envs = int(num_envs)
        self._core = _seeker._VectorCore(
            [sources[i % len(sources)] for i in range(self.num_envs)], observation, action, bool(belief), int(threads or 0)
        )
        self.single_observation_space = make_box(self._core.observation_low, self._core.observation_high, np.float32)
        action_dtype = np.float32 if action == "unit" else np.float64
        self.single_action_space = make_box(self._core.action_low, self._core.action_high, action_dtype)
        self.observation_space = batch_box(self.single_observation_space, self.num_envs)
        self.action_space = batch_box(self.single_action_space, self.num_envs)
        self.copy = bool(copy)
        self._first_seed = None if seed is None else _check_seed(seed)
        self.closed = False

    @property
    def threads(self) -> int:
        return self._core.threads

    def reset(self, *, seed=None, options: Optional[dict] = None):
        if options:
            raise ValueError(f"VectorEnv.reset takes no options, got {sorted(options)}")
        if seed is None:
            seed = self._first_seed if self._first_seed is not None else _fresh_seed()
            self._first_seed = None
        if isinstance(seed, (list, tuple, np.ndarray)):
            seeds = [_check_seed(int(s)) for s in seed]
            if len(seeds) != self.num_envs:
                raise ValueError(f"reset needs {self.num_envs} seeds, one per sub-environment, not {len(seeds)}")
        else:
            base = _check_seed(seed)
            seeds = [(base + i) % 2**64 for i in range(self.num_envs)]
        return self._core.reset(seeds, self.copy)

    def step(self, actions):
        return self._core.step(actions, self.copy)

    def belief(self, index: int):
        return self._core.belief(index)

    def planner(self, name: str, index: int, generalist=None) -> Planner:
        return Planner(name, self, index, generalist=generalist)

    def scenario(self, index: int):
        return self._core.scenario(index)

    def close(self, **kwargs: Any):
        self.closed = True

    def __repr__(self) -> str:
        return f"<seeker.VectorEnv num_envs={self.num_envs} threads={self.threads}>"

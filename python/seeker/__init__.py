"""Seeker from Python: missions, Gymnasium-style environments, planners, policies and the store.

    import seeker
    env = seeker.SearchEnv("scenarios/search4.json", seed=1)
    obs, info = env.reset()
    obs, reward, terminated, truncated, info = env.step(env.action_space.sample())

See docs/python.md for the whole API.
"""

from ._seeker import (  # noqa: F401  (the engine's face, re-exported)
    FIRST_EVALUATION_MISSION_SEED,
    RandomMissions,
    Scenario,
    ScenarioError,
    SeekerError,
    Store,
    __version__,
    benchmark,
    evaluate,
    generate_mission,
    load,
    loads,
    planner_names,
    recommended_planner,
    validate,
)
from ._spaces import Box  # noqa: F401
from .envs import Planner, SearchEnv, TrainedPolicy, VectorEnv, load_policy  # noqa: F401

__all__ = [
    "FIRST_EVALUATION_MISSION_SEED",
    "Box",
    "Planner",
    "RandomMissions",
    "Scenario",
    "ScenarioError",
    "SearchEnv",
    "SeekerError",
    "Store",
    "TrainedPolicy",
    "VectorEnv",
    "benchmark",
    "evaluate",
    "generate_mission",
    "load",
    "load_policy",
    "loads",
    "planner_names",
    "recommended_planner",
    "validate",
]

"""An episode flown from Python is the episode `seeker-cli evaluate --trajectories` writes, step by step."""

import json
import subprocess

import numpy as np
import pytest

import seeker


def _cli_episode(cli, scenario, planner, seed, tmp_path):
    out = tmp_path / f"{planner}-{seed}.json"
    subprocess.run(
        [cli, "evaluate", str(scenario), "--planner", planner, "--episodes", "1", "--seed", str(seed),
         "--trajectories", str(out), "--no-store"],
        check=True, capture_output=True,
    )
    return json.loads(out.read_text())["episodes"][0]


def _python_episode(scenario, planner, seed):
    env = seeker.SearchEnv(scenario, action="paper", info_belief=False)
    p = env.planner(planner)
    obs, info = env.reset(seed=seed)
    uav = [info["uav"]]
    actions, hits = [], []
    while True:
        obs, reward, terminated, truncated, info = env.step(p.act(obs))
        actions.append(info["applied_action"])
        uav.append(info["uav"])
        if info["obstacle_hit"]:
            hits.append(info["t"])
        if terminated or truncated:
            return uav, actions, hits, info


@pytest.mark.parametrize("planner,scenario,seed", [
    ("belief-greedy", "search3.json", 5),
    ("lawnmower", "search2.json", 2),
    ("expanding-square", "search4.json", 7),
    ("oracle", "search1.json", 3),
    ("dijkstra", "env2.json", 4),
])
def test_same_flight_as_the_cli(cli, scenarios, tmp_path, planner, scenario, seed):
    ref = _cli_episode(cli, scenarios / scenario, planner, seed, tmp_path)
    uav, actions, hits, info = _python_episode(scenarios / scenario, planner, seed)
    assert len(uav) == len(ref["uav"])
    assert np.array_equal(np.array(uav), np.array(ref["uav"]))  # to the bit
    assert np.array_equal(np.array(actions), np.array(ref["actions"]))
    assert hits == ref["hit_steps"]
    visited = [None if s < 0 else s for s in info["metrics"]["visited_step"]]
    assert visited == ref["visited_step"]
    assert info["metrics"]["steps"] == ref["metrics"]["steps"]
    assert info["metrics"]["path_length"] == pytest.approx(ref["metrics"]["path_length"], abs=1e-9)

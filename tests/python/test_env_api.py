"""SearchEnv against Gymnasium's Env contract: types, shapes, dtypes, seeding, termination."""

import inspect
import math

import numpy as np
import pytest

import seeker


def test_module_imports_from_the_build_and_says_its_version():
    assert isinstance(seeker.__version__, str) and seeker.__version__.count(".") == 2
    assert "belief-greedy" in seeker.planner_names()


def test_spaces_have_the_box_api(scenarios):
    env = seeker.SearchEnv(scenarios / "search4.json")
    for space in (env.observation_space, env.action_space):
        for attr in ("shape", "dtype", "low", "high", "sample", "contains", "seed"):
            assert hasattr(space, attr), attr
    assert env.observation_space.shape == (578,)
    assert env.observation_space.dtype == np.float32
    assert env.action_space.shape == (2,)
    assert env.action_space.dtype == np.float32
    assert np.all(env.action_space.low == -1) and np.all(env.action_space.high == 1)
    a = env.action_space.sample()
    assert env.action_space.contains(a)
    assert not env.action_space.contains(np.array([2.0, 0.0], dtype=np.float32))
    assert not env.action_space.contains(np.zeros(3, dtype=np.float32))


def test_reset_and_step_return_what_gymnasium_says(scenarios):
    env = seeker.SearchEnv(scenarios / "search4.json", seed=3)
    params = inspect.signature(env.reset).parameters
    assert params["seed"].kind is inspect.Parameter.KEYWORD_ONLY and params["seed"].default is None
    assert params["options"].kind is inspect.Parameter.KEYWORD_ONLY and params["options"].default is None
    obs, info = env.reset()
    assert isinstance(obs, np.ndarray) and obs.dtype == np.float32 and obs.shape == env.observation_space.shape
    assert env.observation_space.contains(obs)
    assert isinstance(info, dict) and info["seed"] == 3 and info["t"] == 0
    out = env.step(env.action_space.sample())
    assert len(out) == 5
    obs, reward, terminated, truncated, info = out
    assert isinstance(obs, np.ndarray) and obs.dtype == np.float32
    assert env.observation_space.contains(obs)
    assert isinstance(reward, float) and math.isfinite(reward)
    assert isinstance(terminated, bool) and isinstance(truncated, bool)
    assert info["t"] == 1
    belief = info["belief"]
    assert belief.dtype == np.float32 and belief.ndim == 2 and np.all(belief >= 0)


def test_the_same_seed_gives_the_same_episode(scenarios):
    a = seeker.SearchEnv(scenarios / "search4.json")
    b = seeker.SearchEnv(scenarios / "search4.json")
    oa, _ = a.reset(seed=11)
    ob, _ = b.reset(seed=11)
    assert np.array_equal(oa, ob)
    rng = np.random.default_rng(0)
    for _ in range(60):
        act = rng.uniform(-1, 1, size=2).astype(np.float32)
        ra = a.step(act)
        rb = b.step(act)
        assert np.array_equal(ra[0], rb[0]) and ra[1] == rb[1] and ra[2:4] == rb[2:4]
        if ra[2] or ra[3]:
            break
    # Another seed, another episode: the targets differ, so the observations do at some step.
    c = seeker.SearchEnv(scenarios / "search4.json")
    c.reset(seed=12)
    a.reset(seed=11)
    differ = False
    for _ in range(40):
        act = np.array([0.5, 0.5], dtype=np.float32)
        if not np.array_equal(a.step(act)[0], c.step(act)[0]):
            differ = True
            break
    assert differ


def test_seeds_follow_in_order_after_a_seeded_reset(scenarios):
    env = seeker.SearchEnv(scenarios / "search1.json")
    assert env.reset(seed=40)[1]["seed"] == 40
    assert env.reset()[1]["seed"] == 41
    assert env.reset()[1]["seed"] == 42
    unseeded = seeker.SearchEnv(scenarios / "search1.json")
    s1 = unseeded.reset()[1]["seed"]
    s2 = unseeded.reset()[1]["seed"]
    assert s2 == s1 + 1


def test_truncated_at_T_and_never_terminated_by_staying(scenarios):
    env = seeker.SearchEnv(scenarios / "search1.json")
    _, info = env.reset(seed=5)
    T = env.scenario.max_steps
    still = np.zeros(2, dtype=np.float32)
    steps = 0
    while True:
        obs, r, terminated, truncated, info = env.step(still)
        steps += 1
        if terminated or truncated:
            break
    if terminated:
        # A target walked onto the UAV: every one was visited, before T.
        assert info["visited"] == info["targets"] and steps <= T
    else:
        assert steps == T and info["t"] == T and truncated and not terminated
    assert info["metrics"]["steps_total"] == steps
    with pytest.raises(ValueError, match="call reset"):
        env.step(still)


def test_terminated_when_every_target_is_visited(scenarios):
    env = seeker.SearchEnv(scenarios / "search1.json", action="paper")
    planner = env.planner("belief-greedy")
    obs, info = env.reset(seed=1)
    while True:
        obs, r, terminated, truncated, info = env.step(planner.act(obs))
        if terminated or truncated:
            break
    assert terminated and not truncated
    assert info["visited"] == info["targets"]
    assert info["metrics"]["found_all"] is True
    assert info["t"] < env.scenario.max_steps


def test_paper_observation_and_action(scenarios):
    env = seeker.SearchEnv(scenarios / "env1.json", observation="seeker-obs/1", action="paper")
    obs, _ = env.reset(seed=1)
    assert env.observation_space.shape == obs.shape and obs.dtype == np.float32
    assert env.action_space.dtype == np.float64
    L = env.scenario.max_step_length
    assert np.allclose(env.action_space.low, [0.0, -math.pi]) and np.allclose(env.action_space.high, [L, 2 * math.pi])
    obs, *_ = env.step(np.array([L, 0.3]))
    assert obs.shape == env.observation_space.shape


def test_scale_free_observation_stays_in_its_space_on_a_field(scenarios):
    env = seeker.SearchEnv(scenarios / "field2-endurance.json", observation="seeker-obs/3")
    assert env.observation_space.shape == (863,)
    obs, _ = env.reset(seed=3)
    for _ in range(20):
        assert obs.shape == (863,) and obs.dtype == np.float32
        assert env.observation_space.contains(obs)
        obs, *_ = env.step(env.action_space.sample())


def test_last_move_observation_ends_with_the_move_flown(scenarios):
    env = seeker.SearchEnv(scenarios / "field2-endurance.json", observation="seeker-obs/5", action="paper")
    four = seeker.SearchEnv(scenarios / "field2-endurance.json", observation="seeker-obs/4", action="paper")
    assert env.observation_space.shape == (863 + 3 * 11 * 11 + 2,)
    L = env.scenario.max_step_length
    obs, info = env.reset(seed=4)
    obs4, _ = four.reset(seed=4)
    assert np.array_equal(obs[-2:], [0.0, 0.0]) and np.array_equal(obs[:-2], obs4)
    for k in range(10):
        before = np.array(info["uav"], dtype=np.float64)
        action = np.array([0.6 * L, 0.5 * k])
        obs, *_, info = env.step(action)
        obs4, *_ = four.step(action)
        moved = (np.array(info["uav"], dtype=np.float64) - before) / L
        assert env.observation_space.contains(obs) and np.array_equal(obs[:-2], obs4)
        assert np.allclose(obs[-2:], moved, atol=1e-6)


def test_forecast_observation_stays_in_its_space_and_repeats_with_its_seed(scenarios):
    env = seeker.SearchEnv(scenarios / "field2-endurance.json", observation="seeker-obs/4")
    assert env.observation_space.shape == (863 + 3 * 11 * 11,)
    runs = []
    for _ in range(2):
        obs, _ = env.reset(seed=4)
        seen = [obs.copy()]
        for k in range(15):
            assert obs.dtype == np.float32 and env.observation_space.contains(obs)
            obs, *_ = env.step(np.array([env.scenario.max_step_length, 0.4 * k]))
            seen.append(obs.copy())
        runs.append(np.stack(seen))
    assert np.array_equal(runs[0], runs[1])
    # the third channel of each map (the forecast) holds mass at the start
    first = runs[0][0][: 9 * 121].reshape(9, 121)
    assert first[2].sum() + first[5].sum() + first[8].sum() > 0


def test_unknown_kinds_are_refused(scenarios):
    with pytest.raises(ValueError, match="seeker-obs/2"):
        seeker.SearchEnv(scenarios / "search1.json", observation="pixels")
    with pytest.raises(ValueError, match="unit"):
        seeker.SearchEnv(scenarios / "search1.json", action="discrete")
    with pytest.raises(ValueError, match="render_mode"):
        seeker.SearchEnv(scenarios / "search1.json", render_mode="human")


def test_render_draws_the_scene_and_the_flight(scenarios):
    env = seeker.SearchEnv(scenarios / "search3.json", render_mode="rgb_array", render_size=320)
    env.reset(seed=2)
    first = env.render()
    assert first.dtype == np.uint8 and first.ndim == 3 and first.shape[2] == 3 and max(first.shape[:2]) == 320
    assert len(np.unique(first.reshape(-1, 3), axis=0)) > 5  # world, obstacles, areas, UAV
    for _ in range(10):
        env.step(np.array([1.0, 0.0], dtype=np.float32))
    assert not np.array_equal(first, env.render())
    text = seeker.SearchEnv(scenarios / "search3.json", render_mode="ansi")
    text.reset(seed=2)
    s = text.render()
    assert isinstance(s, str) and "U" in s and "#" in s and s.startswith("t=0/")
    assert seeker.SearchEnv(scenarios / "search3.json").render() is None


def test_random_missions_come_from_training_seeds(scenarios):
    family = seeker.RandomMissions(levels=(1, 2), targets=(1, 3))
    env = seeker.SearchEnv(family, seed=100)
    names = set()
    for _ in range(5):
        obs, info = env.reset()
        assert obs.shape == (578,)
        name = env.scenario.name
        seed = int(name.rsplit("seed", 1)[1])
        assert 1 <= seed < seeker.FIRST_EVALUATION_MISSION_SEED
        names.add(name)
    assert len(names) > 1
    with pytest.raises(ValueError, match="clutter levels"):
        seeker.RandomMissions(levels=(0, 5))


def test_a_planner_follows_random_missions_from_episode_to_episode():
    env = seeker.SearchEnv(seeker.RandomMissions(levels=(1, 2), targets=(1, 2)), seed=3, action="paper")
    planner = env.planner("belief-greedy")
    found = []
    for _ in range(4):
        obs, info = env.reset()
        while True:
            obs, r, terminated, truncated, info = env.step(planner.act(obs))
            if terminated or truncated:
                break
        found.append(info["metrics"]["found_all"])
    assert sum(found) >= 2  # a planner for each new mission, not the first one's

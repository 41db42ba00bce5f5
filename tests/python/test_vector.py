"""VectorEnv: batched arrays, next-step autoreset, the same episodes whatever the threads."""

import numpy as np
import pytest

import seeker


def _run(vec, steps, seed=0):
    rng = np.random.default_rng(seed)
    out = []
    for _ in range(steps):
        a = rng.uniform(-1, 1, size=(vec.num_envs, 2)).astype(np.float32)
        out.append(vec.step(a))
    return out


def test_shapes_and_dtypes(scenarios):
    vec = seeker.VectorEnv(scenarios / "search4.json", 4, seed=1)
    assert vec.single_observation_space.shape == (578,)
    assert vec.observation_space.shape == (4, 578)
    assert vec.action_space.shape == (4, 2)
    obs, info = vec.reset()
    assert obs.shape == (4, 578) and obs.dtype == np.float32
    assert list(info["seed"]) == [1, 2, 3, 4] and info["_seed"].all()
    obs, rew, term, trunc, info = vec.step(vec.action_space.sample())
    assert obs.shape == (4, 578) and rew.shape == (4,) and rew.dtype == np.float64
    assert term.dtype == np.bool_ and trunc.dtype == np.bool_
    assert list(info["t"]) == [1, 1, 1, 1]
    assert vec.metadata["autoreset_mode"] in ("NextStep",) or str(vec.metadata["autoreset_mode"]).endswith("NEXT_STEP")


def test_each_sub_environment_is_the_single_environment(scenarios):
    vec = seeker.VectorEnv(scenarios / "search2.json", 3)
    obs, _ = vec.reset(seed=20)
    singles = [seeker.SearchEnv(scenarios / "search2.json") for _ in range(3)]
    for i, env in enumerate(singles):
        o, _ = env.reset(seed=20 + i)
        assert np.array_equal(o, obs[i])
    rng = np.random.default_rng(3)
    for _ in range(25):
        a = rng.uniform(-1, 1, size=(3, 2)).astype(np.float32)
        vo, vr, vterm, vtrunc, _ = vec.step(a)
        for i, env in enumerate(singles):
            o, r, term, trunc, _ = env.step(a[i])
            assert np.array_equal(o, vo[i]) and r == vr[i] and term == vterm[i] and trunc == vtrunc[i]


def test_next_step_autoreset(scenarios):
    n = 3
    vec = seeker.VectorEnv(scenarios / "search1.json", n)
    vec.reset(seed=50)
    still = np.zeros((n, 2), dtype=np.float32)
    T = seeker.load(scenarios / "search1.json").max_steps
    ended_at = None
    for k in range(T + 2):
        obs, rew, term, trunc, info = vec.step(still)
        done = term | trunc
        if done.any():
            ended_at = k
            assert info["_metrics"][done].all() and not info["_metrics"][~done].any()
            assert (info["metrics"]["steps_total"][done] == info["t"][done]).all()
            break
    assert ended_at is not None
    i = int(np.flatnonzero(done)[0])
    # The next step resets that sub-environment instead of stepping it: reward 0, flags false,
    # the first observation of its next seed (50 + i + n).
    obs, rew, term, trunc, info = vec.step(still)
    assert info["reset"][i] and rew[i] == 0.0 and not term[i] and not trunc[i] and info["t"][i] == 0
    assert info["seed"][i] == 50 + i + n
    fresh, _ = seeker.SearchEnv(scenarios / "search1.json").reset(seed=50 + i + n)
    assert np.array_equal(obs[i], fresh)


def test_threads_do_not_change_the_episodes(scenarios):
    a = seeker.VectorEnv(scenarios / "search4.json", 6, threads=1)
    b = seeker.VectorEnv(scenarios / "search4.json", 6, threads=2)
    assert a.threads == 1 and b.threads == 2
    oa, _ = a.reset(seed=9)
    ob, _ = b.reset(seed=9)
    assert np.array_equal(oa, ob)
    for ra, rb in zip(_run(a, 120), _run(b, 120)):
        assert np.array_equal(ra[0], rb[0]) and np.array_equal(ra[1], rb[1])
        assert np.array_equal(ra[2], rb[2]) and np.array_equal(ra[3], rb[3])


def test_copy_false_gives_a_read_only_view(scenarios):
    vec = seeker.VectorEnv(scenarios / "search1.json", 2, copy=False)
    o1, _ = vec.reset(seed=1)
    kept = o1.copy()
    assert not o1.flags.writeable
    o2 = vec.step(np.full((2, 2), 0.5, dtype=np.float32))[0]
    assert np.shares_memory(o1, o2)
    assert not np.array_equal(o2, kept)  # the view follows the buffer
    copied = seeker.VectorEnv(scenarios / "search1.json", 2)
    c1, _ = copied.reset(seed=1)
    c2 = copied.step(np.full((2, 2), 0.5, dtype=np.float32))[0]
    assert not np.shares_memory(c1, c2) and np.array_equal(c1, kept)


def test_random_missions_per_sub_environment():
    vec = seeker.VectorEnv(seeker.RandomMissions(levels=(1, 3), targets=(1, 4)), 4, seed=7)
    obs, _ = vec.reset()
    names = {vec.scenario(i).name for i in range(4)}
    assert len(names) == 4
    for name in names:
        assert int(name.rsplit("seed", 1)[1]) < seeker.FIRST_EVALUATION_MISSION_SEED
    for _ in range(30):
        vec.step(vec.action_space.sample())


def test_bad_batches(scenarios):
    vec = seeker.VectorEnv(scenarios / "search1.json", 3)
    vec.reset(seed=1)
    with pytest.raises(ValueError, match=r"shape \(3, 2\)"):
        vec.step(np.zeros((2, 2)))
    bad = np.zeros((3, 2))
    bad[1, 0] = np.nan
    with pytest.raises(ValueError, match=r"sub-environment 1: action\[0\] is NaN"):
        vec.step(bad)
    with pytest.raises(ValueError, match="3 seeds"):
        vec.reset(seed=[1, 2])
    with pytest.raises(ValueError, match="num_envs"):
        seeker.VectorEnv(scenarios / "search1.json", 0)
    with pytest.raises(ValueError, match="seeker-obs/2"):
        seeker.VectorEnv([scenarios / "env1.json", scenarios / "env3-targets-5.json", scenarios / "search1.json"], 3, observation="seeker-obs/1")

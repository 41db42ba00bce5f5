"""No memory grows with the steps: 10^5 steps of a single and a vector environment."""

import numpy as np

import seeker


def _rss_mb() -> float:
    with open("/proc/self/statm") as f:
        return int(f.read().split()[1]) * 4096 / 2**20


def test_no_leak_over_100000_steps(scenarios):
    env = seeker.SearchEnv(scenarios / "search4.json", seed=1)
    vec = seeker.VectorEnv(scenarios / "search4.json", 4, seed=1)
    rng = np.random.default_rng(1)
    actions = rng.uniform(-1, 1, size=(1000, 2)).astype(np.float32)
    batch = rng.uniform(-1, 1, size=(4, 2)).astype(np.float32)

    def fly(steps):
        env.reset()
        vec.reset(seed=1)
        for k in range(steps):
            _, _, term, trunc, _ = env.step(actions[k % 1000])
            if term or trunc:
                env.reset()
            if k % 4 == 0:
                vec.step(batch)

    fly(20_000)  # warm-up: allocator pools, caches
    before = _rss_mb()
    fly(100_000)
    grown = _rss_mb() - before
    assert grown < 8.0, f"resident memory grew by {grown:.1f} MB over 10^5 steps"

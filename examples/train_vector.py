#!/usr/bin/python3
"""Train a small search policy from Python on Seeker's vector environment, then fly it beside
the engine's planners on the same seeds (docs/python.md shows this script's output).

The policy is a PyTorch MLP over the search observation (seeker-obs/2), trained by DAgger:
sub-environments of random training missions are flown by a mix of the student and the
belief-greedy planner (the teacher), the teacher's action is the label at every state the
student visits, and the student is fitted to every label so far.

    PYTHONPATH=build/python /usr/bin/python3 examples/train_vector.py [--steps 40000] [--seed 1]
"""

import argparse
import os
import sys
import time

import numpy as np
import torch

import seeker


def make_policy(obs_size: int) -> torch.nn.Module:
    return torch.nn.Sequential(
        torch.nn.Linear(obs_size, 128), torch.nn.ReLU(),
        torch.nn.Linear(128, 128), torch.nn.ReLU(),
        torch.nn.Linear(128, 2), torch.nn.Tanh(),
    )


def collect(vec, teachers, student, steps, beta, rng):
    """Flies the vector environment for `steps` batched steps; returns (observations, teacher actions)."""
    obs, _ = vec.reset(seed=int(rng.integers(1, 2**31)))
    done = np.zeros(vec.num_envs, dtype=bool)
    xs, ys = [], []
    for _ in range(steps):
        labels = np.zeros((vec.num_envs, 2), dtype=np.float32)
        for i, t in enumerate(teachers):
            if not done[i]:  # an ended episode is reset by this step: its action is not read
                labels[i] = t.act()
        with torch.no_grad():
            mine = student(torch.from_numpy(obs)).numpy()
        use_teacher = rng.random(vec.num_envs) < beta
        actions = np.where(use_teacher[:, None], labels, mine).astype(np.float32)
        xs.append(obs[~done])
        ys.append(labels[~done])
        obs, _, term, trunc, _ = vec.step(actions)
        done = term | trunc
    return np.concatenate(xs), np.concatenate(ys)


def fit(student, opt, x, y, epochs, batch, rng):
    xt, yt = torch.from_numpy(x), torch.from_numpy(y)
    loss = torch.tensor(0.0)
    for _ in range(epochs):
        order = torch.from_numpy(rng.permutation(len(x)))
        for k in range(0, len(x), batch):
            idx = order[k:k + batch]
            loss = torch.nn.functional.mse_loss(student(xt[idx]), yt[idx])
            opt.zero_grad()
            loss.backward()
            opt.step()
    return float(loss)


def fly_student(student, scenario, episodes, seed):
    """The student on episodes seed, seed + 1, ... of a scenario: found-all share and median steps."""
    env = seeker.SearchEnv(scenario, seed=seed, info_belief=False)
    found, steps = [], []
    for _ in range(episodes):
        obs, _ = env.reset()
        while True:
            with torch.no_grad():
                a = student(torch.from_numpy(obs)).numpy()
            obs, _, terminated, truncated, info = env.step(a)
            if terminated or truncated:
                break
        found.append(info["metrics"]["found_all"])
        steps.append(info["metrics"]["steps"])
    return 100.0 * np.mean(found), float(np.median(steps))


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--steps", type=int, default=40000, help="environment steps collected in all")
    ap.add_argument("--envs", type=int, default=8, help="sub-environments")
    ap.add_argument("--rounds", type=int, default=4, help="DAgger rounds")
    ap.add_argument("--episodes", type=int, default=20, help="evaluation episodes per map")
    ap.add_argument("--seed", type=int, default=1)
    ap.add_argument("--scenarios", default=os.path.join(os.path.dirname(__file__), "..", "scenarios"))
    args = ap.parse_args()
    torch.manual_seed(args.seed)
    torch.set_num_threads(1)
    rng = np.random.default_rng(args.seed)

    family = seeker.RandomMissions(levels=(1, 3), targets=(1, 3))
    vec = seeker.VectorEnv(family, args.envs, seed=args.seed)
    teachers = [vec.planner("belief-greedy", i) for i in range(vec.num_envs)]
    student = make_policy(vec.single_observation_space.shape[0])
    opt = torch.optim.Adam(student.parameters(), lr=1e-3)
    per_round = max(1, args.steps // (args.rounds * args.envs))
    data_x, data_y = [], []
    t0 = time.time()
    for r in range(args.rounds):
        beta = 1.0 if r == 0 else 0.5 ** r
        x, y = collect(vec, teachers, student, per_round, beta, rng)
        data_x.append(x)
        data_y.append(y)
        loss = fit(student, opt, np.concatenate(data_x), np.concatenate(data_y), epochs=4, batch=256, rng=rng)
        n = sum(len(d) for d in data_x)
        print(f"round {r + 1}/{args.rounds}: beta {beta:.2f}, {n} labelled states, loss {loss:.4f}, {time.time() - t0:.0f} s",
              flush=True)

    print(f"\n{'map':<10} {'planner':<18} {'found-all %':>11} {'median steps':>13}")
    for name in ("search1", "search2", "search3"):
        path = os.path.join(args.scenarios, name + ".json")
        table = seeker.benchmark(path, ["lawnmower", "expanding-square", "belief-greedy", "oracle"], episodes=args.episodes, seed=1)
        for row in table["rows"]:
            print(f"{name:<10} {row['planner']:<18} {row['found_all_percent']:>11.1f} {row['median_steps']:>13.1f}")
        found, median = fly_student(student, path, args.episodes, seed=1)
        print(f"{name:<10} {'python student':<18} {found:>11.1f} {median:>13.1f}")
    return 0


if __name__ == "__main__":
    sys.exit(main())

#!/usr/bin/python3
"""The Python module's speed beside the engine's, measured in one run (JSON on stdout).

Random actions on search4 with the belief: `seeker-bench env` (C++, one core) and, in this
process, one SearchEnv and a VectorEnv of 16, each with the paper's observation (what
seeker-bench env builds) and with the search observation. The figures that docs/python.md
reports: the vector environment's steps/s per core used over the C++ figure (bar 0.8; the C++
single environment measured in this process in turn with the vector, as this machine's speed
drifts by a third between minutes; seeker-bench env's figure is given beside), and one
step() call's overhead over the same engine step without Python, in microseconds (bar 5),
measured on one environment of this process in turn with its native loop.

    PYTHONPATH=build/python /usr/bin/python3 bench/python_env.py [--seconds 5] [--bench build/bench/seeker-bench]
"""

import argparse
import json
import os
import subprocess
import sys
import time

import numpy as np

import seeker

HERE = os.path.dirname(os.path.abspath(__file__))


def cpp_steps_per_second(bench, scenario, seconds):
    out = subprocess.run([bench, "env", "--scenario", scenario, "--seconds", str(seconds)], capture_output=True, text=True, check=True)
    runs = json.loads(out.stdout)["runs"]
    with_belief = [r for r in runs if r.get("belief")]
    return (with_belief or runs)[0]["steps_per_second"]


ACTIONS = np.random.default_rng(1).uniform(-1, 1, size=(4096, 2)).astype(np.float32)


def single(scenario, observation, seconds, sample, env=None):
    """Steps/s of SearchEnv.step from Python: from reset(seed=1), the table's actions in turn (or
    action_space.sample()), the next seed at each episode's end."""
    env = env or seeker.SearchEnv(scenario, observation=observation)
    env.reset(seed=1)
    steps, t0 = 0, time.perf_counter()
    step, reset = env.step, env.reset
    while time.perf_counter() - t0 < seconds:
        for k in range(1000):
            a = env.action_space.sample() if sample else ACTIONS[(steps + k) & 4095]
            _, _, term, trunc, _ = step(a)
            if term or trunc:
                reset()
        steps += 1000
    return steps / (time.perf_counter() - t0)


def overhead(scenario, observation, seconds, rounds=5):
    """One step() call's cost over the same engine steps without Python (the same actions and
    seeds, on one environment of this process), the two measured in turn, medians: microseconds."""
    env = seeker.SearchEnv(scenario, observation=observation)
    py, native = [], []
    for _ in range(rounds):
        py.append(single(scenario, observation, seconds / rounds, sample=False, env=env))
        native.append(env._core._native_steps_per_second(seconds / rounds, 1, ACTIONS))
    py_rate, native_rate = float(np.median(py)), float(np.median(native))
    return py_rate, native_rate, 1e6 / py_rate - 1e6 / native_rate


def vector_ratio(scenario, observation, seconds, n, threads, rounds=5):
    """The vector environment's steps/s per thread over the single engine environment's (its
    native loop, the same actions), the two measured in turn: the median ratio and rates."""
    env = seeker.SearchEnv(scenario, observation=observation)
    ratios, vec_rates, native_rates = [], [], []
    for _ in range(rounds):
        native = env._core._native_steps_per_second(seconds / rounds, 1, ACTIONS)
        vec, used = vector(scenario, observation, seconds / rounds, n, threads)
        ratios.append(vec / used / native)
        vec_rates.append(vec)
        native_rates.append(native)
    return float(np.median(ratios)), float(np.median(vec_rates)), float(np.median(native_rates)), used


def vector(scenario, observation, seconds, n, threads):
    vec = seeker.VectorEnv(scenario, n, observation=observation, threads=threads, seed=1)
    actions = np.random.default_rng(1).uniform(-1, 1, size=(64, n, 2)).astype(np.float32)
    vec.reset()
    calls, t0 = 0, time.perf_counter()
    while time.perf_counter() - t0 < seconds:
        for k in range(50):
            vec.step(actions[(calls + k) & 63])
        calls += 50
    return calls * n / (time.perf_counter() - t0), vec.threads


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--seconds", type=float, default=5.0)
    ap.add_argument("--bench", default=os.path.join(HERE, "..", "build", "bench", "seeker-bench"))
    ap.add_argument("--scenario", default=os.path.join(HERE, "..", "scenarios", "search4.json"))
    args = ap.parse_args()
    cores = os.cpu_count() or 1
    cpp = cpp_steps_per_second(args.bench, args.scenario, args.seconds)
    out = {"benchmark": "python-env", "scenario": args.scenario, "belief": True, "cores": cores,
           "cpp_steps_per_second": cpp, "runs": []}
    for observation in ("seeker-obs/1", "seeker-obs/2"):
        one = single(args.scenario, observation, args.seconds, sample=False)
        sampled = single(args.scenario, observation, args.seconds, sample=True)
        vec, threads = vector(args.scenario, observation, args.seconds, 16, threads=cores)
        run = {
            "observation": observation,
            "single_steps_per_second": one,
            "single_with_action_space_sample_steps_per_second": sampled,
            "vector16_steps_per_second": vec,
            "vector16_threads": threads,
        }
        py_rate, native_rate, over = overhead(args.scenario, observation, args.seconds)
        run["same_env_python_steps_per_second"] = py_rate
        run["same_env_native_steps_per_second"] = native_rate
        run["step_overhead_us"] = over
        run["requirement_step_overhead_us"] = 5.0
        ratio, vec_rate, native_rate, used = vector_ratio(args.scenario, observation, args.seconds, 16, cores)
        run["vector16_per_core_ratio_to_native"] = ratio
        run["vector16_steps_per_second_in_turn"] = vec_rate
        run["native_single_steps_per_second_in_turn"] = native_rate
        run["requirement_vector_ratio"] = 0.8
        if observation == "seeker-obs/1":  # what seeker-bench env builds
            run["vector16_per_core_ratio_to_seeker_bench_env"] = vec / threads / cpp
        out["runs"].append(run)
    json.dump(out, sys.stdout, indent=2)
    print()
    return 0


if __name__ == "__main__":
    sys.exit(main())

#!/usr/bin/env python3
"""How far can any searcher go on a mission? The open-loop headroom (docs/agent.md, issue 25).

Until it first sights a target, a searcher that knows only what the UAV may know has seen
nothing but "nothing yet", so the path it flies up to then is fixed by the mission and its own
start: an open-loop path. The formation is found (all targets visited by T) only if its leader was
within the field of observation at some step <= T, so no searcher's found-all exceeds the best
open-loop path's chance of that, counted without occlusion, obstacles in the UAV's way,
endurance or missed detections (each of which only lowers it).

This tool estimates that chance. It samples the formation's trails from the mission's own motion
model (`seeker-cli evaluate --sensor-off` on a copy without endurance: the targets move as they
would and are never seen), then:
  - flies the planner K times as it flies (its found-all), and K times with the sensor off
    (`--sensor-off`: its search plans, each the path it flies up to its first sighting, flown on
    to T), and scores every plan on the sampled trails,
  - picks the plan that sights most trails of one half and scores it on the other half (what
    choosing among the planner's own plans before the flight would give),
  - moves that plan's waypoints (every EVERY steps, one at a time or a stretch at once, kept when
    no fewer training trails are sighted; flown at L a step) and scores it on the other half.
The held-out figures are estimates from below of the best open-loop path (the search finds a good
path, not provably the best); the training figures are biased upwards by the fit.

Usage: tools/open_loop_headroom.py SCENARIO [--cli build/app/seeker-cli] [--planner NAME]
           [--trails N] [--planner-episodes K] [--iterations I] [--every S] [--json]
"""
import argparse
import json
import os
import subprocess
import sys
import tempfile

import numpy as np

TRAIL_SEED = 2_000_000  # the trails' episode seeds (never the proof's, which start at 1 000 000)
PLANNER_SEED = 1_000_000


def trails_copy(scenario):
    """The mission whose targets move as before, flown with the sensor off to sample their
    trails: its UAV has no endurance to end the flight before T."""
    s = json.loads(json.dumps(scenario))
    s["uav"].pop("endurance", None)
    s["uav"].pop("return", None)
    s["uav"].pop("return_radius", None)
    s["name"] = s.get("name", "mission") + "-trails"
    return s


def read_episodes(path):
    with open(path) as f:
        return json.load(f)["episodes"]


def evaluate(cli, scenario_path, planner, episodes, seed, out, sensor_off):
    cmd = [cli, "evaluate", scenario_path, "--planner", planner, "--episodes", str(episodes), "--seed", str(seed),
           "--trajectories", out, "--no-store", "--json"] + (["--sensor-off"] if sensor_off else [])
    try:
        r = subprocess.run(cmd, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True)
    except OSError as e:
        sys.exit(f"open_loop_headroom: cannot run {cli}: {e.strerror}")
    if r.returncode != 0:
        sys.exit(f"open_loop_headroom: {' '.join(cmd[1:4])} failed (exit {r.returncode}):\n{r.stderr.strip()}")
    return read_episodes(out)


def leader_trails(episodes, T):
    """The leader's positions at steps 0..T of every episode that lasted T steps, (N, T+1, 2)."""
    rows = [[p[0] for p in e["targets"][:T + 1]] for e in episodes if len(e["targets"]) > T]
    return np.asarray(rows, dtype=np.float64).reshape(len(rows), T + 1, 2)


def first_sighting(path, trails, radius):
    """Per trail, the first step at which the leader is within radius of the path (a large number
    when never): the step positions of both, as the environment senses them."""
    n = min(len(path), trails.shape[1])
    near = np.linalg.norm(trails[:, :n] - path[None, :n], axis=2) <= radius
    return np.where(near.any(axis=1), near.argmax(axis=1), np.iinfo(np.int64).max)


def sighted(path, trails, radius):
    return float((first_sighting(path, trails, radius) < np.iinfo(np.int64).max).mean())


def path_from_waypoints(start, waypoints, T, step):
    """The positions at steps 0..T of a UAV flying the polyline start -> waypoints at `step` a step
    (it stays at the last waypoint once there)."""
    pts = np.vstack([start, waypoints])
    cum = np.concatenate([[0.0], np.cumsum(np.linalg.norm(np.diff(pts, axis=0), axis=1))])
    s = np.minimum(np.arange(T + 1) * step, cum[-1])
    return np.stack([np.interp(s, cum, pts[:, 0]), np.interp(s, cum, pts[:, 1])], axis=1)


def optimise(start, waypoints, train, T, step, radius, size, iterations, rng):
    """Local search on the waypoints: keeps a move when it sights no fewer training trails."""
    wp = waypoints.copy()
    best = sighted(path_from_waypoints(start, wp, T, step), train, radius)
    for _ in range(iterations):
        cand = wp.copy()
        i = rng.integers(len(wp))
        sigma = rng.choice([2.0, 6.0, 20.0])
        j = i + 1 if rng.random() < 0.5 else min(len(wp), i + int(rng.integers(2, 12)))
        cand[i:j] += rng.normal(0.0, sigma, 2)
        cand[:, 0] = np.clip(cand[:, 0], 0.0, size[0])
        cand[:, 1] = np.clip(cand[:, 1], 0.0, size[1])
        score = sighted(path_from_waypoints(start, cand, T, step), train, radius)
        if score >= best:
            best, wp = score, cand
    return wp, best


def found_all(episodes):
    """The share of `evaluate --trajectories` episodes that found every target, as the benchmark
    counts found-all (the engine's episode_success; a required return not made is measured apart,
    SCALE.md)."""
    if not episodes:
        return 0.0
    return float(np.mean([e["metrics"]["episode_success"] >= 1.0 for e in episodes]))


def padded(path, T):
    """A flight's positions at steps 0..T: one that ended sooner (its endurance flown) stays put."""
    p = np.asarray(path[:T + 1], dtype=np.float64)
    return np.vstack([p, np.repeat(p[-1:], T + 1 - len(p), axis=0)]) if len(p) < T + 1 else p


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("scenario")
    ap.add_argument("--cli", default=os.path.join(os.path.dirname(__file__), "..", "build", "app", "seeker-cli"))
    ap.add_argument("--planner", default="belief-lookahead")
    ap.add_argument("--trails", type=int, default=1000)
    ap.add_argument("--planner-episodes", type=int, default=40)
    ap.add_argument("--iterations", type=int, default=12000)
    ap.add_argument("--every", type=int, default=6)
    ap.add_argument("--json", action="store_true")
    a = ap.parse_args(argv)
    try:
        r = subprocess.run([a.cli, "scenario", "validate", a.scenario], capture_output=True, text=True)
    except OSError as e:
        sys.exit(f"open_loop_headroom: cannot run {a.cli}: {e.strerror}")
    if r.returncode != 0:
        sys.exit((r.stdout + r.stderr).strip())
    with open(a.scenario) as f:
        scenario = json.load(f)
    T = int(scenario["episode"]["max_steps"])
    radius, step = float(scenario["sensing"]["fo_radius"]), float(scenario["uav"]["max_step"])
    size = (float(scenario["world"]["width"]), float(scenario["world"]["height"]))
    k = a.planner_episodes
    with tempfile.TemporaryDirectory() as tmp:
        mission = os.path.join(tmp, "trails-mission.json")
        with open(mission, "w") as f:
            json.dump(trails_copy(scenario), f)
        sampled = evaluate(a.cli, mission, "lawnmower", a.trails, TRAIL_SEED, os.path.join(tmp, "trails.json"), True)
        flown = evaluate(a.cli, a.scenario, a.planner, k, PLANNER_SEED, os.path.join(tmp, "flown.json"), False)
        plans = evaluate(a.cli, a.scenario, a.planner, k, PLANNER_SEED, os.path.join(tmp, "plans.json"), True)
    trails = leader_trails(sampled, T)
    if len(trails) < 20:
        sys.exit(f"{a.scenario}: only {len(trails)} of {len(sampled)} sampled trails lasted {T} steps")
    train, test = trails[: len(trails) // 2], trails[len(trails) // 2:]
    found = found_all(flown)
    paths = [padded(e["uav"], T) for e in plans]
    on_train = [sighted(p, train, radius) for p in paths]
    on_test = [sighted(p, test, radius) for p in paths]
    c = int(np.argmax(on_train))
    wp, opt_train = optimise(paths[c][0], paths[c][a.every::a.every], train, T, step, radius, size, a.iterations,
                             np.random.default_rng(1))
    best = path_from_waypoints(paths[c][0], wp, T, step)
    if opt_train < on_train[c]:  # the waypoints' polyline started below the plan itself
        best, opt_train = paths[c], on_train[c]
    result = {"scenario": scenario.get("name", a.scenario), "steps": T, "trails": len(trails), "planner": a.planner,
              "episodes": k, "found_all": found,
              "plans_test": on_test, "plans_test_mean": float(np.mean(on_test)),
              "chosen": c, "chosen_train": on_train[c], "chosen_test": on_test[c],
              "optimised_train": opt_train, "optimised_test": sighted(best, test, radius)}
    if a.json:
        print(json.dumps(result))
    else:
        pct = lambda x: f"{100 * x:.1f} %"  # noqa: E731
        print(f"{result['scenario']}: T {T}, {len(trails)} trails, {a.planner} on {k} episodes")
        print(f"  found all (sensor on): {pct(found)}")
        print(f"  its plans (sensor off) sight {pct(result['plans_test_mean'])} of the held-out trails "
              f"({pct(min(on_test))} to {pct(max(on_test))})")
        print(f"  the plan that sights most training trails ({pct(on_train[c])}): {pct(on_test[c])} held out")
        print(f"  that plan optimised: {pct(opt_train)} on the training half, {pct(result['optimised_test'])} held out")
    return 0


if __name__ == "__main__":
    sys.exit(main())

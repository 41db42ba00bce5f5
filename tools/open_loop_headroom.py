#!/usr/bin/env python3
"""How far can any searcher go on a mission? The open-loop headroom (docs/agent.md, issue 25).

Until it first sights a target, a searcher that knows only what the UAV may know has seen
nothing but "nothing yet", so the path it flies up to then is fixed by the mission and its own
start: an open-loop path. The formation is found (all targets visited by T) only if its leader was
within the field of observation at some step <= T, so no searcher's found-all exceeds the best
open-loop path's chance of that, counted without occlusion, obstacles in the UAV's way,
endurance or missed detections (each of which only lowers it).

This tool estimates that chance. It samples the formation's trails from the mission's own motion
model (a blind copy of the scenario flown by `seeker-cli evaluate`: the targets move as they
would, the copy's sensor never sees them), then:
  - flies the planner on the mission and keeps its open-loop paths (episodes that never sighted
    anything, so flown on "nothing yet" throughout), scored on the sampled trails,
  - optimises each such path against half the trails (waypoints every EVERY steps, moved one at
    a time or a stretch at once, kept when no fewer training trails are sighted; flown at L a
    step) and scores it on the other half.
The held-out figure is an estimate from below of the best open-loop path (the optimiser finds a
good path, not provably the best); the training figure is biased upwards by the fit.

Usage: tools/open_loop_headroom.py SCENARIO [--cli build/app/seeker-cli] [--planner NAME]
           [--trails N] [--planner-episodes K] [--iterations I] [--every S] [--starts N] [--json]
"""
import argparse
import json
import os
import subprocess
import sys
import tempfile

import numpy as np

TRAIL_SEED = 2_000_000  # the blind copy's episode seeds (never the proof's, which start at 1 000 000)
PLANNER_SEED = 1_000_000


def blind_copy(scenario):
    """The mission whose targets move as before and are never seen: the copy's sensor reaches
    half a unit, detects deterministically, and the UAV has no endurance to end the flight."""
    s = json.loads(json.dumps(scenario))
    s["sensing"]["fo_radius"] = 0.5
    s["sensing"]["detection"] = "deterministic"
    s["uav"].pop("endurance", None)
    s["uav"].pop("return", None)
    s["uav"].pop("return_radius", None)
    s["name"] = s.get("name", "mission") + "-blind"
    return s


def read_episodes(path):
    with open(path) as f:
        return json.load(f)["episodes"]


def evaluate(cli, scenario_path, planner, episodes, seed, out):
    subprocess.run([cli, "evaluate", scenario_path, "--planner", planner, "--episodes", str(episodes),
                    "--seed", str(seed), "--trajectories", out, "--no-store", "--json"],
                   check=True, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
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


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("scenario")
    ap.add_argument("--cli", default=os.path.join(os.path.dirname(__file__), "..", "build", "app", "seeker-cli"))
    ap.add_argument("--planner", default="belief-lookahead")
    ap.add_argument("--trails", type=int, default=1000)
    ap.add_argument("--planner-episodes", type=int, default=40)
    ap.add_argument("--iterations", type=int, default=12000)
    ap.add_argument("--every", type=int, default=6)
    ap.add_argument("--starts", type=int, default=2, help="never-sighted flights of the planner to optimise from")
    ap.add_argument("--json", action="store_true")
    a = ap.parse_args(argv)
    with open(a.scenario) as f:
        scenario = json.load(f)
    T = int(scenario["episode"]["max_steps"])
    radius, step = float(scenario["sensing"]["fo_radius"]), float(scenario["uav"]["max_step"])
    size = (float(scenario["world"]["width"]), float(scenario["world"]["height"]))
    with tempfile.TemporaryDirectory() as tmp:
        blind = os.path.join(tmp, "blind.json")
        with open(blind, "w") as f:
            json.dump(blind_copy(scenario), f)
        sampled = evaluate(a.cli, blind, "lawnmower", a.trails, TRAIL_SEED, os.path.join(tmp, "trails.json"))
        flown = evaluate(a.cli, a.scenario, a.planner, a.planner_episodes, PLANNER_SEED, os.path.join(tmp, "planner.json"))
    trails = leader_trails(sampled, T)
    if len(trails) < 20:
        sys.exit(f"{a.scenario}: only {len(trails)} of {len(sampled)} sampled trails lasted {T} steps")
    train, test = trails[: len(trails) // 2], trails[len(trails) // 2:]
    found = float(np.mean([e["metrics"]["episode_success"] >= 1.0 for e in flown]))
    blind_paths = [np.asarray(e["uav"][:T + 1], dtype=np.float64) for e in flown
                   if e["metrics"].get("first_sighting_step", -1) < 0 and len(e["uav"]) > T]
    rng = np.random.default_rng(1)
    result = {"scenario": scenario.get("name", a.scenario), "steps": T, "trails": len(trails),
              "planner": a.planner, "planner_episodes": len(flown), "planner_found_all": found,
              "planner_open_loop_episodes": len(blind_paths), "paths": []}
    for k, path in enumerate(blind_paths[: a.starts]):
        wp, train_score = optimise(path[0], path[a.every::a.every], train, T, step, radius, size, a.iterations, rng)
        best = path_from_waypoints(path[0], wp, T, step)
        flown_train = sighted(path, train, radius)
        if train_score < flown_train:  # the waypoints' polyline started below the flight itself
            best, train_score = path, flown_train
        result["paths"].append({"from": f"{a.planner} #{k + 1}", "flown_train": flown_train,
                                "flown_test": sighted(path, test, radius), "optimised_train": train_score,
                                "optimised_test": sighted(best, test, radius)})
    if a.json:
        print(json.dumps(result))
    else:
        print(f"{result['scenario']}: T {T}, {len(trails)} trails; {a.planner} found all on "
              f"{100 * found:.1f} % of {len(flown)} episodes ({len(blind_paths)} never sighted anything)")
        if not blind_paths:
            print(f"  it sighted the formation on every episode: no open-loop flight to start from")
        for p in result["paths"]:
            print(f"  from {p['from']}: its path sights {100 * p['flown_test']:.1f} % of held-out trails; "
                  f"optimised {100 * p['optimised_train']:.1f} % on the training half, "
                  f"{100 * p['optimised_test']:.1f} % held out")
    return 0


if __name__ == "__main__":
    sys.exit(main())

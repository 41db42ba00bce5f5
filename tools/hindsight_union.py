#!/usr/bin/env python3
"""Every searcher at once, in hindsight (docs/agent.md, issue 25): on issue 25's real-scale units
(the nine maps, 200 seeds from 1 000 000 each, and the 200 random real-scale evaluation missions,
one episode each, seed 1 000 000: tools/learned-proof.sh's), each planner's episodes side by side,
and the found-all of the pool when an episode counts as found if any of a set of planners found
all on it (found-all as the benchmark counts it: every target visited; a lost return is
measured apart, SCALE.md).

  tools/hindsight_union.py fly OUT [--cli build/app/seeker-cli] [--planners A,B,...] [--jobs 2]
                                [--maps M1,M2,...] [--missions N]
      flies `seeker-cli evaluate --json --no-store` for every unit and planner into OUT (a unit
      whose file is there is not flown again, so a stopped run resumes; the random missions are
      generated into OUT/rs by tools/eval-missions.sh, as tools/learned-proof.sh's);
  tools/hindsight_union.py table OUT [--planners A,B,...] [--json]
      prints each planner's found-all, the unions of the first 2, 3, ... planners, and how many of
      one planner's failures another shares.
"""
import argparse
import json
import os
import subprocess
import sys
from concurrent.futures import ThreadPoolExecutor

PLANNERS = ["belief-lookahead", "generalist-lookahead", "generalist", "belief-greedy", "lawnmower", "expanding-square"]
MAPS = ["field-large", "field3-noisy", "field2-endurance", "field1", "field2", "field3", "field4", "field3-targets-12",
        "geo-tempelhof"]
MISSIONS = 200
SEED = 1_000_000
HERE = os.path.dirname(os.path.abspath(__file__))


def units(maps=None, missions=MISSIONS):
    """(name, scenario path relative to the scenarios folder or OUT/rs, episodes) of every unit."""
    maps = MAPS if maps is None else maps
    return [(m, ("scenarios", m + ".json"), 200) for m in maps] + [(f"rs{k}", ("rs", f"m{k}.json"), 1) for k in range(missions)]


def found(path):
    """One bool per episode of an `evaluate --json` file: every target visited (the engine's
    episode_success; a flight lost on its way home after that still found all, as in the benchmark)."""
    with open(path) as f:
        eps = json.load(f)["episodes"]
    return [bool(e["episode_success"] >= 1) for e in eps]


def fly(args):
    scenarios = os.path.join(HERE, "..", "scenarios")
    cmd = ["bash", os.path.join(HERE, "eval-missions.sh"), "field", os.path.join(args.out, "rs"), "0", str(args.missions), args.cli]
    if subprocess.run(cmd, stdout=subprocess.DEVNULL).returncode != 0:
        sys.exit("hindsight_union: the random real-scale missions could not be generated (above)")
    jobs = []
    for p in args.planners:
        for name, (where, file), episodes in units(args.maps, args.missions):
            src = os.path.join(scenarios if where == "scenarios" else os.path.join(args.out, "rs"), file)
            jobs.append((src, p, episodes, os.path.join(args.out, f"{name}-{p}.json")))

    def run(job):
        src, planner, episodes, out = job
        if os.path.exists(out) and os.path.getsize(out) > 0:
            return None
        cmd = [args.cli, "evaluate", src, "--planner", planner, "--episodes", str(episodes), "--seed", str(SEED), "--json",
               "--no-store"]
        env = dict(os.environ, OPENBLAS_NUM_THREADS="1")
        with open(out + ".part", "w") as f:
            r = subprocess.run(cmd, stdout=f, stderr=subprocess.PIPE, text=True, env=env)
        if r.returncode != 0:
            return f"{os.path.basename(src)} {planner}: exit {r.returncode}: {r.stderr.strip()}"
        os.replace(out + ".part", out)
        return None

    with ThreadPoolExecutor(max_workers=args.jobs) as ex:
        errors = [e for e in ex.map(run, jobs) if e]
    for e in errors:
        print("hindsight_union: " + e, file=sys.stderr)
    return 1 if errors else 0


def load(out_dir, planners, maps=None, missions=MISSIONS):
    """{unit: {planner: [bool]}} for the units every planner has flown, with the same episodes."""
    rows = {}
    for name, _, _ in units(maps, missions):
        got = {}
        for p in planners:
            path = os.path.join(out_dir, f"{name}-{p}.json")
            if os.path.exists(path) and os.path.getsize(path) > 0:
                got[p] = found(path)
        if len(got) == len(planners):
            if len({len(v) for v in got.values()}) != 1:
                sys.exit(f"hindsight_union: {name}: the planners' files hold different episode counts")
            rows[name] = got
    return rows


def union(rows, names, planners):
    """(episodes, found by any of planners) over the named units."""
    n = s = 0
    for u in names:
        for i in range(len(rows[u][planners[0]])):
            n += 1
            s += any(rows[u][p][i] for p in planners)
    return n, s


def shared(rows, a, b):
    """(a's failures, of them also b's) over every unit."""
    fa = fb = 0
    for got in rows.values():
        for x, y in zip(got[a], got[b]):
            if not x:
                fa += 1
                fb += not y
    return fa, fb


def table(args):
    rows = load(args.out, args.planners, args.maps, args.missions)
    if not rows:
        sys.exit(f"hindsight_union: no unit in {args.out} has every planner's episodes (fly first)")
    groups = {"nine maps": [u for u in rows if not u.startswith("rs")], "random missions": [u for u in rows if u.startswith("rs")],
              "pool": list(rows)}
    result = {"units": len(rows), "groups": {}, "shared": []}
    for g, names in groups.items():
        if not names:
            continue
        entry = {"single": {}, "unions": []}
        for p in args.planners:
            n, s = union(rows, names, [p])
            entry["single"][p] = {"episodes": n, "found_all_percent": 100.0 * s / n}
        for k in range(2, len(args.planners) + 1):
            n, s = union(rows, names, args.planners[:k])
            entry["unions"].append({"planners": args.planners[:k], "episodes": n, "found_all_percent": 100.0 * s / n, "missed": n - s})
        result["groups"][g] = entry
    for a in args.planners:
        for b in args.planners:
            if a != b:
                fa, fb = shared(rows, a, b)
                result["shared"].append({"planner": a, "failures": fa, "also": b, "shared": fb})
    if args.json:
        print(json.dumps(result, indent=1))
        return 0
    print(f"{len(rows)} units with every planner's episodes")
    for g, entry in result["groups"].items():
        print(f"== {g}")
        for p, v in entry["single"].items():
            print(f"  {p:24s} {v['found_all_percent']:5.1f} % of {v['episodes']}")
        for v in entry["unions"]:
            print(f"  any of the first {len(v['planners'])}: {v['found_all_percent']:5.1f} % ({v['missed']} missed)")
    print("== failures shared")
    for v in result["shared"]:
        pct = 100.0 * v["shared"] / v["failures"] if v["failures"] else 0.0
        print(f"  {v['planner']} fails {v['failures']}; {v['also']} too on {v['shared']} ({pct:.0f} %)")
    return 0


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    sub = ap.add_subparsers(dest="cmd", required=True)
    f = sub.add_parser("fly")
    f.add_argument("out")
    f.add_argument("--cli", default=os.path.join(HERE, "..", "build", "app", "seeker-cli"))
    f.add_argument("--jobs", type=int, default=2)
    t = sub.add_parser("table")
    t.add_argument("out")
    t.add_argument("--json", action="store_true")
    for p in (f, t):
        p.add_argument("--planners", type=lambda s: [x for x in s.split(",") if x], default=PLANNERS)
        p.add_argument("--maps", type=lambda s: [x for x in s.split(",") if x], default=MAPS, help="the shipped maps flown (200 seeds each)")
        p.add_argument("--missions", type=int, default=MISSIONS, help="random real-scale missions (one episode each)")
    args = ap.parse_args(argv)
    if args.cmd == "fly" and args.jobs < 1:
        ap.error("--jobs must be at least 1")
    if args.missions < 0:
        ap.error("--missions must be 0 or more")
    return fly(args) if args.cmd == "fly" else table(args)


if __name__ == "__main__":
    sys.exit(main())

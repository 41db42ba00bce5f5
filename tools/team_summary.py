#!/usr/bin/env python3
"""Summarises tools/team-missions.sh's JSON lines (issue 28's proof): per team size and planner,
found-all pooled over missions and seeds, the median steps, the median of UAV 1 alone's steps
with the same planner (reconstructed from speed_up), the team's median over the best single
planner's, separation-free episodes, the median ratio to the team lower bound and the median
decision time per step. Usage: tools/team_summary.py FILE.jsonl"""
import json
import statistics
import sys
from collections import defaultdict


def main(path):
    rows = defaultdict(lambda: defaultdict(list))  # [uavs][planner] -> per-mission dicts
    missions = defaultdict(set)
    for line in open(path):
        line = line.strip()
        if not line:
            continue
        for table in json.loads(line):
            n = table.get("uavs", 1)
            missions[n].add(table["scenario"])
            T = table["max_steps"]
            for r in table["rows"]:
                solo = r["speed_up"] * r["median_steps"] if r.get("speed_up") else None
                rows[n][r["planner"]].append({"found": r["found_all_percent"], "steps": r["median_steps"], "solo": solo, "T": T,
                                               "sep": r["separation_free_percent"], "bound": r.get("median_ratio_to_bound"),
                                               "ms": r["decision_ms_per_step"]})
    for n in sorted(rows):
        # The best single-UAV planner on these missions: found-all (solo steps below T), then median steps.
        solo_rank = []
        for p, v in rows[n].items():
            solos = [x["solo"] for x in v if x["solo"] is not None]
            if solos:
                found = 100.0 * sum(1 for x in v if x["solo"] is not None and x["solo"] < x["T"]) / len(v)
                solo_rank.append((-found, statistics.median(solos), p, found))
        solo_rank.sort()
        best = solo_rank[0] if solo_rank else None
        print(f"team of {n}: {len(missions[n])} missions")
        if best:
            print(f"  best single-UAV planner (UAV 1 alone): {best[2]}, found-all {best[3]:.1f} %, median {best[1]:.1f} steps")
        print(f"  {'planner':18s} {'found-all':>9s} {'median':>7s} {'alone':>7s} {'/best1':>7s} {'no sep':>7s} {'/bound':>7s} {'ms/step':>8s}")
        for p, v in rows[n].items():
            found = statistics.mean(x["found"] for x in v)
            med = statistics.median(x["steps"] for x in v)
            solos = [x["solo"] for x in v if x["solo"] is not None]
            bounds = [x["bound"] for x in v if x["bound"] is not None]
            rel = med / best[1] if best else float("nan")
            print(f"  {p:18s} {found:9.1f} {med:7.1f} {statistics.median(solos) if solos else float('nan'):7.1f} {rel:7.2f} "
                  f"{statistics.mean(x['sep'] for x in v):7.1f} {statistics.median(bounds) if bounds else float('nan'):7.2f} "
                  f"{statistics.median(x['ms'] for x in v):8.2f}")


if __name__ == "__main__":
    main(sys.argv[1])

#!/usr/bin/env python3
"""Tables of the generalist's proof from tools/generalist-proof.sh's JSON (Markdown on stdout)."""
import json
import statistics
import sys
from pathlib import Path

out = Path(sys.argv[1])
CLASSICAL = ("lawnmower", "expanding-square", "belief-greedy")


def rows(table):
    return {r["planner"]: r for r in table["rows"]}


def cell(r):
    return "%.1f / %g / %.2f" % (r["found_all_percent"], r["median_steps"], r["hits_per_episode"])


def pooled(tables):
    """The held-out missions, one episode each: found-all %, median steps, hits, median ratio."""
    by = {}
    for t in tables:
        for name, r in rows(t).items():
            by.setdefault(name, []).append(r)
    res = {}
    for name, rs in by.items():
        res[name] = {
            "found_all_percent": statistics.mean(r["found_all_percent"] for r in rs),
            "median_steps": statistics.median(r["median_steps"] for r in rs),
            "hits_per_episode": statistics.mean(r["hits_per_episode"] for r in rs),
            "median_ratio_to_oracle": statistics.median(r["median_ratio_to_oracle"] for r in rs),
        }
    return res


def line(name, r):
    gen = r["policy"]
    best = min((r[c] for c in CLASSICAL), key=lambda x: (x["median_steps"], -x["found_all_percent"]))
    ratio = gen["median_steps"] / best["median_steps"] if best["median_steps"] else float("nan")
    return "| %s | %s | %s | %s | %s | %.2f | %.2f | %.2f |" % (
        name, cell(gen), cell(r["lawnmower"]), cell(r["expanding-square"]), cell(r["belief-greedy"]), ratio,
        gen["median_ratio_to_oracle"], r["oracle"]["median_steps"])


def policy_key(rs):
    for k in list(rs):
        if k not in CLASSICAL and k != "oracle":
            rs["policy"] = rs.pop(k)
    return rs


print("| missions | generalist | lawnmower | expanding-square | belief-greedy | steps / best classical | generalist / oracle (median per seed) | oracle median steps |")
print("|---|---|---|---|---|---|---|---|")
missions = json.loads((out / "missions.json").read_text())
print(line("200 held-out random missions" if len(missions) == 200 else "%d held-out random missions" % len(missions),
           policy_key(pooled(missions))))
for t in json.loads((out / "search.json").read_text()) + json.loads((out / "env.json").read_text()):
    print(line("%s (%d seeds)" % (t["scenario"], t["episodes"]), policy_key(rows(t))))
print()
print("| map (seeds 1..20) | generalist found-all % | steps | path | hits |")
print("|---|---|---|---|---|")
for e in range(1, 5):
    p = out / ("env%d-table2.json" % e)
    if p.exists():
        d = json.loads(p.read_text())
        print("| env%d | %.1f | %.1f | %.2f | %.2f |" % (e, d["episode_success_rate"], d["steps"], d["path_length"], d["obstacle_hits_per_episode"]))

#!/usr/bin/env python3
"""Issue 25's proof tables (docs/results.md, "Round 3's file") from tools/learned-proof.sh's JSON.

Usage: tools/learned_proof.py --fields F.json... --classic C.json... [--env E.json...]

Each file is `seeker-cli benchmark --json` output (a list of tables, one per scenario). Tables of
the same scenario from several files (seed ranges flown apart) are merged. Prints, as Markdown:
each scenario's row per planner (found-all %, median steps to the last visit with T where not all
were found, hits per episode, decision ms per step), then per group the pooled figures the bars
are about: found-all % over all episodes, the median of all episodes' steps, each planner's median
over belief-lookahead's, the share of episodes without a hit (at least 1 - hits / episodes: an
episode with a hit has one or more) and the decision time over belief-lookahead's.
"""
import json
import sys

from field_results import median, steps_of

REFERENCE = "belief-lookahead"


def merged(files):
    """Scenario -> planner -> {episodes, found, steps, hits, decision_ms x episodes}, in order."""
    out = {}
    for f in files:
        with open(f) as fh:
            tables = json.load(fh)
        for t in tables if isinstance(tables, list) else [tables]:
            s = out.setdefault(t["scenario"], {"T": t["max_steps"], "seeds": [], "rows": {}})
            s["seeds"].append((t["seed"], t["episodes"]))
            for r in t["rows"]:
                p = s["rows"].setdefault(r["planner"], {"episodes": 0, "found": 0.0, "steps": [], "hits": 0.0, "ms": 0.0})
                n = r["episodes"]
                p["episodes"] += n
                p["found"] += r["found_all_percent"] * n / 100.0
                p["steps"] += steps_of(r, t["max_steps"])
                p["hits"] += r["hits_per_episode"] * n
                p["ms"] += r["decision_ms_per_step"] * n
    return out


def seeds_of(s):
    runs = sorted(s["seeds"])
    first, total = runs[0][0], sum(n for _, n in runs)
    return f"{total} seeds from {first}" if len(runs) == 1 or all(runs[i][0] + runs[i][1] == runs[i + 1][0] for i in range(len(runs) - 1)) else f"{total} seeds"


def is_random(name):
    return "mission-level" in name  # scenario generate --mission names its missions so


def per_scenario(group):
    group = {k: v for k, v in group.items() if not is_random(k)}
    if not group:
        return
    planners = list(next(iter(group.values()))["rows"])
    print("| scenario | " + " | ".join(planners) + " |")
    print("|---|" + "---|" * len(planners))
    for name, s in group.items():
        cells = []
        for p in planners:
            r = s["rows"].get(p)
            cells.append("" if not r else "%.1f, %g, %.2f, %.2f ms" % (100.0 * r["found"] / r["episodes"], median(r["steps"]),
                                                                       r["hits"] / r["episodes"], r["ms"] / r["episodes"]))
        print(f"| {name} ({seeds_of(s)}, T = {s['T']}) | " + " | ".join(cells) + " |")


def pooled(group, label):
    tot = {}
    for s in group.values():
        for p, r in s["rows"].items():
            t = tot.setdefault(p, {"episodes": 0, "found": 0.0, "steps": [], "hits": 0.0, "ms": 0.0})
            for k in ("episodes", "found", "hits", "ms"):
                t[k] += r[k]
            t["steps"] += r["steps"]
    ref = tot.get(REFERENCE)
    print(f"\n**Pooled: {label}** ({len(group)} scenarios)\n")
    print("| planner | episodes | found-all % | median steps | / belief-lookahead's | no hit, at least | decision ms | / belief-lookahead's |")
    print("|---|---|---|---|---|---|---|---|")
    for p, t in tot.items():
        m, ms = median(t["steps"]), t["ms"] / t["episodes"]
        ratio = "%.2f" % (m / median(ref["steps"])) if ref else ""
        dratio = "%.3f" % (ms / (ref["ms"] / ref["episodes"])) if ref else ""
        print(f"| {p} | {t['episodes']} | {100.0 * t['found'] / t['episodes']:.1f} | {m:g} | {ratio} | "
              f"{100.0 * max(0.0, 1.0 - t['hits'] / t['episodes']):.1f} % | {ms:.2f} | {dratio} |")


def main(argv):
    groups, current = {}, None
    for a in argv:
        if a.startswith("--"):
            current = a[2:]
            groups.setdefault(current, [])
        elif current is None:
            sys.exit("give --fields, --classic or --env before the files")
        else:
            groups[current].append(a)
    for label, files in groups.items():
        g = merged(files)
        print(f"\n### {label}\n")
        per_scenario(g)
        maps = {k: v for k, v in g.items() if not is_random(k)}
        randoms = {k: v for k, v in g.items() if is_random(k)}
        if maps and randoms:
            pooled(maps, f"{label}: the shipped maps")
            pooled(randoms, f"{label}: {len(randoms)} random evaluation missions")
        pooled(g, f"{label}: all")


if __name__ == "__main__":
    main(sys.argv[1:])

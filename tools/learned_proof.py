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
import sys

from field_results import Pool, pool_tables, read_tables

REFERENCE = "belief-lookahead"


def merged(files):
    """Scenario -> {T, seed runs, planner -> Pool}, in order: a scenario's tables from several
    files (seed ranges flown apart) pooled together."""
    out = {}
    for f in files:
        for t in read_tables(f):
            s = out.setdefault(t["scenario"], {"T": t["max_steps"], "seeds": [], "rows": {}})
            s["seeds"].append((t["seed"], t["episodes"]))
            for p, q in pool_tables([t]).items():
                s["rows"].setdefault(p, Pool()).merge(q)
    return out


def seeds_of(s):
    """"N seeds from S" when the runs' seed ranges follow on from each other, else "N seeds"."""
    runs = sorted(s["seeds"])
    total = sum(n for _, n in runs)
    contiguous = all(seed + n == next_seed for (seed, n), (next_seed, _) in zip(runs, runs[1:]))
    return f"{total} seeds from {runs[0][0]}" if contiguous else f"{total} seeds"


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
            q = s["rows"].get(p)
            cells.append("" if not q else "%.1f, %g, %.2f, %.2f ms" % (q.found_all(), q.median_steps(), q.hits / q.episodes, q.ms / q.episodes))
        print(f"| {name} ({seeds_of(s)}, T = {s['T']}) | " + " | ".join(cells) + " |")


def pooled(group, label):
    tot = {}
    for s in group.values():
        for p, q in s["rows"].items():
            tot.setdefault(p, Pool()).merge(q)
    ref = tot.get(REFERENCE)
    print(f"\n**Pooled: {label}** ({len(group)} scenarios)\n")
    print("| planner | episodes | found-all % | median steps | / belief-lookahead's | no hit, at least | decision ms | / belief-lookahead's |")
    print("|---|---|---|---|---|---|---|---|")
    for p, t in tot.items():
        m, ms = t.median_steps(), t.ms / t.episodes
        ratio = "%.2f" % (m / ref.median_steps()) if ref else ""
        dratio = "%.3f" % (ms / (ref.ms / ref.episodes)) if ref else ""
        print(f"| {p} | {t.episodes} | {t.found_all():.1f} | {m:g} | {ratio} | "
              f"{100.0 * max(0.0, 1.0 - t.hits / t.episodes):.1f} % | {ms:.2f} | {dratio} |")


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

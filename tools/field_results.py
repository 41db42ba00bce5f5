#!/usr/bin/env python3
"""docs/results.md's real-scale tables from `seeker-cli benchmark --json` output (issue 24).

Usage: tools/field_results.py TABLE.json... [--missions MISSIONS.jsonl]
Prints one markdown table per scenario (found-all %, median and p90 steps, ratio to the
oracle, time-discounted score, lost %, POS at T/4 and T/2) and the pooled figures the issue's
bars are about: found-all and median steps of every planner over all episodes of all files,
and belief-lookahead's median against the best of lawnmower, expanding-square and
belief-greedy. Each planner's steps per episode are read back from its found_all_curve (the
share of episodes with every target found by each step; T where not all were found).
"""
import json
import os
import sys

HEURISTICS = ("lawnmower", "expanding-square", "belief-greedy")


def steps_of(row, T):
    """Every episode's steps to the last visit (T when not all found), from the curve."""
    n, curve, out, before = row["episodes"], row["found_all_curve"], [], 0.0
    for t, share in enumerate(curve):
        k = round((share - before) * n / 100.0)
        out += [t] * k
        before = share
    return out + [T] * (n - len(out))


def median(v):
    v = sorted(v)
    m = len(v) // 2
    return (v[m] if len(v) % 2 else 0.5 * (v[m - 1] + v[m])) if v else float("nan")


def table(t):
    T = t["max_steps"]
    print(f"\n**{t['scenario']}** ({t['episodes']} seeds from {t['seed']}, T = {T})\n")
    print("| planner | found-all % | median | p90 | /oracle | score | lost % | POS(T/4) | POS(T/2) |")
    print("|---|---|---|---|---|---|---|---|---|")
    for r in t["rows"]:
        pos = r.get("pos_curve") or []
        q = lambda f: f"{pos[int(T * f)]:.0f}" if pos else "-"
        ratio = r["median_ratio_to_oracle"]
        name = r["planner"] + (" *" if r["best"] else "")
        print(f"| {name} | {r['found_all_percent']:.1f} | {r['median_steps']:.1f} | {r['p90_steps']:.1f} | "
              f"{'-' if ratio is None else f'{ratio:.2f}'} | {r['discounted_score']:.3f} | {r['lost_percent']:.1f} | {q(0.25)} | {q(0.5)} |")


class Pool:
    """One planner's episodes gathered over benchmark rows: their count, how many found every
    target, each one's steps (from the curve), and the sums of hits, decision ms and score."""

    def __init__(self):
        self.episodes, self.found, self.steps, self.hits, self.ms, self.score = 0, 0.0, [], 0.0, 0.0, 0.0

    def add(self, row, T):
        n = row["episodes"]
        self.episodes += n
        self.found += row["found_all_percent"] * n / 100.0
        self.steps += steps_of(row, T)
        self.hits += row.get("hits_per_episode", 0.0) * n
        self.ms += row.get("decision_ms_per_step", 0.0) * n
        self.score += row.get("discounted_score", 0.0) * n

    def merge(self, other):
        self.episodes += other.episodes
        self.found += other.found
        self.steps += other.steps
        self.hits += other.hits
        self.ms += other.ms
        self.score += other.score

    def found_all(self):
        return 100.0 * self.found / self.episodes

    def median_steps(self):
        return median(self.steps)


def pool_tables(tables):
    """Planner -> Pool over every row of the tables (benchmark --json tables), in first-seen order."""
    out = {}
    for t in tables:
        for r in t["rows"]:
            out.setdefault(r["planner"], Pool()).add(r, t["max_steps"])
    return out


def read_tables(path):
    """The tables of one `seeker-cli benchmark --json` file (a list, or one table). A file that is
    not one (empty: a run still writing it or stopped; damaged; another program's) ends the tool
    with a sentence naming it, not a traceback."""
    try:
        with open(path) as fh:
            tables = json.load(fh)
    except OSError as e:
        raise SystemExit(f"{path}: cannot be read: {e.strerror}")
    except (json.JSONDecodeError, UnicodeDecodeError) as e:
        why = "empty (a run still writing it, or stopped?)" if os.path.getsize(path) == 0 else f"not JSON ({e})"
        raise SystemExit(f"{path}: not a benchmark table: {why}")
    tables = tables if isinstance(tables, list) else [tables]
    if not all(isinstance(t, dict) and isinstance(t.get("rows"), list) and "max_steps" in t for t in tables):
        raise SystemExit(f"{path}: not a benchmark table: no rows and max_steps (seeker-cli benchmark --json writes them)")
    return tables


def pooled(tables, label):
    pools = pool_tables(tables)
    print(f"\n**Pooled: {label}** ({len(tables)} scenarios)\n")
    print("| planner | episodes | found-all % | median steps |")
    print("|---|---|---|---|")
    for p, q in pools.items():
        print(f"| {p} | {q.episodes} | {q.found_all():.1f} | {q.median_steps():.1f} |")
    if "belief-lookahead" in pools:
        best = min((pools[h].median_steps(), h) for h in HEURISTICS if h in pools)
        la = pools["belief-lookahead"].median_steps()
        line = f"\nbelief-lookahead's pooled median {la:.1f} is {la / best[0]:.2f}x the best heuristic's ({best[1]}, {best[0]:.1f})"
        if "oracle" in pools:
            line += f" and {la / pools['oracle'].median_steps():.2f}x the oracle's ({pools['oracle'].median_steps():.1f})"
        print(line + ".")


def main(argv):
    files, missions = [], None
    i = 0
    while i < len(argv):
        if argv[i] == "--missions":
            missions, i = argv[i + 1], i + 2
        else:
            files.append(argv[i])
            i += 1
    tables = []
    for f in files:
        tables += read_tables(f)
    for t in tables:
        table(t)
    if tables:
        pooled(tables, "the shipped real-scale maps")
    if missions:
        with open(missions) as fh:
            ms = [json.loads(line)[0] for line in fh if line.strip()]
        pooled(ms, f"{len(ms)} random real-scale evaluation missions")
        pooled(tables + ms, "maps and missions together")


if __name__ == "__main__":
    main(sys.argv[1:])

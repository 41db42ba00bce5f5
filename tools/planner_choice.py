#!/usr/bin/env python3
"""resources/policies/planner-choice.json from `seeker-cli benchmark --json` tables (issue 25).

Usage: tools/planner_choice.py --source TEXT [--command TEXT] --classic A.json... --field B.json... > planner-choice.json

--source is what the CLI and the desktop say after the figures (what was measured, at which
commit); --command, the commands that measured it, is kept in the file for whoever re-measures.

Pools every planner's episodes over the tables of each scale (the classic maps up to 100 units a
side, the real-scale fields), as tools/field_results.py does: found-all % over all episodes and
the median of the steps to the last visit (T where not all were found), read back from each row's
found_all_curve, and the mean time-discounted score. Seeker's CLI and desktop default to the
planner with the highest found-all, then the fewest steps, then the highest score, of a mission's
scale (engine/eval/planner_choice.h).
"""
import json
import sys

from field_results import median, steps_of


def pool(files):
    steps, found, n, score = {}, {}, {}, {}
    for f in files:
        with open(f) as fh:
            tables = json.load(fh)
        for t in tables if isinstance(tables, list) else [tables]:
            for r in t["rows"]:
                p = r["planner"]
                steps.setdefault(p, []).extend(steps_of(r, t["max_steps"]))
                found[p] = found.get(p, 0.0) + r["found_all_percent"] * r["episodes"] / 100.0
                n[p] = n.get(p, 0) + r["episodes"]
                score[p] = score.get(p, 0.0) + r["discounted_score"] * r["episodes"]
    return [{"planner": p, "episodes": n[p], "found_all": round(100.0 * found[p] / n[p], 1), "median_steps": median(steps[p]),
             "score": round(score[p] / n[p], 3)} for p in steps]


def main(argv):
    source, command, scale, files = "", "", None, {"classic": [], "field": []}
    i = 0
    while i < len(argv):
        a = argv[i]
        if a in ("--source", "--command"):
            if a == "--source":
                source = argv[i + 1]
            else:
                command = argv[i + 1]
            i += 2
            continue
        if a in ("--classic", "--field"):
            scale = a[2:]
        elif scale:
            files[scale].append(a)
        else:
            sys.exit("give --classic or --field before the files")
        i += 1
    out = {"format": "seeker-planner-choice", "version": 1, "source": source, "command": command,
           "scales": {k: pool(v) for k, v in files.items() if v}}
    print(json.dumps(out, indent=2))


if __name__ == "__main__":
    main(sys.argv[1:])

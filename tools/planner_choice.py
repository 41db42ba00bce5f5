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

from field_results import pool_tables, read_tables


def pool(files):
    pools = pool_tables([t for f in files for t in read_tables(f)])
    return [{"planner": p, "episodes": q.episodes, "found_all": round(q.found_all(), 1), "median_steps": q.median_steps(),
             "score": round(q.score / q.episodes, 3)} for p, q in pools.items()]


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

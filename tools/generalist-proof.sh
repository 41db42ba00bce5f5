#!/usr/bin/env bash
# The generalist's proof figures (docs/results.md, "The generalist"): the shipped policy beside the
# classical search planners and the oracle on the same seeds of
#   - 200 held-out random missions (tools/eval-missions.sh classic: evaluation seeds
#     1 000 000 + k, clutter level 1 + k mod 4, 3 targets; one episode each, seed 1),
#   - search1..search4 (200 seeds each, from 1),
#   - env1..env4, the paper's maps, on seeds 1..20 (those of Table II, whose DDPG rows are the
#     per-map policies) and 1..200.
# Usage: tools/generalist-proof.sh [POLICY] [OUT_DIR]   (defaults: the shipped file, /tmp/seeker-proof)
set -euo pipefail
here="$(cd "$(dirname "$0")/.." && pwd)"
cli="${SEEKER_CLI:-$here/build/app/seeker-cli}"
policy="${1:-$here/resources/policies/generalist.policy}"
out="${2:-/tmp/seeker-proof}"
missions="${MISSIONS:-200}"
planners=oracle,lawnmower,expanding-square,belief-greedy
bash "$here/tools/eval-missions.sh" classic "$out/missions" 0 "$missions" "$cli"
"$cli" benchmark "$out"/missions/m*.json --planners "$planners" --policy "$policy" --episodes 1 --json --no-store >"$out/missions.json"
"$cli" benchmark "$here"/scenarios/search{1,2,3,4}.json --planners "$planners" --policy "$policy" --episodes 200 --json --no-store >"$out/search.json"
"$cli" benchmark "$here"/scenarios/env{1,2,3,4}.json --planners "$planners" --policy "$policy" --episodes 200 --json --no-store >"$out/env.json"
for e in 1 2 3 4; do
    "$cli" evaluate "$here/scenarios/env$e.json" --policy "$policy" --episodes 20 --seed 1 --json --no-store >"$out/env$e-table2.json"
done
python3 "$here/tools/generalist_proof.py" "$out"

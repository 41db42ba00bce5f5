#!/usr/bin/env bash
# How the shipped search scenarios were made, once (SEARCH.md, "Shipped search scenarios"):
# tools/search-base.json's layout (a 25 x 25 prior in one corner, the formation roaming the whole
# world, a 10 x 10 UAV start area in the opposite corner, occlusion) with clutter of levels 1..4
# that may fall in the prior. T is set inside each map's window from tools/calibrate-search.sh
# (docs/results.md, "Search missions need search"): 40 steps for the deterministic maps, whose
# windows all hold 40 with 17 or more steps to spare on either side. search3-noisy has no window
# with search3's 25 x 25 prior (at T = 75 the best blind path finds all on 60 %, belief-greedy on
# 94 %), so it takes the same map with a 32 x 32 prior (tools/search-noisy-base.json) and
# T = 105, inside its window of 100 to 120. They are fixed files now: results and determinism hashes refer to
# their exact content, so do not rerun this to "refresh" them.
set -euo pipefail
cli=${1:-build/app/seeker-cli}
cd "$(dirname "$0")/.."
base=tools/search-base.json
for level in 1 2 3 4; do
  "$cli" scenario generate --base "$base" --clutter-prior --level "$level" --seed $((level * 101)) \
    --steps 40 --name "search$level" -o "scenarios/search$level.json"
done
for h in 5 8 12; do
  "$cli" scenario generate --base "$base" --clutter-prior --level 3 --seed 303 --targets "$h" \
    --steps 40 --name "search3-targets-$h" -o "scenarios/search3-targets-$h.json"
done
"$cli" scenario generate --base tools/search-noisy-base.json --clutter-prior --level 3 --seed 303 --detection probabilistic \
  --steps 105 --name "search3-noisy" -o "scenarios/search3-noisy.json"

#!/usr/bin/env bash
# How the shipped search scenarios were made, once (SEARCH.md, "Shipped search scenarios"):
# tools/search-base.json's layout (a 25 x 25 prior in one corner, the formation roaming the whole
# world, a 10 x 10 UAV start area in the opposite corner, occlusion, T = 60) with clutter of
# levels 1..4 that may fall in the prior. They are fixed files now: results and determinism
# hashes refer to their exact content, so do not rerun this to "refresh" them.
set -euo pipefail
cli=${1:-build/app/seeker-cli}
cd "$(dirname "$0")/.."
base=tools/search-base.json
for level in 1 2 3 4; do
  "$cli" scenario generate --base "$base" --clutter-prior --level "$level" --seed $((level * 101)) \
    --name "search$level" -o "scenarios/search$level.json"
done
for h in 5 8 12; do
  "$cli" scenario generate --base "$base" --clutter-prior --level 3 --seed 303 --targets "$h" \
    --name "search3-targets-$h" -o "scenarios/search3-targets-$h.json"
done
"$cli" scenario generate --base "$base" --clutter-prior --level 3 --seed 303 --detection probabilistic \
  --name "search3-noisy" -o "scenarios/search3-noisy.json"

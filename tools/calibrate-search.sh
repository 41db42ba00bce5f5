#!/usr/bin/env bash
# Does each shipped search scenario need search, and for which T? (SEARCH.md: the best fixed
# path flown blind, chosen on 100 seeds, finds all within T on at most 60 % of 200 other seeds,
# while lawnmower or belief-greedy finds all on at least 95 %.) Prints each map's window of T;
# tools/make-search-scenarios.sh sets T inside it. Takes about 20 s per map on one core.
set -euo pipefail
cli=${1:-build/app/seeker-cli}
cd "$(dirname "$0")/.."
for f in scenarios/search1.json scenarios/search2.json scenarios/search3.json scenarios/search4.json \
         scenarios/search3-targets-5.json scenarios/search3-targets-8.json scenarios/search3-targets-12.json \
         scenarios/search3-noisy.json; do
  echo "== $f"
  horizon=80
  case "$f" in *noisy*) horizon=130 ;; esac  # probabilistic detection needs longer episodes
  "$cli" scenario needs-search "$f" --train-seeds 100 --test-seeds 200 --horizon "$horizon" 2>/dev/null
done

#!/usr/bin/env bash
# The planners on random real-scale evaluation missions (SCALE.md; issue 24's proof): missions
# drawn by tools/eval-missions.sh field (evaluation seeds 1000000 + k, clutter level 1 + k % 4),
# each flown on the same episode seeds by every planner; prints one JSON line per mission
# (benchmark --json). Usage: tools/field-missions.sh MISSIONS EPISODES [CLI]
set -euo pipefail
missions=${1:-40}
episodes=${2:-5}
cli=${3:-build/app/seeker-cli}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
for ((k = 0; k < missions; k++)); do
  bash "$(dirname "$0")/eval-missions.sh" field "$tmp" "$k" 1 "$cli"
  "$cli" benchmark "$tmp/m$k.json" --episodes "$episodes" --seed 1000000 --no-store \
    --planners oracle,lawnmower,expanding-square,belief-greedy,belief-lookahead --json | tr -d '\n'
  echo
done

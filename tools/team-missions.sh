#!/usr/bin/env bash
# The team planners on random real-scale evaluation missions (SCALE.md, "Teams"; issue 28's
# proof): missions drawn by tools/eval-missions.sh field with --uavs N (evaluation seeds
# 1000000 + k, clutter level 1 + k % 4), flown by teams of each size in SIZES (default 2 4)
# from the mission's one launch area; each benchmark also flies UAV 1 alone on the same seeds and
# computes the team lower bound. Prints one JSON line per mission and team size (benchmark
# --json, with "uavs"). Usage: tools/team-missions.sh MISSIONS EPISODES [CLI] [SIZES] [PLANNERS] [FIRST]
# (FIRST: the index of the first mission, default 0, so two runs can share the work.)
set -euo pipefail
missions=${1:-40}
episodes=${2:-1}
cli=${3:-build/app/seeker-cli}
sizes=${4:-2 4}
planners=${5:-lawnmower,expanding-square,belief-greedy,belief-lookahead}
first=${6:-0}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
for ((k = first; k < first + missions; k++)); do
  for n in $sizes; do
    bash "$(dirname "$0")/eval-missions.sh" field "$tmp/$n" "$k" 1 "$cli" --uavs "$n"
    "$cli" benchmark "$tmp/$n/m$k.json" --episodes "$episodes" --seed 1000000 --no-store --planners "$planners" --json | tr -d "\n"
    echo
  done
done

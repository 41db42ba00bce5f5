#!/usr/bin/env bash
# How the shipped scenarios were made, once. They are fixed files now: do not rerun this
# to "refresh" them, since results and determinism hashes refer to their exact content.
set -euo pipefail
cli=${1:-build/app/seeker-cli}
cd "$(dirname "$0")/.."
for level in 1 2 3 4; do
  "$cli" scenario generate --level "$level" --seed $((level * 11)) --name "env$level" -o "scenarios/env$level.json"
done
for h in 3 5 8 12; do
  "$cli" scenario generate --level 3 --seed 33 --targets "$h" --name "env3-targets-$h" -o "scenarios/env3-targets-$h.json"
done

#!/usr/bin/env bash
# How the shipped real-scale missions were made, once (SCALE.md, "Real-scale missions"): the
# layout of tools/field-base.json (a 165 x 165 field, a 60 x 60 prior toward the far corner, the
# formation roaming the whole field, the UAV taking off in the near corner, occlusion) and of
# tools/field-large-base.json (330 x 330, a 100 x 100 prior), with clutter at the classic maps'
# density (--clutter-per-area: a level's obstacle count is for 55 x 55). T was set from the
# measurements in docs/results.md ("Real-scale missions"): the best blind path of needs-search's
# family finds all on 14 % of field1's test seeds at any T up to 300, the oracle's p90 is 34 steps
# on the 165 fields and 71 on field-large (T/2 well above), and T is where belief-lookahead's
# found-all levels off (300 on the 165 fields, 400 with probabilistic detection, 600 on
# field-large). They are fixed files now: results refer to their exact content, so do not rerun
# this to "refresh" them.
set -euo pipefail
cli=${1:-build/app/seeker-cli}
cd "$(dirname "$0")/.."
gen() { "$cli" scenario generate --clutter-prior --clutter-per-area "$@"; }
for level in 1 2 3 4; do
  gen --base tools/field-base.json --level "$level" --seed $((level * 1001)) --steps 300 --name "field$level" -o "scenarios/field$level.json"
done
gen --base tools/field-large-base.json --level 2 --seed 2002 --steps 600 --name field-large -o scenarios/field-large.json
gen --base tools/field-base.json --level 3 --seed 3003 --steps 400 --detection probabilistic --name field3-noisy -o scenarios/field3-noisy.json
gen --base tools/field-base.json --level 3 --seed 3003 --steps 300 --targets 12 --name field3-targets-12 -o scenarios/field3-targets-12.json
gen --base tools/field-base.json --level 2 --seed 2002 --steps 300 --endurance 900 --return launch --name field2-endurance \
  -o scenarios/field2-endurance.json

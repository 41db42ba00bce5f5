#!/usr/bin/env bash
# Issue 25's proof (docs/results.md, "Round 3's file"): the learned planners beside belief-greedy
# and belief-lookahead on the same seeds, on missions never trained on (evaluation seeds from
# 1 000 000), two units at a time (both cores):
#   - the nine real-scale maps, 200 seeds from 1000000 each (field-large in two halves),
#   - 200 random real-scale missions (tools/eval-missions.sh field: seeds 1000000 + k, clutter
#     level 1 + k mod 4; one episode each, seed 1000000, as tools/field-missions.sh flies them),
#     in four units of 50,
#   - search1..4 and search3-noisy, 200 seeds from 1000000, with the lawnmower and expanding square,
#   - 200 random 55 x 55 missions (tools/eval-missions.sh classic: seeds 1000000 + k, level
#     1 + k mod 4, 3 targets; one episode each, seed 1, as tools/generalist-proof.sh flies them),
#     with the oracle,
#   - env1..env4, the paper's maps, seeds 1..20 (those of Table II), with the oracle.
# Then tools/learned_proof.py prints the tables. A unit whose JSON is there is not flown again,
# so a stopped run resumes. Usage: tools/learned-proof.sh [OUT_DIR] [CLI] [GENERALIST]
# (defaults /tmp/seeker-learned-proof, build/app/seeker-cli, the shipped file).
set -euo pipefail
here="$(cd "$(dirname "$0")/.." && pwd)"
if [[ "${1:-}" == --unit ]]; then  # one unit, as xargs runs it below: --unit OUT CLI GENERALIST UNIT
    out=$2 cli=$3 gen=$4 only=$5
else
    out="$(mkdir -p "${1:-/tmp/seeker-learned-proof}" && cd "${1:-/tmp/seeker-learned-proof}" && pwd)"
    cli="$(realpath "${2:-$here/build/app/seeker-cli}")"
    gen="${3:-}"
    only=
fi

unit() {
    local u=$1 S=$here/scenarios files=() k
    local P4=belief-greedy,belief-lookahead,generalist,generalist-lookahead
    local P6=lawnmower,expanding-square,$P4
    local args=(--json --no-store)
    [[ -n "$gen" ]] && args+=(--generalist "$gen")
    [[ -s "$out/$u.json" ]] && return 0
    case $u in
        field-large-a) "$cli" benchmark "$S/field-large.json" --episodes 100 --seed 1000000 --planners $P4 "${args[@]}" ;;
        field-large-b) "$cli" benchmark "$S/field-large.json" --episodes 100 --seed 1000100 --planners $P4 "${args[@]}" ;;
        rs-*)
            for ((k = ${u#rs-}; k < ${u#rs-} + 50; k++)); do files+=("$out/rs/m$k.json"); done
            "$cli" benchmark "${files[@]}" --episodes 1 --seed 1000000 --planners $P4 "${args[@]}" ;;
        search) "$cli" benchmark "$S"/search{1,2,3,4}.json "$S/search3-noisy.json" --episodes 200 --seed 1000000 --planners $P6 "${args[@]}" ;;
        classic-random) "$cli" benchmark "$out"/cl/m*.json --episodes 1 --seed 1 --planners oracle,$P6 "${args[@]}" ;;
        env) "$cli" benchmark "$S"/env{1,2,3,4}.json --episodes 20 --seed 1 --planners oracle,$P6 "${args[@]}" ;;
        *) "$cli" benchmark "$S/$u.json" --episodes 200 --seed 1000000 --planners $P4 "${args[@]}" ;;
    esac >"$out/$u.json.part"
    mv "$out/$u.json.part" "$out/$u.json"
}

if [[ -n "$only" ]]; then
    unit "$only"
    exit
fi

bash "$here/tools/eval-missions.sh" field "$out/rs" 0 200 "$cli"
bash "$here/tools/eval-missions.sh" classic "$out/cl" 0 200 "$cli"
units=(field-large-a field-large-b rs-0 rs-50 rs-100 rs-150 field3-noisy field1 field2 field3 field4 field3-targets-12
    field2-endurance geo-tempelhof search classic-random env)
printf '%s\n' "${units[@]}" | xargs -P 2 -I{} bash "$0" --unit "$out" "$cli" "$gen" {}
fields=("$out"/field-large-{a,b}.json "$out"/rs-{0,50,100,150}.json "$out"/{field3-noisy,field1,field2,field3,field4,field3-targets-12,field2-endurance,geo-tempelhof}.json)
/usr/bin/python3 "$here/tools/learned_proof.py" --fields "${fields[@]}" --classic "$out/search.json" "$out/classic-random.json" --env "$out/env.json"

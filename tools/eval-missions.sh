#!/usr/bin/env bash
# The random evaluation missions every proof flies (SEARCH.md, "Random missions"; SCALE.md): the
# one place their rule is written. Mission k is drawn by `scenario generate --mission` from
# evaluation seed 1000000 + k at clutter level 1 + k mod 4; FAMILY `field` draws real-scale ones
# (`--family field`), `classic` 55 x 55 ones with 3 targets. Writes DIR/mK.json for K from FIRST
# to FIRST + COUNT - 1; a mission whose file is there (not empty) is kept, so a stopped run
# resumes, and a file is written whole or not at all. Arguments after CLI go to `scenario
# generate` (e.g. --uavs 4).
# Usage: tools/eval-missions.sh FAMILY DIR FIRST COUNT CLI [GENERATE-ARGS...]
set -euo pipefail
if (($# < 5)); then
    echo "usage: tools/eval-missions.sh field|classic DIR FIRST COUNT CLI [GENERATE-ARGS...]" >&2
    exit 2
fi
family=$1 dir=$2 first=$3 count=$4 cli=$5
shift 5
case $family in
    field) args=(--family field) ;;
    classic) args=(--targets 3) ;;
    *) echo "eval-missions: unknown family '$family' (field or classic)" >&2; exit 2 ;;
esac
[[ $first =~ ^[0-9]+$ && $count =~ ^[0-9]+$ ]] || { echo "eval-missions: FIRST and COUNT must be whole numbers" >&2; exit 2; }
mkdir -p "$dir"
for ((k = first; k < first + count; k++)); do
    f="$dir/m$k.json"
    [[ -s "$f" ]] && continue
    if ! "$cli" scenario generate --mission "${args[@]}" --level $((1 + k % 4)) --seed $((1000000 + k)) "$@" -o "$f.part" >/dev/null; then
        rm -f "$f.part"
        echo "eval-missions: generating mission $k (seed $((1000000 + k))) failed" >&2
        exit 1
    fi
    mv "$f.part" "$f"
done

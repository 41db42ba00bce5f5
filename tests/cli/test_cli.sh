#!/usr/bin/env bash
# seeker-cli as a user drives it: exit codes, messages on stderr, files written.
# usage: test_cli.sh SEEKER_CLI REPO_ROOT
set -u
cli=$1
root=$2
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
pass=0
fail=0

check() {  # check NAME EXPECTED_EXIT CMD...
  local name=$1 want=$2
  shift 2
  "$@" >"$tmp/out" 2>"$tmp/err"
  local got=$?
  if [ "$got" -eq "$want" ]; then pass=$((pass + 1)); else
    fail=$((fail + 1)); echo "FAIL $name: exit $got, wanted $want"; sed 's/^/  | /' "$tmp/err" | head -5
  fi
}
contains() {  # contains NAME FILE TEXT
  if grep -qF -- "$3" "$2"; then pass=$((pass + 1)); else fail=$((fail + 1)); echo "FAIL $1: '$3' not in $2:"; sed 's/^/  | /' "$2" | head -5; fi
}

check "help" 0 "$cli" --help
contains "help lists commands" "$tmp/out" "scenario validate"
check "no args is usage" 2 "$cli"
check "unknown command" 2 "$cli" frobnicate
check "version" 0 "$cli" --version
for sub in "scenario validate" "scenario info" "scenario generate" render simulate demo; do
  check "help of $sub" 0 "$cli" $sub --help
  contains "help of $sub says usage" "$tmp/out" "Usage:"
done

check "validate shipped" 0 "$cli" scenario validate "$root"/scenarios/*.json
check "validate bad" 1 "$cli" scenario validate "$root/tests/data/bad/negative-radius.json"
contains "validate bad message" "$tmp/err" "negative-radius.json:6:54: error: obstacles[1].radius: must be > 0"
check "validate mixed" 1 "$cli" scenario validate "$root/scenarios/env1.json" "$root/tests/data/bad/no-route.json"
contains "validate mixed ok line" "$tmp/out" "env1.json: ok"
check "validate no file" 2 "$cli" scenario validate
check "validate unknown option" 2 "$cli" scenario validate --frob x.json
check "validate missing file" 1 "$cli" scenario validate "$tmp/nope.json"
contains "missing file named" "$tmp/err" "nope.json: error: cannot open"
# Whatever the bytes: never a crash (exit 1, not a signal).
head -c 200000 /dev/urandom >"$tmp/random.json"
check "random bytes" 1 "$cli" scenario validate "$tmp/random.json"
head -c 2000 "$root/scenarios/env4.json" >"$tmp/cut.json"
check "truncated" 1 "$cli" scenario validate "$tmp/cut.json"
contains "truncated names place" "$tmp/err" "cut.json:"

check "info" 0 "$cli" scenario info "$root/scenarios/env4.json"
contains "info obstacles" "$tmp/out" "obstacles:    24"
check "info json" 0 "$cli" scenario info "$root/scenarios/env1.json" --json
contains "info json signature" "$tmp/out" '"observation_signature": "seeker-obs/1 uav_position:2 time:1 targets:3x9 rays:16"'
contains "info json sweep width" "$tmp/out" '"sweep_width": 19.789'

check "generate" 0 "$cli" scenario generate --level 2 --seed 7 -o "$tmp/g.json"
check "generated validates" 0 "$cli" scenario validate "$tmp/g.json"
check "generate bad level" 2 "$cli" scenario generate --level 9 --seed 7 -o "$tmp/g.json"
check "generate needs output" 2 "$cli" scenario generate --level 2
check "generate into missing dir" 1 "$cli" scenario generate --level 1 -o "$tmp/no/such/dir.json"

check "render" 0 "$cli" render "$root/scenarios/env2.json" -o "$tmp/env2.svg"
contains "render svg" "$tmp/env2.svg" "<svg"
contains "render routes" "$tmp/env2.svg" "polyline"
check "render needs output" 2 "$cli" render "$root/scenarios/env2.json"

check "simulate json" 0 "$cli" simulate "$root/scenarios/env1.json" --policy random --episodes 3 --seed 5 --json
contains "simulate seeds" "$tmp/out" '"seed": 7'
cp "$tmp/out" "$tmp/sim1"
"$cli" simulate "$root/scenarios/env1.json" --policy random --episodes 3 --seed 5 --json >"$tmp/sim2"
if cmp -s "$tmp/sim1" "$tmp/sim2"; then pass=$((pass + 1)); else fail=$((fail + 1)); echo "FAIL simulate is not reproducible"; fi
check "simulate bad policy" 2 "$cli" simulate "$root/scenarios/env1.json" --policy magic
check "simulate bad episodes" 2 "$cli" simulate "$root/scenarios/env1.json" --episodes -3
check "demo" 0 "$cli" demo -o "$tmp/demo/d.svg"
contains "demo picture" "$tmp/demo/d.svg" "<svg"

# evaluate, the store, runs, trajectories
db="$tmp/db/seeker.db"
check "evaluate" 0 "$cli" evaluate "$root/scenarios/env2.json" --planner dijkstra --episodes 5 --seed 3 --db "$db"
contains "evaluate table" "$tmp/out" "success %"
contains "evaluate stored" "$tmp/out" "stored as run 1"
check "evaluate json" 0 "$cli" evaluate "$root/scenarios/env2.json" --episodes 4 --json --db "$db" --trajectories "$tmp/t.json"
for key in success_rate episode_success_rate path_length steps obstacle_hits_per_episode '"episodes"' run_id; do
  contains "evaluate json has $key" "$tmp/out" "$key"
done
contains "benchmark is perfect" "$tmp/out" '"success_rate": 100.0'
contains "trajectories format" "$tmp/t.json" '"format":"seeker-trajectories"'
check "evaluate random" 0 "$cli" evaluate "$root/scenarios/env1.json" --planner random --episodes 2 --db "$db"
check "evaluate bad planner" 2 "$cli" evaluate "$root/scenarios/env1.json" --planner oracle9 --no-store
check "evaluate bad scenario" 1 "$cli" evaluate "$root/tests/data/bad/no-route.json" --no-store
check "evaluate db is a directory" 1 "$cli" evaluate "$root/scenarios/env1.json" --episodes 1 --db "$tmp"
contains "db error names file" "$tmp/err" "is a directory"
printf 'garbage that is not sqlite %.0s' $(seq 1 300) >"$tmp/junk.db"
check "evaluate db not sqlite" 1 "$cli" evaluate "$root/scenarios/env1.json" --episodes 1 --db "$tmp/junk.db"
contains "junk db message" "$tmp/err" "not a SQLite database"
check "runs list" 0 "$cli" runs list --db "$db"
contains "runs list has runs" "$tmp/out" "env2"
check "runs show" 0 "$cli" runs show 1 --db "$db"
contains "runs show metrics" "$tmp/out" "path_length"
check "runs show missing" 1 "$cli" runs show 99 --db "$db"
check "runs export csv" 0 "$cli" runs export 1 --csv --db "$db"
contains "csv header" "$tmp/out" "run_id,planner,episode,seed,success_rate"
check "runs export json" 0 "$cli" runs export 2 --json --db "$db" -o "$tmp/run2.json"
contains "json export" "$tmp/run2.json" '"format": "seeker-run"'
check "runs export needs a format" 2 "$cli" runs export 1 --db "$db"
check "runs list no db" 1 "$cli" runs list --db "$tmp/none.db"
check "render trajectories" 0 "$cli" render "$root/scenarios/env2.json" --trajectories "$tmp/t.json" -o "$tmp/t.svg"
contains "render trajectories caption" "$tmp/t.svg" "flown paths, episode 0: dijkstra"
check "render trajectories all" 0 "$cli" render "$root/scenarios/env2.json" --trajectories "$tmp/t.json" --episode all -o "$tmp/t.svg"
head -c 3000 "$tmp/t.json" >"$tmp/cut-t.json"
check "render cut trajectories" 1 "$cli" render "$root/scenarios/env2.json" --trajectories "$tmp/cut-t.json" -o "$tmp/t.svg"

# training, trained policies, comparison
check "train" 0 "$cli" train "$root/scenarios/env1.json" -o "$tmp/p.ckpt" --episodes 30 --seed 2 --db "$db"
contains "train summary" "$tmp/out" "training completed: 30 episodes"
contains "train progress lines" "$tmp/err" "episode 25/30"
check "train resume" 0 "$cli" train "$root/scenarios/env1.json" -o "$tmp/p2.ckpt" --episodes 40 --resume "$tmp/p.ckpt" --no-store
contains "resumed" "$tmp/err" "resuming"
contains "resume continued" "$tmp/out" "training completed: 40 episodes"
check "train needs -o" 2 "$cli" train "$root/scenarios/env1.json"
check "train bad config" 1 "$cli" train "$root/scenarios/env1.json" -o "$tmp/x.ckpt" --config "$root/tests/data/bad/negative-radius.json"
contains "bad config named" "$tmp/err" "negative-radius.json"
check "resume wrong layout" 1 "$cli" train "$root/scenarios/env3-targets-5.json" -o "$tmp/x.ckpt" --resume "$tmp/p.ckpt" --no-store
contains "layout refusal" "$tmp/err" "observation layout"
check "evaluate policy" 0 "$cli" evaluate "$root/scenarios/env1.json" --policy "$tmp/p.ckpt" --episodes 5 --db "$db"
contains "evaluate policy row" "$tmp/out" "ddpg"
check "evaluate policy wrong layout" 1 "$cli" evaluate "$root/scenarios/env3-targets-5.json" --policy "$tmp/p.ckpt" --no-store
check "evaluate damaged policy" 1 "$cli" evaluate "$root/scenarios/env1.json" --policy "$root/scenarios/env1.json" --no-store
contains "damaged policy message" "$tmp/err" "not a Seeker policy file (neither a per-map checkpoint nor a generalist file)"
check "compare" 0 "$cli" compare "$root/scenarios/env1.json" --policy "$tmp/p.ckpt" --episodes 4 --db "$db" --trajectories "$tmp/c.json"
grep -qE "did better|^Neither did better" "$tmp/out" && pass=$((pass + 1)) || { fail=$((fail + 1)); echo "FAIL compare verdict"; }
contains "compare ddpg row" "$tmp/out" "ddpg"
contains "compare bench row" "$tmp/out" "dijkstra"
contains "compare paper" "$tmp/out" "paper (Table II, env1)"
check "compare with lawnmower" 0 "$cli" compare "$root/scenarios/env1.json" --policy "$tmp/p.ckpt" --planner lawnmower --episodes 2 --no-store
contains "compare lawnmower row" "$tmp/out" "lawnmower"
check "compare unknown planner" 2 "$cli" compare "$root/scenarios/env1.json" --policy "$tmp/p.ckpt" --planner psychic --no-store
check "compare json" 0 "$cli" compare "$root/scenarios/env1.json" --policy "$tmp/p.ckpt" --episodes 2 --json --no-store
contains "compare json paper" "$tmp/out" '"paper"'
check "render compare trajectories" 0 "$cli" render "$root/scenarios/env1.json" --trajectories "$tmp/c.json" -o "$tmp/c.svg"
contains "two planners drawn" "$tmp/c.svg" "ddpg (red), dijkstra (green)"
check "reproduce usage" 2 "$cli" reproduce table9
# Reports of the stored comparison, without a display.
cmp_run=$("$cli" runs list --db "$db" | awk '$2 == "compare" {print $1}' | tail -1)
check "report html" 0 env -u DISPLAY "$cli" report "$cmp_run" -o "$tmp/r.html" --db "$db"
contains "report has the table" "$tmp/r.html" "<td>dijkstra</td>"
contains "report has the paper" "$tmp/r.html" "paper benchmark"
contains "report has versions" "$tmp/r.html" "LibTorch"
# When it was written: the reader's local time, then exactly in UTC (ISO 8601).
if grep -qE "report written [^<]* \([0-9]{4}-[0-9]{2}-[0-9]{2}T[0-9:]{8}Z\)" "$tmp/r.html"; then pass=$((pass + 1)); else fail=$((fail + 1)); echo "FAIL report written time: $(grep -o 'report written[^<]*' "$tmp/r.html")"; fi
check "report pdf" 0 env -u DISPLAY "$cli" report "$cmp_run" -o "$tmp/r.pdf" --db "$db"
pages=$(grep -a -c "/Type /Page\b" "$tmp/r.pdf" || true)
if [ "${pages:-0}" -ge 2 ]; then pass=$((pass + 1)); else fail=$((fail + 1)); echo "FAIL report pdf has ${pages:-0} pages"; fi
check "report csv" 0 "$cli" report "$cmp_run" -o "$tmp/r.csv" --db "$db"
contains "report csv row" "$tmp/r.csv" "dijkstra,100.0"
check "report bad extension" 1 "$cli" report "$cmp_run" -o "$tmp/r.doc" --db "$db"
check "report missing run" 1 "$cli" report 999 -o "$tmp/x.pdf" --db "$db"
# A team's benchmark, stored and reported: the team named, separation hits a column of their own.
team_db="$tmp/team.db"
check "team benchmark stored" 0 "$cli" benchmark "$root/scenarios/field-team2.json" --episodes 1 --seed 1000000 --planners lawnmower --db "$team_db"
team_run=$("$cli" runs list --db "$team_db" | awk '$2 == "benchmark" {print $1}' | tail -1)
check "team report csv" 0 "$cli" report "$team_run" -o "$tmp/team.csv" --db "$team_db"
contains "team report separation column" "$tmp/team.csv" "separation hits / episode"
check "team report html" 0 env -u DISPLAY "$cli" report "$team_run" -o "$tmp/team.html" --db "$team_db"
contains "team report names the team" "$tmp/team.html" "a team of 2 UAVs"
check "report usage" 2 "$cli" report

# A hard kill in the middle of training loses nothing that was committed.
cat >"$tmp/often.json" <<'CFG'
{"format": "seeker-train-config", "version": 1, "checkpoint_every": 5, "hidden_units": 64, "eval_every": 1000}
CFG
kdb="$tmp/kill/seeker.db"
"$cli" train "$root/scenarios/env4.json" -o "$tmp/kill.ckpt" --episodes 100000 --config "$tmp/often.json" --db "$kdb" --quiet \
  >"$tmp/kill.out" 2>&1 &
trainer=$!
for _ in $(seq 1 300); do [ -f "$tmp/kill.ckpt" ] && break; sleep 0.1; done
sleep 1.5
kill -9 "$trainer" 2>/dev/null
wait "$trainer" 2>/dev/null
if [ -f "$tmp/kill.ckpt" ]; then pass=$((pass + 1)); else fail=$((fail + 1)); echo "FAIL no checkpoint before the kill"; fi
check "runs after kill" 0 "$cli" runs list --db "$kdb"
check "reopen for writing marks it" 0 "$cli" evaluate "$root/scenarios/env1.json" --episodes 1 --db "$kdb"
check "runs show killed" 0 "$cli" runs show 1 --db "$kdb"
contains "killed run is interrupted" "$tmp/out" "(train, interrupted)"
check "integrity after kill" 0 sqlite3 "$kdb" "PRAGMA integrity_check"
contains "integrity ok" "$tmp/out" "ok"
check "killed checkpoint loads" 0 "$cli" evaluate "$root/scenarios/env4.json" --policy "$tmp/kill.ckpt" --episodes 2 --no-store
check "resume after kill" 0 "$cli" train "$root/scenarios/env4.json" -o "$tmp/kill2.ckpt" --resume "$tmp/kill.ckpt" --config "$tmp/often.json" \
  --more 3 --no-store
contains "resumed after kill" "$tmp/err" "resuming"
done_at=$(sed -n 's/.* at episode \([0-9]*\)$/\1/p' "$tmp/err")
contains "resume trained three more" "$tmp/out" "training completed: $((done_at + 3)) episodes"

# Two trainings of one checkpoint: the second is refused while the first holds its lock.
XDG_CACHE_HOME="$tmp/cache" "$cli" train "$root/scenarios/env1.json" -o "$tmp/lk.ckpt" --episodes 1 --no-store >/dev/null 2>&1
lockfile=$(ls "$tmp"/cache/seeker-train/locks/lk.ckpt-*.lock 2>/dev/null | head -1)
if [ -n "$lockfile" ]; then pass=$((pass + 1)); else fail=$((fail + 1)); echo "FAIL no lock file for lk.ckpt"; fi
# The holder is sleep itself, with the lock's descriptor; it waits for the lock (the probe below
# takes it for an instant, and a holder that gave up then would leave the second training free).
(exec 9>>"$lockfile" && flock 9 && exec sleep 60) &
holder=$!
for _ in $(seq 1 100); do flock -n "$lockfile" true || break; sleep 0.1; done  # until the holder has it
check "a second training of a locked checkpoint" 1 env XDG_CACHE_HOME="$tmp/cache" "$cli" train "$root/scenarios/env1.json" -o "$tmp/lk.ckpt" --episodes 1 --no-store
contains "the refusal says who holds it" "$tmp/err" "the checkpoint $tmp/lk.ckpt is in use by another process"
kill "$holder" 2>/dev/null
wait "$holder" 2>/dev/null
check "the same training once it is free" 0 env XDG_CACHE_HOME="$tmp/cache" "$cli" train "$root/scenarios/env1.json" -o "$tmp/lk.ckpt" --episodes 1 --no-store

# Search missions: generator, needs-search, the belief picture, the benchmark table.
check "generate mission" 0 "$cli" scenario generate --mission --level 2 --seed 1000003 -o "$tmp/mission.json"
contains "generate mission names the seed set" "$tmp/out" "evaluation seed"
check "mission validates" 0 "$cli" scenario validate "$tmp/mission.json"
check "mission with a base is usage" 2 "$cli" scenario generate --mission --base "$root/tools/search-base.json" --level 1 -o "$tmp/x.json"
check "info of a search mission" 0 "$cli" scenario info "$root/scenarios/search3-noisy.json"
contains "info prints the prior's free area" "$tmp/out" "prior:        rect [0, 32] x [0, 32], free area"
contains "info prints detection" "$tmp/out" "occlusion block, probabilistic (d_ref 2)"
contains "info prints the sweep width" "$tmp/out" "sweep width W = 10.46 per pass of step L"
check "render belief" 0 "$cli" render "$root/scenarios/search3.json" --belief 6 --seed 2 --policy belief-greedy -o "$tmp/belief.svg"
contains "render belief draws the heat map" "$tmp/belief.svg" "<title>belief</title>"
check "render belief step beyond T" 2 "$cli" render "$root/scenarios/search3.json" --belief 999 -o "$tmp/b2.svg"
check "needs-search" 0 "$cli" scenario needs-search "$root/scenarios/search1.json" --train-seeds 5 --test-seeds 10 --horizon 20
contains "needs-search prints a verdict" "$tmp/out" "blind path"
contains "needs-search counts belief-lookahead" "$tmp/out" "belief-lookahead"
check "help of benchmark" 0 "$cli" benchmark --help
check "benchmark" 0 "$cli" benchmark "$root/scenarios/search1.json" "$root/scenarios/env1.json" --episodes 4 --db "$tmp/bench.db" \
  --plot "$tmp/curve.svg"
contains "benchmark marks the best" "$tmp/out" " *"
contains "benchmark labels the paper's benchmark" "$tmp/out" "dijkstra (knows all)"
contains "benchmark curve per scenario" "$tmp/curve-search1.svg" "P(all found by t) solid, POS(t) dashed"
contains "benchmark plots POS dashed" "$tmp/curve-search1.svg" "stroke-dasharray"
# Two scenarios of one name (and a '/' in it): one plot each, none written outside the folder.
python3 -c "import json,sys; s=json.load(open(sys.argv[1])); s['name']='a/b'; json.dump(s, open(sys.argv[2],'w'))" "$root/scenarios/search1.json" "$tmp/same-name.json"
check "benchmark of two scenarios of one name" 0 "$cli" benchmark "$tmp/same-name.json" "$tmp/same-name.json" --episodes 2 --planners lawnmower --no-store \
  --plot "$tmp/twice.svg"
[ -f "$tmp/twice-a_b.svg" ] && [ -f "$tmp/twice-a_b-2.svg" ] && pass=$((pass + 1)) || { fail=$((fail + 1)); echo "FAIL two scenarios of one name: plots"; ls "$tmp" | grep twice; }
check "benchmark with the look-ahead planner (JSON curves)" 0 "$cli" benchmark "$root/scenarios/search1.json" --episodes 3 --no-store \
  --planners oracle,belief-lookahead --json
contains "benchmark JSON has POS curves" "$tmp/out" '"pos_curve"'
contains "benchmark JSON has the discounted score" "$tmp/out" '"discounted_score"'
check "a real-scale random mission" 0 "$cli" scenario generate --mission --family field --level 2 --seed 1000003 -o "$tmp/field.json"
check "the real-scale mission is valid" 0 "$cli" scenario validate "$tmp/field.json"
check "an unknown mission family" 2 "$cli" scenario generate --mission --family huge --level 2 --seed 1 -o "$tmp/nope.json"
contains "the family error names the choices" "$tmp/err" "classic or field"
check "generate with clutter per area" 0 "$cli" scenario generate --base "$root/tools/field-base.json" --level 1 --seed 1001 \
  --clutter-prior --clutter-per-area -o "$tmp/f1.json"
contains "clutter per area keeps the density (9 x 5 on 165 x 165)" "$tmp/out" "45 obstacles"
check "generate with endurance and return" 0 "$cli" scenario generate --level 1 --seed 1 --base "$root/scenarios/search1.json" \
  --endurance 120 --return launch -o "$tmp/e.json"
contains "the endurance is written" "$tmp/e.json" '"endurance": 120.0'
contains "the return is written" "$tmp/e.json" '"return": "launch"'
check "a file without endurance writes none" 0 "$cli" scenario generate --level 1 --seed 1 --base "$root/scenarios/search1.json" -o "$tmp/ne.json"
check "no endurance field" 1 grep -q endurance "$tmp/ne.json"
check "a bad return" 2 "$cli" scenario generate --level 1 --seed 1 --return home -o "$tmp/nope.json"
contains "the return error names the choices" "$tmp/err" "none or launch"
check "a bad endurance" 2 "$cli" scenario generate --level 1 --seed 1 --endurance -3 -o "$tmp/nope.json"
check "benchmark stored runs" 0 "$cli" runs list --db "$tmp/bench.db"
contains "benchmark run kind" "$tmp/out" "benchmark"
check "benchmark json" 0 "$cli" benchmark "$root/scenarios/search1.json" --episodes 2 --planners lawnmower,random --json --no-store
contains "benchmark json rows" "$tmp/out" "\"found_all_percent\""
check "benchmark csv" 0 "$cli" benchmark "$root/scenarios/search1.json" --episodes 2 --planners lawnmower --csv --no-store
contains "benchmark csv header" "$tmp/out" "scenario,planner,perfect_knowledge"
check "benchmark unknown planner" 2 "$cli" benchmark "$root/scenarios/search1.json" --planners lawnmower,psychic --no-store
contains "benchmark names the unknown planner" "$tmp/err" "unknown planner 'psychic'"
check "benchmark duplicate planner" 2 "$cli" benchmark "$root/scenarios/search1.json" --planners oracle,lawnmower,oracle --db "$tmp/dup.db"
contains "benchmark names the duplicate" "$tmp/err" "planner 'oracle' is listed twice"
[ ! -e "$tmp/dup.db" ] && pass=$((pass + 1)) || { fail=$((fail + 1)); echo "FAIL benchmark duplicate: a database was made"; }
# Every column keeps a space before it, whatever its figure (p90 of 1000.0 ran into the median).
sed 's/"max_steps": [0-9]*/"max_steps": 1500/' "$root/scenarios/search1.json" > "$tmp/long.json"
check "benchmark long episodes" 0 "$cli" benchmark "$tmp/long.json" --episodes 2 --planners random --no-store
if grep -E '^  random' "$tmp/out" | grep -qE '[0-9][0-9]*\.[0-9]+[0-9]+\.[0-9]'; then fail=$((fail + 1)); echo "FAIL benchmark columns run together"; sed 's/^/  | /' "$tmp/out"; else pass=$((pass + 1)); fi
# An output that cannot be written is named, and refused before the trainer is set up.
check "train-generalist to a device" 1 "$cli" train-generalist -o /dev/full --steps 1000 --no-store
contains "train-generalist names the device" "$tmp/err" "/dev/full: is a device"
check "train-generalist with no validation missions" 2 "$cli" train-generalist -o "$tmp/v.policy" --validation 0 --no-store
contains "train-generalist names --validation's range" "$tmp/err" "--validation must be an integer from 1 to 100000, found 0"
check "train-generalist with a word for a count" 2 "$cli" train-generalist -o "$tmp/v.policy" --threads x --no-store
contains "train-generalist says what a count must be" "$tmp/err" "--threads must be an integer, got 'x'"
check "train-generalist warms critics it has not" 2 "$cli" train-generalist -o "$tmp/v.policy" --critic-warmup 100 --no-store
contains "train-generalist says a warm-up needs --rl" "$tmp/err" "--critic-warmup must be 0 when --rl is 0 (no critic learns)"
check "train-generalist with an observation it has not" 2 "$cli" train-generalist -o "$tmp/v.policy" --observation 6 --no-store
contains "train-generalist names the observations it has" "$tmp/err" "--observation must be 2, 3, 4 or 5, not '6'"
check "train-generalist with a collector it has not" 2 "$cli" train-generalist -o "$tmp/v.policy" --collector sideways --no-store
contains "train-generalist names the collectors it has" "$tmp/err" "--collector must be raw or flown, not 'sideways'"
# A short run on seeker-obs/4 as a user makes one: its policy flies a benchmark, and its checkpoint
# refuses to resume on another observation.
check "train-generalist on seeker-obs/4" 0 "$cli" train-generalist -o "$tmp/g4.policy" --checkpoint "$tmp/g4.gckpt" \
  --steps 1000 --validation 1 --observation 4 --threads 1 --no-store
contains "train-generalist names its policy" "$tmp/out" "policy: $tmp/g4.policy"
check "the trained generalist flies" 0 "$cli" benchmark "$root/scenarios/search1.json" --episodes 1 --planners generalist \
  --generalist "$tmp/g4.policy" --no-store
contains "the trained generalist's row" "$tmp/out" "generalist"
# evaluate and export fly a generalist file by name too, and refuse it where no planner flies it.
check "evaluate flies the trained generalist" 0 "$cli" evaluate "$root/scenarios/search1.json" --planner generalist-lookahead \
  --generalist "$tmp/g4.policy" --episodes 2 --db "$tmp/gen.db"
check "the stored run names the generalist file" 0 "$cli" runs show 1 --db "$tmp/gen.db"
contains "its configuration holds the file" "$tmp/out" "g4.policy"
check "evaluate: a generalist file for a planner that flies none" 2 "$cli" evaluate "$root/scenarios/search1.json" \
  --planner belief-greedy --generalist "$tmp/g4.policy" --no-store
contains "the refusal names the planners that fly one" "$tmp/err" "add --planner generalist or --planner generalist-lookahead (belief-greedy flies no generalist file)"
check "evaluate: a damaged generalist file" 1 "$cli" evaluate "$root/scenarios/search1.json" --planner generalist \
  --generalist "$tmp/random.json" --no-store
contains "the damaged file is named" "$tmp/err" "random.json: not a Seeker policy file"
check "export flies a generalist file" 0 "$cli" export "$root/scenarios/geo-tempelhof.json" --planner generalist \
  --generalist "$root/resources/policies/generalist.policy" --format plan -o "$tmp/gen.plan"
contains "export names the learned planner" "$tmp/out" "generalist)"
check "compare a trained generalist with the search it guides" 0 "$cli" compare "$root/scenarios/search1.json" --policy "$tmp/g4.policy" \
  --planner generalist-lookahead --generalist "$tmp/g4.policy" --episodes 2 --no-store
contains "compare's table keeps its columns for the long name" "$tmp/out" "generalist-lookahead  "
check "compare: a generalist file for a planner that flies none" 2 "$cli" compare "$root/scenarios/search1.json" --policy "$tmp/g4.policy" \
  --planner lawnmower --generalist "$tmp/g4.policy" --no-store
check "benchmark: a generalist file no listed planner flies" 2 "$cli" benchmark "$root/scenarios/search1.json" --episodes 1 \
  --planners lawnmower,belief-greedy --generalist "$tmp/g4.policy" --no-store
contains "benchmark names the planners that fly one" "$tmp/err" "add generalist or generalist-lookahead to --planners"
check "export: a generalist file without a learned planner" 2 "$cli" export "$root/scenarios/geo-tempelhof.json" \
  --generalist "$tmp/g4.policy" --format plan -o "$tmp/gen2.plan"
check "resume on another observation" 1 "$cli" train-generalist -o "$tmp/g4.policy" --checkpoint "$tmp/g4.gckpt" --resume \
  --steps 2000 --validation 1 --observation 3 --threads 1 --no-store
contains "the resume refusal names the observation" "$tmp/err" "observation 4; give the same to resume"
# seeker-obs/5 (version 4 and the last move), its collector flying as the product flies: the file
# records both, and its policy flies.
check "train-generalist on seeker-obs/5" 0 "$cli" train-generalist -o "$tmp/g5.policy" --checkpoint "$tmp/g5.gckpt" --steps 1000 --validation 1 \
  --observation 5 --collector flown --threads 1 --no-store
contains "the seeker-obs/5 file names its layout" "$tmp/g5.policy" '"observation":"seeker-obs/5 '
contains "the file names its collector's flight" "$tmp/g5.policy" '"collector_flight":"flown"'
check "the seeker-obs/5 generalist flies" 0 "$cli" benchmark "$root/scenarios/field1.json" --episodes 1 --planners generalist \
  --generalist "$tmp/g5.policy" --no-store
contains "the seeker-obs/5 generalist's row" "$tmp/out" "generalist"
# A run id past 2^63 - 1 is not taken as the largest id.
check "report of a too large id" 2 "$cli" report 18446744073709551616 -o "$tmp/never.pdf"
contains "report names the id it refuses" "$tmp/err" "RUN must be a run id (1 to 9223372036854775807), got '18446744073709551616'"
check "runs show of a too large id" 2 "$cli" runs show 9223372036854775808
check "benchmark png" 0 "$cli" benchmark "$root/scenarios/search1.json" --episodes 2 --planners oracle,lawnmower --plot "$tmp/c.png" --no-store
contains "benchmark png is a PNG" "$tmp/c.png" "PNG"
contains "benchmark oracle row" "$tmp/out" "oracle"
check "benchmark plot of another kind refused" 2 "$cli" benchmark "$root/scenarios/search1.json" --plot "$tmp/c.gif" --no-store
check "benchmark bad scenario" 1 "$cli" benchmark "$root/tests/data/bad/v2-prior-outside.json" --no-store
check "evaluate lawnmower" 0 "$cli" evaluate "$root/scenarios/search2.json" --planner lawnmower --episodes 3 --no-store
# With the sensor off nothing is seen or visited and the plan is flown to T (search2: T = 40);
# such a flight is no evaluation to store.
check "evaluate sensor off" 0 "$cli" evaluate "$root/scenarios/search2.json" --planner belief-greedy --episodes 2 --sensor-off --no-store --json
contains "sensor off sees nothing" "$tmp/out" '"episode_success_rate": 0.0'
contains "sensor off never sights" "$tmp/out" '"first_sighting_step": -1.0'
contains "sensor off flies to T" "$tmp/out" '"steps_total": 40.0'
check "sensor off is not stored" 2 "$cli" evaluate "$root/scenarios/search2.json" --planner belief-greedy --episodes 1 --sensor-off --db "$tmp/so.db"
contains "sensor off says why" "$tmp/err" "add --no-store"

# Outputs and inputs that are not regular files (issue 16).
mkfifo "$tmp/in.fifo"
check "fifo as scenario is refused" 1 timeout 10 "$cli" scenario validate "$tmp/in.fifo"
contains "fifo named" "$tmp/err" "FIFO"
check "render to a fifo is refused" 1 timeout 10 "$cli" render "$root/scenarios/env1.json" -o "$tmp/in.fifo"
check "render to a directory is refused" 1 "$cli" render "$root/scenarios/env1.json" -o "$tmp"
check "render to stdout" 0 "$cli" render "$root/scenarios/env1.json" -o -
contains "render to stdout writes svg" "$tmp/out" "<svg"
check "seed of 2^63 refused" 2 "$cli" evaluate "$root/scenarios/env1.json" --seed 9223372036854775808 --no-store

# Exit statuses and stored statuses that tell the truth (issue 16).
check "train into a missing folder fails" 1 "$cli" train "$root/scenarios/env1.json" -o "$tmp/missing-folder/p.ckpt" --episodes 5 --no-store
contains "train names the missing folder" "$tmp/err" "missing-folder"
if grep -q "^policy:" "$tmp/out"; then fail=$((fail + 1)); echo "FAIL a failed train names a policy file"; else pass=$((pass + 1)); fi
check "train seed 3" 0 "$cli" train "$root/scenarios/env1.json" -o "$tmp/s3.ckpt" --episodes 5 --seed 3 --db "$tmp/seed.db" -q
check "resume with another seed refused" 2 "$cli" train "$root/scenarios/env1.json" -o "$tmp/s3.ckpt" --episodes 8 --resume "$tmp/s3.ckpt" --seed 4 --db "$tmp/seed.db" -q
contains "resume refusal names the seed" "$tmp/err" "trained with seed 3"
check "resume keeps the seed" 0 "$cli" train "$root/scenarios/env1.json" -o "$tmp/s3.ckpt" --episodes 8 --resume "$tmp/s3.ckpt" --db "$tmp/seed.db" -q
check "runs after resume" 0 "$cli" runs list --db "$tmp/seed.db"
[ "$(grep -c ' 3 ' "$tmp/out")" -eq 2 ] && pass=$((pass + 1)) || { fail=$((fail + 1)); echo "FAIL the resumed run is stored with seed 3"; cat "$tmp/out"; }
# The trajectory file fills the disk mid-run (ulimit -f): exit 1, the reason, no file left half-written.
(ulimit -f 40; "$cli" evaluate "$root/scenarios/env2.json" --planner random --episodes 20 --no-store --trajectories "$tmp/full-t.json" >"$tmp/out" 2>"$tmp/err"; echo $? >"$tmp/rc")
[ "$(cat "$tmp/rc")" = 1 ] && pass=$((pass + 1)) || { fail=$((fail + 1)); echo "FAIL a full disk under the trajectories: exit $(cat "$tmp/rc")"; }
contains "full disk names the trajectory file" "$tmp/err" "full-t.json"
[ ! -e "$tmp/full-t.json" ] && ! ls "$tmp"/full-t.json.tmp-* >/dev/null 2>&1 && pass=$((pass + 1)) || { fail=$((fail + 1)); echo "FAIL a half-written trajectory file was left"; }
# The database fills the disk mid-run: exit 1, the run marked failed, and no "stored as run" line.
"$cli" evaluate "$root/scenarios/env2.json" --planner random --episodes 1 --db "$tmp/full.db" >/dev/null 2>&1
dbk=$(du -k "$tmp/full.db" | cut -f1)
(ulimit -f $((dbk + 16)); "$cli" evaluate "$root/scenarios/env2.json" --planner random --episodes 60 --db "$tmp/full.db" >"$tmp/out" 2>"$tmp/err"; echo $? >"$tmp/rc")
[ "$(cat "$tmp/rc")" = 1 ] && pass=$((pass + 1)) || { fail=$((fail + 1)); echo "FAIL a full disk under the database: exit $(cat "$tmp/rc")"; }
contains "a full database says the run is marked failed" "$tmp/err" "is marked failed"
if grep -q "stored as run" "$tmp/out"; then fail=$((fail + 1)); echo "FAIL a run that could not be stored is called stored"; else pass=$((pass + 1)); fi
check "the unstored run is listed" 0 "$cli" runs list --db "$tmp/full.db"
contains "the unstored run is listed as failed" "$tmp/out" "failed"
# Another program's database: refused, not changed (no WAL switch, no tables).
python3 -c "import sqlite3; c=sqlite3.connect('$tmp/foreign.db'); c.execute('create table inventory (item)'); c.commit()"
before=$(sha256sum "$tmp/foreign.db")
check "foreign database refused" 1 "$cli" evaluate "$root/scenarios/env1.json" --episodes 1 --db "$tmp/foreign.db"
contains "foreign database named" "$tmp/err" "not a Seeker database"
[ "$before" = "$(sha256sum "$tmp/foreign.db")" ] && [ ! -e "$tmp/foreign.db-wal" ] && pass=$((pass + 1)) || { fail=$((fail + 1)); echo "FAIL the foreign database changed"; }
# Reading in a read-only folder, as an unprivileged user (where setpriv can drop to nobody).
mkdir "$tmp/rodb"
check "a database to read" 0 "$cli" evaluate "$root/scenarios/env1.json" --episodes 1 --db "$tmp/rodb/seeker.db"
# (Skipped where nobody cannot run this build, e.g. a checkout under /root; Store.ReadsInAReadOnlyFolder
# covers the same with root's overrides dropped.)
chmod o+rx "$tmp"
if [ "$(id -u)" -eq 0 ] && command -v setpriv >/dev/null &&
  setpriv --reuid=65534 --regid=65534 --clear-groups "$cli" --version >/dev/null 2>&1; then
  chmod 555 "$tmp/rodb"
  check "runs list in a read-only folder" 0 setpriv --reuid=65534 --regid=65534 --clear-groups "$cli" runs list --db "$tmp/rodb/seeker.db"
  contains "runs list read the run" "$tmp/out" "completed"
  chmod 755 "$tmp/rodb"
fi

# Geo: import a GIS file, export every flight format, refuse what cannot be exported.
check "import help" 0 "$cli" scenario import --help
contains "import help says usage" "$tmp/out" "Usage:"
check "import gis" 0 "$cli" scenario import "$root/tests/data/gis/tempelhof.geojson" -o "$tmp/geo.json"
check "import lists layers" 0 "$cli" scenario import "$root/tests/data/gis/tempelhof.geojson" --list
contains "import layer line" "$tmp/out" "tempelhof"
check "import needs -o" 2 "$cli" scenario import "$root/tests/data/gis/tempelhof.geojson"
check "import bad origin" 2 "$cli" scenario import "$root/tests/data/gis/tempelhof.geojson" --origin 99,13 -o "$tmp/x.json"
for f in plan wpl kml geojson; do
  check "export $f" 0 "$cli" export "$root/scenarios/geo-tempelhof.json" --planner belief-greedy --seed 2 --format $f -o "$tmp/flight.$f"
done
contains "plan is a plan" "$tmp/flight.plan" '"fileType": "Plan"'
contains "plan says what it is" "$tmp/flight.plan" "open-loop replay"
contains "wpl header" "$tmp/flight.wpl" "QGC WPL 110"
contains "export prints the pre-flight checks" "$tmp/out" "pre-flight checks passed:"
contains "plan carries the pre-flight checks" "$tmp/flight.plan" "Pre-flight checks passed: distance"
# A plan that fails a pre-flight check is not written unless --force; the failure is named.
check "export refuses a failed check" 1 "$cli" export "$root/scenarios/geo-tempelhof.json" --planner belief-greedy --max-altitude 40 --format plan -o "$tmp/high.plan"
contains "failed check named" "$tmp/err" "FAILED  altitude 50 m above take-off, above the 40 m allowed"
[ ! -e "$tmp/high.plan" ] && pass=$((pass + 1)) || { fail=$((fail + 1)); echo "FAIL: a plan that failed its checks was written"; }
check "export --force writes it" 0 "$cli" export "$root/scenarios/geo-tempelhof.json" --planner belief-greedy --max-altitude 40 --force --format plan -o "$tmp/high.plan"
contains "forced plan says what failed" "$tmp/high.plan" "Pre-flight checks FAILED (1)"
check "export cruise speed" 0 "$cli" export "$root/scenarios/geo-tempelhof.json" --planner lawnmower --cruise-speed 8 --format plan -o "$tmp/slow.plan"
contains "plan's cruise speed" "$tmp/slow.plan" '"cruiseSpeed": 8'
check "export bad cruise speed" 2 "$cli" export "$root/scenarios/geo-tempelhof.json" --planner lawnmower --cruise-speed 0 --format plan -o "$tmp/no.plan"
check "export needs geo" 1 "$cli" export "$root/scenarios/search1.json" --planner lawnmower --format plan -o "$tmp/no.plan"
contains "export needs geo says so" "$tmp/err" "has no geo-reference"
check "export bad format" 2 "$cli" export "$root/scenarios/geo-tempelhof.json" --planner lawnmower --format gpx -o "$tmp/no.gpx"
check "export unknown planner" 2 "$cli" export "$root/scenarios/geo-tempelhof.json" --planner nobody --format plan -o "$tmp/no.plan"
check "export to a full disk" 1 "$cli" export "$root/scenarios/geo-tempelhof.json" --planner lawnmower --format kml -o /dev/full
[ ! -e "$tmp/no.plan" ] && pass=$((pass + 1)) || { fail=$((fail + 1)); echo "FAIL: a refused export wrote a file"; }

echo "$pass passed, $fail failed"
[ "$fail" -eq 0 ]

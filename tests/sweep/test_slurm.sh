#!/usr/bin/env bash
# Sweeps on a real (one-node) Slurm cluster: submit a 4-cell sweep as a job array, collect it into
# the main database; kill one task midway (scancel), resubmit, and check that only that cell ran
# again; then the same sweep through the local executor gives the same numbers.
# usage: test_slurm.sh SEEKER_CLI REPO_ROOT
set -u
cli=$1
root=$(cd "$2" && pwd)
tmp=$(mktemp -d /tmp/seeker-slurm-test-XXXXXX)
export SEEKER_SLURM_DIR=$tmp/cluster SEEKER_SLURM_PORT=${SEEKER_SLURM_PORT:-17817}
cleanup() { "$root/tools/slurm-local.sh" stop >/dev/null 2>&1; rm -rf "$tmp"; }
trap cleanup EXIT
pass=0
fail=0
ok() { pass=$((pass + 1)); }
bad() { fail=$((fail + 1)); echo "FAIL $*"; }
check() { if eval "$2"; then ok; else bad "$1 ($2)"; fi; }

if ! command -v slurmctld >/dev/null || ! command -v munged >/dev/null; then
  echo "FAIL: slurm-wlm and munge are not installed (tools/dev.sh installs them)"
  exit 1
fi
"$root/tools/slurm-local.sh" start >"$tmp/start.log" 2>&1 || { echo "FAIL: the local cluster did not start"; cat "$tmp/start.log"; exit 1; }
eval "$("$root/tools/slurm-local.sh" env)"

sweep() {  # sweep FILE RESULTS EPISODES
  cat >"$1" <<JSON
{"format": "seeker-sweep", "version": 1, "name": "slurm-test",
 "scenarios": ["$root/scenarios/env1.json"], "training_seeds": [1, 2],
 "train": {"episodes": $3, "hidden_units": 16, "batch_size": 8, "warmup_steps": 20, "buffer_size": 500,
           "eval_every": 50, "eval_episodes": 2, "checkpoint_every": 10},
 "grid": {"algorithm": ["ddpg", "td3"]},
 "evaluation": {"episodes": 4, "seed": 1, "planners": ["dijkstra"]}, "results": "$2"}
JSON
}
wait_jobs() {  # until nothing of ours is queued or running (at most 240 s)
  for _ in $(seq 1 240); do
    [ -z "$(squeue -h -o %i 2>/dev/null)" ] && return 0
    sleep 1
  done
  echo "FAIL: jobs still queued after 240 s"; squeue
  return 1
}
attempts() { cat "$1"/cells/*.attempts 2>/dev/null | wc -l; }

# 1. Four cells as one job array, collected.
sweep "$tmp/a.json" "$tmp/a.results" 8
"$cli" sweep submit "$tmp/a.json" --slurm >"$tmp/submit.out" 2>&1
check "submit says 4 cells" "grep -q '4 cells' '$tmp/submit.out'"
wait_jobs
"$cli" sweep status "$tmp/a.json" >"$tmp/status.out" 2>&1
check "status: 4 finished" "grep -q '4 finished' '$tmp/status.out'"
"$cli" sweep collect "$tmp/a.json" --db "$tmp/main.db" >"$tmp/collect.out" 2>&1
check "collect merged 4 cells" "grep -q 'merged 4 cells (8 runs)' '$tmp/collect.out'"
check "8 runs in the main database" "[ \"\$(sqlite3 '$tmp/main.db' 'select count(*) from runs')\" = 8 ]"
check "4 cells' origins" "[ \"\$(sqlite3 '$tmp/main.db' \"select count(distinct value) from params where key = 'origin'\")\" = 4 ]"
check "training metrics merged" "[ \"\$(sqlite3 '$tmp/main.db' \"select count(distinct run_id) from metric_series\")\" -ge 4 ]"
check "comparison episodes merged" "[ \"\$(sqlite3 '$tmp/main.db' \"select count(*) from episodes\")\" = 32 ]"
"$cli" sweep collect "$tmp/a.json" --db "$tmp/main.db" >"$tmp/collect2.out" 2>&1
check "collect again merges nothing" "grep -q 'merged 0 cells (0 runs).*4 merged before' '$tmp/collect2.out'"
check "still 8 runs" "[ \"\$(sqlite3 '$tmp/main.db' 'select count(*) from runs')\" = 8 ]"
"$cli" sweep submit "$tmp/a.json" --slurm >"$tmp/submit-none.out" 2>&1
check "a finished sweep submits nothing" "grep -q 'nothing to submit' '$tmp/submit-none.out'"

# 2. One task killed midway, resubmitted: only that cell runs again.
sweep "$tmp/b.json" "$tmp/b.results" 400
"$cli" sweep submit "$tmp/b.json" --slurm >"$tmp/submit-b.out" 2>&1
job=$(grep -o 'submitted job [0-9]*' "$tmp/submit-b.out" | grep -o '[0-9]*$')
for _ in $(seq 1 120); do squeue -h -t R -o %i | grep -q "^${job}_0$" && break; sleep 0.5; done
sleep 2
scancel "${job}_0"
wait_jobs
"$cli" sweep status "$tmp/b.json" >"$tmp/status-b.out" 2>&1
check "status: 3 finished, 1 started" "grep -q '3 finished, 1 started but not finished' '$tmp/status-b.out'"
check "4 attempts before the resubmission" "[ $(attempts "$tmp/b.results") = 4 ]"
"$cli" sweep submit "$tmp/b.json" --slurm >"$tmp/resubmit.out" 2>&1
check "resubmits 1 cell" "grep -q ': 1 cells' '$tmp/resubmit.out'"
wait_jobs
check "5 attempts: only the killed cell ran again" "[ $(attempts "$tmp/b.results") = 5 ]"
"$cli" sweep status "$tmp/b.json" >"$tmp/status-b2.out" 2>&1
check "status: 4 finished" "grep -q '4 finished' '$tmp/status-b2.out'"
check "no half-made cell left" "[ -z \"\$(ls -A '$tmp/b.results/cells' | grep '^.tmp-')\" ]"

# 3. The local executor gives the same numbers as the cluster.
sed "s|$tmp/b.results|$tmp/c.results|" "$tmp/b.json" >"$tmp/c.json"
"$cli" sweep run "$tmp/c.json" --jobs 2 >"$tmp/run-c.out" 2>&1
check "local run finished" "grep -q '4 cells finished, 0 failed' '$tmp/run-c.out'"
"$cli" sweep stats "$tmp/b.json" | grep '^| env1' >"$tmp/stats-b"
"$cli" sweep stats "$tmp/c.json" | grep '^| env1' >"$tmp/stats-c"
check "same statistics from Slurm and from sweep run" "[ -s '$tmp/stats-b' ] && cmp -s '$tmp/stats-b' '$tmp/stats-c'"
for k in $(ls "$tmp/b.results/cells" | grep -v attempts); do
  check "cell $k: same metrics" "cmp -s <(python3 -c 'import json,sys; print(json.load(open(sys.argv[1]))[\"planners\"])' '$tmp/b.results/cells/$k/done.json') <(python3 -c 'import json,sys; print(json.load(open(sys.argv[1]))[\"planners\"])' '$tmp/c.results/cells/$k/done.json')"
done

# 4. sbatch missing or refusing: a sentence, exit 1.
PATH=/nonexistent "$cli" sweep submit "$tmp/c.json" --slurm >"$tmp/nosbatch.out" 2>&1; rc=$?
sed "s|$tmp/c.results|$tmp/d.results|" "$tmp/c.json" >"$tmp/d.json"
PATH=/nonexistent "$cli" sweep submit "$tmp/d.json" --slurm >"$tmp/nosbatch.out" 2>&1; rc=$?
check "no sbatch: exit 1" "[ $rc = 1 ]"
check "no sbatch: says so" "grep -q 'sbatch was not found' '$tmp/nosbatch.out'"
"$cli" sweep submit "$tmp/d.json" --slurm --partition nosuchpartition >"$tmp/badpart.out" 2>&1; rc=$?
check "sbatch refusing: exit 1" "[ $rc = 1 ]"
check "sbatch refusing: its reason" "grep -q 'sbatch refused the job' '$tmp/badpart.out'"

echo "$pass passed, $fail failed"
[ "$fail" -eq 0 ]

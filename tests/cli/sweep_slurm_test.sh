#!/usr/bin/env bash
# Test of `locosim sweep --slurm` on a real Slurm: a private one-node cluster
# (scripts/slurm_one_node.sh, docs/slurm.md) runs a small sweep as one job array; its table
# equals the table of the same sweep run on the local cores. Also: --no-wait with several points
# per array task, then --collect; failed and invalid points listed with their messages; a rerun
# submits the failed point alone; an array task cancelled by Slurm is reported with its state.
# Exits 77 (skipped) when no cluster can be started here.
# Usage: sweep_slurm_test.sh PATH/TO/locosim SOURCE_DIR
set -u
locosim=$(cd "$(dirname "$1")" && pwd)/$(basename "$1")
source_dir=$2
work=$(mktemp -d /tmp/locosim-sweep-slurm.XXXXXX)
chmod 755 "$work"   # munged requires a socket path searchable by all
cluster=$work/cluster
trap 'bash "$source_dir/scripts/slurm_one_node.sh" stop "$cluster" >/dev/null 2>&1; rm -rf "$work"' EXIT
failures=0
fail() { echo "FAIL: $*"; failures=$((failures + 1)); }
source "$(dirname "$0")/sweep_fixtures.sh"
source "$(dirname "$0")/test_cluster.sh"
rows() { grep -v '^#' "$1" | tail -n +2; }

start_test_cluster "$cluster"

small_sweep "$work/small.yaml"

t0=$(date +%s.%N)
"$locosim" sweep "$work/small.yaml" -o "$work/local" -j 2 >"$work/log" 2>&1 || { fail "local sweep"; cat "$work/log"; }
t1=$(date +%s.%N)
"$locosim" sweep "$work/small.yaml" -o "$work/slurm" --slurm --poll-s 0.5 >"$work/log" 2>&1 || { fail "slurm sweep"; cat "$work/log"; }
t2=$(date +%s.%N)
grep -qF "submitted 6 points as job array" "$work/log" || { fail "slurm: submission line"; cat "$work/log"; }
grep -qF "6 done, 0 failed, 0 invalid, 0 not run" "$work/log" || { fail "slurm: counts"; cat "$work/log"; }
diff <(rows "$work/local/small_summary.csv") <(rows "$work/slurm/small_summary.csv") >"$work/diff" ||
  { fail "the Slurm sweep's table differs from the local one"; cat "$work/diff"; }
[ "$(rows "$work/slurm/small_summary.csv" | wc -l)" = 6 ] || fail "slurm table: six rows"
grep -qE '^#SBATCH --array=0-5$' "$work/slurm/slurm/submission_1.sh" || fail "job script: array of 6 tasks"
ls "$work/slurm/slurm/"submission_1_*_5.out >/dev/null 2>&1 || fail "task logs"
echo "small sweep: local -j 2 $(awk "BEGIN {print $t1 - $t0}") s, Slurm $(awk "BEGIN {print $t2 - $t1}") s, identical tables"

# --no-wait, three points per task (two tasks), an sbatch option passed through; then --collect.
"$locosim" sweep "$work/small.yaml" -o "$work/nowait" --slurm --no-wait --points-per-task 3 --array-throttle 1 \
  --sbatch-arg=--job-name=sweep-nowait >"$work/log" 2>&1 || { fail "--no-wait"; cat "$work/log"; }
job=$(sed -n 's/.* as job array \([0-9]*\) .*/\1/p' "$work/log")
[ -n "$job" ] || { fail "--no-wait: job id"; cat "$work/log"; }
grep -qE '^#SBATCH --array=0-1%1$' "$work/nowait/slurm/submission_1.sh" || fail "job script: two tasks, throttle 1"
for _ in $(seq 1 300); do
  [ -z "$(squeue -h -j "$job" 2>/dev/null)" ] && break
  sleep 0.2
done
scontrol -o show job "$job" | grep -q "JobName=sweep-nowait" || fail "the sbatch option did not reach the job"
"$locosim" sweep --collect "$work/nowait" >"$work/log" 2>&1 || { fail "--collect"; cat "$work/log"; }
diff <(rows "$work/local/small_summary.csv") <(rows "$work/nowait/small_summary.csv") >/dev/null ||
  fail "the --no-wait sweep's collected table differs from the local one"

# Failed and invalid points through Slurm: listed with their messages; a rerun submits the failed one alone.
mixed_sweep "$work/mixed.yaml"
"$locosim" sweep "$work/mixed.yaml" -o "$work/mixed" --slurm --poll-s 0.5 >"$work/log" 2>&1
[ $? -eq 1 ] || fail "slurm sweep with failed points must exit 1"
grep -qF "submitted 2 points as job array" "$work/log" || { fail "only the valid points are submitted"; cat "$work/log"; }
grep -qF "sweep point p0003 (max_creep=0.01, kp=1.5e6) failed: runaway wheel spin" "$work/log" || { fail "failed point listed"; cat "$work/log"; }
grep -qF "sweep point p0004 (max_creep=0.01, kp=-1) invalid: " "$work/log" || fail "invalid point listed"
"$locosim" sweep "$work/mixed.yaml" -o "$work/mixed" --slurm --poll-s 0.5 >"$work/log" 2>&1
grep -qF "submitted 1 points (1 done earlier) as job array" "$work/log" || { fail "rerun: the failed point alone"; cat "$work/log"; }
[ "$(wc -l <"$work/mixed/slurm/submission_2.tasks")" = 1 ] && grep -qx p0003 "$work/mixed/slurm/submission_2.tasks" ||
  fail "rerun: task list"

# An array task Slurm cancels: its point has no result, and the state Slurm gives is reported.
cat >"$work/long.yaml" <<YAML
base: $source_dir/configs/acceleration_comparison.yaml
set: {simulation.duration_s: 600.0, output.sample_period_s: 1.0}
grid:
  - {name: kp, key: control.kp_Nm, values: [1.5e6]}
YAML
"$locosim" sweep "$work/long.yaml" -o "$work/long" --slurm --poll-s 0.5 >"$work/long_log" 2>&1 &
pid=$!
for _ in $(seq 1 300); do
  job=$(sed -n 's/.* as job array \([0-9]*\) .*/\1/p' "$work/long_log")
  [ -n "$job" ] && [ "$(squeue -h -j "$job" -o %T 2>/dev/null)" = RUNNING ] && break
  sleep 0.2
done
scancel "$job"
wait "$pid"
[ $? -eq 1 ] || fail "a cancelled task's sweep must exit 1"
grep -qE "sweep point p0001 \(kp=1.5e6\): no result from array task 0 \(.*CANCELLED" "$work/long_log" ||
  { fail "cancelled task reported"; cat "$work/long_log"; }

[ "$failures" -eq 0 ] && echo "sweep Slurm tests passed"
exit $((failures > 0))

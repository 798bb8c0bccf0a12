#!/usr/bin/env bash
# Test of the private one-node Slurm cluster (scripts/slurm_one_node.sh, docs/slurm.md): it starts
# in a per-process directory, runs a 4-task job array submitted with `sbatch --parsable --wait`
# (each task writes its own file), runs two tasks at the same time (their [start, end] intervals
# around a `sleep 2` overlap), keeps a completion record per array task with its state and exit
# code (the job completion file and `scontrol show job`), and stops leaving no daemon behind.
# Exits 77 (skipped) when no cluster can be started here (no Slurm, not root, ...).
# Usage: slurm_cluster_test.sh [SOURCE_DIR]
set -u
source_dir=${1:-$(cd "$(dirname "$0")/../.." && pwd)}
cluster_script=$source_dir/scripts/slurm_one_node.sh
work=$(mktemp -d /tmp/locosim-slurm.XXXXXX)
chmod 755 "$work"   # munged requires a socket path searchable by all
cluster=$work/cluster
trap 'bash "$cluster_script" stop "$cluster"; rm -rf "$work"' EXIT
failures=0
fail() { echo "FAIL: $*"; failures=$((failures + 1)); }

source "$(dirname "$0")/test_cluster.sh"
start_test_cluster "$cluster"
echo "cluster started in $(cat "$cluster/start_seconds") s"

# Each task: its start time, 2 s of work, its end time (seconds since the epoch).
mkdir -p "$work/out"
cat >"$work/task.sh" <<'EOF'
#!/usr/bin/env bash
start=$(date +%s.%N)
sleep 2
echo "$SLURM_ARRAY_JOB_ID $SLURM_ARRAY_TASK_ID $start $(date +%s.%N)" >"$OUT_DIR/$SLURM_ARRAY_TASK_ID.txt"
EOF
submitted=$(date +%s.%N)
job=$(OUT_DIR=$work/out sbatch --parsable --array=0-3 --wait --chdir="$work" \
        --output="$work/out/slurm-%A_%a.log" "$work/task.sh" 2>"$work/sbatch.err")
status=$?
finished=$(date +%s.%N)
[ "$status" -eq 0 ] || { fail "sbatch --wait exited $status"; cat "$work/sbatch.err"; }
case "$job" in
  ''|*[!0-9]*) fail "sbatch --parsable printed '$job', expected a job ID alone" ;;
esac

for task in 0 1 2 3; do
  [ -s "$work/out/$task.txt" ] || { fail "array task $task wrote no $work/out/$task.txt"; continue; }
  read -r job_id task_id _ _ <"$work/out/$task.txt"
  [ "$job_id $task_id" = "$job $task" ] || fail "task $task: file says job $job_id task $task_id"
done

# At least two tasks overlap in time; the first start after sbatch.
/usr/bin/python3 - "$submitted" "$finished" "$work"/out/[0-3].txt <<'PY' || fail "no two array tasks ran at the same time"
import itertools, sys
submitted, finished = float(sys.argv[1]), float(sys.argv[2])
intervals = []
for name in sys.argv[3:]:
    fields = open(name).read().split()
    intervals.append((float(fields[2]), float(fields[3])))
overlapping = [(a, b) for a, b in itertools.combinations(intervals, 2) if a[0] < b[1] and b[0] < a[1]]
first_start = min(start for start, _ in intervals)
print(f"first task running {first_start - submitted:.2f} s after sbatch; "
      f"last task done {max(end for _, end in intervals) - submitted:.2f} s after; "
      f"sbatch --wait returned {finished - submitted:.2f} s after; "
      f"{len(overlapping)} overlapping task pairs")
sys.exit(0 if overlapping else 1)
PY

# A completion record per array task in the job completion file named by the configuration.
completion_file=$(scontrol show config | awk '$1 == "JobCompLoc" { print $3 }')
[ "$completion_file" = "$cluster/jobcomp.txt" ] || fail "JobCompLoc is '$completion_file', expected $cluster/jobcomp.txt"
/usr/bin/python3 - "$completion_file" "$job" <<'PY' || fail "job completion records"
import sys
path, job = sys.argv[1], sys.argv[2]
records = [dict(field.split("=", 1) for field in line.split() if "=" in field) for line in open(path)]
tasks = {r["ArrayTaskId"]: r for r in records if r.get("ArrayJobId") == job}
if sorted(tasks) != ["0", "1", "2", "3"]:
    sys.exit(f"{path}: array tasks {sorted(tasks)} of job {job}, expected 0..3")
bad = {t: (r["JobState"], r["ExitCode"]) for t, r in tasks.items() if (r["JobState"], r["ExitCode"]) != ("COMPLETED", "0:0")}
if bad:
    sys.exit(f"{path}: tasks not COMPLETED with exit code 0:0: {bad}")
PY
states=$(scontrol -o show job "$job" | grep -o 'JobState=[A-Z]*' | sort | uniq -c | tr -s ' ')
[ "$states" = " 4 JobState=COMPLETED" ] || fail "scontrol show job $job: states '$states', expected 4 COMPLETED"

pids=$(cat "$cluster"/pids/*.pid)
bash "$cluster_script" stop "$cluster"
for pid in $pids; do
  if [ -d "/proc/$pid" ] && [ "$(awk '{ print $3 }' "/proc/$pid/stat" 2>/dev/null)" != Z ]; then
    fail "daemon $pid ($(cat "/proc/$pid/comm" 2>/dev/null)) still running after stop"
  fi
done

if [ "$failures" -gt 0 ]; then
  echo "$failures failure(s)"
  exit 1
fi
echo "slurm cluster test passed"

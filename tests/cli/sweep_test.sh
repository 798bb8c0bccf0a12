#!/usr/bin/env bash
# Tests of `locosim sweep` on the local cores: a small sweep writes a result file per point,
# the manifest and the one table (a row per point, the swept values as columns); a second run
# resumes without running anything; an interrupted sweep resumes without re-running its
# finished points; a bad value is reported by its point's name while the other points run; a
# directory holding another sweep is refused; --collect and `summarize DIR` give the same table.
# Usage: sweep_test.sh PATH/TO/locosim SOURCE_DIR
set -u
locosim=$1
source_dir=$2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
failures=0
fail() { echo "FAIL: $*"; failures=$((failures + 1)); }
source "$(dirname "$0")/sweep_fixtures.sh"
rows() { grep -v '^#' "$1" | tail -n +2; }   # a table's rows, without provenance and header

small_sweep "$work/small.yaml"

# --check: lists the points, runs nothing.
"$locosim" sweep "$work/small.yaml" --check >"$work/log" 2>&1 || { fail "--check"; cat "$work/log"; }
grep -qF "p0006 (mu0_dry=0.45, variant=axle:ac_induction)" "$work/log" || { fail "--check lists the points"; cat "$work/log"; }
[ ! -e "$work/out" ] || fail "--check wrote something"

# A run: six result files, the manifest and the table.
"$locosim" sweep "$work/small.yaml" -o "$work/out" -j 2 >"$work/log" 2>&1 || { fail "small sweep"; cat "$work/log"; }
for p in p0001 p0002 p0003 p0004 p0005 p0006; do [ -s "$work/out/points/$p.h5" ] || fail "missing $p.h5"; done
table="$work/out/small_summary.csv"
[ -s "$table" ] && [ -s "$work/out/small_summary.md" ] && [ -s "$work/out/manifest.csv" ] || fail "table or manifest missing"
header=$(grep -v '^#' "$table" | head -1)
case "$header" in
  point,status,mu0_dry,variant,file,error,mean_tractive_effort_N,*) ;;
  *) fail "table header: $header" ;;
esac
[ "$(rows "$table" | wc -l)" = 6 ] || fail "table: six rows"
rows "$table" | grep -q '^p0005,done,0.45,bogie:ac_induction,points/p0005.h5,,' || { fail "table row p0005"; rows "$table"; }
grep -qF "# swept: mu0_dry,variant" "$table" || fail "table: swept columns in the header"
# The figures follow the physics: more friction, more mean tractive effort for every variant.
/usr/bin/python3 - "$table" <<'PY' || fail "tractive effort rises with mu0"
import csv, sys
rows = [r for r in csv.DictReader(l for l in open(sys.argv[1]) if not l.startswith('#'))]
te = {(r['mu0_dry'], r['variant']): float(r['mean_tractive_effort_N']) for r in rows}
for v in ('locomotive:dc_series_parallel', 'bogie:ac_induction', 'axle:ac_induction'):
    assert te[('0.45', v)] > te[('0.35', v)], (v, te)
PY

# Run again: nothing left to run.
"$locosim" sweep "$work/small.yaml" -o "$work/out" >"$work/log" 2>&1 || { fail "second run"; cat "$work/log"; }
grep -qF "resuming: 6 finished earlier, not run again; 0 to run" "$work/log" || { fail "resume message"; cat "$work/log"; }

# --collect and summarize DIR give the same rows.
"$locosim" sweep --collect "$work/out" >"$work/log" 2>&1 || { fail "--collect"; cat "$work/log"; }
"$locosim" summarize "$work/out" -o "$work/summary.csv" >"$work/log" 2>&1 || { fail "summarize DIR"; cat "$work/log"; }
diff <(rows "$table") <(rows "$work/summary.csv") >/dev/null || fail "summarize DIR differs from the sweep's table"

# Another sweep into the same directory is refused, naming the difference.
sed 's/values: \[0.35, 0.45\]/values: [0.35, 0.40]/' "$work/small.yaml" >"$work/other.yaml"
"$locosim" sweep "$work/other.yaml" -o "$work/out" >"$work/log" 2>&1
[ $? -eq 2 ] || fail "another sweep into the directory must exit 2"
grep -qF "holds another sweep: its point p0004 (mu0_dry=0.45, variant=locomotive:dc_series_parallel) differs" "$work/log" ||
  { fail "another sweep: message"; cat "$work/log"; }

# A bad sweep file: exit 2, nothing written.
printf 'base: %s\ngrid:\n  - {key: control.kp_Nm, valeus: [1]}\n' "$source_dir/configs/acceleration_comparison.yaml" >"$work/bad.yaml"
"$locosim" sweep "$work/bad.yaml" -o "$work/bad_out" >"$work/log" 2>&1
[ $? -eq 2 ] || fail "bad sweep file must exit 2"
grep -qF "bad.yaml:3:" "$work/log" || { fail "bad sweep file: message names the place"; cat "$work/log"; }
[ ! -e "$work/bad_out/sweep_plan.yaml" ] || fail "bad sweep file left a plan"

# --slurm where there is no Slurm: exit 2, saying so.
mkdir "$work/no_slurm_bin"
PATH="$work/no_slurm_bin" "$locosim" sweep "$work/small.yaml" -o "$work/no_slurm" --slurm >"$work/log" 2>&1
[ $? -eq 2 ] || fail "--slurm without sbatch must exit 2"
grep -qF "sbatch is not installed or not on PATH" "$work/log" || { fail "--slurm without sbatch: message"; cat "$work/log"; }

# A bad value at one point and a run-time failure at another: both reported by name, the others run.
mixed_sweep "$work/mixed.yaml"
"$locosim" sweep "$work/mixed.yaml" -o "$work/mixed" >"$work/log" 2>&1
[ $? -eq 1 ] || fail "a sweep with failed points must exit 1"
grep -qF "locosim: error: sweep point p0002 (max_creep=2.0, kp=-1): " "$work/log" || { fail "invalid point by name"; cat "$work/log"; }
grep -qF "control.kp_Nm = '-1': is out of range" "$work/log" || fail "invalid point: run's message"
grep -qF "p0003 (max_creep=0.01, kp=1.5e6) FAILED (exit 1): runaway wheel spin at t = " "$work/log" || { fail "failed point by name"; cat "$work/log"; }
grep -qF "1 done, 1 failed, 2 invalid" "$work/log" || fail "counts"
[ -s "$work/mixed/points/p0001.h5" ] || fail "the good point ran"
rows "$work/mixed/mixed_summary.csv" | grep -q '^p0003,failed,0.01,1.5e6,,runaway wheel spin' || { fail "failed row"; rows "$work/mixed/mixed_summary.csv"; }

# Interrupted after some points: those are not run again, the rest are.
cat >"$work/long.yaml" <<YAML
base: $source_dir/configs/acceleration_comparison.yaml
set: {simulation.duration_s: 40.0, output.sample_period_s: 0.1}
grid:
  - {name: kp, key: control.kp_Nm, values: [1.0e6, 1.2e6, 1.4e6, 1.6e6, 1.8e6, 2.0e6]}
YAML
"$locosim" sweep "$work/long.yaml" -o "$work/long" -j 1 >"$work/long_log" 2>&1 &
pid=$!
for _ in $(seq 1 600); do
  [ "$(ls "$work/long/points/" 2>/dev/null | grep -c '\.h5$')" -ge 2 ] && break
  sleep 0.1
done
kill -INT "$pid"
wait "$pid"
status=$?
[ "$status" -eq 130 ] || { fail "interrupted sweep: exit $status, expected 130"; cat "$work/long_log"; }
done_before=$(ls "$work/long/points/" | grep -c '\.h5$')
ls "$work/long/points/" | grep -q partial && fail "an interrupted point left a partial file"
[ "$done_before" -ge 2 ] && [ "$done_before" -lt 6 ] || fail "interrupted after $done_before points"
"$locosim" sweep "$work/long.yaml" -o "$work/long" -j 2 >"$work/log" 2>&1 || { fail "resumed sweep"; cat "$work/log"; }
grep -qF "resuming: $done_before finished earlier, not run again; $((6 - done_before)) to run" "$work/log" ||
  { fail "resume after interrupt"; cat "$work/log"; }
[ "$(grep -c ' done in ' "$work/log")" = $((6 - done_before)) ] || fail "resumed sweep ran more than the missing points"
echo "interrupted sweep: $done_before of 6 points were not re-run"
[ "$(rows "$work/long/long_summary.csv" | grep -c ',done,')" = 6 ] || fail "resumed sweep: six done rows"

[ "$failures" -eq 0 ] && echo "sweep tests passed"
exit $((failures > 0))

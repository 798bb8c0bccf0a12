#!/usr/bin/env bash
# Tests of `locosim compare`: bad variants are refused with the reason, a short comparison
# writes one HDF5 file per variant and the summary table.
# Usage: compare_test.sh PATH/TO/locosim SOURCE_DIR
set -u
locosim=$1
source_dir=$2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
failures=0
fail() { echo "FAIL: $*"; failures=$((failures + 1)); }
sed -e 's/  duration_s: 120.0 /  duration_s: 3.0 /' -e "s|file: ../models/|file: $source_dir/models/|" \
  "$source_dir/configs/acceleration_comparison.yaml" >"$work/short.yaml"

"$locosim" compare "$work/short.yaml" --variants wheel:ac_torque_source,axle:ac_torque_source -o "$work/out" >"$work/log" 2>&1
[ $? -eq 2 ] || fail "unknown configuration must exit 2"
grep -qF "'wheel' is not a control configuration; valid are: locomotive, bogie, axle" "$work/log" || { fail "message"; cat "$work/log"; }

"$locosim" compare "$work/short.yaml" --variants axle:dc_series_parallel,axle:ac_torque_source -o "$work/out" >"$work/log" 2>&1
[ $? -eq 2 ] || fail "axle control with one DC generator must exit 2"
grep -qF "only locomotive control (one command to the generator) makes physical sense" "$work/log" || { fail "dc message"; cat "$work/log"; }

"$locosim" compare "$work/short.yaml" --variants bogie:ac_inverter,axle:ac_induction -o "$work/out" >"$work/log" 2>&1
[ $? -eq 2 ] || fail "unknown drive must exit 2"
grep -qF "unknown drive 'ac_inverter'; valid are: ac_torque_source, ac_induction, dc_series_parallel" "$work/log" || { fail "drive message"; cat "$work/log"; }

"$locosim" compare "$work/short.yaml" --variants locomotive:dc_series_parallel,bogie:ac_torque_source,bogie:ac_induction \
  -o "$work/out" --no-plot >"$work/log" 2>&1 || { fail "short comparison"; cat "$work/log"; }
for f in short_locomotive_dc_series_parallel.h5 short_bogie_ac_torque_source.h5 short_bogie_ac_induction.h5 \
         short_summary.csv short_summary.md; do
  [ -s "$work/out/$f" ] || fail "missing $f"
done
[ "$(wc -l <"$work/out/short_summary.csv")" = 4 ] || fail "summary: expected a header and three rows"
head -1 "$work/out/short_summary.csv" | grep -q "^variant,mean_tractive_effort_kN,traction_phase_s,time_to_target_s" || fail "summary header"
head -1 "$work/out/short_summary.csv" | grep -q ",bogie_torque_share_axle1,.*,bogie_torque_share_axle6$" || fail "summary: torque shares"
# Equal torque: every share of the torque-source bogies is exactly a third.
grep "^bogie_ac_torque_source," "$work/out/short_summary.csv" | awk -F, '{for (i = NF - 5; i <= NF; ++i) if ($i != "0.3333") exit 1}' \
  || fail "torque-source shares are not 1/3"
grep -q "| share of the bogie's torque |" "$work/out/short_summary.md" || fail "summary.md: torque share table"
[ $failures -eq 0 ] && echo "compare tests passed"
exit $failures

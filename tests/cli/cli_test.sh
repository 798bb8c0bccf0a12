#!/usr/bin/env bash
# Tests of the `locosim` command as a user meets it: help, a run, bad input (exit code,
# message naming file/key/value, no result file left), a runaway run, and `curve`.
# Usage: cli_test.sh PATH/TO/locosim SOURCE_DIR
set -u
locosim=$1
source_dir=$2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
failures=0
fail() { echo "FAIL: $*"; failures=$((failures + 1)); }
expect_code() { # expected actual what
  [ "$1" = "$2" ] || fail "$3: exit code $2, expected $1"
}
expect_in() { # needle file what
  grep -qF -- "$1" "$2" || { fail "$3: output lacks '$1'"; sed 's/^/    | /' "$2"; }
}

# Help for the command and every subcommand.
"$locosim" --help >"$work/out" 2>&1; expect_code 0 $? "--help"
expect_in "run" "$work/out" "--help"; expect_in "curve" "$work/out" "--help"
for sub in irregularity summarize run curve compare study; do
  "$locosim" $sub --help >"$work/out" 2>&1; expect_code 0 $? "$sub --help"
done
expect_in "CONFIG" "$work/out" "curve --help"
"$locosim" >"$work/out" 2>&1; expect_code 2 $? "no subcommand"
"$locosim" run --bogus x >"$work/out" 2>&1; expect_code 2 $? "unknown option"

# A short valid run writes the file and prints the summary; not a terminal: no progress bar.
sed 's/duration_s: 10.0 /duration_s: 1.0 /' "$source_dir/configs/case1_constant_speed.yaml" >"$work/short.yaml"
"$locosim" run "$work/short.yaml" -o "$work/short.h5" >"$work/out" 2>"$work/err"; expect_code 0 $? "valid run"
[ -s "$work/short.h5" ] || fail "valid run: no result file"
[ -e "$work/short.h5.partial" ] && fail "valid run: temporary file left behind"
expect_in "simulated 1.000 s (1000 steps)" "$work/out" "valid run summary"
expect_in "real-time factor" "$work/out" "valid run summary"
[ -s "$work/err" ] && fail "valid run: unexpected stderr (progress bar when not a terminal?)"
# Default output name: results/<config stem>.h5 relative to the working directory.
(cd "$work" && "$locosim" run short.yaml --quiet >/dev/null 2>&1); expect_code 0 $? "default output"
[ -s "$work/results/short.h5" ] || fail "default output: results/short.h5 missing"

# Bad key, bad value, missing file: exit 2, message names file, key, value; no file written.
sed 's/kp_Nm: 1.5e6/kp_Nm: fast/' "$source_dir/configs/case1_constant_speed.yaml" >"$work/bad_value.yaml"
"$locosim" run "$work/bad_value.yaml" -o "$work/bad.h5" >"$work/out" 2>&1; expect_code 2 $? "bad value"
expect_in "bad_value.yaml:" "$work/out" "bad value"
expect_in "control.kp_Nm = 'fast': is not a number" "$work/out" "bad value"
sed 's/^model: single_wheelset/model: single_wheelset\nwheel_count: 12/' "$source_dir/configs/case1_constant_speed.yaml" >"$work/bad_key.yaml"
"$locosim" run "$work/bad_key.yaml" -o "$work/bad.h5" >"$work/out" 2>&1; expect_code 2 $? "bad key"
expect_in "unknown key 'wheel_count'" "$work/out" "bad key"
"$locosim" run "$work/missing.yaml" -o "$work/bad.h5" >"$work/out" 2>&1; expect_code 2 $? "missing file"
expect_in "missing.yaml: no such config file" "$work/out" "missing file"
[ -e "$work/bad.h5" ] || [ -e "$work/bad.h5.partial" ] && fail "bad input: a result file was written"

# Runaway wheel spin: exit 1, time and signal named, no result file (not even the temporary).
sed 's/enabled: true/enabled: false/' "$source_dir/configs/case1_constant_speed.yaml" >"$work/runaway.yaml"
"$locosim" run "$work/runaway.yaml" -o "$work/runaway.h5" >"$work/out" 2>&1; expect_code 1 $? "runaway"
expect_in "runaway wheel spin at t = " "$work/out" "runaway"
expect_in "axle 1 creep" "$work/out" "runaway"
[ -e "$work/runaway.h5" ] || [ -e "$work/runaway.h5.partial" ] && fail "runaway: a result file was left"

# curve: CSV header, the requested points, zero force at zero creep, overrides, errors.
"$locosim" curve --creep-max 0.1 --creep-step 0.01 >"$work/curve.csv" 2>&1; expect_code 0 $? "curve"
[ "$(head -1 "$work/curve.csv")" = "creep,force_N,mu" ] || fail "curve: header"
[ "$(wc -l <"$work/curve.csv")" = 12 ] || fail "curve: expected 11 points, got $(($(wc -l <"$work/curve.csv") - 1))"
[ "$(sed -n 2p "$work/curve.csv")" = "0,0,0" ] || fail "curve: zero creep must give zero force"
"$locosim" curve "$source_dir/configs/case1_constant_speed.yaml" --condition wet --creep-min 0.15 --creep-max 0.15 \
  --creep-step 0.01 >"$work/wet.csv" 2>&1; expect_code 0 $? "curve from config"
mu_wet=$(sed -n 2p "$work/wet.csv" | cut -d, -f3)
awk -v m="$mu_wet" 'BEGIN { exit !(m > 0.26 && m < 0.28) }' || fail "curve: wet mu at 0.15 is $mu_wet, expected ≈ 0.27"
"$locosim" curve --Q -5 >"$work/out" 2>&1; expect_code 2 $? "curve bad --Q"
expect_in "--Q = -5" "$work/out" "curve bad --Q"
"$locosim" curve --condition ice >"$work/out" 2>&1; expect_code 2 $? "curve bad --condition"
expect_in "built in are: dry, wet" "$work/out" "curve bad --condition"

# study: the Fig 6.4 adhesion curves as CSV with the peaks printed; bad input exits 2.
"$locosim" study "$source_dir/configs/fig64_adhesion_curves.yaml" -o "$work/study" --no-plot >"$work/out" 2>&1
expect_code 0 $? "study"
[ -s "$work/study/fig64_adhesion_curves.csv" ] || fail "study: no CSV"
[ -e "$work/study/fig64_adhesion_curves.csv.partial" ] && fail "study: temporary CSV left behind"
expect_in "AC individual control   peak" "$work/out" "study"
head -1 "$work/study/fig64_adhesion_curves.csv" | grep -q "^# title: Fig 6.4: " || fail "study: CSV title line"
sed -n 2p "$work/study/fig64_adhesion_curves.csv" | grep -q "^reference_creep,dc_locomotive_kN,ac_bogie_induction_kN,ac_bogie_torque_source_kN,ac_individual_kN" || fail "study: CSV header"
sed 's/^speed_kmh: 20.0 /speed_kmh: -3 /' "$source_dir/configs/fig64_adhesion_curves.yaml" >"$work/bad_study.yaml"
"$locosim" study "$work/bad_study.yaml" -o "$work/study" --no-plot >"$work/out" 2>&1; expect_code 2 $? "study bad value"
expect_in "speed_kmh = '-3': is out of range" "$work/out" "study bad value"

# Every error is exactly one line `locosim: error: …` with exit 2 (bad input), never an abort
# or a library's console noise.
expect_one_error() { # expected-code actual-code output-file needle what
  expect_code "$1" "$2" "$5"
  [ "$(wc -l <"$3")" = 1 ] || { fail "$5: expected exactly one line of output"; sed 's/^/    | /' "$3"; }
  grep -q '^locosim: error: ' "$3" || fail "$5: the line does not start with 'locosim: error: '"
  expect_in "$4" "$3" "$5"
}
long_name="$work/$(printf 'n%.0s' $(seq 300)).yaml"
"$locosim" run "$long_name" -o "$work/bad.h5" >"$work/out" 2>&1
expect_one_error 2 $? "$work/out" "cannot open the config file: File name too long" "300-character file name"
mkdir -p "$work/dir.yaml"
"$locosim" run "$work/dir.yaml" -o "$work/bad.h5" >"$work/out" 2>&1
expect_one_error 2 $? "$work/out" "dir.yaml: is a directory; expected a config file" "directory as config"
ln -s "$work/gone.yaml" "$work/dangling.yaml"
"$locosim" run "$work/dangling.yaml" -o "$work/bad.h5" >"$work/out" 2>&1
expect_one_error 2 $? "$work/out" "dangling.yaml: is a symbolic link to a missing file" "dangling symlink"
"$locosim" run /dev/zero -o "$work/bad.h5" >"$work/out" 2>&1
expect_one_error 2 $? "$work/out" "/dev/zero: is a character device; expected a regular config file" "/dev/zero"
mkfifo "$work/fifo.yaml"
timeout 20 "$locosim" run "$work/fifo.yaml" -o "$work/bad.h5" >"$work/out" 2>&1
expect_one_error 2 $? "$work/out" "fifo.yaml: is a FIFO (named pipe); expected a regular config file" "FIFO"
{ cat "$source_dir/configs/case1_constant_speed.yaml"; head -c 5000000 /dev/zero | tr '\0' '#'; echo; } >"$work/big.yaml"
"$locosim" run "$work/big.yaml" -o "$work/bad.h5" >"$work/out" 2>&1
expect_one_error 2 $? "$work/out" "a config file may be at most 4194304 bytes" "config over 4 MiB"
sed 's/^model: single_wheelset/model: single_wheelset\nmodel: locomotive/' "$source_dir/configs/case1_constant_speed.yaml" >"$work/dup.yaml"
"$locosim" run "$work/dup.yaml" -o "$work/bad.h5" >"$work/out" 2>&1
expect_one_error 2 $? "$work/out" "duplicate key 'model' (first given at line 6, again at line 7)" "duplicate key"
sed 's/enabled: true/enabled: yes/' "$source_dir/configs/case1_constant_speed.yaml" >"$work/yes.yaml"
"$locosim" run "$work/yes.yaml" -o "$work/bad.h5" >"$work/out" 2>&1
expect_one_error 2 $? "$work/out" "control.enabled = 'yes': is not a boolean; expected true or false" "boolean yes"

# The locomotive model: a copy of the shipped files, broken one way at a time.
model_case() { # what needle sed-expression-on-urdf [sed-expression-on-yaml]
  rm -rf "$work/m"; mkdir -p "$work/m"
  sed "$3" "$source_dir/models/coco_locomotive.urdf" >"$work/m/coco_locomotive.urdf"
  sed "${4:-}" "$source_dir/models/coco_locomotive.yaml" >"$work/m/coco_locomotive.yaml"
  sed -e "s|file: ../models/coco_locomotive.yaml|file: $work/m/coco_locomotive.yaml|" \
    -e "s|file: ../models/ac_induction_drive.yaml|file: $source_dir/models/ac_induction_drive.yaml|" \
    "$source_dir/configs/case1_locomotive.yaml" >"$work/m/config.yaml"
  "$locosim" run "$work/m/config.yaml" -o "$work/bad.h5" >"$work/out" 2>&1
  expect_one_error 2 $? "$work/out" "$2" "$1"
}
model_case "URDF is a directory" "m/.: is a directory; expected a URDF file" "" "s|^urdf: coco_locomotive.urdf|urdf: .|"
model_case "URDF name 300 characters" "cannot open the URDF file: File name too long" "" \
  "s|^urdf: coco_locomotive.urdf|urdf: $(printf 'u%.0s' $(seq 300)).urdf|"
model_case "urdfdom failure, its console quiet" "coco_locomotive.urdf: not a valid URDF: " \
  's|<parent link="bogie_front"/>|<parent link="bogie_middle"/>|'
model_case "malformed XML" "coco_locomotive.urdf:15:" 's|^<robot name="coco_heavy_haul_locomotive">|&\n<link name="x"<|'
model_case "bad inertia" "link 'carbody': inertia (ixx 114000, iyy 3e+06, izz 3e+06, ixy 1e+06, ixz 0, iyz 0) is not positive definite" \
  's|ixx="1.14e5" ixy="0"|ixx="1.14e5" ixy="1.0e6"|'
model_case "triangle inequality" "link 'wheelset_1': inertia (ixx 1500, iyy 1351, izz 5000, ixy 0, ixz 0, iyz 0) violates the triangle inequality" \
  '0,/izz="1500"/s|iyy="1351" iyz="0" izz="1500"|iyy="1351" iyz="0" izz="5000"|'
model_case "wheel off the rail" "axle centre at z = 0.6 m above the rail" '0,/0.0 0 0.5335/s|"0.0 0 0.5335"|"0.0 0 0.6"|'
model_case "non-planar joint type" "type 'continuous'; expected type 'planar'" '0,/type="planar"/s|type="planar"|type="continuous"|'
deep=$(printf '<a>%.0s' $(seq 100000); printf '</a>%.0s' $(seq 100000))
rm -rf "$work/m"; mkdir -p "$work/m"
{ echo '<?xml version="1.0"?>'; echo '<robot name="deep">'; echo "$deep"; echo '</robot>'; } >"$work/m/coco_locomotive.urdf"
cp "$source_dir/models/coco_locomotive.yaml" "$work/m/"
sed -e "s|file: ../models/coco_locomotive.yaml|file: $work/m/coco_locomotive.yaml|" \
  -e "s|file: ../models/ac_induction_drive.yaml|file: $source_dir/models/ac_induction_drive.yaml|" \
  "$source_dir/configs/case1_locomotive.yaml" >"$work/m/config.yaml"
"$locosim" run "$work/m/config.yaml" -o "$work/bad.h5" >"$work/out" 2>&1
expect_one_error 2 $? "$work/out" "coco_locomotive.urdf:3: XML elements nested more than 64 deep" "URDF nested 100000 deep"
[ -e "$work/bad.h5" ] || [ -e "$work/bad.h5.partial" ] && fail "bad input: a result file was written"

# A path the system cannot resolve in a key that names a file: bad input, one line, exit 2.
sed "s|file: ../models/coco_locomotive.yaml|file: $(printf 'f%.0s' $(seq 300)).yaml|" \
  "$source_dir/configs/case1_locomotive.yaml" >"$work/long_model.yaml"
"$locosim" run "$work/long_model.yaml" -o "$work/bad.h5" >"$work/out" 2>&1
expect_one_error 2 $? "$work/out" "locomotive_model.file = " "300-character model file name"
expect_in "File name too long" "$work/out" "300-character model file name"
sed "s|file: ../models/ac_induction_drive.yaml|file: $(printf 'd%.0s' $(seq 300)).yaml|; s|file: ../models/coco|file: $source_dir/models/coco|" \
  "$source_dir/configs/acceleration_comparison.yaml" >"$work/long_drive.yaml"
"$locosim" run "$work/long_drive.yaml" -o "$work/bad.h5" >"$work/out" 2>&1
expect_one_error 2 $? "$work/out" "power_plant.induction_drive.file = " "300-character drive file name"

[ $failures -eq 0 ] && echo "cli tests passed"
exit $failures

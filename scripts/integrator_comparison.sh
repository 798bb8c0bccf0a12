#!/bin/bash
# locosim — cost and error of every integration scheme on one full-model scenario.
# Owns: the runs behind docs/performance.md's table: a reference at one eighth of the config's
# step (Heun, same control period, rows every 1 ms), then each scheme at the config's step, each
# compared by scripts/integrator_accuracy.py; prints scheme, wall time and the worst figures.
# Usage: scripts/integrator_comparison.sh CONFIG.yaml [--window FROM:TO ...]   (from the source tree,
# after a build; the files go to a temporary directory that is removed at the end)
set -euo pipefail
config=$1; shift
here=$(cd "$(dirname "$0")/.." && pwd)
locosim=${LOCOSIM:-$here/build/src/locosim}
work=$(mktemp -d); trap 'rm -rf "$work"' EXIT
step=$(/usr/bin/python3 -c "import yaml,sys; print(yaml.safe_load(open(sys.argv[1]))['simulation']['step_s'])" "$config")
control=$(/usr/bin/python3 -c "import yaml,sys; s=yaml.safe_load(open(sys.argv[1]))['simulation']; print(s.get('control_period_s', s['step_s']))" "$config")
fine=$(/usr/bin/python3 -c "print($step / 8)")
"$locosim" run "$config" -o "$work/reference.h5" -q --no-plot --set simulation.integrator=heun \
  --set simulation.step_s="$fine" --set simulation.control_period_s="$control" --set output.sample_period_s=0.001 >/dev/null
for scheme in heun semi_implicit_euler rk_merson semi_explicit_euler2 multirate; do
  # The multirate scheme is the planar model's alone.
  if [ "$scheme" = multirate ] && grep -q '^ *dimensions: *spatial' "$config"; then continue; fi
  start=$(date +%s.%N)
  "$locosim" run "$config" -o "$work/$scheme.h5" -q --no-plot --set simulation.integrator="$scheme" \
    --set output.sample_period_s=0.001 >/dev/null
  wall=$(/usr/bin/python3 -c "import time; print(f'{time.time() - $start:.2f}')")
  figures=$(/usr/bin/python3 "$here/scripts/integrator_accuracy.py" "$work/reference.h5" "$work/$scheme.h5" "$@" | grep '^worst')
  echo "$scheme: wall $wall s; $figures"
done

# Sourced by the sweep tests: sweep files over configs/acceleration_comparison.yaml shortened to
# 3 s. Needs $source_dir.
# small_sweep FILE: dry μ0 (2 levels) × three control variants, six points.
small_sweep() {
  cat >"$1" <<YAML
description: "a small sweep"
base: $source_dir/configs/acceleration_comparison.yaml
set:
  simulation.duration_s: 3.0
  friction.conditions.dry: {mu_s: 0.47, A: 0.44, B_s_per_m: 0.7, kA: 0.6, kS: 0.15}
  output.sample_period_s: 0.1
  output.groups: [vehicle, axles]
grid:
  - {name: mu0_dry, key: friction.conditions.dry.mu_s, values: [0.35, 0.45]}
variants: [locomotive:dc_series_parallel, bogie:ac_induction, axle:ac_induction]
YAML
}
# mixed_sweep FILE: max_creep × kp, four points: one done, one failed at run time (runaway wheel
# spin at max_creep 0.01), two invalid (kp < 0).
mixed_sweep() {
  cat >"$1" <<YAML
base: $source_dir/configs/acceleration_comparison.yaml
set: {simulation.duration_s: 3.0, output.sample_period_s: 0.1}
grid:
  - {name: max_creep, key: simulation.max_creep, values: [2.0, 0.01]}
  - {name: kp, key: control.kp_Nm, values: [1.5e6, -1]}
YAML
}

# Sweep: the acceleration comparison (configs/acceleration_comparison.yaml: 10 km/h start, notch 8,
# 30 x 120 t, dry rail with a wet section from 150 m) over the dry rail's friction coefficient
# mu0 (5 levels) x the wet section's length (3) x the four control configurations: 60 points.
#   locosim sweep configs/sweeps/acceleration_friction_patch_control.yaml -j 2
#   locosim sweep configs/sweeps/acceleration_friction_patch_control.yaml --slurm --array-throttle 16
#   scripts/plot_sweep.py results/acceleration_friction_patch_control/acceleration_friction_patch_control_summary.csv \
#       --metric mean_tractive_effort_N --x mu0_dry --group variant --scale 1e-3 --unit kN -o te_over_mu0.png
# Keys and their units: docs/sweep.md; the base config's keys: docs/config.md.
description: "Acceleration comparison over dry mu0 (5) x wet-section length (3) x control configuration (4)"
base: ../acceleration_comparison.yaml

set:                                   # the same at every point
  # the built-in dry condition (SPEC Table 6.2) written out, so that its mu_s can be swept
  friction.conditions.dry: {mu_s: 0.47, A: 0.44, B_s_per_m: 0.7, kA: 0.6, kS: 0.15}
  output.sample_period_s: 0.1          # [s] 10 Hz rows: small files; the figures use every step
  output.precision: float32

grid:                                  # full factorial, the first axis slowest
  - name: mu0_dry                      # [1] mu_s of the dry condition (Polach's mu0)
    key: friction.conditions.dry.mu_s
    range: {from: 0.35, to: 0.55, count: 5}
  - name: wet_patch_length_m           # [m] the wet section starts at 150 m (base config) ...
    values: [50, 150, 300]
    keys:                              # ... and ends at 150 m + the length
      - {key: "friction.schedule[2].from_m", offset: 150}

variants:                              # control:drive, as `locosim compare --variants`
  - locomotive:dc_series_parallel
  - bogie:ac_induction
  - axle:ac_induction
  - bogie:ac_torque_source

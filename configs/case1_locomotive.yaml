# Case 1 of the reference study (SPEC.md §7) on the full Co-Co model: constant speed, dry – wet – dry.
# The trailing train is held at 20 km/h; the locomotive pulls it through the coupler.
# Individual-axle control: one PI controller per axle, same gains as the single wheelset.
# The locomotive is held at 20 km/h; notch idle → 8 over the first 2 s, then 8; 10 s total.
# Friction dry 0–6 s, wet 6–8 s, dry 8–10 s; creep target 0.07 dry, 0.15 wet; PI control.
# Every key is documented in docs/config.md. Units are in the key names.
description: "Case 1: constant 20 km/h, dry-wet-dry, PI slip control per axle (full Co-Co model)"
model: locomotive

simulation:
  duration_s: 10.0             # [s]
  step_s: 0.001                # the wheelsets' step [s] (multirate scheme; bodies at body_step_s, 5 ms)
  control_period_s: 0.001      # controller sample period [s], a whole multiple of step_s
  creep_speed_floor_m_s: 0.5   # creep = (w r - V)/max(|V|, floor) [m/s]
  max_creep: 2.0               # |creep| above this stops the run as runaway wheel spin [-]

output:                        # what the result file holds (docs/config.md#output)
  sample_period_s: 0.001       # [s] every step: the fast creep and load transients after the friction changes
  groups: all                  # or a list, e.g. [vehicle, axles]
  compression: true            # shuffle + deflate
  precision: float64           # or float32 for the floating-point channels

motion:
  type: constant_speed         # the ground speed is held
  initial_speed_kmh: 20.0      # [km/h]

locomotive_model:              # the full Co-Co model: bodies in the URDF, force elements in the YAML
  file: ../models/coco_locomotive.yaml
  frontal_area_m2: 10.0        # for the Davis resistance [m^2]

train:                         # one locomotive + 30 coal wagons (SPEC.md §6)
  wagons: 30
  wagon_mass_kg: 120000        # gross [kg]
  wagon_axles: 4
  resistance: modified_davis   # modified_davis | none
  grade_permille: 0.0          # uphill positive [per mille]

power_plant:                   # SPEC.md §3, §6
  max_tractive_effort_N: 600000        # TE_max [N]
  max_power_W: 2900000                 # P_max at the rail [W]
  effort_speed_slope_N_per_m_s: 10000  # k_f [N/(m/s)]
  alternator_lag_s: 0.8                # tau_1, diesel-alternator [s]
  motor_lag_s: 0.033                   # tau_2, inverter + motor [s]
  motor_torque_limit_Nm: 53350         # per axle = TE_max r / n_m [N m]
  drive: ac_torque_source              # ac_torque_source (6.7) | ac_induction | dc_series_parallel (docs/drives.md)
  induction_drive:                     # read and checked always; used with drive: ac_induction
    file: ../models/ac_induction_drive.yaml   # motor, gear and inverter data
    frequency_reference: mean          # rotor speed a group inverter follows: mean | fastest | slowest
  notch_schedule:                      # (time, notch), linear between points, held after
    - {time_s: 0.0, notch: 0}
    - {time_s: 2.0, notch: 8}

# contact patch: the model file's defaults (SPEC.md §6)

friction:
  conditions:                  # SPEC.md Table 6.2 (also built in; listed here to be explicit)
    dry: {mu_s: 0.47, A: 0.44, B_s_per_m: 0.7, kA: 0.6, kS: 0.15}
    wet: {mu_s: 0.30, A: 0.38, B_s_per_m: 0.1, kA: 0.29, kS: 0.09}
  schedule:                    # piecewise constant in time
    - {from_s: 0.0, condition: dry}
    - {from_s: 6.0, condition: wet}
    - {from_s: 8.0, condition: dry}

control:
  enabled: true
  kp_Nm: 1.5e6                 # K_P [N m per unit creep]; with the 33 ms motor lag the creep loop
                               # is damped at zeta ≈ 0.27 at 20 km/h (docs/control.md)
  ki_Nm_per_s: 1.0e7           # K_I [N m per unit creep per s]
  configuration: axle          # locomotive | bogie | axle: one PI controller per axle (Fig 6.8)
  creep_target:
    type: per_condition        # s_opt by rail condition
    values: {dry: 0.07, wet: 0.15}

# Scenario (b): a 50 m wet patch (wet rail with a contaminant film) on a dry rail, met at a constant 40 km/h in notch 8 (full Co-Co
# model, planar). Each wheel sees the friction at its own position, so axle 1 enters the patch
# first and axle 6 (17.3 m behind) 1.56 s later.
# With rail cleaning (docs/rail_cleaning.md): every wheel removes a fraction 0.3 of the water left
# on its rail, recovering over 20 m behind it, so the trailing axles see a partly cleaned rail.
# Every key is documented in docs/config.md. Units are in the key names.
description: "Wet patch 50 m at 40 km/h, notch 8, with rail cleaning by the passing wheels"
model: locomotive

simulation:
  duration_s: 13.0             # [s]
  step_s: 0.001                # the wheelsets' step [s] (multirate scheme; bodies at body_step_s, 5 ms)
  control_period_s: 0.001      # controller sample period [s], a whole multiple of step_s
  creep_speed_floor_m_s: 0.5   # creep = (w r - V)/max(|V|, floor) [m/s]
  max_creep: 2.0               # |creep| above this stops the run as runaway wheel spin [-]

output:                        # what the result file holds (docs/config.md#output)
  sample_period_s: 0.001       # [s] every step: each axle's creep peak to within one control period
  groups: all                  # or a list, e.g. [vehicle, axles]
  compression: true            # shuffle + deflate
  precision: float64           # or float32 for the floating-point channels

motion:
  type: constant_speed         # the ground speed is held
  initial_speed_kmh: 40.0      # [km/h]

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
    # The patch: a wet rail with a contaminant film (assumed values, docs/rail_cleaning.md). The
    # reference wet rail carries notch 8 at 40 km/h (0.20 used, below its limit), so on it the
    # patch would limit nothing.
    wet_film: {mu_s: 0.18, A: 0.40, B_s_per_m: 0.3, kA: 0.2, kS: 0.06}
  schedule:                    # by position of each wheel centre along the track [m]
    - {from_m: 0.0, condition: dry}
    - {from_m: 65.0, condition: wet_film}  # axle 1 (x = 8.65 m at t = 0) enters at 5.07 s
    - {from_m: 115.0, condition: dry}    # a 50 m wet patch; axle 6 (x = -8.65 m) leaves at 11.13 s
  cleaning:                    # each passing wheel cleans the rail (docs/rail_cleaning.md)
    efficiency: 0.3            # eta: fraction of the contamination one wheel removes [1] (assumed)
    recovery_length_m: 20.0    # L: the cleaning decays as exp(-d/L) behind the wheel [m] (assumed)
    limit_condition: dry       # a fully cleaned rail is this condition

control:
  enabled: true
  kp_Nm: 1.5e6                 # K_P [N m per unit creep]; with the 33 ms motor lag the creep loop
                               # is damped at zeta ≈ 0.27 at 20 km/h (docs/control.md)
  ki_Nm_per_s: 1.0e7           # K_I [N m per unit creep per s]
  configuration: axle          # locomotive | bogie | axle: one PI controller per axle (Fig 6.8)
  creep_target:
    type: per_condition        # s_opt by rail condition
    values: {dry: 0.07, wet: 0.15, wet_film: 0.15}

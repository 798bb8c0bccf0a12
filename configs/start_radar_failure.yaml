# Scenario (a) of the strategy supervisor (docs/control.md): a start from standstill with the
# full Co-Co model, 30 wagons, wet rail, notch idle -> 8 over 2 s as in case2_locomotive.yaml;
# realistic sensors, the radar dropping out at 30 s. The supervisor starts in the starting
# strategy (slip from the axle speeds and accelerations), hands over to radar-based creep control
# at about 5 km/h, and to the safety strategy (ground speed from the axles) after the drop-out.
# scripts/strategy_report.py reads the result.
description: "Start from standstill at notch 8 with 30 wagons on wet rail under the strategy supervisor; the ground-speed radar drops out at 30 s (full Co-Co model, one controller per axle)"
model: locomotive

simulation:
  duration_s: 60.0             # [s]
  step_s: 0.001                # [s]
  control_period_s: 0.001      # [s]
  creep_speed_floor_m_s: 0.5   # [m/s]
  max_creep: 2.0               # [-]

output:                        # what the result file holds (docs/config.md#output)
  sample_period_s: 0.01        # [s] 100 Hz: resolves the slip control (about 10-20 Hz)
  groups: all                  # or a list, e.g. [vehicle, axles]
  compression: true            # shuffle + deflate
  precision: float64           # or float32 for the floating-point channels

motion:
  type: train_dynamics         # speed from the train equation (6.20)/(6.21)
  initial_speed_kmh: 0.0       # [km/h] from standstill

locomotive_model:              # the full Co-Co model: bodies in the URDF, force elements in the YAML
  file: ../models/coco_locomotive.yaml
  frontal_area_m2: 10.0        # for the Davis resistance [m^2]

train:
  wagons: 30
  wagon_mass_kg: 120000
  wagon_axles: 4
  resistance: modified_davis
  grade_permille: 0.0

power_plant:
  max_tractive_effort_N: 600000
  max_power_W: 2900000
  effort_speed_slope_N_per_m_s: 10000
  alternator_lag_s: 0.8
  motor_lag_s: 0.033
  motor_torque_limit_Nm: 53350
  drive: ac_torque_source              # ac_torque_source (6.7) | ac_induction | dc_series_parallel (docs/drives.md)
  induction_drive:                     # read and checked always; used with drive: ac_induction
    file: ../models/ac_induction_drive.yaml   # motor, gear and inverter data
    frequency_reference: mean          # rotor speed a group inverter follows: mean | fastest | slowest
  dc_drive:                            # read and checked always; used with drive: dc_series_parallel
    saturated_flux_constant_Nm_per_A: 53.6   # k_sat at the axle: 600 kN starting at 1300 A
    knee_current_A: 400                      # magnetisation knee
    resistance_ohm: 0.05                     # armature + field
    max_voltage_V: 1300                      # 2900 kW at 70 km/h needs 1070 V
    excitation_lag_s: 0.3                    # generator field time constant
  speed_limit_kmh: 70.0        # speed governor: effort falls to zero over the band below this [km/h]
  speed_limit_band_kmh: 1.0    # [km/h]
  notch_schedule:
    - {time_s: 0.0, notch: 0}
    - {time_s: 2.0, notch: 8}

# contact patch: the model file's defaults (SPEC.md §6)

friction:
  schedule:
    - {from_s: 0.0, condition: wet}   # built-in wet condition of SPEC.md Table 6.2

control:
  enabled: true
  kp_Nm: 3.0e6                 # K_P [N m per unit creep]
  ki_Nm_per_s: 0.0             # P-only
  configuration: axle          # locomotive | bogie | axle: one PI controller per axle (Fig 6.8)
  supervisor:                  # strategy supervisor (docs/control.md): starting / creep / safety
    enabled: true
    starting_speed_kmh: 5.0    # starting strategy below, creep control above [km/h]
    hysteresis_kmh: 1.0        # back to starting below 4 km/h [km/h]
    radar_disagreement_kmh: 3.0  # radar outside [V_wheels/(1 + 2 s_max) - 3, V_wheels + 3] km/h disagrees [km/h]
    disagreement_time_s: 0.5   # disagreeing this long: safety [s]
    dropout_time_s: 0.1        # invalid this long (above 6 km/h): safety [s]
    hold_s: 2.0                # valid and agreeing this long: back to creep control [s]
    acceleration_margin: 0.05  # a_lim = 1.05 x (motor torques / r - resistance) / train mass [-]
    acceleration_threshold_m_s2: 2.0  # an axle accelerating this much faster than the slowest is slipping [m/s^2]
    acceleration_window_s: 0.2 # window of the axle accelerations [s]
    slip_speed_floor_kmh: 5.0  # slip signal over max(V_wheels, 5 km/h): a gentler slip control at standstill [km/h]
  creep_target:
    type: speed_dependent_optimum
    low_speed_value: 0.1       # s_opt up to the speed below [-]
    low_speed_limit_kmh: 45.0  # [km/h]
    condition: wet             # curve whose optimum is taken above that speed
    grid_step: 0.01            # candidate creeps 0, 0.01, … [-]
    grid_max: 1.0              # … up to 1 [-]

# The realistic radar of configs/sensors/realistic.yaml (0.02 m/s + 0.5 % noise, 0.15 s delay,
# a new value every 50 ms, 2 Hz resolution, invalid below 5 km/h), dropping out at 30 s. The
# wheel-speed sensors have realistic.yaml's 600 pulses per axle revolution, counted over 20 ms
# above 20 rad/s (39 km/h) and timed on a 1 MHz clock below, where a 20 ms count has too few
# pulses (steps of 0.28 m/s at the rim) for the starting strategy.
sensors:
  radar:
    mounting_angle_deg: 45
    assumed_angle_deg: 45
    noise_std_m_s: 0.02
    noise_std_percent: 0.5
    delay_s: 0.15
    output_period_s: 0.05
    frequency_resolution_Hz: 2
    min_valid_speed_kmh: 5
    failure: {mode: dropout, at_s: 30.0}
  wheel_speed:
    pulses_per_revolution: 600
    mode: automatic
    gate_time_s: 0.02
    period_mode_below_rad_s: 20
    clock_frequency_Hz: 1000000

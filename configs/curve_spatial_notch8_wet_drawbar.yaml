# configs/curve_spatial_notch8_wet.yaml with the coupler as a 3-D draw bar to the leading wagon
# (train.leading_wagon; docs/model.md, "Spatial model: the coupler"): 30 km/h held, wet, notch 8,
# started at 160 m so that every body and the wagon are in the R = 300 m circle from about 15 s
# to the end (36 s). Compare its /coupler/force_track and the axle-6 wheels with the along-track
# coupler by removing the leading_wagon section.
# Every key is documented in docs/config.md. Units are in the key names.
description: "Heavy-haul curve, 3-D model: 30 km/h held, notch 8, PI slip control per axle, wet (full Co-Co model)"
model: locomotive

simulation:
  duration_s: 36.0             # [s]
  step_s: 0.0005               # fixed Heun step [s]: the spatial model needs 0.5 ms (docs/model.md, "Step")
  control_period_s: 0.001      # controller sample period [s], a whole multiple of step_s
  creep_speed_floor_m_s: 0.5   # creep = (w r - V)/max(|V|, floor) [m/s]
  max_creep: 2.0               # |creep| above this stops the run as runaway wheel spin [-]

output:                        # what the result file holds (docs/config.md#output)
  sample_period_s: 0.01        # [s] 100 Hz
  groups: all                  # or a list, e.g. [vehicle, axles]
  compression: true            # shuffle + deflate
  precision: float64           # or float32 for the floating-point channels

motion:
  type: constant_speed         # the ground speed is held
  initial_speed_kmh: 30.0      # [km/h]

locomotive_model:              # the full Co-Co model: bodies in the URDF, force elements in the YAML
  file: ../models/coco_locomotive.yaml
  frontal_area_m2: 10.0        # for the Davis resistance [m^2]
  dimensions: spatial          # planar | spatial (3-D, wheel-rail contact from the profiles)

track:                         # the heavy-haul curve (docs/track.md, "Example"); 820 m, level
  file: tracks/heavy_haul_curve.yaml
  start_chainage_m: 160.0      # locomotive frame origin at t = 0 [m]: every body and the leading wagon in the circle from about 15 s

wheel_rail_contact:            # spatial model only (docs/config.md, "Spatial model")
  wheel_profile: ../models/profiles/s1002_wheel.csv   # EN 13715 S1002 (docs/wheel_rail_contact.md)
  rail_profile: ../models/profiles/uic60_rail.csv     # EN 13674-1 60E1 (UIC 60)
  flange_back_spacing_mm: 1360 # distance between the wheels' flange backs [mm]
  table_half_range_mm: 15.0    # contact table over -15 … +15 mm of lateral displacement [mm]
  table_step_mm: 0.05          # its step [mm]

train:                         # one locomotive + 30 coal wagons (SPEC.md §6)
  wagons: 30
  wagon_mass_kg: 120000        # gross [kg]
  wagon_axles: 4
  resistance: modified_davis   # modified_davis | none
  grade_permille: 0.0          # must be 0 with a track: its vertical_profile carries the gradient
  locomotive_resistance: none  # the coupler force then shows the curving resistance
  leading_wagon:               # the first wagon, on the track; every key optional (these are the defaults)
    bogie_centre_spacing_m: 10.0
    overhang_m: 2.0            # front bogie centre to the coupler pivot [m]
    draw_bar_length_m: 1.7     # locomotive coupler point to the wagon's pivot [m]

power_plant:                   # SPEC.md §3, §6
  max_tractive_effort_N: 600000        # TE_max [N]
  max_power_W: 2900000                 # P_max at the rail [W]
  effort_speed_slope_N_per_m_s: 10000  # k_f [N/(m/s)]
  alternator_lag_s: 0.8                # tau_1, diesel-alternator [s]
  motor_lag_s: 0.033                   # tau_2, inverter + motor [s]
  motor_torque_limit_Nm: 53350         # per axle = TE_max r / n_m [N m]
  drive: ac_torque_source              # ac_torque_source (6.7) | ac_induction | dc_series_parallel (docs/drives.md)
  induction_drive:                     # read and checked always; used with drive: ac_induction (locosim compare)
    file: ../models/ac_induction_drive.yaml   # motor, gear and inverter data (docs/induction_motor.md)
    frequency_reference: mean          # rotor speed a group inverter follows: mean | fastest | slowest
  dc_drive:                            # read and checked always; used with drive: dc_series_parallel
    saturated_flux_constant_Nm_per_A: 53.6   # k_sat at the axle [N m/A]: 600 kN starting at 1300 A
    knee_current_A: 400                      # I_knee, magnetisation knee [A]
    resistance_ohm: 0.05                     # R, armature + field of one motor [ohm]
    max_voltage_V: 1300                      # V_max, generator limit [V] (348 kN at 30 km/h needs 612 V)
    excitation_lag_s: 0.3                    # tau_g, generator field time constant [s]
  notch_schedule:                      # (time, notch), linear between points, held after
    - {time_s: 0.0, notch: 0}
    - {time_s: 2.0, notch: 8}          # 2900 kW / 8.33 m/s = 348 kN, 58 % of the 600 kN limit

# contact patch: the model file's defaults (SPEC.md §6)

friction:
  conditions:                  # SPEC.md Table 6.2 (also built in; listed here to be explicit)
    wet: {mu_s: 0.30, A: 0.38, B_s_per_m: 0.1, kA: 0.29, kS: 0.09}
  schedule:
    - {from_s: 0.0, condition: wet}

control:
  enabled: true
  kp_Nm: 1.5e6                 # K_P [N m per unit creep] (docs/control.md)
  ki_Nm_per_s: 1.0e7           # K_I [N m per unit creep per s]
  configuration: axle          # locomotive | bogie | axle: one PI controller per axle (Fig 6.8)
  creep_target:
    type: per_condition        # s_opt by rail condition
    values: {wet: 0.15}

# Adhesion-curve study (SPEC §2, Fig 6.4): tractive effort of one three-axle bogie against
# creep for DC locomotive control, AC bogie control and AC individual-axle control.
# Run: locosim study configs/fig64_adhesion_curves.yaml  → results/fig64_adhesion_curves.{csv,png}
# The bogie is the front bogie of the full Co-Co model under full effort at 20 km/h on dry
# rail (case1_locomotive, axles 1–3 at 4–6 s): its axle loads carry the weight transfer.
description: "Fig 6.4: one bogie's tractive effort vs creep, dry, 20 km/h, axle loads 188/213/240 kN"
study: adhesion_curves
speed_kmh: 20.0                     # [km/h]
wheel_radius_m: 0.5335              # [m]
axle_loads_N: [187900, 213300, 240100]   # axles 1, 2, 3 [N]: case1_locomotive, dry, mean over 4–6 s (a test checks them)
condition: dry                      # built-in friction condition (SPEC Table 6.2)
contact:                            # SPEC §6
  semi_axis_a_m: 0.0052
  semi_axis_b_m: 0.0164
  shear_modulus_Pa: 8.4e10
  kalker_c11: 4.1
dc_motor:                           # as dc_drive in acceleration_comparison.yaml
  saturated_flux_constant_Nm_per_A: 53.6
  knee_current_A: 400
  resistance_ohm: 0.05
induction_drive:   # induction motors, one inverter per controlled group (docs/drives.md)
  file: ../models/ac_induction_drive.yaml  # motor, gear and inverter data
  frequency_reference: mean   # rotor speed a group inverter follows: mean | fastest | slowest
reference_creep:                    # the sweep: creep of the reference (lightest) axle [-]
  min: 0.0
  max: 0.4
  step: 0.002

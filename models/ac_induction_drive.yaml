# locosim — the reference AC traction drive: one three-phase induction motor per axle, geared
# 85:16, on inverters whose number follows the control configuration (docs/drives.md).
# Per-phase data, star connection, rms; rotor quantities referred to the stator.
# The source gives no motor data: this is one consistent set derived from the locomotive's
# ratings (2900 kW, 520 kN continuous at 20 km/h, 600 kN starting, 1.067 m wheels) by
# scripts/design_induction_motor.py; docs/induction_motor.md gives every value's reasoning.
# Scenarios name this file in power_plant.induction_drive.file.
pole_pairs: 2                  # 4-pole [-]
stator_resistance_ohm: 0.075   # R1 [ohm]
stator_leakage_H: 0.0031       # L1 sigma [H]
magnetising_H: 0.040           # Lm [H]; magnetising current 120 A of 359 A rated
rotor_resistance_ohm: 0.094    # R2' [ohm]
rotor_leakage_H: 0.0031        # L2 sigma' [H]
rated_flux_Vs: 4.8             # air-gap flux linkage held below base speed (44.5 km/h) [V*s rms]
gear_ratio: 5.3125             # 85:16 [-] (SPEC §6)
gear_efficiency: 0.98          # one spur-gear stage [-]
max_phase_voltage_V: 1310      # inverter limit, phase rms (2269 V line) [V]
max_current_A: 450             # stator current limit per motor, rms [A]

# Sensors of a realistic heavy-haul locomotive (docs/sensors.md): a K-band ground-speed radar
# with 0.15 s processing delay at 20 Hz, and 600 pulses per axle revolution (a pulse generator
# on the motor shaft) counted over a 20 ms gate. For locosim_sensor_error, and to copy into a
# full-model scenario's sensors: section (configs/start_radar_failure.yaml uses its radar).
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
  wheel_speed:
    pulses_per_revolution: 600
    gate_time_s: 0.02

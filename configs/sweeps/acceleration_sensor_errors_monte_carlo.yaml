# Sweep: a Monte Carlo (Latin hypercube, 200 points) of the acceleration comparison with real
# sensors (configs/sensors/realistic.yaml's radar and wheel-speed pulse generators) over the
# radar's bias and the six wheelsets' rolling-radius errors, which the slip controllers do not
# know (they use the nominal radius). Individual-axle AC control. How often, and by how much, do
# sensor errors cost tractive effort or time to 30 km/h?
#   locosim sweep configs/sweeps/acceleration_sensor_errors_monte_carlo.yaml -j 2
#   scripts/plot_sweep.py results/acceleration_sensor_errors_monte_carlo/acceleration_sensor_errors_monte_carlo_summary.csv \
#       --metric time_to_target_s --x radar_bias_m_s -o time_over_bias.png
description: "Acceleration with sensor errors: radar bias and wheel radius errors, Latin hypercube of 200"
base: ../acceleration_comparison.yaml

set:
  sensors:                             # configs/sensors/realistic.yaml (docs/sensors.md)
    radar: {mounting_angle_deg: 45, assumed_angle_deg: 45, noise_std_m_s: 0.02, noise_std_percent: 0.5,
            delay_s: 0.15, output_period_s: 0.05, frequency_resolution_Hz: 2, min_valid_speed_kmh: 5}
    wheel_speed: {pulses_per_revolution: 600, gate_time_s: 0.02}
  output.sample_period_s: 0.1          # [s] small files; the figures use every step
  output.precision: float32

samples:
  method: latin_hypercube              # or monte_carlo
  count: 200
  seed: 20261218
  parameters:
    - name: radar_bias_m_s             # [m/s] b: a ground-speed offset (docs/sensors.md)
      key: sensors.radar.bias_m_s
      distribution: normal
      mean: 0.0
      std: 0.05
    - {name: radius_error_axle1_mm, key: wheels.radius_error_mm.axle1, distribution: normal, mean: 0, std: 1.0, low: -3, high: 3}
    - {name: radius_error_axle2_mm, key: wheels.radius_error_mm.axle2, distribution: normal, mean: 0, std: 1.0, low: -3, high: 3}
    - {name: radius_error_axle3_mm, key: wheels.radius_error_mm.axle3, distribution: normal, mean: 0, std: 1.0, low: -3, high: 3}
    - {name: radius_error_axle4_mm, key: wheels.radius_error_mm.axle4, distribution: normal, mean: 0, std: 1.0, low: -3, high: 3}
    - {name: radius_error_axle5_mm, key: wheels.radius_error_mm.axle5, distribution: normal, mean: 0, std: 1.0, low: -3, high: 3}
    - {name: radius_error_axle6_mm, key: wheels.radius_error_mm.axle6, distribution: normal, mean: 0, std: 1.0, low: -3, high: 3}

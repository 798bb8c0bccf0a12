base: ../acceleration_comparison.yaml
set: {output.sample_period_s: 0.1, "friction.schedule[2].from_m": 400}
grid:
  - {name: a, key: control.kp_Nm, range: {from: 1.0e6, to: 2.0e6, step: 0.5e6}}
  - {name: b, values: [1, 2], keys: [{key: simulation.duration_s, scale: -1, offset: 10}]}
  - {key: control.reference_axle, values: [fastest, slowest]}
samples:
  method: latin_hypercube
  count: 3
  seed: 0
  parameters:
    - {key: sensors.radar.bias_m_s, distribution: normal, mean: 0, std: 1.0e-300, low: -1.0e-300}
    - {key: wheels.radius_error_mm.axle1, distribution: triangular, low: -1, mode: -1, high: 1}
variants: [axle:ac_induction]

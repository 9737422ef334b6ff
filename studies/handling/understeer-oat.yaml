name: understeer-oat
description: ISO 4138 constant-speed ramp steer of the medium car, one at a time +-20 % (5 levels) of b, m, Iz, krs and krf, with the dissertation's simple and semi-log regressions of the understeer gradient and the maximum lateral acceleration
vehicle: medium
maneuver: {kind: ramp_steer, steer_deg: 2, steer_rate_degps: 0.25}
design:
  one_at_a_time:
    b: {span_pct: 20, steps: 5}
    m: {span_pct: 20, steps: 5}
    iz: {span_pct: 20, steps: 5}
    krs: {span_pct: 20, steps: 5}
    krf: {span_pct: 20, steps: 5}
analysis:
  - kind: simple
    name: linear
    responses: [understeer_gradient_deg_per_g, max_lateral_accel_mps2]
  - kind: simple
    name: semi-log
    semi_log: [b, m, iz, krs, krf]
    responses: [understeer_gradient_deg_per_g, max_lateral_accel_mps2]

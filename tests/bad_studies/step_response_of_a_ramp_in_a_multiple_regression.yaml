# expect: step_response_of_a_ramp_in_a_multiple_regression.yaml:13:16
# expect: responses: `rise_time_vy_s` is a step-response datum, written only by a step_steer study, not by this study's maneuver ramp_steer
name: x
vehicle: medium
maneuver: {kind: ramp_steer, steer_deg: 1, steer_rate_degps: 0.5}
design:
  full_factorial:
    m: {span_pct: 10, steps: 3}
    iz: {span_pct: 10, steps: 3}
analysis:
  - kind: multiple
    terms: [m, iz]
    responses: [understeer_gradient_deg_per_g, rise_time_vy_s]

# expect: step_response_of_a_sine_steer.yaml:11:16
# expect: responses: `y2` (steady_yaw_rate_radps) is a step-response datum, written only by a step_steer study, not by this study's maneuver sine_steer
name: x
vehicle: medium
maneuver: {kind: sine_steer, steer_deg: 0.5}
design:
  one_at_a_time:
    m: {span_pct: 10, steps: 3}
analysis:
  - kind: simple
    responses: [y2]

# expect: step_response_of_a_sine_with_dwell_in_a_quadratic.yaml:11:16
# expect: responses: `y1` (steady_vy_mps) is a step-response datum, written only by a step_steer study, not by this study's maneuver sine_with_dwell
name: x
vehicle: medium
maneuver: {kind: sine_with_dwell}
design:
  box_behnken:
    factors: {m: {span_pct: 10}, iz: {span_pct: 10}, krs: {span_pct: 10}}
analysis:
  - kind: quadratic
    responses: [y1]

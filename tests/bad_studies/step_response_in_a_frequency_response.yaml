# expect: step_response_in_a_frequency_response.yaml:11:16
# expect: responses: `y2` (steady_yaw_rate_radps) is a step-response datum, written only by a step_steer study, not by this study's maneuver sine_steer
name: x
vehicle: medium
maneuver: {kind: sine_steer, steer_deg: 0.5}
design:
  full_factorial:
    frequency_hz: {levels: [0.5, 1]}
analysis:
  - kind: frequency_response
    responses: [y2]

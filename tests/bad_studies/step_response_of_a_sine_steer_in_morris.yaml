# expect: step_response_of_a_sine_steer_in_morris.yaml:12:16
# expect: responses: `overshoot_yaw_rate_pct` is a step-response datum, written only by a step_steer study, not by this study's maneuver sine_steer
name: x
vehicle: medium
maneuver: {kind: sine_steer, steer_deg: 0.5}
design:
  morris:
    trajectories: 4
    factors: {m: {span_pct: 10}, iz: {span_pct: 10}}
analysis:
  - kind: morris
    responses: [yaw_rate_gain, overshoot_yaw_rate_pct]

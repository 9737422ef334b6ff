# expect: unknown_response.yaml:10:16
# expect: responses: `y9` is not a response datum: one of y1..y8 or steady_vy_mps, steady_yaw_rate_radps, rise_time_vy_s, rise_time_yaw_rate_s, peak_time_vy_s, peak_time_yaw_rate_s, peak_to_steady_vy, peak_to_steady_yaw_rate, overshoot_vy_pct, overshoot_yaw_rate_pct, or a handling metric of the study's maneuver (did you mean `steady_vy_mps`?)
name: x
vehicle: medium
design:
  one_at_a_time:
    m: {span_pct: 50, steps: 11}
analysis:
  - kind: simple
    responses: [y1, y9]

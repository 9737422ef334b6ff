# expect: metric_of_another_maneuver.yaml:10:11
# expect: `yaw_rate_gain` is a metric of sine_steer, not of this study's maneuver ramp_steer
name: x
vehicle: medium
maneuver: {kind: ramp_steer, steer_deg: 1}
design:
  one_at_a_time:
    m: {span_pct: 10, steps: 3}
analysis:
  - kind: frequency_response
    name: fr

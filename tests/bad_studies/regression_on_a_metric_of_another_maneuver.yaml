# expect: regression_on_a_metric_of_another_maneuver.yaml:11:16
# expect: `yaw_rate_gain` is a metric of sine_steer, not of this study's maneuver ramp_steer
name: regression-on-a-metric-of-another-maneuver
vehicle: medium
maneuver: {kind: ramp_steer, steer_deg: 2, steer_rate_degps: 0.25}
design:
  one_at_a_time:
    m: {span_pct: 20, steps: 3}
analysis:
  - kind: simple
    responses: [understeer_gradient_deg_per_g, yaw_rate_gain]

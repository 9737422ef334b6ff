# expect: regression_on_a_metric_without_a_maneuver_block.yaml:10:16
# expect: `steady_yaw_rate_gain` is written only by a study with a maneuver block
name: regression-on-a-metric-without-a-maneuver-block
vehicle: medium
design:
  one_at_a_time:
    m: {span_pct: 20, steps: 3}
analysis:
  - kind: simple
    responses: [steady_yaw_rate_gain]

# expect: derivatives_of_the_time_grid.yaml:10:17
# expect: parameters: no derivative with respect to `duration_s`: it shapes the steer input's timing or the time grid
name: x
vehicle: medium
design:
  one_at_a_time:
    m: {span_pct: 50, steps: 3}
analysis:
  - kind: derivatives
    parameters: [duration_s]

# expect: steps_and_levels.yaml:7:8
# expect: m: give either `span_pct` and `steps`, or `levels` (a list of absolute values)
name: x
vehicle: medium
design:
  one_at_a_time:
    m: {span_pct: 50, steps: 11, levels: [1, 2]}

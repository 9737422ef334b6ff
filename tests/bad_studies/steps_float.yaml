# expect: steps_float.yaml:7:30
# expect: steps: expected a whole number: found `2.5`
name: x
vehicle: medium
design:
  one_at_a_time:
    m: {span_pct: 50, steps: 2.5}

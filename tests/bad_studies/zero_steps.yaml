# expect: zero_steps.yaml:7:30
# expect: steps: steps = 0 must be between 1 and 1000000
name: x
vehicle: medium
design:
  one_at_a_time:
    m: {span_pct: 50, steps: 0}

# expect: two_designs.yaml:6:3
# expect: exactly one of
name: x
vehicle: medium
design:
  one_at_a_time:
    m: {span_pct: 50, steps: 11}
  full_factorial:
    m: {span_pct: 50, steps: 11}

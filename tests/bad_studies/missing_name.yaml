# expect: missing_name.yaml:3:1
# expect: name
vehicle: medium
design:
  one_at_a_time:
    m: {span_pct: 50, steps: 11}

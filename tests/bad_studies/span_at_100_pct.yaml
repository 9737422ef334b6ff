# expect: span_at_100_pct.yaml:8:19
# expect: span_pct
# expect: below 100
name: x
vehicle: medium
design:
  one_at_a_time:
    m: {span_pct: 100, steps: 11}

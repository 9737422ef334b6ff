# expect: unknown_top_level_key.yaml:6:1
# expect: desing
# expect: did you mean `design`
name: x
vehicle: medium
desing:
  one_at_a_time:
    m: {span_pct: 50, steps: 11}

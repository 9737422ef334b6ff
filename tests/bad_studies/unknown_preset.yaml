# expect: unknown_preset.yaml:4:10
# expect: did you mean `medium`
name: x
vehicle: mediun
design:
  one_at_a_time:
    m: {span_pct: 50, steps: 11}

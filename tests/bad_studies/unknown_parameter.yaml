# expect: unknown_parameter.yaml:8:5
# expect: masss
# expect: did you mean `mass_kg`
name: x
vehicle: medium
design:
  one_at_a_time:
    masss: {span_pct: 50, steps: 11}

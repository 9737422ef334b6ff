# expect: unknown_formulation.yaml:6:22
# expect: formulation
# expect: did you mean `thesis`
name: x
vehicle: medium
model: {formulation: thesys}
design:
  one_at_a_time:
    m: {span_pct: 50, steps: 11}

# expect: wrong_type_steps.yaml:7:30
# expect: steps: expected a whole number: found `eleven`
name: x
vehicle: medium
design:
  one_at_a_time:
    m: {span_pct: 50, steps: eleven}

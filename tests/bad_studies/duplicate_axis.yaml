# expect: duplicate_axis.yaml:8:5
# expect: mass_kg: `mass_kg` is varied twice
name: x
vehicle: medium
design:
  one_at_a_time:
    m: {span_pct: 50, steps: 11}
    mass_kg: {span_pct: 20, steps: 3}

# expect: negative_mass.yaml:5:36
# expect: mass_kg
# expect: > 0
name: x
vehicle: {preset: medium, mass_kg: -3}
design:
  one_at_a_time:
    m: {span_pct: 50, steps: 11}

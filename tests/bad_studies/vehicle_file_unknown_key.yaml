# expect: unknown_key.yaml:4:1
# expect: mas_kg
# expect: did you mean `mass_kg`
name: x
vehicle: ../bad_vehicles/unknown_key.yaml
design:
  one_at_a_time:
    m: {span_pct: 10, steps: 3}

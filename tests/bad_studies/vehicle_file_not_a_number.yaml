# expect: not_a_number.yaml:4:10
# expect: mass_kg
# expect: expected a number, found `heavy`
name: x
vehicle: ../bad_vehicles/not_a_number.yaml
design:
  one_at_a_time:
    m: {span_pct: 10, steps: 3}

# expect: unknown_key_in_vehicle_list.yaml:5:32
# expect: mas_kg
# expect: did you mean `mass_kg`
name: x
vehicle: [small, {preset: suv, mas_kg: 3}]
design:
  one_at_a_time:
    m: {span_pct: 50, steps: 11}

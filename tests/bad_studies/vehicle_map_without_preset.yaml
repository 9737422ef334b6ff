# expect: vehicle_map_without_preset.yaml:4:10
# expect: preset: a vehicle map needs `preset: small|medium|suv`
name: x
vehicle: {mass_kg: 1200}
design:
  one_at_a_time:
    m: {span_pct: 50, steps: 11}

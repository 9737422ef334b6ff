# expect: analysis_unknown_vehicle.yaml:10:15
# expect: vehicles: `suv` is not a vehicle of this study (did you mean `medium`?)
name: x
vehicle: medium
design:
  one_at_a_time:
    m: {span_pct: 50, steps: 11}
analysis:
  - kind: simple
    vehicles: [suv]

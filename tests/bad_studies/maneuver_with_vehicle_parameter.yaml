# expect: maneuver_with_vehicle_parameter.yaml:5:12
# expect: mass_kg: `mass_kg` describes the vehicle: set it under `vehicle`, not `maneuver`
name: x
vehicle: medium
maneuver: {mass_kg: 1200}
design:
  one_at_a_time:
    m: {span_pct: 50, steps: 11}
